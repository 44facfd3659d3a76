#version 450
// water.vert: a water surface; passes its clip position for the projective lookup of the
// reflection mask and its world position for the displacement texture.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"

layout(location = 0) in vec3 in_position;

layout(location = 0) out vec4 v_clip;
layout(location = 1) out vec3 v_world;

void main() {
    vec4 world = object.model * vec4(in_position, 1.0);
    vec4 clip = frame.view_proj * world;
    v_clip = clip;
    v_world = world.xyz;
    gl_Position = clip;
}
