#version 450
// curved_mirror.vert: a curved reflector's surface. Each vertex is projected onto the
// reflection plane and passed on in the mirrored camera's clip space, so the reflection is
// looked up like a planar mirror's; world position and normal feed the curvature highlight.
#extension GL_GOOGLE_include_directive : require
#include "frame_pars.glsl"
#include "object_pars.glsl"
#include "curved_mirror_pars.glsl"
#include "plane_project.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec4 v_reflect_clip;
layout(location = 1) out vec3 v_world;
layout(location = 2) out vec3 v_normal;

void main() {
    vec4 world = object.model * vec4(in_position, 1.0);
    vec3 on_plane = plane_project(world.xyz, curved.plane);
    v_reflect_clip = curved.reflect_view_proj * vec4(on_plane, 1.0);
    v_world = world.xyz;
    v_normal = (object.normal_matrix * vec4(in_normal, 0.0)).xyz;
    gl_Position = frame.view_proj * world;
}
