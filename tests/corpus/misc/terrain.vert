#version 450
#extension GL_GOOGLE_include_directive : require
#include "../common/camera.glsl"
layout(set = 1, binding = 0) uniform sampler2D heightmap;
layout(location = 0) in vec2 grid; layout(location = 0) out vec2 v_uv; layout(location = 1) out float v_h;
void main() { v_uv = grid; v_h = textureLod(heightmap, grid, 0.0).r; gl_Position = cam.view_proj * vec4(grid.x * 100.0, v_h * 20.0, grid.y * 100.0, 1.0); }
