#version 450
layout(location = 0) in vec3 v_n; layout(location = 0) out vec4 o;
void main() { o = vec4(vec3(max(dot(normalize(v_n), normalize(vec3(0.3, 1.0, 0.5))), 0.1)), 1.0); }
