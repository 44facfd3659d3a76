#version 450
layout(set = 0, binding = 0) uniform samplerCube env;
layout(location = 0) in vec3 v_dir; layout(location = 0) out vec4 o;
void main() { vec3 n = normalize(v_dir); vec3 up = abs(n.y) < 0.99 ? vec3(0, 1, 0) : vec3(1, 0, 0); vec3 r = normalize(cross(up, n)); up = cross(n, r); vec3 acc = vec3(0.0); float cnt = 0.0;
 for (float phi = 0.0; phi < 6.283; phi += 0.5) for (float th = 0.0; th < 1.57; th += 0.25) { vec3 t = vec3(sin(th) * cos(phi), sin(th) * sin(phi), cos(th)); acc += texture(env, t.x * r + t.y * up + t.z * n).rgb * cos(th) * sin(th); cnt += 1.0; }
 o = vec4(3.14159 * acc / cnt, 1.0); }
