// reflect_transmit_blend.glsl: the blend of a partially reflecting and transparent surface
// (Diepstraten & Ertl, section 2, type V). The importance of the two parts is semantic (set
// per surface); the intensity of each is a weighted sum of R, G and B with constant weights
// (the paper prints I = 0.59 R + 0.3 G + 0.11 B; Rec. 601 is 0.299, 0.587, 0.114). If the
// intensities differ by more than a threshold, only the important part is drawn; otherwise
// the important colour is darkened or lightened by the other part's intensity:
//   important * k_sub * i_other   when i_other <= t,
//   important * k_add * i_other   when i_other >  t.

/* Intensity of `c` with `weights`: w.r * c.r + w.g * c.g + w.b * c.b.
   Domain: c and weights in [0, 1]; there within 4 ulp of float64 (1 measured). Finite for
   finite inputs up to 1e19 (the products may overflow beyond). */
float reflect_transmit_intensity(vec3 c, vec3 weights) {
    return weights.r * c.r + weights.g * c.g + weights.b * c.b;
}

/* The paper's output colour, clamped to [0, 1]. `reflection_important` >= 0.5: the
   reflection is the important part, else the transmission; blend = (threshold, t, k_sub,
   k_add). The product is evaluated as important * (k * i_other).
   Domain: colours in [0, 1], finite weights and blend (|blend| <= 10): within 4 ulp of
   float64 except within the rounding of i_r - i_t and i_other (about 1e-7) of a threshold,
   where either branch is right (see docs/figures/math.md). Where |i_r - i_t| <= threshold and
   the other part is dark (i_other -> 0) the result goes to black whatever k is, and the
   "lightening" branch darkens whenever k_add * i_other < 1. Never NaN for finite inputs. */
vec3 reflect_transmit_blend(vec3 reflection, vec3 transmission, vec3 weights, float reflection_important, vec4 blend) {
    float i_r = reflect_transmit_intensity(reflection, weights);
    float i_t = reflect_transmit_intensity(transmission, weights);
    bool refl = reflection_important >= 0.5;
    vec3 important = refl ? reflection : transmission;
    float i_other = refl ? i_t : i_r;
    if (abs(i_r - i_t) > blend.x) {
        return important;
    }
    float k = i_other <= blend.y ? blend.z : blend.w;
    return clamp(important * (k * i_other), 0.0, 1.0);
}
