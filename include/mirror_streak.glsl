// mirror_streak.glsl: the moving streak highlight of a planar perfect mirror (Diepstraten &
// Ertl, section 2, type I). The streak texture is attached to the mirror's surface
// coordinates, plus an offset: the difference between the eye position V and the centre P of
// the mirror's bounding box, weighted by the mirror's size, expressed along the mirror's two
// tangents. So the streaks slide over the mirror as the viewer or the mirror moves.

/* Streak texture offset for an eye at `eye`: ((V - P).u / width, (V - P).v / height) * weight,
   V = eye, P = center.xyz, u = axis_u.xyz, width = axis_u.w, v = axis_v.xyz, height = axis_v.w.
   Domain: finite inputs with |eye|, |center| <= 1e6, unit u and v, width and height >= 1e-6,
   |weight| <= 1e6; there the error is within 4 ulp of float64 or what rounding the inputs by
   one ulp makes (V - P cancels when the eye is near the centre), see docs/figures/math.md.
   A zero-size mirror has no streak offset: an axis whose size is not > 1e-20 (0, negative,
   a denormal, NaN) gives 0 on that axis. The result is clamped to [-1e6, 1e6] on each axis
   (a streak texture repeats, so an offset that large is already meaningless), so it is
   finite for finite inputs whose dot products do not overflow (|V - P| |u| < 3e38). */
vec2 mirror_streak_offset(vec3 eye, vec4 center, vec4 axis_u, vec4 axis_v, float weight) {
    vec3 d = eye - center.xyz;
    float su = axis_u.w > 1e-20 ? dot(d, axis_u.xyz) / axis_u.w : 0.0;
    float sv = axis_v.w > 1e-20 ? dot(d, axis_v.xyz) / axis_v.w : 0.0;
    return clamp(vec2(su, sv) * weight, vec2(-1e6), vec2(1e6));
}
