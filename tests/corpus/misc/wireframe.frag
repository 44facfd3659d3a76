#version 450
layout(location = 0) in vec3 v_bary; layout(location = 0) out vec4 o;
void main() { vec3 d = fwidth(v_bary); vec3 a = smoothstep(vec3(0.0), d * 1.5, v_bary); o = vec4(vec3(min(min(a.x, a.y), a.z)), 1.0); }
