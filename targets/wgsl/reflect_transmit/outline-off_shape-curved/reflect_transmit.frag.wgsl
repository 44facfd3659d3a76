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
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;

fn safe_normalize_u0028_vf3_u003b(v: ptr<function, vec3<f32>>) -> vec3<f32> {
    var len2_: f32;
    var local: vec3<f32>;

    let _e34 = (*v);
    let _e35 = (*v);
    len2_ = dot(_e34, _e35);
    let _e37 = len2_;
    if (_e37 > 0.00000000000000000001f) {
        let _e39 = (*v);
        let _e40 = len2_;
        local = (_e39 * inverseSqrt(_e40));
    } else {
        local = vec3<f32>(0f, 0f, 0f);
    }
    let _e43 = local;
    return _e43;
}

fn curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(normal: ptr<function, vec3<f32>>, to_eye: ptr<function, vec3<f32>>, offset: ptr<function, f32>) -> f32 {
    var n_dot_v: f32;
    var param: vec3<f32>;
    var param_1: vec3<f32>;

    let _e37 = (*normal);
    param = _e37;
    let _e38 = safe_normalize_u0028_vf3_u003b((&param));
    let _e39 = (*to_eye);
    param_1 = _e39;
    let _e40 = safe_normalize_u0028_vf3_u003b((&param_1));
    n_dot_v = dot(_e38, _e40);
    let _e42 = n_dot_v;
    let _e43 = (*offset);
    return clamp((_e42 + _e43), 0f, 1f);
}

fn reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(c: ptr<function, vec3<f32>>, weights: ptr<function, vec3<f32>>) -> f32 {
    let _e34 = (*weights)[0u];
    let _e36 = (*c)[0u];
    let _e39 = (*weights)[1u];
    let _e41 = (*c)[1u];
    let _e45 = (*weights)[2u];
    let _e47 = (*c)[2u];
    return (((_e34 * _e36) + (_e39 * _e41)) + (_e45 * _e47));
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

    let _e47 = (*reflection);
    param_2 = _e47;
    let _e48 = (*weights_1);
    param_3 = _e48;
    let _e49 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_2), (&param_3));
    i_r = _e49;
    let _e50 = (*transmission);
    param_4 = _e50;
    let _e51 = (*weights_1);
    param_5 = _e51;
    let _e52 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_4), (&param_5));
    i_t = _e52;
    let _e53 = (*reflection_important);
    refl = (_e53 >= 0.5f);
    let _e55 = refl;
    let _e56 = (*reflection);
    let _e57 = (*transmission);
    important = select(_e57, _e56, vec3(_e55));
    let _e60 = refl;
    let _e61 = i_t;
    let _e62 = i_r;
    i_other = select(_e62, _e61, _e60);
    let _e64 = i_r;
    let _e65 = i_t;
    let _e69 = (*blend)[0u];
    if (abs((_e64 - _e65)) > _e69) {
        let _e71 = important;
        return _e71;
    }
    let _e72 = i_other;
    let _e74 = (*blend)[1u];
    if (_e72 <= _e74) {
        let _e77 = (*blend)[2u];
        local_1 = _e77;
    } else {
        let _e79 = (*blend)[3u];
        local_1 = _e79;
    }
    let _e80 = local_1;
    k = _e80;
    let _e81 = important;
    let _e82 = k;
    let _e83 = i_other;
    return clamp((_e81 * (_e82 * _e83)), vec3(0f), vec3(1f));
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_2: f32;

    let _e35 = (*clip)[3u];
    if (_e35 >= 0f) {
        let _e38 = (*clip)[3u];
        local_2 = max(_e38, 0.000001f);
    } else {
        let _e41 = (*clip)[3u];
        local_2 = min(_e41, -0.000001f);
    }
    let _e43 = local_2;
    w = _e43;
    let _e44 = (*clip);
    let _e46 = w;
    return ((clamp((_e44.xy / vec2(_e46)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param_6: vec4<f32>;

    let _e33 = (*clip_1);
    param_6 = _e33;
    let _e34 = projective_uv_safe_u0028_vf4_u003b((&param_6));
    return _e34;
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

    let _e48 = v_clip_1;
    param_7 = _e48;
    let _e49 = projective_uv_u0028_vf4_u003b((&param_7));
    screen = _e49;
    let _e50 = v_reflect_clip_1;
    param_8 = _e50;
    let _e51 = projective_uv_safe_u0028_vf4_u003b((&param_8));
    mirrored = _e51;
    let _e52 = mirrored;
    let _e53 = textureSample(rt_reflection_tex, rt_screen_smp, _e52);
    reflection_1 = _e53.xyz;
    let _e55 = screen;
    let _e56 = textureSample(rt_transmission_tex, rt_screen_smp, _e55);
    transmission_1 = _e56.xyz;
    let _e58 = reflection_1;
    param_9 = _e58;
    let _e59 = transmission_1;
    param_10 = _e59;
    let _e61 = rt.weights;
    param_11 = _e61.xyz;
    let _e65 = rt.weights[3u];
    param_12 = _e65;
    let _e67 = rt.blend;
    param_13 = _e67;
    let _e68 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b((&param_9), (&param_10), (&param_11), (&param_12), (&param_13));
    color = _e68;
    let _e70 = frame.camera_pos;
    let _e72 = v_world_1;
    let _e74 = v_normal_1;
    param_14 = _e74;
    param_15 = (_e70.xyz - _e72);
    let _e77 = rt.highlight[3u];
    param_16 = _e77;
    let _e78 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b((&param_14), (&param_15), (&param_16));
    t = _e78;
    let _e79 = t;
    let _e81 = textureSample(rt_highlight_tex, rt_highlight_smp, vec2<f32>(_e79, 0.5f));
    highlight = _e81.x;
    let _e83 = color;
    let _e85 = rt.highlight;
    let _e87 = highlight;
    color = mix(_e83, _e85.xyz, vec3(_e87));
    let _e90 = color;
    out_color = vec4<f32>(_e90.x, _e90.y, _e90.z, 1f);
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>, @location(1) v_reflect_clip: vec4<f32>, @location(3) v_normal: vec3<f32>, @location(2) v_world: vec3<f32>) -> @location(0) vec4<f32> {
    v_clip_1 = v_clip;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    let _e9 = out_color;
    return _e9;
}
