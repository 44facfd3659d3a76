#version 300 es

precision highp float;
precision highp int;

struct WaterUniforms {
    vec4 water_color;
    vec4 shadow_color;
    vec4 displacement;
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

uniform highp sampler2D _group_1_binding_4_fs;

vec3 v_world_1 = vec3(0.0);

layout(std140) uniform WaterUniforms_block_0Fragment { WaterUniforms _group_1_binding_1_fs; };

layout(std140) uniform FrameUniforms_block_1Fragment { FrameUniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_1_binding_2_fs;

vec4 out_color = vec4(0.0);

smooth in vec4 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout float mask, inout vec3 water_color, inout vec3 shadow_color) {
    float _e25 = mask;
    vec3 _e27 = shadow_color;
    vec3 _e28 = water_color;
    return mix(_e28, _e27, bvec3((_e25 >= 0.5)));
}

vec2 water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(inout vec2 rg, inout float amplitude, inout vec2 texel) {
    vec2 d = vec2(0.0);
    vec2 _e26 = rg;
    float _e33 = amplitude;
    vec2 _e34 = texel;
    d = (((clamp(_e26, vec2(0.0), vec2(1.0)) * 2.0) - vec2(1.0)) * (_e34 * _e33));
    float _e37 = amplitude;
    vec2 _e39 = d;
    return mix(_e39, vec2(0.0, 0.0), bvec2((_e37 == 0.0)));
}

vec2 water_displacement_coord_u0028_vf2_u003b_vf4_u003b(inout vec2 world_xz, inout vec4 displacement) {
    vec2 _e24 = world_xz;
    float _e26 = displacement[1u];
    vec4 _e28 = displacement;
    return ((_e24 * _e26) + _e28.zw);
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip) {
    vec4 _e23 = clip;
    float _e26 = clip[3u];
    return (((_e23.xy / vec2(_e26)) * 0.5) + vec2(0.5));
}

void main_1() {
    vec2 uv = vec2(0.0);
    vec4 param = vec4(0.0);
    vec2 rg_1 = vec2(0.0);
    vec2 param_1 = vec2(0.0);
    vec4 param_2 = vec4(0.0);
    vec2 offset = vec2(0.0);
    vec2 param_3 = vec2(0.0);
    float param_4 = 0.0;
    vec2 param_5 = vec2(0.0);
    float mask_1 = 0.0;
    float param_6 = 0.0;
    vec3 param_7 = vec3(0.0);
    vec3 param_8 = vec3(0.0);
    vec4 _e35 = v_clip_1;
    param = _e35;
    vec2 _e36 = projective_uv_u0028_vf4_u003b(param);
    uv = _e36;
    vec3 _e37 = v_world_1;
    param_1 = _e37.xz;
    vec4 _e40 = _group_1_binding_1_fs.displacement;
    param_2 = _e40;
    vec2 _e41 = water_displacement_coord_u0028_vf2_u003b_vf4_u003b(param_1, param_2);
    vec4 _e42 = texture(_group_1_binding_4_fs, vec2(_e41));
    rg_1 = _e42.xy;
    vec2 _e44 = rg_1;
    param_3 = _e44;
    float _e47 = _group_1_binding_1_fs.displacement[0u];
    param_4 = _e47;
    vec4 _e49 = _group_0_binding_0_fs.viewport;
    param_5 = _e49.zw;
    vec2 _e51 = water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(param_3, param_4, param_5);
    offset = _e51;
    vec2 _e52 = uv;
    vec2 _e53 = offset;
    vec4 _e55 = texture(_group_1_binding_2_fs, vec2((_e52 + _e53)));
    mask_1 = _e55.w;
    float _e57 = mask_1;
    param_6 = _e57;
    vec4 _e59 = _group_1_binding_1_fs.water_color;
    param_7 = _e59.xyz;
    vec4 _e62 = _group_1_binding_1_fs.shadow_color;
    param_8 = _e62.xyz;
    vec3 _e64 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_6, param_7, param_8);
    out_color = vec4(_e64.x, _e64.y, _e64.z, 1.0);
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    vec3 v_world = _vs2fs_location1;
    v_clip_1 = v_clip;
    v_world_1 = v_world;
    main_1();
    vec4 _e5 = out_color;
    _fs2p_location0 = _e5;
    return;
}

