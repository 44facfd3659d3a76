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
static float2 v_uv_1 = (float2)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
Texture2D<float4> mirror_streak_tex : register(t4, space1);
static const SamplerState mirror_streak_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];
static float4 out_color = (float4)0;
static uint2 out_id_width = (uint2)0;

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float2 v_uv_2 : LOC1;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e23 = object_id;
    uint _e24 = width_px;
    return uint2(_e23, _e24);
}

float2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout float3 eye, inout float4 center_, inout float4 axis_u, inout float4 axis_v, inout float weight)
{
    float3 d = (float3)0;

    float3 _e27 = eye;
    float4 _e28 = center_;
    d = (_e27 - _e28.xyz);
    float3 _e31 = d;
    float4 _e32 = axis_u;
    float _e36 = axis_u[3u];
    float3 _e38 = d;
    float4 _e39 = axis_v;
    float _e43 = axis_v[3u];
    float _e46 = weight;
    return (float2((dot(_e31, _e32.xyz) / _e36), (dot(_e38, _e39.xyz) / _e43)) * _e46);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_)
{
    float4 _e22 = clip_;
    float _e25 = clip_[3u];
    return (((_e22.xy / (_e25).xx) * 0.5) + (0.5).xx);
}

void main_1()
{
    float3 reflected = (float3)0;
    float4 param = (float4)0;
    float3 color = (float3)0;
    float2 st = (float2)0;
    float3 param_1 = (float3)0;
    float4 param_2 = (float4)0;
    float4 param_3 = (float4)0;
    float4 param_4 = (float4)0;
    float param_5 = (float)0;
    float streak = (float)0;
    uint param_6 = (uint)0;
    uint param_7 = (uint)0;

    float4 _e33 = v_clip_1;
    param = _e33;
    const float2 _e34 = projective_uv_u0028_vf4_u003b(param);
    float4 _e35 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e34);
    reflected = _e35.xyz;
    float4 _e38 = object.color;
    float3 _e40 = reflected;
    float _e43 = mirror.surface[0u];
    color = lerp(_e38.xyz, _e40, (_e43).xxx);
    float2 _e46 = v_uv_1;
    float4 _e48 = frame.camera_pos;
    param_1 = _e48.xyz;
    float4 _e51 = mirror.center_;
    param_2 = _e51;
    float4 _e53 = mirror.axis_u;
    param_3 = _e53;
    float4 _e55 = mirror.axis_v;
    param_4 = _e55;
    float _e58 = mirror.highlight[3u];
    param_5 = _e58;
    const float2 _e59 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_1, param_2, param_3, param_4, param_5);
    st = (_e46 + _e59);
    float2 _e61 = st;
    float4 _e62 = mirror_streak_tex.Sample(mirror_streak_smp, _e61);
    streak = _e62.x;
    float3 _e64 = color;
    float4 _e66 = mirror.highlight;
    float _e68 = streak;
    color = lerp(_e64, _e66.xyz, (_e68).xxx);
    float3 _e71 = color;
    out_color = float4(_e71.x, _e71.y, _e71.z, 1.0);
    uint _e78 = object.outline[0u];
    param_6 = _e78;
    uint _e81 = object.outline[1u];
    param_7 = _e81;
    const uint2 _e82 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_6, param_7);
    out_id_width = _e82;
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
