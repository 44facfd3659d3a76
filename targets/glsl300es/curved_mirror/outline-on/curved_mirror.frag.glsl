#version 300 es

precision highp float;
precision highp int;

struct ObjectUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    vec4 color;
    uvec4 outline;
};
struct CurvedMirrorUniforms {
    mat4x4 reflect_view_proj;
    vec4 plane;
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

vec4 v_reflect_clip_1 = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_0Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(std140) uniform CurvedMirrorUniforms_block_1Fragment { CurvedMirrorUniforms _group_1_binding_1_fs; };

vec3 v_normal_1 = vec3(0.0);

layout(std140) uniform FrameUniforms_block_2Fragment { FrameUniforms _group_0_binding_0_fs; };

vec3 v_world_1 = vec3(0.0);

uniform highp sampler2D _group_1_binding_4_fs;

vec4 out_color = vec4(0.0);

uvec2 out_id_width = uvec2(0u);

smooth in vec4 _vs2fs_location0;
smooth in vec3 _vs2fs_location2;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;
layout(location = 1) out uvec2 _fs2p_location1;

uvec2 outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(inout uint object_id, inout uint width_px) {
    uint _e30 = object_id;
    uint _e31 = width_px;
    return uvec2(_e30, _e31);
}

vec3 safe_normalize_u0028_vf3_u003b(inout vec3 v) {
    float len2_ = 0.0;
    vec3 local = vec3(0.0);
    vec3 _e31 = v;
    vec3 _e32 = v;
    len2_ = dot(_e31, _e32);
    float _e34 = len2_;
    if ((_e34 > 1e-20)) {
        vec3 _e36 = v;
        float _e37 = len2_;
        local = (_e36 * inversesqrt(_e37));
    } else {
        local = vec3(0.0, 0.0, 0.0);
    }
    vec3 _e40 = local;
    return _e40;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout vec3 normal, inout vec3 to_eye, inout float offset) {
    float n_dot_v = 0.0;
    vec3 param = vec3(0.0);
    vec3 param_1 = vec3(0.0);
    vec3 _e34 = normal;
    param = _e34;
    vec3 _e35 = safe_normalize_u0028_vf3_u003b(param);
    vec3 _e36 = to_eye;
    param_1 = _e36;
    vec3 _e37 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e35, _e37);
    float _e39 = n_dot_v;
    float _e40 = offset;
    return clamp((_e39 + _e40), 0.0, 1.0);
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_1 = 0.0;
    float _e32 = clip[3u];
    if ((_e32 >= 0.0)) {
        float _e35 = clip[3u];
        local_1 = max(_e35, 1e-6);
    } else {
        float _e38 = clip[3u];
        local_1 = min(_e38, -1e-6);
    }
    float _e40 = local_1;
    w = _e40;
    vec4 _e41 = clip;
    float _e43 = w;
    return ((clamp((_e41.xy / vec2(_e43)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

void main_1() {
    vec3 reflected = vec3(0.0);
    vec4 param_2 = vec4(0.0);
    vec3 color = vec3(0.0);
    float t = 0.0;
    vec3 param_3 = vec3(0.0);
    vec3 param_4 = vec3(0.0);
    float param_5 = 0.0;
    float highlight = 0.0;
    uint param_6 = 0u;
    uint param_7 = 0u;
    vec4 _e38 = v_reflect_clip_1;
    param_2 = _e38;
    vec2 _e39 = projective_uv_safe_u0028_vf4_u003b(param_2);
    vec4 _e40 = texture(_group_1_binding_2_fs, vec2(_e39));
    reflected = _e40.xyz;
    vec4 _e43 = _group_1_binding_0_fs.color;
    vec3 _e45 = reflected;
    float _e48 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e43.xyz, _e45, vec3(_e48));
    vec4 _e52 = _group_0_binding_0_fs.camera_pos;
    vec3 _e54 = v_world_1;
    vec3 _e56 = v_normal_1;
    param_3 = _e56;
    param_4 = (_e52.xyz - _e54);
    float _e59 = _group_1_binding_1_fs.highlight[3u];
    param_5 = _e59;
    float _e60 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_3, param_4, param_5);
    t = _e60;
    float _e61 = t;
    vec4 _e63 = texture(_group_1_binding_4_fs, vec2(vec2(_e61, 0.5)));
    highlight = _e63.x;
    vec3 _e65 = color;
    vec4 _e67 = _group_1_binding_1_fs.highlight;
    float _e69 = highlight;
    color = mix(_e65, _e67.xyz, vec3(_e69));
    vec3 _e72 = color;
    out_color = vec4(_e72.x, _e72.y, _e72.z, 1.0);
    uint _e79 = _group_1_binding_0_fs.outline[0u];
    param_6 = _e79;
    uint _e82 = _group_1_binding_0_fs.outline[1u];
    param_7 = _e82;
    uvec2 _e83 = outline_gbuffer_texel_u0028_u1_u003b_u1_u003b(param_6, param_7);
    out_id_width = _e83;
    return;
}

void main() {
    vec4 v_reflect_clip = _vs2fs_location0;
    vec3 v_normal = _vs2fs_location2;
    vec3 v_world = _vs2fs_location1;
    v_reflect_clip_1 = v_reflect_clip;
    v_normal_1 = v_normal;
    v_world_1 = v_world;
    main_1();
    vec4 _e8 = out_color;
    uvec2 _e9 = out_id_width;
    FragmentOutput _tmp_return = FragmentOutput(_e8, _e9);
    _fs2p_location0 = _tmp_return.member;
    _fs2p_location1 = _tmp_return.member_1;
    return;
}

