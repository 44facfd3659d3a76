// outline_dilate.glsl: the dilation filter of Diepstraten & Ertl §3 over the outline G-buffer.
// An object's outline is its id mask dilated by its own width: pixel p is an outline pixel
// when some pixel q within radius width(q) (Euclidean, in pixels) belongs to another object
// (id(q) != id(p), id(q) != 0). So outlines lie around silhouettes, on whatever is next to
// the object, and an edge between two objects carries the outlines of both.
// OUTLINE_RADIUS (a #define) bounds the search: widths above it are clamped to it.
#extension GL_EXT_samplerless_texture_functions : require

/* 1.0 if pixel p of the G-buffer ids is an outline pixel, else 0.0. Domain: p inside the
   texture; integer arithmetic, exactly 0.0 or 1.0 on every target. */
float outline_coverage(utexture2D ids, ivec2 p) {
    ivec2 last = textureSize(ids, 0) - ivec2(1);
    uint self_id = texelFetch(ids, p, 0).x;
    float cover = 0.0;
    for (int dy = -OUTLINE_RADIUS; dy <= OUTLINE_RADIUS; ++dy) {
        for (int dx = -OUTLINE_RADIUS; dx <= OUTLINE_RADIUS; ++dx) {
            ivec2 q = clamp(p + ivec2(dx, dy), ivec2(0), last);
            uvec2 texel = texelFetch(ids, q, 0).xy;
            int width = min(int(texel.y), OUTLINE_RADIUS);
            if (texel.x != self_id && texel.x != 0u && dx * dx + dy * dy <= width * width) {
                cover = 1.0;
            }
        }
    }
    return cover;
}
