// mirror_streak.glsl: the moving streak highlight of a planar perfect mirror (Diepstraten &
// Ertl, section 2, type I). The streak texture is attached to the mirror's surface
// coordinates, plus an offset: the difference between the eye position V and the centre P of
// the mirror's bounding box, weighted by the mirror's size, expressed along the mirror's two
// tangents. So the streaks slide over the mirror as the viewer or the mirror moves.

/* Streak texture offset for an eye at `eye`: ((V - P).u / width, (V - P).v / height) * weight. */
vec2 mirror_streak_offset(vec3 eye, vec4 center, vec4 axis_u, vec4 axis_v, float weight) {
    vec3 d = eye - center.xyz;
    return vec2(dot(d, axis_u.xyz) / axis_u.w, dot(d, axis_v.xyz) / axis_v.w) * weight;
}
