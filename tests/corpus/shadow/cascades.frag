#version 450
layout(set = 0, binding = 0, std140) uniform Cascades { mat4 light_vp[4]; vec4 splits; } csm;
layout(set = 0, binding = 1) uniform sampler2DArray cascade_depth;
layout(location = 0) in vec3 v_world; layout(location = 1) in float v_view_z; layout(location = 0) out vec4 o;
void main() { int c = 0; for (int i = 0; i < 3; ++i) if (v_view_z > csm.splits[i]) c = i + 1; vec4 lp = csm.light_vp[c] * vec4(v_world, 1.0); vec3 p = lp.xyz / lp.w; p.xy = p.xy * 0.5 + 0.5;
 float raw = texture(cascade_depth, vec3(p.xy, float(c))).r; o = vec4(vec3(raw < p.z - 0.001 ? 0.3 : 1.0), 1.0); }
