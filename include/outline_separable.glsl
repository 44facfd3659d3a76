// outline_separable.glsl: the outline of Diepstraten & Ertl §3 found exactly in two passes of
// 2R + 1 taps instead of one of (2R + 1)^2. Pixel p is an outline pixel when some q of
// another object (id(q) != id(p), id(q) != 0) has |p - q|^2 - w(q)^2 <= 0, w clamped to R.
// Split q - p = (dx, dy): the row pass keeps, for each pixel (x, y), the two best candidates
// of distinct ids along its row, dx^2 - w^2 <= 0; the column pass
// at p, whose id X it knows, takes from each row y + dy the best candidate whose id is not X
// and tests dx^2 - w^2 + dy^2 <= 0. Two of distinct ids always hold the best one that is not
// X, so the result is the exhaustive search's, pixel for pixel.
#extension GL_EXT_samplerless_texture_functions : require

const uint OUTLINE_SEP_ID_BITS = 21u;                      // object ids below 2^21
const uint OUTLINE_SEP_ID_MASK = (1u << OUTLINE_SEP_ID_BITS) - 1u;
const uint OUTLINE_SEP_NONE = 0xFFFFFFFFu;

/* Insert candidate (key k, id i != 0) into the two best of distinct ids (keys, ids; id 0:
   none, key 1). Ties need no rule: the best key among ids other than any X is the same
   whichever of equal keys is kept, and only that key decides. */
void outline_separable_insert(inout ivec2 key, inout uvec2 id, int k, uint i) {
    if (i == id.x) {
        key.x = min(key.x, k);
    } else if (k < key.x) {
        key = ivec2(k, key.x);
        id = uvec2(i, id.x);
    } else if (i == id.y) {
        key.y = min(key.y, k);
    } else if (k < key.y) {
        key.y = k;
        id.y = i;
    }
}

/* A row candidate packed as (-key) << 21 | id: key = dx^2 - w^2 in [-R^2, 0] (R <= 32), id
   below 2^21; OUTLINE_SEP_NONE when there is none (id 0). Domain: as stated (key in
   [-R^2, 0], R <= 32); integer, exact. */
uint outline_separable_pack(int key, uint id) {
    return id == 0u ? OUTLINE_SEP_NONE : (uint(-key) << OUTLINE_SEP_ID_BITS) | (id & OUTLINE_SEP_ID_MASK);
}

/* The row pass at pixel p: the two best candidates of distinct ids among the pixels
   (p.x + dx, p.y), |dx| <= radius, inside the image, with dx^2 - w^2 <= 0. */
uvec2 outline_separable_row(utexture2D ids, ivec2 p, int radius) {
    int last = textureSize(ids, 0).x - 1;
    ivec2 key = ivec2(1);
    uvec2 id = uvec2(0u);
    for (int dx = -radius; dx <= radius; ++dx) {
        int x = p.x + dx;
        if (x < 0 || x > last) {
            continue;
        }
        uvec2 texel = texelFetch(ids, ivec2(x, p.y), 0).xy;
        int w = min(int(texel.y), radius);
        int k = dx * dx - w * w;
        if (texel.x != 0u && k <= 0) {
            outline_separable_insert(key, id, k, texel.x);
        }
    }
    return uvec2(outline_separable_pack(key.x, id.x), outline_separable_pack(key.y, id.y));
}

/* The column pass at pixel p: 1.0 if p is an outline pixel, else 0.0, from the row pass's
   texture `rows` at (p.x, p.y + dy), |dy| <= radius, inside the image. */
float outline_separable_column(utexture2D ids, utexture2D rows, ivec2 p, int radius) {
    uint self_id = texelFetch(ids, p, 0).x & OUTLINE_SEP_ID_MASK;
    int last = textureSize(rows, 0).y - 1;
    float cover = 0.0;
    for (int dy = -radius; dy <= radius; ++dy) {
        int y = p.y + dy;
        if (y < 0 || y > last) {
            continue;
        }
        uvec2 c = texelFetch(rows, ivec2(p.x, y), 0).xy;
        uint pick = (c.x != OUTLINE_SEP_NONE && (c.x & OUTLINE_SEP_ID_MASK) != self_id) ? c.x : c.y;
        if (pick != OUTLINE_SEP_NONE && (pick & OUTLINE_SEP_ID_MASK) != self_id
                && dy * dy <= int(pick >> OUTLINE_SEP_ID_BITS)) {
            cover = 1.0;
        }
    }
    return cover;
}
