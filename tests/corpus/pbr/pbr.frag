#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
#include "brdf.glsl"
layout(set = 1, binding = 0) uniform sampler2D base_color; layout(set = 1, binding = 1) uniform sampler2D metal_rough; layout(set = 1, binding = 2) uniform sampler2D normal_map;
layout(set = 2, binding = 0) uniform samplerCube irradiance; layout(set = 2, binding = 1) uniform samplerCube prefiltered; layout(set = 2, binding = 2) uniform sampler2D brdf_lut;
layout(location = 0) in vec3 v_world; layout(location = 1) in vec3 v_n; layout(location = 2) in vec4 v_t; layout(location = 3) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { vec3 b = cross(v_n, v_t.xyz) * v_t.w; vec3 tn = texture(normal_map, v_uv).xyz * 2.0 - 1.0; vec3 n = normalize(mat3(v_t.xyz, b, v_n) * tn);
 vec3 v = normalize(cam.eye.xyz - v_world); vec2 mr = texture(metal_rough, v_uv).bg; vec3 albedo = texture(base_color, v_uv).rgb;
 vec3 f0 = mix(vec3(0.04), albedo, mr.x); float nv = max(dot(n, v), 1e-4); vec3 r = reflect(-v, n);
 vec3 spec = textureLod(prefiltered, r, mr.y * 4.0).rgb; vec2 ab = texture(brdf_lut, vec2(nv, mr.y)).rg;
 vec3 c = albedo * texture(irradiance, n).rgb * (1.0 - mr.x) + spec * (f0 * ab.x + ab.y) + ggx(n, v, normalize(vec3(1.0)), mr.y) * f0; o = vec4(c, 1.0); }
