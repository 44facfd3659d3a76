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

struct FragmentOutput {
    @location(0) member: vec4<f32>,
    @location(1) member_1: vec2<u32>,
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
var<private> out_id_width: vec2<u32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(4) 
var mirror_streak_tex: texture_2d<f32>;
@group(1) @binding(5) 
var mirror_streak_smp: sampler;
var<private> v_uv_1: vec2<f32>;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e28 = (*object_id);
    let _e29 = (*width_px);
    return vec2<u32>(_e28, _e29);
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local: f32;

    let _e30 = (*clip)[3u];
    if (_e30 >= 0f) {
        let _e33 = (*clip)[3u];
        local = max(_e33, 0.000001f);
    } else {
        let _e36 = (*clip)[3u];
        local = min(_e36, -0.000001f);
    }
    let _e38 = local;
    w = _e38;
    let _e39 = (*clip);
    let _e41 = w;
    return ((clamp((_e39.xy / vec2(_e41)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param: vec4<f32>;

    let _e28 = (*clip_1);
    param = _e28;
    let _e29 = projective_uv_safe_u0028_vf4_u003b((&param));
    return _e29;
}

fn main_1() {
    var reflected: vec3<f32>;
    var param_1: vec4<f32>;
    var color: vec3<f32>;
    var param_2: u32;
    var param_3: u32;

    let _e31 = v_clip_1;
    param_1 = _e31;
    let _e32 = projective_uv_u0028_vf4_u003b((&param_1));
    let _e33 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e32);
    reflected = _e33.xyz;
    let _e36 = object.color;
    let _e38 = reflected;
    let _e41 = mirror.surface[0u];
    color = mix(_e36.xyz, _e38, vec3(_e41));
    let _e44 = color;
    out_color = vec4<f32>(_e44.x, _e44.y, _e44.z, 1f);
    let _e51 = object.outline[0u];
    param_2 = _e51;
    let _e54 = object.outline[1u];
    param_3 = _e54;
    let _e55 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_2), (&param_3));
    out_id_width = _e55;
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>, @location(1) v_uv: vec2<f32>) -> FragmentOutput {
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    let _e6 = out_color;
    let _e7 = out_id_width;
    return FragmentOutput(_e6, _e7);
}
