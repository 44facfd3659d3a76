#version 450
layout(set = 0, binding = 0) uniform samplerCube env;
layout(push_constant) uniform P { float roughness; uint samples; } pc;
layout(location = 0) in vec3 v_dir; layout(location = 0) out vec4 o;
float vdc(uint b) { b = (b << 16u) | (b >> 16u); b = ((b & 0x55555555u) << 1u) | ((b & 0xAAAAAAAAu) >> 1u); b = ((b & 0x33333333u) << 2u) | ((b & 0xCCCCCCCCu) >> 2u); b = ((b & 0x0F0F0F0Fu) << 4u) | ((b & 0xF0F0F0F0u) >> 4u); b = ((b & 0x00FF00FFu) << 8u) | ((b & 0xFF00FF00u) >> 8u); return float(b) * 2.3283064365386963e-10; }
void main() { vec3 n = normalize(v_dir); vec3 acc = vec3(0.0); for (uint i = 0u; i < pc.samples; ++i) { vec2 xi = vec2(float(i) / float(pc.samples), vdc(i)); acc += textureLod(env, normalize(n + vec3(xi, 0.0) * pc.roughness), pc.roughness * 5.0).rgb; } o = vec4(acc / float(max(pc.samples, 1u)), 1.0); }
