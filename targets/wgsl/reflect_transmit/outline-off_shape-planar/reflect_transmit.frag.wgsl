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
    let _e28 = (*weights)[0u];
    let _e30 = (*c)[0u];
    let _e33 = (*weights)[1u];
    let _e35 = (*c)[1u];
    let _e39 = (*weights)[2u];
    let _e41 = (*c)[2u];
    return (((_e28 * _e30) + (_e33 * _e35)) + (_e39 * _e41));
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

    let _e41 = (*reflection);
    param = _e41;
    let _e42 = (*weights_1);
    param_1 = _e42;
    let _e43 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param), (&param_1));
    i_r = _e43;
    let _e44 = (*transmission);
    param_2 = _e44;
    let _e45 = (*weights_1);
    param_3 = _e45;
    let _e46 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_2), (&param_3));
    i_t = _e46;
    let _e47 = (*reflection_important);
    refl = (_e47 >= 0.5f);
    let _e49 = refl;
    let _e50 = (*reflection);
    let _e51 = (*transmission);
    important = select(_e51, _e50, vec3(_e49));
    let _e54 = refl;
    let _e55 = i_t;
    let _e56 = i_r;
    i_other = select(_e56, _e55, _e54);
    let _e58 = i_r;
    let _e59 = i_t;
    let _e63 = (*blend)[0u];
    if (abs((_e58 - _e59)) > _e63) {
        let _e65 = important;
        return _e65;
    }
    let _e66 = i_other;
    let _e68 = (*blend)[1u];
    if (_e66 <= _e68) {
        let _e71 = (*blend)[2u];
        local = _e71;
    } else {
        let _e73 = (*blend)[3u];
        local = _e73;
    }
    let _e74 = local;
    k = _e74;
    let _e75 = important;
    let _e76 = k;
    let _e77 = i_other;
    return clamp((_e75 * (_e76 * _e77)), vec3(0f), vec3(1f));
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_1: f32;

    let _e29 = (*clip)[3u];
    if (_e29 >= 0f) {
        let _e32 = (*clip)[3u];
        local_1 = max(_e32, 0.000001f);
    } else {
        let _e35 = (*clip)[3u];
        local_1 = min(_e35, -0.000001f);
    }
    let _e37 = local_1;
    w = _e37;
    let _e38 = (*clip);
    let _e40 = w;
    return ((clamp((_e38.xy / vec2(_e40)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn projective_uv_u0028_vf4_u003b(clip_1: ptr<function, vec4<f32>>) -> vec2<f32> {
    var param_4: vec4<f32>;

    let _e27 = (*clip_1);
    param_4 = _e27;
    let _e28 = projective_uv_safe_u0028_vf4_u003b((&param_4));
    return _e28;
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

    let _e36 = v_clip_1;
    param_5 = _e36;
    let _e37 = projective_uv_u0028_vf4_u003b((&param_5));
    screen = _e37;
    let _e38 = screen;
    mirrored = _e38;
    let _e39 = mirrored;
    let _e40 = textureSample(rt_reflection_tex, rt_screen_smp, _e39);
    reflection_1 = _e40.xyz;
    let _e42 = screen;
    let _e43 = textureSample(rt_transmission_tex, rt_screen_smp, _e42);
    transmission_1 = _e43.xyz;
    let _e45 = reflection_1;
    param_6 = _e45;
    let _e46 = transmission_1;
    param_7 = _e46;
    let _e48 = rt.weights;
    param_8 = _e48.xyz;
    let _e52 = rt.weights[3u];
    param_9 = _e52;
    let _e54 = rt.blend;
    param_10 = _e54;
    let _e55 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b((&param_6), (&param_7), (&param_8), (&param_9), (&param_10));
    color = _e55;
    let _e56 = color;
    out_color = vec4<f32>(_e56.x, _e56.y, _e56.z, 1f);
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>) -> @location(0) vec4<f32> {
    v_clip_1 = v_clip;
    main_1();
    let _e3 = out_color;
    return _e3;
}
