// outline_pars.glsl: resources of the outline passes (set 0): the style uniforms, the
// G-buffer written by the shading pass, and the outline mask written by the dilation pass.
layout(set = 0, binding = 0, std140) uniform OutlineUniforms {
    vec4 color;  // rgb: outline colour, a: outline opacity
} outline;
layout(set = 0, binding = 1) uniform utexture2D outline_ids;   // rg32uint: (object id, width)
layout(set = 0, binding = 2) uniform texture2D outline_mask;   // rgba8: rgb colour, a coverage
