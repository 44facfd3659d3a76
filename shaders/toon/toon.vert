#version 450
// toon.vert: transforms a mesh vertex to clip space and passes the world-space normal.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 v_normal;

void main() {
    vec4 world = object.model * vec4(in_position, 1.0);
    v_normal = (object.normal_matrix * vec4(in_normal, 0.0)).xyz;
    gl_Position = frame.view_proj * world;
}
