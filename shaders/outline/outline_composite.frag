#version 450
// outline_composite.frag: blends the outline mask over the shaded image. Draw it with
// blending src-alpha / one-minus-src-alpha into the shaded colour target.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_samplerless_texture_functions : require
#include "outline_pars.glsl"

layout(location = 0) out vec4 out_color;

void main() {
    out_color = texelFetch(outline_mask, ivec2(gl_FragCoord.xy), 0);
}
