#version 450
layout(set = 0, binding = 0) uniform sampler2D ramp; layout(set = 0, binding = 1, std140) uniform Mat { vec4 light_dir; vec4 tint; } mat;
layout(location = 0) in vec3 v_n; layout(location = 0) out vec4 o;
void main() { float ndl = dot(normalize(v_n), normalize(mat.light_dir.xyz)) * 0.5 + 0.5; o = texture(ramp, vec2(ndl, 0.5)) * mat.tint; }
