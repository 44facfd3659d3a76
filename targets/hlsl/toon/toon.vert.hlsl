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

struct FrameUniforms {
    row_major float4x4 view_proj;
    row_major float4x4 view;
    float4 camera_pos;
    float4 light_dir;
    float4 light_color;
    float4 viewport;
};

struct VertexOutput {
    float3 member : LOC0;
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
static float3 v_normal = (float3)0;
static float3 in_normal_1 = (float3)0;
static gl_PerVertex unnamed = Constructgl_PerVertex(float4(0.0, 0.0, 0.0, 1.0), 1.0, ZeroValuearray1_float_(), ZeroValuearray1_float_());
cbuffer frame : register(b0) { FrameUniforms frame; }

struct VertexOutput_main {
    float3 member : LOC0;
    float4 gl_Position : SV_Position;
};

void main_1()
{
    float4 world = (float4)0;

    float4x4 _e13 = object.model;
    float3 _e14 = in_position_1;
    world = mul(float4(_e14.x, _e14.y, _e14.z, 1.0), _e13);
    float4x4 _e21 = object.normal_matrix;
    float3 _e22 = in_normal_1;
    v_normal = mul(float4(_e22.x, _e22.y, _e22.z, 0.0), _e21).xyz;
    float4x4 _e30 = frame.view_proj;
    float4 _e31 = world;
    unnamed.gl_Position = mul(_e31, _e30);
    return;
}

VertexOutput ConstructVertexOutput(float3 arg0, float4 arg1) {
    VertexOutput ret = (VertexOutput)0;
    ret.member = arg0;
    ret.gl_Position = arg1;
    return ret;
}

VertexOutput_main main(float3 in_position : LOC0, float3 in_normal : LOC1)
{
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    float _e8 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e8);
    float3 _e10 = v_normal;
    float4 _e11 = unnamed.gl_Position;
    const VertexOutput vertexoutput = ConstructVertexOutput(_e10, _e11);
    const VertexOutput_main vertexoutput_1 = { vertexoutput.member, vertexoutput.gl_Position };
    return vertexoutput_1;
}
