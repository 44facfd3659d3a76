#version 450
struct Xf { mat4 m; mat3x4 n; };
layout(set = 0, binding = 0, std140) uniform Xforms { Xf xf[8]; layout(row_major) mat4 vp; } x;
layout(location = 0) in vec3 pos; layout(location = 1) in int which;
void main() { gl_Position = x.vp * x.xf[which].m * vec4(pos, 1.0); }
