// water_shadow.glsl: the cartoon water surface of Diepstraten & Ertl, section 2, type III.
// Water "acts like a shadow rather than a reflector": the mirrored scene (rendered without
// outlines beforehand into a texture) is only a mask, shifted per fragment by a 2D
// displacement texture so the shadow reflection looks wavy, and each water pixel takes one
// of two flat colours.

/* Displacement texture coordinate of the world-space point with horizontal position
   world_xz: world_xz * displacement.y + displacement.zw (y: repeats per world unit,
   zw: scroll offset in texture units).
   Domain: finite inputs; the result is finite (large values only lose precision, which a
   repeat sampler wraps). */
vec2 water_displacement_coord(vec2 world_xz, vec4 displacement) {
    return world_xz * displacement.y + displacement.zw;
}

/* Texture coordinate offset of the mirror-mask lookup from a displacement texel rg
   (0..1 standing for -1..1): (rg * 2 - 1) * displacement.x * texel, with displacement.x the
   amplitude in pixels and texel = (1/width, 1/height) of the framebuffer, so the shift is
   at most displacement.x pixels along each axis.
   Domain: rg in [0, 1] (values outside are clamped to it), finite amplitude and texel.
   Amplitude 0 returns exactly (0, 0) whatever rg and texel are (even Inf or NaN), so the
   lookup is then exactly the undisplaced projective coordinate. Never NaN or Inf otherwise. */
vec2 water_displacement_offset(vec2 rg, float amplitude, vec2 texel) {
    vec2 d = (clamp(rg, 0.0, 1.0) * 2.0 - 1.0) * (amplitude * texel);
    return amplitude == 0.0 ? vec2(0.0) : d;
}

/* The water colour for mirror-mask coverage `mask` (the alpha of the reflection texture):
   shadow where mask >= 0.5 (a reflected object), water elsewhere. A hard choice: the result
   is exactly one of the two colours. Domain: any mask; NaN counts as no reflection. */
vec3 water_shadow_color(float mask, vec3 water_color, vec3 shadow_color) {
    return mask >= 0.5 ? shadow_color : water_color;
}
