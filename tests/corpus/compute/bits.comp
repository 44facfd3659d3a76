#version 450
layout(local_size_x = 64) in;
layout(set = 0, binding = 0, std430) buffer Keys { uint keys[]; } k;
void main() { uint i = gl_GlobalInvocationID.x; uint x = k.keys[i]; x = bitfieldReverse(x) ^ (x >> 3u); k.keys[i] = uint(bitCount(x)) + uint(findMSB(x)) + bitfieldExtract(x, 4, 8); }
