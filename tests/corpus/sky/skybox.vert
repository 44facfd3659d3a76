#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(location = 0) out vec3 v_dir;
const vec3 C[8] = vec3[](vec3(-1,-1,-1), vec3(1,-1,-1), vec3(-1,1,-1), vec3(1,1,-1), vec3(-1,-1,1), vec3(1,-1,1), vec3(-1,1,1), vec3(1,1,1));
const int I[36] = int[](0,1,2, 2,1,3, 4,6,5, 5,6,7, 0,2,4, 4,2,6, 1,5,3, 3,5,7, 0,4,1, 1,4,5, 2,3,6, 6,3,7);
void main() { vec3 p = C[I[gl_VertexIndex]]; v_dir = p; mat4 v = cam.view; v[3] = vec4(0, 0, 0, 1); gl_Position = (cam.proj * v * vec4(p, 1.0)).xyww; }
