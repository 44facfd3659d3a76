#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(set = 1, binding = 0) uniform sampler2D g_albedo; layout(set = 1, binding = 1) uniform sampler2D g_normal; layout(set = 1, binding = 2) uniform sampler2D g_depth;
struct Light { vec4 pos; vec4 color; };
layout(set = 1, binding = 3, std140) uniform Lights { Light lights[16]; ivec4 count; } L;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { vec3 n = texture(g_normal, v_uv).xyz * 2.0 - 1.0; vec3 a = texture(g_albedo, v_uv).rgb; float d = texture(g_depth, v_uv).r; vec3 c = vec3(0.0);
 for (int i = 0; i < L.count.x; ++i) { c += a * L.lights[i].color.rgb * max(dot(n, normalize(L.lights[i].pos.xyz)), 0.0); }
 o = vec4(c, d); }
