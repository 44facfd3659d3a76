#version 450
layout(set = 0, binding = 1) uniform sampler2DShadow shadow_map;
layout(location = 0) in vec4 v_light; layout(location = 0) out vec4 o;
void main() { vec3 p = v_light.xyz / v_light.w; p.xy = p.xy * 0.5 + 0.5; vec2 texel = 1.0 / vec2(textureSize(shadow_map, 0)); float s = 0.0;
 for (int y = -1; y <= 1; ++y) for (int x = -1; x <= 1; ++x) s += texture(shadow_map, vec3(p.xy + vec2(x, y) * texel, p.z - 0.002));
 o = vec4(vec3(s / 9.0), 1.0); }
