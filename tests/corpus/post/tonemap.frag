#version 450
layout(set = 0, binding = 0) uniform sampler2D hdr; layout(set = 0, binding = 1, std140) uniform Exposure { float exposure; float gamma; } ex;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
vec3 aces(vec3 x) { return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0); }
void main() { vec3 c = aces(texture(hdr, v_uv).rgb * ex.exposure); o = vec4(pow(c, vec3(1.0 / ex.gamma)), 1.0); }
