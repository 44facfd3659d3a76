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
static float2 v_uv_1 = (float2)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
Texture2D<float4> mirror_streak_tex : register(t4, space1);
static const SamplerState mirror_streak_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];
static float4 out_color = (float4)0;

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float2 v_uv_2 : LOC1;
};

float2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout float3 eye, inout float4 center_, inout float4 axis_u, inout float4 axis_v, inout float weight)
{
    float3 d = (float3)0;
    float su = (float)0;
    float local = (float)0;
    float sv = (float)0;
    float local_1 = (float)0;

    float3 _e37 = eye;
    float4 _e38 = center_;
    d = (_e37 - _e38.xyz);
    float _e42 = axis_u[3u];
    if ((_e42 > 1e-20)) {
        float3 _e44 = d;
        float4 _e45 = axis_u;
        float _e49 = axis_u[3u];
        local = (dot(_e44, _e45.xyz) / _e49);
    } else {
        local = 0.0;
    }
    float _e51 = local;
    su = _e51;
    float _e53 = axis_v[3u];
    if ((_e53 > 1e-20)) {
        float3 _e55 = d;
        float4 _e56 = axis_v;
        float _e60 = axis_v[3u];
        local_1 = (dot(_e55, _e56.xyz) / _e60);
    } else {
        local_1 = 0.0;
    }
    float _e62 = local_1;
    sv = _e62;
    float _e63 = su;
    float _e64 = sv;
    float _e66 = weight;
    return clamp((float2(_e63, _e64) * _e66), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0));
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local_2 = (float)0;

    float _e31 = clip_[3u];
    if ((_e31 >= 0.0)) {
        float _e34 = clip_[3u];
        local_2 = max(_e34, 1e-6);
    } else {
        float _e37 = clip_[3u];
        local_2 = min(_e37, -1e-6);
    }
    float _e39 = local_2;
    w = _e39;
    float4 _e40 = clip_;
    float _e42 = w;
    return ((clamp((_e40.xy / (_e42).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param = (float4)0;

    float4 _e29 = clip_1;
    param = _e29;
    const float2 _e30 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e30;
}

void main_1()
{
    float3 reflected = (float3)0;
    float4 param_1 = (float4)0;
    float3 color = (float3)0;
    float2 st = (float2)0;
    float3 param_2 = (float3)0;
    float4 param_3 = (float4)0;
    float4 param_4 = (float4)0;
    float4 param_5 = (float4)0;
    float param_6 = (float)0;
    float streak = (float)0;

    float4 _e37 = v_clip_1;
    param_1 = _e37;
    const float2 _e38 = projective_uv_u0028_vf4_u003b(param_1);
    float4 _e39 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e38);
    reflected = _e39.xyz;
    float4 _e42 = object.color;
    float3 _e44 = reflected;
    float _e47 = mirror.surface[0u];
    color = lerp(_e42.xyz, _e44, (_e47).xxx);
    float2 _e50 = v_uv_1;
    float4 _e52 = frame.camera_pos;
    param_2 = _e52.xyz;
    float4 _e55 = mirror.center_;
    param_3 = _e55;
    float4 _e57 = mirror.axis_u;
    param_4 = _e57;
    float4 _e59 = mirror.axis_v;
    param_5 = _e59;
    float _e62 = mirror.highlight[3u];
    param_6 = _e62;
    const float2 _e63 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_2, param_3, param_4, param_5, param_6);
    st = (_e50 + _e63);
    float2 _e65 = st;
    float4 _e66 = mirror_streak_tex.Sample(mirror_streak_smp, _e65);
    streak = _e66.x;
    float3 _e68 = color;
    float4 _e70 = mirror.highlight;
    float _e72 = streak;
    color = lerp(_e68, _e70.xyz, (_e72).xxx);
    float3 _e75 = color;
    out_color = float4(_e75.x, _e75.y, _e75.z, 1.0);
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
