#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform image2D img;
void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); vec4 a = imageLoad(img, p), b = imageLoad(img, p + ivec2(1)); imageStore(img, p, vec4(vec3(0.5 + (a.rgb - b.rgb)), 1.0)); }
