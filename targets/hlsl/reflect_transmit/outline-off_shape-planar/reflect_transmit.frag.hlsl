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
    float _e28 = weights[0u];
    float _e30 = c[0u];
    float _e33 = weights[1u];
    float _e35 = c[1u];
    float _e39 = weights[2u];
    float _e41 = c[2u];
    return (((_e28 * _e30) + (_e33 * _e35)) + (_e39 * _e41));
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

    float3 _e41 = reflection;
    param = _e41;
    float3 _e42 = weights_1;
    param_1 = _e42;
    const float _e43 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param, param_1);
    i_r = _e43;
    float3 _e44 = transmission;
    param_2 = _e44;
    float3 _e45 = weights_1;
    param_3 = _e45;
    const float _e46 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_t = _e46;
    float _e47 = reflection_important;
    refl = (_e47 >= 0.5);
    bool _e49 = refl;
    float3 _e50 = reflection;
    float3 _e51 = transmission;
    important = ((_e49).xxx ? _e50 : _e51);
    bool _e54 = refl;
    float _e55 = i_t;
    float _e56 = i_r;
    i_other = (_e54 ? _e55 : _e56);
    float _e58 = i_r;
    float _e59 = i_t;
    float _e63 = blend[0u];
    if ((abs((_e58 - _e59)) > _e63)) {
        float3 _e65 = important;
        return _e65;
    }
    float _e66 = i_other;
    float _e68 = blend[1u];
    if ((_e66 <= _e68)) {
        float _e71 = blend[2u];
        local = _e71;
    } else {
        float _e73 = blend[3u];
        local = _e73;
    }
    float _e74 = local;
    k = _e74;
    float3 _e75 = important;
    float _e76 = k;
    float _e77 = i_other;
    return clamp((_e75 * (_e76 * _e77)), (0.0).xxx, (1.0).xxx);
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local_1 = (float)0;

    float _e29 = clip_[3u];
    if ((_e29 >= 0.0)) {
        float _e32 = clip_[3u];
        local_1 = max(_e32, 1e-6);
    } else {
        float _e35 = clip_[3u];
        local_1 = min(_e35, -1e-6);
    }
    float _e37 = local_1;
    w = _e37;
    float4 _e38 = clip_;
    float _e40 = w;
    return ((clamp((_e38.xy / (_e40).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param_4 = (float4)0;

    float4 _e27 = clip_1;
    param_4 = _e27;
    const float2 _e28 = projective_uv_safe_u0028_vf4_u003b(param_4);
    return _e28;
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

    float4 _e36 = v_clip_1;
    param_5 = _e36;
    const float2 _e37 = projective_uv_u0028_vf4_u003b(param_5);
    screen = _e37;
    float2 _e38 = screen;
    mirrored = _e38;
    float2 _e39 = mirrored;
    float4 _e40 = rt_reflection_tex.Sample(rt_screen_smp, _e39);
    reflection_1 = _e40.xyz;
    float2 _e42 = screen;
    float4 _e43 = rt_transmission_tex.Sample(rt_screen_smp, _e42);
    transmission_1 = _e43.xyz;
    float3 _e45 = reflection_1;
    param_6 = _e45;
    float3 _e46 = transmission_1;
    param_7 = _e46;
    float4 _e48 = rt.weights;
    param_8 = _e48.xyz;
    float _e52 = rt.weights[3u];
    param_9 = _e52;
    float4 _e54 = rt.blend;
    param_10 = _e54;
    const float3 _e55 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_6, param_7, param_8, param_9, param_10);
    color = _e55;
    float3 _e56 = color;
    out_color = float4(_e56.x, _e56.y, _e56.z, 1.0);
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
