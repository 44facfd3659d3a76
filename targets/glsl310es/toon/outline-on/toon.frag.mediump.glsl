#version 310 es

precision highp float;
precision highp int;

struct FrameUniforms {
    mat4x4 view_proj;
    mat4x4 view;
    vec4 camera_pos;
    vec4 light_dir;
    vec4 light_color;
    vec4 viewport;
};
struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
};
struct FragmentOutput {
    vec4 member;
    uvec2 member_1;
};
uniform highp sampler2D _group_1_binding_1_fs;

vec3 v_normal_1 = vec3(0.0);

layout(std140) uniform FrameUniforms_block_0Fragment { FrameUniforms _group_0_binding_0_fs; };

vec4 out_color = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_1Fragment { ObjectUniforms _group_1_binding_0_fs; };

uvec2 out_id_width = uvec2(0u);

layout(location = 0) smooth in vec3 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e17 = object_id;
    uint _e18 = width_px;
    return uvec2(_e17, _e18);
}

mediump vec3 toon_ramp_u0028_vf3_u003b_vf3_u003b(inout mediump vec3 n, inout mediump vec3 l) {
    mediump float u = 0.0;
    mediump vec3 _e18 = n;
    mediump vec3 _e19 = l;
    u = clamp(dot(_e18, _e19), 0.0, 1.0);
    mediump float _e22 = u;
    mediump vec4 _e24 = texture(_group_1_binding_1_fs, vec2(vec2(_e22, 0.5)));
    return _e24.xyz;
}

void main_1() {
    vec3 shade = vec3(0.0);
    vec3 param = vec3(0.0);
    vec3 param_1 = vec3(0.0);
    uint param_2 = 0u;
    uint param_3 = 0u;
    vec3 _e20 = v_normal_1;
    param = normalize(_e20);
    vec4 _e23 = _group_0_binding_0_fs.light_dir;
    param_1 = _e23.xyz;
    vec3 _e25 = toon_ramp_u0028_vf3_u003b_vf3_u003b(param, param_1);
    shade = _e25;
    vec4 _e27 = _group_1_binding_0_fs.color;
    vec4 _e30 = _group_0_binding_0_fs.light_color;
    vec3 _e33 = shade;
    vec3 _e34 = ((_e27.xyz * _e30.xyz) * _e33);
    out_color = vec4(_e34.x, _e34.y, _e34.z, 1.0);
    uint _e41 = _group_1_binding_0_fs.outline[0u];
    param_2 = _e41;
    uint _e44 = _group_1_binding_0_fs.outline[1u];
    param_3 = _e44;
    uvec2 _e45 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_2, param_3);
    out_id_width = _e45;
    return;
}

void main() {
    vec3 v_normal = _vs2fs_location0;
    v_normal_1 = v_normal;
    main_1();
    vec4 _e4 = out_color;
    uvec2 _e5 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e4, _e5);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

