#version 450
// mirror.frag: planar reflector. The reflection is the scene rendered from the mirrored
// camera, looked up at this fragment's framebuffer position. MIRROR_HIGHLIGHT adds the
// streak texture (type I, perfect mirror); without it the reflection is mixed with the
// surface colour by the reflectivity (type II, partial reflector).
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "mirror_pars.glsl"
#include "projective_uv.glsl"
#include "mirror_streak.glsl"
#include "outline_gbuffer.glsl"

layout(location = 0) in vec4 v_clip;
layout(location = 1) in vec2 v_uv;

layout(location = 0) out vec4 out_color;
#if MIRROR_OUTLINE
layout(location = 1) out uvec2 out_id_width;
#endif

void main() {
    vec3 reflected = texture(sampler2D(mirror_reflection_tex, mirror_reflection_smp), projective_uv(v_clip)).rgb;
    vec3 color = mix(object.color.rgb, reflected, mirror.surface.x);
#if MIRROR_HIGHLIGHT
    vec2 st = v_uv + mirror_streak_offset(frame.camera_pos.xyz, mirror.center, mirror.axis_u, mirror.axis_v, mirror.highlight.a);
    float streak = texture(sampler2D(mirror_streak_tex, mirror_streak_smp), st).r;
    color = mix(color, mirror.highlight.rgb, streak);
#endif
    out_color = vec4(color, 1.0);
#if MIRROR_OUTLINE
    out_id_width = outline_gbuffer_texel(object.outline.x, object.outline.y);
#endif
}
