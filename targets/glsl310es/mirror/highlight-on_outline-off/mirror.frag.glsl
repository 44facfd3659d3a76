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
uniform highp sampler2D _group_1_binding_2_fs;

vec4 v_clip_1 = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_0Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(std140) uniform MirrorUniforms_block_1Fragment { MirrorUniforms _group_1_binding_1_fs; };

vec2 v_uv_1 = vec2(0.0);

layout(std140) uniform FrameUniforms_block_2Fragment { FrameUniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_1_binding_4_fs;

vec4 out_color = vec4(0.0);

layout(location = 0) smooth in vec4 _vs2fs_location0;
layout(location = 1) smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec2 mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(inout vec3 eye, inout vec4 center, inout vec4 axis_u, inout vec4 axis_v, inout float weight) {
    vec3 d = vec3(0.0);
    vec3 _e25 = eye;
    vec4 _e26 = center;
    d = (_e25 - _e26.xyz);
    vec3 _e29 = d;
    vec4 _e30 = axis_u;
    float _e34 = axis_u[3u];
    vec3 _e36 = d;
    vec4 _e37 = axis_v;
    float _e41 = axis_v[3u];
    float _e44 = weight;
    return (vec2((dot(_e29, _e30.xyz) / _e34), (dot(_e36, _e37.xyz) / _e41)) * _e44);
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
    vec2 st = vec2(0.0);
    vec3 param_1 = vec3(0.0);
    vec4 param_2 = vec4(0.0);
    vec4 param_3 = vec4(0.0);
    vec4 param_4 = vec4(0.0);
    float param_5 = 0.0;
    float streak = 0.0;
    vec4 _e29 = v_clip_1;
    param = _e29;
    vec2 _e30 = projective_uv_u0028_vf4_u003b(param);
    vec4 _e31 = texture(_group_1_binding_2_fs, vec2(_e30));
    reflected = _e31.xyz;
    vec4 _e34 = _group_1_binding_0_fs.color;
    vec3 _e36 = reflected;
    float _e39 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e34.xyz, _e36, vec3(_e39));
    vec2 _e42 = v_uv_1;
    vec4 _e44 = _group_0_binding_0_fs.camera_pos;
    param_1 = _e44.xyz;
    vec4 _e47 = _group_1_binding_1_fs.center;
    param_2 = _e47;
    vec4 _e49 = _group_1_binding_1_fs.axis_u;
    param_3 = _e49;
    vec4 _e51 = _group_1_binding_1_fs.axis_v;
    param_4 = _e51;
    float _e54 = _group_1_binding_1_fs.highlight[3u];
    param_5 = _e54;
    vec2 _e55 = mirror_streak_offset_u0028_vf3_u003b_vf4_u003b_vf4_u003b_vf4_u003b_f1_u003b(param_1, param_2, param_3, param_4, param_5);
    st = (_e42 + _e55);
    vec2 _e57 = st;
    vec4 _e58 = texture(_group_1_binding_4_fs, vec2(_e57));
    streak = _e58.x;
    vec3 _e60 = color;
    vec4 _e62 = _group_1_binding_1_fs.highlight;
    float _e64 = streak;
    color = mix(_e60, _e62.xyz, vec3(_e64));
    vec3 _e67 = color;
    out_color = vec4(_e67.x, _e67.y, _e67.z, 1.0);
    return;
}

void main() {
    vec4 v_clip = _vs2fs_location0;
    vec2 v_uv = _vs2fs_location1;
    v_clip_1 = v_clip;
    v_uv_1 = v_uv;
    main_1();
    vec4 _e5 = out_color;
    _fs2p_location0 = _e5;
    return;
}

