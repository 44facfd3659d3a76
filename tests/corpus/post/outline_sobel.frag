#version 450
layout(set = 0, binding = 0) uniform sampler2D depth;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
void main() { float k[9]; for (int y = 0; y < 3; ++y) for (int x = 0; x < 3; ++x) k[y * 3 + x] = texelFetch(depth, ivec2(gl_FragCoord.xy) + ivec2(x - 1, y - 1), 0).r;
 float gx = k[2] + 2.0 * k[5] + k[8] - k[0] - 2.0 * k[3] - k[6]; float gy = k[6] + 2.0 * k[7] + k[8] - k[0] - 2.0 * k[1] - k[2]; o = vec4(vec3(1.0 - step(0.01, length(vec2(gx, gy)))), 1.0); }
