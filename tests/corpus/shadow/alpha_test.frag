#version 450
layout(set = 1, binding = 0) uniform sampler2D alpha_map; layout(location = 0) in vec2 v_uv;
void main() { if (texture(alpha_map, v_uv).a < 0.5) discard; }
