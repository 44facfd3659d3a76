#version 450
// outline_fullscreen.vert: the full-screen triangle both outline passes draw.
#extension GL_GOOGLE_include_directive : require
#include "fullscreen_triangle.glsl"

void main() {
    gl_Position = fullscreen_triangle_position(gl_VertexIndex);
}
