// plane_project.glsl: orthogonal projection of a point onto a plane. A curved reflector
// (Diepstraten & Ertl, section 2, type I curved) is reflected "in the same fashion as
// planar reflections": each surface point is moved onto the reflection plane (the bounding
// box side facing the viewer) and looked up in the mirrored camera's image there, like a
// point of a planar mirror.

/* P' = P - n s, s = n.P + d: the foot of the perpendicular from point p onto the plane
   (n, d) = plane.xyz, plane.w, with dot(n, x) + d = 0 on the plane.
   Domain: finite p and plane with |p|, |d| <= 1e6, n of unit length (a non-unit n scales the
   step along n by |n|^2, so p is not moved exactly onto the plane). There each component is
   within 4 ulp of float64 or of what rounding the inputs by one ulp makes (P - n s cancels
   when P is far from the origin and near the plane), see docs/figures/math.md.
   n = (0, 0, 0) returns p unchanged. Points already on the plane are returned unchanged up
   to rounding. The signed distance s is clamped to [-1e30, 1e30] (a no-op in the domain), so
   the result is finite for every finite p and plane with |n| <= 1. */
vec3 plane_project(vec3 p, vec4 plane) {
    float s = clamp(dot(plane.xyz, p) + plane.w, -1e30, 1e30);
    return p - plane.xyz * s;
}
