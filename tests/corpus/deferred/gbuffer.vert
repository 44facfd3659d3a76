#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(set = 1, binding = 0, std140) uniform Object { mat4 model; } obj;
layout(location = 0) in vec3 pos; layout(location = 1) in vec3 nrm; layout(location = 2) in vec2 uv;
layout(location = 0) out vec3 v_n; layout(location = 1) out vec2 v_uv; layout(location = 2) flat out uint v_id;
void main() { v_n = mat3(transpose(inverse(obj.model))) * nrm; v_uv = uv; v_id = uint(gl_InstanceIndex); gl_Position = cam.view_proj * obj.model * vec4(pos, 1.0); }
