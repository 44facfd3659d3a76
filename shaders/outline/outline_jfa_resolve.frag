#version 450
// outline_jfa_resolve.frag: the last jump-flooding step of the outline search, which also
// decides: writes the outline mask (rgb colour, a coverage) like outline_dilate.frag.
#extension GL_GOOGLE_include_directive : require
#include "outline_pars.glsl"
#include "outline_search_pars.glsl"
#include "outline_jfa.glsl"

layout(location = 0) out vec4 out_mask;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    OutlineCandidates b = outline_jfa_step(outline_ids, outline_prev, p, outline_search.search.x, outline_search.search.y != 0, outline_search.search.z);
    float cover = outline_candidates_coverage(b, texelFetch(outline_ids, p, 0).x);
    out_mask = vec4(outline.color.rgb, cover * outline.color.a);
}
