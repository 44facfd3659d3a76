#version 300 es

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
vec4 gen_gl_FragCoord_1 = vec4(0.0);

uniform highp usampler2D _group_0_binding_1_fs;

uniform highp usampler2D _group_0_binding_3_fs;

layout(std140) uniform OutlineSearchUniforms_block_0Fragment { OutlineSearchUniforms _group_0_binding_4_fs; };

vec4 out_mask = vec4(0.0);

layout(std140) uniform OutlineUniforms_block_1Fragment { OutlineUniforms _group_0_binding_0_fs; };

layout(location = 0) out vec4 _fs2p_location0;

float outline_candidates_coverage_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_u1_u003b(inout OutlineCandidates b, inout uint self_id) {
    int k = 0;
    int local = 0;
    uint s = 0u;
    uint local_1 = 0u;
    uint _e34 = b.id[0u];
    uint _e35 = self_id;
    if ((_e34 != _e35)) {
        int _e39 = b.key[0u];
        local = _e39;
    } else {
        int _e42 = b.key[1u];
        local = _e42;
    }
    int _e43 = local;
    k = _e43;
    uint _e46 = b.id[0u];
    uint _e47 = self_id;
    if ((_e46 != _e47)) {
        uint _e51 = b.pos[0u];
        local_1 = _e51;
    } else {
        uint _e54 = b.pos[1u];
        local_1 = _e54;
    }
    uint _e55 = local_1;
    s = _e55;
    uint _e56 = s;
    int _e58 = k;
    return (((_e56 != 4294967295u) && (_e58 <= 0)) ? 1.0 : 0.0);
}

bool outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(inout int ka, inout uint ia, inout uint pa, inout int kb, inout uint ib, inout uint pb) {
    bool phi_124_ = false;
    bool phi_125_ = false;
    bool phi_126_ = false;
    int _e32 = ka;
    int _e33 = kb;
    bool _e34 = (_e32 < _e33);
    phi_126_ = _e34;
    if (!(_e34)) {
        int _e36 = ka;
        int _e37 = kb;
        bool _e38 = (_e36 == _e37);
        phi_125_ = _e38;
        if (_e38) {
            uint _e39 = ia;
            uint _e40 = ib;
            bool _e41 = (_e39 < _e40);
            phi_124_ = _e41;
            if (!(_e41)) {
                uint _e43 = ia;
                uint _e44 = ib;
                uint _e46 = pa;
                uint _e47 = pb;
                phi_124_ = ((_e43 == _e44) && (_e46 < _e47));
            }
            bool _e51 = phi_124_;
            phi_125_ = _e51;
        }
        bool _e53 = phi_125_;
        phi_126_ = _e53;
    }
    bool _e55 = phi_126_;
    return _e55;
}

OutlineCandidates outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(inout OutlineCandidates b_1, inout int k_1, inout uint i, inout uint s_1) {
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
    bool phi_140_ = false;
    bool phi_176_ = false;
    uint _e60 = i;
    uint _e63 = b_1.id[0u];
    bool _e64 = (_e60 == _e63);
    phi_140_ = _e64;
    if (_e64) {
        uint _e67 = b_1.pos[0u];
        phi_140_ = (_e67 != 4294967295u);
    }
    bool _e70 = phi_140_;
    if (_e70) {
        int _e71 = k_1;
        param = _e71;
        uint _e72 = i;
        param_1 = _e72;
        uint _e73 = s_1;
        param_2 = _e73;
        int _e76 = b_1.key[0u];
        param_3 = _e76;
        uint _e79 = b_1.id[0u];
        param_4 = _e79;
        uint _e82 = b_1.pos[0u];
        param_5 = _e82;
        bool _e83 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param, param_1, param_2, param_3, param_4, param_5);
        if (_e83) {
            int _e84 = k_1;
            b_1.key[0u] = _e84;
            uint _e87 = s_1;
            b_1.pos[0u] = _e87;
        }
    } else {
        uint _e90 = i;
        uint _e93 = b_1.id[1u];
        bool _e94 = (_e90 == _e93);
        phi_176_ = _e94;
        if (_e94) {
            uint _e97 = b_1.pos[1u];
            phi_176_ = (_e97 != 4294967295u);
        }
        bool _e100 = phi_176_;
        if (_e100) {
            int _e101 = k_1;
            param_6 = _e101;
            uint _e102 = i;
            param_7 = _e102;
            uint _e103 = s_1;
            param_8 = _e103;
            int _e106 = b_1.key[1u];
            param_9 = _e106;
            uint _e109 = b_1.id[1u];
            param_10 = _e109;
            uint _e112 = b_1.pos[1u];
            param_11 = _e112;
            bool _e113 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_6, param_7, param_8, param_9, param_10, param_11);
            if (_e113) {
                int _e114 = k_1;
                b_1.key[1u] = _e114;
                uint _e117 = s_1;
                b_1.pos[1u] = _e117;
                int _e122 = b_1.key[1u];
                param_12 = _e122;
                uint _e125 = b_1.id[1u];
                param_13 = _e125;
                uint _e128 = b_1.pos[1u];
                param_14 = _e128;
                int _e131 = b_1.key[0u];
                param_15 = _e131;
                uint _e134 = b_1.id[0u];
                param_16 = _e134;
                uint _e137 = b_1.pos[0u];
                param_17 = _e137;
                bool _e138 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_12, param_13, param_14, param_15, param_16, param_17);
                if (_e138) {
                    ivec2 _e140 = b_1.key;
                    uvec2 _e143 = b_1.id;
                    uvec2 _e146 = b_1.pos;
                    b_1 = OutlineCandidates(_e140.yx, _e143.yx, _e146.yx);
                }
            }
        } else {
            int _e149 = k_1;
            param_18 = _e149;
            uint _e150 = i;
            param_19 = _e150;
            uint _e151 = s_1;
            param_20 = _e151;
            int _e154 = b_1.key[0u];
            param_21 = _e154;
            uint _e157 = b_1.id[0u];
            param_22 = _e157;
            uint _e160 = b_1.pos[0u];
            param_23 = _e160;
            bool _e161 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_18, param_19, param_20, param_21, param_22, param_23);
            if (_e161) {
                int _e162 = k_1;
                int _e165 = b_1.key[0u];
                uint _e167 = i;
                uint _e170 = b_1.id[0u];
                uint _e172 = s_1;
                uint _e175 = b_1.pos[0u];
                b_1 = OutlineCandidates(ivec2(_e162, _e165), uvec2(_e167, _e170), uvec2(_e172, _e175));
            } else {
                int _e178 = k_1;
                param_24 = _e178;
                uint _e179 = i;
                param_25 = _e179;
                uint _e180 = s_1;
                param_26 = _e180;
                int _e183 = b_1.key[1u];
                param_27 = _e183;
                uint _e186 = b_1.id[1u];
                param_28 = _e186;
                uint _e189 = b_1.pos[1u];
                param_29 = _e189;
                bool _e190 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_24, param_25, param_26, param_27, param_28, param_29);
                if (_e190) {
                    int _e191 = k_1;
                    b_1.key[1u] = _e191;
                    uint _e194 = i;
                    b_1.id[1u] = _e194;
                    uint _e197 = s_1;
                    b_1.pos[1u] = _e197;
                }
            }
        }
    }
    OutlineCandidates _e200 = b_1;
    return _e200;
}

ivec2 outline_candidates_unpack_u0028_u1_u003b(inout uint s_2) {
    uint _e27 = s_2;
    uint _e30 = s_2;
    return ivec2(int((_e27 & 65535u)), int((_e30 >> uint(16))));
}

OutlineCandidates outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(inout OutlineCandidates b_2, highp usampler2D ids, inout ivec2 p, inout uint s_3, inout int radius) {
    ivec2 q = ivec2(0);
    uint param_30 = 0u;
    uvec2 texel = uvec2(0u);
    ivec2 d = ivec2(0);
    int w = 0;
    OutlineCandidates param_31 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    int param_32 = 0;
    uint param_33 = 0u;
    uint param_34 = 0u;
    uint _e40 = s_3;
    if ((_e40 == 4294967295u)) {
        OutlineCandidates _e42 = b_2;
        return _e42;
    }
    uint _e43 = s_3;
    param_30 = _e43;
    ivec2 _e44 = outline_candidates_unpack_u0028_u1_u003b(param_30);
    q = _e44;
    ivec2 _e45 = q;
    uvec4 _e46 = texelFetch(ids, _e45, 0);
    texel = _e46.xy;
    uint _e49 = texel[0u];
    if ((_e49 == 0u)) {
        OutlineCandidates _e51 = b_2;
        return _e51;
    }
    ivec2 _e52 = q;
    ivec2 _e53 = p;
    d = (_e52 - _e53);
    uint _e56 = texel[1u];
    int _e58 = radius;
    w = min(int(_e56), _e58);
    int _e61 = d[0u];
    int _e63 = d[0u];
    int _e66 = d[1u];
    int _e68 = d[1u];
    int _e71 = w;
    int _e72 = w;
    OutlineCandidates _e75 = b_2;
    param_31 = _e75;
    param_32 = (((_e61 * _e63) + (_e66 * _e68)) - (_e71 * _e72));
    uint _e77 = texel[0u];
    param_33 = _e77;
    uint _e78 = s_3;
    param_34 = _e78;
    OutlineCandidates _e79 = outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(param_31, param_32, param_33, param_34);
    return _e79;
}

uint outline_candidates_pack_u0028_vi2_u003b(inout ivec2 q_1) {
    int _e28 = q_1[0u];
    int _e31 = q_1[1u];
    return (uint(_e28) | (uint(_e31) << uint(16)));
}

OutlineCandidates outline_candidates_empty_u0028_() {
    return OutlineCandidates(ivec2(2147483647, 2147483647), uvec2(0u, 0u), uvec2(4294967295u, 4294967295u));
}

OutlineCandidates outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(highp usampler2D ids_1, highp usampler2D prev, inout ivec2 p_1, inout int step_, inout bool first, inout int radius_1) {
    ivec2 size = ivec2(0);
    OutlineCandidates b_3 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    int dy = 0;
    int dx = 0;
    ivec2 q_2 = ivec2(0);
    ivec2 param_35 = ivec2(0);
    OutlineCandidates param_36 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_37 = ivec2(0);
    uint param_38 = 0u;
    int param_39 = 0;
    uvec2 s_4 = uvec2(0u);
    OutlineCandidates param_40 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_41 = ivec2(0);
    uint param_42 = 0u;
    int param_43 = 0;
    OutlineCandidates param_44 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_45 = ivec2(0);
    uint param_46 = 0u;
    int param_47 = 0;
    bool phi_433_ = false;
    size = ivec2(uvec2(textureSize(ids_1, 0).xy));
    OutlineCandidates _e53 = outline_candidates_empty_u0028_();
    b_3 = _e53;
    dy = -1;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e100 = dy;
            dy = (_e100 + 1);
        }
        loop_init = false;
        int _e54 = dy;
        if ((_e54 <= 1)) {
            dx = -1;
            bool loop_init_1 = true;
            while(true) {
                if (!loop_init_1) {
                    int _e98 = dx;
                    dx = (_e98 + 1);
                }
                loop_init_1 = false;
                int _e56 = dx;
                if ((_e56 <= 1)) {
                    ivec2 _e58 = p_1;
                    int _e59 = dx;
                    int _e60 = dy;
                    int _e62 = step_;
                    q_2 = (_e58 + (ivec2(_e59, _e60) * ivec2(_e62)));
                    ivec2 _e66 = q_2;
                    bool _e68 = any(lessThan(_e66, ivec2(0, 0)));
                    phi_433_ = _e68;
                    if (!(_e68)) {
                        ivec2 _e70 = q_2;
                        ivec2 _e71 = size;
                        phi_433_ = any(greaterThanEqual(_e70, _e71));
                    }
                    bool _e75 = phi_433_;
                    if (_e75) {
                        continue;
                    }
                    bool _e76 = first;
                    if (_e76) {
                        ivec2 _e77 = q_2;
                        param_35 = _e77;
                        uint _e78 = outline_candidates_pack_u0028_vi2_u003b(param_35);
                        OutlineCandidates _e79 = b_3;
                        param_36 = _e79;
                        ivec2 _e80 = p_1;
                        param_37 = _e80;
                        param_38 = _e78;
                        int _e81 = radius_1;
                        param_39 = _e81;
                        OutlineCandidates _e82 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_36, ids_1, param_37, param_38, param_39);
                        b_3 = _e82;
                    } else {
                        ivec2 _e83 = q_2;
                        uvec4 _e84 = texelFetch(prev, _e83, 0);
                        s_4 = _e84.xy;
                        OutlineCandidates _e86 = b_3;
                        param_40 = _e86;
                        ivec2 _e87 = p_1;
                        param_41 = _e87;
                        uint _e89 = s_4[0u];
                        param_42 = _e89;
                        int _e90 = radius_1;
                        param_43 = _e90;
                        OutlineCandidates _e91 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_40, ids_1, param_41, param_42, param_43);
                        b_3 = _e91;
                        OutlineCandidates _e92 = b_3;
                        param_44 = _e92;
                        ivec2 _e93 = p_1;
                        param_45 = _e93;
                        uint _e95 = s_4[1u];
                        param_46 = _e95;
                        int _e96 = radius_1;
                        param_47 = _e96;
                        OutlineCandidates _e97 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_44, ids_1, param_45, param_46, param_47);
                        b_3 = _e97;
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
    OutlineCandidates _e102 = b_3;
    return _e102;
}

void main_1() {
    ivec2 p_2 = ivec2(0);
    OutlineCandidates b_4 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    ivec2 param_48 = ivec2(0);
    int param_49 = 0;
    bool param_50 = false;
    int param_51 = 0;
    float cover = 0.0;
    OutlineCandidates param_52 = OutlineCandidates(ivec2(0), uvec2(0u), uvec2(0u));
    uint param_53 = 0u;
    vec4 _e35 = gen_gl_FragCoord_1;
    p_2 = ivec2(_e35.xy);
    int _e40 = _group_0_binding_4_fs.search[1u];
    ivec2 _e42 = p_2;
    param_48 = _e42;
    int _e45 = _group_0_binding_4_fs.search[0u];
    param_49 = _e45;
    param_50 = (_e40 != 0);
    int _e48 = _group_0_binding_4_fs.search[2u];
    param_51 = _e48;
    OutlineCandidates _e49 = outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(_group_0_binding_1_fs, _group_0_binding_3_fs, param_48, param_49, param_50, param_51);
    b_4 = _e49;
    ivec2 _e50 = p_2;
    uvec4 _e51 = texelFetch(_group_0_binding_1_fs, _e50, 0);
    OutlineCandidates _e52 = b_4;
    param_52 = _e52;
    param_53 = _e51.x;
    float _e54 = outline_candidates_coverage_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_u1_u003b(param_52, param_53);
    cover = _e54;
    vec4 _e56 = _group_0_binding_0_fs.color;
    vec3 _e57 = _e56.xyz;
    float _e58 = cover;
    float _e61 = _group_0_binding_0_fs.color[3u];
    out_mask = vec4(_e57.x, _e57.y, _e57.z, (_e58 * _e61));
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

