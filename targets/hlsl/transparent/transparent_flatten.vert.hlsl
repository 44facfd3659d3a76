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

struct ObjectUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    float4 color;
    uint4 outline;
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

static gl_PerVertex unnamed = Constructgl_PerVertex(float4(0.0, 0.0, 0.0, 1.0), 1.0, ZeroValuearray1_float_(), ZeroValuearray1_float_());
cbuffer frame : register(b0) { FrameUniforms frame; }
cbuffer object : register(b0, space1) { ObjectUniforms object; }
static float3 in_position_1 = (float3)0;

void main_1()
{
    float4x4 _e8 = frame.view_proj;
    float4x4 _e10 = object.model;
    float3 _e11 = in_position_1;
    unnamed.gl_Position = mul(mul(float4(_e11.x, _e11.y, _e11.z, 1.0), _e10), _e8);
    return;
}

float4 main(float3 in_position : LOC0) : SV_Position
{
    in_position_1 = in_position;
    main_1();
    float _e5 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e5);
    float4 _e7 = unnamed.gl_Position;
    return _e7;
}
