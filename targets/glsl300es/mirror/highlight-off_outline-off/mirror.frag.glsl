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
uniform highp sampler2D _group_1_binding_2_fs;

vec4 v_clip_1 = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_0Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(std140) uniform MirrorUniforms_block_1Fragment { MirrorUniforms _group_1_binding_1_fs; };

vec4 out_color = vec4(0.0);

vec2 v_uv_1 = vec2(0.0);

smooth in vec4 _vs2fs_location0;
smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec2 projective_uv_safe_u0028_vf4_u003b(inout vec4 clip) {
    float w = 0.0;
    float local = 0.0;
    float _e27 = clip[3u];
    if ((_e27 >= 0.0)) {
        float _e30 = clip[3u];
        local = max(_e30, 1e-6);
    } else {
        float _e33 = clip[3u];
        local = min(_e33, -1e-6);
    }
    float _e35 = local;
    w = _e35;
    vec4 _e36 = clip;
    float _e38 = w;
    return ((clamp((_e36.xy / vec2(_e38)), vec2(-1000000.0, -1000000.0), vec2(1000000.0, 1000000.0)) * 0.5) + vec2(0.5));
}

vec2 projective_uv_u0028_vf4_u003b(inout vec4 clip_1) {
    vec4 param = vec4(0.0);
    vec4 _e25 = clip_1;
    param = _e25;
    vec2 _e26 = projective_uv_safe_u0028_vf4_u003b(param);
    return _e26;
}

void main_1() {
    vec3 reflected = vec3(0.0);
    vec4 param_1 = vec4(0.0);
    vec3 color = vec3(0.0);
    vec4 _e26 = v_clip_1;
    param_1 = _e26;
    vec2 _e27 = projective_uv_u0028_vf4_u003b(param_1);
    vec4 _e28 = texture(_group_1_binding_2_fs, vec2(_e27));
    reflected = _e28.xyz;
    vec4 _e31 = _group_1_binding_0_fs.color;
    vec3 _e33 = reflected;
    float _e36 = _group_1_binding_1_fs.surface[0u];
    color = mix(_e31.xyz, _e33, vec3(_e36));
    vec3 _e39 = color;
    out_color = vec4(_e39.x, _e39.y, _e39.z, 1.0);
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

