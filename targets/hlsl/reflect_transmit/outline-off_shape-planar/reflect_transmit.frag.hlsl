struct ReflectTransmitUniforms {
    row_major float4x4 reflect_view_proj;
    float4 plane;
    float4 weights;
    float4 blend;
    float4 highlight;
};

struct FrameUniforms {
    row_major float4x4 view_proj;
    row_major float4x4 view;
    float4 camera_pos;
    float4 light_dir;
    float4 light_color;
    float4 viewport;
};

struct ObjectUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    float4 color;
    uint4 outline;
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
cbuffer frame : register(b0) { FrameUniforms frame; }
cbuffer object : register(b0, space1) { ObjectUniforms object; }
Texture2D<float4> rt_highlight_tex : register(t6, space1);
static const SamplerState rt_highlight_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[7]];

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
};

float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout float3 c, inout float3 weights)
{
    float _e22 = weights[0u];
    float _e24 = c[0u];
    float _e27 = weights[1u];
    float _e29 = c[1u];
    float _e33 = weights[2u];
    float _e35 = c[2u];
    return (((_e22 * _e24) + (_e27 * _e29)) + (_e33 * _e35));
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

    float3 _e35 = reflection;
    param = _e35;
    float3 _e36 = weights_1;
    param_1 = _e36;
    const float _e37 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e37;
    float3 _e38 = transmission;
    param_2 = _e38;
    float3 _e39 = weights_1;
    param_3 = _e39;
    const float _e40 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e40;
    float _e41 = reflection_important;
    refl = (_e41 >= 0.5);
    bool _e43 = refl;
    float3 _e44 = reflection;
    float3 _e45 = transmission;
    important = ((_e43).xxx ? _e44 : _e45);
    bool _e48 = refl;
    float _e49 = i_t;
    float _e50 = i_r;
    i_other = (_e48 ? _e49 : _e50);
    float _e52 = i_r;
    float _e53 = i_t;
    float _e57 = blend[0u];
    if ((abs((_e52 - _e53)) > _e57)) {
        float3 _e59 = important;
        return _e59;
    }
    float _e60 = i_other;
    float _e62 = blend[1u];
    if ((_e60 <= _e62)) {
        float _e65 = blend[2u];
        local = _e65;
    } else {
        float _e67 = blend[3u];
        local = _e67;
    }
    float _e68 = local;
    k = _e68;
    float3 _e69 = important;
    float _e70 = k;
    float _e71 = i_other;
    return clamp((_e69 * (_e70 * _e71)), (0.0).xxx, (1.0).xxx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_)
{
    float4 _e20 = clip_;
    float _e23 = clip_[3u];
    return (((_e20.xy / (_e23).xx) * 0.5) + (0.5).xx);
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

    float4 _e30 = v_clip_1;
    param_4 = _e30;
    const float2 _e31 = projective_uv_u0028_vf4_u003b(param_4);
    screen = _e31;
    float2 _e32 = screen;
    mirrored = _e32;
    float2 _e33 = mirrored;
    float4 _e34 = rt_reflection_tex.Sample(rt_screen_smp, _e33);
    reflection_1 = _e34.xyz;
    float2 _e36 = screen;
    float4 _e37 = rt_transmission_tex.Sample(rt_screen_smp, _e36);
    transmission_1 = _e37.xyz;
    float3 _e39 = reflection_1;
    param_5 = _e39;
    float3 _e40 = transmission_1;
    param_6 = _e40;
    float4 _e42 = rt.weights;
    param_7 = _e42.xyz;
    float _e46 = rt.weights[3u];
    param_8 = _e46;
    float4 _e48 = rt.blend;
    param_9 = _e48;
    const float3 _e49 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_5, param_6, param_7, param_8, param_9);
    color = _e49;
    float3 _e50 = color;
    out_color = float4(_e50.x, _e50.y, _e50.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 v_clip = fragmentinput_main.v_clip_2;
    v_clip_1 = v_clip;
    main_1();
    float4 _e3 = out_color;
    return _e3;
}
