#version 450
// water.frag: cartoon water (type III). The mirrored scene's mask, looked up at this
// fragment's framebuffer position shifted by the displacement texture, acts like a shadow:
// the pixel is the shadow colour where a reflected object is seen, the water colour elsewhere.
// The fragment's own clip position has w > 0 (it was rasterized), so projective_uv is safe.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "water_pars.glsl"
#include "projective_uv.glsl"
#include "water_shadow.glsl"
#include "outline_gbuffer.glsl"

layout(location = 0) in vec4 v_clip;
layout(location = 1) in vec3 v_world;

layout(location = 0) out vec4 out_color;
#if WATER_OUTLINE
layout(location = 1) out uvec2 out_id_width;
#endif

void main() {
    vec2 uv = projective_uv(v_clip);
    vec2 rg = texture(sampler2D(water_displacement_tex, water_displacement_smp), water_displacement_coord(v_world.xz, water.displacement)).rg;
    vec2 offset = water_displacement_offset(rg, water.displacement.x, frame.viewport.zw);
    float mask = texture(sampler2D(water_reflection_tex, water_reflection_smp), uv + offset).a;
    out_color = vec4(water_shadow_color(mask, water.water_color.rgb, water.shadow_color.rgb), 1.0);
#if WATER_OUTLINE
    out_id_width = outline_gbuffer_texel(object.outline.x, object.outline.y);
#endif
}
