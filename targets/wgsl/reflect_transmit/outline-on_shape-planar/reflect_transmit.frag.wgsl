struct ReflectTransmitUniforms {
    reflect_view_proj: mat4x4<f32>,
    plane: vec4<f32>,
    weights: vec4<f32>,
    blend: vec4<f32>,
    highlight: vec4<f32>,
}

struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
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

var<private> v_clip_1: vec4<f32>;
@group(1) @binding(2) 
var rt_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var rt_screen_smp: sampler;
@group(1) @binding(4) 
var rt_transmission_tex: texture_2d<f32>;
@group(1) @binding(1) 
var<uniform> rt: ReflectTransmitUniforms;
var<private> out_color: vec4<f32>;
var<private> out_id_width: vec2<u32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(6) 
var rt_highlight_tex: texture_2d<f32>;
@group(1) @binding(7) 
var rt_highlight_smp: sampler;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e28 = (*object_id);
    let _e29 = (*width_px);
    return vec2<u32>(_e28, _e29);
}

fn reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(c: ptr<function, vec3<f32>>, weights: ptr<function, vec3<f32>>) -> f32 {
    let _e29 = (*weights)[0u];
    let _e31 = (*c)[0u];
    let _e34 = (*weights)[1u];
    let _e36 = (*c)[1u];
    let _e40 = (*weights)[2u];
    let _e42 = (*c)[2u];
    return (((_e29 * _e31) + (_e34 * _e36)) + (_e40 * _e42));
}

fn reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b(reflection: ptr<function, vec3<f32>>, transmission: ptr<function, vec3<f32>>, weights_1: ptr<function, vec3<f32>>, reflection_important: ptr<function, f32>, blend: ptr<function, vec4<f32>>) -> vec3<f32> {
    var i_r: f32;
    var param: vec3<f32>;
    var param_1: vec3<f32>;
    var i_t: f32;
    var param_2: vec3<f32>;
    var param_3: vec3<f32>;
    var refl: bool;
    var important: vec3<f32>;
    var i_other: f32;
    var k: f32;
    var local: f32;

    let _e42 = (*reflection);
    param = _e42;
    let _e43 = (*weights_1);
    param_1 = _e43;
    let _e44 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param), (&param_1));
    i_r = _e44;
    let _e45 = (*transmission);
    param_2 = _e45;
    let _e46 = (*weights_1);
    param_3 = _e46;
    let _e47 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_2), (&param_3));
    i_t = _e47;
    let _e48 = (*reflection_important);
    refl = (_e48 >= 0.5f);
    let _e50 = refl;
    let _e51 = (*reflection);
    let _e52 = (*transmission);
    important = select(_e52, _e51, vec3(_e50));
    let _e55 = refl;
    let _e56 = i_t;
    let _e57 = i_r;
    i_other = select(_e57, _e56, _e55);
    let _e59 = i_r;
    let _e60 = i_t;
    let _e64 = (*blend)[0u];
    if (abs((_e59 - _e60)) > _e64) {
        let _e66 = important;
        return _e66;
    }
    let _e67 = i_other;
    let _e69 = (*blend)[1u];
    if (_e67 <= _e69) {
        let _e72 = (*blend)[2u];
        local = _e72;
    } else {
        let _e74 = (*blend)[3u];
        local = _e74;
    }
    let _e75 = local;
    k = _e75;
    let _e76 = important;
    let _e77 = k;
    let _e78 = i_other;
    return clamp((_e76 * (_e77 * _e78)), vec3(0f), vec3(1f));
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_1: f32;

    let _e30 = (*clip)[3u];
    if (_e30 >= 0f) {
        let _e33 = (*clip)[3u];
        local_1 = max(_e33, 0.000001f);
    } else {
        let _e36 = (*clip)[3u];
        local_1 = min(_e36, -0.000001f);
    }
    let _e38 = local_1;
    w = _e38;
    let _e39 = (*clip);
    let _e41 = w;
    return ((clamp((_e39.xy / vec2(_e41)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param_4: vec4<f32>;

    let _e28 = (*clip_1);
    param_4 = _e28;
    let _e29 = projective_uv_safe_u0028_vf4_u003b((&param_4));
    return _e29;
}

fn main_1() {
    var screen: vec2<f32>;
    var param_5: vec4<f32>;
    var mirrored: vec2<f32>;
    var reflection_1: vec3<f32>;
    var transmission_1: vec3<f32>;
    var color: vec3<f32>;
    var param_6: vec3<f32>;
    var param_7: vec3<f32>;
    var param_8: vec3<f32>;
    var param_9: f32;
    var param_10: vec4<f32>;
    var param_11: u32;
    var param_12: u32;

    let _e39 = v_clip_1;
    param_5 = _e39;
    let _e40 = projective_uv_u0028_vf4_u003b((&param_5));
    screen = _e40;
    let _e41 = screen;
    mirrored = _e41;
    let _e42 = mirrored;
    let _e43 = textureSample(rt_reflection_tex, rt_screen_smp, _e42);
    reflection_1 = _e43.xyz;
    let _e45 = screen;
    let _e46 = textureSample(rt_transmission_tex, rt_screen_smp, _e45);
    transmission_1 = _e46.xyz;
    let _e48 = reflection_1;
    param_6 = _e48;
    let _e49 = transmission_1;
    param_7 = _e49;
    let _e51 = rt.weights;
    param_8 = _e51.xyz;
    let _e55 = rt.weights[3u];
    param_9 = _e55;
    let _e57 = rt.blend;
    param_10 = _e57;
    let _e58 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b((&param_6), (&param_7), (&param_8), (&param_9), (&param_10));
    color = _e58;
    let _e59 = color;
    out_color = vec4<f32>(_e59.x, _e59.y, _e59.z, 1f);
    let _e66 = object.outline[0u];
    param_11 = _e66;
    let _e69 = object.outline[1u];
    param_12 = _e69;
    let _e70 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_11), (&param_12));
    out_id_width = _e70;
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>) -> FragmentOutput {
    v_clip_1 = v_clip;
    main_1();
    let _e4 = out_color;
    let _e5 = out_id_width;
    return FragmentOutput(_e4, _e5);
}
