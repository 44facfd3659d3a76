#version 450
// reflect_transmit.vert: a partially reflecting and transparent surface (type V). Passes its
// clip position on for the screen-space lookups (the transmission, and the reflection of a
// planar surface); a curved surface also projects each vertex onto its reflection plane and
// passes it in the mirrored camera's clip space, with world position and normal for the
// curvature highlight.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "reflect_transmit_pars.glsl"
#include "plane_project.glsl"

layout(location = 0) in vec3 in_position;
#if RT_CURVED
layout(location = 1) in vec3 in_normal;
#endif

layout(location = 0) out vec4 v_clip;
#if RT_CURVED
layout(location = 1) out vec4 v_reflect_clip;
layout(location = 2) out vec3 v_world;
layout(location = 3) out vec3 v_normal;
#endif

void main() {
    vec4 world = object.model * vec4(in_position, 1.0);
    vec4 clip = frame.view_proj * world;
    v_clip = clip;
#if RT_CURVED
    v_reflect_clip = rt.reflect_view_proj * vec4(plane_project(world.xyz, rt.plane), 1.0);
    v_world = world.xyz;
    v_normal = (object.normal_matrix * vec4(in_normal, 0.0)).xyz;
#endif
    gl_Position = clip;
}
