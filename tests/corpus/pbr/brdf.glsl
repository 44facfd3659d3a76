// GGX NDF times N.L
const float PI = 3.14159265;
float ggx(vec3 n, vec3 v, vec3 l, float rough) { vec3 h = normalize(v + l); float a = rough * rough; float nh = max(dot(n, h), 0.0); float d = a * a / (PI * pow(nh * nh * (a * a - 1.0) + 1.0, 2.0)); return d * max(dot(n, l), 0.0); }
