// toon_ramp.glsl: Lake et al. hard shading [LMHB00], the diffuse term of every toon surface.
// The ramp is an N x 1 texture (not texture1D, which naga's GLSL ES writer cannot express),
// sampled with nearest filtering so N.L falls into hard bands.
layout(set = 1, binding = 1) uniform texture2D toon_ramp_tex;
layout(set = 1, binding = 2) uniform sampler toon_ramp_smp;

/* Ramp colour for unit normal n and unit light vector l: ramp(max(n.l, 0)).
   [LMHB00] uses max(0, N.L) as the 1D texture coordinate of a few-texel ramp. */
vec3 toon_ramp(vec3 n, vec3 l) {
    float u = clamp(dot(n, l), 0.0, 1.0);
    return texture(sampler2D(toon_ramp_tex, toon_ramp_smp), vec2(u, 0.5)).rgb;
}
