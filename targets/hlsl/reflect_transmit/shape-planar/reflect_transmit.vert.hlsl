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

struct gl_PerVertex {
    float4 gl_Position : SV_Position;
    float gl_PointSize;
    float gl_ClipDistance[1];
    float gl_CullDistance[1];
    int _end_pad_0;
};

struct ReflectTransmitUniforms {
    row_major float4x4 reflect_view_proj;
    float4 plane;
    float4 weights;
    float4 blend;
    float4 highlight;
};

struct VertexOutput {
    float4 member : LOC0;
    float4 gl_Position : SV_Position;
};

gl_PerVertex Constructgl_PerVertex(float4 arg0, float arg1, float arg2[1], float arg3[1]) {
    gl_PerVertex ret = (gl_PerVertex)0;
    ret.gl_Position = arg0;
    ret.gl_PointSize = arg1;
    ret.gl_ClipDistance = arg2;
    ret.gl_CullDistance = arg3;
    return ret;
}

typedef float ret_ZeroValuearray1_float_[1];
ret_ZeroValuearray1_float_ ZeroValuearray1_float_() {
    return (float[1])0;
}

cbuffer object : register(b0, space1) { ObjectUniforms object; }
static float3 in_position_1 = (float3)0;
cbuffer frame : register(b0) { FrameUniforms frame; }
static float4 v_clip = (float4)0;
static gl_PerVertex unnamed = Constructgl_PerVertex(float4(0.0, 0.0, 0.0, 1.0), 1.0, ZeroValuearray1_float_(), ZeroValuearray1_float_());
cbuffer rt : register(b1, space1) { ReflectTransmitUniforms rt; }
Texture2D<float4> rt_reflection_tex : register(t2, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState rt_screen_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
Texture2D<float4> rt_transmission_tex : register(t4, space1);
Texture2D<float4> rt_highlight_tex : register(t6, space1);
static const SamplerState rt_highlight_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[7]];

struct VertexOutput_main {
    float4 member : LOC0;
    float4 gl_Position : SV_Position;
};

void main_1()
{
    float4 world = (float4)0;
    float4 clip_ = (float4)0;

    float4x4 _e17 = object.model;
    float3 _e18 = in_position_1;
    world = mul(float4(_e18.x, _e18.y, _e18.z, 1.0), _e17);
    float4x4 _e25 = frame.view_proj;
    float4 _e26 = world;
    clip_ = mul(_e26, _e25);
    float4 _e28 = clip_;
    v_clip = _e28;
    float4 _e29 = clip_;
    unnamed.gl_Position = _e29;
    return;
}

VertexOutput ConstructVertexOutput(float4 arg0, float4 arg1) {
    VertexOutput ret = (VertexOutput)0;
    ret.member = arg0;
    ret.gl_Position = arg1;
    return ret;
}

VertexOutput_main main(float3 in_position : LOC0)
{
    in_position_1 = in_position;
    main_1();
    float _e6 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e6);
    float4 _e8 = v_clip;
    float4 _e9 = unnamed.gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e8, _e9);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.member, vertexoutput.gl_Position };
    return vertexoutput_1;
}
