struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
}

struct CurvedMirrorUniforms {
    reflect_view_proj: mat4x4<f32>,
    plane: vec4<f32>,
    highlight: vec4<f32>,
    surface: vec4<f32>,
}

struct gl_PerVertex {
    @builtin(position) gl_Position: vec4<f32>,
    gl_PointSize: f32,
    gl_ClipDistance: array<f32, 1>,
    gl_CullDistance: array<f32, 1>,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

struct VertexOutput {
    @location(0) member: vec4<f32>,
    @location(1) member_1: vec3<f32>,
    @location(2) member_2: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
var<private> in_position_1: vec3<f32>;
@group(1) @binding(1) 
var<uniform> curved: CurvedMirrorUniforms;
var<private> v_reflect_clip: vec4<f32>;
var<private> v_world: vec3<f32>;
var<private> v_normal: vec3<f32>;
var<private> in_normal_1: vec3<f32>;
var<private> unnamed: gl_PerVertex = gl_PerVertex(vec4<f32>(0f, 0f, 0f, 1f), 1f, array<f32, 1>(), array<f32, 1>());
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(2) 
var curved_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var curved_reflection_smp: sampler;
@group(1) @binding(4) 
var curved_highlight_tex: texture_2d<f32>;
@group(1) @binding(5) 
var curved_highlight_smp: sampler;

fn plane_project_u0028_vf3_u003b_vf4_u003b(p: ptr<function, vec3<f32>>, plane: ptr<function, vec4<f32>>) -> vec3<f32> {
    var s: f32;

    let _e24 = (*plane);
    let _e26 = (*p);
    let _e29 = (*plane)[3u];
    s = clamp((dot(_e24.xyz, _e26) + _e29), -1000000000000000000000000000000f, 1000000000000000000000000000000f);
    let _e32 = (*p);
    let _e33 = (*plane);
    let _e35 = s;
    return (_e32 - (_e33.xyz * _e35));
}

fn main_1() {
    var world: vec4<f32>;
    var on_plane: vec3<f32>;
    var param: vec3<f32>;
    var param_1: vec4<f32>;

    let _e26 = object.model;
    let _e27 = in_position_1;
    world = (_e26 * vec4<f32>(_e27.x, _e27.y, _e27.z, 1f));
    let _e33 = world;
    param = _e33.xyz;
    let _e36 = curved.plane;
    param_1 = _e36;
    let _e37 = plane_project_u0028_vf3_u003b_vf4_u003b((&param), (&param_1));
    on_plane = _e37;
    let _e39 = curved.reflect_view_proj;
    let _e40 = on_plane;
    v_reflect_clip = (_e39 * vec4<f32>(_e40.x, _e40.y, _e40.z, 1f));
    let _e46 = world;
    v_world = _e46.xyz;
    let _e49 = object.normal_matrix;
    let _e50 = in_normal_1;
    v_normal = (_e49 * vec4<f32>(_e50.x, _e50.y, _e50.z, 0f)).xyz;
    let _e58 = frame.view_proj;
    let _e59 = world;
    unnamed.gl_Position = (_e58 * _e59);
    return;
}

@vertex 
fn main(@location(0) in_position: vec3<f32>, @location(1) in_normal: vec3<f32>) -> VertexOutput {
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    let _e10 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e10);
    let _e12 = v_reflect_clip;
    let _e13 = v_world;
    let _e14 = v_normal;
    let _e15 = unnamed.gl_Position;
    return VertexOutput(_e12, _e13, _e14, _e15);
}
