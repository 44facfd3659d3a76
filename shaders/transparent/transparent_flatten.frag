#version 450
// transparent_flatten.frag: the objects behind the glass painted in one colour (type IV option).
// Drawn over the finished opaque frame without a depth attachment: it reads the opaque
// scene's depth at its own pixel instead, so it is discarded where the glass is hidden (the
// scene is nearer) and where nothing lies behind it (background), and elsewhere paints the
// flat colour where the distance weight of what lies behind beats the pixel's screen tone.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "transparent_pars.glsl"
#include "transparent_flatten.glsl"

layout(location = 0) out vec4 out_color;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float behind = texelFetch(transparent_depth_tex, pixel, 0).r;
    if (!(behind > gl_FragCoord.z && behind < 1.0)) {
        discard;
    }
    float weight = transparent_flatten_weight(transparent.inv_view_proj, frame.camera_pos.xyz,
                                        gl_FragCoord.xy * frame.viewport.zw, behind, transparent.fade.xy);
    if (!(weight > transparent_screen_tone(pixel))) {
        discard;
    }
    out_color = vec4(transparent.flatten.rgb, 1.0);
}
