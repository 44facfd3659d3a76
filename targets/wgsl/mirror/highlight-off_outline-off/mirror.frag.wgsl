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
var<private> out_color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(4) 
var mirror_streak_tex: texture_2d<f32>;
@group(1) @binding(5) 
var mirror_streak_smp: sampler;
var<private> v_uv_1: vec2<f32>;

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local: f32;

    let _e27 = (*clip)[3u];
    if (_e27 >= 0f) {
        let _e30 = (*clip)[3u];
        local = max(_e30, 0.000001f);
    } else {
        let _e33 = (*clip)[3u];
        local = min(_e33, -0.000001f);
    }
    let _e35 = local;
    w = _e35;
    let _e36 = (*clip);
    let _e38 = w;
    return ((clamp((_e36.xy / vec2(_e38)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param: vec4<f32>;

    let _e25 = (*clip_1);
    param = _e25;
    let _e26 = projective_uv_safe_u0028_vf4_u003b((&param));
    return _e26;
}

fn main_1() {
    var reflected: vec3<f32>;
    var param_1: vec4<f32>;
    var color: vec3<f32>;

    let _e26 = v_clip_1;
    param_1 = _e26;
    let _e27 = projective_uv_u0028_vf4_u003b((&param_1));
    let _e28 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e27);
    reflected = _e28.xyz;
    let _e31 = object.color;
    let _e33 = reflected;
    let _e36 = mirror.surface[0u];
    color = mix(_e31.xyz, _e33, vec3(_e36));
    let _e39 = color;
    out_color = vec4<f32>(_e39.x, _e39.y, _e39.z, 1f);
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
