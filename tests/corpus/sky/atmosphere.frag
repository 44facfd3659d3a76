#version 450
layout(set = 0, binding = 0, std140) uniform Sun { vec4 dir; vec4 rayleigh; } sun;
layout(location = 0) in vec3 v_dir; layout(location = 0) out vec4 o;
void main() { vec3 d = normalize(v_dir); float mu = dot(d, sun.dir.xyz); float phase = 0.0596831 * (1.0 + mu * mu); o = vec4(sun.rayleigh.rgb * phase * exp(-max(d.y, 0.0) * 4.0) + pow(max(mu, 0.0), 512.0), 1.0); }
