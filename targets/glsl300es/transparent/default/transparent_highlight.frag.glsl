#version 300 es

precision highp float;
precision highp int;

struct FrameUniforms {
    mat4x4 view_proj;
    mat4x4 view;
    vec4 camera_pos;
    vec4 light_dir;
    vec4 light_color;
    vec4 viewport;
};
struct TransparentUniforms {
    mat4x4 inv_view_proj;
    vec4 center;
    vec4 axis_u;
    vec4 axis_v;
    vec4 highlight;
    vec4 flatten;
    vec4 fade;
};
vec2 v_uv_1 = vec2(0.0);

layout(std140) uniform FrameUniforms_block_0Fragment { FrameUniforms _group_0_binding_0_fs; };

layout(std140) uniform TransparentUniforms_block_1Fragment { TransparentUniforms _group_1_binding_1_fs; };

uniform highp sampler2D _group_1_binding_4_fs;

vec4 out_color = vec4(0.0);

smooth in vec2 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

vec2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout vec3 eye, inout vec4 center, inout vec4 axis_u, inout vec4 axis_v, inout float weight) {
    vec3 d = vec3(0.0);
    vec3 _e20 = eye;
    vec4 _e21 = center;
    d = (_e20 - _e21.xyz);
    vec3 _e24 = d;
    vec4 _e25 = axis_u;
    float _e29 = axis_u[3u];
    vec3 _e31 = d;
    vec4 _e32 = axis_v;
    float _e36 = axis_v[3u];
    float _e39 = weight;
    return (vec2((dot(_e24, _e25.xyz) / _e29), (dot(_e31, _e32.xyz) / _e36)) * _e39);
}

void main_1() {
    vec2 st = vec2(0.0);
    vec3 param = vec3(0.0);
    vec4 param_1 = vec4(0.0);
    vec4 param_2 = vec4(0.0);
    vec4 param_3 = vec4(0.0);
    float param_4 = 0.0;
    float streak = 0.0;
    vec2 _e21 = v_uv_1;
    vec4 _e23 = _group_0_binding_0_fs.camera_pos;
    param = _e23.xyz;
    vec4 _e26 = _group_1_binding_1_fs.center;
    param_1 = _e26;
    vec4 _e28 = _group_1_binding_1_fs.axis_u;
    param_2 = _e28;
    vec4 _e30 = _group_1_binding_1_fs.axis_v;
    param_3 = _e30;
    float _e33 = _group_1_binding_1_fs.highlight[3u];
    param_4 = _e33;
    vec2 _e34 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param, param_1, param_2, param_3, param_4);
    st = (_e21 + _e34);
    vec2 _e36 = st;
    vec4 _e37 = texture(_group_1_binding_4_fs, vec2(_e36));
    streak = _e37.x;
    vec4 _e40 = _group_1_binding_1_fs.highlight;
    float _e42 = streak;
    vec3 _e43 = (_e40.xyz * _e42);
    out_color = vec4(_e43.x, _e43.y, _e43.z, 0.0);
    return;
}

void main() {
    vec2 v_uv = _vs2fs_location0;
    v_uv_1 = v_uv;
    main_1();
    vec4 _e3 = out_color;
    _fs2p_location0 = _e3;
    return;
}

