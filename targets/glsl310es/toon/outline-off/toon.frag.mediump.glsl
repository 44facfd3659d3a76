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
uniform highp sampler2D _group_1_binding_1_fs;

vec3 v_normal_1 = vec3(0.0);

layout(std140) uniform FrameUniforms_block_0Fragment { FrameUniforms _group_0_binding_0_fs; };

vec4 out_color = vec4(0.0);

layout(std140) uniform ObjectUniforms_block_1Fragment { ObjectUniforms _group_1_binding_0_fs; };

layout(location = 0) smooth in vec3 _vs2fs_location0;
layout(location = 0) out vec4 _fs2p_location0;

mediump vec3 toon_ramp_u0028_vf3_u003b_vf3_u003b(inout mediump vec3 n, inout mediump vec3 l) {
    mediump float u = 0.0;
    mediump vec3 _e15 = n;
    mediump vec3 _e16 = l;
    u = clamp(dot(_e15, _e16), 0.0, 1.0);
    mediump float _e19 = u;
    mediump vec4 _e21 = texture(_group_1_binding_1_fs, vec2(vec2(_e19, 0.5)));
    return _e21.xyz;
}

void main_1() {
    vec3 shade = vec3(0.0);
    vec3 param = vec3(0.0);
    vec3 param_1 = vec3(0.0);
    vec3 _e15 = v_normal_1;
    param = normalize(_e15);
    vec4 _e18 = _group_0_binding_0_fs.light_dir;
    param_1 = _e18.xyz;
    vec3 _e20 = toon_ramp_u0028_vf3_u003b_vf3_u003b(param, param_1);
    shade = _e20;
    vec4 _e22 = _group_1_binding_0_fs.color;
    vec4 _e25 = _group_0_binding_0_fs.light_color;
    vec3 _e28 = shade;
    vec3 _e29 = ((_e22.xyz * _e25.xyz) * _e28);
    out_color = vec4(_e29.x, _e29.y, _e29.z, 1.0);
    return;
}

void main() {
    vec3 v_normal = _vs2fs_location0;
    v_normal_1 = v_normal;
    main_1();
    vec4 _e3 = out_color;
    _fs2p_location0 = _e3;
    return;
}

