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

float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout vec3 c, inout vec3 weights) {
    float _e22 = weights[0u];
    float _e24 = c[0u];
    float _e27 = weights[1u];
    float _e29 = c[1u];
    float _e33 = weights[2u];
    float _e35 = c[2u];
    return (((_e22 * _e24) + (_e27 * _e29)) + (_e33 * _e35));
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
    vec3 _e35 = reflection;
    param = _e35;
    vec3 _e36 = weights_1;
    param_1 = _e36;
    float _e37 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e37;
    vec3 _e38 = transmission;
    param_2 = _e38;
    vec3 _e39 = weights_1;
    param_3 = _e39;
    float _e40 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e40;
    float _e41 = reflection_important;
    refl = (_e41 >= 0.5);
    bool _e43 = refl;
    vec3 _e44 = reflection;
    vec3 _e45 = transmission;
    important = mix(_e45, _e44, bvec3(_e43));
    bool _e48 = refl;
    float _e49 = i_t;
    float _e50 = i_r;
    i_other = (_e48 ? _e49 : _e50);
    float _e52 = i_r;
    float _e53 = i_t;
    float _e57 = blend[0u];
    if ((abs((_e52 - _e53)) > _e57)) {
        vec3 _e59 = important;
        return _e59;
    }
    float _e60 = i_other;
    float _e62 = blend[1u];
    if ((_e60 <= _e62)) {
        float _e65 = blend[2u];
        local = _e65;
    } else {
        float _e67 = blend[3u];
        local = _e67;
    }
    float _e68 = local;
    k = _e68;
    vec3 _e69 = important;
    float _e70 = k;
    float _e71 = i_other;
    return clamp((_e69 * (_e70 * _e71)), vec3(0.0), vec3(1.0));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip) {
    vec4 _e20 = clip;
    float _e23 = clip[3u];
    return (((_e20.xy / vec2(_e23)) * 0.5) + vec2(0.5));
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
    vec4 _e30 = v_clip_1;
    param_4 = _e30;
    vec2 _e31 = projective_uv_u0028_vf4_u003b(param_4);
    screen = _e31;
    vec2 _e32 = screen;
    mirrored = _e32;
    vec2 _e33 = mirrored;
    vec4 _e34 = texture(_group_1_binding_2_fs, vec2(_e33));
    reflection_1 = _e34.xyz;
    vec2 _e36 = screen;
    vec4 _e37 = texture(_group_1_binding_4_fs, vec2(_e36));
    transmission_1 = _e37.xyz;
    vec3 _e39 = reflection_1;
    param_5 = _e39;
    vec3 _e40 = transmission_1;
    param_6 = _e40;
    vec4 _e42 = _group_1_binding_1_fs.weights;
    param_7 = _e42.xyz;
    float _e46 = _group_1_binding_1_fs.weights[3u];
    param_8 = _e46;
    vec4 _e48 = _group_1_binding_1_fs.blend;
    param_9 = _e48;
    vec3 _e49 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_5, param_6, param_7, param_8, param_9);
    color = _e49;
    vec3 _e50 = color;
    out_color = vec4(_e50.x, _e50.y, _e50.z, 1.0);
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

