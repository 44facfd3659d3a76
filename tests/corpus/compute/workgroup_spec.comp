#version 450
layout(local_size_x_id = 0, local_size_y = 1, local_size_z = 1) in;
layout(constant_id = 0) const uint WG = 64;
layout(set = 0, binding = 0, std430) buffer Data { float v[]; } data;
void main() { uint i = gl_GlobalInvocationID.x; data.v[i] = data.v[i] * 2.0 + float(gl_WorkGroupSize.x); }
