struct OutlineUniforms {
    float4 color;
};

static float4 out_color = (float4)0;
Texture2D<float4> outline_mask : register(t2);
static float4 gl_FragCoord_1 = (float4)0;
cbuffer outline : register(b0) { OutlineUniforms outline; }
Texture2D<uint4> outline_ids : register(t1);

struct FragmentInput_main {
    float4 gl_FragCoord_2 : SV_Position;
};

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

void main_1()
{
    float4 _e6 = gl_FragCoord_1;
    float4 _e9 = outline_mask.Load(int3(naga_f2i32(_e6.xy), int(0)));
    out_color = _e9;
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
