#version 310 es

precision highp float;
precision highp int;

struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
};
struct MirrorUniforms {
    vec4 center;
    vec4 axis_u;
    vec4 axis_v;
    vec4 highlight;
    vec4 surface;
};
struct FrameUniforms {
    mat4x4 view_proj;
    mat4x4 view;
    vec4 camera_pos;
    vec4 light_dir;
    vec4 light_color;
    vec4 viewport;
};
struct FragmentOutput {
    vec4 member;
    uvec2 member_1;
};
uniform highp sampler2D _group_1_binding_2_fs;

vec4 v_clip_1 = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_0Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(std140) uniform MirrorUniforms_block_1Fragment { MirrorUniforms _group_1_binding_1_fs; };

vec4 out_color = vec4(0.0);

uvec2 out_id_width = uvec2(0u);

vec2 v_uv_1 = vec2(0.0);

layout(location = 0) smooth in vec4 _vs2fs_location0;
layout(location = 1) smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e21 = object_id;
    uint _e22 = width_px;
    return uvec2(_e21, _e22);
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip) {
    vec4 _e20 = clip;
    float _e23 = clip[3u];
    return (((_e20.xy / vec2(_e23)) * 0.5) + vec2(0.5));
}

void main_1() {
    vec3 reflected = vec3(0.0);
    vec4 param = vec4(0.0);
    vec3 color = vec3(0.0);
    uint param_1 = 0u;
    uint param_2 = 0u;
    vec4 _e24 = v_clip_1;
    param = _e24;
    vec2 _e25 = projective_uv_u0028_vf4_u003b(param);
    vec4 _e26 = texture(_group_1_binding_2_fs, vec2(_e25));
    reflected = _e26.xyz;
    vec4 _e29 = _group_1_binding_0_fs.color;
    vec3 _e31 = reflected;
    float _e34 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e29.xyz, _e31, vec3(_e34));
    vec3 _e37 = color;
    out_color = vec4(_e37.x, _e37.y, _e37.z, 1.0);
    uint _e44 = _group_1_binding_0_fs.outline[0u];
    param_1 = _e44;
    uint _e47 = _group_1_binding_0_fs.outline[1u];
    param_2 = _e47;
    uvec2 _e48 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_1, param_2);
    out_id_width = _e48;
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    vec2 v_uv = _vs2fs_location1;
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    vec4 _e6 = out_color;
    uvec2 _e7 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e6, _e7);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

