#version 450
layout(set = 0, binding = 0, std140) uniform Light { mat4 light_vp[4]; } light;
layout(push_constant) uniform P { mat4 model; int cascade; } pc;
layout(location = 0) in vec3 pos;
void main() { gl_Position = light.light_vp[pc.cascade] * pc.model * vec4(pos, 1.0); }
