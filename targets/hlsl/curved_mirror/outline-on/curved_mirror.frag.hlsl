struct ObjectUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    float4 color;
    uint4 outline;
};

struct CurvedMirrorUniforms {
    row_major float4x4 reflect_view_proj;
    float4 plane;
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

Texture2D<float4> curved_reflection_tex : register(t2, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState curved_reflection_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
static float4 v_reflect_clip_1 = (float4)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }
cbuffer curved : register(b1, space1) { CurvedMirrorUniforms curved; }
static float3 v_normal_1 = (float3)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
static float3 v_world_1 = (float3)0;
Texture2D<float4> curved_highlight_tex : register(t4, space1);
static const SamplerState curved_highlight_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];
static float4 out_color = (float4)0;
static uint2 out_id_width = (uint2)0;

struct FragmentInput_main {
    float4 v_reflect_clip_2 : LOC0;
    float3 v_world_2 : LOC1;
    float3 v_normal_2 : LOC2;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e30 = object_id;
    uint _e31 = width_px;
    return uint2(_e30, _e31);
}

float3 safe_normalize_u0028_vf3_u003b(inout float3 v)
{
    float len2_ = (float)0;
    float3 local = (float3)0;

    float3 _e31 = v;
    float3 _e32 = v;
    len2_ = dot(_e31, _e32);
    float _e34 = len2_;
    if ((_e34 > 1e-20)) {
        float3 _e36 = v;
        float _e37 = len2_;
        local = (_e36 * rsqrt(_e37));
    } else {
        local = float3(0.0, 0.0, 0.0);
    }
    float3 _e40 = local;
    return _e40;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout float3 normal, inout float3 to_eye, inout float offset)
{
    float n_dot_v = (float)0;
    float3 param = (float3)0;
    float3 param_1 = (float3)0;

    float3 _e34 = normal;
    param = _e34;
    const float3 _e35 = safe_normalize_u0028_vf3_u003b(param);
    float3 _e36 = to_eye;
    param_1 = _e36;
    const float3 _e37 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e35, _e37);
    float _e39 = n_dot_v;
    float _e40 = offset;
    return clamp((_e39 + _e40), 0.0, 1.0);
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local_1 = (float)0;

    float _e32 = clip_[3u];
    if ((_e32 >= 0.0)) {
        float _e35 = clip_[3u];
        local_1 = max(_e35, 1e-6);
    } else {
        float _e38 = clip_[3u];
        local_1 = min(_e38, -1e-6);
    }
    float _e40 = local_1;
    w = _e40;
    float4 _e41 = clip_;
    float _e43 = w;
    return ((clamp((_e41.xy / (_e43).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

void main_1()
{
    float3 reflected = (float3)0;
    float4 param_2 = (float4)0;
    float3 color = (float3)0;
    float t = (float)0;
    float3 param_3 = (float3)0;
    float3 param_4 = (float3)0;
    float param_5 = (float)0;
    float highlight = (float)0;
    uint param_6 = (uint)0;
    uint param_7 = (uint)0;

    float4 _e38 = v_reflect_clip_1;
    param_2 = _e38;
    const float2 _e39 = projective_uv_safe_u0028_vf4_u003b(param_2);
    float4 _e40 = curved_reflection_tex.Sample(curved_reflection_smp, _e39);
    reflected = _e40.xyz;
    float4 _e43 = object.color;
    float3 _e45 = reflected;
    float _e48 = curved.surface[0u];
    color = lerp(_e43.xyz, _e45, (_e48).xxx);
    float4 _e52 = frame.camera_pos;
    float3 _e54 = v_world_1;
    float3 _e56 = v_normal_1;
    param_3 = _e56;
    param_4 = (_e52.xyz - _e54);
    float _e59 = curved.highlight[3u];
    param_5 = _e59;
    const float _e60 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_3, param_4, param_5);
    t = _e60;
    float _e61 = t;
    float4 _e63 = curved_highlight_tex.Sample(curved_highlight_smp, float2(_e61, 0.5));
    highlight = _e63.x;
    float3 _e65 = color;
    float4 _e67 = curved.highlight;
    float _e69 = highlight;
    color = lerp(_e65, _e67.xyz, (_e69).xxx);
    float3 _e72 = color;
    out_color = float4(_e72.x, _e72.y, _e72.z, 1.0);
    uint _e79 = object.outline[0u];
    param_6 = _e79;
    uint _e82 = object.outline[1u];
    param_7 = _e82;
    const uint2 _e83 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_6, param_7);
    out_id_width = _e83;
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
    float4 v_reflect_clip = fragmentinput_main.v_reflect_clip_2;
    float3 v_normal = fragmentinput_main.v_normal_2;
    float3 v_world = fragmentinput_main.v_world_2;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    float4 _e8 = out_color;
    uint2 _e9 = out_id_width;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e8, _e9);
    return fragmentoutput;
}
