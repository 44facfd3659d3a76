// outline_candidates.glsl: the two best candidate seeds of distinct object ids for one
// pixel of the outline search (Diepstraten & Ertl §3: pixel p is an outline pixel when some
// pixel q of another object, id(q) != id(p), id(q) != 0, lies within width(q)). Candidates
// are ranked by the power distance |p - q|^2 - width(q)^2, an integer, so every target ranks
// them alike; ties go to the smaller id, then the smaller packed position. Keeping two of
// distinct ids is enough to answer "the best candidate whose id is not X" for any one X.

const uint OUTLINE_CAND_NONE = 0xFFFFFFFFu;   // no candidate

/* A position packed as x | y << 16 (0 <= x, y < 65536), and back. */
uint outline_candidates_pack(ivec2 q) {
    return uint(q.x) | (uint(q.y) << 16);
}
ivec2 outline_candidates_unpack(uint s) {
    return ivec2(int(s & 0xFFFFu), int(s >> 16));
}

/* The two best candidates of distinct ids: (power distance, id, packed position) each.
   Ordered by distance, then id, then position: a total order, the same on every target. */
struct OutlineCandidates {
    ivec2 key;   // power distances of the first and second (a large value when none)
    uvec2 id;    // their object ids (0 when none)
    uvec2 pos;   // their packed positions (OUTLINE_CAND_NONE when none)
};

const int OUTLINE_CAND_FAR = 0x7FFFFFFF;

OutlineCandidates outline_candidates_empty() {
    return OutlineCandidates(ivec2(OUTLINE_CAND_FAR), uvec2(0u), uvec2(OUTLINE_CAND_NONE));
}

bool outline_candidates_before(int ka, uint ia, uint pa, int kb, uint ib, uint pb) {
    return ka < kb || (ka == kb && (ia < ib || (ia == ib && pa < pb)));
}

/* Insert candidate (k, i, s) keeping the two best of distinct ids. Domain: any values;
   integer comparisons, exact on every target. */
OutlineCandidates outline_candidates_insert(OutlineCandidates b, int k, uint i, uint s) {
    if (i == b.id.x && b.pos.x != OUTLINE_CAND_NONE) {
        if (outline_candidates_before(k, i, s, b.key.x, b.id.x, b.pos.x)) {
            b.key.x = k; b.pos.x = s;
        }
    } else if (i == b.id.y && b.pos.y != OUTLINE_CAND_NONE) {
        if (outline_candidates_before(k, i, s, b.key.y, b.id.y, b.pos.y)) {
            b.key.y = k; b.pos.y = s;
            if (outline_candidates_before(b.key.y, b.id.y, b.pos.y, b.key.x, b.id.x, b.pos.x)) {
                b = OutlineCandidates(b.key.yx, b.id.yx, b.pos.yx);
            }
        }
    } else if (outline_candidates_before(k, i, s, b.key.x, b.id.x, b.pos.x)) {
        b = OutlineCandidates(ivec2(k, b.key.x), uvec2(i, b.id.x), uvec2(s, b.pos.x));
    } else if (outline_candidates_before(k, i, s, b.key.y, b.id.y, b.pos.y)) {
        b.key.y = k; b.id.y = i; b.pos.y = s;
    }
    return b;
}

/* 1.0 if the best candidate of `b` whose id is not `self_id` has a power distance <= 0
   (lies within its width), else 0.0. Domain: any candidates; exactly 0.0 or 1.0. */
float outline_candidates_coverage(OutlineCandidates b, uint self_id) {
    int k = b.id.x != self_id ? b.key.x : b.key.y;
    uint s = b.id.x != self_id ? b.pos.x : b.pos.y;
    return (s != OUTLINE_CAND_NONE && k <= 0) ? 1.0 : 0.0;
}
