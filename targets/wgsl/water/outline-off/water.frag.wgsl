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
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;

fn water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b(mask: ptr<function, f32>, water_color: ptr<function, vec3<f32>>, shadow_color: ptr<function, vec3<f32>>) -> vec3<f32> {
    let _e24 = (*mask);
    let _e26 = (*shadow_color);
    let _e27 = (*water_color);
    return select(_e27, _e26, vec3((_e24 >= 0.5f)));
}

fn water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(mask_1: texture_2d<f32>, pixel: ptr<function, vec2<i32>>, viewport: ptr<function, vec2<i32>>) -> f32 {
    var size: vec2<i32>;
    var q: vec2<i32>;

    let _e26 = textureDimensions(mask_1, 0i);
    size = vec2<i32>(_e26);
    let _e28 = (*pixel);
    let _e29 = (*viewport);
    let _e33 = size;
    let _e35 = (*viewport);
    q = ((clamp(_e28, vec2<i32>(0i, 0i), (_e29 - vec2(1i))) * _e33) / max(_e35, vec2<i32>(1i, 1i)));
    let _e38 = q;
    let _e39 = size;
    let _e43 = textureLoad(mask_1, clamp(_e38, vec2<i32>(0i, 0i), (_e39 - vec2(1i))), 0i);
    return _e43.w;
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

    let _e33 = textureDimensions(tex, 0i);
    size_1 = vec2<i32>(_e33);
    let _e36 = (*displacement)[1u];
    cell = max(i32(_e36), 1i);
    let _e40 = (*pixel_1)[0u];
    let _e42 = cell;
    let _e45 = (*displacement)[2u];
    tx = ((max(_e40, 0i) / _e42) + max(i32(_e45), 0i));
    let _e50 = (*pixel_1)[1u];
    let _e52 = cell;
    let _e55 = (*displacement)[3u];
    ty = ((max(_e50, 0i) / _e52) + max(i32(_e55), 0i));
    let _e59 = tx;
    let _e60 = tx;
    let _e62 = size_1[0u];
    let _e65 = size_1[0u];
    let _e68 = ty;
    let _e69 = ty;
    let _e71 = size_1[1u];
    let _e74 = size_1[1u];
    t = vec2<i32>((_e59 - ((_e60 / _e62) * _e65)), (_e68 - ((_e69 / _e71) * _e74)));
    let _e78 = t;
    let _e79 = textureLoad(tex, _e78, 0i);
    rg = _e79.xy;
    let _e82 = rg[0u];
    kx = i32(round((_e82 * 255f)));
    let _e87 = rg[1u];
    ky = i32(round((_e87 * 255f)));
    let _e92 = (*displacement)[0u];
    amplitude = i32(_e92);
    let _e94 = kx;
    let _e95 = kx;
    let _e98 = amplitude;
    let _e101 = ky;
    let _e102 = ky;
    let _e105 = amplitude;
    return vec2<i32>(((((_e94 + _e95) - 255i) * _e98) / 255i), ((((_e101 + _e102) - 255i) * _e105) / 255i));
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

    let _e31 = gl_FragCoord_1;
    pixel_2 = vec2<i32>(_e31.xy);
    let _e34 = pixel_2;
    param = _e34;
    let _e36 = water.displacement;
    param_1 = _e36;
    let _e37 = water_displacement_px_u0028_t21_u003b_vi2_u003b_vf4_u003b(water_displacement_tex, (&param), (&param_1));
    offset = _e37;
    let _e38 = pixel_2;
    let _e39 = offset;
    let _e42 = frame.viewport;
    param_2 = (_e38 + _e39);
    param_3 = vec2<i32>(_e42.xy);
    let _e45 = water_mirror_mask_u0028_t21_u003b_vi2_u003b_vi2_u003b(water_reflection_tex, (&param_2), (&param_3));
    mask_2 = _e45;
    let _e46 = mask_2;
    param_4 = _e46;
    let _e48 = water.water_color;
    param_5 = _e48.xyz;
    let _e51 = water.shadow_color;
    param_6 = _e51.xyz;
    let _e53 = water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b((&param_4), (&param_5), (&param_6));
    out_color = vec4<f32>(_e53.x, _e53.y, _e53.z, 1f);
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec4<f32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_color;
    return _e3;
}
