// outline_jfa.glsl: the outline of Diepstraten & Ertl §3 found by jump flooding (Rong & Tan
// 2006) instead of a (2r+1)^2 search: about log2 passes of 9 taps (steps: techniques/outline.py jfa_steps), each pixel keeping the two best
// candidates of distinct ids (outline_candidates.glsl; the power diagram's cells are convex,
// which jump flooding needs). Approximate: a candidate can be lost where a neighbour's two
// best are both nearer to it than to this pixel (measured: docs/figures/outline.md). Widths
// are clamped to the radius R given, as the exact search clamps them.
#extension GL_EXT_samplerless_texture_functions : require
#include "outline_candidates.glsl"

/* Consider seed position s (packed; NONE is skipped) for pixel p: its id and width from the
   G-buffer `ids`, width clamped to `radius`. Domain: p inside the texture, radius >= 0;
   integer arithmetic, exact on every target. */
OutlineCandidates outline_jfa_consider(OutlineCandidates b, utexture2D ids, ivec2 p, uint s, int radius) {
    if (s == OUTLINE_CAND_NONE) {
        return b;
    }
    ivec2 q = outline_candidates_unpack(s);
    uvec2 texel = texelFetch(ids, q, 0).xy;
    if (texel.x == 0u) {
        return b;
    }
    ivec2 d = q - p;
    int w = min(int(texel.y), radius);
    return outline_candidates_insert(b, d.x * d.x + d.y * d.y - w * w, texel.x, s);
}

/* One jump-flooding step at pixel p: the candidates of p and of its 8 neighbours at
   distance `step` (inside the image). In the first step (`first`) the candidates of a pixel
   are the pixel itself (a seed when its id is not 0); later ones read the previous step's
   texture `prev` (rg32uint: the two packed positions). */
OutlineCandidates outline_jfa_step(utexture2D ids, utexture2D prev, ivec2 p, int step, bool first, int radius) {
    ivec2 size = textureSize(ids, 0);
    OutlineCandidates b = outline_candidates_empty();
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            ivec2 q = p + ivec2(dx, dy) * step;
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, size))) {
                continue;
            }
            if (first) {
                b = outline_jfa_consider(b, ids, p, outline_candidates_pack(q), radius);
            } else {
                uvec2 s = texelFetch(prev, q, 0).xy;
                b = outline_jfa_consider(b, ids, p, s.x, radius);
                b = outline_jfa_consider(b, ids, p, s.y, radius);
            }
        }
    }
    return b;
}
