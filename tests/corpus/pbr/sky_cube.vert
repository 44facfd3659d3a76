#version 450
layout(push_constant) uniform P { mat4 view_proj; } pc;
layout(location = 0) in vec3 pos; layout(location = 0) out vec3 v_dir;
void main() { v_dir = pos; gl_Position = (pc.view_proj * vec4(pos, 1.0)).xyww; }
