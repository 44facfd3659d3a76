#version 450
layout(local_size_x = 16, local_size_y = 16) in;
layout(set = 0, binding = 0, rg16f) uniform writeonly image2D lut;
void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); vec2 sz = vec2(imageSize(lut)); vec2 uv = (vec2(p) + 0.5) / sz; imageStore(lut, p, vec4(uv.x * (1.0 - uv.y), uv.y * uv.x, 0.0, 0.0)); }
