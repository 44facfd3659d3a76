// mirror_pars.glsl: resources of a planar reflector (types I and II of Diepstraten & Ertl,
// section 2), set 1 after the object block of object_pars.glsl (binding 0).
layout(set = 1, binding = 1, std140) uniform MirrorUniforms {
    vec4 center;     // xyz: centre of the mirror's bounding box in world space (P), w: 1
    vec4 axis_u;     // xyz: unit tangent along the mirror's width,  w: width in world units
    vec4 axis_v;     // xyz: unit tangent along the mirror's height, w: height in world units
    vec4 highlight;  // rgb: streak colour, a: weight of the view-dependent streak offset
    vec4 surface;    // x: reflectivity (1 = perfect mirror, type I; < 1 mixes with the surface colour, type II)
} mirror;
layout(set = 1, binding = 2) uniform texture2D mirror_reflection_tex;  // the scene from the mirrored camera
layout(set = 1, binding = 3) uniform sampler mirror_reflection_smp;
layout(set = 1, binding = 4) uniform texture2D mirror_streak_tex;      // binary streak highlight (white = streak)
layout(set = 1, binding = 5) uniform sampler mirror_streak_smp;
