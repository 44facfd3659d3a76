// frame_pars.glsl: per-frame camera and light uniforms (set 0, binding 0).
// Shared by every technique that draws geometry from the scene camera. std140; every
// vec3 quantity is stored as a vec4 (no vec3 members, see docs/conventions.md).
layout(set = 0, binding = 0, std140) uniform FrameUniforms {
    mat4 view_proj;   // world -> clip, Vulkan clip space (y down, depth 0..1)
    mat4 view;        // world -> view
    vec4 camera_pos;  // xyz: eye position in world space, w: 1
    vec4 light_dir;   // xyz: unit vector from the surface towards the light (world), w: 0
    vec4 light_color; // rgb: light colour, a: unused
    vec4 viewport;    // x: width, y: height, z: 1/width, w: 1/height (pixels)
} frame;
