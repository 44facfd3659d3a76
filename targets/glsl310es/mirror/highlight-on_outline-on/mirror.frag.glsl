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
    uint _e23 = object_id;
    uint _e24 = width_px;
    return uvec2(_e23, _e24);
}

vec2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout vec3 eye, inout vec4 center, inout vec4 axis_u, inout vec4 axis_v, inout float weight) {
    vec3 d = vec3(0.0);
    vec3 _e27 = eye;
    vec4 _e28 = center;
    d = (_e27 - _e28.xyz);
    vec3 _e31 = d;
    vec4 _e32 = axis_u;
    float _e36 = axis_u[3u];
    vec3 _e38 = d;
    vec4 _e39 = axis_v;
    float _e43 = axis_v[3u];
    float _e46 = weight;
    return (vec2((dot(_e31, _e32.xyz) / _e36), (dot(_e38, _e39.xyz) / _e43)) * _e46);
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip) {
    vec4 _e22 = clip;
    float _e25 = clip[3u];
    return (((_e22.xy / vec2(_e25)) * 0.5) + vec2(0.5));
}

void main_1() {
    vec3 reflected = vec3(0.0);
    vec4 param = vec4(0.0);
    vec3 color = vec3(0.0);
    vec2 st = vec2(0.0);
    vec3 param_1 = vec3(0.0);
    vec4 param_2 = vec4(0.0);
    vec4 param_3 = vec4(0.0);
    vec4 param_4 = vec4(0.0);
    float param_5 = 0.0;
    float streak = 0.0;
    uint param_6 = 0u;
    uint param_7 = 0u;
    vec4 _e33 = v_clip_1;
    param = _e33;
    vec2 _e34 = projective_uv_u0028_vf4_u003b(param);
    vec4 _e35 = texture(_group_1_binding_2_fs, vec2(_e34));
    reflected = _e35.xyz;
    vec4 _e38 = _group_1_binding_0_fs.color;
    vec3 _e40 = reflected;
    float _e43 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e38.xyz, _e40, vec3(_e43));
    vec2 _e46 = v_uv_1;
    vec4 _e48 = _group_0_binding_0_fs.camera_pos;
    param_1 = _e48.xyz;
    vec4 _e51 = _group_1_binding_1_fs.center;
    param_2 = _e51;
    vec4 _e53 = _group_1_binding_1_fs.axis_u;
    param_3 = _e53;
    vec4 _e55 = _group_1_binding_1_fs.axis_v;
    param_4 = _e55;
    float _e58 = _group_1_binding_1_fs.highlight[3u];
    param_5 = _e58;
    vec2 _e59 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_1, param_2, param_3, param_4, param_5);
    st = (_e46 + _e59);
    vec2 _e61 = st;
    vec4 _e62 = texture(_group_1_binding_4_fs, vec2(_e61));
    streak = _e62.x;
    vec3 _e64 = color;
    vec4 _e66 = _group_1_binding_1_fs.highlight;
    float _e68 = streak;
    color = mix(_e64, _e66.xyz, vec3(_e68));
    vec3 _e71 = color;
    out_color = vec4(_e71.x, _e71.y, _e71.z, 1.0);
    uint _e78 = _group_1_binding_0_fs.outline[0u];
    param_6 = _e78;
    uint _e81 = _group_1_binding_0_fs.outline[1u];
    param_7 = _e81;
    uvec2 _e82 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_6, param_7);
    out_id_width = _e82;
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

