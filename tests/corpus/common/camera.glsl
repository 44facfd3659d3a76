// camera block shared by the corpus
layout(set = 0, binding = 0, std140) uniform Camera { mat4 view; mat4 proj; mat4 view_proj; vec4 eye; vec4 viewport; } cam;
