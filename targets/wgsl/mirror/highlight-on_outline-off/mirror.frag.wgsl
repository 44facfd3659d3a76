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

    let _e25 = (*eye);
    let _e26 = (*center);
    d = (_e25 - _e26.xyz);
    let _e29 = d;
    let _e30 = (*axis_u);
    let _e34 = (*axis_u)[3u];
    let _e36 = d;
    let _e37 = (*axis_v);
    let _e41 = (*axis_v)[3u];
    let _e44 = (*weight);
    return (vec2<f32>((dot(_e29, _e30.xyz) / _e34), (dot(_e36, _e37.xyz) / _e41)) * _e44);
}

fn projective_uv_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e20 = (*clip);
    let _e23 = (*clip)[3u];
    return (((_e20.xy / vec2(_e23)) * 0.5f) + vec2(0.5f));
}

fn main_1() {
    var reflected: vec3<f32>;
    var param: vec4<f32>;
    var color: vec3<f32>;
    var st: vec2<f32>;
    var param_1: vec3<f32>;
    var param_2: vec4<f32>;
    var param_3: vec4<f32>;
    var param_4: vec4<f32>;
    var param_5: f32;
    var streak: f32;

    let _e29 = v_clip_1;
    param = _e29;
    let _e30 = projective_uv_u0028_vf4_u003b((&param));
    let _e31 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e30);
    reflected = _e31.xyz;
    let _e34 = object.color;
    let _e36 = reflected;
    let _e39 = mirror.surface[0u];
    color = mix(_e34.xyz, _e36, vec3(_e39));
    let _e42 = v_uv_1;
    let _e44 = frame.camera_pos;
    param_1 = _e44.xyz;
    let _e47 = mirror.center;
    param_2 = _e47;
    let _e49 = mirror.axis_u;
    param_3 = _e49;
    let _e51 = mirror.axis_v;
    param_4 = _e51;
    let _e54 = mirror.highlight[3u];
    param_5 = _e54;
    let _e55 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b((&param_1), (&param_2), (&param_3), (&param_4), (&param_5));
    st = (_e42 + _e55);
    let _e57 = st;
    let _e58 = textureSample(mirror_streak_tex, mirror_streak_smp, _e57);
    streak = _e58.x;
    let _e60 = color;
    let _e62 = mirror.highlight;
    let _e64 = streak;
    color = mix(_e60, _e62.xyz, vec3(_e64));
    let _e67 = color;
    out_color = vec4<f32>(_e67.x, _e67.y, _e67.z, 1f);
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
