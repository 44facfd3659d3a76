#version 300 es

precision highp float;
precision highp int;

struct OutlineUniforms {
    vec4 color;
};
struct OutlineSearchUniforms {
    ivec4 search;
};
uvec2 out_candidates = uvec2(0u);

uniform highp usampler2D _group_0_binding_1_fs;

vec4 gen_gl_FragCoord_1 = vec4(0.0);

layout(location = 0) out uvec2 _fs2p_location0;

uint outline_separable_pack_u0028_i1_u003b_u1_u003b(inout int key, inout uint id) {
    uint local = 0u;
    uint _e20 = id;
    if ((_e20 == 0u)) {
        local = 4294967295u;
    } else {
        int _e22 = key;
        uint _e27 = id;
        local = ((uint(-(_e22)) << 21u) | (_e27 & 2097151u));
    }
    uint _e30 = local;
    return _e30;
}

void outline_separable_insert_u0028_vi2_u003b_vu2_u003b_i1_u003b_u1_u003b(inout ivec2 key_1, inout uvec2 id_1, inout int k, inout uint i) {
    uint _e21 = i;
    uint _e23 = id_1[0u];
    if ((_e21 == _e23)) {
        int _e26 = key_1[0u];
        int _e27 = k;
        key_1[0u] = min(_e26, _e27);
    } else {
        int _e30 = k;
        int _e32 = key_1[0u];
        if ((_e30 < _e32)) {
            int _e34 = k;
            int _e36 = key_1[0u];
            key_1 = ivec2(_e34, _e36);
            uint _e38 = i;
            uint _e40 = id_1[0u];
            id_1 = uvec2(_e38, _e40);
        } else {
            uint _e42 = i;
            uint _e44 = id_1[1u];
            if ((_e42 == _e44)) {
                int _e47 = key_1[1u];
                int _e48 = k;
                key_1[1u] = min(_e47, _e48);
            } else {
                int _e51 = k;
                int _e53 = key_1[1u];
                if ((_e51 < _e53)) {
                    int _e55 = k;
                    key_1[1u] = _e55;
                    uint _e57 = i;
                    id_1[1u] = _e57;
                }
            }
        }
    }
    return;
}

uvec2 outline_separable_row_u0028_ut21_u003b_vi2_u003b_i1_u003b(highp usampler2D ids, inout ivec2 p, inout int radius) {
    int last = 0;
    ivec2 key_2 = ivec2(0);
    uvec2 id_2 = uvec2(0u);
    int dx = 0;
    int x = 0;
    uvec2 texel = uvec2(0u);
    int w = 0;
    int k_1 = 0;
    ivec2 param = ivec2(0);
    uvec2 param_1 = uvec2(0u);
    int param_2 = 0;
    uint param_3 = 0u;
    int param_4 = 0;
    uint param_5 = 0u;
    int param_6 = 0;
    uint param_7 = 0u;
    last = (ivec2(uvec2(textureSize(ids, 0).xy)).x - 1);
    key_2 = ivec2(1, 1);
    id_2 = uvec2(0u, 0u);
    int _e40 = radius;
    dx = -(_e40);
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e86 = dx;
            dx = (_e86 + 1);
        }
        loop_init = false;
        int _e42 = dx;
        int _e43 = radius;
        if ((_e42 <= _e43)) {
            int _e46 = p[0u];
            int _e47 = dx;
            x = (_e46 + _e47);
            int _e49 = x;
            int _e51 = x;
            int _e52 = last;
            if (((_e49 < 0) || (_e51 > _e52))) {
                continue;
            }
            int _e55 = x;
            int _e57 = p[1u];
            uvec4 _e59 = texelFetch(ids, ivec2(_e55, _e57), 0);
            texel = _e59.xy;
            uint _e62 = texel[1u];
            int _e64 = radius;
            w = min(int(_e62), _e64);
            int _e66 = dx;
            int _e67 = dx;
            int _e69 = w;
            int _e70 = w;
            k_1 = ((_e66 * _e67) - (_e69 * _e70));
            uint _e74 = texel[0u];
            int _e76 = k_1;
            if (((_e74 != 0u) && (_e76 <= 0))) {
                ivec2 _e79 = key_2;
                param = _e79;
                uvec2 _e80 = id_2;
                param_1 = _e80;
                int _e81 = k_1;
                param_2 = _e81;
                uint _e83 = texel[0u];
                param_3 = _e83;
                outline_separable_insert_u0028_vi2_u003b_vu2_u003b_i1_u003b_u1_u003b(param, param_1, param_2, param_3);
                ivec2 _e84 = param;
                key_2 = _e84;
                uvec2 _e85 = param_1;
                id_2 = _e85;
            }
            continue;
        } else {
            break;
        }
    }
    int _e89 = key_2[0u];
    param_4 = _e89;
    uint _e91 = id_2[0u];
    param_5 = _e91;
    uint _e92 = outline_separable_pack_u0028_i1_u003b_u1_u003b(param_4, param_5);
    int _e94 = key_2[1u];
    param_6 = _e94;
    uint _e96 = id_2[1u];
    param_7 = _e96;
    uint _e97 = outline_separable_pack_u0028_i1_u003b_u1_u003b(param_6, param_7);
    return uvec2(_e92, _e97);
}

void main_1() {
    ivec2 param_8 = ivec2(0);
    int param_9 = 0;
    vec4 _e19 = gen_gl_FragCoord_1;
    param_8 = ivec2(_e19.xy);
    param_9 = 32;
    uvec2 _e22 = outline_separable_row_u0028_ut21_u003b_vi2_u003b_i1_u003b(_group_0_binding_1_fs, param_8, param_9);
    out_candidates = _e22;
    return;
}

void main() {
    vec4 gen_gl_FragCoord = gl_FragCoord;
    gen_gl_FragCoord_1 = gen_gl_FragCoord;
    main_1();
    uvec2 _e3 = out_candidates;
    _fs2p_location0 = _e3;
    return;
}

