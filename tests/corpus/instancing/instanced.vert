#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(location = 0) in vec3 pos; layout(location = 1) in vec3 nrm; layout(location = 4) in vec4 inst_pos_scale; layout(location = 5) in vec4 inst_rot; layout(location = 6) in uint inst_tex;
layout(location = 0) out vec3 v_n; layout(location = 1) flat out uint v_layer;
vec3 rotate(vec4 q, vec3 v) { return v + 2.0 * cross(q.xyz, cross(q.xyz, v) + q.w * v); }
void main() { v_n = rotate(inst_rot, nrm); v_layer = inst_tex; gl_Position = cam.view_proj * vec4(rotate(inst_rot, pos) * inst_pos_scale.w + inst_pos_scale.xyz, 1.0); }
