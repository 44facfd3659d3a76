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
vec4 gen_gl_FragCoord_1 = vec4(0.0);

uniform highp sampler2D _group_1_binding_4_fs;

layout(std140) uniform WaterUniforms_block_0Fragment { WaterUniforms _group_1_binding_1_fs; };

uniform highp sampler2D _group_1_binding_2_fs;

layout(std140) uniform FrameUniforms_block_1Fragment { FrameUniforms _group_0_binding_0_fs; };

vec4 out_color = vec4(0.0);

layout(location = 0) out vec4 _fs2p_location0;

mediump vec3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout mediump float mask, inout mediump vec3 water_color, inout mediump vec3 shadow_color) {
    mediump float _e24 = mask;
    mediump vec3 _e26 = shadow_color;
    mediump vec3 _e27 = water_color;
    return mix(_e27, _e26, bvec3((_e24 >= 0.5)));
}

float water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(highp sampler2D mask_1, inout ivec2 pixel, inout ivec2 viewport) {
    ivec2 size = ivec2(0);
    ivec2 q = ivec2(0);
    size = ivec2(uvec2(textureSize(mask_1, 0).xy));
    ivec2 _e28 = pixel;
    ivec2 _e29 = viewport;
    ivec2 _e33 = size;
    ivec2 _e35 = viewport;
    q = ((min(max(_e28, ivec2(0, 0)), (_e29 - ivec2(1))) * _e33) / max(_e35, ivec2(1, 1)));
    ivec2 _e38 = q;
    ivec2 _e39 = size;
    vec4 _e43 = texelFetch(mask_1, min(max(_e38, ivec2(0, 0)), (_e39 - ivec2(1))), 0);
    return _e43.w;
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
    float _e36 = displacement[1u];
    cell = max(int(_e36), 1);
    int _e40 = pixel_1[0u];
    int _e42 = cell;
    float _e45 = displacement[2u];
    tx = ((max(_e40, 0) / _e42) + max(int(_e45), 0));
    int _e50 = pixel_1[1u];
    int _e52 = cell;
    float _e55 = displacement[3u];
    ty = ((max(_e50, 0) / _e52) + max(int(_e55), 0));
    int _e59 = tx;
    int _e60 = tx;
    int _e62 = size_1[0u];
    int _e65 = size_1[0u];
    int _e68 = ty;
    int _e69 = ty;
    int _e71 = size_1[1u];
    int _e74 = size_1[1u];
    t = ivec2((_e59 - ((_e60 / _e62) * _e65)), (_e68 - ((_e69 / _e71) * _e74)));
    ivec2 _e78 = t;
    vec4 _e79 = texelFetch(tex, _e78, 0);
    rg = _e79.xy;
    float _e82 = rg[0u];
    kx = int(roundEven((_e82 * 255.0)));
    float _e87 = rg[1u];
    ky = int(roundEven((_e87 * 255.0)));
    float _e92 = displacement[0u];
    amplitude = int(_e92);
    int _e94 = kx;
    int _e95 = kx;
    int _e98 = amplitude;
    int _e101 = ky;
    int _e102 = ky;
    int _e105 = amplitude;
    return ivec2(((((_e94 + _e95) - 255) * _e98) / 255), ((((_e101 + _e102) - 255) * _e105) / 255));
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
    vec4 _e31 = gen_gl_FragCoord_1;
    pixel_2 = ivec2(_e31.xy);
    ivec2 _e34 = pixel_2;
    param = _e34;
    vec4 _e36 = _group_1_binding_1_fs.displacement;
    param_1 = _e36;
    ivec2 _e37 = water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(_group_1_binding_4_fs, param, param_1);
    offset = _e37;
    ivec2 _e38 = pixel_2;
    ivec2 _e39 = offset;
    vec4 _e42 = _group_0_binding_0_fs.viewport;
    param_2 = (_e38 + _e39);
    param_3 = ivec2(_e42.xy);
    float _e45 = water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(_group_1_binding_2_fs, param_2, param_3);
    mask_2 = _e45;
    float _e46 = mask_2;
    param_4 = _e46;
    vec4 _e48 = _group_1_binding_1_fs.water_color;
    param_5 = _e48.xyz;
    vec4 _e51 = _group_1_binding_1_fs.shadow_color;
    param_6 = _e51.xyz;
    vec3 _e53 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_4, param_5, param_6);
    out_color = vec4(_e53.x, _e53.y, _e53.z, 1.0);
    return;
}

void main() {
    vec4 gen_gl_FragCoord = gl_FragCoord;
    gen_gl_FragCoord_1 = gen_gl_FragCoord;
    main_1();
    vec4 _e3 = out_color;
    _fs2p_location0 = _e3;
    return;
}

