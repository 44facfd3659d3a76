// projective_uv_safe.glsl: screen-space texture coordinates of a clip-space position that
// was not clipped by the rasterizer (Diepstraten & Ertl, section 2: the reflection of a
// curved mirror is looked up through the mirrored camera's projection, evaluated per
// fragment). Unlike projective_uv.glsl, whose input is the clip position of the rasterized
// fragment itself (w > 0), such a point can lie on or behind the virtual camera's eye plane
// (w <= 0), e.g. when the viewer is exactly on the reflection plane. (0,0) is the top-left
// texel on every target, the same as gl_FragCoord.

/* clip.xy / w * 0.5 + 0.5 with w = clip.w, where |w| is raised to at least 1e-6 keeping its
   sign (w = 0 and -0 count as positive), and the quotient clip.xy / w is clamped to
   [-1e6, 1e6] so it stays finite.
   Domain: finite clip. For w >= 1e-6 and |clip.xy / w| <= 1e6 the result is exactly
   projective_uv(clip), within 4 ulp of float64 or of what rounding the inputs by one ulp
   makes (uv near 0 cancels in + 0.5). Points at w ~ 0 map far outside [0, 1] and points behind the eye
   (w < 0) to a mirrored position: meaningless but finite; a clamp-to-edge sampler returns
   an edge texel. Never NaN or Inf for finite input. */
vec2 projective_uv_safe(vec4 clip) {
    float w = clip.w >= 0.0 ? max(clip.w, 1e-6) : min(clip.w, -1e-6);
    return clamp(clip.xy / w, vec2(-1e6), vec2(1e6)) * 0.5 + 0.5;
}
