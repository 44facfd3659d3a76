#version 450
// "Bindless-lite" materials: a fixed array of material textures, the slots chosen by push
// constants (uniform), normal mapping from a second slot, a constant-index fallback.
layout(set = 0, binding = 0) uniform sampler2D material_textures[8];
layout(push_constant) uniform Material {
    int albedo_slot;
    int normal_slot;
    float normal_strength;
} mat;
layout(location = 0) in vec2 v_uv;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_tangent;
layout(location = 0) out vec4 o;

void main() {
    vec4 albedo = texture(material_textures[mat.albedo_slot], v_uv);
    vec3 n_ts = texture(material_textures[mat.normal_slot], v_uv).xyz * 2.0 - 1.0;
    vec3 t = normalize(v_tangent.xyz), n = normalize(v_normal);
    vec3 b = cross(n, t) * v_tangent.w;
    vec3 nw = normalize(mat3(t, b, n) * mix(vec3(0.0, 0.0, 1.0), n_ts, mat.normal_strength));
    float ao = texture(material_textures[7], v_uv).r;      // the shared AO atlas
    o = vec4(albedo.rgb * ao * max(dot(nw, normalize(vec3(0.3, 0.8, 0.5))), 0.1), albedo.a);
}
