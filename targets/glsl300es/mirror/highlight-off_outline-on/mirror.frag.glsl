#version 300 es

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

smooth in vec4 _vs2fs_location0;
smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e28 = object_id;
    uint _e29 = width_px;
    return uvec2(_e28, _e29);
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local = 0.0;
    float _e30 = clip[3u];
    if ((_e30 >= 0.0)) {
        float _e33 = clip[3u];
        local = max(_e33, 1e-6);
    } else {
        float _e36 = clip[3u];
        local = min(_e36, -1e-6);
    }
    float _e38 = local;
    w = _e38;
    vec4 _e39 = clip;
    float _e41 = w;
    return ((clamp((_e39.xy / vec2(_e41)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param = vec4(0.0);
    vec4 _e28 = clip_1;
    param = _e28;
    vec2 _e29 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e29;
}

void main_1() {
    vec3 reflected = vec3(0.0);
    vec4 param_1 = vec4(0.0);
    vec3 color = vec3(0.0);
    uint param_2 = 0u;
    uint param_3 = 0u;
    vec4 _e31 = v_clip_1;
    param_1 = _e31;
    vec2 _e32 = projective_uv_u0028_vf4_u003b(param_1);
    vec4 _e33 = texture(_group_1_binding_2_fs, vec2(_e32));
    reflected = _e33.xyz;
    vec4 _e36 = _group_1_binding_0_fs.color;
    vec3 _e38 = reflected;
    float _e41 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e36.xyz, _e38, vec3(_e41));
    vec3 _e44 = color;
    out_color = vec4(_e44.x, _e44.y, _e44.z, 1.0);
    uint _e51 = _group_1_binding_0_fs.outline[0u];
    param_2 = _e51;
    uint _e54 = _group_1_binding_0_fs.outline[1u];
    param_3 = _e54;
    uvec2 _e55 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_2, param_3);
    out_id_width = _e55;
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

