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
struct FragmentOutput {
    vec4 member;
    uvec2 member_1;
};
vec4 v_clip_1 = vec4(0.0);

uniform highp sampler2D _group_1_binding_4_fs;

vec3 v_world_1 = vec3(0.0);

layout(std140) uniform WaterUniforms_block_0Fragment { WaterUniforms _group_1_binding_1_fs; };

layout(std140) uniform FrameUniforms_block_1Fragment { FrameUniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_1_binding_2_fs;

vec4 out_color = vec4(0.0);

uvec2 out_id_width = uvec2(0u);

layout(std140) uniform ObjectUniforms_block_2Fragment { ObjectUniforms _group_1_binding_0_fs; };

smooth in vec4 _vs2fs_location0;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e26 = object_id;
    uint _e27 = width_px;
    return uvec2(_e26, _e27);
}

vec3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout float mask, inout vec3 water_color, inout vec3 shadow_color) {
    float _e27 = mask;
    vec3 _e29 = shadow_color;
    vec3 _e30 = water_color;
    return mix(_e30, _e29, bvec3((_e27 >= 0.5)));
}

vec2 water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(inout vec2 rg, inout float amplitude, inout vec2 texel) {
    vec2 d = vec2(0.0);
    vec2 _e28 = rg;
    float _e35 = amplitude;
    vec2 _e36 = texel;
    d = (((clamp(_e28, vec2(0.0), vec2(1.0)) * 2.0) - vec2(1.0)) * (_e36 * _e35));
    float _e39 = amplitude;
    vec2 _e41 = d;
    return mix(_e41, vec2(0.0, 0.0), bvec2((_e39 == 0.0)));
}

vec2 water_displacement_coord_u0028_vf2_u003b_vf4_u003b(inout vec2 world_xz, inout vec4 displacement) {
    vec2 _e26 = world_xz;
    float _e28 = displacement[1u];
    vec4 _e30 = displacement;
    return ((_e26 * _e28) + _e30.zw);
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip) {
    vec4 _e25 = clip;
    float _e28 = clip[3u];
    return (((_e25.xy / vec2(_e28)) * 0.5) + vec2(0.5));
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
    uint param_9 = 0u;
    uint param_10 = 0u;
    vec4 _e39 = v_clip_1;
    param = _e39;
    vec2 _e40 = projective_uv_u0028_vf4_u003b(param);
    uv = _e40;
    vec3 _e41 = v_world_1;
    param_1 = _e41.xz;
    vec4 _e44 = _group_1_binding_1_fs.displacement;
    param_2 = _e44;
    vec2 _e45 = water_displacement_coord_u0028_vf2_u003b_vf4_u003b(param_1, param_2);
    vec4 _e46 = texture(_group_1_binding_4_fs, vec2(_e45));
    rg_1 = _e46.xy;
    vec2 _e48 = rg_1;
    param_3 = _e48;
    float _e51 = _group_1_binding_1_fs.displacement[0u];
    param_4 = _e51;
    vec4 _e53 = _group_0_binding_0_fs.viewport;
    param_5 = _e53.zw;
    vec2 _e55 = water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(param_3, param_4, param_5);
    offset = _e55;
    vec2 _e56 = uv;
    vec2 _e57 = offset;
    vec4 _e59 = texture(_group_1_binding_2_fs, vec2((_e56 + _e57)));
    mask_1 = _e59.w;
    float _e61 = mask_1;
    param_6 = _e61;
    vec4 _e63 = _group_1_binding_1_fs.water_color;
    param_7 = _e63.xyz;
    vec4 _e66 = _group_1_binding_1_fs.shadow_color;
    param_8 = _e66.xyz;
    vec3 _e68 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_6, param_7, param_8);
    out_color = vec4(_e68.x, _e68.y, _e68.z, 1.0);
    uint _e75 = _group_1_binding_0_fs.outline[0u];
    param_9 = _e75;
    uint _e78 = _group_1_binding_0_fs.outline[1u];
    param_10 = _e78;
    uvec2 _e79 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_9, param_10);
    out_id_width = _e79;
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    vec3 v_world = _vs2fs_location1;
    v_clip_1 = v_clip;
    v_world_1 = v_world;
    main_1();
    vec4 _e6 = out_color;
    uvec2 _e7 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e6, _e7);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

