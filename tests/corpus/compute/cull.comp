#version 450
layout(local_size_x = 64) in;
struct Draw { uint index_count; uint instance_count; uint first_index; int vertex_offset; uint first_instance; };
layout(set = 0, binding = 0, std430) readonly buffer Bounds { vec4 spheres[]; } bounds;
layout(set = 0, binding = 1, std430) buffer Draws { Draw draws[]; } cmds;
layout(set = 0, binding = 2, std140) uniform Frustum { vec4 planes[6]; uint count; } fr;
void main() { uint i = gl_GlobalInvocationID.x; if (i >= fr.count) return; vec4 s = bounds.spheres[i]; bool vis = true; for (int p = 0; p < 6; ++p) vis = vis && dot(fr.planes[p].xyz, s.xyz) + fr.planes[p].w > -s.w; cmds.draws[i].instance_count = vis ? 1u : 0u; }
