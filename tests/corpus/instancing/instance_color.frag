#version 450
layout(location = 0) flat in int v_instance; layout(location = 0) out vec4 o;
void main() { uint h = uint(v_instance) * 2654435761u; o = vec4(float(h & 255u), float((h >> 8) & 255u), float((h >> 16) & 255u), 255.0) / 255.0; }
