// transparent_flatten.glsl: details of what lies behind a completely transparent surface are
// "blended out by painting them in a single color. Thus only providing a feeling of the
// shape of the object" (Diepstraten & Ertl, section 2, type IV). With a near and a far
// distance, objects up to `near` are drawn as usual and from `far` on in the single colour,
// blended between (Figure 1: far-away details behind the shield fade out). The blend is a
// screen tone: a pixel takes the flat colour when the weight exceeds its threshold in a 4 x 4
// ordered-dither (Bayer) matrix, 16 levels. An alpha blend would round differently on the
// GL-backed runtimes (measured: a few pixels off by one level per frame); the tone is exact.

/* Blend weight of the flat colour for a scene point seen through the glass: the point is
   found from its window position `uv` (0..1, (0, 0) the top-left corner, as gl_FragCoord /
   viewport) and depth-buffer value `depth` (0..1) through `inv_view_proj` (clip -> world);
   d = its distance from `eye`; the weight is clamp((d - fade.x) / (fade.y - fade.x), 0, 1),
   and a step at fade.x when fade.y <= fade.x.
   Domain: finite inputs, depth in [0, 1). A homogeneous w of 0 (the point at infinity) counts
   as infinitely far: weight 1. Always in [0, 1], never NaN. Unprojecting a depth value is
   ill-conditioned (the relative error of d grows with d / near), so the bound is 4 ulp of 1
   beyond what rounding the inputs by one ulp makes (docs/figures/math.md). */
float transparent_flatten_weight(mat4 inv_view_proj, vec3 eye, vec2 uv, float depth, vec2 fade) {
    vec4 p = inv_view_proj * vec4(uv * 2.0 - 1.0, depth, 1.0);
    if (!(abs(p.w) > 1e-30)) {
        return 1.0;
    }
    float d = length(p.xyz / p.w - eye);
    float span = fade.y - fade.x;
    if (!(span > 0.0)) {
        return d >= fade.x ? 1.0 : 0.0;
    }
    return clamp((d - fade.x) / span, 0.0, 1.0);
}

/* Threshold of framebuffer pixel `pixel` (>= 0) in the 4 x 4 Bayer matrix: (b + 0.5) / 16,
   b in 0..15, so a weight w paints round(16 w) of every 16 pixels (w = 0: none, w = 1: all).
   Integer arithmetic, the same on every target. */
float transparent_screen_tone(ivec2 pixel) {
    int x = pixel.x & 3;
    int y = pixel.y & 3;
    int xy = x ^ y;
    // bit-interleave of (x ^ y, y), most significant first: the classic 4 x 4 Bayer index
    int b = ((xy & 1) << 3) | ((y & 1) << 2) | ((xy & 2) >> 0) | ((y & 2) >> 1);
    return (float(b) + 0.5) / 16.0;
}
