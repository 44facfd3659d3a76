#version 310 es

precision highp float;
precision highp int;

struct gen_gl_PerVertex {
    vec4 gen_gl_Position;
    float gen_gl_PointSize;
    float gen_gl_ClipDistance[1];
    float gen_gl_CullDistance[1];
};
gen_gl_PerVertex unnamed = gen_gl_PerVertex(vec4(0.0, 0.0, 0.0, 1.0), 1.0, float[1](0.0), float[1](0.0));

int gen_gl_VertexIndex_1 = 0;


vec4 fullscreen_triangle_position_u0028_i1_u003b(inout int vertex_index) {
    vec2 p = vec2(0.0);
    int _e11 = vertex_index;
    int _e16 = vertex_index;
    p = vec2(float(((_e11 << uint(1)) & 2)), float((_e16 & 2)));
    vec2 _e20 = p;
    vec2 _e23 = ((_e20 * 2.0) - vec2(1.0));
    return vec4(_e23.x, _e23.y, 0.0, 1.0);
}

void main_1() {
    int param = 0;
    int _e10 = gen_gl_VertexIndex_1;
    param = _e10;
    vec4 _e11 = fullscreen_triangle_position_u0028_i1_u003b(param);
    unnamed.gen_gl_Position = _e11;
    return;
}

void main() {
    uint gen_gl_VertexIndex = uint(gl_VertexID);
    gen_gl_VertexIndex_1 = int(gen_gl_VertexIndex);
    main_1();
    float _e6 = unnamed.gen_gl_Position.y;
    unnamed.gen_gl_Position.y = -(_e6);
    vec4 _e8 = unnamed.gen_gl_Position;
    gl_Position = _e8;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

