#version 450
// outline_dilate.frag: dilates the outline G-buffer into an outline mask (rgb colour, a coverage).
#extension GL_GOOGLE_include_directive : require
#include "outline_pars.glsl"
#include "outline_dilate.glsl"

layout(location = 0) out vec4 out_mask;

void main() {
    float cover = outline_coverage(outline_ids, ivec2(gl_FragCoord.xy));
    out_mask = vec4(outline.color.rgb, cover * outline.color.a);
}
