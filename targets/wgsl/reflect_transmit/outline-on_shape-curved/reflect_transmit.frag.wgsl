struct ReflectTransmitUniforms {
    reflect_view_proj: mat4x4<f32>,
    plane: vec4<f32>,
    weights: vec4<f32>,
    blend: vec4<f32>,
    highlight: vec4<f32>,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
}

struct FragmentOutput {
    @location(0) member: vec4<f32>,
    @location(1) member_1: vec2<u32>,
}

var<private> v_clip_1: vec4<f32>;
var<private> v_reflect_clip_1: vec4<f32>;
@group(1) @binding(2) 
var rt_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var rt_screen_smp: sampler;
@group(1) @binding(4) 
var rt_transmission_tex: texture_2d<f32>;
@group(1) @binding(1) 
var<uniform> rt: ReflectTransmitUniforms;
var<private> v_normal_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> v_world_1: vec3<f32>;
@group(1) @binding(6) 
var rt_highlight_tex: texture_2d<f32>;
@group(1) @binding(7) 
var rt_highlight_smp: sampler;
var<private> out_color: vec4<f32>;
var<private> out_id_width: vec2<u32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e34 = (*object_id);
    let _e35 = (*width_px);
    return vec2<u32>(_e34, _e35);
}

fn safe_normalize_u0028_vf3_u003b(v: ptr<function, vec3<f32>>) -> vec3<f32> {
    var len2_: f32;
    var local: vec3<f32>;

    let _e35 = (*v);
    let _e36 = (*v);
    len2_ = dot(_e35, _e36);
    let _e38 = len2_;
    if (_e38 > 0.00000000000000000001f) {
        let _e40 = (*v);
        let _e41 = len2_;
        local = (_e40 * inverseSqrt(_e41));
    } else {
        local = vec3<f32>(0f, 0f, 0f);
    }
    let _e44 = local;
    return _e44;
}

fn curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(normal: ptr<function, vec3<f32>>, to_eye: ptr<function, vec3<f32>>, offset: ptr<function, f32>) -> f32 {
    var n_dot_v: f32;
    var param: vec3<f32>;
    var param_1: vec3<f32>;

    let _e38 = (*normal);
    param = _e38;
    let _e39 = safe_normalize_u0028_vf3_u003b((&param));
    let _e40 = (*to_eye);
    param_1 = _e40;
    let _e41 = safe_normalize_u0028_vf3_u003b((&param_1));
    n_dot_v = dot(_e39, _e41);
    let _e43 = n_dot_v;
    let _e44 = (*offset);
    return clamp((_e43 + _e44), 0f, 1f);
}

fn reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(c: ptr<function, vec3<f32>>, weights: ptr<function, vec3<f32>>) -> f32 {
    let _e35 = (*weights)[0u];
    let _e37 = (*c)[0u];
    let _e40 = (*weights)[1u];
    let _e42 = (*c)[1u];
    let _e46 = (*weights)[2u];
    let _e48 = (*c)[2u];
    return (((_e35 * _e37) + (_e40 * _e42)) + (_e46 * _e48));
}

fn reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(reflection: ptr<function, vec3<f32>>, transmission: ptr<function, vec3<f32>>, weights_1: ptr<function, vec3<f32>>, reflection_important: ptr<function, f32>, blend: ptr<function, vec4<f32>>) -> vec3<f32> {
    var i_r: f32;
    var param_2: vec3<f32>;
    var param_3: vec3<f32>;
    var i_t: f32;
    var param_4: vec3<f32>;
    var param_5: vec3<f32>;
    var refl: bool;
    var important: vec3<f32>;
    var i_other: f32;
    var k: f32;
    var local_1: f32;

    let _e48 = (*reflection);
    param_2 = _e48;
    let _e49 = (*weights_1);
    param_3 = _e49;
    let _e50 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_2), (&param_3));
    i_r = _e50;
    let _e51 = (*transmission);
    param_4 = _e51;
    let _e52 = (*weights_1);
    param_5 = _e52;
    let _e53 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_4), (&param_5));
    i_t = _e53;
    let _e54 = (*reflection_important);
    refl = (_e54 >= 0.5f);
    let _e56 = refl;
    let _e57 = (*reflection);
    let _e58 = (*transmission);
    important = select(_e58, _e57, vec3(_e56));
    let _e61 = refl;
    let _e62 = i_t;
    let _e63 = i_r;
    i_other = select(_e63, _e62, _e61);
    let _e65 = i_r;
    let _e66 = i_t;
    let _e70 = (*blend)[0u];
    if (abs((_e65 - _e66)) > _e70) {
        let _e72 = important;
        return _e72;
    }
    let _e73 = i_other;
    let _e75 = (*blend)[1u];
    if (_e73 <= _e75) {
        let _e78 = (*blend)[2u];
        local_1 = _e78;
    } else {
        let _e80 = (*blend)[3u];
        local_1 = _e80;
    }
    let _e81 = local_1;
    k = _e81;
    let _e82 = important;
    let _e83 = k;
    let _e84 = i_other;
    return clamp((_e82 * (_e83 * _e84)), vec3(0f), vec3(1f));
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_2: f32;

    let _e36 = (*clip)[3u];
    if (_e36 >= 0f) {
        let _e39 = (*clip)[3u];
        local_2 = max(_e39, 0.000001f);
    } else {
        let _e42 = (*clip)[3u];
        local_2 = min(_e42, -0.000001f);
    }
    let _e44 = local_2;
    w = _e44;
    let _e45 = (*clip);
    let _e47 = w;
    return ((clamp((_e45.xy / vec2(_e47)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param_6: vec4<f32>;

    let _e34 = (*clip_1);
    param_6 = _e34;
    let _e35 = projective_uv_safe_u0028_vf4_u003b((&param_6));
    return _e35;
}

fn main_1() {
    var screen: vec2<f32>;
    var param_7: vec4<f32>;
    var mirrored: vec2<f32>;
    var param_8: vec4<f32>;
    var reflection_1: vec3<f32>;
    var transmission_1: vec3<f32>;
    var color: vec3<f32>;
    var param_9: vec3<f32>;
    var param_10: vec3<f32>;
    var param_11: vec3<f32>;
    var param_12: f32;
    var param_13: vec4<f32>;
    var t: f32;
    var param_14: vec3<f32>;
    var param_15: vec3<f32>;
    var param_16: f32;
    var highlight: f32;
    var param_17: u32;
    var param_18: u32;

    let _e51 = v_clip_1;
    param_7 = _e51;
    let _e52 = projective_uv_u0028_vf4_u003b((&param_7));
    screen = _e52;
    let _e53 = v_reflect_clip_1;
    param_8 = _e53;
    let _e54 = projective_uv_safe_u0028_vf4_u003b((&param_8));
    mirrored = _e54;
    let _e55 = mirrored;
    let _e56 = textureSample(rt_reflection_tex, rt_screen_smp, _e55);
    reflection_1 = _e56.xyz;
    let _e58 = screen;
    let _e59 = textureSample(rt_transmission_tex, rt_screen_smp, _e58);
    transmission_1 = _e59.xyz;
    let _e61 = reflection_1;
    param_9 = _e61;
    let _e62 = transmission_1;
    param_10 = _e62;
    let _e64 = rt.weights;
    param_11 = _e64.xyz;
    let _e68 = rt.weights[3u];
    param_12 = _e68;
    let _e70 = rt.blend;
    param_13 = _e70;
    let _e71 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b((&param_9), (&param_10), (&param_11), (&param_12), (&param_13));
    color = _e71;
    let _e73 = frame.camera_pos;
    let _e75 = v_world_1;
    let _e77 = v_normal_1;
    param_14 = _e77;
    param_15 = (_e73.xyz - _e75);
    let _e80 = rt.highlight[3u];
    param_16 = _e80;
    let _e81 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b((&param_14), (&param_15), (&param_16));
    t = _e81;
    let _e82 = t;
    let _e84 = textureSample(rt_highlight_tex, rt_highlight_smp, vec2<f32>(_e82, 0.5f));
    highlight = _e84.x;
    let _e86 = color;
    let _e88 = rt.highlight;
    let _e90 = highlight;
    color = mix(_e86, _e88.xyz, vec3(_e90));
    let _e93 = color;
    out_color = vec4<f32>(_e93.x, _e93.y, _e93.z, 1f);
    let _e100 = object.outline[0u];
    param_17 = _e100;
    let _e103 = object.outline[1u];
    param_18 = _e103;
    let _e104 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_17), (&param_18));
    out_id_width = _e104;
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>, @location(1) v_reflect_clip: vec4<f32>, @location(3) v_normal: vec3<f32>, @location(2) v_world: vec3<f32>) -> FragmentOutput {
    v_clip_1 = v_clip;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    let _e10 = out_color;
    let _e11 = out_id_width;
    return FragmentOutput(_e10, _e11);
}
