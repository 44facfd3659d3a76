struct WaterUniforms {
    float4 water_color;
    float4 shadow_color;
    float4 displacement;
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
Texture2D<float4> water_displacement_tex : register(t4, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState water_displacement_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];
static float3 v_world_1 = (float3)0;
cbuffer water : register(b1, space1) { WaterUniforms water; }
cbuffer frame : register(b0) { FrameUniforms frame; }
Texture2D<float4> water_reflection_tex : register(t2, space1);
static const SamplerState water_reflection_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
static float4 out_color = (float4)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float3 v_world_2 : LOC1;
};

float3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout float mask, inout float3 water_color, inout float3 shadow_color)
{
    float _e25 = mask;
    float3 _e27 = shadow_color;
    float3 _e28 = water_color;
    return (((_e25 >= 0.5)).xxx ? _e27 : _e28);
}

float2 water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(inout float2 rg, inout float amplitude, inout float2 texel)
{
    float2 d = (float2)0;

    float2 _e26 = rg;
    float _e33 = amplitude;
    float2 _e34 = texel;
    d = (((clamp(_e26, (0.0).xx, (1.0).xx) * 2.0) - (1.0).xx) * (_e34 * _e33));
    float _e37 = amplitude;
    float2 _e39 = d;
    return (((_e37 == 0.0)).xx ? float2(0.0, 0.0) : _e39);
}

float2 water_displacement_coord_u0028_vf2_u003b_vf4_u003b(inout float2 world_xz, inout float4 displacement)
{
    float2 _e24 = world_xz;
    float _e26 = displacement[1u];
    float4 _e28 = displacement;
    return ((_e24 * _e26) + _e28.zw);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_)
{
    float4 _e23 = clip_;
    float _e26 = clip_[3u];
    return (((_e23.xy / (_e26).xx) * 0.5) + (0.5).xx);
}

void main_1()
{
    float2 uv = (float2)0;
    float4 param = (float4)0;
    float2 rg_1 = (float2)0;
    float2 param_1 = (float2)0;
    float4 param_2 = (float4)0;
    float2 offset = (float2)0;
    float2 param_3 = (float2)0;
    float param_4 = (float)0;
    float2 param_5 = (float2)0;
    float mask_1 = (float)0;
    float param_6 = (float)0;
    float3 param_7 = (float3)0;
    float3 param_8 = (float3)0;

    float4 _e35 = v_clip_1;
    param = _e35;
    const float2 _e36 = projective_uv_u0028_vf4_u003b(param);
    uv = _e36;
    float3 _e37 = v_world_1;
    param_1 = _e37.xz;
    float4 _e40 = water.displacement;
    param_2 = _e40;
    const float2 _e41 = water_displacement_coord_u0028_vf2_u003b_vf4_u003b(param_1, param_2);
    float4 _e42 = water_displacement_tex.Sample(water_displacement_smp, _e41);
    rg_1 = _e42.xy;
    float2 _e44 = rg_1;
    param_3 = _e44;
    float _e47 = water.displacement[0u];
    param_4 = _e47;
    float4 _e49 = frame.viewport;
    param_5 = _e49.zw;
    const float2 _e51 = water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(param_3, param_4, param_5);
    offset = _e51;
    float2 _e52 = uv;
    float2 _e53 = offset;
    float4 _e55 = water_reflection_tex.Sample(water_reflection_smp, (_e52 + _e53));
    mask_1 = _e55.w;
    float _e57 = mask_1;
    param_6 = _e57;
    float4 _e59 = water.water_color;
    param_7 = _e59.xyz;
    float4 _e62 = water.shadow_color;
    param_8 = _e62.xyz;
    const float3 _e64 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_6, param_7, param_8);
    out_color = float4(_e64.x, _e64.y, _e64.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 v_clip = fragmentinput_main.v_clip_2;
    float3 v_world = fragmentinput_main.v_world_2;
    v_clip_1 = v_clip;
    v_world_1 = v_world;
    main_1();
    float4 _e5 = out_color;
    return _e5;
}
