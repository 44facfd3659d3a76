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

vec4 v_reflect_clip_1 = vec4(0.0);

uniform highp sampler2D _group_1_binding_2_fs;

uniform highp sampler2D _group_1_binding_4_fs;

layout(std140) uniform ReflectTransmitUniforms_block_0Fragment { ReflectTransmitUniforms _group_1_binding_1_fs; };

vec3 v_normal_1 = vec3(0.0);

layout(std140) uniform FrameUniforms_block_1Fragment { FrameUniforms _group_0_binding_0_fs; };

vec3 v_world_1 = vec3(0.0);

uniform highp sampler2D _group_1_binding_6_fs;

vec4 out_color = vec4(0.0);

smooth in vec4 _vs2fs_location0;
smooth in vec4 _vs2fs_location1;
smooth in vec3 _vs2fs_location3;
smooth in vec3 _vs2fs_location2;
layout(location = 0) out vec4 _fs2p_location0;

vec3 safe_normalize_u0028_vf3_u003b(inout vec3 v) {
    float len2_ = 0.0;
    vec3 local = vec3(0.0);
    vec3 _e34 = v;
    vec3 _e35 = v;
    len2_ = dot(_e34, _e35);
    float _e37 = len2_;
    if ((_e37 > 1e-20)) {
        vec3 _e39 = v;
        float _e40 = len2_;
        local = (_e39 * inversesqrt(_e40));
    } else {
        local = vec3(0.0, 0.0, 0.0);
    }
    vec3 _e43 = local;
    return _e43;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout vec3 normal, inout vec3 to_eye, inout float offset) {
    float n_dot_v = 0.0;
    vec3 param = vec3(0.0);
    vec3 param_1 = vec3(0.0);
    vec3 _e37 = normal;
    param = _e37;
    vec3 _e38 = safe_normalize_u0028_vf3_u003b(param);
    vec3 _e39 = to_eye;
    param_1 = _e39;
    vec3 _e40 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e38, _e40);
    float _e42 = n_dot_v;
    float _e43 = offset;
    return clamp((_e42 + _e43), 0.0, 1.0);
}

mediump float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout mediump vec3 c, inout mediump vec3 weights) {
    mediump float _e34 = weights[0u];
    mediump float _e36 = c[0u];
    mediump float _e39 = weights[1u];
    mediump float _e41 = c[1u];
    mediump float _e45 = weights[2u];
    mediump float _e47 = c[2u];
    return (((_e34 * _e36) + (_e39 * _e41)) + (_e45 * _e47));
}

mediump vec3 reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(inout mediump vec3 reflection, inout mediump vec3 transmission, inout mediump vec3 weights_1, inout mediump float reflection_important, inout mediump vec4 blend) {
    mediump float i_r = 0.0;
    mediump vec3 param_2 = vec3(0.0);
    mediump vec3 param_3 = vec3(0.0);
    mediump float i_t = 0.0;
    mediump vec3 param_4 = vec3(0.0);
    mediump vec3 param_5 = vec3(0.0);
    bool refl = false;
    mediump vec3 important = vec3(0.0);
    mediump float i_other = 0.0;
    mediump float k = 0.0;
    mediump float local_1 = 0.0;
    mediump vec3 _e47 = reflection;
    param_2 = _e47;
    mediump vec3 _e48 = weights_1;
    param_3 = _e48;
    mediump float _e49 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_r = _e49;
    mediump vec3 _e50 = transmission;
    param_4 = _e50;
    mediump vec3 _e51 = weights_1;
    param_5 = _e51;
    mediump float _e52 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_4, param_5);
    i_t = _e52;
    mediump float _e53 = reflection_important;
    refl = (_e53 >= 0.5);
    bool _e55 = refl;
    mediump vec3 _e56 = reflection;
    mediump vec3 _e57 = transmission;
    important = mix(_e57, _e56, bvec3(_e55));
    bool _e60 = refl;
    mediump float _e61 = i_t;
    mediump float _e62 = i_r;
    i_other = (_e60 ? _e61 : _e62);
    mediump float _e64 = i_r;
    mediump float _e65 = i_t;
    mediump float _e69 = blend[0u];
    if ((abs((_e64 - _e65)) > _e69)) {
        mediump vec3 _e71 = important;
        return _e71;
    }
    mediump float _e72 = i_other;
    mediump float _e74 = blend[1u];
    if ((_e72 <= _e74)) {
        mediump float _e77 = blend[2u];
        local_1 = _e77;
    } else {
        mediump float _e79 = blend[3u];
        local_1 = _e79;
    }
    mediump float _e80 = local_1;
    k = _e80;
    mediump vec3 _e81 = important;
    mediump float _e82 = k;
    mediump float _e83 = i_other;
    return clamp((_e81 * (_e82 * _e83)), vec3(0.0), vec3(1.0));
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_2 = 0.0;
    float _e35 = clip[3u];
    if ((_e35 >= 0.0)) {
        float _e38 = clip[3u];
        local_2 = max(_e38, 1e-6);
    } else {
        float _e41 = clip[3u];
        local_2 = min(_e41, -1e-6);
    }
    float _e43 = local_2;
    w = _e43;
    vec4 _e44 = clip;
    float _e46 = w;
    return ((clamp((_e44.xy / vec2(_e46)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param_6 = vec4(0.0);
    vec4 _e33 = clip_1;
    param_6 = _e33;
    vec2 _e34 = projective_uv_safe_u0028_vf4_u003b(param_6);
    return _e34;
}

void main_1() {
    vec2 screen = vec2(0.0);
    vec4 param_7 = vec4(0.0);
    vec2 mirrored = vec2(0.0);
    vec4 param_8 = vec4(0.0);
    vec3 reflection_1 = vec3(0.0);
    vec3 transmission_1 = vec3(0.0);
    vec3 color = vec3(0.0);
    vec3 param_9 = vec3(0.0);
    vec3 param_10 = vec3(0.0);
    vec3 param_11 = vec3(0.0);
    float param_12 = 0.0;
    vec4 param_13 = vec4(0.0);
    float t = 0.0;
    vec3 param_14 = vec3(0.0);
    vec3 param_15 = vec3(0.0);
    float param_16 = 0.0;
    float highlight = 0.0;
    vec4 _e48 = v_clip_1;
    param_7 = _e48;
    vec2 _e49 = projective_uv_u0028_vf4_u003b(param_7);
    screen = _e49;
    vec4 _e50 = v_reflect_clip_1;
    param_8 = _e50;
    vec2 _e51 = projective_uv_safe_u0028_vf4_u003b(param_8);
    mirrored = _e51;
    vec2 _e52 = mirrored;
    vec4 _e53 = texture(_group_1_binding_2_fs, vec2(_e52));
    reflection_1 = _e53.xyz;
    vec2 _e55 = screen;
    vec4 _e56 = texture(_group_1_binding_4_fs, vec2(_e55));
    transmission_1 = _e56.xyz;
    vec3 _e58 = reflection_1;
    param_9 = _e58;
    vec3 _e59 = transmission_1;
    param_10 = _e59;
    vec4 _e61 = _group_1_binding_1_fs.weights;
    param_11 = _e61.xyz;
    float _e65 = _group_1_binding_1_fs.weights[3u];
    param_12 = _e65;
    vec4 _e67 = _group_1_binding_1_fs.blend;
    param_13 = _e67;
    vec3 _e68 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_9, param_10, param_11, param_12, param_13);
    color = _e68;
    vec4 _e70 = _group_0_binding_0_fs.camera_pos;
    vec3 _e72 = v_world_1;
    vec3 _e74 = v_normal_1;
    param_14 = _e74;
    param_15 = (_e70.xyz - _e72);
    float _e77 = _group_1_binding_1_fs.highlight[3u];
    param_16 = _e77;
    float _e78 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_14, param_15, param_16);
    t = _e78;
    float _e79 = t;
    vec4 _e81 = texture(_group_1_binding_6_fs, vec2(vec2(_e79, 0.5)));
    highlight = _e81.x;
    vec3 _e83 = color;
    vec4 _e85 = _group_1_binding_1_fs.highlight;
    float _e87 = highlight;
    color = mix(_e83, _e85.xyz, vec3(_e87));
    vec3 _e90 = color;
    out_color = vec4(_e90.x, _e90.y, _e90.z, 1.0);
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    vec4 v_reflect_clip = _vs2fs_location1;
    vec3 v_normal = _vs2fs_location3;
    vec3 v_world = _vs2fs_location2;
    v_clip_1 = v_clip;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    vec4 _e9 = out_color;
    _fs2p_location0 = _e9;
    return;
}

