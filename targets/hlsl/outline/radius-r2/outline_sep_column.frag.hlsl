struct OutlineUniforms {
    float4 color;
};

struct OutlineSearchUniforms {
    int4 search;
};

Texture2D<uint4> outline_ids : register(t1);
Texture2D<uint4> outline_prev : register(t3);
static float4 gl_FragCoord_1 = (float4)0;
static float4 out_mask = (float4)0;
cbuffer outline : register(b0) { OutlineUniforms outline; }
Texture2D<float4> outline_mask : register(t2);
cbuffer outline_search : register(b4) { OutlineSearchUniforms outline_search; }

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

int naga_neg(int val) {
    return asint(-asuint(val));
}

uint2 NagaMipDimensions2D(Texture2D<uint4> tex, uint mip_level)
{
    uint4 ret;
    tex.GetDimensions(mip_level, ret.x, ret.y, ret.z);
    return ret.xy;
}

float outline_separable_column_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b(Texture2D<uint4> ids, Texture2D<uint4> rows, inout int2 p, inout int radius)
{
    uint self_id = (uint)0;
    int last = (int)0;
    float cover = (float)0;
    int dy = (int)0;
    int y = (int)0;
    uint2 c = (uint2)0;
    uint pick = (uint)0;
    uint local = (uint)0;
    bool phi_90_ = (bool)0;
    bool phi_108_ = (bool)0;
    bool phi_119_ = (bool)0;

    int2 _e30 = p;
    uint4 _e31 = ids.Load(int3(_e30, int(0)));
    self_id = (_e31.x & 2097151u);
    last = asint(asuint(int2(NagaMipDimensions2D(rows, int(0))).y) - asuint(int(1)));
    cover = 0.0;
    int _e38 = radius;
    dy = naga_neg(_e38);
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    bool loop_init = true;
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e92 = dy;
            dy = asint(asuint(_e92) + asuint(int(1)));
        }
        loop_init = false;
        int _e40 = dy;
        int _e41 = radius;
        if ((_e40 <= _e41)) {
            int _e44 = p[1u];
            int _e45 = dy;
            y = asint(asuint(_e44) + asuint(_e45));
            int _e47 = y;
            int _e49 = y;
            int _e50 = last;
            if (((_e47 < int(0)) || (_e49 > _e50))) {
                continue;
            }
            int _e54 = p[0u];
            int _e55 = y;
            uint4 _e57 = rows.Load(int3(int2(_e54, _e55), int(0)));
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
                phi_119_ = (asint(asuint(_e82) * asuint(_e83)) <= asint((_e85 >> asuint(21u))));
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

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    float cover_1 = (float)0;
    int2 param = (int2)0;
    int param_1 = (int)0;

    float4 _e21 = gl_FragCoord_1;
    param = naga_f2i32(_e21.xy);
    param_1 = int(2);
    const float _e24 = outline_separable_column_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b(outline_ids, outline_prev, param, param_1);
    cover_1 = _e24;
    float4 _e26 = outline.color;
    float3 _e27 = _e26.xyz;
    float _e28 = cover_1;
    float _e31 = outline.color[3u];
    out_mask = float4(_e27.x, _e27.y, _e27.z, (_e28 * _e31));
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
