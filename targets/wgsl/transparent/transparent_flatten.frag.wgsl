struct TransparentUniforms {
    inv_view_proj: mat4x4<f32>,
    center: vec4<f32>,
    axis_u: vec4<f32>,
    axis_v: vec4<f32>,
    highlight: vec4<f32>,
    flatten: vec4<f32>,
    fade: vec4<f32>,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

var<private> gl_FragCoord_1: vec4<f32>;
@group(1) @binding(2) 
var transparent_depth_tex: texture_2d<f32>;
@group(1) @binding(1) 
var<uniform> transparent: TransparentUniforms;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> out_color: vec4<f32>;
@group(1) @binding(4) 
var transparent_streak_tex: texture_2d<f32>;
@group(1) @binding(5) 
var transparent_streak_smp: sampler;

fn transparent_screen_tone_u0028_vi2_u003b(pixel: ptr<function, vec2<i32>>) -> f32 {
    var x: i32;
    var y: i32;
    var xy: i32;
    var b: i32;

    let _e29 = (*pixel)[0u];
    x = (_e29 & 3i);
    let _e32 = (*pixel)[1u];
    y = (_e32 & 3i);
    let _e34 = x;
    let _e35 = y;
    xy = (_e34 ^ _e35);
    let _e37 = xy;
    let _e41 = y;
    let _e46 = xy;
    let _e51 = y;
    b = (((((_e37 & 1i) << bitcast<u32>(3i)) | ((_e41 & 1i) << bitcast<u32>(2i))) | ((_e46 & 2i) >> bitcast<u32>(0i))) | ((_e51 & 2i) >> bitcast<u32>(1i)));
    let _e56 = b;
    return ((f32(_e56) + 0.5f) / 16f);
}

fn transparent_flatten_weight_u0028_mf44_u003b_vf3_u003b_vf2_u003b_f1_u003b_vf2_u003b(inv_view_proj: ptr<function, mat4x4<f32>>, eye: ptr<function, vec3<f32>>, uv: ptr<function, vec2<f32>>, depth: ptr<function, f32>, fade: ptr<function, vec2<f32>>) -> f32 {
    var p: vec4<f32>;
    var d: f32;
    var span: f32;

    let _e31 = (*inv_view_proj);
    let _e32 = (*uv);
    let _e35 = ((_e32 * 2f) - vec2(1f));
    let _e36 = (*depth);
    p = (_e31 * vec4<f32>(_e35.x, _e35.y, _e36, 1f));
    let _e42 = p[3u];
    if !((abs(_e42) > 0.000000000000000000000000000001f)) {
        return 1f;
    }
    let _e46 = p;
    let _e49 = p[3u];
    let _e52 = (*eye);
    d = length(((_e46.xyz / vec3(_e49)) - _e52));
    let _e56 = (*fade)[1u];
    let _e58 = (*fade)[0u];
    span = (_e56 - _e58);
    let _e60 = span;
    if !((_e60 > 0f)) {
        let _e63 = d;
        let _e65 = (*fade)[0u];
        return select(0f, 1f, (_e63 >= _e65));
    }
    let _e68 = d;
    let _e70 = (*fade)[0u];
    let _e72 = span;
    return clamp(((_e68 - _e70) / _e72), 0f, 1f);
}

fn main_1() {
    var pixel_1: vec2<i32>;
    var behind: f32;
    var weight: f32;
    var param: mat4x4<f32>;
    var param_1: vec3<f32>;
    var param_2: vec2<f32>;
    var param_3: f32;
    var param_4: vec2<f32>;
    var param_5: vec2<i32>;

    let _e32 = gl_FragCoord_1;
    pixel_1 = vec2<i32>(_e32.xy);
    let _e35 = pixel_1;
    let _e36 = textureLoad(transparent_depth_tex, _e35, 0i);
    behind = _e36.x;
    let _e38 = behind;
    let _e40 = gl_FragCoord_1[2u];
    let _e42 = behind;
    if !(((_e38 > _e40) && (_e42 < 1f))) {
        discard;
    }
    let _e46 = gl_FragCoord_1;
    let _e49 = frame.viewport;
    let _e53 = transparent.inv_view_proj;
    param = _e53;
    let _e55 = frame.camera_pos;
    param_1 = _e55.xyz;
    param_2 = (_e46.xy * _e49.zw);
    let _e57 = behind;
    param_3 = _e57;
    let _e59 = transparent.fade;
    param_4 = _e59.xy;
    let _e61 = transparent_flatten_weight_u0028_mf44_u003b_vf3_u003b_vf2_u003b_f1_u003b_vf2_u003b((&param), (&param_1), (&param_2), (&param_3), (&param_4));
    weight = _e61;
    let _e62 = weight;
    let _e63 = pixel_1;
    param_5 = _e63;
    let _e64 = transparent_screen_tone_u0028_vi2_u003b((&param_5));
    if !((_e62 > _e64)) {
        discard;
    }
    let _e68 = transparent.flatten;
    let _e69 = _e68.xyz;
    out_color = vec4<f32>(_e69.x, _e69.y, _e69.z, 1f);
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec4<f32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_color;
    return _e3;
}
