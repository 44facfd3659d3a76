struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
}

struct MirrorUniforms {
    center: vec4<f32>,
    axis_u: vec4<f32>,
    axis_v: vec4<f32>,
    highlight: vec4<f32>,
    surface: vec4<f32>,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

@group(1) @binding(2) 
var mirror_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var mirror_reflection_smp: sampler;
var<private> v_clip_1: vec4<f32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
@group(1) @binding(1) 
var<uniform> mirror: MirrorUniforms;
var<private> v_uv_1: vec2<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(4) 
var mirror_streak_tex: texture_2d<f32>;
@group(1) @binding(5) 
var mirror_streak_smp: sampler;
var<private> out_color: vec4<f32>;

fn mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(eye: ptr<function, vec3<f32>>, center: ptr<function, vec4<f32>>, axis_u: ptr<function, vec4<f32>>, axis_v: ptr<function, vec4<f32>>, weight: ptr<function, f32>) -> vec2<f32> {
    var d: vec3<f32>;
    var su: f32;
    var local: f32;
    var sv: f32;
    var local_1: f32;

    let _e37 = (*eye);
    let _e38 = (*center);
    d = (_e37 - _e38.xyz);
    let _e42 = (*axis_u)[3u];
    if (_e42 > 0.00000000000000000001f) {
        let _e44 = d;
        let _e45 = (*axis_u);
        let _e49 = (*axis_u)[3u];
        local = (dot(_e44, _e45.xyz) / _e49);
    } else {
        local = 0f;
    }
    let _e51 = local;
    su = _e51;
    let _e53 = (*axis_v)[3u];
    if (_e53 > 0.00000000000000000001f) {
        let _e55 = d;
        let _e56 = (*axis_v);
        let _e60 = (*axis_v)[3u];
        local_1 = (dot(_e55, _e56.xyz) / _e60);
    } else {
        local_1 = 0f;
    }
    let _e62 = local_1;
    sv = _e62;
    let _e63 = su;
    let _e64 = sv;
    let _e66 = (*weight);
    return clamp((vec2<f32>(_e63, _e64) * _e66), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f));
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_2: f32;

    let _e31 = (*clip)[3u];
    if (_e31 >= 0f) {
        let _e34 = (*clip)[3u];
        local_2 = max(_e34, 0.000001f);
    } else {
        let _e37 = (*clip)[3u];
        local_2 = min(_e37, -0.000001f);
    }
    let _e39 = local_2;
    w = _e39;
    let _e40 = (*clip);
    let _e42 = w;
    return ((clamp((_e40.xy / vec2(_e42)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param: vec4<f32>;

    let _e29 = (*clip_1);
    param = _e29;
    let _e30 = projective_uv_safe_u0028_vf4_u003b((&param));
    return _e30;
}

fn main_1() {
    var reflected: vec3<f32>;
    var param_1: vec4<f32>;
    var color: vec3<f32>;
    var st: vec2<f32>;
    var param_2: vec3<f32>;
    var param_3: vec4<f32>;
    var param_4: vec4<f32>;
    var param_5: vec4<f32>;
    var param_6: f32;
    var streak: f32;

    let _e37 = v_clip_1;
    param_1 = _e37;
    let _e38 = projective_uv_u0028_vf4_u003b((&param_1));
    let _e39 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e38);
    reflected = _e39.xyz;
    let _e42 = object.color;
    let _e44 = reflected;
    let _e47 = mirror.surface[0u];
    color = mix(_e42.xyz, _e44, vec3(_e47));
    let _e50 = v_uv_1;
    let _e52 = frame.camera_pos;
    param_2 = _e52.xyz;
    let _e55 = mirror.center;
    param_3 = _e55;
    let _e57 = mirror.axis_u;
    param_4 = _e57;
    let _e59 = mirror.axis_v;
    param_5 = _e59;
    let _e62 = mirror.highlight[3u];
    param_6 = _e62;
    let _e63 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b((&param_2), (&param_3), (&param_4), (&param_5), (&param_6));
    st = (_e50 + _e63);
    let _e65 = st;
    let _e66 = textureSample(mirror_streak_tex, mirror_streak_smp, _e65);
    streak = _e66.x;
    let _e68 = color;
    let _e70 = mirror.highlight;
    let _e72 = streak;
    color = mix(_e68, _e70.xyz, vec3(_e72));
    let _e75 = color;
    out_color = vec4<f32>(_e75.x, _e75.y, _e75.z, 1f);
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>, @location(1) v_uv: vec2<f32>) -> @location(0) vec4<f32> {
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    let _e5 = out_color;
    return _e5;
}
