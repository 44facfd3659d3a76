// transparent_pars.glsl: resources of a completely transparent surface (Diepstraten & Ertl,
// section 2, type IV), set 1 after the object block of object_pars.glsl (binding 0). Glass is
// drawn after the opaque scene: the flatten program reads that scene's depth buffer, the
// highlight program blends the streak texture over the frame with MAX.
#extension GL_EXT_samplerless_texture_functions : require
layout(set = 1, binding = 1, std140) uniform TransparentUniforms {
    mat4 inv_view_proj;  // clip -> world of the view the glass is drawn in (flatten: depth -> distance)
    vec4 center;         // xyz: centre of the glass's bounding box in world space (P), w: 1
    vec4 axis_u;         // xyz: unit tangent along its width,  w: width in world units
    vec4 axis_v;         // xyz: unit tangent along its height, w: height in world units
    vec4 highlight;      // rgb: streak colour, a: weight of the view-dependent streak offset
    vec4 flatten;        // rgb: the one colour objects behind the glass are painted in, a: unused
    vec4 fade;           // x: near distance (drawn as usual up to it), y: far distance (flat from it)
} transparent;
layout(set = 1, binding = 2) uniform texture2D transparent_depth_tex;   // the opaque scene's depth (flatten)
layout(set = 1, binding = 4) uniform texture2D transparent_streak_tex;  // binary streak highlight (white = streak)
layout(set = 1, binding = 5) uniform sampler transparent_streak_smp;
