#version 450
layout(set = 1, binding = 1) uniform sampler2D sprite;
layout(location = 0) in vec2 v_uv; layout(location = 1) in float v_life; layout(location = 0) out vec4 o;
void main() { o = texture(sprite, v_uv) * vec4(1.0, 1.0, 1.0, clamp(v_life, 0.0, 1.0)); }
