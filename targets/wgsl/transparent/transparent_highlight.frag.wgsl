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
    var su: f32;
    var local: f32;
    var sv: f32;
    var local_1: f32;

    let _e29 = (*eye);
    let _e30 = (*center);
    d = (_e29 - _e30.xyz);
    let _e34 = (*axis_u)[3u];
    if (_e34 > 0.00000000000000000001f) {
        let _e36 = d;
        let _e37 = (*axis_u);
        let _e41 = (*axis_u)[3u];
        local = (dot(_e36, _e37.xyz) / _e41);
    } else {
        local = 0f;
    }
    let _e43 = local;
    su = _e43;
    let _e45 = (*axis_v)[3u];
    if (_e45 > 0.00000000000000000001f) {
        let _e47 = d;
        let _e48 = (*axis_v);
        let _e52 = (*axis_v)[3u];
        local_1 = (dot(_e47, _e48.xyz) / _e52);
    } else {
        local_1 = 0f;
    }
    let _e54 = local_1;
    sv = _e54;
    let _e55 = su;
    let _e56 = sv;
    let _e58 = (*weight);
    return clamp((vec2<f32>(_e55, _e56) * _e58), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f));
}

fn main_1() {
    var st: vec2<f32>;
    var param: vec3<f32>;
    var param_1: vec4<f32>;
    var param_2: vec4<f32>;
    var param_3: vec4<f32>;
    var param_4: f32;
    var streak: f32;

    let _e26 = v_uv_1;
    let _e28 = frame.camera_pos;
    param = _e28.xyz;
    let _e31 = transparent.center;
    param_1 = _e31;
    let _e33 = transparent.axis_u;
    param_2 = _e33;
    let _e35 = transparent.axis_v;
    param_3 = _e35;
    let _e38 = transparent.highlight[3u];
    param_4 = _e38;
    let _e39 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b((&param), (&param_1), (&param_2), (&param_3), (&param_4));
    st = (_e26 + _e39);
    let _e41 = st;
    let _e42 = textureSample(transparent_streak_tex, transparent_streak_smp, _e41);
    streak = _e42.x;
    let _e45 = transparent.highlight;
    let _e47 = streak;
    let _e48 = (_e45.xyz * _e47);
    out_color = vec4<f32>(_e48.x, _e48.y, _e48.z, 0f);
    return;
}

@fragment 
fn main(@location(0) v_uv: vec2<f32>) -> @location(0) vec4<f32> {
    v_uv_1 = v_uv;
    main_1();
    let _e3 = out_color;
    return _e3;
}
