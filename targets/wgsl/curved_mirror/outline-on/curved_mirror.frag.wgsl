struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
}

struct CurvedMirrorUniforms {
    reflect_view_proj: mat4x4<f32>,
    plane: vec4<f32>,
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
var curved_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var curved_reflection_smp: sampler;
var<private> v_reflect_clip_1: vec4<f32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
@group(1) @binding(1) 
var<uniform> curved: CurvedMirrorUniforms;
var<private> v_normal_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> v_world_1: vec3<f32>;
@group(1) @binding(4) 
var curved_highlight_tex: texture_2d<f32>;
@group(1) @binding(5) 
var curved_highlight_smp: sampler;
var<private> out_color: vec4<f32>;
var<private> out_id_width: vec2<u32>;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e30 = (*object_id);
    let _e31 = (*width_px);
    return vec2<u32>(_e30, _e31);
}

fn safe_normalize_u0028_vf3_u003b(v: ptr<function, vec3<f32>>) -> vec3<f32> {
    var len2_: f32;
    var local: vec3<f32>;

    let _e31 = (*v);
    let _e32 = (*v);
    len2_ = dot(_e31, _e32);
    let _e34 = len2_;
    if (_e34 > 0.00000000000000000001f) {
        let _e36 = (*v);
        let _e37 = len2_;
        local = (_e36 * inverseSqrt(_e37));
    } else {
        local = vec3<f32>(0f, 0f, 0f);
    }
    let _e40 = local;
    return _e40;
}

fn curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(normal: ptr<function, vec3<f32>>, to_eye: ptr<function, vec3<f32>>, offset: ptr<function, f32>) -> f32 {
    var n_dot_v: f32;
    var param: vec3<f32>;
    var param_1: vec3<f32>;

    let _e34 = (*normal);
    param = _e34;
    let _e35 = safe_normalize_u0028_vf3_u003b((&param));
    let _e36 = (*to_eye);
    param_1 = _e36;
    let _e37 = safe_normalize_u0028_vf3_u003b((&param_1));
    n_dot_v = dot(_e35, _e37);
    let _e39 = n_dot_v;
    let _e40 = (*offset);
    return clamp((_e39 + _e40), 0f, 1f);
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_1: f32;

    let _e32 = (*clip)[3u];
    if (_e32 >= 0f) {
        let _e35 = (*clip)[3u];
        local_1 = max(_e35, 0.000001f);
    } else {
        let _e38 = (*clip)[3u];
        local_1 = min(_e38, -0.000001f);
    }
    let _e40 = local_1;
    w = _e40;
    let _e41 = (*clip);
    let _e43 = w;
    return ((clamp((_e41.xy / vec2(_e43)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn main_1() {
    var reflected: vec3<f32>;
    var param_2: vec4<f32>;
    var color: vec3<f32>;
    var t: f32;
    var param_3: vec3<f32>;
    var param_4: vec3<f32>;
    var param_5: f32;
    var highlight: f32;
    var param_6: u32;
    var param_7: u32;

    let _e38 = v_reflect_clip_1;
    param_2 = _e38;
    let _e39 = projective_uv_safe_u0028_vf4_u003b((&param_2));
    let _e40 = textureSample(curved_reflection_tex, curved_reflection_smp, _e39);
    reflected = _e40.xyz;
    let _e43 = object.color;
    let _e45 = reflected;
    let _e48 = curved.surface[0u];
    color = mix(_e43.xyz, _e45, vec3(_e48));
    let _e52 = frame.camera_pos;
    let _e54 = v_world_1;
    let _e56 = v_normal_1;
    param_3 = _e56;
    param_4 = (_e52.xyz - _e54);
    let _e59 = curved.highlight[3u];
    param_5 = _e59;
    let _e60 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b((&param_3), (&param_4), (&param_5));
    t = _e60;
    let _e61 = t;
    let _e63 = textureSample(curved_highlight_tex, curved_highlight_smp, vec2<f32>(_e61, 0.5f));
    highlight = _e63.x;
    let _e65 = color;
    let _e67 = curved.highlight;
    let _e69 = highlight;
    color = mix(_e65, _e67.xyz, vec3(_e69));
    let _e72 = color;
    out_color = vec4<f32>(_e72.x, _e72.y, _e72.z, 1f);
    let _e79 = object.outline[0u];
    param_6 = _e79;
    let _e82 = object.outline[1u];
    param_7 = _e82;
    let _e83 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_6), (&param_7));
    out_id_width = _e83;
    return;
}

@fragment 
fn main(@location(0) v_reflect_clip: vec4<f32>, @location(2) v_normal: vec3<f32>, @location(1) v_world: vec3<f32>) -> FragmentOutput {
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    let _e8 = out_color;
    let _e9 = out_id_width;
    return FragmentOutput(_e8, _e9);
}
