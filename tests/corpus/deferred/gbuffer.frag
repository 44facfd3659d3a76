#version 450
layout(set = 1, binding = 1) uniform sampler2D albedo_map;
layout(location = 0) in vec3 v_n; layout(location = 1) in vec2 v_uv; layout(location = 2) flat in uint v_id;
layout(location = 0) out vec4 g_albedo; layout(location = 1) out vec4 g_normal; layout(location = 2) out uint g_id;
void main() { g_albedo = texture(albedo_map, v_uv); g_normal = vec4(normalize(v_n) * 0.5 + 0.5, 1.0); g_id = v_id; }
