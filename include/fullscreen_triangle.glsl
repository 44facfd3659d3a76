// fullscreen_triangle.glsl: one triangle that covers the viewport, from gl_VertexIndex
// alone (draw 3 vertices, no vertex buffer). Depth 0, w 1.

/* Clip-space position of vertex 0, 1 or 2 of the full-screen triangle. Domain: vertex_index
   0, 1 or 2; exact (every coordinate is -1, 1 or 3). */
vec4 fullscreen_triangle_position(int vertex_index) {
    vec2 p = vec2(float((vertex_index << 1) & 2), float(vertex_index & 2));
    return vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
