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
static float4 v_reflect_clip_1 = (float4)0;
Texture2D<float4> rt_reflection_tex : register(t2, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState rt_screen_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
Texture2D<float4> rt_transmission_tex : register(t4, space1);
cbuffer rt : register(b1, space1) { ReflectTransmitUniforms rt; }
static float3 v_normal_1 = (float3)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
static float3 v_world_1 = (float3)0;
Texture2D<float4> rt_highlight_tex : register(t6, space1);
static const SamplerState rt_highlight_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[7]];
static float4 out_color = (float4)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float4 v_reflect_clip_2 : LOC1;
    float3 v_world_2 : LOC2;
    float3 v_normal_2 : LOC3;
};

float3 safe_normalize_u0028_vf3_u003b(inout float3 v)
{
    float len2_ = (float)0;
    float3 local = (float3)0;

    float3 _e34 = v;
    float3 _e35 = v;
    len2_ = dot(_e34, _e35);
    float _e37 = len2_;
    if ((_e37 > 1e-20)) {
        float3 _e39 = v;
        float _e40 = len2_;
        local = (_e39 * rsqrt(_e40));
    } else {
        local = float3(0.0, 0.0, 0.0);
    }
    float3 _e43 = local;
    return _e43;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout float3 normal, inout float3 to_eye, inout float offset)
{
    float n_dot_v = (float)0;
    float3 param = (float3)0;
    float3 param_1 = (float3)0;

    float3 _e37 = normal;
    param = _e37;
    const float3 _e38 = safe_normalize_u0028_vf3_u003b(param);
    float3 _e39 = to_eye;
    param_1 = _e39;
    const float3 _e40 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e38, _e40);
    float _e42 = n_dot_v;
    float _e43 = offset;
    return clamp((_e42 + _e43), 0.0, 1.0);
}

float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout float3 c, inout float3 weights)
{
    float _e34 = weights[0u];
    float _e36 = c[0u];
    float _e39 = weights[1u];
    float _e41 = c[1u];
    float _e45 = weights[2u];
    float _e47 = c[2u];
    return (((_e34 * _e36) + (_e39 * _e41)) + (_e45 * _e47));
}

float3 reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(inout float3 reflection, inout float3 transmission, inout float3 weights_1, inout float reflection_important, inout float4 blend)
{
    float i_r = (float)0;
    float3 param_2 = (float3)0;
    float3 param_3 = (float3)0;
    float i_t = (float)0;
    float3 param_4 = (float3)0;
    float3 param_5 = (float3)0;
    bool refl = (bool)0;
    float3 important = (float3)0;
    float i_other = (float)0;
    float k = (float)0;
    float local_1 = (float)0;

    float3 _e47 = reflection;
    param_2 = _e47;
    float3 _e48 = weights_1;
    param_3 = _e48;
    const float _e49 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_r = _e49;
    float3 _e50 = transmission;
    param_4 = _e50;
    float3 _e51 = weights_1;
    param_5 = _e51;
    const float _e52 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_4, param_5);
    i_t = _e52;
    float _e53 = reflection_important;
    refl = (_e53 >= 0.5);
    bool _e55 = refl;
    float3 _e56 = reflection;
    float3 _e57 = transmission;
    important = ((_e55).xxx ? _e56 : _e57);
    bool _e60 = refl;
    float _e61 = i_t;
    float _e62 = i_r;
    i_other = (_e60 ? _e61 : _e62);
    float _e64 = i_r;
    float _e65 = i_t;
    float _e69 = blend[0u];
    if ((abs((_e64 - _e65)) > _e69)) {
        float3 _e71 = important;
        return _e71;
    }
    float _e72 = i_other;
    float _e74 = blend[1u];
    if ((_e72 <= _e74)) {
        float _e77 = blend[2u];
        local_1 = _e77;
    } else {
        float _e79 = blend[3u];
        local_1 = _e79;
    }
    float _e80 = local_1;
    k = _e80;
    float3 _e81 = important;
    float _e82 = k;
    float _e83 = i_other;
    return clamp((_e81 * (_e82 * _e83)), (0.0).xxx, (1.0).xxx);
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local_2 = (float)0;

    float _e35 = clip_[3u];
    if ((_e35 >= 0.0)) {
        float _e38 = clip_[3u];
        local_2 = max(_e38, 1e-6);
    } else {
        float _e41 = clip_[3u];
        local_2 = min(_e41, -1e-6);
    }
    float _e43 = local_2;
    w = _e43;
    float4 _e44 = clip_;
    float _e46 = w;
    return ((clamp((_e44.xy / (_e46).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param_6 = (float4)0;

    float4 _e33 = clip_1;
    param_6 = _e33;
    const float2 _e34 = projective_uv_safe_u0028_vf4_u003b(param_6);
    return _e34;
}

void main_1()
{
    float2 screen = (float2)0;
    float4 param_7 = (float4)0;
    float2 mirrored = (float2)0;
    float4 param_8 = (float4)0;
    float3 reflection_1 = (float3)0;
    float3 transmission_1 = (float3)0;
    float3 color = (float3)0;
    float3 param_9 = (float3)0;
    float3 param_10 = (float3)0;
    float3 param_11 = (float3)0;
    float param_12 = (float)0;
    float4 param_13 = (float4)0;
    float t = (float)0;
    float3 param_14 = (float3)0;
    float3 param_15 = (float3)0;
    float param_16 = (float)0;
    float highlight = (float)0;

    float4 _e48 = v_clip_1;
    param_7 = _e48;
    const float2 _e49 = projective_uv_u0028_vf4_u003b(param_7);
    screen = _e49;
    float4 _e50 = v_reflect_clip_1;
    param_8 = _e50;
    const float2 _e51 = projective_uv_safe_u0028_vf4_u003b(param_8);
    mirrored = _e51;
    float2 _e52 = mirrored;
    float4 _e53 = rt_reflection_tex.Sample(rt_screen_smp, _e52);
    reflection_1 = _e53.xyz;
    float2 _e55 = screen;
    float4 _e56 = rt_transmission_tex.Sample(rt_screen_smp, _e55);
    transmission_1 = _e56.xyz;
    float3 _e58 = reflection_1;
    param_9 = _e58;
    float3 _e59 = transmission_1;
    param_10 = _e59;
    float4 _e61 = rt.weights;
    param_11 = _e61.xyz;
    float _e65 = rt.weights[3u];
    param_12 = _e65;
    float4 _e67 = rt.blend;
    param_13 = _e67;
    const float3 _e68 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_9, param_10, param_11, param_12, param_13);
    color = _e68;
    float4 _e70 = frame.camera_pos;
    float3 _e72 = v_world_1;
    float3 _e74 = v_normal_1;
    param_14 = _e74;
    param_15 = (_e70.xyz - _e72);
    float _e77 = rt.highlight[3u];
    param_16 = _e77;
    const float _e78 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_14, param_15, param_16);
    t = _e78;
    float _e79 = t;
    float4 _e81 = rt_highlight_tex.Sample(rt_highlight_smp, float2(_e79, 0.5));
    highlight = _e81.x;
    float3 _e83 = color;
    float4 _e85 = rt.highlight;
    float _e87 = highlight;
    color = lerp(_e83, _e85.xyz, (_e87).xxx);
    float3 _e90 = color;
    out_color = float4(_e90.x, _e90.y, _e90.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 v_clip = fragmentinput_main.v_clip_2;
    float4 v_reflect_clip = fragmentinput_main.v_reflect_clip_2;
    float3 v_normal = fragmentinput_main.v_normal_2;
    float3 v_world = fragmentinput_main.v_world_2;
    v_clip_1 = v_clip;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    float4 _e9 = out_color;
    return _e9;
}
