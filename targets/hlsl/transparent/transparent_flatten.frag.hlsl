struct TransparentUniforms {
    row_major float4x4 inv_view_proj;
    float4 center_;
    float4 axis_u;
    float4 axis_v;
    float4 highlight;
    float4 flatten;
    float4 fade;
};

struct FrameUniforms {
    row_major float4x4 view_proj;
    row_major float4x4 view;
    float4 camera_pos;
    float4 light_dir;
    float4 light_color;
    float4 viewport;
};

static float4 gl_FragCoord_1 = (float4)0;
Texture2D<float4> transparent_depth_tex : register(t2, space1);
cbuffer transparent : register(b1, space1) { TransparentUniforms transparent; }
cbuffer frame : register(b0) { FrameUniforms frame; }
static float4 out_color = (float4)0;
Texture2D<float4> transparent_streak_tex : register(t4, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState transparent_streak_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

float transparent_screen_tone_u0028_vi2_u003b(inout int2 pixel)
{
    int x = (int)0;
    int y = (int)0;
    int xy = (int)0;
    int b = (int)0;

    int _e29 = pixel[0u];
    x = (_e29 & int(3));
    int _e32 = pixel[1u];
    y = (_e32 & int(3));
    int _e34 = x;
    int _e35 = y;
    xy = (_e34 ^ _e35);
    int _e37 = xy;
    int _e41 = y;
    int _e46 = xy;
    int _e51 = y;
    b = (((((_e37 & int(1)) << asuint(int(3))) | ((_e41 & int(1)) << asuint(int(2)))) | ((_e46 & int(2)) >> asuint(int(0)))) | ((_e51 & int(2)) >> asuint(int(1))));
    int _e56 = b;
    return ((float(_e56) + 0.5) / 16.0);
}

float transparent_flatten_weight_u0028_mf44_u003b_vf3_u003b_vf2_u003b_f1_u003b_vf2_u003b(inout float4x4 inv_view_proj, inout float3 eye, inout float2 uv, inout float depth, inout float2 fade)
{
    float4 p = (float4)0;
    float d = (float)0;
    float span = (float)0;

    float4x4 _e31 = inv_view_proj;
    float2 _e32 = uv;
    float2 _e35 = ((_e32 * 2.0) - (1.0).xx);
    float _e36 = depth;
    p = mul(float4(_e35.x, _e35.y, _e36, 1.0), _e31);
    float _e42 = p[3u];
    if (!((abs(_e42) > 1e-30))) {
        return 1.0;
    }
    float4 _e46 = p;
    float _e49 = p[3u];
    float3 _e52 = eye;
    d = length(((_e46.xyz / (_e49).xxx) - _e52));
    float _e56 = fade[1u];
    float _e58 = fade[0u];
    span = (_e56 - _e58);
    float _e60 = span;
    if (!((_e60 > 0.0))) {
        float _e63 = d;
        float _e65 = fade[0u];
        return ((_e63 >= _e65) ? 1.0 : 0.0);
    }
    float _e68 = d;
    float _e70 = fade[0u];
    float _e72 = span;
    return clamp(((_e68 - _e70) / _e72), 0.0, 1.0);
}

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    int2 pixel_1 = (int2)0;
    float behind = (float)0;
    float weight = (float)0;
    float4x4 param = (float4x4)0;
    float3 param_1 = (float3)0;
    float2 param_2 = (float2)0;
    float param_3 = (float)0;
    float2 param_4 = (float2)0;
    int2 param_5 = (int2)0;

    float4 _e32 = gl_FragCoord_1;
    pixel_1 = naga_f2i32(_e32.xy);
    int2 _e35 = pixel_1;
    float4 _e36 = transparent_depth_tex.Load(int3(_e35, int(0)));
    behind = _e36.x;
    float _e38 = behind;
    float _e40 = gl_FragCoord_1[2u];
    float _e42 = behind;
    if (!(((_e38 > _e40) && (_e42 < 1.0)))) {
        discard;
    }
    float4 _e46 = gl_FragCoord_1;
    float4 _e49 = frame.viewport;
    float4x4 _e53 = transparent.inv_view_proj;
    param = _e53;
    float4 _e55 = frame.camera_pos;
    param_1 = _e55.xyz;
    param_2 = (_e46.xy * _e49.zw);
    float _e57 = behind;
    param_3 = _e57;
    float4 _e59 = transparent.fade;
    param_4 = _e59.xy;
    const float _e61 = transparent_flatten_weight_u0028_mf44_u003b_vf3_u003b_vf2_u003b_f1_u003b_vf2_u003b(param, param_1, param_2, param_3, param_4);
    weight = _e61;
    float _e62 = weight;
    int2 _e63 = pixel_1;
    param_5 = _e63;
    const float _e64 = transparent_screen_tone_u0028_vi2_u003b(param_5);
    if (!((_e62 > _e64))) {
        discard;
    }
    float4 _e68 = transparent.flatten;
    float3 _e69 = _e68.xyz;
    out_color = float4(_e69.x, _e69.y, _e69.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 gl_FragCoord = fragmentinput_main.gl_FragCoord_2;
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    float4 _e3 = out_color;
    return _e3;
}
