struct OutlineUniforms {
    float4 color;
};

Texture2D<uint4> outline_ids : register(t1);
static float4 gl_FragCoord_1 = (float4)0;
static float4 out_mask = (float4)0;
cbuffer outline : register(b0) { OutlineUniforms outline; }
Texture2D<float4> outline_mask : register(t2);

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

uint2 NagaMipDimensions2D(Texture2D<uint4> tex, uint mip_level)
{
    uint4 ret;
    tex.GetDimensions(mip_level, ret.x, ret.y, ret.z);
    return ret.xy;
}

float outline_coverage_u0028_ut21_u003b_vi2_u003b(Texture2D<uint4> ids, inout int2 p)
{
    int2 last = (int2)0;
    uint self_id = (uint)0;
    float cover = (float)0;
    int dy = (int)0;
    int dx = (int)0;
    int2 q = (int2)0;
    uint2 texel = (uint2)0;
    int width = (int)0;
    bool phi_87_ = (bool)0;
    bool phi_101_ = (bool)0;

    last = asint(asuint(int2(NagaMipDimensions2D(ids, int(0)))) - asuint(int2(int(1), int(1))));
    int2 _e29 = p;
    uint4 _e30 = ids.Load(int3(_e29, int(0)));
    self_id = _e30.x;
    cover = 0.0;
    dy = int(-32);
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    bool loop_init = true;
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e74 = dy;
            dy = asint(asuint(_e74) + asuint(int(1)));
        }
        loop_init = false;
        int _e32 = dy;
        if ((_e32 <= int(32))) {
            dx = int(-32);
            uint2 loop_bound_1 = uint2(4294967295u, 4294967295u);
            bool loop_init_1 = true;
            while(true) {
                if (all(loop_bound_1 == uint2(0u, 0u))) { break; }
                loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
                if (!loop_init_1) {
                    int _e72 = dx;
                    dx = asint(asuint(_e72) + asuint(int(1)));
                }
                loop_init_1 = false;
                int _e34 = dx;
                if ((_e34 <= int(32))) {
                    int2 _e36 = p;
                    int _e37 = dx;
                    int _e38 = dy;
                    int2 _e41 = last;
                    q = clamp(asint(asuint(_e36) + asuint(int2(_e37, _e38))), int2(int(0), int(0)), _e41);
                    int2 _e43 = q;
                    uint4 _e44 = ids.Load(int3(_e43, int(0)));
                    texel = _e44.xy;
                    uint _e47 = texel[1u];
                    width = min(asint(_e47), int(32));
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
                        phi_101_ = (asint(asuint(asint(asuint(_e59) * asuint(_e60))) + asuint(asint(asuint(_e62) * asuint(_e63)))) <= asint(asuint(_e66) * asuint(_e67)));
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

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    float cover_1 = (float)0;
    int2 param = (int2)0;

    float4 _e18 = gl_FragCoord_1;
    param = naga_f2i32(_e18.xy);
    const float _e21 = outline_coverage_u0028_ut21_u003b_vi2_u003b(outline_ids, param);
    cover_1 = _e21;
    float4 _e23 = outline.color;
    float3 _e24 = _e23.xyz;
    float _e25 = cover_1;
    float _e28 = outline.color[3u];
    out_mask = float4(_e24.x, _e24.y, _e24.z, (_e25 * _e28));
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
