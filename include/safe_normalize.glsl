// safe_normalize.glsl: normalize() that is defined for every finite vector. Interpolated
// normals and view vectors can be zero (a degenerate mesh normal, the eye exactly on the
// surface), where normalize() divides by zero and returns NaN.

/* v / |v| for a finite vector v; (0, 0, 0) when |v|^2 <= 1e-20 (a zero or nearly zero
   vector, including one whose squared length underflows), and also (0, 0, 0) when |v|^2
   overflows to +Inf (then inversesqrt gives 0). Never NaN or Inf for finite v.
   Domain: |v|^2 in (1e-20, 3e38) (components up to 1e18); there each component is within
   2 ulp of 1 of float64 (inversesqrt's 2 ulp in Vulkan), see docs/figures/math.md. */
vec3 safe_normalize(vec3 v) {
    float len2 = dot(v, v);
    return len2 > 1e-20 ? v * inversesqrt(len2) : vec3(0.0);
}
