"""`toonflect compile` on a team's own tree: per-target results, combined samplers, spec
constants, writer gap fills, folders and layout, includes, --require / --json / exit codes."""
from __future__ import annotations

import json
import re
import subprocess

from conftest import toonflect

FONT = """#version 450
layout(set = 0, binding = 0) uniform sampler2D font;
layout(set = 0, binding = 1) uniform samplerCube env;
layout(set = 0, binding = 2) uniform sampler2DShadow shadow_map;
layout(set = 0, binding = 3) uniform sampler2DArray cascades;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 o;
vec4 through(sampler2D s, vec2 c) { return texture(s, c); }
void main() {
    vec4 c = texture(font, uv) + through(font, uv) + texture(env, vec3(uv, 1.0));
    c += vec4(texture(shadow_map, vec3(uv, 0.5))) + texture(cascades, vec3(uv, 2.0));
    c += texelFetch(font, ivec2(0), 0) + vec4(vec2(textureSize(font, 0)), 0.0, 0.0);
    o = c;
}
"""
INVERSE = """#version 450
layout(set = 0, binding = 0) uniform U { mat4 m; mat4 n; } u;
layout(location = 0) in vec3 p;
void main() { gl_Position = inverse(u.m) * vec4(p, 1.0) + vec4(inverse(mat3(u.n)) * p, 0.0); }
"""
EMBOSS = """#version 450
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba8) uniform image2D img;
void main() { ivec2 p = ivec2(gl_GlobalInvocationID.xy); imageStore(img, p, imageLoad(img, p) * 0.5); }
"""
SPEC = """#version 450
layout(constant_id = 0) const int TAPS = 4;
layout(constant_id = 1) const float GAIN = 0.5;
layout(push_constant) uniform Push { vec4 tint; } pc;
layout(location = 0) out vec4 o;
void main() { float w[TAPS]; for (int i = 0; i < TAPS; i++) w[i] = float(i); o = vec4(w[TAPS - 1] * GAIN) * pc.tint; }
"""
OVERRIDE = """#version 450
layout(constant_id = 7) const float GAIN = 1.5;
layout(location = 0) out vec4 o;
void main() { float g = GAIN; o = vec4(1.0, 1.0, 1.0, 1.0) * g; }    // a vec4(GAIN) constructor would be folded
"""
BINDLESS = """#version 450
#extension GL_EXT_nonuniform_qualifier : require
layout(set = 0, binding = 0) uniform sampler2D bindless[];
layout(location = 0) flat in int id;
layout(location = 0) out vec4 o;
void main() { o = texture(bindless[nonuniformEXT(id)], vec2(0.5)); }
"""
ARRAYS = """#version 450
layout(set = 0, binding = 0) uniform sampler2DShadow cascades[4];
layout(set = 0, binding = 1) uniform samplerCube envs[2];
layout(set = 0, binding = 2) uniform texture2D layers[3];
layout(set = 0, binding = 3) uniform sampler smp;
layout(set = 0, binding = 4, rgba8) uniform writeonly image2D outs[2];
layout(set = 0, binding = 5) uniform U { int pick; } u;
layout(location = 0) in vec2 uv;
layout(location = 1) flat in int layer;
layout(location = 0) out vec4 o;
vec4 through(samplerCube s, vec3 d) { return textureLod(s, d, 0.0); }
void main() {
    float s = 0.0;
    for (int i = 0; i < 4; i++) s += texture(cascades[i], vec3(uv, 0.5));
    o = vec4(s) + texture(envs[layer], vec3(uv, 1.0)) + texture(sampler2D(layers[1], smp), uv);
    o += through(envs[u.pick], vec3(uv, 1.0)) + vec4(textureSize(sampler2D(layers[u.pick], smp), 0), 0, 0);
    imageStore(outs[layer & 1], ivec2(gl_FragCoord.xy), o);
}
"""


def _tree(tmp_path, files):
    for rel, text in files.items():
        p = tmp_path / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)


def _compile(tmp_path, *args, check=0):
    return toonflect("compile", *args, "--out", tmp_path / "out",
                     env={"TOONFLECT_CACHE_DIR": str(tmp_path / "cache")}, check=check)


def _manifest(tmp_path):
    return json.loads((tmp_path / "out" / "manifest.json").read_text())


def test_combined_samplers_every_target_and_what_each_binds(tmp_path):
    _tree(tmp_path, {"src/font.frag": FONT})
    p = _compile(tmp_path, tmp_path / "src")
    assert re.search(r"font\.frag +ok +ok +ok +ok +ok", p.stdout), p.stdout
    m = _manifest(tmp_path)["shaders"]["font.frag"]
    cs = {c["name"]: c for c in m["combined_samplers"]}
    assert set(cs) == {"font", "env", "shadow_map", "cascades"}
    font = cs["font"]
    assert (font["set"], font["binding"], font["sampler_binding"]) == (0, 0, 100)
    assert font["targets"]["spirv"] == {"set": 0, "binding": 0, "combined_image_sampler": "font", "kind": "combined_image_sampler"}
    assert font["targets"]["wgsl"] == {"texture": {"group": 0, "binding": 0}, "sampler": {"group": 0, "binding": 100}}
    assert font["targets"]["hlsl"]["texture"]["register"] == "t0"
    assert font["targets"]["glsl300es"]["sampler_uniforms"][0]["name"]        # one combined uniform again
    wgsl = (tmp_path / "out" / "wgsl" / "font.frag.wgsl").read_text()
    assert re.search(r"@group\(0\) @binding\(100\)\s*var \w+: sampler;", wgsl)
    assert re.search(r"@group\(0\) @binding\(102\)\s*var \w+: sampler_comparison;", wgsl)
    assert "texture_cube<f32>" in wgsl and "texture_depth_2d" in wgsl and "texture_2d_array<f32>" in wgsl
    # the shipped SPIR-V is glslang's: still one combined image sampler
    assert (tmp_path / "out" / "spirv" / "font.frag.spv").read_bytes()[:4] == b"\x03\x02\x23\x07"
    # a sampler landing on a used binding is refused with the fix, not silently aliased
    p = _compile(tmp_path, tmp_path / "src", "--sampler-binding-offset", "1", check=1)
    assert "its split sampler would take binding 1, which 'env' uses" in p.stdout


def test_arrays_of_textures_are_one_variable_per_element_on_naga_targets(tmp_path):
    """sampler_arrays.rs: arrays of combined samplers (2D shadow, cube), of textures and of
    storage images, by constant, uniform, loop and varying indices, compile to every target
    that has the resource kinds (no binding arrays); implicit-LOD samples are done on every
    element and selected, the rest go through a generated switch; the manifest says where
    each element is bound per target; naga's input is valid SPIR-V (spirv-val)."""
    _tree(tmp_path, {"src/arrays.frag": ARRAYS})
    dump = tmp_path / "naga_input.spv"
    p = toonflect("compile", tmp_path / "src", "--out", tmp_path / "out", "--require", "spirv,wgsl,hlsl,glsl310es",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "cache"), "TOONFLECT_NATIVE_DUMP_NAGA_INPUT": str(dump)})
    assert re.search(r"arrays\.frag +ok +ok +ok +unsupported +ok", p.stdout), p.stdout   # ES 3.00: no image stores
    v = subprocess.run(["spirv-val", "--target-env", "vulkan1.1", dump], capture_output=True, text=True)
    assert v.returncode == 0, v.stdout + v.stderr
    m = _manifest(tmp_path)["shaders"]["arrays.frag"]
    arrays = {a["name"]: a for a in m["texture_arrays"]}
    assert {n: (a["kind"], a["size"], a["binding"]) for n, a in arrays.items()} == {
        "cascades": ("combined_image_sampler", 4, 0), "envs": ("combined_image_sampler", 2, 1),
        "layers": ("texture", 3, 2), "outs": ("storage_texture", 2, 4)}
    # element 0 at the array's binding, the others after the highest binding the set uses (5)
    assert [e["binding"] for e in arrays["cascades"]["elements"]] == [0, 6, 7, 8]
    assert [e["binding"] for e in arrays["envs"]["elements"]] == [1, 9]
    assert [e["binding"] for e in arrays["layers"]["elements"]] == [2, 10, 11]
    assert [e["binding"] for e in arrays["outs"]["elements"]] == [4, 12]
    assert m["targets"]["wgsl"]["gap_fills"] == ["texture_arrays"]
    cs = {c["name"]: c for c in m["combined_samplers"]}
    assert cs["cascades_2"]["targets"]["spirv"] == {"set": 0, "binding": 0, "array_element": 2,
                                                   "combined_image_sampler": "cascades", "kind": "combined_image_sampler"}
    assert cs["cascades_2"]["targets"]["wgsl"] == {"texture": {"group": 0, "binding": 7}, "sampler": {"group": 0, "binding": 107}}
    res = {r["name"]: r for r in m["resources"]}
    assert res["layers_2"]["targets"]["spirv"] == {"set": 0, "binding": 2, "array_element": 2}
    assert res["layers_2"]["targets"]["wgsl"] == {"group": 0, "binding": 11}
    wgsl = (tmp_path / "out" / "wgsl" / "arrays.frag.wgsl").read_text()
    assert "binding_array" not in wgsl
    assert wgsl.count("textureSampleCompare(") == 4 and "select(" in wgsl      # the loop's sample: all 4, selected
    assert re.search(r"fn envs_element_switch\w*\(", wgsl) and re.search(r"fn outs_element_switch\w*\(", wgsl)
    es = (tmp_path / "out" / "glsl310es" / "arrays.frag.glsl").read_text()
    assert "switch(" in es and "[" not in re.sub(r"\[\d\]|\w+\[\w+\]", "", es.split("void main")[0]).replace("[]", "")
    # the shipped SPIR-V keeps the arrays
    spv = subprocess.run(["spirv-dis", tmp_path / "out" / "spirv" / "arrays.frag.spv"], capture_output=True, text=True).stdout
    assert "%_arr_" in spv and "element_switch" not in spv
    # what the pass does not do is unsupported on naga's targets, named
    _tree(tmp_path, {"bad/atomic.comp": ATOMIC_ARRAY, "bad/whole.frag": WHOLE_ARRAY})
    p = _compile(tmp_path, tmp_path / "bad", "--json", check=1)
    r = json.loads(p.stdout)["stages"]
    for stage, reason in (("atomic.comp", "a dynamically indexed element of an array of textures used by an image atomic (OpImageTexelPointer)"),
                          ("whole.frag", "the whole array of textures 't' passed to a function (pass an element)")):
        assert r[stage]["targets"]["spirv"]["status"] == "ok"
        for t in ("wgsl", "hlsl", "glsl310es"):
            assert r[stage]["targets"][t]["reason"].startswith(f"{t}: arrays of textures: {reason}"), r[stage]["targets"][t]


ATOMIC_ARRAY = """#version 450
layout(local_size_x = 8) in;
layout(set = 0, binding = 0, r32ui) uniform uimage2D counters[2];
layout(set = 0, binding = 1) uniform U { int which; } u;
void main() { imageAtomicAdd(counters[u.which], ivec2(0), 1u); }
"""
WHOLE_ARRAY = """#version 450
layout(set = 0, binding = 0) uniform sampler2D t[2];
layout(location = 0) out vec4 o;
vec4 f(sampler2D s[2]) { return texture(s[1], vec2(0.5)); }
void main() { o = f(t); }
"""
LAYERS_XY = """#version 450
layout(set = 0, binding = 0) uniform sampler2DArray layers;
layout(location = 0) out vec4 o;
void main() { o = texelFetch(layers, ivec3(1), 0) + vec4(textureSize(layers, 0).xy, 0.0, 0.0); }
"""
LAYERS_Z = """#version 450
layout(set = 0, binding = 0) uniform sampler2DArray layers;
layout(location = 0) out vec4 o;
void main() { o = vec4(float(textureSize(layers, 0).z)); }
"""


def test_arrayed_textures_fetch_and_size_and_the_layer_count_refused_by_name(tmp_path):
    """naga 30's reader panics on texelFetch of a sampler2DArray in a stage without an ivec2
    (the vector types it needs are declared for it), and drops the layer count of
    textureSize on arrayed textures: .xy compile everywhere, .z is unsupported, named."""
    _tree(tmp_path, {"a/xy.frag": LAYERS_XY, "a/z.frag": LAYERS_Z})
    p = _compile(tmp_path, tmp_path / "a", "--json", check=1)
    r = json.loads(p.stdout)["stages"]
    assert {t: v["status"] for t, v in r["xy.frag"]["targets"].items()} == dict.fromkeys(r["xy.frag"]["targets"], "ok")
    assert r["z.frag"]["targets"]["spirv"]["status"] == "ok"
    for t in ("wgsl", "hlsl", "glsl300es", "glsl310es"):
        assert r["z.frag"]["targets"][t]["reason"] == (
            f"{t}: textureSize / imageSize of an arrayed texture used for its layer count (.z) or whole: "
            "naga 30's SPIR-V reader drops the layer count (only .x and .y are read right)")


MODULO = """#version 450
layout(set = 0, binding = 0) uniform U { ivec4 a; ivec4 b; } u;
layout(location = 0) out vec4 o;
void main() { o = vec4(u.a % u.b) + vec4(u.a.x % 7); }
"""


def test_signed_modulo_is_integer_operations_on_naga_targets(tmp_path):
    """OpSMod (GLSL `%` on ints): naga 30 alone refuses it on vectors and computes it in
    floats; the signed_modulo fill gives every naga target integer operations, valid SPIR-V
    in (spirv-val), the shipped SPIR-V untouched."""
    _tree(tmp_path, {"src/mod.frag": MODULO})
    dump = tmp_path / "naga_input.spv"
    p = toonflect("compile", tmp_path / "src", "--out", tmp_path / "out",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "cache"), "TOONFLECT_NATIVE_DUMP_NAGA_INPUT": str(dump)})
    assert re.search(r"mod\.frag +ok +ok +ok +ok +ok", p.stdout), p.stdout
    v = subprocess.run(["spirv-val", "--target-env", "vulkan1.1", dump], capture_output=True, text=True)
    assert v.returncode == 0, v.stdout + v.stderr
    dis = subprocess.run(["spirv-dis", dump], capture_output=True, text=True).stdout
    assert "OpSMod" not in dis and dis.count("OpSRem") == 2
    m = _manifest(tmp_path)["shaders"]["mod.frag"]["targets"]
    assert all(m[t]["gap_fills"] == ["signed_modulo"] for t in ("wgsl", "hlsl", "glsl300es", "glsl310es"))
    wgsl = (tmp_path / "out" / "wgsl" / "mod.frag.wgsl").read_text()
    assert "floor(" not in wgsl and wgsl.count(" % ") == 2
    spv = subprocess.run(["spirv-dis", tmp_path / "out" / "spirv" / "mod.frag.spv"], capture_output=True, text=True).stdout
    assert spv.count("OpSMod") == 2


def test_per_target_results_never_all_or_nothing_and_never_empty(tmp_path):
    _tree(tmp_path, {"t/gbuffer.vert": INVERSE, "t/emboss.comp": EMBOSS, "t/bindless.frag": BINDLESS})
    p = _compile(tmp_path, tmp_path / "t", "--json", check=1)
    rep = json.loads(p.stdout)
    st = {k: {t: v["status"] for t, v in s["targets"].items()} for k, s in rep["stages"].items()}
    # inverse(): HLSL via the generated helper
    assert st["gbuffer.vert"] == dict.fromkeys(rep["targets"], "ok")
    m = _manifest(tmp_path)["shaders"]
    assert m["gbuffer.vert"]["targets"]["hlsl"]["gap_fills"] == ["inverse"]
    assert "toonflect_inverse" in (tmp_path / "out" / "hlsl" / "gbuffer.vert.hlsl").read_text()
    assert "toonflect_inverse" not in (tmp_path / "out" / "glsl310es" / "gbuffer.vert.glsl").read_text()
    # rgba8 read-write image: ES 3.10 cannot, the rest can
    assert st["emboss.comp"] == {"spirv": "ok", "wgsl": "ok", "hlsl": "ok", "glsl300es": "unsupported", "glsl310es": "unsupported"}
    reasons = {t: v.get("reason") for t, v in rep["stages"]["emboss.comp"]["targets"].items()}
    assert reasons["glsl300es"] == "glsl300es: GLSL ES 3.00 has no compute shaders"
    assert reasons["glsl310es"].startswith("glsl310es: read-write image 'img' has format Rgba8Unorm") and "r32f" in reasons["glsl310es"]
    # a runtime-sized array of combined samplers (descriptor indexing): SPIR-V only, each
    # other target says why
    bindless = rep["stages"]["bindless.frag"]["targets"]
    assert bindless["spirv"]["status"] == "ok"
    for t in ("wgsl", "hlsl", "glsl300es", "glsl310es"):
        assert bindless[t]["reason"].startswith(f"{t}: combined image sampler: runtime-sized array of combined image samplers"), bindless[t]
        assert "(descriptor indexing) is not supported" in bindless[t]["reason"]
    for s in rep["stages"].values():
        for t, v in s["targets"].items():
            assert v["status"] == "ok" or (v.get("reason") or v.get("message") or "").strip(), (t, v)
    assert (tmp_path / "out" / "wgsl" / "emboss.comp.wgsl").exists()
    assert not (tmp_path / "out" / "glsl310es" / "emboss.comp.glsl").exists()


def test_require_decides_the_exit_code(tmp_path):
    _tree(tmp_path, {"t/emboss.comp": EMBOSS})
    p = _compile(tmp_path, tmp_path / "t", check=1)
    assert "toonflect: error: 2 stage x target pair(s) of required targets" in p.stderr
    _compile(tmp_path, tmp_path / "t", "--require", "spirv,wgsl,hlsl", check=0)
    p = _compile(tmp_path, tmp_path / "t", "--require", "spirv,metal", check=2)
    assert "unknown target 'metal'" in p.stderr
    p = _compile(tmp_path, tmp_path / "t", "--targets", "spirv", "--require", "wgsl", check=2)
    assert "not among the targets compiled" in p.stderr


def test_spec_constants_folded_or_kept_as_overrides_and_push_constants_recorded(tmp_path):
    _tree(tmp_path, {"t/spec.frag": SPEC, "t/gain.frag": OVERRIDE})
    _compile(tmp_path, tmp_path / "t")
    m = _manifest(tmp_path)["shaders"]
    taps, gain = m["spec.frag"]["spec_constants"]
    assert (taps["id"], taps["name"], taps["type"], taps["default"]) == (0, "TAPS", "i32", 4)
    assert taps["targets"]["spirv"] == {"specializable": True, "constant_id": 0}
    assert taps["targets"]["wgsl"] == {"folded": 4} and gain["targets"]["hlsl"] == {"folded": 0.5}
    assert m["spec.frag"]["targets"]["hlsl"]["bindings"]["push_constants"]["register"] == "b0"
    assert m["spec.frag"]["targets"]["glsl300es"]["push_constant"]
    (only,) = m["gain.frag"]["spec_constants"]
    assert only["targets"]["wgsl"] == {"override": True, "id": 7}
    assert re.search(r"@id\(7\) override \w+: f32 = 1\.5", (tmp_path / "out" / "wgsl" / "gain.frag.wgsl").read_text())
    assert "1.5" in (tmp_path / "out" / "hlsl" / "gain.frag.hlsl").read_text()


def test_tree_layout_same_names_skipped_stages_and_includes(tmp_path):
    frag = ('#version 450\n#extension GL_GOOGLE_include_directive : require\n#include "common.glsl"\n'
            '#if 0\n#include "never_there.glsl"\n#endif\n#ifdef WITH_EXTRA\n#include "extra.glsl"\n#endif\n'
            'layout(location = 0) out vec4 o;\nvoid main() { o = vec4(VALUE); }\n')
    _tree(tmp_path, {
        "shaders/pbr/base.frag": frag,
        "shaders/pbr/common.glsl": "#define VALUE 1.0\n",          # next to the file: found first
        "shaders/ui/base.frag": frag,
        "inc/common.glsl": "#define VALUE 2.0\n",
        "shaders/fx/smoke.geom": "#version 450\n",
    })
    p = _compile(tmp_path, "-I", tmp_path / "inc", tmp_path / "shaders")
    assert (tmp_path / "out" / "wgsl" / "pbr" / "base.frag.wgsl").exists()
    assert (tmp_path / "out" / "hlsl" / "ui" / "base.frag.hlsl").exists()
    assert "skipped" in p.stdout and "smoke.geom: geometry stages" in p.stdout
    m = _manifest(tmp_path)
    assert m["shaders"]["pbr/base.frag"]["includes"][0].endswith("shaders/pbr/common.glsl")
    assert m["shaders"]["ui/base.frag"]["includes"][0].endswith("inc/common.glsl")
    assert "1.0" in (tmp_path / "out" / "glsl310es" / "pbr" / "base.frag.glsl").read_text()
    assert "2.0" in (tmp_path / "out" / "glsl310es" / "ui" / "base.frag.glsl").read_text()
    # an active include that is missing is still an error at its line
    p = _compile(tmp_path, "-I", tmp_path / "inc", "-D", "WITH_EXTRA", tmp_path / "shaders", check=1)
    assert re.search(r"shaders/pbr/base\.frag:8:\d+: error: cannot find include 'extra\.glsl'", p.stderr), p.stderr
    # two inputs with the same relative path are refused, naming both
    p = _compile(tmp_path, tmp_path / "shaders" / "pbr", tmp_path / "shaders" / "ui", check=2)
    assert "pbr/base.frag" in p.stderr and "ui/base.frag" in p.stderr and "common folder" in p.stderr


def test_outputs_are_deterministic_and_stale_files_removed(tmp_path):
    _tree(tmp_path, {"t/a/gain.frag": OVERRIDE, "t/b/font.frag": FONT})
    _compile(tmp_path, tmp_path / "t")
    first = {q.relative_to(tmp_path / "out"): q.read_bytes() for q in (tmp_path / "out").rglob("*") if q.is_file()}
    (tmp_path / "t" / "b" / "font.frag").unlink()
    import shutil
    shutil.rmtree(tmp_path / "cache")
    _tree(tmp_path, {"t/b/font.frag": FONT})
    _compile(tmp_path, tmp_path / "t")
    again = {q.relative_to(tmp_path / "out"): q.read_bytes() for q in (tmp_path / "out").rglob("*") if q.is_file()}
    assert again == first
    (tmp_path / "t" / "b" / "font.frag").unlink()
    _compile(tmp_path, tmp_path / "t")
    assert not (tmp_path / "out" / "wgsl" / "b" / "font.frag.wgsl").exists()


SUBPASS = """#version 450
layout(input_attachment_index = 0, set = 0, binding = 1) uniform subpassInput albedo;
layout(input_attachment_index = 1, set = 0, binding = 2) uniform usubpassInput ids;
layout(input_attachment_index = 2, set = 0, binding = 3) uniform subpassInputMS depth_ms;
layout(location = 0) out vec4 o;
void main() { o = subpassLoad(albedo) + vec4(subpassLoad(ids)) + subpassLoad(depth_ms, 2); }
"""
VARYING_VERT = """#version 450
layout(location = 0) in vec2 pos;
layout(location = 3) out struct { vec4 color; vec2 uv; } Out;
layout(location = 5) out Extra { flat uint id; layout(location = 7) vec3 n; } extra;
void main() { Out.color = vec4(pos, 0, 1); Out.uv = pos; extra.id = 9u; extra.n = vec3(pos, 1); gl_Position = vec4(pos, 0, 1); }
"""
VARYING_FRAG = """#version 450
layout(location = 3) in struct { vec4 color; vec2 uv; } In;
layout(location = 5) in Extra { flat uint id; layout(location = 7) vec3 n; } extra;
layout(location = 0) out vec4 o;
void main() { o = In.color * In.uv.x + vec4(extra.n, float(extra.id)); }
"""
VARYING_MATRIX = """#version 450
layout(location = 0) in struct { mat2 m; } In;
layout(location = 0) out vec4 o;
void main() { o = vec4(In.m[0], In.m[1]); }
"""


def test_subpass_input_is_a_texel_fetch_at_the_fragment_for_every_naga_target(tmp_path):
    _tree(tmp_path, {"src/subpass.frag": SUBPASS})
    p = _compile(tmp_path, tmp_path / "src", "--require", "spirv,wgsl,hlsl,glsl310es")
    assert re.search(r"subpass\.frag +ok +ok +ok +unsupported +ok", p.stdout), p.stdout
    assert "glsl300es: multisampled texture 'depth_ms': GLSL ES 3.00 has no sampler2DMS" in p.stdout
    m = _manifest(tmp_path)["shaders"]["subpass.frag"]["targets"]
    assert "gap_fills" not in m["spirv"]
    for t in ("wgsl", "hlsl", "glsl310es"):
        assert m[t]["gap_fills"] == ["subpass_input"], t
    wgsl = (tmp_path / "out" / "wgsl" / "subpass.frag.wgsl").read_text()
    assert re.search(r"@group\(0\) @binding\(1\)\s*var \w+: texture_2d<f32>;", wgsl)
    assert re.search(r"@group\(0\) @binding\(2\)\s*var \w+: texture_2d<u32>;", wgsl)
    assert re.search(r"@group\(0\) @binding\(3\)\s*var \w+: texture_multisampled_2d<f32>;", wgsl)
    assert "@builtin(position)" in wgsl and wgsl.count("textureLoad(") == 3
    es = (tmp_path / "out" / "glsl310es" / "subpass.frag.glsl").read_text()
    assert es.count("texelFetch(") == 3 and "gl_FragCoord" in es
    # the shipped SPIR-V keeps the input attachments
    spv = subprocess.run(["spirv-dis", tmp_path / "out" / "spirv" / "subpass.frag.spv"], capture_output=True, text=True).stdout
    assert spv.count("SubpassData") == 3


def test_struct_varyings_are_flattened_to_one_location_per_member(tmp_path):
    _tree(tmp_path, {"src/v.vert": VARYING_VERT, "src/v.frag": VARYING_FRAG, "bad/m.frag": VARYING_MATRIX})
    p = _compile(tmp_path, tmp_path / "src")
    assert re.search(r"v\.vert +ok +ok +ok +ok +ok", p.stdout) and re.search(r"v\.frag +ok +ok +ok +ok +ok", p.stdout), p.stdout
    m = _manifest(tmp_path)["shaders"]
    assert m["v.vert"]["targets"]["wgsl"]["gap_fills"] == ["struct_varyings"]
    vert = (tmp_path / "out" / "wgsl" / "v.vert.wgsl").read_text()
    frag = (tmp_path / "out" / "wgsl" / "v.frag.wgsl").read_text()
    # naga alone dropped struct vertex outputs silently; every member is at its location now
    out_struct = re.search(r"struct VertexOutput \{(.*?)\}", vert, re.S).group(1)
    assert re.findall(r"@location\((\d+)\)", out_struct) == ["3", "4", "5", "7"]
    assert re.search(r"@location\(5\) @interpolate\(flat\) \w+: u32", out_struct)
    entry = re.search(r"fn main\((.*)\) ->", frag).group(1)
    assert re.findall(r"@location\((\d+)\)(?: @interpolate\(flat\))? \w+: (\w+<?\w*>?)", entry) == [
        ("3", "vec4<f32>"), ("4", "vec2<f32>"), ("5", "u32"), ("7", "vec3<f32>")]
    # a member the pass does not flatten is unsupported, naming it
    p = _compile(tmp_path, tmp_path / "bad", "--json", check=1)
    r = json.loads(p.stdout)["stages"]["m.frag"]["targets"]
    assert r["spirv"]["status"] == "ok"
    assert re.match(r"wgsl: struct varyings: stage input 'In': member 'm' is not a 32-bit scalar or vector", r["wgsl"]["reason"]), r
