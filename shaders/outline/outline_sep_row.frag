#version 450
// outline_sep_row.frag: the row pass of the exact separable outline search: the two best
// candidates of distinct ids along this pixel's row, packed (rg32uint).
#extension GL_GOOGLE_include_directive : require
#include "outline_pars.glsl"
#include "outline_search_pars.glsl"
#include "outline_separable.glsl"

layout(location = 0) out uvec2 out_candidates;

void main() {
    out_candidates = outline_separable_row(outline_ids, ivec2(gl_FragCoord.xy), OUTLINE_RADIUS);
}
