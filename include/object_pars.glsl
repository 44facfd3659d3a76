// object_pars.glsl: per-object transform, material colour and outline G-buffer values
// (set 1, binding 0). std140.
layout(set = 1, binding = 0, std140) uniform ObjectUniforms {
    mat4 model;          // object -> world
    mat4 normal_matrix;  // inverse transpose of model (only its upper 3x3 is used)
    vec4 color;          // rgb: material colour, a: unused
    uvec4 outline;       // x: object id (0 is reserved for the background), y: outline width in pixels
} object;
