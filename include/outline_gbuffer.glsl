// outline_gbuffer.glsl: the outline G-buffer of Diepstraten & Ertl §3 [ST90]: every surface
// that takes part in outlining writes (object id, desired outline width in pixels) to an
// rg32uint render target at location 1. Id 0 is the background (the target's clear value).

/* The G-buffer texel for one fragment. Domain: any id and width; integer, exact. */
uvec2 outline_gbuffer_texel(uint object_id, uint width_px) {
    return uvec2(object_id, width_px);
}
