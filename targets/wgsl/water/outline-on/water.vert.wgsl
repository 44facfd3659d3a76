struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

struct gl_PerVertex {
    @builtin(position) gl_Position: vec4<f32>,
    gl_PointSize: f32,
    gl_ClipDistance: array<f32, 1>,
    gl_CullDistance: array<f32, 1>,
}

struct VertexOutput {
    @location(0) member: vec4<f32>,
    @location(1) member_1: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
var<private> in_position_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> v_clip: vec4<f32>;
var<private> v_world: vec3<f32>;
var<private> unnamed: gl_PerVertex = gl_PerVertex(vec4<f32>(0f, 0f, 0f, 1f), 1f, array<f32, 1>(), array<f32, 1>());

fn main_1() {
    var world: vec4<f32>;
    var clip: vec4<f32>;

    let _e12 = object.model;
    let _e13 = in_position_1;
    world = (_e12 * vec4<f32>(_e13.x, _e13.y, _e13.z, 1f));
    let _e20 = frame.view_proj;
    let _e21 = world;
    clip = (_e20 * _e21);
    let _e23 = clip;
    v_clip = _e23;
    let _e24 = world;
    v_world = _e24.xyz;
    let _e26 = clip;
    unnamed.gl_Position = _e26;
    return;
}

@vertex 
fn main(@location(0) in_position: vec3<f32>) -> VertexOutput {
    in_position_1 = in_position;
    main_1();
    let _e7 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e7);
    let _e9 = v_clip;
    let _e10 = v_world;
    let _e11 = unnamed.gl_Position;
    return VertexOutput(_e9, _e10, _e11);
}
