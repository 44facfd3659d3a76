#version 300 es

precision highp float;
precision highp int;

struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
};
struct MirrorUniforms {
    vec4 center;
    vec4 axis_u;
    vec4 axis_v;
    vec4 highlight;
    vec4 surface;
};
struct FrameUniforms {
    mat4x4 view_proj;
    mat4x4 view;
    vec4 camera_pos;
    vec4 light_dir;
    vec4 light_color;
    vec4 viewport;
};
uniform highp sampler2D _group_1_binding_2_fs;

vec4 v_clip_1 = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_0Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(std140) uniform MirrorUniforms_block_1Fragment { MirrorUniforms _group_1_binding_1_fs; };

vec2 v_uv_1 = vec2(0.0);

layout(std140) uniform FrameUniforms_block_2Fragment { FrameUniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_1_binding_4_fs;

vec4 out_color = vec4(0.0);

smooth in vec4 _vs2fs_location0;
smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout vec3 eye, inout vec4 center, inout vec4 axis_u, inout vec4 axis_v, inout float weight) {
    vec3 d = vec3(0.0);
    float su = 0.0;
    float local = 0.0;
    float sv = 0.0;
    float local_1 = 0.0;
    vec3 _e37 = eye;
    vec4 _e38 = center;
    d = (_e37 - _e38.xyz);
    float _e42 = axis_u[3u];
    if ((_e42 > 1e-20)) {
        vec3 _e44 = d;
        vec4 _e45 = axis_u;
        float _e49 = axis_u[3u];
        local = (dot(_e44, _e45.xyz) / _e49);
    } else {
        local = 0.0;
    }
    float _e51 = local;
    su = _e51;
    float _e53 = axis_v[3u];
    if ((_e53 > 1e-20)) {
        vec3 _e55 = d;
        vec4 _e56 = axis_v;
        float _e60 = axis_v[3u];
        local_1 = (dot(_e55, _e56.xyz) / _e60);
    } else {
        local_1 = 0.0;
    }
    float _e62 = local_1;
    sv = _e62;
    float _e63 = su;
    float _e64 = sv;
    float _e66 = weight;
    return clamp((vec2(_e63, _e64) * _e66), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0));
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_2 = 0.0;
    float _e31 = clip[3u];
    if ((_e31 >= 0.0)) {
        float _e34 = clip[3u];
        local_2 = max(_e34, 1e-6);
    } else {
        float _e37 = clip[3u];
        local_2 = min(_e37, -1e-6);
    }
    float _e39 = local_2;
    w = _e39;
    vec4 _e40 = clip;
    float _e42 = w;
    return ((clamp((_e40.xy / vec2(_e42)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param = vec4(0.0);
    vec4 _e29 = clip_1;
    param = _e29;
    vec2 _e30 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e30;
}

void main_1() {
    vec3 reflected = vec3(0.0);
    vec4 param_1 = vec4(0.0);
    vec3 color = vec3(0.0);
    vec2 st = vec2(0.0);
    vec3 param_2 = vec3(0.0);
    vec4 param_3 = vec4(0.0);
    vec4 param_4 = vec4(0.0);
    vec4 param_5 = vec4(0.0);
    float param_6 = 0.0;
    float streak = 0.0;
    vec4 _e37 = v_clip_1;
    param_1 = _e37;
    vec2 _e38 = projective_uv_u0028_vf4_u003b(param_1);
    vec4 _e39 = texture(_group_1_binding_2_fs, vec2(_e38));
    reflected = _e39.xyz;
    vec4 _e42 = _group_1_binding_0_fs.color;
    vec3 _e44 = reflected;
    float _e47 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e42.xyz, _e44, vec3(_e47));
    vec2 _e50 = v_uv_1;
    vec4 _e52 = _group_0_binding_0_fs.camera_pos;
    param_2 = _e52.xyz;
    vec4 _e55 = _group_1_binding_1_fs.center;
    param_3 = _e55;
    vec4 _e57 = _group_1_binding_1_fs.axis_u;
    param_4 = _e57;
    vec4 _e59 = _group_1_binding_1_fs.axis_v;
    param_5 = _e59;
    float _e62 = _group_1_binding_1_fs.highlight[3u];
    param_6 = _e62;
    vec2 _e63 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_2, param_3, param_4, param_5, param_6);
    st = (_e50 + _e63);
    vec2 _e65 = st;
    vec4 _e66 = texture(_group_1_binding_4_fs, vec2(_e65));
    streak = _e66.x;
    vec3 _e68 = color;
    vec4 _e70 = _group_1_binding_1_fs.highlight;
    float _e72 = streak;
    color = mix(_e68, _e70.xyz, vec3(_e72));
    vec3 _e75 = color;
    out_color = vec4(_e75.x, _e75.y, _e75.z, 1.0);
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    vec2 v_uv = _vs2fs_location1;
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    vec4 _e5 = out_color;
    _fs2p_location0 = _e5;
    return;
}

