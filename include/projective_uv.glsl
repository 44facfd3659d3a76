// projective_uv.glsl: screen-space texture coordinates from a clip-space position, the
// "vertex program calculating the texture coordinates that matches for each fragment its
// position in the framebuffer" of Diepstraten & Ertl (section 2, type V). The vertex stage
// passes its clip position on; the fragment stage divides. (0,0) is the top-left texel on
// every target, the same as gl_FragCoord.

/* Texture coordinates of the framebuffer position of clip-space point `clip`. */
vec2 projective_uv(vec4 clip) {
    return clip.xy / clip.w * 0.5 + 0.5;
}
