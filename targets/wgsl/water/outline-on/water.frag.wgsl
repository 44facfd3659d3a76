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

struct FragmentOutput {
    @location(0) member: vec4<f32>,
    @location(1) member_1: vec2<u32>,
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
var<private> out_id_width: vec2<u32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e26 = (*object_id);
    let _e27 = (*width_px);
    return vec2<u32>(_e26, _e27);
}

fn water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(mask: ptr<function, f32>, water_color: ptr<function, vec3<f32>>, shadow_color: ptr<function, vec3<f32>>) -> vec3<f32> {
    let _e27 = (*mask);
    let _e29 = (*shadow_color);
    let _e30 = (*water_color);
    return select(_e30, _e29, vec3((_e27 >= 0.5f)));
}

fn water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b(rg: ptr<function, vec2<f32>>, amplitude: ptr<function, f32>, texel: ptr<function, vec2<f32>>) -> vec2<f32> {
    var d: vec2<f32>;

    let _e28 = (*rg);
    let _e35 = (*amplitude);
    let _e36 = (*texel);
    d = (((clamp(_e28, vec2(0f), vec2(1f)) * 2f) - vec2(1f)) * (_e36 * _e35));
    let _e39 = (*amplitude);
    let _e41 = d;
    return select(_e41, vec2<f32>(0f, 0f), vec2((_e39 == 0f)));
}

fn water_displacement_coord_u0028_vf2_u003b_vf4_u003b(world_xz: ptr<function, vec2<f32>>, displacement: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e26 = (*world_xz);
    let _e28 = (*displacement)[1u];
    let _e30 = (*displacement);
    return ((_e26 * _e28) + _e30.zw);
}

fn projective_uv_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    let _e25 = (*clip);
    let _e28 = (*clip)[3u];
    return (((_e25.xy / vec2(_e28)) * 0.5f) + vec2(0.5f));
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
    var param_9: u32;
    var param_10: u32;

    let _e39 = v_clip_1;
    param = _e39;
    let _e40 = projective_uv_u0028_vf4_u003b((&param));
    uv = _e40;
    let _e41 = v_world_1;
    param_1 = _e41.xz;
    let _e44 = water.displacement;
    param_2 = _e44;
    let _e45 = water_displacement_coord_u0028_vf2_u003b_vf4_u003b((&param_1), (&param_2));
    let _e46 = textureSample(water_displacement_tex, water_displacement_smp, _e45);
    rg_1 = _e46.xy;
    let _e48 = rg_1;
    param_3 = _e48;
    let _e51 = water.displacement[0u];
    param_4 = _e51;
    let _e53 = frame.viewport;
    param_5 = _e53.zw;
    let _e55 = water_displacement_offset_u0028_vf2_u003b_f1_u003b_vf2_u003b((&param_3), (&param_4), (&param_5));
    offset = _e55;
    let _e56 = uv;
    let _e57 = offset;
    let _e59 = textureSample(water_reflection_tex, water_reflection_smp, (_e56 + _e57));
    mask_1 = _e59.w;
    let _e61 = mask_1;
    param_6 = _e61;
    let _e63 = water.water_color;
    param_7 = _e63.xyz;
    let _e66 = water.shadow_color;
    param_8 = _e66.xyz;
    let _e68 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b((&param_6), (&param_7), (&param_8));
    out_color = vec4<f32>(_e68.x, _e68.y, _e68.z, 1f);
    let _e75 = object.outline[0u];
    param_9 = _e75;
    let _e78 = object.outline[1u];
    param_10 = _e78;
    let _e79 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_9), (&param_10));
    out_id_width = _e79;
    return;
}

@fragment 
fn main(@location(0) v_clip: vec4<f32>, @location(1) v_world: vec3<f32>) -> FragmentOutput {
    v_clip_1 = v_clip;
    v_world_1 = v_world;
    main_1();
    let _e6 = out_color;
    let _e7 = out_id_width;
    return FragmentOutput(_e6, _e7);
}
