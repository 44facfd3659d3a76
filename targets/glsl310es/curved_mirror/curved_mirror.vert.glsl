#version 310 es

precision highp float;
precision highp int;

struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
};
struct CurvedMirrorUniforms {
    mat4x4 reflect_view_proj;
    vec4 plane;
    vec4 highlight;
    vec4 surface;
};
struct gen_gl_PerVertex {
    vec4 gen_gl_Position;
    float gen_gl_PointSize;
    float gen_gl_ClipDistance[1];
    float gen_gl_CullDistance[1];
};
struct FrameUniforms {
    mat4x4 view_proj;
    mat4x4 view;
    vec4 camera_pos;
    vec4 light_dir;
    vec4 light_color;
    vec4 viewport;
};
struct VertexOutput {
    vec4 member;
    vec3 member_1;
    vec3 member_2;
    vec4 gen_gl_Position;
};
layout(std140) uniform ObjectUniforms_block_0Vertex { ObjectUniforms _group_1_binding_0_vs; };

vec3 in_position_1 = vec3(0.0);

layout(std140) uniform CurvedMirrorUniforms_block_1Vertex { CurvedMirrorUniforms _group_1_binding_1_vs; };

vec4 v_reflect_clip = vec4(0.0);

vec3 v_world = vec3(0.0);

vec3 v_normal = vec3(0.0);

vec3 in_normal_1 = vec3(0.0);

gen_gl_PerVertex unnamed = gen_gl_PerVertex(vec4(0.0, 0.0, 0.0, 1.0), 1.0, float[1](0.0), float[1](0.0));

layout(std140) uniform FrameUniforms_block_2Vertex { FrameUniforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 0) smooth out vec4 _vs2fs_location0;
layout(location = 1) smooth out vec3 _vs2fs_location1;
layout(location = 2) smooth out vec3 _vs2fs_location2;

vec3 plane_project_u0028_vf3_u003b_vf4_u003b(inout vec3 p, inout vec4 plane) {
    float s = 0.0;
    vec4 _e24 = plane;
    vec3 _e26 = p;
    float _e29 = plane[3u];
    s = clamp((dot(_e24.xyz, _e26) + _e29), -1e30, 1e30);
    vec3 _e32 = p;
    vec4 _e33 = plane;
    float _e35 = s;
    return (_e32 - (_e33.xyz * _e35));
}

void main_1() {
    vec4 world = vec4(0.0);
    vec3 on_plane = vec3(0.0);
    vec3 param = vec3(0.0);
    vec4 param_1 = vec4(0.0);
    mat4x4 _e26 = _group_1_binding_0_vs.model;
    vec3 _e27 = in_position_1;
    world = (_e26 * vec4(_e27.x, _e27.y, _e27.z, 1.0));
    vec4 _e33 = world;
    param = _e33.xyz;
    vec4 _e36 = _group_1_binding_1_vs.plane;
    param_1 = _e36;
    vec3 _e37 = plane_project_u0028_vf3_u003b_vf4_u003b(param, param_1);
    on_plane = _e37;
    mat4x4 _e39 = _group_1_binding_1_vs.reflect_view_proj;
    vec3 _e40 = on_plane;
    v_reflect_clip = (_e39 * vec4(_e40.x, _e40.y, _e40.z, 1.0));
    vec4 _e46 = world;
    v_world = _e46.xyz;
    mat4x4 _e49 = _group_1_binding_0_vs.normal_matrix;
    vec3 _e50 = in_normal_1;
    v_normal = (_e49 * vec4(_e50.x, _e50.y, _e50.z, 0.0)).xyz;
    mat4x4 _e58 = _group_0_binding_0_vs.view_proj;
    vec4 _e59 = world;
    unnamed.gen_gl_Position = (_e58 * _e59);
    return;
}

void main() {
    vec3 in_position = _p2vs_location0;
    vec3 in_normal = _p2vs_location1;
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    float _e10 = unnamed.gen_gl_Position.y;
    unnamed.gen_gl_Position.y = -(_e10);
    vec4 _e12 = v_reflect_clip;
    vec3 _e13 = v_world;
    vec3 _e14 = v_normal;
    vec4 _e15 = unnamed.gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e12, _e13, _e14, _e15);
    _vs2fs_location0 = _tmp_return.member;
    _vs2fs_location1 = _tmp_return.member_1;
    _vs2fs_location2 = _tmp_return.member_2;
    gl_Position = _tmp_return.gen_gl_Position;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

