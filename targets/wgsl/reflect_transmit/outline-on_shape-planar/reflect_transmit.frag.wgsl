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
    let _e22 = (*object_id);
    let _e23 = (*width_px);
    return vec2<u32>(_e22, _e23);
}

fn reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b(c: ptr<function, vec3<f32>>, weights: ptr<function, vec3<f32>>) -> f32 {
    let _e23 = (*weights)[0u];
    let _e25 = (*c)[0u];
    let _e28 = (*weights)[1u];
    let _e30 = (*c)[1u];
    let _e34 = (*weights)[2u];
    let _e36 = (*c)[2u];
    return (((_e23 * _e25) + (_e28 * _e30)) + (_e34 * _e36));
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

    let _e36 = (*reflection);
    param = _e36;
    let _e37 = (*weights_1);
    param_1 = _e37;
    let _e38 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param), (&param_1));
    i_r = _e38;
    let _e39 = (*transmission);
    param_2 = _e39;
    let _e40 = (*weights_1);
    param_3 = _e40;
    let _e41 = reflect_transmit_intensity_u0028_vf3_u003b_vf3_u003b((&param_2), (&param_3));
    i_t = _e41;
    let _e42 = (*reflection_important);
    refl = (_e42 >= 0.5f);
    let _e44 = refl;
    let _e45 = (*reflection);
    let _e46 = (*transmission);
    important = select(_e46, _e45, vec3(_e44));
    let _e49 = refl;
    let _e50 = i_t;
    let _e51 = i_r;
    i_other = select(_e51, _e50, _e49);
    let _e53 = i_r;
    let _e54 = i_t;
    let _e58 = (*blend)[0u];
    if (abs((_e53 - _e54)) > _e58) {
        let _e60 = important;
        return _e60;
    }
    let _e61 = i_other;
    let _e63 = (*blend)[1u];
    if (_e61 <= _e63) {
        let _e66 = (*blend)[2u];
        local = _e66;
    } else {
        let _e68 = (*blend)[3u];
        local = _e68;
    }
    let _e69 = local;
    k = _e69;
    let _e70 = important;
    let _e71 = k;
    let _e72 = i_other;
    return clamp((_e70 * (_e71 * _e72)), vec3(0f), vec3(1f));
}

fn projective_uv_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e21 = (*clip);
    let _e24 = (*clip)[3u];
    return (((_e21.xy / vec2(_e24)) * 0.5f) + vec2(0.5f));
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
    var param_10: u32;
    var param_11: u32;

    let _e33 = v_clip_1;
    param_4 = _e33;
    let _e34 = projective_uv_u0028_vf4_u003b((&param_4));
    screen = _e34;
    let _e35 = screen;
    mirrored = _e35;
    let _e36 = mirrored;
    let _e37 = textureSample(rt_reflection_tex, rt_screen_smp, _e36);
    reflection_1 = _e37.xyz;
    let _e39 = screen;
    let _e40 = textureSample(rt_transmission_tex, rt_screen_smp, _e39);
    transmission_1 = _e40.xyz;
    let _e42 = reflection_1;
    param_5 = _e42;
    let _e43 = transmission_1;
    param_6 = _e43;
    let _e45 = rt.weights;
    param_7 = _e45.xyz;
    let _e49 = rt.weights[3u];
    param_8 = _e49;
    let _e51 = rt.blend;
    param_9 = _e51;
    let _e52 = reflect_transmit_blend_u0028_vf3_u003b_vf3_u003b_vf3_u003b_f1_u003b_vf4_u003b((&param_5), (&param_6), (&param_7), (&param_8), (&param_9));
    color = _e52;
    let _e53 = color;
    out_color = vec4<f32>(_e53.x, _e53.y, _e53.z, 1f);
    let _e60 = object.outline[0u];
    param_10 = _e60;
    let _e63 = object.outline[1u];
    param_11 = _e63;
    let _e64 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_10), (&param_11));
    out_id_width = _e64;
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
