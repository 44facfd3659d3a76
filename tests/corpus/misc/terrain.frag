#version 450
layout(set = 1, binding = 1) uniform sampler2D splat; layout(set = 1, binding = 2) uniform sampler2DArray materials;
layout(location = 0) in vec2 v_uv; layout(location = 1) in float v_h; layout(location = 0) out vec4 o;
void main() { vec4 w = texture(splat, v_uv); vec2 t = v_uv * 32.0; o = w.r * texture(materials, vec3(t, 0)) + w.g * texture(materials, vec3(t, 1)) + w.b * texture(materials, vec3(t, 2)) + w.a * texture(materials, vec3(t, 3)); }
