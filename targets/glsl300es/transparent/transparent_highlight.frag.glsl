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
    float su = 0.0;
    float local = 0.0;
    float sv = 0.0;
    float local_1 = 0.0;
    vec3 _e29 = eye;
    vec4 _e30 = center;
    d = (_e29 - _e30.xyz);
    float _e34 = axis_u[3u];
    if ((_e34 > 1e-20)) {
        vec3 _e36 = d;
        vec4 _e37 = axis_u;
        float _e41 = axis_u[3u];
        local = (dot(_e36, _e37.xyz) / _e41);
    } else {
        local = 0.0;
    }
    float _e43 = local;
    su = _e43;
    float _e45 = axis_v[3u];
    if ((_e45 > 1e-20)) {
        vec3 _e47 = d;
        vec4 _e48 = axis_v;
        float _e52 = axis_v[3u];
        local_1 = (dot(_e47, _e48.xyz) / _e52);
    } else {
        local_1 = 0.0;
    }
    float _e54 = local_1;
    sv = _e54;
    float _e55 = su;
    float _e56 = sv;
    float _e58 = weight;
    return clamp((vec2(_e55, _e56) * _e58), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0));
}

void main_1() {
    vec2 st = vec2(0.0);
    vec3 param = vec3(0.0);
    vec4 param_1 = vec4(0.0);
    vec4 param_2 = vec4(0.0);
    vec4 param_3 = vec4(0.0);
    float param_4 = 0.0;
    float streak = 0.0;
    vec2 _e26 = v_uv_1;
    vec4 _e28 = _group_0_binding_0_fs.camera_pos;
    param = _e28.xyz;
    vec4 _e31 = _group_1_binding_1_fs.center;
    param_1 = _e31;
    vec4 _e33 = _group_1_binding_1_fs.axis_u;
    param_2 = _e33;
    vec4 _e35 = _group_1_binding_1_fs.axis_v;
    param_3 = _e35;
    float _e38 = _group_1_binding_1_fs.highlight[3u];
    param_4 = _e38;
    vec2 _e39 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param, param_1, param_2, param_3, param_4);
    st = (_e26 + _e39);
    vec2 _e41 = st;
    vec4 _e42 = texture(_group_1_binding_4_fs, vec2(_e41));
    streak = _e42.x;
    vec4 _e45 = _group_1_binding_1_fs.highlight;
    float _e47 = streak;
    vec3 _e48 = (_e45.xyz * _e47);
    out_color = vec4(_e48.x, _e48.y, _e48.z, 0.0);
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

