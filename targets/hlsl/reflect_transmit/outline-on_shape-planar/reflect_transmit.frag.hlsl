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
    uint _e22 = object_id;
    uint _e23 = width_px;
    return uint2(_e22, _e23);
}

float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout float3 c, inout float3 weights)
{
    float _e23 = weights[0u];
    float _e25 = c[0u];
    float _e28 = weights[1u];
    float _e30 = c[1u];
    float _e34 = weights[2u];
    float _e36 = c[2u];
    return (((_e23 * _e25) + (_e28 * _e30)) + (_e34 * _e36));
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

    float3 _e36 = reflection;
    param = _e36;
    float3 _e37 = weights_1;
    param_1 = _e37;
    const float _e38 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e38;
    float3 _e39 = transmission;
    param_2 = _e39;
    float3 _e40 = weights_1;
    param_3 = _e40;
    const float _e41 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e41;
    float _e42 = reflection_important;
    refl = (_e42 >= 0.5);
    bool _e44 = refl;
    float3 _e45 = reflection;
    float3 _e46 = transmission;
    important = ((_e44).xxx ? _e45 : _e46);
    bool _e49 = refl;
    float _e50 = i_t;
    float _e51 = i_r;
    i_other = (_e49 ? _e50 : _e51);
    float _e53 = i_r;
    float _e54 = i_t;
    float _e58 = blend[0u];
    if ((abs((_e53 - _e54)) > _e58)) {
        float3 _e60 = important;
        return _e60;
    }
    float _e61 = i_other;
    float _e63 = blend[1u];
    if ((_e61 <= _e63)) {
        float _e66 = blend[2u];
        local = _e66;
    } else {
        float _e68 = blend[3u];
        local = _e68;
    }
    float _e69 = local;
    k = _e69;
    float3 _e70 = important;
    float _e71 = k;
    float _e72 = i_other;
    return clamp((_e70 * (_e71 * _e72)), (0.0).xxx, (1.0).xxx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_)
{
    float4 _e21 = clip_;
    float _e24 = clip_[3u];
    return (((_e21.xy / (_e24).xx) * 0.5) + (0.5).xx);
}

void main_1()
{
    float2 screen = (float2)0;
    float4 param_4 = (float4)0;
    float2 mirrored = (float2)0;
    float3 reflection_1 = (float3)0;
    float3 transmission_1 = (float3)0;
    float3 color = (float3)0;
    float3 param_5 = (float3)0;
    float3 param_6 = (float3)0;
    float3 param_7 = (float3)0;
    float param_8 = (float)0;
    float4 param_9 = (float4)0;
    uint param_10 = (uint)0;
    uint param_11 = (uint)0;

    float4 _e33 = v_clip_1;
    param_4 = _e33;
    const float2 _e34 = projective_uv_u0028_vf4_u003b(param_4);
    screen = _e34;
    float2 _e35 = screen;
    mirrored = _e35;
    float2 _e36 = mirrored;
    float4 _e37 = rt_reflection_tex.Sample(rt_screen_smp, _e36);
    reflection_1 = _e37.xyz;
    float2 _e39 = screen;
    float4 _e40 = rt_transmission_tex.Sample(rt_screen_smp, _e39);
    transmission_1 = _e40.xyz;
    float3 _e42 = reflection_1;
    param_5 = _e42;
    float3 _e43 = transmission_1;
    param_6 = _e43;
    float4 _e45 = rt.weights;
    param_7 = _e45.xyz;
    float _e49 = rt.weights[3u];
    param_8 = _e49;
    float4 _e51 = rt.blend;
    param_9 = _e51;
    const float3 _e52 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_5, param_6, param_7, param_8, param_9);
    color = _e52;
    float3 _e53 = color;
    out_color = float4(_e53.x, _e53.y, _e53.z, 1.0);
    uint _e60 = object.outline[0u];
    param_10 = _e60;
    uint _e63 = object.outline[1u];
    param_11 = _e63;
    const uint2 _e64 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_10, param_11);
    out_id_width = _e64;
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
