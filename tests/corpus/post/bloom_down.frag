#version 450
layout(set = 0, binding = 0) uniform sampler2D src;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { vec2 t = 1.0 / vec2(textureSize(src, 0)); o = 0.25 * (texture(src, v_uv + vec2(-t.x, -t.y)) + texture(src, v_uv + vec2(t.x, -t.y)) + texture(src, v_uv + vec2(-t.x, t.y)) + texture(src, v_uv + t)); }
