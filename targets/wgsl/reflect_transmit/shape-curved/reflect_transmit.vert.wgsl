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

struct ReflectTransmitUniforms {
    reflect_view_proj: mat4x4<f32>,
    plane: vec4<f32>,
    weights: vec4<f32>,
    blend: vec4<f32>,
    highlight: vec4<f32>,
}

struct gl_PerVertex {
    @builtin(position) gl_Position: vec4<f32>,
    gl_PointSize: f32,
    gl_ClipDistance: array<f32, 1>,
    gl_CullDistance: array<f32, 1>,
}

struct VertexOutput {
    @location(0) member: vec4<f32>,
    @location(1) member_1: vec4<f32>,
    @location(2) member_2: vec3<f32>,
    @location(3) member_3: vec3<f32>,
    @builtin(position) gl_Position: vec4<f32>,
}

@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
var<private> in_position_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> v_clip: vec4<f32>;
var<private> v_reflect_clip: vec4<f32>;
@group(1) @binding(1) 
var<uniform> rt: ReflectTransmitUniforms;
var<private> v_world: vec3<f32>;
var<private> v_normal: vec3<f32>;
var<private> in_normal_1: vec3<f32>;
var<private> unnamed: gl_PerVertex = gl_PerVertex(vec4<f32>(0f, 0f, 0f, 1f), 1f, array<f32, 1>(), array<f32, 1>());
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

fn plane_project_u0028_vf3_u003b_vf4_u003b(p: ptr<function, vec3<f32>>, plane: ptr<function, vec4<f32>>) -> vec3<f32> {
    var s: f32;

    let _e26 = (*plane);
    let _e28 = (*p);
    let _e31 = (*plane)[3u];
    s = clamp((dot(_e26.xyz, _e28) + _e31), -1000000000000000000000000000000f, 1000000000000000000000000000000f);
    let _e34 = (*p);
    let _e35 = (*plane);
    let _e37 = s;
    return (_e34 - (_e35.xyz * _e37));
}

fn main_1() {
    var world: vec4<f32>;
    var clip: vec4<f32>;
    var param: vec3<f32>;
    var param_1: vec4<f32>;

    let _e28 = object.model;
    let _e29 = in_position_1;
    world = (_e28 * vec4<f32>(_e29.x, _e29.y, _e29.z, 1f));
    let _e36 = frame.view_proj;
    let _e37 = world;
    clip = (_e36 * _e37);
    let _e39 = clip;
    v_clip = _e39;
    let _e41 = rt.reflect_view_proj;
    let _e42 = world;
    param = _e42.xyz;
    let _e45 = rt.plane;
    param_1 = _e45;
    let _e46 = plane_project_u0028_vf3_u003b_vf4_u003b((&param), (&param_1));
    v_reflect_clip = (_e41 * vec4<f32>(_e46.x, _e46.y, _e46.z, 1f));
    let _e52 = world;
    v_world = _e52.xyz;
    let _e55 = object.normal_matrix;
    let _e56 = in_normal_1;
    v_normal = (_e55 * vec4<f32>(_e56.x, _e56.y, _e56.z, 0f)).xyz;
    let _e63 = clip;
    unnamed.gl_Position = _e63;
    return;
}

@vertex 
fn main(@location(0) in_position: vec3<f32>, @location(1) in_normal: vec3<f32>) -> VertexOutput {
    in_position_1 = in_position;
    in_normal_1 = in_normal;
    main_1();
    let _e11 = unnamed.gl_Position.y;
    unnamed.gl_Position.y = -(_e11);
    let _e13 = v_clip;
    let _e14 = v_reflect_clip;
    let _e15 = v_world;
    let _e16 = v_normal;
    let _e17 = unnamed.gl_Position;
    return VertexOutput(_e13, _e14, _e15, _e16, _e17);
}
