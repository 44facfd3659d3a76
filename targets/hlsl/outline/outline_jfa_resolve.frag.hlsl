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

static float4 gl_FragCoord_1 = (float4)0;
Texture2D<uint4> outline_ids : register(t1);
Texture2D<uint4> outline_prev : register(t3);
cbuffer outline_search : register(b4) { OutlineSearchUniforms outline_search; }
static float4 out_mask = (float4)0;
cbuffer outline : register(b0) { OutlineUniforms outline; }
Texture2D<float4> outline_mask : register(t2);

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

float outline_candidates_coverage_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_u1_u003b(inout OutlineCandidates b, inout uint self_id)
{
    int k = (int)0;
    int local = (int)0;
    uint s = (uint)0;
    uint local_1 = (uint)0;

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
    return (((_e56 != 4294967295u) && (_e58 <= int(0))) ? 1.0 : 0.0);
}

bool outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(inout int ka, inout uint ia, inout uint pa, inout int kb, inout uint ib, inout uint pb)
{
    bool phi_124_ = (bool)0;
    bool phi_125_ = (bool)0;
    bool phi_126_ = (bool)0;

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

OutlineCandidates outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(inout OutlineCandidates b_1, inout int k_1, inout uint i, inout uint s_1)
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
    bool phi_140_ = (bool)0;
    bool phi_176_ = (bool)0;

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
        const bool _e83 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param, param_1, param_2, param_3, param_4, param_5);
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
            const bool _e113 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_6, param_7, param_8, param_9, param_10, param_11);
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
                const bool _e138 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_12, param_13, param_14, param_15, param_16, param_17);
                if (_e138) {
                    int2 _e140 = b_1.key;
                    uint2 _e143 = b_1.id;
                    uint2 _e146 = b_1.pos;
                    b_1 = ConstructOutlineCandidates(_e140.yx, _e143.yx, _e146.yx);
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
            const bool _e161 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_18, param_19, param_20, param_21, param_22, param_23);
            if (_e161) {
                int _e162 = k_1;
                int _e165 = b_1.key[0u];
                uint _e167 = i;
                uint _e170 = b_1.id[0u];
                uint _e172 = s_1;
                uint _e175 = b_1.pos[0u];
                b_1 = ConstructOutlineCandidates(int2(_e162, _e165), uint2(_e167, _e170), uint2(_e172, _e175));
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
                const bool _e190 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(param_24, param_25, param_26, param_27, param_28, param_29);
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
    const OutlineCandidates outlinecandidates = _e200;
    return outlinecandidates;
}

int2 outline_candidates_unpack_u0028_u1_u003b(inout uint s_2)
{
    uint _e27 = s_2;
    uint _e30 = s_2;
    return int2(asint((_e27 & 65535u)), asint((_e30 >> asuint(int(16)))));
}

OutlineCandidates outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(inout OutlineCandidates b_2, Texture2D<uint4> ids, inout int2 p, inout uint s_3, inout int radius)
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

    uint _e40 = s_3;
    if ((_e40 == 4294967295u)) {
        OutlineCandidates _e42 = b_2;
        const OutlineCandidates outlinecandidates_1 = _e42;
        return outlinecandidates_1;
    }
    uint _e43 = s_3;
    param_30 = _e43;
    const int2 _e44 = outline_candidates_unpack_u0028_u1_u003b(param_30);
    q = _e44;
    int2 _e45 = q;
    uint4 _e46 = ids.Load(int3(_e45, int(0)));
    texel = _e46.xy;
    uint _e49 = texel[0u];
    if ((_e49 == 0u)) {
        OutlineCandidates _e51 = b_2;
        const OutlineCandidates outlinecandidates_2 = _e51;
        return outlinecandidates_2;
    }
    int2 _e52 = q;
    int2 _e53 = p;
    d = asint(asuint(_e52) - asuint(_e53));
    uint _e56 = texel[1u];
    int _e58 = radius;
    w = min(asint(_e56), _e58);
    int _e61 = d[0u];
    int _e63 = d[0u];
    int _e66 = d[1u];
    int _e68 = d[1u];
    int _e71 = w;
    int _e72 = w;
    OutlineCandidates _e75 = b_2;
    param_31 = _e75;
    param_32 = asint(asuint(asint(asuint(asint(asuint(_e61) * asuint(_e63))) + asuint(asint(asuint(_e66) * asuint(_e68))))) - asuint(asint(asuint(_e71) * asuint(_e72))));
    uint _e77 = texel[0u];
    param_33 = _e77;
    uint _e78 = s_3;
    param_34 = _e78;
    const OutlineCandidates _e79 = outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(param_31, param_32, param_33, param_34);
    const OutlineCandidates outlinecandidates_3 = _e79;
    return outlinecandidates_3;
}

uint outline_candidates_pack_u0028_vi2_u003b(inout int2 q_1)
{
    int _e28 = q_1[0u];
    int _e31 = q_1[1u];
    return (asuint(_e28) | (asuint(_e31) << asuint(int(16))));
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
    OutlineCandidates b_3 = (OutlineCandidates)0;
    int dy = (int)0;
    int dx = (int)0;
    int2 q_2 = (int2)0;
    int2 param_35 = (int2)0;
    OutlineCandidates param_36 = (OutlineCandidates)0;
    int2 param_37 = (int2)0;
    uint param_38 = (uint)0;
    int param_39 = (int)0;
    uint2 s_4 = (uint2)0;
    OutlineCandidates param_40 = (OutlineCandidates)0;
    int2 param_41 = (int2)0;
    uint param_42 = (uint)0;
    int param_43 = (int)0;
    OutlineCandidates param_44 = (OutlineCandidates)0;
    int2 param_45 = (int2)0;
    uint param_46 = (uint)0;
    int param_47 = (int)0;
    bool phi_433_ = (bool)0;

    size = int2(NagaMipDimensions2D(ids_1, int(0)));
    const OutlineCandidates _e53 = outline_candidates_empty_u0028_();
    b_3 = _e53;
    dy = int(-1);
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    bool loop_init = true;
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e100 = dy;
            dy = asint(asuint(_e100) + asuint(int(1)));
        }
        loop_init = false;
        int _e54 = dy;
        if ((_e54 <= int(1))) {
            dx = int(-1);
            uint2 loop_bound_1 = uint2(4294967295u, 4294967295u);
            bool loop_init_1 = true;
            while(true) {
                if (all(loop_bound_1 == uint2(0u, 0u))) { break; }
                loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
                if (!loop_init_1) {
                    int _e98 = dx;
                    dx = asint(asuint(_e98) + asuint(int(1)));
                }
                loop_init_1 = false;
                int _e56 = dx;
                if ((_e56 <= int(1))) {
                    int2 _e58 = p_1;
                    int _e59 = dx;
                    int _e60 = dy;
                    int _e62 = step_;
                    q_2 = asint(asuint(_e58) + asuint(asint(asuint(int2(_e59, _e60)) * asuint((_e62).xx))));
                    int2 _e66 = q_2;
                    bool _e68 = any((_e66 < int2(int(0), int(0))));
                    phi_433_ = _e68;
                    if (!(_e68)) {
                        int2 _e70 = q_2;
                        int2 _e71 = size;
                        phi_433_ = any((_e70 >= _e71));
                    }
                    bool _e75 = phi_433_;
                    if (_e75) {
                        continue;
                    }
                    bool _e76 = first;
                    if (_e76) {
                        int2 _e77 = q_2;
                        param_35 = _e77;
                        const uint _e78 = outline_candidates_pack_u0028_vi2_u003b(param_35);
                        OutlineCandidates _e79 = b_3;
                        param_36 = _e79;
                        int2 _e80 = p_1;
                        param_37 = _e80;
                        param_38 = _e78;
                        int _e81 = radius_1;
                        param_39 = _e81;
                        const OutlineCandidates _e82 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_36, ids_1, param_37, param_38, param_39);
                        b_3 = _e82;
                    } else {
                        int2 _e83 = q_2;
                        uint4 _e84 = prev.Load(int3(_e83, int(0)));
                        s_4 = _e84.xy;
                        OutlineCandidates _e86 = b_3;
                        param_40 = _e86;
                        int2 _e87 = p_1;
                        param_41 = _e87;
                        uint _e89 = s_4[0u];
                        param_42 = _e89;
                        int _e90 = radius_1;
                        param_43 = _e90;
                        const OutlineCandidates _e91 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_40, ids_1, param_41, param_42, param_43);
                        b_3 = _e91;
                        OutlineCandidates _e92 = b_3;
                        param_44 = _e92;
                        int2 _e93 = p_1;
                        param_45 = _e93;
                        uint _e95 = s_4[1u];
                        param_46 = _e95;
                        int _e96 = radius_1;
                        param_47 = _e96;
                        const OutlineCandidates _e97 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(param_44, ids_1, param_45, param_46, param_47);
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
    const OutlineCandidates outlinecandidates_5 = _e102;
    return outlinecandidates_5;
}

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    int2 p_2 = (int2)0;
    OutlineCandidates b_4 = (OutlineCandidates)0;
    int2 param_48 = (int2)0;
    int param_49 = (int)0;
    bool param_50 = (bool)0;
    int param_51 = (int)0;
    float cover = (float)0;
    OutlineCandidates param_52 = (OutlineCandidates)0;
    uint param_53 = (uint)0;

    float4 _e35 = gl_FragCoord_1;
    p_2 = naga_f2i32(_e35.xy);
    int _e40 = outline_search.search[1u];
    int2 _e42 = p_2;
    param_48 = _e42;
    int _e45 = outline_search.search[0u];
    param_49 = _e45;
    param_50 = (_e40 != int(0));
    int _e48 = outline_search.search[2u];
    param_51 = _e48;
    const OutlineCandidates _e49 = outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(outline_ids, outline_prev, param_48, param_49, param_50, param_51);
    b_4 = _e49;
    int2 _e50 = p_2;
    uint4 _e51 = outline_ids.Load(int3(_e50, int(0)));
    OutlineCandidates _e52 = b_4;
    param_52 = _e52;
    param_53 = _e51.x;
    const float _e54 = outline_candidates_coverage_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_u1_u003b(param_52, param_53);
    cover = _e54;
    float4 _e56 = outline.color;
    float3 _e57 = _e56.xyz;
    float _e58 = cover;
    float _e61 = outline.color[3u];
    out_mask = float4(_e57.x, _e57.y, _e57.z, (_e58 * _e61));
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 gl_FragCoord = fragmentinput_main.gl_FragCoord_2;
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    float4 _e3 = out_mask;
    return _e3;
}
