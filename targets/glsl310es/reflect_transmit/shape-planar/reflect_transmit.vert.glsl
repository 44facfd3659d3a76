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
struct gen_gl_PerVertex {
    vec4 gen_gl_Position;
    float gen_gl_PointSize;
    float gen_gl_ClipDistance[1];
    float gen_gl_CullDistance[1];
};
struct ReflectTransmitUniforms {
    mat4x4 reflect_view_proj;
    vec4 plane;
    vec4 weights;
    vec4 blend;
    vec4 highlight;
};
struct VertexOutput {
    vec4 member;
    vec4 gen_gl_Position;
};
layout(std140) uniform ObjectUniforms_block_0Vertex { ObjectUniforms _group_1_binding_0_vs; };

vec3 in_position_1 = vec3(0.0);

layout(std140) uniform FrameUniforms_block_1Vertex { FrameUniforms _group_0_binding_0_vs; };

vec4 v_clip = vec4(0.0);

gen_gl_PerVertex unnamed = gen_gl_PerVertex(vec4(0.0, 0.0, 0.0, 1.0), 1.0, float[1](0.0), float[1](0.0));

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 0) smooth out vec4 _vs2fs_location0;

void main_1() {
    vec4 world = vec4(0.0);
    vec4 clip = vec4(0.0);
    mat4x4 _e17 = _group_1_binding_0_vs.model;
    vec3 _e18 = in_position_1;
    world = (_e17 * vec4(_e18.x, _e18.y, _e18.z, 1.0));
    mat4x4 _e25 = _group_0_binding_0_vs.view_proj;
    vec4 _e26 = world;
    clip = (_e25 * _e26);
    vec4 _e28 = clip;
    v_clip = _e28;
    vec4 _e29 = clip;
    unnamed.gen_gl_Position = _e29;
    return;
}

void main() {
    vec3 in_position = _p2vs_location0;
    in_position_1 = in_position;
    main_1();
    float _e6 = unnamed.gen_gl_Position.y;
    unnamed.gen_gl_Position.y = -(_e6);
    vec4 _e8 = v_clip;
    vec4 _e9 = unnamed.gen_gl_Position;
    VertexOutput _tmp_return = VertexOutput(_e8, _e9);
    _vs2fs_location0 = _tmp_return.member;
    gl_Position = _tmp_return.gen_gl_Position;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

