#version 310 es

precision highp float;
precision highp int;

struct OutlineUniforms {
    vec4 color;
};
uniform highp usampler2D _group_0_binding_1_fs;

vec4 gen_gl_FragCoord_1 = vec4(0.0);

vec4 out_mask = vec4(0.0);

layout(std140) uniform OutlineUniforms_block_0Fragment { OutlineUniforms _group_0_binding_0_fs; };

layout(location = 0) out vec4 _fs2p_location0;

float outline_coverage_u0028_ut21_u003b_vi2_u003b(highp usampler2D ids, inout ivec2 p) {
    ivec2 last = ivec2(0);
    uint self_id = 0u;
    float cover = 0.0;
    int dy = 0;
    int dx = 0;
    ivec2 q = ivec2(0);
    uvec2 texel = uvec2(0u);
    int width = 0;
    bool phi_87_ = false;
    bool phi_101_ = false;
    last = (ivec2(uvec2(textureSize(ids, 0).xy)) - ivec2(1, 1));
    ivec2 _e29 = p;
    uvec4 _e30 = texelFetch(ids, _e29, 0);
    self_id = _e30.x;
    cover = 0.0;
    dy = -32;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e74 = dy;
            dy = (_e74 + 1);
        }
        loop_init = false;
        int _e32 = dy;
        if ((_e32 <= 32)) {
            dx = -32;
            bool loop_init_1 = true;
            while(true) {
                if (!loop_init_1) {
                    int _e72 = dx;
                    dx = (_e72 + 1);
                }
                loop_init_1 = false;
                int _e34 = dx;
                if ((_e34 <= 32)) {
                    ivec2 _e36 = p;
                    int _e37 = dx;
                    int _e38 = dy;
                    ivec2 _e41 = last;
                    q = min(max((_e36 + ivec2(_e37, _e38)), ivec2(0, 0)), _e41);
                    ivec2 _e43 = q;
                    uvec4 _e44 = texelFetch(ids, _e43, 0);
                    texel = _e44.xy;
                    uint _e47 = texel[1u];
                    width = min(int(_e47), 32);
                    uint _e51 = texel[0u];
                    uint _e52 = self_id;
                    bool _e53 = (_e51 != _e52);
                    phi_87_ = _e53;
                    if (_e53) {
                        uint _e55 = texel[0u];
                        phi_87_ = (_e55 != 0u);
                    }
                    bool _e58 = phi_87_;
                    phi_101_ = _e58;
                    if (_e58) {
                        int _e59 = dx;
                        int _e60 = dx;
                        int _e62 = dy;
                        int _e63 = dy;
                        int _e66 = width;
                        int _e67 = width;
                        phi_101_ = (((_e59 * _e60) + (_e62 * _e63)) <= (_e66 * _e67));
                    }
                    bool _e71 = phi_101_;
                    if (_e71) {
                        cover = 1.0;
                    }
                    continue;
                } else {
                    break;
                }
            }
            continue;
        } else {
            break;
        }
    }
    float _e76 = cover;
    return _e76;
}

void main_1() {
    float cover_1 = 0.0;
    ivec2 param = ivec2(0);
    vec4 _e18 = gen_gl_FragCoord_1;
    param = ivec2(_e18.xy);
    float _e21 = outline_coverage_u0028_ut21_u003b_vi2_u003b(_group_0_binding_1_fs, param);
    cover_1 = _e21;
    vec4 _e23 = _group_0_binding_0_fs.color;
    vec3 _e24 = _e23.xyz;
    float _e25 = cover_1;
    float _e28 = _group_0_binding_0_fs.color[3u];
    out_mask = vec4(_e24.x, _e24.y, _e24.z, (_e25 * _e28));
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

