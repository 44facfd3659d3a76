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

var<private> gl_FragCoord_1: vec4<f32>;
@group(1) @binding(4) 
var water_displacement_tex: texture_2d<f32>;
@group(1) @binding(1) 
var<uniform> water: WaterUniforms;
@group(1) @binding(2) 
var water_reflection_tex: texture_2d<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> out_color: vec4<f32>;
var<private> out_id_width: vec2<u32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;

fn outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(object_id: ptr<function, u32>, width_px: ptr<function, u32>) -> vec2<u32> {
    let _e25 = (*object_id);
    let _e26 = (*width_px);
    return vec2<u32>(_e25, _e26);
}

fn water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(mask: ptr<function, f32>, water_color: ptr<function, vec3<f32>>, shadow_color: ptr<function, vec3<f32>>) -> vec3<f32> {
    let _e26 = (*mask);
    let _e28 = (*shadow_color);
    let _e29 = (*water_color);
    return select(_e29, _e28, vec3((_e26 >= 0.5f)));
}

fn water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(mask_1: texture_2d<f32>, pixel: ptr<function, vec2<i32>>, viewport: ptr<function, vec2<i32>>) -> f32 {
    var size: vec2<i32>;
    var q: vec2<i32>;

    let _e28 = textureDimensions(mask_1, 0i);
    size = vec2<i32>(_e28);
    let _e30 = (*pixel);
    let _e31 = (*viewport);
    let _e35 = size;
    let _e37 = (*viewport);
    q = ((clamp(_e30, vec2<i32>(0i, 0i), (_e31 - vec2(1i))) * _e35) / max(_e37, vec2<i32>(1i, 1i)));
    let _e40 = q;
    let _e41 = size;
    let _e45 = textureLoad(mask_1, clamp(_e40, vec2<i32>(0i, 0i), (_e41 - vec2(1i))), 0i);
    return _e45.w;
}

fn water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(tex: texture_2d<f32>, pixel_1: ptr<function, vec2<i32>>, displacement: ptr<function, vec4<f32>>) -> vec2<i32> {
    var size_1: vec2<i32>;
    var cell: i32;
    var tx: i32;
    var ty: i32;
    var t: vec2<i32>;
    var rg: vec2<f32>;
    var kx: i32;
    var ky: i32;
    var amplitude: i32;

    let _e35 = textureDimensions(tex, 0i);
    size_1 = vec2<i32>(_e35);
    let _e38 = (*displacement)[1u];
    cell = max(i32(_e38), 1i);
    let _e42 = (*pixel_1)[0u];
    let _e44 = cell;
    let _e47 = (*displacement)[2u];
    tx = ((max(_e42, 0i) / _e44) + max(i32(_e47), 0i));
    let _e52 = (*pixel_1)[1u];
    let _e54 = cell;
    let _e57 = (*displacement)[3u];
    ty = ((max(_e52, 0i) / _e54) + max(i32(_e57), 0i));
    let _e61 = tx;
    let _e62 = tx;
    let _e64 = size_1[0u];
    let _e67 = size_1[0u];
    let _e70 = ty;
    let _e71 = ty;
    let _e73 = size_1[1u];
    let _e76 = size_1[1u];
    t = vec2<i32>((_e61 - ((_e62 / _e64) * _e67)), (_e70 - ((_e71 / _e73) * _e76)));
    let _e80 = t;
    let _e81 = textureLoad(tex, _e80, 0i);
    rg = _e81.xy;
    let _e84 = rg[0u];
    kx = i32(round((_e84 * 255f)));
    let _e89 = rg[1u];
    ky = i32(round((_e89 * 255f)));
    let _e94 = (*displacement)[0u];
    amplitude = i32(_e94);
    let _e96 = kx;
    let _e97 = kx;
    let _e100 = amplitude;
    let _e103 = ky;
    let _e104 = ky;
    let _e107 = amplitude;
    return vec2<i32>(((((_e96 + _e97) - 255i) * _e100) / 255i), ((((_e103 + _e104) - 255i) * _e107) / 255i));
}

fn main_1() {
    var pixel_2: vec2<i32>;
    var offset: vec2<i32>;
    var param: vec2<i32>;
    var param_1: vec4<f32>;
    var mask_2: f32;
    var param_2: vec2<i32>;
    var param_3: vec2<i32>;
    var param_4: f32;
    var param_5: vec3<f32>;
    var param_6: vec3<f32>;
    var param_7: u32;
    var param_8: u32;

    let _e35 = gl_FragCoord_1;
    pixel_2 = vec2<i32>(_e35.xy);
    let _e38 = pixel_2;
    param = _e38;
    let _e40 = water.displacement;
    param_1 = _e40;
    let _e41 = water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(water_displacement_tex, (&param), (&param_1));
    offset = _e41;
    let _e42 = pixel_2;
    let _e43 = offset;
    let _e46 = frame.viewport;
    param_2 = (_e42 + _e43);
    param_3 = vec2<i32>(_e46.xy);
    let _e49 = water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(water_reflection_tex, (&param_2), (&param_3));
    mask_2 = _e49;
    let _e50 = mask_2;
    param_4 = _e50;
    let _e52 = water.water_color;
    param_5 = _e52.xyz;
    let _e55 = water.shadow_color;
    param_6 = _e55.xyz;
    let _e57 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b((&param_4), (&param_5), (&param_6));
    out_color = vec4<f32>(_e57.x, _e57.y, _e57.z, 1f);
    let _e64 = object.outline[0u];
    param_7 = _e64;
    let _e67 = object.outline[1u];
    param_8 = _e67;
    let _e68 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b((&param_7), (&param_8));
    out_id_width = _e68;
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> FragmentOutput {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e4 = out_color;
    let _e5 = out_id_width;
    return FragmentOutput(_e4, _e5);
}
