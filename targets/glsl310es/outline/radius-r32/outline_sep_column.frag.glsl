#version 310 es

precision highp float;
precision highp int;

struct OutlineUniforms {
    vec4 color;
};
struct OutlineSearchUniforms {
    ivec4 search;
};
uniform highp usampler2D _group_0_binding_1_fs;

uniform highp usampler2D _group_0_binding_3_fs;

vec4 gen_gl_FragCoord_1 = vec4(0.0);

vec4 out_mask = vec4(0.0);

layout(std140) uniform OutlineUniforms_block_0Fragment { OutlineUniforms _group_0_binding_0_fs; };

layout(location = 0) out vec4 _fs2p_location0;

float outline_separable_column_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b(highp usampler2D ids, highp usampler2D rows, inout ivec2 p, inout int radius) {
    uint self_id = 0u;
    int last = 0;
    float cover = 0.0;
    int dy = 0;
    int y = 0;
    uvec2 c = uvec2(0u);
    uint pick = 0u;
    uint local = 0u;
    bool phi_90_ = false;
    bool phi_108_ = false;
    bool phi_119_ = false;
    ivec2 _e30 = p;
    uvec4 _e31 = texelFetch(ids, _e30, 0);
    self_id = (_e31.x & 2097151u);
    last = (ivec2(uvec2(textureSize(rows, 0).xy)).y - 1);
    cover = 0.0;
    int _e38 = radius;
    dy = -(_e38);
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e92 = dy;
            dy = (_e92 + 1);
        }
        loop_init = false;
        int _e40 = dy;
        int _e41 = radius;
        if ((_e40 <= _e41)) {
            int _e44 = p[1u];
            int _e45 = dy;
            y = (_e44 + _e45);
            int _e47 = y;
            int _e49 = y;
            int _e50 = last;
            if (((_e47 < 0) || (_e49 > _e50))) {
                continue;
            }
            int _e54 = p[0u];
            int _e55 = y;
            uvec4 _e57 = texelFetch(rows, ivec2(_e54, _e55), 0);
            c = _e57.xy;
            uint _e60 = c[0u];
            bool _e61 = (_e60 != 4294967295u);
            phi_90_ = _e61;
            if (_e61) {
                uint _e63 = c[0u];
                uint _e65 = self_id;
                phi_90_ = ((_e63 & 2097151u) != _e65);
            }
            bool _e68 = phi_90_;
            if (_e68) {
                uint _e70 = c[0u];
                local = _e70;
            } else {
                uint _e72 = c[1u];
                local = _e72;
            }
            uint _e73 = local;
            pick = _e73;
            uint _e74 = pick;
            bool _e75 = (_e74 != 4294967295u);
            phi_108_ = _e75;
            if (_e75) {
                uint _e76 = pick;
                uint _e78 = self_id;
                phi_108_ = ((_e76 & 2097151u) != _e78);
            }
            bool _e81 = phi_108_;
            phi_119_ = _e81;
            if (_e81) {
                int _e82 = dy;
                int _e83 = dy;
                uint _e85 = pick;
                phi_119_ = ((_e82 * _e83) <= int((_e85 >> 21u)));
            }
            bool _e91 = phi_119_;
            if (_e91) {
                cover = 1.0;
            }
            continue;
        } else {
            break;
        }
    }
    float _e94 = cover;
    return _e94;
}

void main_1() {
    float cover_1 = 0.0;
    ivec2 param = ivec2(0);
    int param_1 = 0;
    vec4 _e21 = gen_gl_FragCoord_1;
    param = ivec2(_e21.xy);
    param_1 = 32;
    float _e24 = outline_separable_column_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b(_group_0_binding_1_fs, _group_0_binding_3_fs, param, param_1);
    cover_1 = _e24;
    vec4 _e26 = _group_0_binding_0_fs.color;
    vec3 _e27 = _e26.xyz;
    float _e28 = cover_1;
    float _e31 = _group_0_binding_0_fs.color[3u];
    out_mask = vec4(_e27.x, _e27.y, _e27.z, (_e28 * _e31));
    return;
}

void main() {
    vec4 gen_gl_FragCoord = gl_FragCoord;
    gen_gl_FragCoord_1 = gen_gl_FragCoord;
    main_1();
    vec4 _e3 = out_mask;
    _fs2p_location0 = _e3;
    return;
}

