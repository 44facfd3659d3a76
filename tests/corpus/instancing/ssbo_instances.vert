#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(set = 1, binding = 0, std430) readonly buffer Instances { mat4 models[]; } inst;
layout(location = 0) in vec3 pos; layout(location = 0) flat out int v_instance;
void main() { v_instance = gl_InstanceIndex; gl_Position = cam.view_proj * inst.models[gl_InstanceIndex] * vec4(pos, 1.0); }
