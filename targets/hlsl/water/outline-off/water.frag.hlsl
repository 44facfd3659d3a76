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

static float4 gl_FragCoord_1 = (float4)0;
Texture2D<float4> water_displacement_tex : register(t4, space1);
cbuffer water : register(b1, space1) { WaterUniforms water; }
Texture2D<float4> water_reflection_tex : register(t2, space1);
cbuffer frame : register(b0) { FrameUniforms frame; }
static float4 out_color = (float4)0;
cbuffer object : register(b0, space1) { ObjectUniforms object; }

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

float3 water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(inout float mask, inout float3 water_color, inout float3 shadow_color)
{
    float _e24 = mask;
    float3 _e26 = shadow_color;
    float3 _e27 = water_color;
    return (((_e24 >= 0.5)).xxx ? _e26 : _e27);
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
    int2 _e28 = pixel;
    int2 _e29 = viewport;
    int2 _e33 = size;
    int2 _e35 = viewport;
    q = naga_div(asint(asuint(clamp(_e28, int2(int(0), int(0)), asint(asuint(_e29) - asuint((int(1)).xx)))) * asuint(_e33)), max(_e35, int2(int(1), int(1))));
    int2 _e38 = q;
    int2 _e39 = size;
    float4 _e43 = mask_1.Load(int3(clamp(_e38, int2(int(0), int(0)), asint(asuint(_e39) - asuint((int(1)).xx))), int(0)));
    return _e43.w;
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
    float _e36 = displacement[1u];
    cell = max(naga_f2i32(_e36), int(1));
    int _e40 = pixel_1[0u];
    int _e42 = cell;
    float _e45 = displacement[2u];
    tx = asint(asuint(naga_div(max(_e40, int(0)), _e42)) + asuint(max(naga_f2i32(_e45), int(0))));
    int _e50 = pixel_1[1u];
    int _e52 = cell;
    float _e55 = displacement[3u];
    ty = asint(asuint(naga_div(max(_e50, int(0)), _e52)) + asuint(max(naga_f2i32(_e55), int(0))));
    int _e59 = tx;
    int _e60 = tx;
    int _e62 = size_1[0u];
    int _e65 = size_1[0u];
    int _e68 = ty;
    int _e69 = ty;
    int _e71 = size_1[1u];
    int _e74 = size_1[1u];
    t = int2(asint(asuint(_e59) - asuint(asint(asuint(naga_div(_e60, _e62)) * asuint(_e65)))), asint(asuint(_e68) - asuint(asint(asuint(naga_div(_e69, _e71)) * asuint(_e74)))));
    int2 _e78 = t;
    float4 _e79 = tex.Load(int3(_e78, int(0)));
    rg = _e79.xy;
    float _e82 = rg[0u];
    kx = naga_f2i32(round((_e82 * 255.0)));
    float _e87 = rg[1u];
    ky = naga_f2i32(round((_e87 * 255.0)));
    float _e92 = displacement[0u];
    amplitude = naga_f2i32(_e92);
    int _e94 = kx;
    int _e95 = kx;
    int _e98 = amplitude;
    int _e101 = ky;
    int _e102 = ky;
    int _e105 = amplitude;
    return int2(naga_div(asint(asuint(asint(asuint(asint(asuint(_e94) + asuint(_e95))) - asuint(int(255)))) * asuint(_e98)), int(255)), naga_div(asint(asuint(asint(asuint(asint(asuint(_e101) + asuint(_e102))) - asuint(int(255)))) * asuint(_e105)), int(255)));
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

    float4 _e31 = gl_FragCoord_1;
    pixel_2 = naga_f2i32(_e31.xy);
    int2 _e34 = pixel_2;
    param = _e34;
    float4 _e36 = water.displacement;
    param_1 = _e36;
    const int2 _e37 = water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(water_displacement_tex, param, param_1);
    offset = _e37;
    int2 _e38 = pixel_2;
    int2 _e39 = offset;
    float4 _e42 = frame.viewport;
    param_2 = asint(asuint(_e38) + asuint(_e39));
    param_3 = naga_f2i32(_e42.xy);
    const float _e45 = water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(water_reflection_tex, param_2, param_3);
    mask_2 = _e45;
    float _e46 = mask_2;
    param_4 = _e46;
    float4 _e48 = water.water_color;
    param_5 = _e48.xyz;
    float4 _e51 = water.shadow_color;
    param_6 = _e51.xyz;
    const float3 _e53 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(param_4, param_5, param_6);
    out_color = float4(_e53.x, _e53.y, _e53.z, 1.0);
    return;
}

float4 main(FragmentInput_main fragmentinput_main) : SV_Target0
{
    float4 gl_FragCoord = fragmentinput_main.gl_FragCoord_2;
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    float4 _e3 = out_color;
    return _e3;
}
