#version 450
layout(local_size_x = 256) in;
struct Particle { vec4 pos_life; vec4 vel_size; };
layout(set = 0, binding = 0, std430) buffer Particles { Particle p[]; } ps;
layout(set = 0, binding = 1, std430) buffer Counter { uint alive; } counter;
layout(push_constant) uniform Sim { vec4 gravity_dt; uint count; } sim;
void main() { uint i = gl_GlobalInvocationID.x; if (i >= sim.count) return; Particle q = ps.p[i]; q.vel_size.xyz += sim.gravity_dt.xyz * sim.gravity_dt.w; q.pos_life.xyz += q.vel_size.xyz * sim.gravity_dt.w; q.pos_life.w -= sim.gravity_dt.w; if (q.pos_life.w > 0.0) atomicAdd(counter.alive, 1u); ps.p[i] = q; }
