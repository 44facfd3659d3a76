#version 450
layout(set = 0, binding = 0) uniform sampler2D sdf;
layout(location = 0) in vec2 v_uv; layout(location = 1) in vec4 v_color; layout(location = 0) out vec4 o;
void main() { float d = texture(sdf, v_uv).r; float w = fwidth(d); o = vec4(v_color.rgb, v_color.a * smoothstep(0.5 - w, 0.5 + w, d)); }
