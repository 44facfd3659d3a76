struct OutlineUniforms {
    float4 color;
};

struct OutlineSearchUniforms {
    int4 search;
};

static uint2 out_candidates = (uint2)0;
Texture2D<uint4> outline_ids : register(t1);
static float4 gl_FragCoord_1 = (float4)0;
cbuffer outline : register(b0) { OutlineUniforms outline; }
Texture2D<float4> outline_mask : register(t2);
Texture2D<uint4> outline_prev : register(t3);
cbuffer outline_search : register(b4) { OutlineSearchUniforms outline_search; }

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

int naga_neg(int val) {
    return asint(-asuint(val));
}

uint outline_separable_pack_u0028_i1_u003b_u1_u003b(inout int key, inout uint id)
{
    uint local = (uint)0;

    uint _e20 = id;
    if ((_e20 == 0u)) {
        local = 4294967295u;
    } else {
        int _e22 = key;
        uint _e27 = id;
        local = ((asuint(naga_neg(_e22)) << asuint(21u)) | (_e27 & 2097151u));
    }
    uint _e30 = local;
    return _e30;
}

void outline_separable_insert_u0028_vi2_u003b_vu2_u003b_i1_u003b_u1_u003b(inout int2 key_1, inout uint2 id_1, inout int k, inout uint i)
{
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
            key_1 = int2(_e34, _e36);
            uint _e38 = i;
            uint _e40 = id_1[0u];
            id_1 = uint2(_e38, _e40);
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

uint2 NagaMipDimensions2D(Texture2D<uint4> tex, uint mip_level)
{
    uint4 ret;
    tex.GetDimensions(mip_level, ret.x, ret.y, ret.z);
    return ret.xy;
}

uint2 outline_separable_row_u0028_ut21_u003b_vi2_u003b_i1_u003b(Texture2D<uint4> ids, inout int2 p, inout int radius)
{
    int last = (int)0;
    int2 key_2 = (int2)0;
    uint2 id_2 = (uint2)0;
    int dx = (int)0;
    int x = (int)0;
    uint2 texel = (uint2)0;
    int w = (int)0;
    int k_1 = (int)0;
    int2 param = (int2)0;
    uint2 param_1 = (uint2)0;
    int param_2 = (int)0;
    uint param_3 = (uint)0;
    int param_4 = (int)0;
    uint param_5 = (uint)0;
    int param_6 = (int)0;
    uint param_7 = (uint)0;

    last = asint(asuint(int2(NagaMipDimensions2D(ids, int(0))).x) - asuint(int(1)));
    key_2 = int2(int(1), int(1));
    id_2 = uint2(0u, 0u);
    int _e40 = radius;
    dx = naga_neg(_e40);
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    bool loop_init = true;
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e86 = dx;
            dx = asint(asuint(_e86) + asuint(int(1)));
        }
        loop_init = false;
        int _e42 = dx;
        int _e43 = radius;
        if ((_e42 <= _e43)) {
            int _e46 = p[0u];
            int _e47 = dx;
            x = asint(asuint(_e46) + asuint(_e47));
            int _e49 = x;
            int _e51 = x;
            int _e52 = last;
            if (((_e49 < int(0)) || (_e51 > _e52))) {
                continue;
            }
            int _e55 = x;
            int _e57 = p[1u];
            uint4 _e59 = ids.Load(int3(int2(_e55, _e57), int(0)));
            texel = _e59.xy;
            uint _e62 = texel[1u];
            int _e64 = radius;
            w = min(asint(_e62), _e64);
            int _e66 = dx;
            int _e67 = dx;
            int _e69 = w;
            int _e70 = w;
            k_1 = asint(asuint(asint(asuint(_e66) * asuint(_e67))) - asuint(asint(asuint(_e69) * asuint(_e70))));
            uint _e74 = texel[0u];
            int _e76 = k_1;
            if (((_e74 != 0u) && (_e76 <= int(0)))) {
                int2 _e79 = key_2;
                param = _e79;
                uint2 _e80 = id_2;
                param_1 = _e80;
                int _e81 = k_1;
                param_2 = _e81;
                uint _e83 = texel[0u];
                param_3 = _e83;
                outline_separable_insert_u0028_vi2_u003b_vu2_u003b_i1_u003b_u1_u003b(param, param_1, param_2, param_3);
                int2 _e84 = param;
                key_2 = _e84;
                uint2 _e85 = param_1;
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
    const uint _e92 = outline_separable_pack_u0028_i1_u003b_u1_u003b(param_4, param_5);
    int _e94 = key_2[1u];
    param_6 = _e94;
    uint _e96 = id_2[1u];
    param_7 = _e96;
    const uint _e97 = outline_separable_pack_u0028_i1_u003b_u1_u003b(param_6, param_7);
    return uint2(_e92, _e97);
}

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    int2 param_8 = (int2)0;
    int param_9 = (int)0;

    float4 _e19 = gl_FragCoord_1;
    param_8 = naga_f2i32(_e19.xy);
    param_9 = int(4);
    const uint2 _e22 = outline_separable_row_u0028_ut21_u003b_vi2_u003b_i1_u003b(outline_ids, param_8, param_9);
    out_candidates = _e22;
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
