struct OutlineUniforms {
    color: vec4<f32>,
}

struct OutlineSearchUniforms {
    search: vec4<i32>,
}

@group(0) @binding(1) 
var outline_ids: texture_2d<u32>;
@group(0) @binding(3) 
var outline_prev: texture_2d<u32>;
var<private> gl_FragCoord_1: vec4<f32>;
var<private> out_mask: vec4<f32>;
@group(0) @binding(0) 
var<uniform> outline: OutlineUniforms;
@group(0) @binding(2) 
var outline_mask: texture_2d<f32>;
@group(0) @binding(4) 
var<uniform> outline_search: OutlineSearchUniforms;

fn outline_separable_column_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b(ids: texture_2d<u32>, rows: texture_2d<u32>, p: ptr<function, vec2<i32>>, radius: ptr<function, i32>) -> f32 {
    var self_id: u32;
    var last: i32;
    var cover: f32;
    var dy: i32;
    var y: i32;
    var c: vec2<u32>;
    var pick: u32;
    var local: u32;
    var phi_90_: bool;
    var phi_108_: bool;
    var phi_119_: bool;

    let _e30 = (*p);
    let _e31 = textureLoad(ids, _e30, 0i);
    self_id = (_e31.x & 2097151u);
    let _e34 = textureDimensions(rows, 0i);
    last = (vec2<i32>(_e34).y - 1i);
    cover = 0f;
    let _e38 = (*radius);
    dy = -(_e38);
    loop {
        let _e40 = dy;
        let _e41 = (*radius);
        if (_e40 <= _e41) {
            let _e44 = (*p)[1u];
            let _e45 = dy;
            y = (_e44 + _e45);
            let _e47 = y;
            let _e49 = y;
            let _e50 = last;
            if ((_e47 < 0i) || (_e49 > _e50)) {
                continue;
            }
            let _e54 = (*p)[0u];
            let _e55 = y;
            let _e57 = textureLoad(rows, vec2<i32>(_e54, _e55), 0i);
            c = _e57.xy;
            let _e60 = c[0u];
            let _e61 = (_e60 != 4294967295u);
            phi_90_ = _e61;
            if _e61 {
                let _e63 = c[0u];
                let _e65 = self_id;
                phi_90_ = ((_e63 & 2097151u) != _e65);
            }
            let _e68 = phi_90_;
            if _e68 {
                let _e70 = c[0u];
                local = _e70;
            } else {
                let _e72 = c[1u];
                local = _e72;
            }
            let _e73 = local;
            pick = _e73;
            let _e74 = pick;
            let _e75 = (_e74 != 4294967295u);
            phi_108_ = _e75;
            if _e75 {
                let _e76 = pick;
                let _e78 = self_id;
                phi_108_ = ((_e76 & 2097151u) != _e78);
            }
            let _e81 = phi_108_;
            phi_119_ = _e81;
            if _e81 {
                let _e82 = dy;
                let _e83 = dy;
                let _e85 = pick;
                phi_119_ = ((_e82 * _e83) <= bitcast<i32>((_e85 >> bitcast<u32>(21u))));
            }
            let _e91 = phi_119_;
            if _e91 {
                cover = 1f;
            }
            continue;
        } else {
            break;
        }
        continuing {
            let _e92 = dy;
            dy = (_e92 + 1i);
        }
    }
    let _e94 = cover;
    return _e94;
}

fn main_1() {
    var cover_1: f32;
    var param: vec2<i32>;
    var param_1: i32;

    let _e21 = gl_FragCoord_1;
    param = vec2<i32>(_e21.xy);
    param_1 = 16i;
    let _e24 = outline_separable_column_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b(outline_ids, outline_prev, (&param), (&param_1));
    cover_1 = _e24;
    let _e26 = outline.color;
    let _e27 = _e26.xyz;
    let _e28 = cover_1;
    let _e31 = outline.color[3u];
    out_mask = vec4<f32>(_e27.x, _e27.y, _e27.z, (_e28 * _e31));
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec4<f32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_mask;
    return _e3;
}
