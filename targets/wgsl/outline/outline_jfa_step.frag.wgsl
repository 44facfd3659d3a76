struct OutlineCandidates {
    key: vec2<i32>,
    id: vec2<u32>,
    pos: vec2<u32>,
}

struct OutlineSearchUniforms {
    search: vec4<i32>,
}

struct OutlineUniforms {
    color: vec4<f32>,
}

@group(0) @binding(1) 
var outline_ids: texture_2d<u32>;
@group(0) @binding(3) 
var outline_prev: texture_2d<u32>;
var<private> gl_FragCoord_1: vec4<f32>;
@group(0) @binding(4) 
var<uniform> outline_search: OutlineSearchUniforms;
var<private> out_candidates: vec2<u32>;
@group(0) @binding(0) 
var<uniform> outline: OutlineUniforms;
@group(0) @binding(2) 
var outline_mask: texture_2d<f32>;

fn outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(ka: ptr<function, i32>, ia: ptr<function, u32>, pa: ptr<function, u32>, kb: ptr<function, i32>, ib: ptr<function, u32>, pb: ptr<function, u32>) -> bool {
    var phi_118_: bool;
    var phi_119_: bool;
    var phi_120_: bool;

    let _e29 = (*ka);
    let _e30 = (*kb);
    let _e31 = (_e29 < _e30);
    phi_120_ = _e31;
    if !(_e31) {
        let _e33 = (*ka);
        let _e34 = (*kb);
        let _e35 = (_e33 == _e34);
        phi_119_ = _e35;
        if _e35 {
            let _e36 = (*ia);
            let _e37 = (*ib);
            let _e38 = (_e36 < _e37);
            phi_118_ = _e38;
            if !(_e38) {
                let _e40 = (*ia);
                let _e41 = (*ib);
                let _e43 = (*pa);
                let _e44 = (*pb);
                phi_118_ = ((_e40 == _e41) && (_e43 < _e44));
            }
            let _e48 = phi_118_;
            phi_119_ = _e48;
        }
        let _e50 = phi_119_;
        phi_120_ = _e50;
    }
    let _e52 = phi_120_;
    return _e52;
}

fn outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(b: ptr<function, OutlineCandidates>, k: ptr<function, i32>, i: ptr<function, u32>, s: ptr<function, u32>) -> OutlineCandidates {
    var param: i32;
    var param_1: u32;
    var param_2: u32;
    var param_3: i32;
    var param_4: u32;
    var param_5: u32;
    var param_6: i32;
    var param_7: u32;
    var param_8: u32;
    var param_9: i32;
    var param_10: u32;
    var param_11: u32;
    var param_12: i32;
    var param_13: u32;
    var param_14: u32;
    var param_15: i32;
    var param_16: u32;
    var param_17: u32;
    var param_18: i32;
    var param_19: u32;
    var param_20: u32;
    var param_21: i32;
    var param_22: u32;
    var param_23: u32;
    var param_24: i32;
    var param_25: u32;
    var param_26: u32;
    var param_27: i32;
    var param_28: u32;
    var param_29: u32;
    var phi_134_: bool;
    var phi_170_: bool;

    let _e57 = (*i);
    let _e60 = (*b).id[0u];
    let _e61 = (_e57 == _e60);
    phi_134_ = _e61;
    if _e61 {
        let _e64 = (*b).pos[0u];
        phi_134_ = (_e64 != 4294967295u);
    }
    let _e67 = phi_134_;
    if _e67 {
        let _e68 = (*k);
        param = _e68;
        let _e69 = (*i);
        param_1 = _e69;
        let _e70 = (*s);
        param_2 = _e70;
        let _e73 = (*b).key[0u];
        param_3 = _e73;
        let _e76 = (*b).id[0u];
        param_4 = _e76;
        let _e79 = (*b).pos[0u];
        param_5 = _e79;
        let _e80 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param), (&param_1), (&param_2), (&param_3), (&param_4), (&param_5));
        if _e80 {
            let _e81 = (*k);
            (*b).key[0u] = _e81;
            let _e84 = (*s);
            (*b).pos[0u] = _e84;
        }
    } else {
        let _e87 = (*i);
        let _e90 = (*b).id[1u];
        let _e91 = (_e87 == _e90);
        phi_170_ = _e91;
        if _e91 {
            let _e94 = (*b).pos[1u];
            phi_170_ = (_e94 != 4294967295u);
        }
        let _e97 = phi_170_;
        if _e97 {
            let _e98 = (*k);
            param_6 = _e98;
            let _e99 = (*i);
            param_7 = _e99;
            let _e100 = (*s);
            param_8 = _e100;
            let _e103 = (*b).key[1u];
            param_9 = _e103;
            let _e106 = (*b).id[1u];
            param_10 = _e106;
            let _e109 = (*b).pos[1u];
            param_11 = _e109;
            let _e110 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_6), (&param_7), (&param_8), (&param_9), (&param_10), (&param_11));
            if _e110 {
                let _e111 = (*k);
                (*b).key[1u] = _e111;
                let _e114 = (*s);
                (*b).pos[1u] = _e114;
                let _e119 = (*b).key[1u];
                param_12 = _e119;
                let _e122 = (*b).id[1u];
                param_13 = _e122;
                let _e125 = (*b).pos[1u];
                param_14 = _e125;
                let _e128 = (*b).key[0u];
                param_15 = _e128;
                let _e131 = (*b).id[0u];
                param_16 = _e131;
                let _e134 = (*b).pos[0u];
                param_17 = _e134;
                let _e135 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_12), (&param_13), (&param_14), (&param_15), (&param_16), (&param_17));
                if _e135 {
                    let _e137 = (*b).key;
                    let _e140 = (*b).id;
                    let _e143 = (*b).pos;
                    (*b) = OutlineCandidates(_e137.yx, _e140.yx, _e143.yx);
                }
            }
        } else {
            let _e146 = (*k);
            param_18 = _e146;
            let _e147 = (*i);
            param_19 = _e147;
            let _e148 = (*s);
            param_20 = _e148;
            let _e151 = (*b).key[0u];
            param_21 = _e151;
            let _e154 = (*b).id[0u];
            param_22 = _e154;
            let _e157 = (*b).pos[0u];
            param_23 = _e157;
            let _e158 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_18), (&param_19), (&param_20), (&param_21), (&param_22), (&param_23));
            if _e158 {
                let _e159 = (*k);
                let _e162 = (*b).key[0u];
                let _e164 = (*i);
                let _e167 = (*b).id[0u];
                let _e169 = (*s);
                let _e172 = (*b).pos[0u];
                (*b) = OutlineCandidates(vec2<i32>(_e159, _e162), vec2<u32>(_e164, _e167), vec2<u32>(_e169, _e172));
            } else {
                let _e175 = (*k);
                param_24 = _e175;
                let _e176 = (*i);
                param_25 = _e176;
                let _e177 = (*s);
                param_26 = _e177;
                let _e180 = (*b).key[1u];
                param_27 = _e180;
                let _e183 = (*b).id[1u];
                param_28 = _e183;
                let _e186 = (*b).pos[1u];
                param_29 = _e186;
                let _e187 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_24), (&param_25), (&param_26), (&param_27), (&param_28), (&param_29));
                if _e187 {
                    let _e188 = (*k);
                    (*b).key[1u] = _e188;
                    let _e191 = (*i);
                    (*b).id[1u] = _e191;
                    let _e194 = (*s);
                    (*b).pos[1u] = _e194;
                }
            }
        }
    }
    let _e197 = (*b);
    return _e197;
}

fn outline_candidates_unpack_u0028_u1_u003b(s_1: ptr<function, u32>) -> vec2<i32> {
    let _e24 = (*s_1);
    let _e27 = (*s_1);
    return vec2<i32>(bitcast<i32>((_e24 & 65535u)), bitcast<i32>((_e27 >> bitcast<u32>(16i))));
}

fn outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(b_1: ptr<function, OutlineCandidates>, ids: texture_2d<u32>, p: ptr<function, vec2<i32>>, s_2: ptr<function, u32>, radius: ptr<function, i32>) -> OutlineCandidates {
    var q: vec2<i32>;
    var param_30: u32;
    var texel: vec2<u32>;
    var d: vec2<i32>;
    var w: i32;
    var param_31: OutlineCandidates;
    var param_32: i32;
    var param_33: u32;
    var param_34: u32;

    let _e37 = (*s_2);
    if (_e37 == 4294967295u) {
        let _e39 = (*b_1);
        return _e39;
    }
    let _e40 = (*s_2);
    param_30 = _e40;
    let _e41 = outline_candidates_unpack_u0028_u1_u003b((&param_30));
    q = _e41;
    let _e42 = q;
    let _e43 = textureLoad(ids, _e42, 0i);
    texel = _e43.xy;
    let _e46 = texel[0u];
    if (_e46 == 0u) {
        let _e48 = (*b_1);
        return _e48;
    }
    let _e49 = q;
    let _e50 = (*p);
    d = (_e49 - _e50);
    let _e53 = texel[1u];
    let _e55 = (*radius);
    w = min(bitcast<i32>(_e53), _e55);
    let _e58 = d[0u];
    let _e60 = d[0u];
    let _e63 = d[1u];
    let _e65 = d[1u];
    let _e68 = w;
    let _e69 = w;
    let _e72 = (*b_1);
    param_31 = _e72;
    param_32 = (((_e58 * _e60) + (_e63 * _e65)) - (_e68 * _e69));
    let _e74 = texel[0u];
    param_33 = _e74;
    let _e75 = (*s_2);
    param_34 = _e75;
    let _e76 = outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b((&param_31), (&param_32), (&param_33), (&param_34));
    return _e76;
}

fn outline_candidates_pack_u0028_vi2_u003b(q_1: ptr<function, vec2<i32>>) -> u32 {
    let _e25 = (*q_1)[0u];
    let _e28 = (*q_1)[1u];
    return (bitcast<u32>(_e25) | (bitcast<u32>(_e28) << bitcast<u32>(16i)));
}

fn outline_candidates_empty_u0028_() -> OutlineCandidates {
    return OutlineCandidates(vec2<i32>(2147483647i, 2147483647i), vec2<u32>(0u, 0u), vec2<u32>(4294967295u, 4294967295u));
}

fn outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(ids_1: texture_2d<u32>, prev: texture_2d<u32>, p_1: ptr<function, vec2<i32>>, step_: ptr<function, i32>, first: ptr<function, bool>, radius_1: ptr<function, i32>) -> OutlineCandidates {
    var size: vec2<i32>;
    var b_2: OutlineCandidates;
    var dy: i32;
    var dx: i32;
    var q_2: vec2<i32>;
    var param_35: vec2<i32>;
    var param_36: OutlineCandidates;
    var param_37: vec2<i32>;
    var param_38: u32;
    var param_39: i32;
    var s_3: vec2<u32>;
    var param_40: OutlineCandidates;
    var param_41: vec2<i32>;
    var param_42: u32;
    var param_43: i32;
    var param_44: OutlineCandidates;
    var param_45: vec2<i32>;
    var param_46: u32;
    var param_47: i32;
    var phi_389_: bool;

    let _e48 = textureDimensions(ids_1, 0i);
    size = vec2<i32>(_e48);
    let _e50 = outline_candidates_empty_u0028_();
    b_2 = _e50;
    dy = -1i;
    loop {
        let _e51 = dy;
        if (_e51 <= 1i) {
            dx = -1i;
            loop {
                let _e53 = dx;
                if (_e53 <= 1i) {
                    let _e55 = (*p_1);
                    let _e56 = dx;
                    let _e57 = dy;
                    let _e59 = (*step_);
                    q_2 = (_e55 + (vec2<i32>(_e56, _e57) * vec2(_e59)));
                    let _e63 = q_2;
                    let _e65 = any((_e63 < vec2<i32>(0i, 0i)));
                    phi_389_ = _e65;
                    if !(_e65) {
                        let _e67 = q_2;
                        let _e68 = size;
                        phi_389_ = any((_e67 >= _e68));
                    }
                    let _e72 = phi_389_;
                    if _e72 {
                        continue;
                    }
                    let _e73 = (*first);
                    if _e73 {
                        let _e74 = q_2;
                        param_35 = _e74;
                        let _e75 = outline_candidates_pack_u0028_vi2_u003b((&param_35));
                        let _e76 = b_2;
                        param_36 = _e76;
                        let _e77 = (*p_1);
                        param_37 = _e77;
                        param_38 = _e75;
                        let _e78 = (*radius_1);
                        param_39 = _e78;
                        let _e79 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b((&param_36), ids_1, (&param_37), (&param_38), (&param_39));
                        b_2 = _e79;
                    } else {
                        let _e80 = q_2;
                        let _e81 = textureLoad(prev, _e80, 0i);
                        s_3 = _e81.xy;
                        let _e83 = b_2;
                        param_40 = _e83;
                        let _e84 = (*p_1);
                        param_41 = _e84;
                        let _e86 = s_3[0u];
                        param_42 = _e86;
                        let _e87 = (*radius_1);
                        param_43 = _e87;
                        let _e88 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b((&param_40), ids_1, (&param_41), (&param_42), (&param_43));
                        b_2 = _e88;
                        let _e89 = b_2;
                        param_44 = _e89;
                        let _e90 = (*p_1);
                        param_45 = _e90;
                        let _e92 = s_3[1u];
                        param_46 = _e92;
                        let _e93 = (*radius_1);
                        param_47 = _e93;
                        let _e94 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b((&param_44), ids_1, (&param_45), (&param_46), (&param_47));
                        b_2 = _e94;
                    }
                    continue;
                } else {
                    break;
                }
                continuing {
                    let _e95 = dx;
                    dx = (_e95 + 1i);
                }
            }
            continue;
        } else {
            break;
        }
        continuing {
            let _e97 = dy;
            dy = (_e97 + 1i);
        }
    }
    let _e99 = b_2;
    return _e99;
}

fn main_1() {
    var b_3: OutlineCandidates;
    var param_48: vec2<i32>;
    var param_49: i32;
    var param_50: bool;
    var param_51: i32;

    let _e28 = gl_FragCoord_1;
    let _e33 = outline_search.search[1u];
    param_48 = vec2<i32>(_e28.xy);
    let _e37 = outline_search.search[0u];
    param_49 = _e37;
    param_50 = (_e33 != 0i);
    let _e40 = outline_search.search[2u];
    param_51 = _e40;
    let _e41 = outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(outline_ids, outline_prev, (&param_48), (&param_49), (&param_50), (&param_51));
    b_3 = _e41;
    let _e43 = b_3.pos;
    out_candidates = _e43;
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec2<u32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_candidates;
    return _e3;
}
