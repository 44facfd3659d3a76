struct WaterUniforms {
    water_color: vec4<f32>,
    shadow_color: vec4<f32>,
    displacement: vec4<f32>,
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
@group(1) @binding(4) 
var water_displacement_tex: texture_2d<f32>;
@group(1) @binding(5) 
var water_displacement_smp: sampler;
var<private> v_world_1: vec3<f32>;
@group(1) @binding(1) 
var<uniform> water: WaterUniforms;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(2) 
var water_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var water_reflection_smp: sampler;
var<private> out_color: vec4<f32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;

fn water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(mask: ptr<function, f32>, water_color: ptr<function, vec3<f32>>, shadow_color: ptr<function, vec3<f32>>) -> vec3<f32> {
    let _e25 = (*mask);
    let _e27 = (*shadow_color);
    let _e28 = (*water_color);
    return select(_e28, _e27, vec3((_e25 >= 0.5f)));
}

fn water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(rg: ptr<function, vec2<f32>>, amplitude: ptr<function, f32>, texel: ptr<function, vec2<f32>>) -> vec2<f32> {
    var d: vec2<f32>;

    let _e26 = (*rg);
    let _e33 = (*amplitude);
    let _e34 = (*texel);
    d = (((clamp(_e26, vec2(0f), vec2(1f)) * 2f) - vec2(1f)) * (_e34 * _e33));
    let _e37 = (*amplitude);
    let _e39 = d;
    return select(_e39, vec2<f32>(0f, 0f), vec2((_e37 == 0f)));
}

fn water_displacement_coord_u0028_vf2_u003b_vf4_u003b(world_xz: ptr<function, vec2<f32>>, displacement: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e24 = (*world_xz);
    let _e26 = (*displacement)[1u];
    let _e28 = (*displacement);
    return ((_e24 * _e26) + _e28.zw);
}

fn projective_uv_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e23 = (*clip);
    let _e26 = (*clip)[3u];
    return (((_e23.xy / vec2(_e26)) * 0.5f) + vec2(0.5f));
}

fn main_1() {
    var uv: vec2<f32>;
    var param: vec4<f32>;
    var rg_1: vec2<f32>;
    var param_1: vec2<f32>;
    var param_2: vec4<f32>;
    var offset: vec2<f32>;
    var param_3: vec2<f32>;
    var param_4: f32;
    var param_5: vec2<f32>;
    var mask_1: f32;
    var param_6: f32;
    var param_7: vec3<f32>;
    var param_8: vec3<f32>;

    let _e35 = v_clip_1;
    param = _e35;
    let _e36 = projective_uv_u0028_vf4_u003b((&param));
    uv = _e36;
    let _e37 = v_world_1;
    param_1 = _e37.xz;
    let _e40 = water.displacement;
    param_2 = _e40;
    let _e41 = water_displacement_coord_u0028_vf2_u003b_vf4_u003b((&param_1), (&param_2));
    let _e42 = textureSample(water_displacement_tex, water_displacement_smp, _e41);
    rg_1 = _e42.xy;
    let _e44 = rg_1;
    param_3 = _e44;
    let _e47 = water.displacement[0u];
    param_4 = _e47;
    let _e49 = frame.viewport;
    param_5 = _e49.zw;
    let _e51 = water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b((&param_3), (&param_4), (&param_5));
    offset = _e51;
    let _e52 = uv;
    let _e53 = offset;
    let _e55 = textureSample(water_reflection_tex, water_reflection_smp, (_e52 + _e53));
    mask_1 = _e55.w;
    let _e57 = mask_1;
    param_6 = _e57;
    let _e59 = water.water_color;
    param_7 = _e59.xyz;
    let _e62 = water.shadow_color;
    param_8 = _e62.xyz;
    let _e64 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b((&param_6), (&param_7), (&param_8));
    out_color = vec4<f32>(_e64.x, _e64.y, _e64.z, 1f);
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>, @location(1) v_world: vec3<f32>) -> @location(0) vec4<f32> {
    v_clip_1 = v_clip;
    v_world_1 = v_world;
    main_1();
    let _e5 = out_color;
    return _e5;
}
