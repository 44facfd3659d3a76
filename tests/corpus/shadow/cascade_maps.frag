#version 450
// Cascaded shadows with one shadow map per cascade (an array of sampler2DShadow), the
// cascade picked per fragment from the view depth, 4-tap PCF in a loop.
layout(set = 0, binding = 0) uniform Cascades {
    mat4 light_from_world[4];
    vec4 splits;          // view-space far plane of each cascade
    vec4 texel;           // 1 / shadow map size in xy
} cas;
layout(set = 0, binding = 1) uniform sampler2DShadow cascade_maps[4];
layout(location = 0) in vec3 v_world;
layout(location = 1) in float v_view_depth;
layout(location = 0) out vec4 o;

int cascade_of(float depth) {
    for (int i = 0; i < 3; i++) {
        if (depth < cas.splits[i]) return i;
    }
    return 3;
}

void main() {
    int c = cascade_of(v_view_depth);
    vec4 p = cas.light_from_world[c] * vec4(v_world, 1.0);
    vec3 l = p.xyz / p.w * vec3(0.5, 0.5, 1.0) + vec3(0.5, 0.5, 0.0);
    float lit = 0.0;
    for (int k = 0; k < 4; k++) {
        vec2 off = (vec2(k & 1, k >> 1) - 0.5) * cas.texel.xy;
        lit += texture(cascade_maps[c], vec3(l.xy + off, l.z));
    }
    o = vec4(vec3(lit * 0.25), 1.0);
}
