struct OutlineUniforms {
    color: vec4<f32>,
}

@group(0) @binding(1) 
var outline_ids: texture_2d<u32>;
var<private> gl_FragCoord_1: vec4<f32>;
var<private> out_mask: vec4<f32>;
@group(0) @binding(0) 
var<uniform> outline: OutlineUniforms;
@group(0) @binding(2) 
var outline_mask: texture_2d<f32>;

fn outline_coverage_u0028_ut21_u003b_vi2_u003b(ids: texture_2d<u32>, p: ptr<function, vec2<i32>>) -> f32 {
    var last: vec2<i32>;
    var self_id: u32;
    var cover: f32;
    var dy: i32;
    var dx: i32;
    var q: vec2<i32>;
    var texel: vec2<u32>;
    var width: i32;
    var phi_87_: bool;
    var phi_101_: bool;

    let _e26 = textureDimensions(ids, 0i);
    last = (vec2<i32>(_e26) - vec2<i32>(1i, 1i));
    let _e29 = (*p);
    let _e30 = textureLoad(ids, _e29, 0i);
    self_id = _e30.x;
    cover = 0f;
    dy = -32i;
    loop {
        let _e32 = dy;
        if (_e32 <= 32i) {
            dx = -32i;
            loop {
                let _e34 = dx;
                if (_e34 <= 32i) {
                    let _e36 = (*p);
                    let _e37 = dx;
                    let _e38 = dy;
                    let _e41 = last;
                    q = clamp((_e36 + vec2<i32>(_e37, _e38)), vec2<i32>(0i, 0i), _e41);
                    let _e43 = q;
                    let _e44 = textureLoad(ids, _e43, 0i);
                    texel = _e44.xy;
                    let _e47 = texel[1u];
                    width = min(bitcast<i32>(_e47), 32i);
                    let _e51 = texel[0u];
                    let _e52 = self_id;
                    let _e53 = (_e51 != _e52);
                    phi_87_ = _e53;
                    if _e53 {
                        let _e55 = texel[0u];
                        phi_87_ = (_e55 != 0u);
                    }
                    let _e58 = phi_87_;
                    phi_101_ = _e58;
                    if _e58 {
                        let _e59 = dx;
                        let _e60 = dx;
                        let _e62 = dy;
                        let _e63 = dy;
                        let _e66 = width;
                        let _e67 = width;
                        phi_101_ = (((_e59 * _e60) + (_e62 * _e63)) <= (_e66 * _e67));
                    }
                    let _e71 = phi_101_;
                    if _e71 {
                        cover = 1f;
                    }
                    continue;
                } else {
                    break;
                }
                continuing {
                    let _e72 = dx;
                    dx = (_e72 + 1i);
                }
            }
            continue;
        } else {
            break;
        }
        continuing {
            let _e74 = dy;
            dy = (_e74 + 1i);
        }
    }
    let _e76 = cover;
    return _e76;
}

fn main_1() {
    var cover_1: f32;
    var param: vec2<i32>;

    let _e18 = gl_FragCoord_1;
    param = vec2<i32>(_e18.xy);
    let _e21 = outline_coverage_u0028_ut21_u003b_vi2_u003b(outline_ids, (&param));
    cover_1 = _e21;
    let _e23 = outline.color;
    let _e24 = _e23.xyz;
    let _e25 = cover_1;
    let _e28 = outline.color[3u];
    out_mask = vec4<f32>(_e24.x, _e24.y, _e24.z, (_e25 * _e28));
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec4<f32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_mask;
    return _e3;
}
