// reflect_transmit_pars.glsl: resources of a partially reflecting and transparent surface
// (Diepstraten & Ertl, section 2, type V), set 1 after the object block of object_pars.glsl
// (binding 0). Two offscreen images of this frame: the reflection (the scene from the
// mirrored camera) and the transmission (the scene without the surface, from the viewer).
layout(set = 1, binding = 1, std140) uniform ReflectTransmitUniforms {
    mat4 reflect_view_proj;  // curved: world -> clip of the mirrored wide-angle camera (planar: unused)
    vec4 plane;              // curved: the reflection plane, xyz unit normal facing the viewer, w: d (planar: unused)
    vec4 weights;            // rgb: intensity weights of R, G, B; a: 1 = the reflection is important, 0 = the transmission
    vec4 blend;              // x: threshold on |i_reflection - i_transmission|, y: t, z: k_sub, w: k_add
    vec4 highlight;          // curved: rgb curvature highlight colour, a: offset added to N.V
} rt;
layout(set = 1, binding = 2) uniform texture2D rt_reflection_tex;    // the scene from the mirrored camera
layout(set = 1, binding = 3) uniform sampler rt_screen_smp;          // nearest, clamp to edge (both screen images)
layout(set = 1, binding = 4) uniform texture2D rt_transmission_tex;  // the scene behind the surface, without it
layout(set = 1, binding = 6) uniform texture2D rt_highlight_tex;     // curved: N x 1 highlight ramp over N.V + offset
layout(set = 1, binding = 7) uniform sampler rt_highlight_smp;
