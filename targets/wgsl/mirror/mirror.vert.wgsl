struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
}

struct gl_PerVertex {
    @builtin(position) gl_Position: vec4<f32>,
    gl_PointSize: f32,
    gl_ClipDistance: array<f32, 1>,
    gl_CullDistance: array<f32, 1>,
}

struct VertexOutput {
    @location(0) member: vec4<f32>,
    @location(1) member_1: vec2<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
var<private> in_position_1: vec3<f32>;
var<private> v_clip: vec4<f32>;
var<private> v_uv: vec2<f32>;
var<private> in_uv_1: vec2<f32>;
var<private> unnamed: gl_PerVertex = gl_PerVertex(vec4<f32>(0f, 0f, 0f, 1f), 1f, array<f32, 1>(), array<f32, 1>());

fn main_1() {
    var clip: vec4<f32>;

    let _e12 = frame.view_proj;
    let _e14 = object.model;
    let _e15 = in_position_1;
    clip = (_e12 * (_e14 * vec4<f32>(_e15.x, _e15.y, _e15.z, 1f)));
    let _e22 = clip;
    v_clip = _e22;
    let _e23 = in_uv_1;
    v_uv = _e23;
    let _e24 = clip;
    unnamed.gl_Position = _e24;
    return;
}

@vertex 
fn main(@location(0) in_position: vec3<f32>, @location(2) in_uv: vec2<f32>) -> VertexOutput {
    in_position_1 = in_position;
    in_uv_1 = in_uv;
    main_1();
    let _e9 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e9);
    let _e11 = v_clip;
    let _e12 = v_uv;
    let _e13 = unnamed.gl_Position;
    return VertexOutput(_e11, _e12, _e13);
}
