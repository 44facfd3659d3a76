#version 450
// outline_jfa_step.frag: one jump-flooding step of the outline search (not the last): the
// two best candidate seeds of distinct ids for this pixel, as packed positions.
#extension GL_GOOGLE_include_directive : require
#include "outline_pars.glsl"
#include "outline_search_pars.glsl"
#include "outline_jfa.glsl"

layout(location = 0) out uvec2 out_candidates;

void main() {
    OutlineCandidates b = outline_jfa_step(outline_ids, outline_prev, ivec2(gl_FragCoord.xy), outline_search.search.x,
                                        outline_search.search.y != 0, outline_search.search.z);
    out_candidates = b.pos;
}
