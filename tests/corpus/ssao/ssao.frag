#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(constant_id = 0) const int KERNEL_SIZE = 32;
layout(constant_id = 1) const float RADIUS = 0.5;
layout(set = 1, binding = 0, std140) uniform Kernel { vec4 samples[64]; } kernel;
layout(set = 1, binding = 1) uniform sampler2D g_pos; layout(set = 1, binding = 2) uniform sampler2D g_normal; layout(set = 1, binding = 3) uniform sampler2D noise;
layout(location = 0) in vec2 v_uv; layout(location = 0) out float occlusion;
void main() { vec3 p = texture(g_pos, v_uv).xyz; vec3 n = normalize(texture(g_normal, v_uv).xyz); vec3 rv = texture(noise, v_uv * 4.0).xyz; vec3 t = normalize(rv - n * dot(rv, n)); mat3 tbn = mat3(t, cross(n, t), n); float occ = 0.0;
 for (int i = 0; i < KERNEL_SIZE; ++i) { vec3 s = p + tbn * kernel.samples[i].xyz * RADIUS; vec4 off = cam.proj * vec4(s, 1.0); off.xy = off.xy / off.w * 0.5 + 0.5; float d = texture(g_pos, off.xy).z; occ += (d >= s.z + 0.025 ? 1.0 : 0.0) * smoothstep(0.0, 1.0, RADIUS / abs(p.z - d)); }
 occlusion = 1.0 - occ / float(KERNEL_SIZE); }
