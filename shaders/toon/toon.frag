#version 450
// toon.frag: Lake et al. hard shading; with TOON_OUTLINE also writes the outline G-buffer.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "toon_ramp.glsl"
#include "outline_gbuffer.glsl"

layout(location = 0) in vec3 v_normal;

layout(location = 0) out vec4 out_color;
#if TOON_OUTLINE
layout(location = 1) out uvec2 out_id_width;
#endif

void main() {
    vec3 shade = toon_ramp(normalize(v_normal), frame.light_dir.xyz);
    out_color = vec4(object.color.rgb * frame.light_color.rgb * shade, 1.0);
#if TOON_OUTLINE
    out_id_width = outline_gbuffer_texel(object.outline.x, object.outline.y);
#endif
}
