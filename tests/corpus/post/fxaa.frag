#version 450
layout(set = 0, binding = 0) uniform sampler2D src;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
void main() { vec2 t = 1.0 / vec2(textureSize(src, 0)); float n = luma(textureOffset(src, v_uv, ivec2(0, -1)).rgb), s = luma(textureOffset(src, v_uv, ivec2(0, 1)).rgb), e = luma(textureOffset(src, v_uv, ivec2(1, 0)).rgb), w = luma(textureOffset(src, v_uv, ivec2(-1, 0)).rgb);
 vec2 dir = vec2(-(n - s), e - w); dir *= t / (min(abs(dir.x), abs(dir.y)) + 1e-3); dir = clamp(dir, -2.0 * t, 2.0 * t); o = 0.5 * (texture(src, v_uv + dir * 0.25) + texture(src, v_uv - dir * 0.25)); }
