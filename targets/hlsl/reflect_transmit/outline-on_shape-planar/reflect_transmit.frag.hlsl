struct ReflectTransmitUniforms {
    row_major float4x4 reflect_view_proj;
    float4 plane;
    float4 weights;
    float4 blend;
    float4 highlight;
};

struct ObjectUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    float4 color;
    uint4 outline;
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

static float4 v_clip_1 = (float4)0;
Texture2D<float4> rt_reflection_tex : register(t2, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState rt_screen_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
Texture2D<float4> rt_transmission_tex : register(t4, space1);
cbuffer rt : register(b1, space1) { ReflectTransmitUniforms rt; }
static float4 out_color = (float4)0;
static uint2 out_id_width = (uint2)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }
cbuffer frame : register(b0) { FrameUniforms frame; }
Texture2D<float4> rt_highlight_tex : register(t6, space1);
static const SamplerState rt_highlight_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[7]];

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e28 = object_id;
    uint _e29 = width_px;
    return uint2(_e28, _e29);
}

float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout float3 c, inout float3 weights)
{
    float _e29 = weights[0u];
    float _e31 = c[0u];
    float _e34 = weights[1u];
    float _e36 = c[1u];
    float _e40 = weights[2u];
    float _e42 = c[2u];
    return (((_e29 * _e31) + (_e34 * _e36)) + (_e40 * _e42));
}

float3 reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(inout float3 reflection, inout float3 transmission, inout float3 weights_1, inout float reflection_important, inout float4 blend)
{
    float i_r = (float)0;
    float3 param = (float3)0;
    float3 param_1 = (float3)0;
    float i_t = (float)0;
    float3 param_2 = (float3)0;
    float3 param_3 = (float3)0;
    bool refl = (bool)0;
    float3 important = (float3)0;
    float i_other = (float)0;
    float k = (float)0;
    float local = (float)0;

    float3 _e42 = reflection;
    param = _e42;
    float3 _e43 = weights_1;
    param_1 = _e43;
    const float _e44 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e44;
    float3 _e45 = transmission;
    param_2 = _e45;
    float3 _e46 = weights_1;
    param_3 = _e46;
    const float _e47 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e47;
    float _e48 = reflection_important;
    refl = (_e48 >= 0.5);
    bool _e50 = refl;
    float3 _e51 = reflection;
    float3 _e52 = transmission;
    important = ((_e50).xxx ? _e51 : _e52);
    bool _e55 = refl;
    float _e56 = i_t;
    float _e57 = i_r;
    i_other = (_e55 ? _e56 : _e57);
    float _e59 = i_r;
    float _e60 = i_t;
    float _e64 = blend[0u];
    if ((abs((_e59 - _e60)) > _e64)) {
        float3 _e66 = important;
        return _e66;
    }
    float _e67 = i_other;
    float _e69 = blend[1u];
    if ((_e67 <= _e69)) {
        float _e72 = blend[2u];
        local = _e72;
    } else {
        float _e74 = blend[3u];
        local = _e74;
    }
    float _e75 = local;
    k = _e75;
    float3 _e76 = important;
    float _e77 = k;
    float _e78 = i_other;
    return clamp((_e76 * (_e77 * _e78)), (0.0).xxx, (1.0).xxx);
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

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param_4 = (float4)0;

    float4 _e28 = clip_1;
    param_4 = _e28;
    const float2 _e29 = projective_uv_safe_u0028_vf4_u003b(param_4);
    return _e29;
}

void main_1()
{
    float2 screen = (float2)0;
    float4 param_5 = (float4)0;
    float2 mirrored = (float2)0;
    float3 reflection_1 = (float3)0;
    float3 transmission_1 = (float3)0;
    float3 color = (float3)0;
    float3 param_6 = (float3)0;
    float3 param_7 = (float3)0;
    float3 param_8 = (float3)0;
    float param_9 = (float)0;
    float4 param_10 = (float4)0;
    uint param_11 = (uint)0;
    uint param_12 = (uint)0;

    float4 _e39 = v_clip_1;
    param_5 = _e39;
    const float2 _e40 = projective_uv_u0028_vf4_u003b(param_5);
    screen = _e40;
    float2 _e41 = screen;
    mirrored = _e41;
    float2 _e42 = mirrored;
    float4 _e43 = rt_reflection_tex.Sample(rt_screen_smp, _e42);
    reflection_1 = _e43.xyz;
    float2 _e45 = screen;
    float4 _e46 = rt_transmission_tex.Sample(rt_screen_smp, _e45);
    transmission_1 = _e46.xyz;
    float3 _e48 = reflection_1;
    param_6 = _e48;
    float3 _e49 = transmission_1;
    param_7 = _e49;
    float4 _e51 = rt.weights;
    param_8 = _e51.xyz;
    float _e55 = rt.weights[3u];
    param_9 = _e55;
    float4 _e57 = rt.blend;
    param_10 = _e57;
    const float3 _e58 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_6, param_7, param_8, param_9, param_10);
    color = _e58;
    float3 _e59 = color;
    out_color = float4(_e59.x, _e59.y, _e59.z, 1.0);
    uint _e66 = object.outline[0u];
    param_11 = _e66;
    uint _e69 = object.outline[1u];
    param_12 = _e69;
    const uint2 _e70 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_11, param_12);
    out_id_width = _e70;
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
    v_clip_1 = v_clip;
    main_1();
    float4 _e4 = out_color;
    uint2 _e5 = out_id_width;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e4, _e5);
    return fragmentoutput;
}
