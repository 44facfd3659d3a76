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

struct FragmentOutput {
    float4 member : SV_Target0;
    uint2 member_1 : SV_Target1;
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
static uint2 out_id_width = (uint2)0;

struct FragmentInput_main {
    float3 v_normal_2 : LOC0;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e17 = object_id;
    uint _e18 = width_px;
    return uint2(_e17, _e18);
}

float3 toon_ramp_u0028_vf3_u003b_vf3_u003b(inout float3 n, inout float3 l)
{
    float u = (float)0;

    float3 _e18 = n;
    float3 _e19 = l;
    u = clamp(dot(_e18, _e19), 0.0, 1.0);
    float _e22 = u;
    float4 _e24 = toon_ramp_tex.Sample(toon_ramp_smp, float2(_e22, 0.5));
    return _e24.xyz;
}

void main_1()
{
    float3 shade = (float3)0;
    float3 param = (float3)0;
    float3 param_1 = (float3)0;
    uint param_2 = (uint)0;
    uint param_3 = (uint)0;

    float3 _e20 = v_normal_1;
    param = normalize(_e20);
    float4 _e23 = frame.light_dir;
    param_1 = _e23.xyz;
    const float3 _e25 = toon_ramp_u0028_vf3_u003b_vf3_u003b(param, param_1);
    shade = _e25;
    float4 _e27 = object.color;
    float4 _e30 = frame.light_color;
    float3 _e33 = shade;
    float3 _e34 = ((_e27.xyz * _e30.xyz) * _e33);
    out_color = float4(_e34.x, _e34.y, _e34.z, 1.0);
    uint _e41 = object.outline[0u];
    param_2 = _e41;
    uint _e44 = object.outline[1u];
    param_3 = _e44;
    const uint2 _e45 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_2, param_3);
    out_id_width = _e45;
    return;
}

FragmentOutput ConstructFragmentOutput(float4 arg0, uint2 arg1) {
    FragmentOutput ret = (FragmentOutput)0;
    ret.member = arg0;
    ret.member_1 = arg1;
    return ret;
}

FragmentOutput main(FragmentInput_main fragmentinput_main)
{
    float3 v_normal = fragmentinput_main.v_normal_2;
    v_normal_1 = v_normal;
    main_1();
    float4 _e4 = out_color;
    uint2 _e5 = out_id_width;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e4, _e5);
    return fragmentoutput;
}
