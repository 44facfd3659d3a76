#version 450
// water.frag: cartoon water (Diepstraten & Ertl, section 2, type III). The mirrored scene's
// mask, looked up at this fragment's pixel shifted by the displacement texture, chooses
// between the water colour and the shadow tone: the reflection acts like a shadow.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "water_pars.glsl"
#include "water_shadow.glsl"
#include "outline_gbuffer.glsl"

layout(location = 0) out vec4 out_color;
#if WATER_OUTLINE
layout(location = 1) out uvec2 out_id_width;
#endif

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    ivec2 offset = water_displacement_px(water_displacement_tex, pixel, water.displacement);
    float mask = water_mirror_mask(water_reflection_tex, pixel + offset, ivec2(frame.viewport.xy));
    out_color = vec4(water_shadow_color(mask, water.water_color.rgb, water.shadow_color.rgb), 1.0);
#if WATER_OUTLINE
    out_id_width = outline_gbuffer_texel(object.outline.x, object.outline.y);
#endif
}
