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

static float4 gl_FragCoord_1 = (float4)0;
Texture2D<float4> water_displacement_tex : register(t4, space1);
cbuffer water : register(b1, space1) { WaterUniforms water; }
Texture2D<float4> water_reflection_tex : register(t2, space1);
cbuffer frame : register(b0) { FrameUniforms frame; }
static float4 out_color = (float4)0;
static uint2 out_id_width = (uint2)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

uint2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px)
{
    uint _e25 = object_id;
    uint _e26 = width_px;
    return uint2(_e25, _e26);
}

float3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout float mask, inout float3 water_color, inout float3 shadow_color)
{
    float _e26 = mask;
    float3 _e28 = shadow_color;
    float3 _e29 = water_color;
    return (((_e26 >= 0.5)).xxx ? _e28 : _e29);
}

int2 naga_div(int2 lhs, int2 rhs) {
    return lhs / (((lhs == int(-2147483647 - 1) & rhs == -1) | (rhs == 0)) ? 1 : rhs);
}

uint2 NagaMipDimensions2D(Texture2D<float4> tex, uint mip_level)
{
    uint4 ret;
    tex.GetDimensions(mip_level, ret.x, ret.y, ret.z);
    return ret.xy;
}

float water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(Texture2D<float4> mask_1, inout int2 pixel, inout int2 viewport)
{
    int2 size = (int2)0;
    int2 q = (int2)0;

    size = int2(NagaMipDimensions2D(mask_1, int(0)));
    int2 _e30 = pixel;
    int2 _e31 = viewport;
    int2 _e35 = size;
    int2 _e37 = viewport;
    q = naga_div(asint(asuint(clamp(_e30, int2(int(0), int(0)), asint(asuint(_e31) - asuint((int(1)).xx)))) * asuint(_e35)), max(_e37, int2(int(1), int(1))));
    int2 _e40 = q;
    int2 _e41 = size;
    float4 _e45 = mask_1.Load(int3(clamp(_e40, int2(int(0), int(0)), asint(asuint(_e41) - asuint((int(1)).xx))), int(0)));
    return _e45.w;
}

int naga_div(int lhs, int rhs) {
    return lhs / (((lhs == int(-2147483647 - 1) & rhs == -1) | (rhs == 0)) ? 1 : rhs);
}

int naga_f2i32(float value) {
    return int(clamp(value, -2147483600.0, 2147483500.0));
}

int2 water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(Texture2D<float4> tex, inout int2 pixel_1, inout float4 displacement)
{
    int2 size_1 = (int2)0;
    int cell = (int)0;
    int tx = (int)0;
    int ty = (int)0;
    int2 t = (int2)0;
    float2 rg = (float2)0;
    int kx = (int)0;
    int ky = (int)0;
    int amplitude = (int)0;

    size_1 = int2(NagaMipDimensions2D(tex, int(0)));
    float _e38 = displacement[1u];
    cell = max(naga_f2i32(_e38), int(1));
    int _e42 = pixel_1[0u];
    int _e44 = cell;
    float _e47 = displacement[2u];
    tx = asint(asuint(naga_div(max(_e42, int(0)), _e44)) + asuint(max(naga_f2i32(_e47), int(0))));
    int _e52 = pixel_1[1u];
    int _e54 = cell;
    float _e57 = displacement[3u];
    ty = asint(asuint(naga_div(max(_e52, int(0)), _e54)) + asuint(max(naga_f2i32(_e57), int(0))));
    int _e61 = tx;
    int _e62 = tx;
    int _e64 = size_1[0u];
    int _e67 = size_1[0u];
    int _e70 = ty;
    int _e71 = ty;
    int _e73 = size_1[1u];
    int _e76 = size_1[1u];
    t = int2(asint(asuint(_e61) - asuint(asint(asuint(naga_div(_e62, _e64)) * asuint(_e67)))), asint(asuint(_e70) - asuint(asint(asuint(naga_div(_e71, _e73)) * asuint(_e76)))));
    int2 _e80 = t;
    float4 _e81 = tex.Load(int3(_e80, int(0)));
    rg = _e81.xy;
    float _e84 = rg[0u];
    kx = naga_f2i32(round((_e84 * 255.0)));
    float _e89 = rg[1u];
    ky = naga_f2i32(round((_e89 * 255.0)));
    float _e94 = displacement[0u];
    amplitude = naga_f2i32(_e94);
    int _e96 = kx;
    int _e97 = kx;
    int _e100 = amplitude;
    int _e103 = ky;
    int _e104 = ky;
    int _e107 = amplitude;
    return int2(naga_div(asint(asuint(asint(asuint(asint(asuint(_e96) + asuint(_e97))) - asuint(int(255)))) * asuint(_e100)), int(255)), naga_div(asint(asuint(asint(asuint(asint(asuint(_e103) + asuint(_e104))) - asuint(int(255)))) * asuint(_e107)), int(255)));
}

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    int2 pixel_2 = (int2)0;
    int2 offset = (int2)0;
    int2 param = (int2)0;
    float4 param_1 = (float4)0;
    float mask_2 = (float)0;
    int2 param_2 = (int2)0;
    int2 param_3 = (int2)0;
    float param_4 = (float)0;
    float3 param_5 = (float3)0;
    float3 param_6 = (float3)0;
    uint param_7 = (uint)0;
    uint param_8 = (uint)0;

    float4 _e35 = gl_FragCoord_1;
    pixel_2 = naga_f2i32(_e35.xy);
    int2 _e38 = pixel_2;
    param = _e38;
    float4 _e40 = water.displacement;
    param_1 = _e40;
    const int2 _e41 = water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(water_displacement_tex, param, param_1);
    offset = _e41;
    int2 _e42 = pixel_2;
    int2 _e43 = offset;
    float4 _e46 = frame.viewport;
    param_2 = asint(asuint(_e42) + asuint(_e43));
    param_3 = naga_f2i32(_e46.xy);
    const float _e49 = water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(water_reflection_tex, param_2, param_3);
    mask_2 = _e49;
    float _e50 = mask_2;
    param_4 = _e50;
    float4 _e52 = water.water_color;
    param_5 = _e52.xyz;
    float4 _e55 = water.shadow_color;
    param_6 = _e55.xyz;
    const float3 _e57 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_4, param_5, param_6);
    out_color = float4(_e57.x, _e57.y, _e57.z, 1.0);
    uint _e64 = object.outline[0u];
    param_7 = _e64;
    uint _e67 = object.outline[1u];
    param_8 = _e67;
    const uint2 _e68 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_7, param_8);
    out_id_width = _e68;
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
    float4 gl_FragCoord = fragmentinput_main.gl_FragCoord_2;
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    float4 _e4 = out_color;
    uint2 _e5 = out_id_width;
    const FragmentOutput fragmentoutput = ConstructFragmentOutput(_e4, _e5);
    return fragmentoutput;
}
