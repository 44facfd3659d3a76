struct FrameUniforms {
    row_major float4x4 view_proj;
    row_major float4x4 view;
    float4 camera_pos;
    float4 light_dir;
    float4 light_color;
    float4 viewport;
};

struct ObjectUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    float4 color;
    uint4 outline;
};

Texture2D<float4> toon_ramp_tex : register(t1, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState toon_ramp_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[2]];
static float3 v_normal_1 = (float3)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
static float4 out_color = (float4)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }

struct FragmentInput_main {
    float3 v_normal_2 : LOC0;
};

float3 toon_ramp_u0028_vf3_u003b_vf3_u003b(inout float3 n, inout float3 l)
{
    float u = (float)0;

    float3 _e15 = n;
    float3 _e16 = l;
    u = clamp(dot(_e15, _e16), 0.0, 1.0);
    float _e19 = u;
    float4 _e21 = toon_ramp_tex.Sample(toon_ramp_smp, float2(_e19, 0.5));
    return _e21.xyz;
}

void main_1()
{
    float3 shade = (float3)0;
    float3 param = (float3)0;
    float3 param_1 = (float3)0;

    float3 _e15 = v_normal_1;
    param = normalize(_e15);
    float4 _e18 = frame.light_dir;
    param_1 = _e18.xyz;
    const float3 _e20 = toon_ramp_u0028_vf3_u003b_vf3_u003b(param, param_1);
    shade = _e20;
    float4 _e22 = object.color;
    float4 _e25 = frame.light_color;
    float3 _e28 = shade;
    float3 _e29 = ((_e22.xyz * _e25.xyz) * _e28);
    out_color = float4(_e29.x, _e29.y, _e29.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float3 v_normal = fragmentinput_main.v_normal_2;
    v_normal_1 = v_normal;
    main_1();
    float4 _e3 = out_color;
    return _e3;
}
