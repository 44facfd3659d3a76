#version 310 es

precision highp float;
precision highp int;

struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
};
struct FrameUniforms {
    mat4x4 view_proj;
    mat4x4 view;
    vec4 camera_pos;
    vec4 light_dir;
    vec4 light_color;
    vec4 viewport;
};
struct ReflectTransmitUniforms {
    mat4x4 reflect_view_proj;
    vec4 plane;
    vec4 weights;
    vec4 blend;
    vec4 highlight;
};
struct gen_gl_PerVertex {
    vec4 gen_gl_Position;
    float gen_gl_PointSize;
    float gen_gl_ClipDistance[1];
    float gen_gl_CullDistance[1];
};
struct VertexOutput {
    vec4 member;
    vec4 member_1;
    vec3 member_2;
    vec3 member_3;
    vec4 gen_gl_Position;
};
layout(std140) uniform ObjectUniforms_block_0Vertex { ObjectUniforms _group_1_binding_0_vs; };

vec3 in_position_1 = vec3(0.0);

layout(std140) uniform FrameUniforms_block_1Vertex { FrameUniforms _group_0_binding_0_vs; };

vec4 v_clip = vec4(0.0);

vec4 v_reflect_clip = vec4(0.0);

layout(std140) uniform ReflectTransmitUniforms_block_2Vertex { ReflectTransmitUniforms _group_1_binding_1_vs; };

vec3 v_world = vec3(0.0);

vec3 v_normal = vec3(0.0);

vec3 in_normal_1 = vec3(0.0);

gen_gl_PerVertex unnamed = gen_gl_PerVertex(vec4(0.0, 0.0, 0.0, 1.0), 1.0, float[1](0.0), float[1](0.0));

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 0) smooth out vec4 _vs2fs_location0;
layout(location = 1) smooth out vec4 _vs2fs_location1;
layout(location = 2) smooth out vec3 _vs2fs_location2;
layout(location = 3) smooth out vec3 _vs2fs_location3;

vec3 plane_project_u0028_vf3_u003b_vf4_u003b(inout vec3 p, inout vec4 plane) {
    float s = 0.0;
    vec4 _e26 = plane;
    vec3 _e28 = p;
    float _e31 = plane[3u];
    s = clamp((dot(_e26.xyz, _e28) + _e31), -1e30, 1e30);
    vec3 _e34 = p;
    vec4 _e35 = plane;
    float _e37 = s;
    return (_e34 - (_e35.xyz * _e37));
}

void main_1() {
    vec4 world = vec4(0.0);
    vec4 clip = vec4(0.0);
    vec3 param = vec3(0.0);
    vec4 param_1 = vec4(0.0);
    mat4x4 _e28 = _group_1_binding_0_vs.model;
    vec3 _e29 = in_position_1;
    world = (_e28 * vec4(_e29.x, _e29.y, _e29.z, 1.0));
    mat4x4 _e36 = _group_0_binding_0_vs.view_proj;
    vec4 _e37 = world;
    clip = (_e36 * _e37);
    vec4 _e39 = clip;
    v_clip = _e39;
    mat4x4 _e41 = _group_1_binding_1_vs.reflect_view_proj;
    vec4 _e42 = world;
    param = _e42.xyz;
    vec4 _e45 = _group_1_binding_1_vs.plane;
    param_1 = _e45;
    vec3 _e46 = plane_project_u0028_vf3_u003b_vf4_u003b(param, param_1);
    v_reflect_clip = (_e41 * vec4(_e46.x, _e46.y, _e46.z, 1.0));
    vec4 _e52 = world;
    v_world = _e52.xyz;
    mat4x4 _e55 = _group_1_binding_0_vs.normal_matrix;
    vec3 _e56 = in_normal_1;
    v_normal = (_e55 * vec4(_e56.x, _e56.y, _e56.z, 0.0)).xyz;
    vec4 _e63 = clip;
    unnamed.gen_gl_Position = _e63;
    return;
}

void main() {
    vec3 in_position = _p2vs_location0;
    vec3 in_normal = _p2vs_location1;
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    float _e11 = unnamed.gen_gl_Position.y;
    unnamed.gen_gl_Position.y = -(_e11);
    vec4 _e13 = v_clip;
    vec4 _e14 = v_reflect_clip;
    vec3 _e15 = v_world;
    vec3 _e16 = v_normal;
    vec4 _e17 = unnamed.gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e13, _e14, _e15, _e16, _e17);
    _vs2fs_location0 = _tmp_return.member;
    _vs2fs_location1 = _tmp_return.member_1;
    _vs2fs_location2 = _tmp_return.member_2;
    _vs2fs_location3 = _tmp_return.member_3;
    gl_Position = _tmp_return.gen_gl_Position;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

