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
@group(1) @binding(2) 
var rt_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var rt_screen_smp: sampler;
@group(1) @binding(4) 
var rt_transmission_tex: texture_2d<f32>;
@group(1) @binding(1) 
var<uniform> rt: ReflectTransmitUniforms;
var<private> out_color: vec4<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
@group(1) @binding(6) 
var rt_highlight_tex: texture_2d<f32>;
@group(1) @binding(7) 
var rt_highlight_smp: sampler;

fn reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(c: ptr<function, vec3<f32>>, weights: ptr<function, vec3<f32>>) -> f32 {
    let _e22 = (*weights)[0u];
    let _e24 = (*c)[0u];
    let _e27 = (*weights)[1u];
    let _e29 = (*c)[1u];
    let _e33 = (*weights)[2u];
    let _e35 = (*c)[2u];
    return (((_e22 * _e24) + (_e27 * _e29)) + (_e33 * _e35));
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

    let _e35 = (*reflection);
    param = _e35;
    let _e36 = (*weights_1);
    param_1 = _e36;
    let _e37 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param), (&param_1));
    i_r = _e37;
    let _e38 = (*transmission);
    param_2 = _e38;
    let _e39 = (*weights_1);
    param_3 = _e39;
    let _e40 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_2), (&param_3));
    i_t = _e40;
    let _e41 = (*reflection_important);
    refl = (_e41 >= 0.5f);
    let _e43 = refl;
    let _e44 = (*reflection);
    let _e45 = (*transmission);
    important = select(_e45, _e44, vec3(_e43));
    let _e48 = refl;
    let _e49 = i_t;
    let _e50 = i_r;
    i_other = select(_e50, _e49, _e48);
    let _e52 = i_r;
    let _e53 = i_t;
    let _e57 = (*blend)[0u];
    if (abs((_e52 - _e53)) > _e57) {
        let _e59 = important;
        return _e59;
    }
    let _e60 = i_other;
    let _e62 = (*blend)[1u];
    if (_e60 <= _e62) {
        let _e65 = (*blend)[2u];
        local = _e65;
    } else {
        let _e67 = (*blend)[3u];
        local = _e67;
    }
    let _e68 = local;
    k = _e68;
    let _e69 = important;
    let _e70 = k;
    let _e71 = i_other;
    return clamp((_e69 * (_e70 * _e71)), vec3(0f), vec3(1f));
}

fn projective_uv_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e20 = (*clip);
    let _e23 = (*clip)[3u];
    return (((_e20.xy / vec2(_e23)) * 0.5f) + vec2(0.5f));
}

fn main_1() {
    var screen: vec2<f32>;
    var param_4: vec4<f32>;
    var mirrored: vec2<f32>;
    var reflection_1: vec3<f32>;
    var transmission_1: vec3<f32>;
    var color: vec3<f32>;
    var param_5: vec3<f32>;
    var param_6: vec3<f32>;
    var param_7: vec3<f32>;
    var param_8: f32;
    var param_9: vec4<f32>;

    let _e30 = v_clip_1;
    param_4 = _e30;
    let _e31 = projective_uv_u0028_vf4_u003b((&param_4));
    screen = _e31;
    let _e32 = screen;
    mirrored = _e32;
    let _e33 = mirrored;
    let _e34 = textureSample(rt_reflection_tex, rt_screen_smp, _e33);
    reflection_1 = _e34.xyz;
    let _e36 = screen;
    let _e37 = textureSample(rt_transmission_tex, rt_screen_smp, _e36);
    transmission_1 = _e37.xyz;
    let _e39 = reflection_1;
    param_5 = _e39;
    let _e40 = transmission_1;
    param_6 = _e40;
    let _e42 = rt.weights;
    param_7 = _e42.xyz;
    let _e46 = rt.weights[3u];
    param_8 = _e46;
    let _e48 = rt.blend;
    param_9 = _e48;
    let _e49 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b((&param_5), (&param_6), (&param_7), (&param_8), (&param_9));
    color = _e49;
    let _e50 = color;
    out_color = vec4<f32>(_e50.x, _e50.y, _e50.z, 1f);
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>) -> @location(0) vec4<f32> {
    v_clip_1 = v_clip;
    main_1();
    let _e3 = out_color;
    return _e3;
}
