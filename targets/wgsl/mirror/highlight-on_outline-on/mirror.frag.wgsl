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
var<private> v_uv_1: vec2<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(4) 
var mirror_streak_tex: texture_2d<f32>;
@group(1) @binding(5) 
var mirror_streak_smp: sampler;
var<private> out_color: vec4<f32>;
var<private> out_id_width: vec2<u32>;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e23 = (*object_id);
    let _e24 = (*width_px);
    return vec2<u32>(_e23, _e24);
}

fn mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(eye: ptr<function, vec3<f32>>, center: ptr<function, vec4<f32>>, axis_u: ptr<function, vec4<f32>>, axis_v: ptr<function, vec4<f32>>, weight: ptr<function, f32>) -> vec2<f32> {
    var d: vec3<f32>;

    let _e27 = (*eye);
    let _e28 = (*center);
    d = (_e27 - _e28.xyz);
    let _e31 = d;
    let _e32 = (*axis_u);
    let _e36 = (*axis_u)[3u];
    let _e38 = d;
    let _e39 = (*axis_v);
    let _e43 = (*axis_v)[3u];
    let _e46 = (*weight);
    return (vec2<f32>((dot(_e31, _e32.xyz) / _e36), (dot(_e38, _e39.xyz) / _e43)) * _e46);
}

fn projective_uv_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e22 = (*clip);
    let _e25 = (*clip)[3u];
    return (((_e22.xy / vec2(_e25)) * 0.5f) + vec2(0.5f));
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
    var param_6: u32;
    var param_7: u32;

    let _e33 = v_clip_1;
    param = _e33;
    let _e34 = projective_uv_u0028_vf4_u003b((&param));
    let _e35 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e34);
    reflected = _e35.xyz;
    let _e38 = object.color;
    let _e40 = reflected;
    let _e43 = mirror.surface[0u];
    color = mix(_e38.xyz, _e40, vec3(_e43));
    let _e46 = v_uv_1;
    let _e48 = frame.camera_pos;
    param_1 = _e48.xyz;
    let _e51 = mirror.center;
    param_2 = _e51;
    let _e53 = mirror.axis_u;
    param_3 = _e53;
    let _e55 = mirror.axis_v;
    param_4 = _e55;
    let _e58 = mirror.highlight[3u];
    param_5 = _e58;
    let _e59 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b((&param_1), (&param_2), (&param_3), (&param_4), (&param_5));
    st = (_e46 + _e59);
    let _e61 = st;
    let _e62 = textureSample(mirror_streak_tex, mirror_streak_smp, _e61);
    streak = _e62.x;
    let _e64 = color;
    let _e66 = mirror.highlight;
    let _e68 = streak;
    color = mix(_e64, _e66.xyz, vec3(_e68));
    let _e71 = color;
    out_color = vec4<f32>(_e71.x, _e71.y, _e71.z, 1f);
    let _e78 = object.outline[0u];
    param_6 = _e78;
    let _e81 = object.outline[1u];
    param_7 = _e81;
    let _e82 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_6), (&param_7));
    out_id_width = _e82;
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
