#version 310 es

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
struct FragmentOutput {
    vec4 member;
    uvec2 member_1;
};
uniform highp sampler2D _group_1_binding_2_fs;

vec4 v_clip_1 = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_0Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(std140) uniform MirrorUniforms_block_1Fragment { MirrorUniforms _group_1_binding_1_fs; };

vec2 v_uv_1 = vec2(0.0);

layout(std140) uniform FrameUniforms_block_2Fragment { FrameUniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_1_binding_4_fs;

vec4 out_color = vec4(0.0);

uvec2 out_id_width = uvec2(0u);

layout(location = 0) smooth in vec4 _vs2fs_location0;
layout(location = 1) smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e31 = object_id;
    uint _e32 = width_px;
    return uvec2(_e31, _e32);
}

vec2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout vec3 eye, inout vec4 center, inout vec4 axis_u, inout vec4 axis_v, inout float weight) {
    vec3 d = vec3(0.0);
    float su = 0.0;
    float local = 0.0;
    float sv = 0.0;
    float local_1 = 0.0;
    vec3 _e39 = eye;
    vec4 _e40 = center;
    d = (_e39 - _e40.xyz);
    float _e44 = axis_u[3u];
    if ((_e44 > 1e-20)) {
        vec3 _e46 = d;
        vec4 _e47 = axis_u;
        float _e51 = axis_u[3u];
        local = (dot(_e46, _e47.xyz) / _e51);
    } else {
        local = 0.0;
    }
    float _e53 = local;
    su = _e53;
    float _e55 = axis_v[3u];
    if ((_e55 > 1e-20)) {
        vec3 _e57 = d;
        vec4 _e58 = axis_v;
        float _e62 = axis_v[3u];
        local_1 = (dot(_e57, _e58.xyz) / _e62);
    } else {
        local_1 = 0.0;
    }
    float _e64 = local_1;
    sv = _e64;
    float _e65 = su;
    float _e66 = sv;
    float _e68 = weight;
    return clamp((vec2(_e65, _e66) * _e68), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0));
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_2 = 0.0;
    float _e33 = clip[3u];
    if ((_e33 >= 0.0)) {
        float _e36 = clip[3u];
        local_2 = max(_e36, 1e-6);
    } else {
        float _e39 = clip[3u];
        local_2 = min(_e39, -1e-6);
    }
    float _e41 = local_2;
    w = _e41;
    vec4 _e42 = clip;
    float _e44 = w;
    return ((clamp((_e42.xy / vec2(_e44)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param = vec4(0.0);
    vec4 _e31 = clip_1;
    param = _e31;
    vec2 _e32 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e32;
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
    uint param_7 = 0u;
    uint param_8 = 0u;
    vec4 _e41 = v_clip_1;
    param_1 = _e41;
    vec2 _e42 = projective_uv_u0028_vf4_u003b(param_1);
    vec4 _e43 = texture(_group_1_binding_2_fs, vec2(_e42));
    reflected = _e43.xyz;
    vec4 _e46 = _group_1_binding_0_fs.color;
    vec3 _e48 = reflected;
    float _e51 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e46.xyz, _e48, vec3(_e51));
    vec2 _e54 = v_uv_1;
    vec4 _e56 = _group_0_binding_0_fs.camera_pos;
    param_2 = _e56.xyz;
    vec4 _e59 = _group_1_binding_1_fs.center;
    param_3 = _e59;
    vec4 _e61 = _group_1_binding_1_fs.axis_u;
    param_4 = _e61;
    vec4 _e63 = _group_1_binding_1_fs.axis_v;
    param_5 = _e63;
    float _e66 = _group_1_binding_1_fs.highlight[3u];
    param_6 = _e66;
    vec2 _e67 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_2, param_3, param_4, param_5, param_6);
    st = (_e54 + _e67);
    vec2 _e69 = st;
    vec4 _e70 = texture(_group_1_binding_4_fs, vec2(_e69));
    streak = _e70.x;
    vec3 _e72 = color;
    vec4 _e74 = _group_1_binding_1_fs.highlight;
    float _e76 = streak;
    color = mix(_e72, _e74.xyz, vec3(_e76));
    vec3 _e79 = color;
    out_color = vec4(_e79.x, _e79.y, _e79.z, 1.0);
    uint _e86 = _group_1_binding_0_fs.outline[0u];
    param_7 = _e86;
    uint _e89 = _group_1_binding_0_fs.outline[1u];
    param_8 = _e89;
    uvec2 _e90 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_7, param_8);
    out_id_width = _e90;
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    vec2 v_uv = _vs2fs_location1;
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    vec4 _e6 = out_color;
    uvec2 _e7 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e6, _e7);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

