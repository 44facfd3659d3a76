#version 450
layout(set = 0, binding = 0) uniform sampler2D src;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { vec2 d = v_uv - 0.5; o = texture(src, v_uv) * (1.0 - dot(d, d) * 1.5); }
