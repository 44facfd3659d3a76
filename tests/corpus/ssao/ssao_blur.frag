#version 450
layout(set = 0, binding = 0) uniform sampler2D ssao;
layout(location = 0) in vec2 v_uv; layout(location = 0) out float o;
void main() { vec2 texel = 1.0 / vec2(textureSize(ssao, 0)); float r = 0.0; for (int x = -2; x < 2; ++x) for (int y = -2; y < 2; ++y) r += texture(ssao, v_uv + vec2(x, y) * texel).r; o = r / 16.0; }
