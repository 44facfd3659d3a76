#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
struct Particle { vec4 pos_life; vec4 vel_size; };
layout(set = 1, binding = 0, std430) readonly buffer Particles { Particle p[]; } ps;
layout(location = 0) out vec2 v_uv; layout(location = 1) out float v_life;
void main() { Particle q = ps.p[gl_InstanceIndex]; vec2 corner = vec2(gl_VertexIndex & 1, (gl_VertexIndex >> 1) & 1); v_uv = corner; v_life = q.pos_life.w;
 vec3 right = vec3(cam.view[0][0], cam.view[1][0], cam.view[2][0]); vec3 up = vec3(cam.view[0][1], cam.view[1][1], cam.view[2][1]);
 gl_Position = cam.view_proj * vec4(q.pos_life.xyz + (right * (corner.x - 0.5) + up * (corner.y - 0.5)) * q.vel_size.w, 1.0); }
