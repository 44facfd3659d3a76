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
vec4 v_clip_1 = vec4(0.0);

uniform highp sampler2D _group_1_binding_2_fs;

uniform highp sampler2D _group_1_binding_4_fs;

layout(std140) uniform ReflectTransmitUniforms_block_0Fragment { ReflectTransmitUniforms _group_1_binding_1_fs; };

vec4 out_color = vec4(0.0);

smooth in vec4 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

mediump float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout mediump vec3 c, inout mediump vec3 weights) {
    mediump float _e28 = weights[0u];
    mediump float _e30 = c[0u];
    mediump float _e33 = weights[1u];
    mediump float _e35 = c[1u];
    mediump float _e39 = weights[2u];
    mediump float _e41 = c[2u];
    return (((_e28 * _e30) + (_e33 * _e35)) + (_e39 * _e41));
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
    mediump vec3 _e41 = reflection;
    param = _e41;
    mediump vec3 _e42 = weights_1;
    param_1 = _e42;
    mediump float _e43 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e43;
    mediump vec3 _e44 = transmission;
    param_2 = _e44;
    mediump vec3 _e45 = weights_1;
    param_3 = _e45;
    mediump float _e46 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e46;
    mediump float _e47 = reflection_important;
    refl = (_e47 >= 0.5);
    bool _e49 = refl;
    mediump vec3 _e50 = reflection;
    mediump vec3 _e51 = transmission;
    important = mix(_e51, _e50, bvec3(_e49));
    bool _e54 = refl;
    mediump float _e55 = i_t;
    mediump float _e56 = i_r;
    i_other = (_e54 ? _e55 : _e56);
    mediump float _e58 = i_r;
    mediump float _e59 = i_t;
    mediump float _e63 = blend[0u];
    if ((abs((_e58 - _e59)) > _e63)) {
        mediump vec3 _e65 = important;
        return _e65;
    }
    mediump float _e66 = i_other;
    mediump float _e68 = blend[1u];
    if ((_e66 <= _e68)) {
        mediump float _e71 = blend[2u];
        local = _e71;
    } else {
        mediump float _e73 = blend[3u];
        local = _e73;
    }
    mediump float _e74 = local;
    k = _e74;
    mediump vec3 _e75 = important;
    mediump float _e76 = k;
    mediump float _e77 = i_other;
    return clamp((_e75 * (_e76 * _e77)), vec3(0.0), vec3(1.0));
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_1 = 0.0;
    float _e29 = clip[3u];
    if ((_e29 >= 0.0)) {
        float _e32 = clip[3u];
        local_1 = max(_e32, 1e-6);
    } else {
        float _e35 = clip[3u];
        local_1 = min(_e35, -1e-6);
    }
    float _e37 = local_1;
    w = _e37;
    vec4 _e38 = clip;
    float _e40 = w;
    return ((clamp((_e38.xy / vec2(_e40)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param_4 = vec4(0.0);
    vec4 _e27 = clip_1;
    param_4 = _e27;
    vec2 _e28 = projective_uv_safe_u0028_vf4_u003b(param_4);
    return _e28;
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
    vec4 _e36 = v_clip_1;
    param_5 = _e36;
    vec2 _e37 = projective_uv_u0028_vf4_u003b(param_5);
    screen = _e37;
    vec2 _e38 = screen;
    mirrored = _e38;
    vec2 _e39 = mirrored;
    vec4 _e40 = texture(_group_1_binding_2_fs, vec2(_e39));
    reflection_1 = _e40.xyz;
    vec2 _e42 = screen;
    vec4 _e43 = texture(_group_1_binding_4_fs, vec2(_e42));
    transmission_1 = _e43.xyz;
    vec3 _e45 = reflection_1;
    param_6 = _e45;
    vec3 _e46 = transmission_1;
    param_7 = _e46;
    vec4 _e48 = _group_1_binding_1_fs.weights;
    param_8 = _e48.xyz;
    float _e52 = _group_1_binding_1_fs.weights[3u];
    param_9 = _e52;
    vec4 _e54 = _group_1_binding_1_fs.blend;
    param_10 = _e54;
    vec3 _e55 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_6, param_7, param_8, param_9, param_10);
    color = _e55;
    vec3 _e56 = color;
    out_color = vec4(_e56.x, _e56.y, _e56.z, 1.0);
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    v_clip_1 = v_clip;
    main_1();
    vec4 _e3 = out_color;
    _fs2p_location0 = _e3;
    return;
}

