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
    uint _e28 = object_id;
    uint _e29 = width_px;
    return uint2(_e28, _e29);
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local = (float)0;

    float _e30 = clip_[3u];
    if ((_e30 >= 0.0)) {
        float _e33 = clip_[3u];
        local = max(_e33, 1e-6);
    } else {
        float _e36 = clip_[3u];
        local = min(_e36, -1e-6);
    }
    float _e38 = local;
    w = _e38;
    float4 _e39 = clip_;
    float _e41 = w;
    return ((clamp((_e39.xy / (_e41).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param = (float4)0;

    float4 _e28 = clip_1;
    param = _e28;
    const float2 _e29 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e29;
}

void main_1()
{
    float3 reflected = (float3)0;
    float4 param_1 = (float4)0;
    float3 color = (float3)0;
    uint param_2 = (uint)0;
    uint param_3 = (uint)0;

    float4 _e31 = v_clip_1;
    param_1 = _e31;
    const float2 _e32 = projective_uv_u0028_vf4_u003b(param_1);
    float4 _e33 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e32);
    reflected = _e33.xyz;
    float4 _e36 = object.color;
    float3 _e38 = reflected;
    float _e41 = mirror.surface[0u];
    color = lerp(_e36.xyz, _e38, (_e41).xxx);
    float3 _e44 = color;
    out_color = float4(_e44.x, _e44.y, _e44.z, 1.0);
    uint _e51 = object.outline[0u];
    param_2 = _e51;
    uint _e54 = object.outline[1u];
    param_3 = _e54;
    const uint2 _e55 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_2, param_3);
    out_id_width = _e55;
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
