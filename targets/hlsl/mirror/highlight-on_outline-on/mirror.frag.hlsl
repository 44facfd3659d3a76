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
    uint _e31 = object_id;
    uint _e32 = width_px;
    return uint2(_e31, _e32);
}

float2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout float3 eye, inout float4 center_, inout float4 axis_u, inout float4 axis_v, inout float weight)
{
    float3 d = (float3)0;
    float su = (float)0;
    float local = (float)0;
    float sv = (float)0;
    float local_1 = (float)0;

    float3 _e39 = eye;
    float4 _e40 = center_;
    d = (_e39 - _e40.xyz);
    float _e44 = axis_u[3u];
    if ((_e44 > 1e-20)) {
        float3 _e46 = d;
        float4 _e47 = axis_u;
        float _e51 = axis_u[3u];
        local = (dot(_e46, _e47.xyz) / _e51);
    } else {
        local = 0.0;
    }
    float _e53 = local;
    su = _e53;
    float _e55 = axis_v[3u];
    if ((_e55 > 1e-20)) {
        float3 _e57 = d;
        float4 _e58 = axis_v;
        float _e62 = axis_v[3u];
        local_1 = (dot(_e57, _e58.xyz) / _e62);
    } else {
        local_1 = 0.0;
    }
    float _e64 = local_1;
    sv = _e64;
    float _e65 = su;
    float _e66 = sv;
    float _e68 = weight;
    return clamp((float2(_e65, _e66) * _e68), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0));
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local_2 = (float)0;

    float _e33 = clip_[3u];
    if ((_e33 >= 0.0)) {
        float _e36 = clip_[3u];
        local_2 = max(_e36, 1e-6);
    } else {
        float _e39 = clip_[3u];
        local_2 = min(_e39, -1e-6);
    }
    float _e41 = local_2;
    w = _e41;
    float4 _e42 = clip_;
    float _e44 = w;
    return ((clamp((_e42.xy / (_e44).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param = (float4)0;

    float4 _e31 = clip_1;
    param = _e31;
    const float2 _e32 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e32;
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
    uint param_7 = (uint)0;
    uint param_8 = (uint)0;

    float4 _e41 = v_clip_1;
    param_1 = _e41;
    const float2 _e42 = projective_uv_u0028_vf4_u003b(param_1);
    float4 _e43 = mirror_reflection_tex.Sample(mirror_reflection_smp, _e42);
    reflected = _e43.xyz;
    float4 _e46 = object.color;
    float3 _e48 = reflected;
    float _e51 = mirror.surface[0u];
    color = lerp(_e46.xyz, _e48, (_e51).xxx);
    float2 _e54 = v_uv_1;
    float4 _e56 = frame.camera_pos;
    param_2 = _e56.xyz;
    float4 _e59 = mirror.center_;
    param_3 = _e59;
    float4 _e61 = mirror.axis_u;
    param_4 = _e61;
    float4 _e63 = mirror.axis_v;
    param_5 = _e63;
    float _e66 = mirror.highlight[3u];
    param_6 = _e66;
    const float2 _e67 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_2, param_3, param_4, param_5, param_6);
    st = (_e54 + _e67);
    float2 _e69 = st;
    float4 _e70 = mirror_streak_tex.Sample(mirror_streak_smp, _e69);
    streak = _e70.x;
    float3 _e72 = color;
    float4 _e74 = mirror.highlight;
    float _e76 = streak;
    color = lerp(_e72, _e74.xyz, (_e76).xxx);
    float3 _e79 = color;
    out_color = float4(_e79.x, _e79.y, _e79.z, 1.0);
    uint _e86 = object.outline[0u];
    param_7 = _e86;
    uint _e89 = object.outline[1u];
    param_8 = _e89;
    const uint2 _e90 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_7, param_8);
    out_id_width = _e90;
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
