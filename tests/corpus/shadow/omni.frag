#version 450
layout(set = 0, binding = 1) uniform samplerCubeShadow cube_shadow;
layout(set = 0, binding = 2, std140) uniform Point { vec4 pos_far; } pt;
layout(location = 0) in vec3 v_world; layout(location = 0) out vec4 o;
void main() { vec3 d = v_world - pt.pos_far.xyz; float ref = length(d) / pt.pos_far.w; o = vec4(vec3(texture(cube_shadow, vec4(d, ref))), 1.0); }
