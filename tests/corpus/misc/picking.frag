#version 450
layout(push_constant) uniform P { uint object_id; } pc;
layout(location = 0) out uint id;
void main() { id = pc.object_id; }
