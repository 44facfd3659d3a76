#version 450
layout(input_attachment_index = 0, set = 0, binding = 1) uniform subpassInput g_albedo;
layout(location = 0) out vec4 o;
void main() { o = subpassLoad(g_albedo) * 0.25; }
