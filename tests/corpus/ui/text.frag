#version 450
layout(binding = 0) uniform sampler2D font;
layout(location = 0) in vec2 v_uv; layout(location = 1) in vec4 v_color; layout(location = 0) out vec4 o;
void main() { o = vec4(v_color.rgb, v_color.a * texture(font, v_uv).r); }
