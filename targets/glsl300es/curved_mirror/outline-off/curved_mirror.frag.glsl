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
uniform highp sampler2D _group_1_binding_2_fs;

vec4 v_reflect_clip_1 = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_0Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(std140) uniform CurvedMirrorUniforms_block_1Fragment { CurvedMirrorUniforms _group_1_binding_1_fs; };

vec3 v_normal_1 = vec3(0.0);

layout(std140) uniform FrameUniforms_block_2Fragment { FrameUniforms _group_0_binding_0_fs; };

vec3 v_world_1 = vec3(0.0);

uniform highp sampler2D _group_1_binding_4_fs;

vec4 out_color = vec4(0.0);

smooth in vec4 _vs2fs_location0;
smooth in vec3 _vs2fs_location2;
smooth in vec3 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec3 safe_normalize_u0028_vf3_u003b(inout vec3 v) {
    float len2_ = 0.0;
    vec3 local = vec3(0.0);
    vec3 _e29 = v;
    vec3 _e30 = v;
    len2_ = dot(_e29, _e30);
    float _e32 = len2_;
    if ((_e32 > 1e-20)) {
        vec3 _e34 = v;
        float _e35 = len2_;
        local = (_e34 * inversesqrt(_e35));
    } else {
        local = vec3(0.0, 0.0, 0.0);
    }
    vec3 _e38 = local;
    return _e38;
}

float curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(inout vec3 normal, inout vec3 to_eye, inout float offset) {
    float n_dot_v = 0.0;
    vec3 param = vec3(0.0);
    vec3 param_1 = vec3(0.0);
    vec3 _e32 = normal;
    param = _e32;
    vec3 _e33 = safe_normalize_u0028_vf3_u003b(param);
    vec3 _e34 = to_eye;
    param_1 = _e34;
    vec3 _e35 = safe_normalize_u0028_vf3_u003b(param_1);
    n_dot_v = dot(_e33, _e35);
    float _e37 = n_dot_v;
    float _e38 = offset;
    return clamp((_e37 + _e38), 0.0, 1.0);
}

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local_1 = 0.0;
    float _e30 = clip[3u];
    if ((_e30 >= 0.0)) {
        float _e33 = clip[3u];
        local_1 = max(_e33, 1e-6);
    } else {
        float _e36 = clip[3u];
        local_1 = min(_e36, -1e-6);
    }
    float _e38 = local_1;
    w = _e38;
    vec4 _e39 = clip;
    float _e41 = w;
    return ((clamp((_e39.xy / vec2(_e41)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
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
    vec4 _e34 = v_reflect_clip_1;
    param_2 = _e34;
    vec2 _e35 = projective_uv_safe_u0028_vf4_u003b(param_2);
    vec4 _e36 = texture(_group_1_binding_2_fs, vec2(_e35));
    reflected = _e36.xyz;
    vec4 _e39 = _group_1_binding_0_fs.color;
    vec3 _e41 = reflected;
    float _e44 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e39.xyz, _e41, vec3(_e44));
    vec4 _e48 = _group_0_binding_0_fs.camera_pos;
    vec3 _e50 = v_world_1;
    vec3 _e52 = v_normal_1;
    param_3 = _e52;
    param_4 = (_e48.xyz - _e50);
    float _e55 = _group_1_binding_1_fs.highlight[3u];
    param_5 = _e55;
    float _e56 = curvature_highlight_coord_u0028_vf3_u003b_vf3_u003b_f1_u003b(param_3, param_4, param_5);
    t = _e56;
    float _e57 = t;
    vec4 _e59 = texture(_group_1_binding_4_fs, vec2(vec2(_e57, 0.5)));
    highlight = _e59.x;
    vec3 _e61 = color;
    vec4 _e63 = _group_1_binding_1_fs.highlight;
    float _e65 = highlight;
    color = mix(_e61, _e63.xyz, vec3(_e65));
    vec3 _e68 = color;
    out_color = vec4(_e68.x, _e68.y, _e68.z, 1.0);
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
    vec4 _e7 = out_color;
    _fs2p_location0 = _e7;
    return;
}

