#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(set = 1, binding = 0, std430) readonly buffer Bones { mat4 bones[]; } skel;
layout(set = 1, binding = 1, std140) uniform Model { layout(row_major) mat4 model; } mdl;
layout(location = 0) in vec3 pos; layout(location = 1) in vec3 nrm; layout(location = 2) in uvec4 joints; layout(location = 3) in vec4 weights;
layout(location = 0) out vec3 v_n;
void main() { mat4 skin = weights.x * skel.bones[joints.x] + weights.y * skel.bones[joints.y] + weights.z * skel.bones[joints.z] + weights.w * skel.bones[joints.w];
 v_n = normalize(mat3(mdl.model * skin) * nrm); gl_Position = cam.view_proj * mdl.model * skin * vec4(pos, 1.0); }
