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
struct FragmentOutput {
    vec4 member;
    uvec2 member_1;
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

uvec2 out_id_width = uvec2(0u);

layout(std140) uniform ObjectUniforms_block_2Fragment { ObjectUniforms _group_1_binding_0_fs; };

smooth in vec4 _vs2fs_location0;
smooth in vec4 _vs2fs_location1;
smooth in vec3 _vs2fs_location3;
smooth in vec3 _vs2fs_location2;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e34 = object_id;
    uint _e35 = width_px;
    return uvec2(_e34, _e35);
}

vec3 safe_normalize_u0028_vf3_u003b(inout vec3 v) {
    float len2_ = 0.0;
    vec3 local = vec3(0.0);
    vec3 _e35 = v;
    vec3 _e36 = v;
    len2_ = dot(_e35, _e36);
    float _e38 = len2_;
    if ((_e38 > 1e-20)) {
        vec3 _e40 = v;
        float _e41 = len2_;
        local = (_e40 * inversesqrt(_e41));
    } else {
        local = vec3(0.0, 0.0, 0.0);
    }
    vec3 _e44 = local;
    return _e44;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout vec3 normal, inout vec3 to_eye, inout float offset) {
    float n_dot_v = 0.0;
    vec3 param = vec3(0.0);
    vec3 param_1 = vec3(0.0);
    vec3 _e38 = normal;
    param = _e38;
    vec3 _e39 = safe_normalize_u0028_vf3_u003b(param);
    vec3 _e40 = to_eye;
    param_1 = _e40;
    vec3 _e41 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e39, _e41);
    float _e43 = n_dot_v;
    float _e44 = offset;
    return clamp((_e43 + _e44), 0.0, 1.0);
}

mediump float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout mediump vec3 c, inout mediump vec3 weights) {
    mediump float _e35 = weights[0u];
    mediump float _e37 = c[0u];
    mediump float _e40 = weights[1u];
    mediump float _e42 = c[1u];
    mediump float _e46 = weights[2u];
    mediump float _e48 = c[2u];
    return (((_e35 * _e37) + (_e40 * _e42)) + (_e46 * _e48));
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
    mediump vec3 _e48 = reflection;
    param_2 = _e48;
    mediump vec3 _e49 = weights_1;
    param_3 = _e49;
    mediump float _e50 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_r = _e50;
    mediump vec3 _e51 = transmission;
    param_4 = _e51;
    mediump vec3 _e52 = weights_1;
    param_5 = _e52;
    mediump float _e53 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_4, param_5);
    i_t = _e53;
    mediump float _e54 = reflection_important;
    refl = (_e54 >= 0.5);
    bool _e56 = refl;
    mediump vec3 _e57 = reflection;
    mediump vec3 _e58 = transmission;
    important = mix(_e58, _e57, bvec3(_e56));
    bool _e61 = refl;
    mediump float _e62 = i_t;
    mediump float _e63 = i_r;
    i_other = (_e61 ? _e62 : _e63);
    mediump float _e65 = i_r;
    mediump float _e66 = i_t;
    mediump float _e70 = blend[0u];
    if ((abs((_e65 - _e66)) > _e70)) {
        mediump vec3 _e72 = important;
        return _e72;
    }
    mediump float _e73 = i_other;
    mediump float _e75 = blend[1u];
    if ((_e73 <= _e75)) {
        mediump float _e78 = blend[2u];
        local_1 = _e78;
    } else {
        mediump float _e80 = blend[3u];
        local_1 = _e80;
    }
    mediump float _e81 = local_1;
    k = _e81;
    mediump vec3 _e82 = important;
    mediump float _e83 = k;
    mediump float _e84 = i_other;
    return clamp((_e82 * (_e83 * _e84)), vec3(0.0), vec3(1.0));
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_2 = 0.0;
    float _e36 = clip[3u];
    if ((_e36 >= 0.0)) {
        float _e39 = clip[3u];
        local_2 = max(_e39, 1e-6);
    } else {
        float _e42 = clip[3u];
        local_2 = min(_e42, -1e-6);
    }
    float _e44 = local_2;
    w = _e44;
    vec4 _e45 = clip;
    float _e47 = w;
    return ((clamp((_e45.xy / vec2(_e47)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param_6 = vec4(0.0);
    vec4 _e34 = clip_1;
    param_6 = _e34;
    vec2 _e35 = projective_uv_safe_u0028_vf4_u003b(param_6);
    return _e35;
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
    uint param_17 = 0u;
    uint param_18 = 0u;
    vec4 _e51 = v_clip_1;
    param_7 = _e51;
    vec2 _e52 = projective_uv_u0028_vf4_u003b(param_7);
    screen = _e52;
    vec4 _e53 = v_reflect_clip_1;
    param_8 = _e53;
    vec2 _e54 = projective_uv_safe_u0028_vf4_u003b(param_8);
    mirrored = _e54;
    vec2 _e55 = mirrored;
    vec4 _e56 = texture(_group_1_binding_2_fs, vec2(_e55));
    reflection_1 = _e56.xyz;
    vec2 _e58 = screen;
    vec4 _e59 = texture(_group_1_binding_4_fs, vec2(_e58));
    transmission_1 = _e59.xyz;
    vec3 _e61 = reflection_1;
    param_9 = _e61;
    vec3 _e62 = transmission_1;
    param_10 = _e62;
    vec4 _e64 = _group_1_binding_1_fs.weights;
    param_11 = _e64.xyz;
    float _e68 = _group_1_binding_1_fs.weights[3u];
    param_12 = _e68;
    vec4 _e70 = _group_1_binding_1_fs.blend;
    param_13 = _e70;
    vec3 _e71 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_9, param_10, param_11, param_12, param_13);
    color = _e71;
    vec4 _e73 = _group_0_binding_0_fs.camera_pos;
    vec3 _e75 = v_world_1;
    vec3 _e77 = v_normal_1;
    param_14 = _e77;
    param_15 = (_e73.xyz - _e75);
    float _e80 = _group_1_binding_1_fs.highlight[3u];
    param_16 = _e80;
    float _e81 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_14, param_15, param_16);
    t = _e81;
    float _e82 = t;
    vec4 _e84 = texture(_group_1_binding_6_fs, vec2(vec2(_e82, 0.5)));
    highlight = _e84.x;
    vec3 _e86 = color;
    vec4 _e88 = _group_1_binding_1_fs.highlight;
    float _e90 = highlight;
    color = mix(_e86, _e88.xyz, vec3(_e90));
    vec3 _e93 = color;
    out_color = vec4(_e93.x, _e93.y, _e93.z, 1.0);
    uint _e100 = _group_1_binding_0_fs.outline[0u];
    param_17 = _e100;
    uint _e103 = _group_1_binding_0_fs.outline[1u];
    param_18 = _e103;
    uvec2 _e104 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_17, param_18);
    out_id_width = _e104;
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
    vec4 _e10 = out_color;
    uvec2 _e11 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e10, _e11);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

