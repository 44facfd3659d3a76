struct FrameUniforms {
    row_major float4x4 view_proj;
    row_major float4x4 view;
    float4 camera_pos;
    float4 light_dir;
    float4 light_color;
    float4 viewport;
};

struct TransparentUniforms {
    row_major float4x4 inv_view_proj;
    float4 center_;
    float4 axis_u;
    float4 axis_v;
    float4 highlight;
    float4 flatten;
    float4 fade;
};

static float2 v_uv_1 = (float2)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
cbuffer transparent : register(b1, space1) { TransparentUniforms transparent; }
Texture2D<float4> transparent_streak_tex : register(t4, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState transparent_streak_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];
static float4 out_color = (float4)0;
Texture2D<float4> transparent_depth_tex : register(t2, space1);

struct FragmentInput_main {
    float2 v_uv_2 : LOC0;
};

float2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout float3 eye, inout float4 center_, inout float4 axis_u, inout float4 axis_v, inout float weight)
{
    float3 d = (float3)0;
    float su = (float)0;
    float local = (float)0;
    float sv = (float)0;
    float local_1 = (float)0;

    float3 _e29 = eye;
    float4 _e30 = center_;
    d = (_e29 - _e30.xyz);
    float _e34 = axis_u[3u];
    if ((_e34 > 1e-20)) {
        float3 _e36 = d;
        float4 _e37 = axis_u;
        float _e41 = axis_u[3u];
        local = (dot(_e36, _e37.xyz) / _e41);
    } else {
        local = 0.0;
    }
    float _e43 = local;
    su = _e43;
    float _e45 = axis_v[3u];
    if ((_e45 > 1e-20)) {
        float3 _e47 = d;
        float4 _e48 = axis_v;
        float _e52 = axis_v[3u];
        local_1 = (dot(_e47, _e48.xyz) / _e52);
    } else {
        local_1 = 0.0;
    }
    float _e54 = local_1;
    sv = _e54;
    float _e55 = su;
    float _e56 = sv;
    float _e58 = weight;
    return clamp((float2(_e55, _e56) * _e58), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0));
}

void main_1()
{
    float2 st = (float2)0;
    float3 param = (float3)0;
    float4 param_1 = (float4)0;
    float4 param_2 = (float4)0;
    float4 param_3 = (float4)0;
    float param_4 = (float)0;
    float streak = (float)0;

    float2 _e26 = v_uv_1;
    float4 _e28 = frame.camera_pos;
    param = _e28.xyz;
    float4 _e31 = transparent.center_;
    param_1 = _e31;
    float4 _e33 = transparent.axis_u;
    param_2 = _e33;
    float4 _e35 = transparent.axis_v;
    param_3 = _e35;
    float _e38 = transparent.highlight[3u];
    param_4 = _e38;
    const float2 _e39 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param, param_1, param_2, param_3, param_4);
    st = (_e26 + _e39);
    float2 _e41 = st;
    float4 _e42 = transparent_streak_tex.Sample(transparent_streak_smp, _e41);
    streak = _e42.x;
    float4 _e45 = transparent.highlight;
    float _e47 = streak;
    float3 _e48 = (_e45.xyz * _e47);
    out_color = float4(_e48.x, _e48.y, _e48.z, 0.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float2 v_uv = fragmentinput_main.v_uv_2;
    v_uv_1 = v_uv;
    main_1();
    float4 _e3 = out_color;
    return _e3;
}
