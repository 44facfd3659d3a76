// water_shadow.glsl: the shadow-like reflection of cartoon water (Diepstraten & Ertl,
// section 2, type III): "a 2D displacement texture can be used to shift the texture
// coordinate for each fragment before looking up the value in the mirror texture", and the
// mirrored image only decides between the water colour and a darker tone. The lookups are in
// integer texel coordinates: the same on every target, bit for bit.
#extension GL_EXT_samplerless_texture_functions : require

/* The displacement, in whole framebuffer pixels, at framebuffer pixel `pixel` (>= 0): the
   texel (pixel / cell + scroll) mod size of `tex`, cell = displacement.y pixels per texel
   (clamped to >= 1), scroll = displacement.zw texels (>= 0); its rg hold k/255 standing for
   (2k - 255)/255, times the amplitude displacement.x (whole pixels), truncated toward zero.
   So |offset| <= amplitude on each axis, and amplitude 0 gives exactly (0, 0).
   Domain: pixel and scroll >= 0, 0 <= amplitude <= 2^23 / 255. Integer arithmetic, no NaN. */
ivec2 water_displacement_px(texture2D tex, ivec2 pixel, vec4 displacement) {
    ivec2 size = textureSize(tex, 0);
    int cell = max(int(displacement.y), 1);
    int tx = max(pixel.x, 0) / cell + max(int(displacement.z), 0);
    int ty = max(pixel.y, 0) / cell + max(int(displacement.w), 0);
    ivec2 t = ivec2(tx - (tx / size.x) * size.x, ty - (ty / size.y) * size.y);   // mod, both >= 0
    vec2 rg = texelFetch(tex, t, 0).rg;
    int kx = int(round(rg.x * 255.0));
    int ky = int(round(rg.y * 255.0));
    int amplitude = int(displacement.x);
    return ivec2(((kx + kx - 255) * amplitude) / 255, ((ky + ky - 255) * amplitude) / 255);
}

/* Coverage of the mirror mask (alpha of `mask`) seen at framebuffer pixel `pixel` of a
   framebuffer of `viewport` pixels: the mask may be smaller (a reduced-resolution
   reflection); its texel is pixel * size / viewport, clamped to the texture.
   Domain: viewport >= 1; any pixel (clamped). */
float water_mirror_mask(texture2D mask, ivec2 pixel, ivec2 viewport) {
    ivec2 size = textureSize(mask, 0);
    ivec2 q = clamp(pixel, ivec2(0), viewport - 1) * size / max(viewport, ivec2(1));
    return texelFetch(mask, clamp(q, ivec2(0), size - 1), 0).a;
}

/* The water colour for mirror-mask coverage `mask`: shadow where mask >= 0.5 (a reflected
   object), water elsewhere. A hard choice: the result is exactly one of the two colours.
   Domain: any mask; NaN counts as no reflection. */
vec3 water_shadow_color(float mask, vec3 water_color, vec3 shadow_color) {
    return mask >= 0.5 ? shadow_color : water_color;
}
