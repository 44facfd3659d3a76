// curvature_highlight.glsl: the highlight that shows a curved reflector's curvature
// (Diepstraten & Ertl, section 2, type I curved; also type II curved). Curved mirrors are
// drawn "nearly in the same manner as their planar version", without perspective
// distortion, so the curvature is conveyed by a highlight texture on top: an N x 1 ramp
// looked up with N.V, the same simple trick that finds silhouettes (N.V near 0 at the
// object's rim, 1 where the surface faces the viewer).
#include "safe_normalize.glsl"

/* Ramp coordinate t = clamp(N.V + offset, 0, 1), with N = normalize(normal) and
   V = normalize(to_eye), to_eye the vector from the fragment to the eye.
   Domain: finite vectors and offset. A zero (or nearly zero, |x|^2 <= 1e-20) normal or
   to_eye (a degenerate normal, the eye exactly on the fragment) counts as N.V = 0, so
   t = clamp(offset, 0, 1). Always in [0, 1], never NaN.
   Accuracy for |normal|^2, |to_eye|^2 in (1e-19, 1e36): within 8 ulp of float64 beyond what
   rounding the inputs by one ulp makes: 4, plus the 2 ulp that inversesqrt may be off in
   each of the two normalizations (docs/figures/math.md). */
float curvature_highlight_coord(vec3 normal, vec3 to_eye, float offset) {
    float n_dot_v = dot(safe_normalize(normal), safe_normalize(to_eye));
    return clamp(n_dot_v + offset, 0.0, 1.0);
}
