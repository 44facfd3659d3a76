struct ObjectUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    float4 color;
    uint4 outline;
};

struct CurvedMirrorUniforms {
    row_major float4x4 reflect_view_proj;
    float4 plane;
    float4 highlight;
    float4 surface;
};

struct gl_PerVertex {
    float4 gl_Position : SV_Position;
    float gl_PointSize;
    float gl_ClipDistance[1];
    float gl_CullDistance[1];
    int _end_pad_0;
};

struct FrameUniforms {
    row_major float4x4 view_proj;
    row_major float4x4 view;
    float4 camera_pos;
    float4 light_dir;
    float4 light_color;
    float4 viewport;
};

struct VertexOutput {
    float4 member : LOC0;
    float3 member_1 : LOC1;
    float3 member_2 : LOC2;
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
cbuffer curved : register(b1, space1) { CurvedMirrorUniforms curved; }
static float4 v_reflect_clip = (float4)0;
static float3 v_world = (float3)0;
static float3 v_normal = (float3)0;
static float3 in_normal_1 = (float3)0;
static gl_PerVertex unnamed = Constructgl_PerVertex(float4(0.0, 0.0, 0.0, 1.0), 1.0, ZeroValuearray1_float_(), ZeroValuearray1_float_());
cbuffer frame : register(b0) { FrameUniforms frame; }
Texture2D<float4> curved_reflection_tex : register(t2, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space250);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space251);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);
static const SamplerState curved_reflection_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[3]];
Texture2D<float4> curved_highlight_tex : register(t4, space1);
static const SamplerState curved_highlight_smp = nagaSamplerHeap[nagaGroup1SamplerIndexArray[5]];

struct VertexOutput_main {
    float4 member : LOC0;
    float3 member_1 : LOC1;
    float3 member_2 : LOC2;
    float4 gl_Position : SV_Position;
};

float3 plane_project_u0028_vf3_u003b_vf4_u003b(inout float3 p, inout float4 plane)
{
    float s = (float)0;

    float4 _e24 = plane;
    float3 _e26 = p;
    float _e29 = plane[3u];
    s = clamp((dot(_e24.xyz, _e26) + _e29), -1e30, 1e30);
    float3 _e32 = p;
    float4 _e33 = plane;
    float _e35 = s;
    return (_e32 - (_e33.xyz * _e35));
}

void main_1()
{
    float4 world = (float4)0;
    float3 on_plane = (float3)0;
    float3 param = (float3)0;
    float4 param_1 = (float4)0;

    float4x4 _e26 = object.model;
    float3 _e27 = in_position_1;
    world = mul(float4(_e27.x, _e27.y, _e27.z, 1.0), _e26);
    float4 _e33 = world;
    param = _e33.xyz;
    float4 _e36 = curved.plane;
    param_1 = _e36;
    const float3 _e37 = plane_project_u0028_vf3_u003b_vf4_u003b(param, param_1);
    on_plane = _e37;
    float4x4 _e39 = curved.reflect_view_proj;
    float3 _e40 = on_plane;
    v_reflect_clip = mul(float4(_e40.x, _e40.y, _e40.z, 1.0), _e39);
    float4 _e46 = world;
    v_world = _e46.xyz;
    float4x4 _e49 = object.normal_matrix;
    float3 _e50 = in_normal_1;
    v_normal = mul(float4(_e50.x, _e50.y, _e50.z, 0.0), _e49).xyz;
    float4x4 _e58 = frame.view_proj;
    float4 _e59 = world;
    unnamed.gl_Position = mul(_e59, _e58);
    return;
}

VertexOutput ConstructVertexOutput(float4 arg0, float3 arg1, float3 arg2, float4 arg3) {
    VertexOutput ret = (VertexOutput)0;
    ret.member = arg0;
    ret.member_1 = arg1;
    ret.member_2 = arg2;
    ret.gl_Position = arg3;
    return ret;
}

VertexOutput_main main(float3 in_position : LOC0, float3 in_normal : LOC1)
{
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    float _e10 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e10);
    float4 _e12 = v_reflect_clip;
    float3 _e13 = v_world;
    float3 _e14 = v_normal;
    float4 _e15 = unnamed.gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e12, _e13, _e14, _e15);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.member, vertexoutput.member_1, vertexoutput.member_2, vertexoutput.gl_Position };
    return vertexoutput_1;
}
