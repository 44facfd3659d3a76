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

    float3 _e25 = eye;
    float4 _e26 = center_;
    d = (_e25 - _e26.xyz);
    float3 _e29 = d;
    float4 _e30 = axis_u;
    float _e34 = axis_u[3u];
    float3 _e36 = d;
    float4 _e37 = axis_v;
    float _e41 = axis_v[3u];
    float _e44 = weight;
    return (float2((dot(_e29, _e30.xyz) / _e34), (dot(_e36, _e37.xyz) / _e41)) * _e44);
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
    float2 st = (float2)0;
    float3 param_1 = (float3)0;
    float4 param_2 = (float4)0;
    float4 param_3 = (float4)0;
    float4 param_4 = (float4)0;
    float param_5 = (float)0;
    float streak = (float)0;

    float4 _e29 = v_clip_1;
    param = _e29;
    const float2 _e30 = projective_uv_u0028_vf4_u003b(param);
    float4 _e31 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e30);
    reflected = _e31.xyz;
    float4 _e34 = object.color;
    float3 _e36 = reflected;
    float _e39 = mirror.surface[0u];
    color = lerp(_e34.xyz, _e36, (_e39).xxx);
    float2 _e42 = v_uv_1;
    float4 _e44 = frame.camera_pos;
    param_1 = _e44.xyz;
    float4 _e47 = mirror.center_;
    param_2 = _e47;
    float4 _e49 = mirror.axis_u;
    param_3 = _e49;
    float4 _e51 = mirror.axis_v;
    param_4 = _e51;
    float _e54 = mirror.highlight[3u];
    param_5 = _e54;
    const float2 _e55 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_1, param_2, param_3, param_4, param_5);
    st = (_e42 + _e55);
    float2 _e57 = st;
    float4 _e58 = mirror_streak_tex.Sample(mirror_streak_smp, _e57);
    streak = _e58.x;
    float3 _e60 = color;
    float4 _e62 = mirror.highlight;
    float _e64 = streak;
    color = lerp(_e60, _e62.xyz, (_e64).xxx);
    float3 _e67 = color;
    out_color = float4(_e67.x, _e67.y, _e67.z, 1.0);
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
