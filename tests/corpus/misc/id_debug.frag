#version 450
layout(set = 0, binding = 0) uniform usampler2D ids; layout(set = 0, binding = 1) uniform isampler2D offsets;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { uint id = texelFetch(ids, ivec2(gl_FragCoord.xy), 0).r; int off = texelFetch(offsets, ivec2(v_uv * 8.0), 0).r; o = vec4(float(id % 7u) / 6.0, float(off & 15) / 15.0, float(id >> 16), 1.0); }
