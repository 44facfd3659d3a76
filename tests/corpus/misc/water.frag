#version 450
layout(set = 0, binding = 0) uniform sampler2D reflection; layout(set = 0, binding = 1) uniform sampler2D dudv;
layout(set = 0, binding = 2, std140) uniform Time { float t; } time;
layout(location = 0) in vec4 v_clip; layout(location = 0) out vec4 o;
void main() { vec2 ndc = v_clip.xy / v_clip.w * 0.5 + 0.5; vec2 d = (texture(dudv, ndc * 4.0 + time.t * 0.03).rg * 2.0 - 1.0) * 0.02; o = mix(texture(reflection, vec2(ndc.x, 1.0 - ndc.y) + d), vec4(0.0, 0.3, 0.5, 1.0), 0.2); }
