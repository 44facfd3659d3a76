#version 450
layout(set = 0, binding = 0) uniform sampler2D scene; layout(set = 0, binding = 1) uniform sampler2D bloom;
layout(push_constant) uniform P { float strength; } pc;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { o = texture(scene, v_uv) + texture(bloom, v_uv) * pc.strength; }
