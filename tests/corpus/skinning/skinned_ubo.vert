#version 450
layout(set = 0, binding = 0, std140) uniform Bones { mat4 view_proj; mat4 bones[64]; } b;
layout(location = 0) in vec3 pos; layout(location = 1) in ivec4 joints; layout(location = 2) in vec4 weights;
void main() { vec4 p = vec4(pos, 1.0); vec4 s = vec4(0.0); for (int i = 0; i < 4; ++i) s += weights[i] * (b.bones[joints[i]] * p); gl_Position = b.view_proj * s; }
