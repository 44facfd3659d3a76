// outline_search_pars.glsl: the resources of the multi-pass outline searches (jump flooding,
// separable), set 0 after outline_pars.glsl's bindings 0 to 2: the previous pass's
// candidates and the pass's parameters.
layout(set = 0, binding = 3) uniform utexture2D outline_prev;   // rg32uint: the previous pass's two candidates
layout(set = 0, binding = 4, std140) uniform OutlineSearchUniforms {
    ivec4 search;   // x: jump distance in pixels (jump flooding, >= 1), y: 1 in the first jump, z: radius R
} outline_search;
