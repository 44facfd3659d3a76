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

struct ReflectTransmitUniforms {
    row_major float4x4 reflect_view_proj;
    float4 plane;
    float4 weights;
    float4 blend;
    float4 highlight;
};

struct gl_PerVertex {
    float4 gl_Position : SV_Position;
    float gl_PointSize;
    float gl_ClipDistance[1];
    float gl_CullDistance[1];
    int _end_pad_0;
};

struct VertexOutput {
    float4 member : LOC0;
    float4 member_1 : LOC1;
    float3 member_2 : LOC2;
    float3 member_3 : LOC3;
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
static float4 v_reflect_clip = (float4)0;
cbuffer rt : register(b1, space1) { ReflectTransmitUniforms rt; }
static float3 v_world = (float3)0;
static float3 v_normal = (float3)0;
static float3 in_normal_1 = (float3)0;
static gl_PerVertex unnamed = Constructgl_PerVertex(float4(0.0, 0.0, 0.0, 1.0), 1.0, ZeroValuearray1_float_(), ZeroValuearray1_float_());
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
    float4 member_1 : LOC1;
    float3 member_2 : LOC2;
    float3 member_3 : LOC3;
    float4 gl_Position : SV_Position;
};

float3 plane_project_u0028_vf3_u003b_vf4_u003b(inout float3 p, inout float4 plane)
{
    float s = (float)0;

    float4 _e26 = plane;
    float3 _e28 = p;
    float _e31 = plane[3u];
    s = clamp((dot(_e26.xyz, _e28) + _e31), -1e30, 1e30);
    float3 _e34 = p;
    float4 _e35 = plane;
    float _e37 = s;
    return (_e34 - (_e35.xyz * _e37));
}

void main_1()
{
    float4 world = (float4)0;
    float4 clip_ = (float4)0;
    float3 param = (float3)0;
    float4 param_1 = (float4)0;

    float4x4 _e28 = object.model;
    float3 _e29 = in_position_1;
    world = mul(float4(_e29.x, _e29.y, _e29.z, 1.0), _e28);
    float4x4 _e36 = frame.view_proj;
    float4 _e37 = world;
    clip_ = mul(_e37, _e36);
    float4 _e39 = clip_;
    v_clip = _e39;
    float4x4 _e41 = rt.reflect_view_proj;
    float4 _e42 = world;
    param = _e42.xyz;
    float4 _e45 = rt.plane;
    param_1 = _e45;
    const float3 _e46 = plane_project_u0028_vf3_u003b_vf4_u003b(param, param_1);
    v_reflect_clip = mul(float4(_e46.x, _e46.y, _e46.z, 1.0), _e41);
    float4 _e52 = world;
    v_world = _e52.xyz;
    float4x4 _e55 = object.normal_matrix;
    float3 _e56 = in_normal_1;
    v_normal = mul(float4(_e56.x, _e56.y, _e56.z, 0.0), _e55).xyz;
    float4 _e63 = clip_;
    unnamed.gl_Position = _e63;
    return;
}

VertexOutput ConstructVertexOutput(float4 arg0, float4 arg1, float3 arg2, float3 arg3, float4 arg4) {
    VertexOutput ret = (VertexOutput)0;
    ret.member = arg0;
    ret.member_1 = arg1;
    ret.member_2 = arg2;
    ret.member_3 = arg3;
    ret.gl_Position = arg4;
    return ret;
}

VertexOutput_main main(float3 in_position : LOC0, float3 in_normal : LOC1)
{
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    float _e11 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e11);
    float4 _e13 = v_clip;
    float4 _e14 = v_reflect_clip;
    float3 _e15 = v_world;
    float3 _e16 = v_normal;
    float4 _e17 = unnamed.gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e13, _e14, _e15, _e16, _e17);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.member, vertexoutput.member_1, vertexoutput.member_2, vertexoutput.member_3, vertexoutput.gl_Position };
    return vertexoutput_1;
}
