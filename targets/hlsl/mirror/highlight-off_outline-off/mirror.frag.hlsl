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

Texture2D<float4> mirror_reflection_tex : register(t2, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState mirror_reflection_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
static float4 v_clip_1 = (float4)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }
cbuffer mirror : register(b1, space1) { MirrorUniforms mirror; }
static float4 out_color = (float4)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
Texture2D<float4> mirror_streak_tex : register(t4, space1);
static const SamplerState mirror_streak_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];
static float2 v_uv_1 = (float2)0;

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float2 v_uv_2 : LOC1;
};

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_)
{
    float4 _e17 = clip_;
    float _e20 = clip_[3u];
    return (((_e17.xy / (_e20).xx) * 0.5) + (0.5).xx);
}

void main_1()
{
    float3 reflected = (float3)0;
    float4 param = (float4)0;
    float3 color = (float3)0;

    float4 _e19 = v_clip_1;
    param = _e19;
    const float2 _e20 = projective_uv_u0028_vf4_u003b(param);
    float4 _e21 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e20);
    reflected = _e21.xyz;
    float4 _e24 = object.color;
    float3 _e26 = reflected;
    float _e29 = mirror.surface[0u];
    color = lerp(_e24.xyz, _e26, (_e29).xxx);
    float3 _e32 = color;
    out_color = float4(_e32.x, _e32.y, _e32.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 v_clip = fragmentinput_main.v_clip_2;
    float2 v_uv = fragmentinput_main.v_uv_2;
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    float4 _e5 = out_color;
    return _e5;
}
