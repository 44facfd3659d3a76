// plane_project.glsl: orthogonal projection of a point onto a plane. A curved reflector
// (Diepstraten & Ertl, section 2, type I curved) is reflected "in the same fashion as
// planar reflections": each surface point is moved onto the reflection plane (the bounding
// box side facing the viewer) and looked up in the mirrored camera's image there, like a
// point of a planar mirror.

/* P' = P - n (n.P + d): the foot of the perpendicular from point p onto the plane
   (n, d) = plane.xyz, plane.w, with dot(n, x) + d = 0 on the plane.
   Domain: finite p and plane, n of unit length (a non-unit n scales the step along n by
   |n|^2, so p is not moved exactly onto the plane). n = (0, 0, 0) returns p unchanged.
   Points already on the plane are returned unchanged up to rounding. Never NaN or Inf for
   finite inputs of moderate size (no division). */
vec3 plane_project(vec3 p, vec4 plane) {
    return p - plane.xyz * (dot(plane.xyz, p) + plane.w);
}
