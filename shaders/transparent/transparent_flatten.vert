#version 450
// transparent_flatten.vert: a completely transparent surface (type IV) for its flatten
// program: position only (the fragment stage works from gl_FragCoord and the depth buffer).
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"

layout(location = 0) in vec3 in_position;

void main() {
    gl_Position = frame.view_proj * (object.model * vec4(in_position, 1.0));
}
