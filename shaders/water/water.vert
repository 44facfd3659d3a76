#version 450
// water.vert: a water surface (Diepstraten & Ertl type III). The fragment stage works in
// framebuffer pixels, so only the position is passed on.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"

layout(location = 0) in vec3 in_position;

void main() {
    gl_Position = frame.view_proj * (object.model * vec4(in_position, 1.0));
}
