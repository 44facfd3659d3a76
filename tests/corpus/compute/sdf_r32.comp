#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, r32f) uniform image2D field;
void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); float d = imageLoad(field, p).r; imageStore(field, p, vec4(min(d, length(vec2(p)) * 0.01))); }
