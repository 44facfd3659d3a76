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

struct ReflectTransmitUniforms {
    reflect_view_proj: mat4x4<f32>,
    plane: vec4<f32>,
    weights: vec4<f32>,
    blend: vec4<f32>,
    highlight: vec4<f32>,
}

struct VertexOutput {
    @location(0) member: vec4<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
var<private> in_position_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> v_clip: vec4<f32>;
var<private> unnamed: gl_PerVertex = gl_PerVertex(vec4<f32>(0f, 0f, 0f, 1f), 1f, array<f32, 1>(), array<f32, 1>());
@group(1) @binding(1) 
var<uniform> rt: ReflectTransmitUniforms;
@group(1) @binding(2) 
var rt_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var rt_screen_smp: sampler;
@group(1) @binding(4) 
var rt_transmission_tex: texture_2d<f32>;
@group(1) @binding(6) 
var rt_highlight_tex: texture_2d<f32>;
@group(1) @binding(7) 
var rt_highlight_smp: sampler;

fn main_1() {
    var world: vec4<f32>;
    var clip: vec4<f32>;

    let _e17 = object.model;
    let _e18 = in_position_1;
    world = (_e17 * vec4<f32>(_e18.x, _e18.y, _e18.z, 1f));
    let _e25 = frame.view_proj;
    let _e26 = world;
    clip = (_e25 * _e26);
    let _e28 = clip;
    v_clip = _e28;
    let _e29 = clip;
    unnamed.gl_Position = _e29;
    return;
}

@vertex 
fn main(@location(0) in_position: vec3<f32>) -> VertexOutput {
    in_position_1 = in_position;
    main_1();
    let _e6 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e6);
    let _e8 = v_clip;
    let _e9 = unnamed.gl_Position;
    return VertexOutput(_e8, _e9);
}
