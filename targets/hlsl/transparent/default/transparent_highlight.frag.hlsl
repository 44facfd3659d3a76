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

    float3 _e20 = eye;
    float4 _e21 = center_;
    d = (_e20 - _e21.xyz);
    float3 _e24 = d;
    float4 _e25 = axis_u;
    float _e29 = axis_u[3u];
    float3 _e31 = d;
    float4 _e32 = axis_v;
    float _e36 = axis_v[3u];
    float _e39 = weight;
    return (float2((dot(_e24, _e25.xyz) / _e29), (dot(_e31, _e32.xyz) / _e36)) * _e39);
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

    float2 _e21 = v_uv_1;
    float4 _e23 = frame.camera_pos;
    param = _e23.xyz;
    float4 _e26 = transparent.center_;
    param_1 = _e26;
    float4 _e28 = transparent.axis_u;
    param_2 = _e28;
    float4 _e30 = transparent.axis_v;
    param_3 = _e30;
    float _e33 = transparent.highlight[3u];
    param_4 = _e33;
    const float2 _e34 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param, param_1, param_2, param_3, param_4);
    st = (_e21 + _e34);
    float2 _e36 = st;
    float4 _e37 = transparent_streak_tex.Sample(transparent_streak_smp, _e36);
    streak = _e37.x;
    float4 _e40 = transparent.highlight;
    float _e42 = streak;
    float3 _e43 = (_e40.xyz * _e42);
    out_color = float4(_e43.x, _e43.y, _e43.z, 0.0);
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
