struct gl_PerVertex {
    float4 gl_Position : SV_Position;
    float gl_PointSize;
    float gl_ClipDistance[1];
    float gl_CullDistance[1];
    int _end_pad_0;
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
static int gl_VertexIndex_1 = (int)0;

float4 fullscreen_triangle_position_u0028_i1_u003b(inout int vertex_index)
{
    float2 p = (float2)0;

    int _e11 = vertex_index;
    int _e16 = vertex_index;
    p = float2(float(((_e11 << asuint(int(1))) & int(2))), float((_e16 & int(2))));
    float2 _e20 = p;
    float2 _e23 = ((_e20 * 2.0) - (1.0).xx);
    return float4(_e23.x, _e23.y, 0.0, 1.0);
}

void main_1()
{
    int param = (int)0;

    int _e10 = gl_VertexIndex_1;
    param = _e10;
    const float4 _e11 = fullscreen_triangle_position_u0028_i1_u003b(param);
    unnamed.gl_Position = _e11;
    return;
}

float4 main(uint gl_VertexIndex : SV_VertexID) : SV_Position
{
    gl_VertexIndex_1 = int(gl_VertexIndex);
    main_1();
    float _e6 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e6);
    float4 _e8 = unnamed.gl_Position;
    return _e8;
}
