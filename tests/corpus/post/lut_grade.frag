#version 450
layout(set = 0, binding = 0) uniform sampler2D ldr; layout(set = 0, binding = 1) uniform sampler3D lut;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { vec3 c = texture(ldr, v_uv).rgb; o = vec4(texture(lut, c * (31.0 / 32.0) + 0.5 / 32.0).rgb, 1.0); }
