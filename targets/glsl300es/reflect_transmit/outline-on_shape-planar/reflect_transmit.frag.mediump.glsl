#version 300 es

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

smooth in vec4 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e28 = object_id;
    uint _e29 = width_px;
    return uvec2(_e28, _e29);
}

mediump float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout mediump vec3 c, inout mediump vec3 weights) {
    mediump float _e29 = weights[0u];
    mediump float _e31 = c[0u];
    mediump float _e34 = weights[1u];
    mediump float _e36 = c[1u];
    mediump float _e40 = weights[2u];
    mediump float _e42 = c[2u];
    return (((_e29 * _e31) + (_e34 * _e36)) + (_e40 * _e42));
}

mediump vec3 reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(inout mediump vec3 reflection, inout mediump vec3 transmission, inout mediump vec3 weights_1, inout mediump float reflection_important, inout mediump vec4 blend) {
    mediump float i_r = 0.0;
    mediump vec3 param = vec3(0.0);
    mediump vec3 param_1 = vec3(0.0);
    mediump float i_t = 0.0;
    mediump vec3 param_2 = vec3(0.0);
    mediump vec3 param_3 = vec3(0.0);
    bool refl = false;
    mediump vec3 important = vec3(0.0);
    mediump float i_other = 0.0;
    mediump float k = 0.0;
    mediump float local = 0.0;
    mediump vec3 _e42 = reflection;
    param = _e42;
    mediump vec3 _e43 = weights_1;
    param_1 = _e43;
    mediump float _e44 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e44;
    mediump vec3 _e45 = transmission;
    param_2 = _e45;
    mediump vec3 _e46 = weights_1;
    param_3 = _e46;
    mediump float _e47 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e47;
    mediump float _e48 = reflection_important;
    refl = (_e48 >= 0.5);
    bool _e50 = refl;
    mediump vec3 _e51 = reflection;
    mediump vec3 _e52 = transmission;
    important = mix(_e52, _e51, bvec3(_e50));
    bool _e55 = refl;
    mediump float _e56 = i_t;
    mediump float _e57 = i_r;
    i_other = (_e55 ? _e56 : _e57);
    mediump float _e59 = i_r;
    mediump float _e60 = i_t;
    mediump float _e64 = blend[0u];
    if ((abs((_e59 - _e60)) > _e64)) {
        mediump vec3 _e66 = important;
        return _e66;
    }
    mediump float _e67 = i_other;
    mediump float _e69 = blend[1u];
    if ((_e67 <= _e69)) {
        mediump float _e72 = blend[2u];
        local = _e72;
    } else {
        mediump float _e74 = blend[3u];
        local = _e74;
    }
    mediump float _e75 = local;
    k = _e75;
    mediump vec3 _e76 = important;
    mediump float _e77 = k;
    mediump float _e78 = i_other;
    return clamp((_e76 * (_e77 * _e78)), vec3(0.0), vec3(1.0));
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_1 = 0.0;
    float _e30 = clip[3u];
    if ((_e30 >= 0.0)) {
        float _e33 = clip[3u];
        local_1 = max(_e33, 1e-6);
    } else {
        float _e36 = clip[3u];
        local_1 = min(_e36, -1e-6);
    }
    float _e38 = local_1;
    w = _e38;
    vec4 _e39 = clip;
    float _e41 = w;
    return ((clamp((_e39.xy / vec2(_e41)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param_4 = vec4(0.0);
    vec4 _e28 = clip_1;
    param_4 = _e28;
    vec2 _e29 = projective_uv_safe_u0028_vf4_u003b(param_4);
    return _e29;
}

void main_1() {
    vec2 screen = vec2(0.0);
    vec4 param_5 = vec4(0.0);
    vec2 mirrored = vec2(0.0);
    vec3 reflection_1 = vec3(0.0);
    vec3 transmission_1 = vec3(0.0);
    vec3 color = vec3(0.0);
    vec3 param_6 = vec3(0.0);
    vec3 param_7 = vec3(0.0);
    vec3 param_8 = vec3(0.0);
    float param_9 = 0.0;
    vec4 param_10 = vec4(0.0);
    uint param_11 = 0u;
    uint param_12 = 0u;
    vec4 _e39 = v_clip_1;
    param_5 = _e39;
    vec2 _e40 = projective_uv_u0028_vf4_u003b(param_5);
    screen = _e40;
    vec2 _e41 = screen;
    mirrored = _e41;
    vec2 _e42 = mirrored;
    vec4 _e43 = texture(_group_1_binding_2_fs, vec2(_e42));
    reflection_1 = _e43.xyz;
    vec2 _e45 = screen;
    vec4 _e46 = texture(_group_1_binding_4_fs, vec2(_e45));
    transmission_1 = _e46.xyz;
    vec3 _e48 = reflection_1;
    param_6 = _e48;
    vec3 _e49 = transmission_1;
    param_7 = _e49;
    vec4 _e51 = _group_1_binding_1_fs.weights;
    param_8 = _e51.xyz;
    float _e55 = _group_1_binding_1_fs.weights[3u];
    param_9 = _e55;
    vec4 _e57 = _group_1_binding_1_fs.blend;
    param_10 = _e57;
    vec3 _e58 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_6, param_7, param_8, param_9, param_10);
    color = _e58;
    vec3 _e59 = color;
    out_color = vec4(_e59.x, _e59.y, _e59.z, 1.0);
    uint _e66 = _group_1_binding_0_fs.outline[0u];
    param_11 = _e66;
    uint _e69 = _group_1_binding_0_fs.outline[1u];
    param_12 = _e69;
    uvec2 _e70 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_11, param_12);
    out_id_width = _e70;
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

