struct ObjectUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    float4 color;
    uint4 outline;
};

struct MirrorUniforms {
    float4 center_;
    float4 axis_u;
    float4 axis_v;
    float4 highlight;
    float4 surface;
};

struct FrameUniforms {
    row_major float4x4 view_proj;
    row_major float4x4 view;
    float4 camera_pos;
    float4 light_dir;
    float4 light_color;
    float4 viewport;
};

struct FragmentOutput {
    float4 member : SV_Target0;
    uint2 member_1 : SV_Target1;
};

Texture2D<float4> mirror_reflection_tex : register(t2, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState mirror_reflection_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
static float4 v_clip_1 = (float4)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }
cbuffer mirror : register(b1, space1) { MirrorUniforms mirror; }
static float4 out_color = (float4)0;
static uint2 out_id_width = (uint2)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
Texture2D<float4> mirror_streak_tex : register(t4, space1);
static const SamplerState mirror_streak_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];
static float2 v_uv_1 = (float2)0;

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float2 v_uv_2 : LOC1;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e21 = object_id;
    uint _e22 = width_px;
    return uint2(_e21, _e22);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_)
{
    float4 _e20 = clip_;
    float _e23 = clip_[3u];
    return (((_e20.xy / (_e23).xx) * 0.5) + (0.5).xx);
}

void main_1()
{
    float3 reflected = (float3)0;
    float4 param = (float4)0;
    float3 color = (float3)0;
    uint param_1 = (uint)0;
    uint param_2 = (uint)0;

    float4 _e24 = v_clip_1;
    param = _e24;
    const float2 _e25 = projective_uv_u0028_vf4_u003b(param);
    float4 _e26 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e25);
    reflected = _e26.xyz;
    float4 _e29 = object.color;
    float3 _e31 = reflected;
    float _e34 = mirror.surface[0u];
    color = lerp(_e29.xyz, _e31, (_e34).xxx);
    float3 _e37 = color;
    out_color = float4(_e37.x, _e37.y, _e37.z, 1.0);
    uint _e44 = object.outline[0u];
    param_1 = _e44;
    uint _e47 = object.outline[1u];
    param_2 = _e47;
    const uint2 _e48 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_1, param_2);
    out_id_width = _e48;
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
    float4 v_clip = fragmentinput_main.v_clip_2;
    float2 v_uv = fragmentinput_main.v_uv_2;
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    float4 _e6 = out_color;
    uint2 _e7 = out_id_width;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e6, _e7);
    return fragmentoutput;
}
