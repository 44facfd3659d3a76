#version 450
// reflect_transmit.frag: partially reflecting and transparent surface (Diepstraten & Ertl,
// section 2, type V). The reflection and the transmission (both rendered offscreen this
// frame) are looked up in screen space and blended by importance and intensity; a curved
// surface adds the N.V curvature highlight of type I curved on top.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "reflect_transmit_pars.glsl"
#include "projective_uv.glsl"
#include "reflect_transmit_blend.glsl"
#include "curvature_highlight.glsl"
#include "outline_gbuffer.glsl"

layout(location = 0) in vec4 v_clip;
#if RT_CURVED
layout(location = 1) in vec4 v_reflect_clip;
layout(location = 2) in vec3 v_world;
layout(location = 3) in vec3 v_normal;
#endif

layout(location = 0) out vec4 out_color;
#if RT_OUTLINE
layout(location = 1) out uvec2 out_id_width;
#endif

void main() {
    vec2 screen = projective_uv(v_clip);
#if RT_CURVED
    vec2 mirrored = projective_uv_safe(v_reflect_clip);
#else
    vec2 mirrored = screen;
#endif
    vec3 reflection = texture(sampler2D(rt_reflection_tex, rt_screen_smp), mirrored).rgb;
    vec3 transmission = texture(sampler2D(rt_transmission_tex, rt_screen_smp), screen).rgb;
    vec3 color = reflect_transmit_blend(reflection, transmission, rt.weights.rgb, rt.weights.a, rt.blend);
#if RT_CURVED
    float t = curvature_highlight_coord(v_normal, frame.camera_pos.xyz - v_world, rt.highlight.a);
    float highlight = texture(sampler2D(rt_highlight_tex, rt_highlight_smp), vec2(t, 0.5)).r;
    color = mix(color, rt.highlight.rgb, highlight);
#endif
    out_color = vec4(color, 1.0);
#if RT_OUTLINE
    out_id_width = outline_gbuffer_texel(object.outline.x, object.outline.y);
#endif
}
