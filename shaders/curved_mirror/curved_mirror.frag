#version 450
// curved_mirror.frag: curved reflector. The reflection is the scene rendered from the
// mirrored wide-angle camera, looked up at the surface point's projection onto the
// reflection plane, mixed with the surface colour by the reflectivity (1: type I perfect
// mirror, < 1: type II partial reflector); an N.V ramp highlight on top shows the curvature.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "curved_mirror_pars.glsl"
#include "projective_uv_safe.glsl"
#include "curvature_highlight.glsl"
#include "outline_gbuffer.glsl"

layout(location = 0) in vec4 v_reflect_clip;
layout(location = 1) in vec3 v_world;
layout(location = 2) in vec3 v_normal;

layout(location = 0) out vec4 out_color;
#if CURVED_MIRROR_OUTLINE
layout(location = 1) out uvec2 out_id_width;
#endif

void main() {
    vec3 reflected = texture(sampler2D(curved_reflection_tex, curved_reflection_smp), projective_uv_safe(v_reflect_clip)).rgb;
    vec3 color = mix(object.color.rgb, reflected, curved.surface.x);
    float t = curvature_highlight_coord(v_normal, frame.camera_pos.xyz - v_world, curved.highlight.a);
    float highlight = texture(sampler2D(curved_highlight_tex, curved_highlight_smp), vec2(t, 0.5)).r;
    color = mix(color, curved.highlight.rgb, highlight);
    out_color = vec4(color, 1.0);
#if CURVED_MIRROR_OUTLINE
    out_id_width = outline_gbuffer_texel(object.outline.x, object.outline.y);
#endif
}
