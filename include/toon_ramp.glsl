// toon_ramp.glsl: Lake et al. hard shading [LMHB00], the diffuse term of every toon surface.
// The ramp is an N x 1 texture (not texture1D, which naga's GLSL ES writer cannot express),
// sampled with nearest filtering so N.L falls into hard bands.
layout(set = 1, binding = 1) uniform texture2D toon_ramp_tex;
layout(set = 1, binding = 2) uniform sampler toon_ramp_smp;

/* Ramp colour for unit normal n and unit light vector l: ramp(max(n.l, 0)).
   [LMHB00] uses max(0, N.L) as the 1D texture coordinate of a few-texel ramp.
   Domain: finite n and l of length <= 1. The texel is the one float64 N.L selects, except
   where N.L lies within the rounding of the dot product (a few ulp) of a texel edge: there
   either neighbour. Any finite input gives a ramp texel (u is clamped to [0, 1]; a NaN u
   from overflowing inputs clamps to 0 on the runtimes measured), never NaN. */
vec3 toon_ramp(vec3 n, vec3 l) {
    float u = clamp(dot(n, l), 0.0, 1.0);
    return texture(sampler2D(toon_ramp_tex, toon_ramp_smp), vec2(u, 0.5)).rgb;
}
