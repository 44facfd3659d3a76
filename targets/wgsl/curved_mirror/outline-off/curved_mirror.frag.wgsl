struct ObjectUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    color: vec4<f32>,
    outline: vec4<u32>,
}

struct CurvedMirrorUniforms {
    reflect_view_proj: mat4x4<f32>,
    plane: vec4<f32>,
    highlight: vec4<f32>,
    surface: vec4<f32>,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    view: mat4x4<f32>,
    camera_pos: vec4<f32>,
    light_dir: vec4<f32>,
    light_color: vec4<f32>,
    viewport: vec4<f32>,
}

@group(1) @binding(2) 
var curved_reflection_tex: texture_2d<f32>;
@group(1) @binding(3) 
var curved_reflection_smp: sampler;
var<private> v_reflect_clip_1: vec4<f32>;
@group(1) @binding(0) 
var<uniform> object: ObjectUniforms;
@group(1) @binding(1) 
var<uniform> curved: CurvedMirrorUniforms;
var<private> v_normal_1: vec3<f32>;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
var<private> v_world_1: vec3<f32>;
@group(1) @binding(4) 
var curved_highlight_tex: texture_2d<f32>;
@group(1) @binding(5) 
var curved_highlight_smp: sampler;
var<private> out_color: vec4<f32>;

fn safe_normalize_u0028_vf3_u003b(v: ptr<function, vec3<f32>>) -> vec3<f32> {
    var len2_: f32;
    var local: vec3<f32>;

    let _e29 = (*v);
    let _e30 = (*v);
    len2_ = dot(_e29, _e30);
    let _e32 = len2_;
    if (_e32 > 0.00000000000000000001f) {
        let _e34 = (*v);
        let _e35 = len2_;
        local = (_e34 * inverseSqrt(_e35));
    } else {
        local = vec3<f32>(0f, 0f, 0f);
    }
    let _e38 = local;
    return _e38;
}

fn curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(normal: ptr<function, vec3<f32>>, to_eye: ptr<function, vec3<f32>>, offset: ptr<function, f32>) -> f32 {
    var n_dot_v: f32;
    var param: vec3<f32>;
    var param_1: vec3<f32>;

    let _e32 = (*normal);
    param = _e32;
    let _e33 = safe_normalize_u0028_vf3_u003b((&param));
    let _e34 = (*to_eye);
    param_1 = _e34;
    let _e35 = safe_normalize_u0028_vf3_u003b((&param_1));
    n_dot_v = dot(_e33, _e35);
    let _e37 = n_dot_v;
    let _e38 = (*offset);
    return clamp((_e37 + _e38), 0f, 1f);
}

fn projective_uv_safe_u0028_vf4_u003b(clip: ptr<function, vec4<f32>>) -> vec2<f32> {
    var w: f32;
    var local_1: f32;

    let _e30 = (*clip)[3u];
    if (_e30 >= 0f) {
        let _e33 = (*clip)[3u];
        local_1 = max(_e33, 0.000001f);
    } else {
        let _e36 = (*clip)[3u];
        local_1 = min(_e36, -0.000001f);
    }
    let _e38 = local_1;
    w = _e38;
    let _e39 = (*clip);
    let _e41 = w;
    return ((clamp((_e39.xy / vec2(_e41)), vec2<f32>(-1000000f, -1000000f), vec2<f32>(1000000f, 1000000f)) * 0.5f) + vec2(0.5f));
}

fn main_1() {
    var reflected: vec3<f32>;
    var param_2: vec4<f32>;
    var color: vec3<f32>;
    var t: f32;
    var param_3: vec3<f32>;
    var param_4: vec3<f32>;
    var param_5: f32;
    var highlight: f32;

    let _e34 = v_reflect_clip_1;
    param_2 = _e34;
    let _e35 = projective_uv_safe_u0028_vf4_u003b((&param_2));
    let _e36 = textureSample(curved_reflection_tex, curved_reflection_smp, _e35);
    reflected = _e36.xyz;
    let _e39 = object.color;
    let _e41 = reflected;
    let _e44 = curved.surface[0u];
    color = mix(_e39.xyz, _e41, vec3(_e44));
    let _e48 = frame.camera_pos;
    let _e50 = v_world_1;
    let _e52 = v_normal_1;
    param_3 = _e52;
    param_4 = (_e48.xyz - _e50);
    let _e55 = curved.highlight[3u];
    param_5 = _e55;
    let _e56 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b((&param_3), (&param_4), (&param_5));
    t = _e56;
    let _e57 = t;
    let _e59 = textureSample(curved_highlight_tex, curved_highlight_smp, vec2<f32>(_e57, 0.5f));
    highlight = _e59.x;
    let _e61 = color;
    let _e63 = curved.highlight;
    let _e65 = highlight;
    color = mix(_e61, _e63.xyz, vec3(_e65));
    let _e68 = color;
    out_color = vec4<f32>(_e68.x, _e68.y, _e68.z, 1f);
    return;
}

@fragment 
fn main(@location(0) v_reflect_clip: vec4<f32>, @location(2) v_normal: vec3<f32>, @location(1) v_world: vec3<f32>) -> @location(0) vec4<f32> {
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    let _e7 = out_color;
    return _e7;
}
