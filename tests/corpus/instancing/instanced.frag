#version 450
layout(set = 1, binding = 0) uniform sampler2DArray layers;
layout(location = 0) in vec3 v_n; layout(location = 1) flat in uint v_layer; layout(location = 0) out vec4 o;
void main() { o = texture(layers, vec3(v_n.xy * 0.5 + 0.5, float(v_layer))); }
