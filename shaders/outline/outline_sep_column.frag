#version 450
// outline_sep_column.frag: the column pass of the exact separable outline search: decides
// from the row pass's candidates and writes the outline mask like outline_dilate.frag.
#extension GL_GOOGLE_include_directive : require
#include "outline_pars.glsl"
#include "outline_search_pars.glsl"
#include "outline_separable.glsl"

layout(location = 0) out vec4 out_mask;

void main() {
    float cover = outline_separable_column(outline_ids, outline_prev, ivec2(gl_FragCoord.xy), OUTLINE_RADIUS);
    out_mask = vec4(outline.color.rgb, cover * outline.color.a);
}
