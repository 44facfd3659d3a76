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

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local = (float)0;

    float _e27 = clip_[3u];
    if ((_e27 >= 0.0)) {
        float _e30 = clip_[3u];
        local = max(_e30, 1e-6);
    } else {
        float _e33 = clip_[3u];
        local = min(_e33, -1e-6);
    }
    float _e35 = local;
    w = _e35;
    float4 _e36 = clip_;
    float _e38 = w;
    return ((clamp((_e36.xy / (_e38).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param = (float4)0;

    float4 _e25 = clip_1;
    param = _e25;
    const float2 _e26 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e26;
}

void main_1()
{
    float3 reflected = (float3)0;
    float4 param_1 = (float4)0;
    float3 color = (float3)0;

    float4 _e26 = v_clip_1;
    param_1 = _e26;
    const float2 _e27 = projective_uv_u0028_vf4_u003b(param_1);
    float4 _e28 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e27);
    reflected = _e28.xyz;
    float4 _e31 = object.color;
    float3 _e33 = reflected;
    float _e36 = mirror.surface[0u];
    color = lerp(_e31.xyz, _e33, (_e36).xxx);
    float3 _e39 = color;
    out_color = float4(_e39.x, _e39.y, _e39.z, 1.0);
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
