#version 300 es

precision highp float;
precision highp int;

struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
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
    vec3 member;
    vec4 gen_gl_Position;
};
layout(std140) uniform ObjectUniforms_block_0Vertex { ObjectUniforms _group_1_binding_0_vs; };

vec3 in_position_1 = vec3(0.0);

vec3 v_normal = vec3(0.0);

vec3 in_normal_1 = vec3(0.0);

gen_gl_PerVertex unnamed = gen_gl_PerVertex(vec4(0.0, 0.0, 0.0, 1.0), 1.0, float[1](0.0), float[1](0.0));

layout(std140) uniform FrameUniforms_block_1Vertex { FrameUniforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
smooth out vec3 _vs2fs_location0;

void main_1() {
    vec4 world = vec4(0.0);
    mat4x4 _e13 = _group_1_binding_0_vs.model;
    vec3 _e14 = in_position_1;
    world = (_e13 * vec4(_e14.x, _e14.y, _e14.z, 1.0));
    mat4x4 _e21 = _group_1_binding_0_vs.normal_matrix;
    vec3 _e22 = in_normal_1;
    v_normal = (_e21 * vec4(_e22.x, _e22.y, _e22.z, 0.0)).xyz;
    mat4x4 _e30 = _group_0_binding_0_vs.view_proj;
    vec4 _e31 = world;
    unnamed.gen_gl_Position = (_e30 * _e31);
    return;
}

void main() {
    vec3 in_position = _p2vs_location0;
    vec3 in_normal = _p2vs_location1;
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    float _e8 = unnamed.gen_gl_Position.y;
    unnamed.gen_gl_Position.y = -(_e8);
    vec3 _e10 = v_normal;
    vec4 _e11 = unnamed.gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e10, _e11);
    _vs2fs_location0 = _tmp_return.member;
    gl_Position = _tmp_return.gen_gl_Position;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

