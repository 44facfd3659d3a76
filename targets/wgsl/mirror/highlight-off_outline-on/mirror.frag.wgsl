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
    let _e21 = (*object_id);
    let _e22 = (*width_px);
    return vec2<u32>(_e21, _e22);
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
    var param_1: u32;
    var param_2: u32;

    let _e24 = v_clip_1;
    param = _e24;
    let _e25 = projective_uv_u0028_vf4_u003b((&param));
    let _e26 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e25);
    reflected = _e26.xyz;
    let _e29 = object.color;
    let _e31 = reflected;
    let _e34 = mirror.surface[0u];
    color = mix(_e29.xyz, _e31, vec3(_e34));
    let _e37 = color;
    out_color = vec4<f32>(_e37.x, _e37.y, _e37.z, 1f);
    let _e44 = object.outline[0u];
    param_1 = _e44;
    let _e47 = object.outline[1u];
    param_2 = _e47;
    let _e48 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_1), (&param_2));
    out_id_width = _e48;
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
