#version 300 es

precision highp float;
precision highp int;

struct OutlineUniforms {
    vec4 color;
};
vec4 out_color = vec4(0.0);

uniform highp sampler2D _group_0_binding_2_fs;

vec4 gen_gl_FragCoord_1 = vec4(0.0);

layout(location = 0) out vec4 _fs2p_location0;

void main_1() {
    vec4 _e6 = gen_gl_FragCoord_1;
    vec4 _e9 = texelFetch(_group_0_binding_2_fs, ivec2(_e6.xy), 0);
    out_color = _e9;
    return;
}

void main() {
    vec4 gen_gl_FragCoord = gl_FragCoord;
    gen_gl_FragCoord_1 = gen_gl_FragCoord;
    main_1();
    vec4 _e3 = out_color;
    _fs2p_location0 = _e3;
    return;
}

