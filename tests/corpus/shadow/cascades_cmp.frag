#version 450
layout(set = 0, binding = 2) uniform sampler2DArrayShadow cascade_shadow;
layout(location = 0) in vec3 v_light; layout(location = 1) flat in int v_cascade; layout(location = 0) out vec4 o;
void main() { o = vec4(vec3(texture(cascade_shadow, vec4(v_light.xy, float(v_cascade), v_light.z))), 1.0); }
