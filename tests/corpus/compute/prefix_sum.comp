#version 450
layout(local_size_x = 256) in;
layout(set = 0, binding = 0, std430) readonly buffer In { uint values[]; } src;
layout(set = 0, binding = 1, std430) writeonly buffer Out { uint sums[]; } dst;
shared uint tmp[256];
void main() { uint i = gl_LocalInvocationID.x; tmp[i] = src.values[gl_GlobalInvocationID.x]; barrier();
 for (uint off = 1u; off < 256u; off <<= 1u) { uint v = i >= off ? tmp[i - off] : 0u; barrier(); tmp[i] += v; barrier(); }
 dst.sums[gl_GlobalInvocationID.x] = tmp[i]; }
