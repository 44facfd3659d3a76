#version 450
layout(local_size_x = 128) in;
layout(set = 0, binding = 0) uniform sampler2D src;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2D dst;
shared vec4 row[128 + 8];
const float W[5] = float[](0.227, 0.194, 0.121, 0.054, 0.016);
void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); uint l = gl_LocalInvocationID.x; row[l + 4] = texelFetch(src, p, 0);
 if (l < 4u) { row[l] = texelFetch(src, p - ivec2(4, 0), 0); row[l + 132u] = texelFetch(src, p + ivec2(128, 0), 0); }
 barrier(); vec4 acc = row[l + 4] * W[0]; for (int i = 1; i < 5; ++i) acc += (row[l + 4 + i] + row[l + 4 - i]) * W[i]; imageStore(dst, p, acc); }
