#version 450
layout(set = 0, binding = 0) uniform sampler2D color; layout(set = 0, binding = 1) uniform sampler2D depth;
layout(set = 0, binding = 2, std140) uniform Dof { vec4 focus_range_near_far; } dof;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { float z = texture(depth, v_uv).r; float coc = clamp(abs(z - dof.focus_range_near_far.x) / dof.focus_range_near_far.y, 0.0, 1.0); o = textureLod(color, v_uv, coc * 4.0); }
