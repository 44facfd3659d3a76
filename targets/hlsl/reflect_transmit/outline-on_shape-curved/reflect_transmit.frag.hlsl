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

struct FragmentOutput {
    float4 member : SV_Target0;
    uint2 member_1 : SV_Target1;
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
static uint2 out_id_width = (uint2)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float4 v_reflect_clip_2 : LOC1;
    float3 v_world_2 : LOC2;
    float3 v_normal_2 : LOC3;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e34 = object_id;
    uint _e35 = width_px;
    return uint2(_e34, _e35);
}

float3 safe_normalize_u0028_vf3_u003b(inout float3 v)
{
    float len2_ = (float)0;
    float3 local = (float3)0;

    float3 _e35 = v;
    float3 _e36 = v;
    len2_ = dot(_e35, _e36);
    float _e38 = len2_;
    if ((_e38 > 1e-20)) {
        float3 _e40 = v;
        float _e41 = len2_;
        local = (_e40 * rsqrt(_e41));
    } else {
        local = float3(0.0, 0.0, 0.0);
    }
    float3 _e44 = local;
    return _e44;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout float3 normal, inout float3 to_eye, inout float offset)
{
    float n_dot_v = (float)0;
    float3 param = (float3)0;
    float3 param_1 = (float3)0;

    float3 _e38 = normal;
    param = _e38;
    const float3 _e39 = safe_normalize_u0028_vf3_u003b(param);
    float3 _e40 = to_eye;
    param_1 = _e40;
    const float3 _e41 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e39, _e41);
    float _e43 = n_dot_v;
    float _e44 = offset;
    return clamp((_e43 + _e44), 0.0, 1.0);
}

float reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(inout float3 c, inout float3 weights)
{
    float _e35 = weights[0u];
    float _e37 = c[0u];
    float _e40 = weights[1u];
    float _e42 = c[1u];
    float _e46 = weights[2u];
    float _e48 = c[2u];
    return (((_e35 * _e37) + (_e40 * _e42)) + (_e46 * _e48));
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

    float3 _e48 = reflection;
    param_2 = _e48;
    float3 _e49 = weights_1;
    param_3 = _e49;
    const float _e50 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_2, param_3);
    i_r = _e50;
    float3 _e51 = transmission;
    param_4 = _e51;
    float3 _e52 = weights_1;
    param_5 = _e52;
    const float _e53 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(param_4, param_5);
    i_t = _e53;
    float _e54 = reflection_important;
    refl = (_e54 >= 0.5);
    bool _e56 = refl;
    float3 _e57 = reflection;
    float3 _e58 = transmission;
    important = ((_e56).xxx ? _e57 : _e58);
    bool _e61 = refl;
    float _e62 = i_t;
    float _e63 = i_r;
    i_other = (_e61 ? _e62 : _e63);
    float _e65 = i_r;
    float _e66 = i_t;
    float _e70 = blend[0u];
    if ((abs((_e65 - _e66)) > _e70)) {
        float3 _e72 = important;
        return _e72;
    }
    float _e73 = i_other;
    float _e75 = blend[1u];
    if ((_e73 <= _e75)) {
        float _e78 = blend[2u];
        local_1 = _e78;
    } else {
        float _e80 = blend[3u];
        local_1 = _e80;
    }
    float _e81 = local_1;
    k = _e81;
    float3 _e82 = important;
    float _e83 = k;
    float _e84 = i_other;
    return clamp((_e82 * (_e83 * _e84)), (0.0).xxx, (1.0).xxx);
}

float2 projective_uv_safe_u0028_vf4_u003b(inout float4 clip_)
{
    float w = (float)0;
    float local_2 = (float)0;

    float _e36 = clip_[3u];
    if ((_e36 >= 0.0)) {
        float _e39 = clip_[3u];
        local_2 = max(_e39, 1e-6);
    } else {
        float _e42 = clip_[3u];
        local_2 = min(_e42, -1e-6);
    }
    float _e44 = local_2;
    w = _e44;
    float4 _e45 = clip_;
    float _e47 = w;
    return ((clamp((_e45.xy / (_e47).xx), float2(-1000000.0, -1000000.0), float2(1000000.0, 1000000.0)) * 0.5) + (0.5).xx);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_1)
{
    float4 param_6 = (float4)0;

    float4 _e34 = clip_1;
    param_6 = _e34;
    const float2 _e35 = projective_uv_safe_u0028_vf4_u003b(param_6);
    return _e35;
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
    uint param_17 = (uint)0;
    uint param_18 = (uint)0;

    float4 _e51 = v_clip_1;
    param_7 = _e51;
    const float2 _e52 = projective_uv_u0028_vf4_u003b(param_7);
    screen = _e52;
    float4 _e53 = v_reflect_clip_1;
    param_8 = _e53;
    const float2 _e54 = projective_uv_safe_u0028_vf4_u003b(param_8);
    mirrored = _e54;
    float2 _e55 = mirrored;
    float4 _e56 = rt_reflection_tex.Sample(rt_screen_smp, _e55);
    reflection_1 = _e56.xyz;
    float2 _e58 = screen;
    float4 _e59 = rt_transmission_tex.Sample(rt_screen_smp, _e58);
    transmission_1 = _e59.xyz;
    float3 _e61 = reflection_1;
    param_9 = _e61;
    float3 _e62 = transmission_1;
    param_10 = _e62;
    float4 _e64 = rt.weights;
    param_11 = _e64.xyz;
    float _e68 = rt.weights[3u];
    param_12 = _e68;
    float4 _e70 = rt.blend;
    param_13 = _e70;
    const float3 _e71 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(param_9, param_10, param_11, param_12, param_13);
    color = _e71;
    float4 _e73 = frame.camera_pos;
    float3 _e75 = v_world_1;
    float3 _e77 = v_normal_1;
    param_14 = _e77;
    param_15 = (_e73.xyz - _e75);
    float _e80 = rt.highlight[3u];
    param_16 = _e80;
    const float _e81 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_14, param_15, param_16);
    t = _e81;
    float _e82 = t;
    float4 _e84 = rt_highlight_tex.Sample(rt_highlight_smp, float2(_e82, 0.5));
    highlight = _e84.x;
    float3 _e86 = color;
    float4 _e88 = rt.highlight;
    float _e90 = highlight;
    color = lerp(_e86, _e88.xyz, (_e90).xxx);
    float3 _e93 = color;
    out_color = float4(_e93.x, _e93.y, _e93.z, 1.0);
    uint _e100 = object.outline[0u];
    param_17 = _e100;
    uint _e103 = object.outline[1u];
    param_18 = _e103;
    const uint2 _e104 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_17, param_18);
    out_id_width = _e104;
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
    float4 v_reflect_clip = fragmentinput_main.v_reflect_clip_2;
    float3 v_normal = fragmentinput_main.v_normal_2;
    float3 v_world = fragmentinput_main.v_world_2;
    v_clip_1 = v_clip;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    float4 _e10 = out_color;
    uint2 _e11 = out_id_width;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e10, _e11);
    return fragmentoutput;
}
