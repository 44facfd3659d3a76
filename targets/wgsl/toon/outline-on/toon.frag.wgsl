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

@group(1) @binding(1) 
var toon_ramp_tex: texture_2d<f32>;
@group(1) @binding(2) 
var toon_ramp_smp: sampler;
var<private> v_normal_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> out_color: vec4<f32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
var<private> out_id_width: vec2<u32>;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e17 = (*object_id);
    let _e18 = (*width_px);
    return vec2<u32>(_e17, _e18);
}

fn toon_ramp_u0028_vf3_u003b_vf3_u003b(n: ptr<function, vec3<f32>>, l: ptr<function, vec3<f32>>) -> vec3<f32> {
    var u: f32;

    let _e18 = (*n);
    let _e19 = (*l);
    u = clamp(dot(_e18, _e19), 0f, 1f);
    let _e22 = u;
    let _e24 = textureSample(toon_ramp_tex, toon_ramp_smp, vec2<f32>(_e22, 0.5f));
    return _e24.xyz;
}

fn main_1() {
    var shade: vec3<f32>;
    var param: vec3<f32>;
    var param_1: vec3<f32>;
    var param_2: u32;
    var param_3: u32;

    let _e20 = v_normal_1;
    param = normalize(_e20);
    let _e23 = frame.light_dir;
    param_1 = _e23.xyz;
    let _e25 = toon_ramp_u0028_vf3_u003b_vf3_u003b((&param), (&param_1));
    shade = _e25;
    let _e27 = object.color;
    let _e30 = frame.light_color;
    let _e33 = shade;
    let _e34 = ((_e27.xyz * _e30.xyz) * _e33);
    out_color = vec4<f32>(_e34.x, _e34.y, _e34.z, 1f);
    let _e41 = object.outline[0u];
    param_2 = _e41;
    let _e44 = object.outline[1u];
    param_3 = _e44;
    let _e45 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_2), (&param_3));
    out_id_width = _e45;
    return;
}

@fragment 
fn main(@location(0) v_normal: vec3<f32>) -> FragmentOutput {
    v_normal_1 = v_normal;
    main_1();
    let _e4 = out_color;
    let _e5 = out_id_width;
    return FragmentOutput(_e4, _e5);
}
