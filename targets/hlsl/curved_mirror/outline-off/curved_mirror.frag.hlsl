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

struct FragmentInput_main {
    float4 v_reflect_clip_2 : LOC0;
    float3 v_world_2 : LOC1;
    float3 v_normal_2 : LOC2;
};

float3 safe_normalize_u0028_vf3_u003b(inout float3 v)
{
    float len2_ = (float)0;
    float3 local = (float3)0;

    float3 _e29 = v;
    float3 _e30 = v;
    len2_ = dot(_e29, _e30);
    float _e32 = len2_;
    if ((_e32 > 1e-20)) {
        float3 _e34 = v;
        float _e35 = len2_;
        local = (_e34 * rsqrt(_e35));
    } else {
        local = float3(0.0, 0.0, 0.0);
    }
    float3 _e38 = local;
    return _e38;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout float3 normal, inout float3 to_eye, inout float offset)
{
    float n_dot_v = (float)0;
    float3 param = (float3)0;
    float3 param_1 = (float3)0;

    float3 _e32 = normal;
    param = _e32;
    const float3 _e33 = safe_normalize_u0028_vf3_u003b(param);
    float3 _e34 = to_eye;
    param_1 = _e34;
    const float3 _e35 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e33, _e35);
    float _e37 = n_dot_v;
    float _e38 = offset;
    return clamp((_e37 + _e38), 0.0, 1.0);
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local_1 = (float)0;

    float _e30 = clip_[3u];
    if ((_e30 >= 0.0)) {
        float _e33 = clip_[3u];
        local_1 = max(_e33, 1e-6);
    } else {
        float _e36 = clip_[3u];
        local_1 = min(_e36, -1e-6);
    }
    float _e38 = local_1;
    w = _e38;
    float4 _e39 = clip_;
    float _e41 = w;
    return ((clamp((_e39.xy / (_e41).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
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

    float4 _e34 = v_reflect_clip_1;
    param_2 = _e34;
    const float2 _e35 = projective_uv_safe_u0028_vf4_u003b(param_2);
    float4 _e36 = curved_reflection_tex.Sample(curved_reflection_smp, _e35);
    reflected = _e36.xyz;
    float4 _e39 = object.color;
    float3 _e41 = reflected;
    float _e44 = curved.surface[0u];
    color = lerp(_e39.xyz, _e41, (_e44).xxx);
    float4 _e48 = frame.camera_pos;
    float3 _e50 = v_world_1;
    float3 _e52 = v_normal_1;
    param_3 = _e52;
    param_4 = (_e48.xyz - _e50);
    float _e55 = curved.highlight[3u];
    param_5 = _e55;
    const float _e56 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_3, param_4, param_5);
    t = _e56;
    float _e57 = t;
    float4 _e59 = curved_highlight_tex.Sample(curved_highlight_smp, float2(_e57, 0.5));
    highlight = _e59.x;
    float3 _e61 = color;
    float4 _e63 = curved.highlight;
    float _e65 = highlight;
    color = lerp(_e61, _e63.xyz, (_e65).xxx);
    float3 _e68 = color;
    out_color = float4(_e68.x, _e68.y, _e68.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 v_reflect_clip = fragmentinput_main.v_reflect_clip_2;
    float3 v_normal = fragmentinput_main.v_normal_2;
    float3 v_world = fragmentinput_main.v_world_2;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    float4 _e7 = out_color;
    return _e7;
}
