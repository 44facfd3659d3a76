#version 450
// transparent.vert: a completely transparent surface (type IV) for its highlight program;
// passes its surface coordinates on for the streak texture.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec2 v_uv;

void main() {
    v_uv = in_uv;
    gl_Position = frame.view_proj * (object.model * vec4(in_position, 1.0));
}
