#version 450
layout(set = 0, binding = 0) uniform sampler2D src;
layout(push_constant) uniform P { vec2 dir; } pc;
layout(location = 0) in vec2 v_uv; layout(location = 0) out vec4 o;
const float W[5] = float[](0.227027, 0.1945946, 0.1216216, 0.054054, 0.016216);
void main() { vec2 t = pc.dir / vec2(textureSize(src, 0)); vec4 c = texture(src, v_uv) * W[0]; for (int i = 1; i < 5; ++i) c += (texture(src, v_uv + t * float(i)) + texture(src, v_uv - t * float(i))) * W[i]; o = c; }
