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

var<private> gl_FragCoord_1: vec4<f32>;
@group(0) @binding(1) 
var outline_ids: texture_2d<u32>;
@group(0) @binding(3) 
var outline_prev: texture_2d<u32>;
@group(0) @binding(4) 
var<uniform> outline_search: OutlineSearchUniforms;
var<private> out_mask: vec4<f32>;
@group(0) @binding(0) 
var<uniform> outline: OutlineUniforms;
@group(0) @binding(2) 
var outline_mask: texture_2d<f32>;

fn outline_candidates_coverage_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_u1_u003b(b: ptr<function, OutlineCandidates>, self_id: ptr<function, u32>) -> f32 {
    var k: i32;
    var local: i32;
    var s: u32;
    var local_1: u32;

    let _e34 = (*b).id[0u];
    let _e35 = (*self_id);
    if (_e34 != _e35) {
        let _e39 = (*b).key[0u];
        local = _e39;
    } else {
        let _e42 = (*b).key[1u];
        local = _e42;
    }
    let _e43 = local;
    k = _e43;
    let _e46 = (*b).id[0u];
    let _e47 = (*self_id);
    if (_e46 != _e47) {
        let _e51 = (*b).pos[0u];
        local_1 = _e51;
    } else {
        let _e54 = (*b).pos[1u];
        local_1 = _e54;
    }
    let _e55 = local_1;
    s = _e55;
    let _e56 = s;
    let _e58 = k;
    return select(0f, 1f, ((_e56 != 4294967295u) && (_e58 <= 0i)));
}

fn outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b(ka: ptr<function, i32>, ia: ptr<function, u32>, pa: ptr<function, u32>, kb: ptr<function, i32>, ib: ptr<function, u32>, pb: ptr<function, u32>) -> bool {
    var phi_124_: bool;
    var phi_125_: bool;
    var phi_126_: bool;

    let _e32 = (*ka);
    let _e33 = (*kb);
    let _e34 = (_e32 < _e33);
    phi_126_ = _e34;
    if !(_e34) {
        let _e36 = (*ka);
        let _e37 = (*kb);
        let _e38 = (_e36 == _e37);
        phi_125_ = _e38;
        if _e38 {
            let _e39 = (*ia);
            let _e40 = (*ib);
            let _e41 = (_e39 < _e40);
            phi_124_ = _e41;
            if !(_e41) {
                let _e43 = (*ia);
                let _e44 = (*ib);
                let _e46 = (*pa);
                let _e47 = (*pb);
                phi_124_ = ((_e43 == _e44) && (_e46 < _e47));
            }
            let _e51 = phi_124_;
            phi_125_ = _e51;
        }
        let _e53 = phi_125_;
        phi_126_ = _e53;
    }
    let _e55 = phi_126_;
    return _e55;
}

fn outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b(b_1: ptr<function, OutlineCandidates>, k_1: ptr<function, i32>, i: ptr<function, u32>, s_1: ptr<function, u32>) -> OutlineCandidates {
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
    var phi_140_: bool;
    var phi_176_: bool;

    let _e60 = (*i);
    let _e63 = (*b_1).id[0u];
    let _e64 = (_e60 == _e63);
    phi_140_ = _e64;
    if _e64 {
        let _e67 = (*b_1).pos[0u];
        phi_140_ = (_e67 != 4294967295u);
    }
    let _e70 = phi_140_;
    if _e70 {
        let _e71 = (*k_1);
        param = _e71;
        let _e72 = (*i);
        param_1 = _e72;
        let _e73 = (*s_1);
        param_2 = _e73;
        let _e76 = (*b_1).key[0u];
        param_3 = _e76;
        let _e79 = (*b_1).id[0u];
        param_4 = _e79;
        let _e82 = (*b_1).pos[0u];
        param_5 = _e82;
        let _e83 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param), (&param_1), (&param_2), (&param_3), (&param_4), (&param_5));
        if _e83 {
            let _e84 = (*k_1);
            (*b_1).key[0u] = _e84;
            let _e87 = (*s_1);
            (*b_1).pos[0u] = _e87;
        }
    } else {
        let _e90 = (*i);
        let _e93 = (*b_1).id[1u];
        let _e94 = (_e90 == _e93);
        phi_176_ = _e94;
        if _e94 {
            let _e97 = (*b_1).pos[1u];
            phi_176_ = (_e97 != 4294967295u);
        }
        let _e100 = phi_176_;
        if _e100 {
            let _e101 = (*k_1);
            param_6 = _e101;
            let _e102 = (*i);
            param_7 = _e102;
            let _e103 = (*s_1);
            param_8 = _e103;
            let _e106 = (*b_1).key[1u];
            param_9 = _e106;
            let _e109 = (*b_1).id[1u];
            param_10 = _e109;
            let _e112 = (*b_1).pos[1u];
            param_11 = _e112;
            let _e113 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_6), (&param_7), (&param_8), (&param_9), (&param_10), (&param_11));
            if _e113 {
                let _e114 = (*k_1);
                (*b_1).key[1u] = _e114;
                let _e117 = (*s_1);
                (*b_1).pos[1u] = _e117;
                let _e122 = (*b_1).key[1u];
                param_12 = _e122;
                let _e125 = (*b_1).id[1u];
                param_13 = _e125;
                let _e128 = (*b_1).pos[1u];
                param_14 = _e128;
                let _e131 = (*b_1).key[0u];
                param_15 = _e131;
                let _e134 = (*b_1).id[0u];
                param_16 = _e134;
                let _e137 = (*b_1).pos[0u];
                param_17 = _e137;
                let _e138 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_12), (&param_13), (&param_14), (&param_15), (&param_16), (&param_17));
                if _e138 {
                    let _e140 = (*b_1).key;
                    let _e143 = (*b_1).id;
                    let _e146 = (*b_1).pos;
                    (*b_1) = OutlineCandidates(_e140.yx, _e143.yx, _e146.yx);
                }
            }
        } else {
            let _e149 = (*k_1);
            param_18 = _e149;
            let _e150 = (*i);
            param_19 = _e150;
            let _e151 = (*s_1);
            param_20 = _e151;
            let _e154 = (*b_1).key[0u];
            param_21 = _e154;
            let _e157 = (*b_1).id[0u];
            param_22 = _e157;
            let _e160 = (*b_1).pos[0u];
            param_23 = _e160;
            let _e161 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_18), (&param_19), (&param_20), (&param_21), (&param_22), (&param_23));
            if _e161 {
                let _e162 = (*k_1);
                let _e165 = (*b_1).key[0u];
                let _e167 = (*i);
                let _e170 = (*b_1).id[0u];
                let _e172 = (*s_1);
                let _e175 = (*b_1).pos[0u];
                (*b_1) = OutlineCandidates(vec2<i32>(_e162, _e165), vec2<u32>(_e167, _e170), vec2<u32>(_e172, _e175));
            } else {
                let _e178 = (*k_1);
                param_24 = _e178;
                let _e179 = (*i);
                param_25 = _e179;
                let _e180 = (*s_1);
                param_26 = _e180;
                let _e183 = (*b_1).key[1u];
                param_27 = _e183;
                let _e186 = (*b_1).id[1u];
                param_28 = _e186;
                let _e189 = (*b_1).pos[1u];
                param_29 = _e189;
                let _e190 = outline_candidates_before_u0028_i1_u003b_u1_u003b_u1_u003b_i1_u003b_u1_u003b_u1_u003b((&param_24), (&param_25), (&param_26), (&param_27), (&param_28), (&param_29));
                if _e190 {
                    let _e191 = (*k_1);
                    (*b_1).key[1u] = _e191;
                    let _e194 = (*i);
                    (*b_1).id[1u] = _e194;
                    let _e197 = (*s_1);
                    (*b_1).pos[1u] = _e197;
                }
            }
        }
    }
    let _e200 = (*b_1);
    return _e200;
}

fn outline_candidates_unpack_u0028_u1_u003b(s_2: ptr<function, u32>) -> vec2<i32> {
    let _e27 = (*s_2);
    let _e30 = (*s_2);
    return vec2<i32>(bitcast<i32>((_e27 & 65535u)), bitcast<i32>((_e30 >> bitcast<u32>(16i))));
}

fn outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b(b_2: ptr<function, OutlineCandidates>, ids: texture_2d<u32>, p: ptr<function, vec2<i32>>, s_3: ptr<function, u32>, radius: ptr<function, i32>) -> OutlineCandidates {
    var q: vec2<i32>;
    var param_30: u32;
    var texel: vec2<u32>;
    var d: vec2<i32>;
    var w: i32;
    var param_31: OutlineCandidates;
    var param_32: i32;
    var param_33: u32;
    var param_34: u32;

    let _e40 = (*s_3);
    if (_e40 == 4294967295u) {
        let _e42 = (*b_2);
        return _e42;
    }
    let _e43 = (*s_3);
    param_30 = _e43;
    let _e44 = outline_candidates_unpack_u0028_u1_u003b((&param_30));
    q = _e44;
    let _e45 = q;
    let _e46 = textureLoad(ids, _e45, 0i);
    texel = _e46.xy;
    let _e49 = texel[0u];
    if (_e49 == 0u) {
        let _e51 = (*b_2);
        return _e51;
    }
    let _e52 = q;
    let _e53 = (*p);
    d = (_e52 - _e53);
    let _e56 = texel[1u];
    let _e58 = (*radius);
    w = min(bitcast<i32>(_e56), _e58);
    let _e61 = d[0u];
    let _e63 = d[0u];
    let _e66 = d[1u];
    let _e68 = d[1u];
    let _e71 = w;
    let _e72 = w;
    let _e75 = (*b_2);
    param_31 = _e75;
    param_32 = (((_e61 * _e63) + (_e66 * _e68)) - (_e71 * _e72));
    let _e77 = texel[0u];
    param_33 = _e77;
    let _e78 = (*s_3);
    param_34 = _e78;
    let _e79 = outline_candidates_insert_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_i1_u003b_u1_u003b_u1_u003b((&param_31), (&param_32), (&param_33), (&param_34));
    return _e79;
}

fn outline_candidates_pack_u0028_vi2_u003b(q_1: ptr<function, vec2<i32>>) -> u32 {
    let _e28 = (*q_1)[0u];
    let _e31 = (*q_1)[1u];
    return (bitcast<u32>(_e28) | (bitcast<u32>(_e31) << bitcast<u32>(16i)));
}

fn outline_candidates_empty_u0028_() -> OutlineCandidates {
    return OutlineCandidates(vec2<i32>(2147483647i, 2147483647i), vec2<u32>(0u, 0u), vec2<u32>(4294967295u, 4294967295u));
}

fn outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(ids_1: texture_2d<u32>, prev: texture_2d<u32>, p_1: ptr<function, vec2<i32>>, step_: ptr<function, i32>, first: ptr<function, bool>, radius_1: ptr<function, i32>) -> OutlineCandidates {
    var size: vec2<i32>;
    var b_3: OutlineCandidates;
    var dy: i32;
    var dx: i32;
    var q_2: vec2<i32>;
    var param_35: vec2<i32>;
    var param_36: OutlineCandidates;
    var param_37: vec2<i32>;
    var param_38: u32;
    var param_39: i32;
    var s_4: vec2<u32>;
    var param_40: OutlineCandidates;
    var param_41: vec2<i32>;
    var param_42: u32;
    var param_43: i32;
    var param_44: OutlineCandidates;
    var param_45: vec2<i32>;
    var param_46: u32;
    var param_47: i32;
    var phi_433_: bool;

    let _e51 = textureDimensions(ids_1, 0i);
    size = vec2<i32>(_e51);
    let _e53 = outline_candidates_empty_u0028_();
    b_3 = _e53;
    dy = -1i;
    loop {
        let _e54 = dy;
        if (_e54 <= 1i) {
            dx = -1i;
            loop {
                let _e56 = dx;
                if (_e56 <= 1i) {
                    let _e58 = (*p_1);
                    let _e59 = dx;
                    let _e60 = dy;
                    let _e62 = (*step_);
                    q_2 = (_e58 + (vec2<i32>(_e59, _e60) * vec2(_e62)));
                    let _e66 = q_2;
                    let _e68 = any((_e66 < vec2<i32>(0i, 0i)));
                    phi_433_ = _e68;
                    if !(_e68) {
                        let _e70 = q_2;
                        let _e71 = size;
                        phi_433_ = any((_e70 >= _e71));
                    }
                    let _e75 = phi_433_;
                    if _e75 {
                        continue;
                    }
                    let _e76 = (*first);
                    if _e76 {
                        let _e77 = q_2;
                        param_35 = _e77;
                        let _e78 = outline_candidates_pack_u0028_vi2_u003b((&param_35));
                        let _e79 = b_3;
                        param_36 = _e79;
                        let _e80 = (*p_1);
                        param_37 = _e80;
                        param_38 = _e78;
                        let _e81 = (*radius_1);
                        param_39 = _e81;
                        let _e82 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b((&param_36), ids_1, (&param_37), (&param_38), (&param_39));
                        b_3 = _e82;
                    } else {
                        let _e83 = q_2;
                        let _e84 = textureLoad(prev, _e83, 0i);
                        s_4 = _e84.xy;
                        let _e86 = b_3;
                        param_40 = _e86;
                        let _e87 = (*p_1);
                        param_41 = _e87;
                        let _e89 = s_4[0u];
                        param_42 = _e89;
                        let _e90 = (*radius_1);
                        param_43 = _e90;
                        let _e91 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b((&param_40), ids_1, (&param_41), (&param_42), (&param_43));
                        b_3 = _e91;
                        let _e92 = b_3;
                        param_44 = _e92;
                        let _e93 = (*p_1);
                        param_45 = _e93;
                        let _e95 = s_4[1u];
                        param_46 = _e95;
                        let _e96 = (*radius_1);
                        param_47 = _e96;
                        let _e97 = outline_jfa_consider_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_ut21_u003b_vi2_u003b_u1_u003b_i1_u003b((&param_44), ids_1, (&param_45), (&param_46), (&param_47));
                        b_3 = _e97;
                    }
                    continue;
                } else {
                    break;
                }
                continuing {
                    let _e98 = dx;
                    dx = (_e98 + 1i);
                }
            }
            continue;
        } else {
            break;
        }
        continuing {
            let _e100 = dy;
            dy = (_e100 + 1i);
        }
    }
    let _e102 = b_3;
    return _e102;
}

fn main_1() {
    var p_2: vec2<i32>;
    var b_4: OutlineCandidates;
    var param_48: vec2<i32>;
    var param_49: i32;
    var param_50: bool;
    var param_51: i32;
    var cover: f32;
    var param_52: OutlineCandidates;
    var param_53: u32;

    let _e35 = gl_FragCoord_1;
    p_2 = vec2<i32>(_e35.xy);
    let _e40 = outline_search.search[1u];
    let _e42 = p_2;
    param_48 = _e42;
    let _e45 = outline_search.search[0u];
    param_49 = _e45;
    param_50 = (_e40 != 0i);
    let _e48 = outline_search.search[2u];
    param_51 = _e48;
    let _e49 = outline_jfa_step_u0028_ut21_u003b_ut21_u003b_vi2_u003b_i1_u003b_b1_u003b_i1_u003b(outline_ids, outline_prev, (&param_48), (&param_49), (&param_50), (&param_51));
    b_4 = _e49;
    let _e50 = p_2;
    let _e51 = textureLoad(outline_ids, _e50, 0i);
    let _e52 = b_4;
    param_52 = _e52;
    param_53 = _e51.x;
    let _e54 = outline_candidates_coverage_u0028_struct_u002d_OutlineCandidates_u002d_vi2_u002d_vu2_u002d_vu21_u003b_u1_u003b((&param_52), (&param_53));
    cover = _e54;
    let _e56 = outline.color;
    let _e57 = _e56.xyz;
    let _e58 = cover;
    let _e61 = outline.color[3u];
    out_mask = vec4<f32>(_e57.x, _e57.y, _e57.z, (_e58 * _e61));
    return;
}

@fragment 
fn main(@builtin(position) gl_FragCoord: vec4<f32>) -> @location(0) vec4<f32> {
    gl_FragCoord_1 = gl_FragCoord;
    main_1();
    let _e3 = out_mask;
    return _e3;
}
