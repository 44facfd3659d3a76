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
    let _e31 = (*object_id);
    let _e32 = (*width_px);
    return vec2<u32>(_e31, _e32);
}

fn mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(eye: ptr<function, vec3<f32>>, center: ptr<function, vec4<f32>>, axis_u: ptr<function, vec4<f32>>, axis_v: ptr<function, vec4<f32>>, weight: ptr<function, f32>) -> vec2<f32> {
    var d: vec3<f32>;
    var su: f32;
    var local: f32;
    var sv: f32;
    var local_1: f32;

    let _e39 = (*eye);
    let _e40 = (*center);
    d = (_e39 - _e40.xyz);
    let _e44 = (*axis_u)[3u];
    if (_e44 > 0.00000000000000000001f) {
        let _e46 = d;
        let _e47 = (*axis_u);
        let _e51 = (*axis_u)[3u];
        local = (dot(_e46, _e47.xyz) / _e51);
    } else {
        local = 0f;
    }
    let _e53 = local;
    su = _e53;
    let _e55 = (*axis_v)[3u];
    if (_e55 > 0.00000000000000000001f) {
        let _e57 = d;
        let _e58 = (*axis_v);
        let _e62 = (*axis_v)[3u];
        local_1 = (dot(_e57, _e58.xyz) / _e62);
    } else {
        local_1 = 0f;
    }
    let _e64 = local_1;
    sv = _e64;
    let _e65 = su;
    let _e66 = sv;
    let _e68 = (*weight);
    return clamp((vec2<f32>(_e65, _e66) * _e68), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f));
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_2: f32;

    let _e33 = (*clip)[3u];
    if (_e33 >= 0f) {
        let _e36 = (*clip)[3u];
        local_2 = max(_e36, 0.000001f);
    } else {
        let _e39 = (*clip)[3u];
        local_2 = min(_e39, -0.000001f);
    }
    let _e41 = local_2;
    w = _e41;
    let _e42 = (*clip);
    let _e44 = w;
    return ((clamp((_e42.xy / vec2(_e44)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param: vec4<f32>;

    let _e31 = (*clip_1);
    param = _e31;
    let _e32 = projective_uv_safe_u0028_vf4_u003b((&param));
    return _e32;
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
    var param_7: u32;
    var param_8: u32;

    let _e41 = v_clip_1;
    param_1 = _e41;
    let _e42 = projective_uv_u0028_vf4_u003b((&param_1));
    let _e43 = textureSample(mirror_reflection_tex, mirror_reflection_smp, _e42);
    reflected = _e43.xyz;
    let _e46 = object.color;
    let _e48 = reflected;
    let _e51 = mirror.surface[0u];
    color = mix(_e46.xyz, _e48, vec3(_e51));
    let _e54 = v_uv_1;
    let _e56 = frame.camera_pos;
    param_2 = _e56.xyz;
    let _e59 = mirror.center;
    param_3 = _e59;
    let _e61 = mirror.axis_u;
    param_4 = _e61;
    let _e63 = mirror.axis_v;
    param_5 = _e63;
    let _e66 = mirror.highlight[3u];
    param_6 = _e66;
    let _e67 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b((&param_2), (&param_3), (&param_4), (&param_5), (&param_6));
    st = (_e54 + _e67);
    let _e69 = st;
    let _e70 = textureSample(mirror_streak_tex, mirror_streak_smp, _e69);
    streak = _e70.x;
    let _e72 = color;
    let _e74 = mirror.highlight;
    let _e76 = streak;
    color = mix(_e72, _e74.xyz, vec3(_e76));
    let _e79 = color;
    out_color = vec4<f32>(_e79.x, _e79.y, _e79.z, 1f);
    let _e86 = object.outline[0u];
    param_7 = _e86;
    let _e89 = object.outline[1u];
    param_8 = _e89;
    let _e90 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_7), (&param_8));
    out_id_width = _e90;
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
