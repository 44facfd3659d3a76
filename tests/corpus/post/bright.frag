#version 450
layout(set = 0, binding = 0) uniform sampler2D hdr;
layout(constant_id = 0) const float THRESHOLD = 1.0;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { vec3 c = texture(hdr, v_uv).rgb; float l = dot(c, vec3(0.2126, 0.7152, 0.0722)); o = vec4(c * step(THRESHOLD, l), 1.0); }
