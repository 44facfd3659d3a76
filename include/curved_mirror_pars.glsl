// curved_mirror_pars.glsl: resources of a curved reflector (Diepstraten & Ertl, section 2,
// type I curved: perfect mirror, and type II curved: partial reflector), set 1 after the
// object block of object_pars.glsl (binding 0). The reflection is rendered like a planar
// mirror's, from a camera mirrored in one plane (the side of the object's bounding box that
// faces the viewer, chosen by the planner) with a much wider field of view; no cube map.
layout(set = 1, binding = 1, std140) uniform CurvedMirrorUniforms {
    mat4 reflect_view_proj;  // world -> clip of the virtual (mirrored, wide field of view) camera, Vulkan clip space
    vec4 plane;              // xyz: unit normal n of the reflection plane, facing the viewer; w: d, dot(n, x) + d = 0 on the plane
    vec4 highlight;          // rgb: curvature highlight colour, a: offset added to N.V before the ramp lookup
    vec4 surface;            // x: reflectivity (1 = perfect mirror, type I; < 1 mixes with the surface colour, type II)
} curved;
layout(set = 1, binding = 2) uniform texture2D curved_reflection_tex;  // the scene from the mirrored camera
layout(set = 1, binding = 3) uniform sampler curved_reflection_smp;    // clamp to edge
layout(set = 1, binding = 4) uniform texture2D curved_highlight_tex;   // N x 1 highlight ramp over N.V + offset (red = highlight weight)
layout(set = 1, binding = 5) uniform sampler curved_highlight_smp;
