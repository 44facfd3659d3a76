#version 300 es

precision highp float;
precision highp int;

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
struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
};
struct VertexOutput {
    vec2 member;
    vec4 gen_gl_Position;
};
vec2 v_uv = vec2(0.0);

vec2 in_uv_1 = vec2(0.0);

gen_gl_PerVertex unnamed = gen_gl_PerVertex(vec4(0.0, 0.0, 0.0, 1.0), 1.0, float[1](0.0), float[1](0.0));

layout(std140) uniform FrameUniforms_block_0Vertex { FrameUniforms _group_0_binding_0_vs; };

layout(std140) uniform ObjectUniforms_block_1Vertex { ObjectUniforms _group_1_binding_0_vs; };

vec3 in_position_1 = vec3(0.0);

layout(location = 2) in vec2 _p2vs_location2;
layout(location = 0) in vec3 _p2vs_location0;
smooth out vec2 _vs2fs_location0;

void main_1() {
    vec2 _e9 = in_uv_1;
    v_uv = _e9;
    mat4x4 _e11 = _group_0_binding_0_vs.view_proj;
    mat4x4 _e13 = _group_1_binding_0_vs.model;
    vec3 _e14 = in_position_1;
    unnamed.gen_gl_Position = (_e11 * (_e13 * vec4(_e14.x, _e14.y, _e14.z, 1.0)));
    return;
}

void main() {
    vec2 in_uv = _p2vs_location2;
    vec3 in_position = _p2vs_location0;
    in_uv_1 = in_uv;
    in_position_1 = in_position;
    main_1();
    float _e8 = unnamed.gen_gl_Position.y;
    unnamed.gen_gl_Position.y = -(_e8);
    vec2 _e10 = v_uv;
    vec4 _e11 = unnamed.gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e10, _e11);
    _vs2fs_location0 = _tmp_return.member;
    gl_Position = _tmp_return.gen_gl_Position;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

