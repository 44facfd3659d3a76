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

fn projective_uv_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e17 = (*clip);
    let _e20 = (*clip)[3u];
    return (((_e17.xy / vec2(_e20)) * 0.5f) + vec2(0.5f));
}

fn main_1() {
    var reflected: vec3<f32>;
    var param: vec4<f32>;
    var color: vec3<f32>;

    let _e19 = v_clip_1;
    param = _e19;
    let _e20 = projective_uv_u0028_vf4_u003b((&param));
    let _e21 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e20);
    reflected = _e21.xyz;
    let _e24 = object.color;
    let _e26 = reflected;
    let _e29 = mirror.surface[0u];
    color = mix(_e24.xyz, _e26, vec3(_e29));
    let _e32 = color;
    out_color = vec4<f32>(_e32.x, _e32.y, _e32.z, 1f);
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
