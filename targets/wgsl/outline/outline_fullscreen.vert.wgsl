struct gl_PerVertex {
    @builtin(position) gl_Position: vec4<f32>,
    gl_PointSize: f32,
    gl_ClipDistance: array<f32, 1>,
    gl_CullDistance: array<f32, 1>,
}

var<private> unnamed: gl_PerVertex = gl_PerVertex(vec4<f32>(0f, 0f, 0f, 1f), 1f, array<f32, 1>(), array<f32, 1>());
var<private> gl_VertexIndex_1: i32;

fn fullscreen_triangle_position_u0028_i1_u003b(vertex_index: ptr<function, i32>) -> vec4<f32> {
    var p: vec2<f32>;

    let _e11 = (*vertex_index);
    let _e16 = (*vertex_index);
    p = vec2<f32>(f32(((_e11 << bitcast<u32>(1i)) & 2i)), f32((_e16 & 2i)));
    let _e20 = p;
    let _e23 = ((_e20 * 2f) - vec2(1f));
    return vec4<f32>(_e23.x, _e23.y, 0f, 1f);
}

fn main_1() {
    var param: i32;

    let _e10 = gl_VertexIndex_1;
    param = _e10;
    let _e11 = fullscreen_triangle_position_u0028_i1_u003b((&param));
    unnamed.gl_Position = _e11;
    return;
}

@vertex 
fn main(@builtin(vertex_index) gl_VertexIndex: u32) -> @builtin(position) vec4<f32> {
    gl_VertexIndex_1 = i32(gl_VertexIndex);
    main_1();
    let _e6 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e6);
    let _e8 = unnamed.gl_Position;
    return _e8;
}
