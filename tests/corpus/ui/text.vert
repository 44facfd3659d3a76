#version 450
layout(push_constant) uniform P { vec2 scale; vec2 translate; } pc;
layout(location = 0) in vec2 pos; layout(location = 1) in vec2 uv; layout(location = 2) in vec4 color;
layout(location = 0) out vec2 v_uv; layout(location = 1) out vec4 v_color;
void main() { v_uv = uv; v_color = color; gl_Position = vec4(pos * pc.scale + pc.translate, 0.0, 1.0); }
