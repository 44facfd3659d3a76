#version 310 es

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
vec4 gen_gl_FragCoord_1 = vec4(0.0);

uniform highp sampler2D _group_1_binding_4_fs;

layout(std140) uniform WaterUniforms_block_0Fragment { WaterUniforms _group_1_binding_1_fs; };

uniform highp sampler2D _group_1_binding_2_fs;

layout(std140) uniform FrameUniforms_block_1Fragment { FrameUniforms _group_0_binding_0_fs; };

vec4 out_color = vec4(0.0);

uvec2 out_id_width = uvec2(0u);

layout(std140) uniform ObjectUniforms_block_2Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e25 = object_id;
    uint _e26 = width_px;
    return uvec2(_e25, _e26);
}

mediump vec3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout mediump float mask, inout mediump vec3 water_color, inout mediump vec3 shadow_color) {
    mediump float _e26 = mask;
    mediump vec3 _e28 = shadow_color;
    mediump vec3 _e29 = water_color;
    return mix(_e29, _e28, bvec3((_e26 >= 0.5)));
}

float water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(highp sampler2D mask_1, inout ivec2 pixel, inout ivec2 viewport) {
    ivec2 size = ivec2(0);
    ivec2 q = ivec2(0);
    size = ivec2(uvec2(textureSize(mask_1, 0).xy));
    ivec2 _e30 = pixel;
    ivec2 _e31 = viewport;
    ivec2 _e35 = size;
    ivec2 _e37 = viewport;
    q = ((min(max(_e30, ivec2(0, 0)), (_e31 - ivec2(1))) * _e35) / max(_e37, ivec2(1, 1)));
    ivec2 _e40 = q;
    ivec2 _e41 = size;
    vec4 _e45 = texelFetch(mask_1, min(max(_e40, ivec2(0, 0)), (_e41 - ivec2(1))), 0);
    return _e45.w;
}

ivec2 water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(highp sampler2D tex, inout ivec2 pixel_1, inout vec4 displacement) {
    ivec2 size_1 = ivec2(0);
    int cell = 0;
    int tx = 0;
    int ty = 0;
    ivec2 t = ivec2(0);
    vec2 rg = vec2(0.0);
    int kx = 0;
    int ky = 0;
    int amplitude = 0;
    size_1 = ivec2(uvec2(textureSize(tex, 0).xy));
    float _e38 = displacement[1u];
    cell = max(int(_e38), 1);
    int _e42 = pixel_1[0u];
    int _e44 = cell;
    float _e47 = displacement[2u];
    tx = ((max(_e42, 0) / _e44) + max(int(_e47), 0));
    int _e52 = pixel_1[1u];
    int _e54 = cell;
    float _e57 = displacement[3u];
    ty = ((max(_e52, 0) / _e54) + max(int(_e57), 0));
    int _e61 = tx;
    int _e62 = tx;
    int _e64 = size_1[0u];
    int _e67 = size_1[0u];
    int _e70 = ty;
    int _e71 = ty;
    int _e73 = size_1[1u];
    int _e76 = size_1[1u];
    t = ivec2((_e61 - ((_e62 / _e64) * _e67)), (_e70 - ((_e71 / _e73) * _e76)));
    ivec2 _e80 = t;
    vec4 _e81 = texelFetch(tex, _e80, 0);
    rg = _e81.xy;
    float _e84 = rg[0u];
    kx = int(roundEven((_e84 * 255.0)));
    float _e89 = rg[1u];
    ky = int(roundEven((_e89 * 255.0)));
    float _e94 = displacement[0u];
    amplitude = int(_e94);
    int _e96 = kx;
    int _e97 = kx;
    int _e100 = amplitude;
    int _e103 = ky;
    int _e104 = ky;
    int _e107 = amplitude;
    return ivec2(((((_e96 + _e97) - 255) * _e100) / 255), ((((_e103 + _e104) - 255) * _e107) / 255));
}

void main_1() {
    ivec2 pixel_2 = ivec2(0);
    ivec2 offset = ivec2(0);
    ivec2 param = ivec2(0);
    vec4 param_1 = vec4(0.0);
    float mask_2 = 0.0;
    ivec2 param_2 = ivec2(0);
    ivec2 param_3 = ivec2(0);
    float param_4 = 0.0;
    vec3 param_5 = vec3(0.0);
    vec3 param_6 = vec3(0.0);
    uint param_7 = 0u;
    uint param_8 = 0u;
    vec4 _e35 = gen_gl_FragCoord_1;
    pixel_2 = ivec2(_e35.xy);
    ivec2 _e38 = pixel_2;
    param = _e38;
    vec4 _e40 = _group_1_binding_1_fs.displacement;
    param_1 = _e40;
    ivec2 _e41 = water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(_group_1_binding_4_fs, param, param_1);
    offset = _e41;
    ivec2 _e42 = pixel_2;
    ivec2 _e43 = offset;
    vec4 _e46 = _group_0_binding_0_fs.viewport;
    param_2 = (_e42 + _e43);
    param_3 = ivec2(_e46.xy);
    float _e49 = water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(_group_1_binding_2_fs, param_2, param_3);
    mask_2 = _e49;
    float _e50 = mask_2;
    param_4 = _e50;
    vec4 _e52 = _group_1_binding_1_fs.water_color;
    param_5 = _e52.xyz;
    vec4 _e55 = _group_1_binding_1_fs.shadow_color;
    param_6 = _e55.xyz;
    vec3 _e57 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_4, param_5, param_6);
    out_color = vec4(_e57.x, _e57.y, _e57.z, 1.0);
    uint _e64 = _group_1_binding_0_fs.outline[0u];
    param_7 = _e64;
    uint _e67 = _group_1_binding_0_fs.outline[1u];
    param_8 = _e67;
    uvec2 _e68 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_7, param_8);
    out_id_width = _e68;
    return;
}

void main() {
    vec4 gen_gl_FragCoord = gl_FragCoord;
    gen_gl_FragCoord_1 = gen_gl_FragCoord;
    main_1();
    vec4 _e4 = out_color;
    uvec2 _e5 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e4, _e5);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

