struct OutlineUniforms {
    color: vec4<f32>,
}

struct OutlineSearchUniforms {
    search: vec4<i32>,
}

var<private> out_candidates: vec2<u32>;
@group(0) @binding(1) 
var outline_ids: texture_2d<u32>;
var<private> gl_FragCoord_1: vec4<f32>;
@group(0) @binding(0) 
var<uniform> outline: OutlineUniforms;
@group(0) @binding(2) 
var outline_mask: texture_2d<f32>;
@group(0) @binding(3) 
var outline_prev: texture_2d<u32>;
@group(0) @binding(4) 
var<uniform> outline_search: OutlineSearchUniforms;

fn outline_separable_pack_u0028_i1_u003b_u1_u003b(key: ptr<function, i32>, id: ptr<function, u32>) -> u32 {
    var local: u32;

    let _e20 = (*id);
    if (_e20 == 0u) {
        local = 4294967295u;
    } else {
        let _e22 = (*key);
        let _e27 = (*id);
        local = ((bitcast<u32>(-(_e22)) << bitcast<u32>(21u)) | (_e27 & 2097151u));
    }
    let _e30 = local;
    return _e30;
}

fn outline_separable_insert_u0028_vi2_u003b_vu2_u003b_i1_u003b_u1_u003b(key_1: ptr<function, vec2<i32>>, id_1: ptr<function, vec2<u32>>, k: ptr<function, i32>, i: ptr<function, u32>) {
    let _e21 = (*i);
    let _e23 = (*id_1)[0u];
    if (_e21 == _e23) {
        let _e26 = (*key_1)[0u];
        let _e27 = (*k);
        (*key_1)[0u] = min(_e26, _e27);
    } else {
        let _e30 = (*k);
        let _e32 = (*key_1)[0u];
        if (_e30 < _e32) {
            let _e34 = (*k);
            let _e36 = (*key_1)[0u];
            (*key_1) = vec2<i32>(_e34, _e36);
            let _e38 = (*i);
            let _e40 = (*id_1)[0u];
            (*id_1) = vec2<u32>(_e38, _e40);
        } else {
            let _e42 = (*i);
            let _e44 = (*id_1)[1u];
            if (_e42 == _e44) {
                let _e47 = (*key_1)[1u];
                let _e48 = (*k);
                (*key_1)[1u] = min(_e47, _e48);
            } else {
                let _e51 = (*k);
                let _e53 = (*key_1)[1u];
                if (_e51 < _e53) {
                    let _e55 = (*k);
                    (*key_1)[1u] = _e55;
                    let _e57 = (*i);
                    (*id_1)[1u] = _e57;
                }
            }
        }
    }
    return;
}

fn outline_separable_row_u0028_ut21_u003b_vi2_u003b_i1_u003b(ids: texture_2d<u32>, p: ptr<function, vec2<i32>>, radius: ptr<function, i32>) -> vec2<u32> {
    var last: i32;
    var key_2: vec2<i32>;
    var id_2: vec2<u32>;
    var dx: i32;
    var x: i32;
    var texel: vec2<u32>;
    var w: i32;
    var k_1: i32;
    var param: vec2<i32>;
    var param_1: vec2<u32>;
    var param_2: i32;
    var param_3: u32;
    var param_4: i32;
    var param_5: u32;
    var param_6: i32;
    var param_7: u32;

    let _e36 = textureDimensions(ids, 0i);
    last = (vec2<i32>(_e36).x - 1i);
    key_2 = vec2<i32>(1i, 1i);
    id_2 = vec2<u32>(0u, 0u);
    let _e40 = (*radius);
    dx = -(_e40);
    loop {
        let _e42 = dx;
        let _e43 = (*radius);
        if (_e42 <= _e43) {
            let _e46 = (*p)[0u];
            let _e47 = dx;
            x = (_e46 + _e47);
            let _e49 = x;
            let _e51 = x;
            let _e52 = last;
            if ((_e49 < 0i) || (_e51 > _e52)) {
                continue;
            }
            let _e55 = x;
            let _e57 = (*p)[1u];
            let _e59 = textureLoad(ids, vec2<i32>(_e55, _e57), 0i);
            texel = _e59.xy;
            let _e62 = texel[1u];
            let _e64 = (*radius);
            w = min(bitcast<i32>(_e62), _e64);
            let _e66 = dx;
            let _e67 = dx;
            let _e69 = w;
            let _e70 = w;
            k_1 = ((_e66 * _e67) - (_e69 * _e70));
            let _e74 = texel[0u];
            let _e76 = k_1;
            if ((_e74 != 0u) && (_e76 <= 0i)) {
                let _e79 = key_2;
                param = _e79;
                let _e80 = id_2;
                param_1 = _e80;
                let _e81 = k_1;
                param_2 = _e81;
                let _e83 = texel[0u];
                param_3 = _e83;
                outline_separable_insert_u0028_vi2_u003b_vu2_u003b_i1_u003b_u1_u003b((&param), (&param_1), (&param_2), (&param_3));
                let _e84 = param;
                key_2 = _e84;
                let _e85 = param_1;
                id_2 = _e85;
            }
            continue;
        } else {
            break;
        }
        continuing {
            let _e86 = dx;
            dx = (_e86 + 1i);
        }
    }
    let _e89 = key_2[0u];
    param_4 = _e89;
    let _e91 = id_2[0u];
    param_5 = _e91;
    let _e92 = outline_separable_pack_u0028_i1_u003b_u1_u003b((&param_4), (&param_5));
    let _e94 = key_2[1u];
    param_6 = _e94;
    let _e96 = id_2[1u];
    param_7 = _e96;
    let _e97 = outline_separable_pack_u0028_i1_u003b_u1_u003b((&param_6), (&param_7));
    return vec2<u32>(_e92, _e97);
}

fn main_1() {
    var param_8: vec2<i32>;
    var param_9: i32;

    let _e19 = gl_FragCoord_1;
    param_8 = vec2<i32>(_e19.xy);
    param_9 = 32i;
    let _e22 = outline_separable_row_u0028_ut21_u003b_vi2_u003b_i1_u003b(outline_ids, (&param_8), (&param_9));
    out_candidates = _e22;
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec2<u32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_candidates;
    return _e3;
}
