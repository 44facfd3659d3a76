#version 450
// Colour grading between two 3D LUTs (day and night), blended by a uniform weight; the
// LUTs read at an explicit level.
layout(set = 0, binding = 0) uniform sampler2D scene;
layout(set = 0, binding = 1) uniform sampler3D luts[2];
layout(set = 0, binding = 2) uniform Grade { float blend; float lut_size; } g;
layout(location = 0) in vec2 v_uv;
layout(location = 0) out vec4 o;

vec3 grade(int which, vec3 c) {
    vec3 uvw = (c * (g.lut_size - 1.0) + 0.5) / g.lut_size;
    return textureLod(luts[which], uvw, 0.0).rgb;
}

void main() {
    vec3 c = clamp(texture(scene, v_uv).rgb, 0.0, 1.0);
    o = vec4(mix(grade(0, c), grade(1, c), g.blend), 1.0);
}
