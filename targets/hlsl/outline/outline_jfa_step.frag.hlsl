struct OutlineCandidates {
    int2 key;
    uint2 id;
    uint2 pos;
};

struct OutlineSearchUniforms {
    int4 search;
};

struct OutlineUniforms {
    float4 color;
};

OutlineCandidates ConstructOutlineCandidates(int2 arg0, uint2 arg1, uint2 arg2) {
    OutlineCandidates ret = (OutlineCandidates)0;
    ret.key = arg0;
    ret.id = arg1;
    ret.pos = arg2;
    return ret;
}

Texture2D<uint4> outline_ids : register(t1);
Texture2D<uint4> outline_prev : register(t3);
static float4 gl_FragCoord_1 = (float4)0;
cbuffer outline_search : register(b4) { OutlineSearchUniforms outline_search; }
static uint2 out_candidates = (uint2)0;
cbuffer outline : register(b0) { OutlineUniforms outline; }
Texture2D<float4> outline_mask : register(t2);

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

bool outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(inout int ka, inout uint ia, inout uint pa, inout int kb, inout uint ib, inout uint pb)
{
    bool phi_118_ = (bool)0;
    bool phi_119_ = (bool)0;
    bool phi_120_ = (bool)0;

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

OutlineCandidates outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(inout OutlineCandidates b, inout int k, inout uint i, inout uint s)
{
    int param = (int)0;
    uint param_1 = (uint)0;
    uint param_2 = (uint)0;
    int param_3 = (int)0;
    uint param_4 = (uint)0;
    uint param_5 = (uint)0;
    int param_6 = (int)0;
    uint param_7 = (uint)0;
    uint param_8 = (uint)0;
    int param_9 = (int)0;
    uint param_10 = (uint)0;
    uint param_11 = (uint)0;
    int param_12 = (int)0;
    uint param_13 = (uint)0;
    uint param_14 = (uint)0;
    int param_15 = (int)0;
    uint param_16 = (uint)0;
    uint param_17 = (uint)0;
    int param_18 = (int)0;
    uint param_19 = (uint)0;
    uint param_20 = (uint)0;
    int param_21 = (int)0;
    uint param_22 = (uint)0;
    uint param_23 = (uint)0;
    int param_24 = (int)0;
    uint param_25 = (uint)0;
    uint param_26 = (uint)0;
    int param_27 = (int)0;
    uint param_28 = (uint)0;
    uint param_29 = (uint)0;
    bool phi_134_ = (bool)0;
    bool phi_170_ = (bool)0;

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
        const bool _e80 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param, param_1, param_2, param_3, param_4, param_5);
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
            const bool _e110 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_6, param_7, param_8, param_9, param_10, param_11);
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
                const bool _e135 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_12, param_13, param_14, param_15, param_16, param_17);
                if (_e135) {
                    int2 _e137 = b.key;
                    uint2 _e140 = b.id;
                    uint2 _e143 = b.pos;
                    b = ConstructOutlineCandidates(_e137.yx, _e140.yx, _e143.yx);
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
            const bool _e158 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_18, param_19, param_20, param_21, param_22, param_23);
            if (_e158) {
                int _e159 = k;
                int _e162 = b.key[0u];
                uint _e164 = i;
                uint _e167 = b.id[0u];
                uint _e169 = s;
                uint _e172 = b.pos[0u];
                b = ConstructOutlineCandidates(int2(_e159, _e162), uint2(_e164, _e167), uint2(_e169, _e172));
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
                const bool _e187 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_24, param_25, param_26, param_27, param_28, param_29);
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
    const OutlineCandidates outlinecandidates = _e197;
    return outlinecandidates;
}

int2 outline_candidates_unpack_u0028_u1_u003b(inout uint s_1)
{
    uint _e24 = s_1;
    uint _e27 = s_1;
    return int2(asint((_e24 & 65535u)), asint((_e27 >> asuint(int(16)))));
}

OutlineCandidates outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(inout OutlineCandidates b_1, Texture2D<uint4> ids, inout int2 p, inout uint s_2, inout int radius)
{
    int2 q = (int2)0;
    uint param_30 = (uint)0;
    uint2 texel = (uint2)0;
    int2 d = (int2)0;
    int w = (int)0;
    OutlineCandidates param_31 = (OutlineCandidates)0;
    int param_32 = (int)0;
    uint param_33 = (uint)0;
    uint param_34 = (uint)0;

    uint _e37 = s_2;
    if ((_e37 == 4294967295u)) {
        OutlineCandidates _e39 = b_1;
        const OutlineCandidates outlinecandidates_1 = _e39;
        return outlinecandidates_1;
    }
    uint _e40 = s_2;
    param_30 = _e40;
    const int2 _e41 = outline_candidates_unpack_u0028_u1_u003b(param_30);
    q = _e41;
    int2 _e42 = q;
    uint4 _e43 = ids.Load(int3(_e42, int(0)));
    texel = _e43.xy;
    uint _e46 = texel[0u];
    if ((_e46 == 0u)) {
        OutlineCandidates _e48 = b_1;
        const OutlineCandidates outlinecandidates_2 = _e48;
        return outlinecandidates_2;
    }
    int2 _e49 = q;
    int2 _e50 = p;
    d = asint(asuint(_e49) - asuint(_e50));
    uint _e53 = texel[1u];
    int _e55 = radius;
    w = min(asint(_e53), _e55);
    int _e58 = d[0u];
    int _e60 = d[0u];
    int _e63 = d[1u];
    int _e65 = d[1u];
    int _e68 = w;
    int _e69 = w;
    OutlineCandidates _e72 = b_1;
    param_31 = _e72;
    param_32 = asint(asuint(asint(asuint(asint(asuint(_e58) * asuint(_e60))) + asuint(asint(asuint(_e63) * asuint(_e65))))) - asuint(asint(asuint(_e68) * asuint(_e69))));
    uint _e74 = texel[0u];
    param_33 = _e74;
    uint _e75 = s_2;
    param_34 = _e75;
    const OutlineCandidates _e76 = outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(param_31, param_32, param_33, param_34);
    const OutlineCandidates outlinecandidates_3 = _e76;
    return outlinecandidates_3;
}

uint outline_candidates_pack_u0028_vi2_u003b(inout int2 q_1)
{
    int _e25 = q_1[0u];
    int _e28 = q_1[1u];
    return (asuint(_e25) | (asuint(_e28) << asuint(int(16))));
}

OutlineCandidates outline_candidates_empty_u0028_()
{
    const OutlineCandidates outlinecandidates_4 = ConstructOutlineCandidates(int2(int(2147483647), int(2147483647)), uint2(0u, 0u), uint2(4294967295u, 4294967295u));
    return outlinecandidates_4;
}

uint2 NagaMipDimensions2D(Texture2D<uint4> tex, uint mip_level)
{
    uint4 ret;
    tex.GetDimensions(mip_level, ret.x, ret.y, ret.z);
    return ret.xy;
}

OutlineCandidates outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(Texture2D<uint4> ids_1, Texture2D<uint4> prev, inout int2 p_1, inout int step_, inout bool first, inout int radius_1)
{
    int2 size = (int2)0;
    OutlineCandidates b_2 = (OutlineCandidates)0;
    int dy = (int)0;
    int dx = (int)0;
    int2 q_2 = (int2)0;
    int2 param_35 = (int2)0;
    OutlineCandidates param_36 = (OutlineCandidates)0;
    int2 param_37 = (int2)0;
    uint param_38 = (uint)0;
    int param_39 = (int)0;
    uint2 s_3 = (uint2)0;
    OutlineCandidates param_40 = (OutlineCandidates)0;
    int2 param_41 = (int2)0;
    uint param_42 = (uint)0;
    int param_43 = (int)0;
    OutlineCandidates param_44 = (OutlineCandidates)0;
    int2 param_45 = (int2)0;
    uint param_46 = (uint)0;
    int param_47 = (int)0;
    bool phi_389_ = (bool)0;

    size = int2(NagaMipDimensions2D(ids_1, int(0)));
    const OutlineCandidates _e50 = outline_candidates_empty_u0028_();
    b_2 = _e50;
    dy = int(-1);
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    bool loop_init = true;
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e97 = dy;
            dy = asint(asuint(_e97) + asuint(int(1)));
        }
        loop_init = false;
        int _e51 = dy;
        if ((_e51 <= int(1))) {
            dx = int(-1);
            uint2 loop_bound_1 = uint2(4294967295u, 4294967295u);
            bool loop_init_1 = true;
            while(true) {
                if (all(loop_bound_1 == uint2(0u, 0u))) { break; }
                loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
                if (!loop_init_1) {
                    int _e95 = dx;
                    dx = asint(asuint(_e95) + asuint(int(1)));
                }
                loop_init_1 = false;
                int _e53 = dx;
                if ((_e53 <= int(1))) {
                    int2 _e55 = p_1;
                    int _e56 = dx;
                    int _e57 = dy;
                    int _e59 = step_;
                    q_2 = asint(asuint(_e55) + asuint(asint(asuint(int2(_e56, _e57)) * asuint((_e59).xx))));
                    int2 _e63 = q_2;
                    bool _e65 = any((_e63 < int2(int(0), int(0))));
                    phi_389_ = _e65;
                    if (!(_e65)) {
                        int2 _e67 = q_2;
                        int2 _e68 = size;
                        phi_389_ = any((_e67 >= _e68));
                    }
                    bool _e72 = phi_389_;
                    if (_e72) {
                        continue;
                    }
                    bool _e73 = first;
                    if (_e73) {
                        int2 _e74 = q_2;
                        param_35 = _e74;
                        const uint _e75 = outline_candidates_pack_u0028_vi2_u003b(param_35);
                        OutlineCandidates _e76 = b_2;
                        param_36 = _e76;
                        int2 _e77 = p_1;
                        param_37 = _e77;
                        param_38 = _e75;
                        int _e78 = radius_1;
                        param_39 = _e78;
                        const OutlineCandidates _e79 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_36, ids_1, param_37, param_38, param_39);
                        b_2 = _e79;
                    } else {
                        int2 _e80 = q_2;
                        uint4 _e81 = prev.Load(int3(_e80, int(0)));
                        s_3 = _e81.xy;
                        OutlineCandidates _e83 = b_2;
                        param_40 = _e83;
                        int2 _e84 = p_1;
                        param_41 = _e84;
                        uint _e86 = s_3[0u];
                        param_42 = _e86;
                        int _e87 = radius_1;
                        param_43 = _e87;
                        const OutlineCandidates _e88 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_40, ids_1, param_41, param_42, param_43);
                        b_2 = _e88;
                        OutlineCandidates _e89 = b_2;
                        param_44 = _e89;
                        int2 _e90 = p_1;
                        param_45 = _e90;
                        uint _e92 = s_3[1u];
                        param_46 = _e92;
                        int _e93 = radius_1;
                        param_47 = _e93;
                        const OutlineCandidates _e94 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_44, ids_1, param_45, param_46, param_47);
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
    const OutlineCandidates outlinecandidates_5 = _e99;
    return outlinecandidates_5;
}

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    OutlineCandidates b_3 = (OutlineCandidates)0;
    int2 param_48 = (int2)0;
    int param_49 = (int)0;
    bool param_50 = (bool)0;
    int param_51 = (int)0;

    float4 _e28 = gl_FragCoord_1;
    int _e33 = outline_search.search[1u];
    param_48 = naga_f2i32(_e28.xy);
    int _e37 = outline_search.search[0u];
    param_49 = _e37;
    param_50 = (_e33 != int(0));
    int _e40 = outline_search.search[2u];
    param_51 = _e40;
    const OutlineCandidates _e41 = outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(outline_ids, outline_prev, param_48, param_49, param_50, param_51);
    b_3 = _e41;
    uint2 _e43 = b_3.pos;
    out_candidates = _e43;
    return;
}

uint2 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 gl_FragCoord = fragmentinput_main.gl_FragCoord_2;
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    uint2 _e3 = out_candidates;
    return _e3;
}
