#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(set = 1, binding = 0) uniform sampler2D depth; layout(set = 1, binding = 1) uniform sampler2D decal;
layout(set = 1, binding = 2, std140) uniform Decal { mat4 inv_box; mat4 inv_view_proj; } dc;
layout(location = 0) out vec4 o;
void main() { vec2 uv = gl_FragCoord.xy / cam.viewport.xy; vec4 w = dc.inv_view_proj * vec4(uv * 2.0 - 1.0, texture(depth, uv).r, 1.0); vec3 local = (dc.inv_box * vec4(w.xyz / w.w, 1.0)).xyz; if (any(greaterThan(abs(local), vec3(0.5)))) discard; o = texture(decal, local.xz + 0.5); }
