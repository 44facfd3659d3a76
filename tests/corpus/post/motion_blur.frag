#version 450
layout(set = 0, binding = 0) uniform sampler2D color; layout(set = 0, binding = 1) uniform sampler2D velocity;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { vec2 v = texture(velocity, v_uv).xy; vec4 c = vec4(0.0); for (int i = 0; i < 8; ++i) c += texture(color, v_uv + v * (float(i) / 7.0 - 0.5)); o = c / 8.0; }
