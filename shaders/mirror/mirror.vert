#version 450
// mirror.vert: a planar mirror's surface; passes its clip position for the projective
// reflection lookup and its surface coordinates for the streak highlight.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 2) in vec2 in_uv;

layout(location = 0) out vec4 v_clip;
layout(location = 1) out vec2 v_uv;

void main() {
    vec4 clip = frame.view_proj * (object.model * vec4(in_position, 1.0));
    v_clip = clip;
    v_uv = in_uv;
    gl_Position = clip;
}
