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

struct FragmentOutput {
    float4 member : SV_Target0;
    uint2 member_1 : SV_Target1;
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
static uint2 out_id_width = (uint2)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }

struct FragmentInput_main {
    float4 v_clip_2 : LOC0;
    float3 v_world_2 : LOC1;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e26 = object_id;
    uint _e27 = width_px;
    return uint2(_e26, _e27);
}

float3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout float mask, inout float3 water_color, inout float3 shadow_color)
{
    float _e27 = mask;
    float3 _e29 = shadow_color;
    float3 _e30 = water_color;
    return (((_e27 >= 0.5)).xxx ? _e29 : _e30);
}

float2 water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(inout float2 rg, inout float amplitude, inout float2 texel)
{
    float2 d = (float2)0;

    float2 _e28 = rg;
    float _e35 = amplitude;
    float2 _e36 = texel;
    d = (((clamp(_e28, (0.0).xx, (1.0).xx) * 2.0) - (1.0).xx) * (_e36 * _e35));
    float _e39 = amplitude;
    float2 _e41 = d;
    return (((_e39 == 0.0)).xx ? float2(0.0, 0.0) : _e41);
}

float2 water_displacement_coord_u0028_vf2_u003b_vf4_u003b(inout float2 world_xz, inout float4 displacement)
{
    float2 _e26 = world_xz;
    float _e28 = displacement[1u];
    float4 _e30 = displacement;
    return ((_e26 * _e28) + _e30.zw);
}

float2 projective_uv_u0028_vf4_u003b(inout float4 clip_)
{
    float4 _e25 = clip_;
    float _e28 = clip_[3u];
    return (((_e25.xy / (_e28).xx) * 0.5) + (0.5).xx);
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
    uint param_9 = (uint)0;
    uint param_10 = (uint)0;

    float4 _e39 = v_clip_1;
    param = _e39;
    const float2 _e40 = projective_uv_u0028_vf4_u003b(param);
    uv = _e40;
    float3 _e41 = v_world_1;
    param_1 = _e41.xz;
    float4 _e44 = water.displacement;
    param_2 = _e44;
    const float2 _e45 = water_displacement_coord_u0028_vf2_u003b_vf4_u003b(param_1, param_2);
    float4 _e46 = water_displacement_tex.Sample(water_displacement_smp, _e45);
    rg_1 = _e46.xy;
    float2 _e48 = rg_1;
    param_3 = _e48;
    float _e51 = water.displacement[0u];
    param_4 = _e51;
    float4 _e53 = frame.viewport;
    param_5 = _e53.zw;
    const float2 _e55 = water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(param_3, param_4, param_5);
    offset = _e55;
    float2 _e56 = uv;
    float2 _e57 = offset;
    float4 _e59 = water_reflection_tex.Sample(water_reflection_smp, (_e56 + _e57));
    mask_1 = _e59.w;
    float _e61 = mask_1;
    param_6 = _e61;
    float4 _e63 = water.water_color;
    param_7 = _e63.xyz;
    float4 _e66 = water.shadow_color;
    param_8 = _e66.xyz;
    const float3 _e68 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_6, param_7, param_8);
    out_color = float4(_e68.x, _e68.y, _e68.z, 1.0);
    uint _e75 = object.outline[0u];
    param_9 = _e75;
    uint _e78 = object.outline[1u];
    param_10 = _e78;
    const uint2 _e79 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_9, param_10);
    out_id_width = _e79;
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
    float3 v_world = fragmentinput_main.v_world_2;
    v_clip_1 = v_clip;
    v_world_1 = v_world;
    main_1();
    float4 _e6 = out_color;
    uint2 _e7 = out_id_width;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e6, _e7);
    return fragmentoutput;
}
