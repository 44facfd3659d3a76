struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

struct TransparentUniforms {
    inv_view_proj: mat4x4<f32>,
    center: vec4<f32>,
    axis_u: vec4<f32>,
    axis_v: vec4<f32>,
    highlight: vec4<f32>,
    flatten: vec4<f32>,
    fade: vec4<f32>,
}

var<private> v_uv_1: vec2<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(1) 
var<uniform> transparent: TransparentUniforms;
@group(1) @binding(4) 
var transparent_streak_tex: texture_2d<f32>;
@group(1) @binding(5) 
var transparent_streak_smp: sampler;
var<private> out_color: vec4<f32>;
@group(1) @binding(2) 
var transparent_depth_tex: texture_2d<f32>;

fn mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(eye: ptr<function, vec3<f32>>, center: ptr<function, vec4<f32>>, axis_u: ptr<function, vec4<f32>>, axis_v: ptr<function, vec4<f32>>, weight: ptr<function, f32>) -> vec2<f32> {
    var d: vec3<f32>;

    let _e20 = (*eye);
    let _e21 = (*center);
    d = (_e20 - _e21.xyz);
    let _e24 = d;
    let _e25 = (*axis_u);
    let _e29 = (*axis_u)[3u];
    let _e31 = d;
    let _e32 = (*axis_v);
    let _e36 = (*axis_v)[3u];
    let _e39 = (*weight);
    return (vec2<f32>((dot(_e24, _e25.xyz) / _e29), (dot(_e31, _e32.xyz) / _e36)) * _e39);
}

fn main_1() {
    var st: vec2<f32>;
    var param: vec3<f32>;
    var param_1: vec4<f32>;
    var param_2: vec4<f32>;
    var param_3: vec4<f32>;
    var param_4: f32;
    var streak: f32;

    let _e21 = v_uv_1;
    let _e23 = frame.camera_pos;
    param = _e23.xyz;
    let _e26 = transparent.center;
    param_1 = _e26;
    let _e28 = transparent.axis_u;
    param_2 = _e28;
    let _e30 = transparent.axis_v;
    param_3 = _e30;
    let _e33 = transparent.highlight[3u];
    param_4 = _e33;
    let _e34 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b((&param), (&param_1), (&param_2), (&param_3), (&param_4));
    st = (_e21 + _e34);
    let _e36 = st;
    let _e37 = textureSample(transparent_streak_tex, transparent_streak_smp, _e36);
    streak = _e37.x;
    let _e40 = transparent.highlight;
    let _e42 = streak;
    let _e43 = (_e40.xyz * _e42);
    out_color = vec4<f32>(_e43.x, _e43.y, _e43.z, 0f);
    return;
}

@fragment 
fn main(@location(0) v_uv: vec2<f32>) -> @location(0) vec4<f32> {
    v_uv_1 = v_uv;
    main_1();
    let _e3 = out_color;
    return _e3;
}
