// projective_uv.glsl: screen-space texture coordinates from a clip-space position, the
// "vertex program calculating the texture coordinates that matches for each fragment its
// position in the framebuffer" of Diepstraten & Ertl (section 2, type V). The vertex stage
// passes its clip position on; the fragment stage divides. (0,0) is the top-left texel on
// every target, the same as gl_FragCoord.
#include "projective_uv_safe.glsl"

/* Texture coordinates clip.xy / clip.w * 0.5 + 0.5 of the framebuffer position of clip-space
   point `clip`, the clip position of the rasterized fragment itself.
   Domain: finite clip with clip.w >= 1e-6 (a rasterized fragment has w >= near, and the scene
   format keeps near >= 1e-6) and |clip.xy / clip.w| <= 1e6; there the result is within 4 ulp
   of float64 or of what rounding the inputs by one ulp makes (uv near 0 cancels in + 0.5).
   Outside it the result is projective_uv_safe's (w raised to 1e-6, the quotient clamped to
   +-1e6): finite, never NaN or Inf for finite input. */
vec2 projective_uv(vec4 clip) {
    return projective_uv_safe(clip);
}
