#version 310 es

precision highp float;
precision highp int;

struct ReflectTransmitUniforms {
    mat4x4 reflect_view_proj;
    vec4 plane;
    vec4 weights;
    vec4 blend;
    vec4 highlight;
};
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
struct FragmentOutput {
    vec4 member;
    uvec2 member_1;
};
vec4 v_clip_1 = vec4(0.0);

uniform highp sampler2D _group_1_binding_2_fs;

uniform highp sampler2D _group_1_binding_4_fs;

layout(std140) uniform ReflectTransmitUniforms_block_0Fragment { ReflectTransmitUniforms _group_1_binding_1_fs; };

vec4 out_color = vec4(0.0);

uvec2 out_id_width = uvec2(0u);

layout(std140) uniform ObjectUniforms_block_1Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(location = 0) smooth in vec4 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e22 = object_id;
    uint _e23 = width_px;
    return uvec2(_e22, _e23);
}

float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout vec3 c, inout vec3 weights) {
    float _e23 = weights[0u];
    float _e25 = c[0u];
    float _e28 = weights[1u];
    float _e30 = c[1u];
    float _e34 = weights[2u];
    float _e36 = c[2u];
    return (((_e23 * _e25) + (_e28 * _e30)) + (_e34 * _e36));
}

vec3 reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(inout vec3 reflection, inout vec3 transmission, inout vec3 weights_1, inout float reflection_important, inout vec4 blend) {
    float i_r = 0.0;
    vec3 param = vec3(0.0);
    vec3 param_1 = vec3(0.0);
    float i_t = 0.0;
    vec3 param_2 = vec3(0.0);
    vec3 param_3 = vec3(0.0);
    bool refl = false;
    vec3 important = vec3(0.0);
    float i_other = 0.0;
    float k = 0.0;
    float local = 0.0;
    vec3 _e36 = reflection;
    param = _e36;
    vec3 _e37 = weights_1;
    param_1 = _e37;
    float _e38 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e38;
    vec3 _e39 = transmission;
    param_2 = _e39;
    vec3 _e40 = weights_1;
    param_3 = _e40;
    float _e41 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e41;
    float _e42 = reflection_important;
    refl = (_e42 >= 0.5);
    bool _e44 = refl;
    vec3 _e45 = reflection;
    vec3 _e46 = transmission;
    important = mix(_e46, _e45, bvec3(_e44));
    bool _e49 = refl;
    float _e50 = i_t;
    float _e51 = i_r;
    i_other = (_e49 ? _e50 : _e51);
    float _e53 = i_r;
    float _e54 = i_t;
    float _e58 = blend[0u];
    if ((abs((_e53 - _e54)) > _e58)) {
        vec3 _e60 = important;
        return _e60;
    }
    float _e61 = i_other;
    float _e63 = blend[1u];
    if ((_e61 <= _e63)) {
        float _e66 = blend[2u];
        local = _e66;
    } else {
        float _e68 = blend[3u];
        local = _e68;
    }
    float _e69 = local;
    k = _e69;
    vec3 _e70 = important;
    float _e71 = k;
    float _e72 = i_other;
    return clamp((_e70 * (_e71 * _e72)), vec3(0.0), vec3(1.0));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip) {
    vec4 _e21 = clip;
    float _e24 = clip[3u];
    return (((_e21.xy / vec2(_e24)) * 0.5) + vec2(0.5));
}

void main_1() {
    vec2 screen = vec2(0.0);
    vec4 param_4 = vec4(0.0);
    vec2 mirrored = vec2(0.0);
    vec3 reflection_1 = vec3(0.0);
    vec3 transmission_1 = vec3(0.0);
    vec3 color = vec3(0.0);
    vec3 param_5 = vec3(0.0);
    vec3 param_6 = vec3(0.0);
    vec3 param_7 = vec3(0.0);
    float param_8 = 0.0;
    vec4 param_9 = vec4(0.0);
    uint param_10 = 0u;
    uint param_11 = 0u;
    vec4 _e33 = v_clip_1;
    param_4 = _e33;
    vec2 _e34 = projective_uv_u0028_vf4_u003b(param_4);
    screen = _e34;
    vec2 _e35 = screen;
    mirrored = _e35;
    vec2 _e36 = mirrored;
    vec4 _e37 = texture(_group_1_binding_2_fs, vec2(_e36));
    reflection_1 = _e37.xyz;
    vec2 _e39 = screen;
    vec4 _e40 = texture(_group_1_binding_4_fs, vec2(_e39));
    transmission_1 = _e40.xyz;
    vec3 _e42 = reflection_1;
    param_5 = _e42;
    vec3 _e43 = transmission_1;
    param_6 = _e43;
    vec4 _e45 = _group_1_binding_1_fs.weights;
    param_7 = _e45.xyz;
    float _e49 = _group_1_binding_1_fs.weights[3u];
    param_8 = _e49;
    vec4 _e51 = _group_1_binding_1_fs.blend;
    param_9 = _e51;
    vec3 _e52 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_5, param_6, param_7, param_8, param_9);
    color = _e52;
    vec3 _e53 = color;
    out_color = vec4(_e53.x, _e53.y, _e53.z, 1.0);
    uint _e60 = _group_1_binding_0_fs.outline[0u];
    param_10 = _e60;
    uint _e63 = _group_1_binding_0_fs.outline[1u];
    param_11 = _e63;
    uvec2 _e64 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_10, param_11);
    out_id_width = _e64;
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    v_clip_1 = v_clip;
    main_1();
    vec4 _e4 = out_color;
    uvec2 _e5 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e4, _e5);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

