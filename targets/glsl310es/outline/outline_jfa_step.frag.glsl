#version 310 es

precision highp float;
precision highp int;

struct OutlineCandidates {
    ivec2 key;
    uvec2 id;
    uvec2 pos;
};
struct OutlineSearchUniforms {
    ivec4 search;
};
struct OutlineUniforms {
    vec4 color;
};
uniform highp usampler2D _group_0_binding_1_fs;

uniform highp usampler2D _group_0_binding_3_fs;

vec4 gen_gl_FragCoord_1 = vec4(0.0);

layout(std140) uniform OutlineSearchUniforms_block_0Fragment { OutlineSearchUniforms _group_0_binding_4_fs; };

uvec2 out_candidates = uvec2(0u);

layout(location = 0) out uvec2 _fs2p_location0;

bool outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(inout int ka, inout uint ia, inout uint pa, inout int kb, inout uint ib, inout uint pb) {
    bool phi_118_ = false;
    bool phi_119_ = false;
    bool phi_120_ = false;
    int _e29 = ka;
    int _e30 = kb;
    bool _e31 = (_e29 < _e30);
    phi_120_ = _e31;
    if (!(_e31)) {
        int _e33 = ka;
        int _e34 = kb;
        bool _e35 = (_e33 == _e34);
        phi_119_ = _e35;
        if (_e35) {
            uint _e36 = ia;
            uint _e37 = ib;
            bool _e38 = (_e36 < _e37);
            phi_118_ = _e38;
            if (!(_e38)) {
                uint _e40 = ia;
                uint _e41 = ib;
                uint _e43 = pa;
                uint _e44 = pb;
                phi_118_ = ((_e40 == _e41) && (_e43 < _e44));
            }
            bool _e48 = phi_118_;
            phi_119_ = _e48;
        }
        bool _e50 = phi_119_;
        phi_120_ = _e50;
    }
    bool _e52 = phi_120_;
    return _e52;
}

OutlineCandidates outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(inout OutlineCandidates b, inout int k, inout uint i, inout uint s) {
    int param = 0;
    uint param_1 = 0u;
    uint param_2 = 0u;
    int param_3 = 0;
    uint param_4 = 0u;
    uint param_5 = 0u;
    int param_6 = 0;
    uint param_7 = 0u;
    uint param_8 = 0u;
    int param_9 = 0;
    uint param_10 = 0u;
    uint param_11 = 0u;
    int param_12 = 0;
    uint param_13 = 0u;
    uint param_14 = 0u;
    int param_15 = 0;
    uint param_16 = 0u;
    uint param_17 = 0u;
    int param_18 = 0;
    uint param_19 = 0u;
    uint param_20 = 0u;
    int param_21 = 0;
    uint param_22 = 0u;
    uint param_23 = 0u;
    int param_24 = 0;
    uint param_25 = 0u;
    uint param_26 = 0u;
    int param_27 = 0;
    uint param_28 = 0u;
    uint param_29 = 0u;
    bool phi_134_ = false;
    bool phi_170_ = false;
    uint _e57 = i;
    uint _e60 = b.id[0u];
    bool _e61 = (_e57 == _e60);
    phi_134_ = _e61;
    if (_e61) {
        uint _e64 = b.pos[0u];
        phi_134_ = (_e64 != 4294967295u);
    }
    bool _e67 = phi_134_;
    if (_e67) {
        int _e68 = k;
        param = _e68;
        uint _e69 = i;
        param_1 = _e69;
        uint _e70 = s;
        param_2 = _e70;
        int _e73 = b.key[0u];
        param_3 = _e73;
        uint _e76 = b.id[0u];
        param_4 = _e76;
        uint _e79 = b.pos[0u];
        param_5 = _e79;
        bool _e80 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param, param_1, param_2, param_3, param_4, param_5);
        if (_e80) {
            int _e81 = k;
            b.key[0u] = _e81;
            uint _e84 = s;
            b.pos[0u] = _e84;
        }
    } else {
        uint _e87 = i;
        uint _e90 = b.id[1u];
        bool _e91 = (_e87 == _e90);
        phi_170_ = _e91;
        if (_e91) {
            uint _e94 = b.pos[1u];
            phi_170_ = (_e94 != 4294967295u);
        }
        bool _e97 = phi_170_;
        if (_e97) {
            int _e98 = k;
            param_6 = _e98;
            uint _e99 = i;
            param_7 = _e99;
            uint _e100 = s;
            param_8 = _e100;
            int _e103 = b.key[1u];
            param_9 = _e103;
            uint _e106 = b.id[1u];
            param_10 = _e106;
            uint _e109 = b.pos[1u];
            param_11 = _e109;
            bool _e110 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_6, param_7, param_8, param_9, param_10, param_11);
            if (_e110) {
                int _e111 = k;
                b.key[1u] = _e111;
                uint _e114 = s;
                b.pos[1u] = _e114;
                int _e119 = b.key[1u];
                param_12 = _e119;
                uint _e122 = b.id[1u];
                param_13 = _e122;
                uint _e125 = b.pos[1u];
                param_14 = _e125;
                int _e128 = b.key[0u];
                param_15 = _e128;
                uint _e131 = b.id[0u];
                param_16 = _e131;
                uint _e134 = b.pos[0u];
                param_17 = _e134;
                bool _e135 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_12, param_13, param_14, param_15, param_16, param_17);
                if (_e135) {
                    ivec2 _e137 = b.key;
                    uvec2 _e140 = b.id;
                    uvec2 _e143 = b.pos;
                    b = OutlineCandidates(_e137.yx, _e140.yx, _e143.yx);
                }
            }
        } else {
            int _e146 = k;
            param_18 = _e146;
            uint _e147 = i;
            param_19 = _e147;
            uint _e148 = s;
            param_20 = _e148;
            int _e151 = b.key[0u];
            param_21 = _e151;
            uint _e154 = b.id[0u];
            param_22 = _e154;
            uint _e157 = b.pos[0u];
            param_23 = _e157;
            bool _e158 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_18, param_19, param_20, param_21, param_22, param_23);
            if (_e158) {
                int _e159 = k;
                int _e162 = b.key[0u];
                uint _e164 = i;
                uint _e167 = b.id[0u];
                uint _e169 = s;
                uint _e172 = b.pos[0u];
                b = OutlineCandidates(ivec2(_e159, _e162), uvec2(_e164, _e167), uvec2(_e169, _e172));
            } else {
                int _e175 = k;
                param_24 = _e175;
                uint _e176 = i;
                param_25 = _e176;
                uint _e177 = s;
                param_26 = _e177;
                int _e180 = b.key[1u];
                param_27 = _e180;
                uint _e183 = b.id[1u];
                param_28 = _e183;
                uint _e186 = b.pos[1u];
                param_29 = _e186;
                bool _e187 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_24, param_25, param_26, param_27, param_28, param_29);
                if (_e187) {
                    int _e188 = k;
                    b.key[1u] = _e188;
                    uint _e191 = i;
                    b.id[1u] = _e191;
                    uint _e194 = s;
                    b.pos[1u] = _e194;
                }
            }
        }
    }
    OutlineCandidates _e197 = b;
    return _e197;
}

ivec2 outline_candidates_unpack_u0028_u1_u003b(inout uint s_1) {
    uint _e24 = s_1;
    uint _e27 = s_1;
    return ivec2(int((_e24 & 65535u)), int((_e27 >> uint(16))));
}

OutlineCandidates outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(inout OutlineCandidates b_1, highp usampler2D ids, inout ivec2 p, inout uint s_2, inout int radius) {
    ivec2 q = ivec2(0);
    uint param_30 = 0u;
    uvec2 texel = uvec2(0u);
    ivec2 d = ivec2(0);
    int w = 0;
    OutlineCandidates param_31 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    int param_32 = 0;
    uint param_33 = 0u;
    uint param_34 = 0u;
    uint _e37 = s_2;
    if ((_e37 == 4294967295u)) {
        OutlineCandidates _e39 = b_1;
        return _e39;
    }
    uint _e40 = s_2;
    param_30 = _e40;
    ivec2 _e41 = outline_candidates_unpack_u0028_u1_u003b(param_30);
    q = _e41;
    ivec2 _e42 = q;
    uvec4 _e43 = texelFetch(ids, _e42, 0);
    texel = _e43.xy;
    uint _e46 = texel[0u];
    if ((_e46 == 0u)) {
        OutlineCandidates _e48 = b_1;
        return _e48;
    }
    ivec2 _e49 = q;
    ivec2 _e50 = p;
    d = (_e49 - _e50);
    uint _e53 = texel[1u];
    int _e55 = radius;
    w = min(int(_e53), _e55);
    int _e58 = d[0u];
    int _e60 = d[0u];
    int _e63 = d[1u];
    int _e65 = d[1u];
    int _e68 = w;
    int _e69 = w;
    OutlineCandidates _e72 = b_1;
    param_31 = _e72;
    param_32 = (((_e58 * _e60) + (_e63 * _e65)) - (_e68 * _e69));
    uint _e74 = texel[0u];
    param_33 = _e74;
    uint _e75 = s_2;
    param_34 = _e75;
    OutlineCandidates _e76 = outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(param_31, param_32, param_33, param_34);
    return _e76;
}

uint outline_candidates_pack_u0028_vi2_u003b(inout ivec2 q_1) {
    int _e25 = q_1[0u];
    int _e28 = q_1[1u];
    return (uint(_e25) | (uint(_e28) << uint(16)));
}

OutlineCandidates outline_candidates_empty_u0028_() {
    return OutlineCandidates(ivec2(2147483647, 2147483647), uvec2(0u, 0u), uvec2(4294967295u, 4294967295u));
}

OutlineCandidates outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(highp usampler2D ids_1, highp usampler2D prev, inout ivec2 p_1, inout int step_, inout bool first, inout int radius_1) {
    ivec2 size = ivec2(0);
    OutlineCandidates b_2 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    int dy = 0;
    int dx = 0;
    ivec2 q_2 = ivec2(0);
    ivec2 param_35 = ivec2(0);
    OutlineCandidates param_36 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_37 = ivec2(0);
    uint param_38 = 0u;
    int param_39 = 0;
    uvec2 s_3 = uvec2(0u);
    OutlineCandidates param_40 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_41 = ivec2(0);
    uint param_42 = 0u;
    int param_43 = 0;
    OutlineCandidates param_44 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_45 = ivec2(0);
    uint param_46 = 0u;
    int param_47 = 0;
    bool phi_389_ = false;
    size = ivec2(uvec2(textureSize(ids_1, 0).xy));
    OutlineCandidates _e50 = outline_candidates_empty_u0028_();
    b_2 = _e50;
    dy = -1;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e97 = dy;
            dy = (_e97 + 1);
        }
        loop_init = false;
        int _e51 = dy;
        if ((_e51 <= 1)) {
            dx = -1;
            bool loop_init_1 = true;
            while(true) {
                if (!loop_init_1) {
                    int _e95 = dx;
                    dx = (_e95 + 1);
                }
                loop_init_1 = false;
                int _e53 = dx;
                if ((_e53 <= 1)) {
                    ivec2 _e55 = p_1;
                    int _e56 = dx;
                    int _e57 = dy;
                    int _e59 = step_;
                    q_2 = (_e55 + (ivec2(_e56, _e57) * ivec2(_e59)));
                    ivec2 _e63 = q_2;
                    bool _e65 = any(lessThan(_e63, ivec2(0, 0)));
                    phi_389_ = _e65;
                    if (!(_e65)) {
                        ivec2 _e67 = q_2;
                        ivec2 _e68 = size;
                        phi_389_ = any(greaterThanEqual(_e67, _e68));
                    }
                    bool _e72 = phi_389_;
                    if (_e72) {
                        continue;
                    }
                    bool _e73 = first;
                    if (_e73) {
                        ivec2 _e74 = q_2;
                        param_35 = _e74;
                        uint _e75 = outline_candidates_pack_u0028_vi2_u003b(param_35);
                        OutlineCandidates _e76 = b_2;
                        param_36 = _e76;
                        ivec2 _e77 = p_1;
                        param_37 = _e77;
                        param_38 = _e75;
                        int _e78 = radius_1;
                        param_39 = _e78;
                        OutlineCandidates _e79 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_36, ids_1, param_37, param_38, param_39);
                        b_2 = _e79;
                    } else {
                        ivec2 _e80 = q_2;
                        uvec4 _e81 = texelFetch(prev, _e80, 0);
                        s_3 = _e81.xy;
                        OutlineCandidates _e83 = b_2;
                        param_40 = _e83;
                        ivec2 _e84 = p_1;
                        param_41 = _e84;
                        uint _e86 = s_3[0u];
                        param_42 = _e86;
                        int _e87 = radius_1;
                        param_43 = _e87;
                        OutlineCandidates _e88 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_40, ids_1, param_41, param_42, param_43);
                        b_2 = _e88;
                        OutlineCandidates _e89 = b_2;
                        param_44 = _e89;
                        ivec2 _e90 = p_1;
                        param_45 = _e90;
                        uint _e92 = s_3[1u];
                        param_46 = _e92;
                        int _e93 = radius_1;
                        param_47 = _e93;
                        OutlineCandidates _e94 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_44, ids_1, param_45, param_46, param_47);
                        b_2 = _e94;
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
    OutlineCandidates _e99 = b_2;
    return _e99;
}

void main_1() {
    OutlineCandidates b_3 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_48 = ivec2(0);
    int param_49 = 0;
    bool param_50 = false;
    int param_51 = 0;
    vec4 _e28 = gen_gl_FragCoord_1;
    int _e33 = _group_0_binding_4_fs.search[1u];
    param_48 = ivec2(_e28.xy);
    int _e37 = _group_0_binding_4_fs.search[0u];
    param_49 = _e37;
    param_50 = (_e33 != 0);
    int _e40 = _group_0_binding_4_fs.search[2u];
    param_51 = _e40;
    OutlineCandidates _e41 = outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(_group_0_binding_1_fs, _group_0_binding_3_fs, param_48, param_49, param_50, param_51);
    b_3 = _e41;
    uvec2 _e43 = b_3.pos;
    out_candidates = _e43;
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

