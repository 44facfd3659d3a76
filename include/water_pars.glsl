// water_pars.glsl: resources of a cartoon water surface (Diepstraten & Ertl, section 2,
// type III), set 1 after the object block of object_pars.glsl (binding 0). The reflection
// acts like a shadow: only the mask of the mirrored scene is used, jittered by a 2D
// displacement texture. Both textures are read with texelFetch at integer coordinates, so
// every target computes the same texel (no filtering, no rounding at texel edges).
layout(set = 1, binding = 1, std140) uniform WaterUniforms {
    vec4 water_color;   // rgb: colour of the open water, a: unused
    vec4 shadow_color;  // rgb: colour where a reflected object is seen (the "shadow reflection"), a: unused
    vec4 displacement;  // x: amplitude in whole pixels, y: framebuffer pixels per displacement texel (>= 1),
                        // zw: scroll of the displacement texture in whole texels (>= 0), set per frame
} water;
layout(set = 1, binding = 2) uniform texture2D water_reflection_tex;    // mirrored scene without outlines, transparent clear: a = 1 where reflected
layout(set = 1, binding = 4) uniform texture2D water_displacement_tex;  // rg: displacement in x, y; k/255 stands for (2k - 255)/255
