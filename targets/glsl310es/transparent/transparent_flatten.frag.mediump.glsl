#version 310 es

precision highp float;
precision highp int;

struct TransparentUniforms {
    mat4x4 inv_view_proj;
    vec4 center;
    vec4 axis_u;
    vec4 axis_v;
    vec4 highlight;
    vec4 flatten;
    vec4 fade;
};
struct FrameUniforms {
    mat4x4 view_proj;
    mat4x4 view;
    vec4 camera_pos;
    vec4 light_dir;
    vec4 light_color;
    vec4 viewport;
};
vec4 gen_gl_FragCoord_1 = vec4(0.0);

uniform highp sampler2D _group_1_binding_2_fs;

layout(std140) uniform TransparentUniforms_block_0Fragment { TransparentUniforms _group_1_binding_1_fs; };

layout(std140) uniform FrameUniforms_block_1Fragment { FrameUniforms _group_0_binding_0_fs; };

vec4 out_color = vec4(0.0);

layout(location = 0) out vec4 _fs2p_location0;

mediump float transparent_screen_tone_u0028_vi2_u003b(inout ivec2 pixel) {
    int x = 0;
    int y = 0;
    int xy = 0;
    int b = 0;
    int _e29 = pixel[0u];
    x = (_e29 & 3);
    int _e32 = pixel[1u];
    y = (_e32 & 3);
    int _e34 = x;
    int _e35 = y;
    xy = (_e34 ^ _e35);
    int _e37 = xy;
    int _e41 = y;
    int _e46 = xy;
    int _e51 = y;
    b = (((((_e37 & 1) << uint(3)) | ((_e41 & 1) << uint(2))) | ((_e46 & 2) >> uint(0))) | ((_e51 & 2) >> uint(1)));
    int _e56 = b;
    return ((float(_e56) + 0.5) / 16.0);
}

float transparent_flatten_weight_u0028_mf44_u003b_vf3_u003b_vf2_u003b_f1_u003b_vf2_u003b(inout mat4x4 inv_view_proj, inout vec3 eye, inout vec2 uv, inout float depth, inout vec2 fade) {
    vec4 p = vec4(0.0);
    float d = 0.0;
    float span = 0.0;
    mat4x4 _e31 = inv_view_proj;
    vec2 _e32 = uv;
    vec2 _e35 = ((_e32 * 2.0) - vec2(1.0));
    float _e36 = depth;
    p = (_e31 * vec4(_e35.x, _e35.y, _e36, 1.0));
    float _e42 = p[3u];
    if (!((abs(_e42) > 1e-30))) {
        return 1.0;
    }
    vec4 _e46 = p;
    float _e49 = p[3u];
    vec3 _e52 = eye;
    d = length(((_e46.xyz / vec3(_e49)) - _e52));
    float _e56 = fade[1u];
    float _e58 = fade[0u];
    span = (_e56 - _e58);
    float _e60 = span;
    if (!((_e60 > 0.0))) {
        float _e63 = d;
        float _e65 = fade[0u];
        return ((_e63 >= _e65) ? 1.0 : 0.0);
    }
    float _e68 = d;
    float _e70 = fade[0u];
    float _e72 = span;
    return clamp(((_e68 - _e70) / _e72), 0.0, 1.0);
}

void main_1() {
    ivec2 pixel_1 = ivec2(0);
    float behind = 0.0;
    float weight = 0.0;
    mat4x4 param = mat4x4(0.0);
    vec3 param_1 = vec3(0.0);
    vec2 param_2 = vec2(0.0);
    float param_3 = 0.0;
    vec2 param_4 = vec2(0.0);
    ivec2 param_5 = ivec2(0);
    vec4 _e32 = gen_gl_FragCoord_1;
    pixel_1 = ivec2(_e32.xy);
    ivec2 _e35 = pixel_1;
    vec4 _e36 = texelFetch(_group_1_binding_2_fs, _e35, 0);
    behind = _e36.x;
    float _e38 = behind;
    float _e40 = gen_gl_FragCoord_1[2u];
    float _e42 = behind;
    if (!(((_e38 > _e40) && (_e42 < 1.0)))) {
        discard;
    }
    vec4 _e46 = gen_gl_FragCoord_1;
    vec4 _e49 = _group_0_binding_0_fs.viewport;
    mat4x4 _e53 = _group_1_binding_1_fs.inv_view_proj;
    param = _e53;
    vec4 _e55 = _group_0_binding_0_fs.camera_pos;
    param_1 = _e55.xyz;
    param_2 = (_e46.xy * _e49.zw);
    float _e57 = behind;
    param_3 = _e57;
    vec4 _e59 = _group_1_binding_1_fs.fade;
    param_4 = _e59.xy;
    float _e61 = transparent_flatten_weight_u0028_mf44_u003b_vf3_u003b_vf2_u003b_f1_u003b_vf2_u003b(param, param_1, param_2, param_3, param_4);
    weight = _e61;
    float _e62 = weight;
    ivec2 _e63 = pixel_1;
    param_5 = _e63;
    float _e64 = transparent_screen_tone_u0028_vi2_u003b(param_5);
    if (!((_e62 > _e64))) {
        discard;
    }
    vec4 _e68 = _group_1_binding_1_fs.flatten;
    vec3 _e69 = _e68.xyz;
    out_color = vec4(_e69.x, _e69.y, _e69.z, 1.0);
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

