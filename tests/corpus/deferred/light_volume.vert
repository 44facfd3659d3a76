#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(location = 0) in vec3 pos; layout(location = 1) in vec4 inst_pos_radius;
void main() { gl_Position = cam.view_proj * vec4(pos * inst_pos_radius.w + inst_pos_radius.xyz, 1.0); }
