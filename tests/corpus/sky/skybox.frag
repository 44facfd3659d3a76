#version 450
layout(set = 1, binding = 0) uniform samplerCube sky;
layout(location = 0) in vec3 v_dir; layout(location = 0) out vec4 o;
void main() { o = texture(sky, v_dir); }
