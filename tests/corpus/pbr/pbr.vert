#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(location = 0) in vec3 pos; layout(location = 1) in vec3 nrm; layout(location = 2) in vec4 tan; layout(location = 3) in vec2 uv;
layout(location = 0) out vec3 v_world; layout(location = 1) out vec3 v_n; layout(location = 2) out vec4 v_t; layout(location = 3) out vec2 v_uv;
layout(push_constant) uniform Push { mat4 model; } pc;
void main() { vec4 w = pc.model * vec4(pos, 1.0); v_world = w.xyz; v_n = mat3(pc.model) * nrm; v_t = vec4(mat3(pc.model) * tan.xyz, tan.w); v_uv = uv; gl_Position = cam.view_proj * w; }
