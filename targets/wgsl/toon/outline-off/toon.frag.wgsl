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

fn toon_ramp_u0028_vf3_u003b_vf3_u003b(n: ptr<function, vec3<f32>>, l: ptr<function, vec3<f32>>) -> vec3<f32> {
    var u: f32;

    let _e15 = (*n);
    let _e16 = (*l);
    u = clamp(dot(_e15, _e16), 0f, 1f);
    let _e19 = u;
    let _e21 = textureSample(toon_ramp_tex, toon_ramp_smp, vec2<f32>(_e19, 0.5f));
    return _e21.xyz;
}

fn main_1() {
    var shade: vec3<f32>;
    var param: vec3<f32>;
    var param_1: vec3<f32>;

    let _e15 = v_normal_1;
    param = normalize(_e15);
    let _e18 = frame.light_dir;
    param_1 = _e18.xyz;
    let _e20 = toon_ramp_u0028_vf3_u003b_vf3_u003b((&param), (&param_1));
    shade = _e20;
    let _e22 = object.color;
    let _e25 = frame.light_color;
    let _e28 = shade;
    let _e29 = ((_e22.xyz * _e25.xyz) * _e28);
    out_color = vec4<f32>(_e29.x, _e29.y, _e29.z, 1f);
    return;
}

@fragment 
fn main(@location(0) v_normal: vec3<f32>) -> @location(0) vec4<f32> {
    v_normal_1 = v_normal;
    main_1();
    let _e3 = out_color;
    return _e3;
}
