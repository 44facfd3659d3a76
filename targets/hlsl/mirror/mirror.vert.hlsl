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

struct gl_PerVertex {
    float4 gl_Position : SV_Position;
    float gl_PointSize;
    float gl_ClipDistance[1];
    float gl_CullDistance[1];
    int _end_pad_0;
};

struct VertexOutput {
    float4 member : LOC0;
    float2 member_1 : LOC1;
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

cbuffer frame : register(b0) { FrameUniforms frame; }
cbuffer object : register(b0, space1) { ObjectUniforms object; }
static float3 in_position_1 = (float3)0;
static float4 v_clip = (float4)0;
static float2 v_uv = (float2)0;
static float2 in_uv_1 = (float2)0;
static gl_PerVertex unnamed = Constructgl_PerVertex(float4(0.0, 0.0, 0.0, 1.0), 1.0, ZeroValuearray1_float_(), ZeroValuearray1_float_());

struct VertexOutput_main {
    float4 member : LOC0;
    float2 member_1 : LOC1;
    float4 gl_Position : SV_Position;
};

void main_1()
{
    float4 clip_ = (float4)0;

    float4x4 _e12 = frame.view_proj;
    float4x4 _e14 = object.model;
    float3 _e15 = in_position_1;
    clip_ = mul(mul(float4(_e15.x, _e15.y, _e15.z, 1.0), _e14), _e12);
    float4 _e22 = clip_;
    v_clip = _e22;
    float2 _e23 = in_uv_1;
    v_uv = _e23;
    float4 _e24 = clip_;
    unnamed.gl_Position = _e24;
    return;
}

VertexOutput ConstructVertexOutput(float4 arg0, float2 arg1, float4 arg2) {
    VertexOutput ret = (VertexOutput)0;
    ret.member = arg0;
    ret.member_1 = arg1;
    ret.gl_Position = arg2;
    return ret;
}

VertexOutput_main main(float3 in_position : LOC0, float2 in_uv : LOC2)
{
    in_position_1 = in_position;
    in_uv_1 = in_uv;
    main_1();
    float _e9 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e9);
    float4 _e11 = v_clip;
    float2 _e12 = v_uv;
    float4 _e13 = unnamed.gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e11, _e12, _e13);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.member, vertexoutput.member_1, vertexoutput.gl_Position };
    return vertexoutput_1;
}
