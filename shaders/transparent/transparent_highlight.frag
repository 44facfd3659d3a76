#version 450
// transparent_highlight.frag: the binary highlight of a completely transparent surface (type IV).
// Blended with MAX over the finished frame (depth test on, no depth write): black texels
// leave the frame buffer untouched, only the white streaks are drawn. The streaks move with
// the viewer as on a planar perfect mirror (type I).
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "transparent_pars.glsl"
#include "mirror_streak.glsl"

layout(location = 0) in vec2 v_uv;

layout(location = 0) out vec4 out_color;

void main() {
    vec2 st = v_uv + mirror_streak_offset(frame.camera_pos.xyz, transparent.center, transparent.axis_u, transparent.axis_v, transparent.highlight.a);
    float streak = texture(sampler2D(transparent_streak_tex, transparent_streak_smp), st).r;
    out_color = vec4(transparent.highlight.rgb * streak, 0.0);
}
