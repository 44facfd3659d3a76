// water_pars.glsl: resources of a cartoon water surface (Diepstraten & Ertl, section 2,
// type III), set 1 after the object block of object_pars.glsl (binding 0). The reflection
// acts like a shadow: only the mask of the mirrored scene is used, jittered by a 2D
// displacement texture.
layout(set = 1, binding = 1, std140) uniform WaterUniforms {
    vec4 water_color;   // rgb: colour of the open water, a: unused
    vec4 shadow_color;  // rgb: colour where a reflected object is seen (the "shadow reflection"), a: unused
    vec4 displacement;  // x: amplitude in pixels, y: displacement texture repeats per world unit,
                        // zw: scroll offset of the displacement texture in texture units (per frame)
} water;
layout(set = 1, binding = 2) uniform texture2D water_reflection_tex;    // mirrored scene without outlines, transparent clear: a = 1 where reflected
layout(set = 1, binding = 3) uniform sampler water_reflection_smp;      // nearest, clamp to edge
layout(set = 1, binding = 4) uniform texture2D water_displacement_tex;  // rg: displacement in x, y; 0..1 stands for -1..1
layout(set = 1, binding = 5) uniform sampler water_displacement_smp;    // nearest, repeat
