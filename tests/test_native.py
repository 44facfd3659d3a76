"""toonflect-native (toolchain/native) and its Python client (toolchain/toonflect/native.py).

Needs the built binary (`make setup`, or `cargo build --release --locked` in
toolchain/native) and the Debian tools spirv-val, spirv-cross and glslangValidator.
"""
from __future__ import annotations

import json
import shutil
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "toolchain"))

from toonflect import native  # noqa: E402
from toonflect.native import NativeError, NativePool, decode_spirv, encode_spirv  # noqa: E402

TARGETS = ["wgsl", "hlsl", "glsl300es", "glsl310es"]

VERT = textwrap.dedent("""\
    #version 450
    layout(set = 0, binding = 0, std140) uniform Frame {
        mat4 view_proj;
        vec4 light_dir;
        float time;
        uint frame_index;
    } frame;
    layout(location = 0) in vec3 in_pos;
    layout(location = 1) in vec3 in_normal;
    layout(location = 2) in vec2 in_uv;
    layout(location = 0) out vec3 v_normal;
    layout(location = 1) out vec2 v_uv;
    layout(location = 2) flat out uint v_id;
    void main() {
        v_normal = in_normal;
        v_uv = in_uv;
        v_id = uint(gl_VertexIndex) + frame.frame_index;
        gl_Position = frame.view_proj * vec4(in_pos, 1.0);
    }
""")

FRAG = textwrap.dedent("""\
    #version 450
    #extension GL_EXT_samplerless_texture_functions : require
    layout(set = 0, binding = 0, std140) uniform Frame {
        mat4 view_proj;
        vec4 light_dir;
        float time;
        uint frame_index;
    } frame;
    layout(set = 1, binding = 0) uniform texture2D albedo_tex;
    layout(set = 1, binding = 1) uniform sampler albedo_smp;
    layout(set = 1, binding = 2) uniform utexture2D id_tex;
    layout(location = 0) in vec3 v_normal;
    layout(location = 1) in vec2 v_uv;
    layout(location = 2) flat in uint v_id;
    layout(location = 0) out vec4 out_color;
    layout(location = 1) out uvec2 out_ids;
    void main() {
        vec4 base = texture(sampler2D(albedo_tex, albedo_smp), v_uv);
        float ndl = max(dot(normalize(v_normal), -frame.light_dir.xyz), 0.0);
        float band = ndl > 0.5 ? 1.0 : 0.4 + 0.0 * frame.time;
        uint prev = texelFetch(id_tex, ivec2(gl_FragCoord.xy), 0).r;
        out_color = vec4(base.rgb * band, base.a);
        out_ids = uvec2(v_id, prev);
    }
""")

COMP = textwrap.dedent("""\
    #version 450
    layout(local_size_x = 64) in;
    layout(set = 0, binding = 0, std430) buffer Data { uint values[]; } data;
    layout(set = 0, binding = 1, std140) uniform Params { uint count; uint scale; uint pad1; uint pad2; } params;
    void main() {
        uint i = gl_GlobalInvocationID.x;
        if (i < params.count) { data.values[i] = data.values[i] * params.scale + 1u; }
    }
""")

# Push constants, a comparison sampler on a depth texture, cube and array textures, a UBO
# holding a struct array, a read-only SSBO, samplers in two groups.
FRAG_MORE = textwrap.dedent("""\
    #version 450
    layout(push_constant, std430) uniform PC { vec4 tint; uint mode; float bias; } pc;
    layout(set = 0, binding = 0) uniform texture2D shadow_map;
    layout(set = 0, binding = 1) uniform samplerShadow shadow_smp;
    layout(set = 0, binding = 2) uniform textureCube env_tex;
    layout(set = 0, binding = 3) uniform sampler lin_smp;
    layout(set = 0, binding = 4) uniform texture2DArray layers;
    layout(set = 2, binding = 5) uniform sampler point_smp;
    struct Light { vec4 color; vec4 dir; };
    layout(set = 1, binding = 0, std140) uniform Lights { Light lights[4]; vec4 ambient; } L;
    layout(set = 1, binding = 1, std430) readonly buffer Ramp { vec4 ramp[]; } ramp;
    layout(location = 0) in vec3 v_dir;
    layout(location = 0) out vec4 o;
    void main() {
        float s = texture(sampler2DShadow(shadow_map, shadow_smp), vec3(v_dir.xy, 0.5));
        vec4 e = texture(samplerCube(env_tex, lin_smp), v_dir);
        vec4 l = texture(sampler2DArray(layers, point_smp), vec3(v_dir.xy, 1.0));
        o = pc.tint * s * e + l + L.lights[pc.mode].color * L.ambient + ramp.ramp[1] * pc.bias;
    }
""")

# Storage images (rgba8 / rgba16f / r32ui), SSBO atomics, workgroup memory, push constants.
COMP_MORE = textwrap.dedent("""\
    #version 450
    layout(local_size_x = 8, local_size_y = 8) in;
    layout(set = 0, binding = 0, rgba8) uniform writeonly image2D out_img;
    layout(set = 0, binding = 1, std430) buffer Counter { uint count; uint hist[16]; } counter;
    layout(set = 0, binding = 2, rgba16f) uniform readonly image2D hdr;
    layout(set = 1, binding = 0, r32ui) uniform writeonly uimage2D ids;
    layout(push_constant) uniform PC { uint frame; } pc;
    shared uint tile[64];
    void main() {
        ivec2 p = ivec2(gl_GlobalInvocationID.xy);
        tile[gl_LocalInvocationIndex] = pc.frame;
        barrier();
        uint c = atomicAdd(counter.count, 1u);
        atomicAdd(counter.hist[c % 16u], 1u);
        vec4 h = imageLoad(hdr, p);
        imageStore(out_img, p, vec4(h.rgb, float(c + tile[0]) / 255.0));
        imageStore(ids, p, uvec4(c));
    }
""")

SHADERS = {
    "vert": ("toon.vert", "vert", VERT),
    "frag": ("toon.frag", "frag", FRAG),
    "comp": ("scale.comp", "comp", COMP),
    "frag_more": ("more.frag", "frag", FRAG_MORE),
    "comp_more": ("more.comp", "comp", COMP_MORE),
}


def _need_tools():
    missing = [t for t in ("spirv-val", "spirv-cross", "glslangValidator") if shutil.which(t) is None]
    if missing:
        pytest.skip(f"Debian tools missing: {missing}")


@pytest.fixture(scope="module")
def pool():
    if not native.native_binary().is_file():
        pytest.fail(f"{native.native_binary()} is missing: run `make setup` (cargo build --release --locked "
                    "in toolchain/native)")
    with NativePool(2) as p:
        yield p


@pytest.fixture(scope="module")
def compiled(pool):
    reqs = [{"op": "glsl_to_spirv", "source": src, "stage": st, "name": name, "target_env": "vulkan1.1"}
            for name, st, src in SHADERS.values()]
    resps = pool.run(reqs)
    out = {}
    for key, resp in zip(SHADERS, resps):
        assert resp["ok"], (key, resp["log"])
        out[key] = resp
    return out


@pytest.fixture(scope="module")
def translated(pool, compiled):
    reqs = [{"op": "naga_translate", "spirv": compiled[k]["spirv"], "stage": SHADERS[k][1], "targets": TARGETS}
            for k in SHADERS]
    return dict(zip(SHADERS, pool.run(reqs)))


def _write(tmp_path: Path, name: str, data: bytes) -> Path:
    p = tmp_path / name
    p.write_bytes(data)
    return p


def _cross(path: Path) -> dict:
    out = subprocess.run(["spirv-cross", str(path), "--reflect"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def _descriptor_bindings(refl: dict) -> list[tuple]:
    """(set, binding, kind) of every descriptor, plus ('push', size) for push constants."""
    res = []
    for kind in ("ubos", "ssbos", "textures", "separate_images", "separate_samplers", "images"):
        for e in refl.get(kind, []):
            fmt = e.get("format") if kind == "images" else None
            res.append((e["set"], e["binding"], kind, fmt))
    for e in refl.get("push_constants", []):
        res.append((-1, -1, "push_constant", None))
    return sorted(res)


def _spirv_val(path: Path) -> subprocess.CompletedProcess:
    return subprocess.run(["spirv-val", "--target-env", "vulkan1.1", str(path)], capture_output=True, text=True)


# --------------------------------------------------------------------------------------------

def test_version():
    v = native.versions()
    assert v["glslang"] == "12.0.0"
    assert v["naga"].startswith("30.0.")
    assert v["spirv_tools"].startswith("SPIRV-Tools v")
    assert v["native"]
    assert native.versions() == v


def test_glsl_matches_glslang_validator(tmp_path, compiled):
    """Same bytes as `glslangValidator -V --target-env vulkan1.1` (SPIR-V 1.3, no debug info)."""
    _need_tools()
    for key, (name, st, src) in SHADERS.items():
        f = tmp_path / name
        f.write_text(src)
        out = tmp_path / (name + ".spv")
        subprocess.run(["glslangValidator", "-V", "--target-env", "vulkan1.1", "-S", st, str(f), "-o", str(out)],
                       check=True, capture_output=True)
        ours = decode_spirv(compiled[key]["spirv"])
        assert ours == out.read_bytes(), key
        assert ours[4:8] == bytes([0, 3, 1, 0])      # SPIR-V 1.3


def test_spirv_validate(pool, compiled):
    resps = pool.run([{"op": "spirv_validate", "spirv": r["spirv"], "target_env": "vulkan1.1"}
                      for r in compiled.values()])
    for r in resps:
        assert r["ok"], r["log"]
    bad = pool.run([{"op": "spirv_validate", "spirv": encode_spirv(b"\x03\x02\x23\x07" + b"\0" * 16)}])[0]
    assert not bad["ok"] and bad["log"].startswith("error: line ")


def test_translate_all_targets(translated):
    for key, resp in translated.items():
        assert resp["ok"], (key, resp["log"])
        for t in TARGETS:
            out = resp["outputs"][t]
            stage = SHADERS[key][1]
            if t == "glsl300es" and (stage == "comp" or key == "frag_more"):
                # compute shaders and SSBOs do not exist in GLSL ES 3.00
                assert not out["ok"] and out["unsupported"], (key, t, out)
                continue
            assert out["ok"], (key, t, out["log"])
            assert out["unsupported"] is None
            assert out["text"]
            assert out["validated_by"] == {"wgsl": ["naga"], "hlsl": ["glslang-hlsl"],
                                           "glsl300es": ["glslang-es"], "glsl310es": ["glslang-es"]}[t]
    comp300 = translated["comp"]["outputs"]["glsl300es"]
    assert "compute" in comp300["unsupported"]


def test_reflection_matches_spirv_cross(tmp_path, compiled, translated):
    _need_tools()
    for key in SHADERS:
        spv = _write(tmp_path, key + ".spv", decode_spirv(compiled[key]["spirv"]))
        cross = _cross(spv)
        refl = translated[key]["reflection"]
        ours = {(r["set"], r["binding"]): r for r in refl["resources"]}
        blocks = cross.get("ubos", []) + cross.get("ssbos", [])
        for b in blocks:
            mine = ours[(b["set"], b["binding"])]
            members = cross["types"][b["type"]]["members"]
            assert [m["name"] for m in mine["members"]] == [m["name"] for m in members], key
            assert [m["offset"] for m in mine["members"]] == [m["offset"] for m in members], key
            assert mine["type_name"] == b["name"]   # spirv-cross names blocks by type
            assert mine["declared_size"] == b["block_size"], key
            if b.get("readonly"):
                assert mine["access"] == "read", key
        for pc in cross.get("push_constants", []):
            members = cross["types"][pc["type"]]["members"]
            assert [m["offset"] for m in refl["push_constants"]["members"]] == [m["offset"] for m in members]
        # every descriptor spirv-cross sees, we report, with the same set/binding
        assert sorted(ours) == sorted((s, b) for s, b, k, _ in _descriptor_bindings(cross) if k != "push_constant")
        # interface variables by location, with their SPIR-V names
        assert [(i["location"], i["name"]) for i in refl["inputs"]] == \
            sorted((i["location"], i["name"]) for i in cross.get("inputs", []) if "location" in i)
        assert [(o["location"], o["name"]) for o in refl["outputs"]] == \
            sorted((o["location"], o["name"]) for o in cross.get("outputs", []) if "location" in o)


def test_reflection_shape(translated):
    r = translated["frag"]["reflection"]
    assert r["stage"] == "frag" and r["entry_point"] == "main" and r["workgroup_size"] is None
    ubo = r["resources"][0]
    assert (ubo["set"], ubo["binding"], ubo["kind"], ubo["name"], ubo["type_name"]) == \
        (0, 0, "uniform_buffer", "frame", "Frame")
    assert [(m["name"], m["offset"], m["size"], m["type"]) for m in ubo["members"]] == [
        ("view_proj", 0, 64, "mat4x4<f32>"), ("light_dir", 64, 16, "vec4<f32>"),
        ("time", 80, 4, "f32"), ("frame_index", 84, 4, "u32")]
    kinds = [(x["set"], x["binding"], x["kind"]) for x in r["resources"]]
    assert kinds == [(0, 0, "uniform_buffer"), (1, 0, "texture"), (1, 1, "sampler"), (1, 2, "texture")]
    assert r["resources"][3]["sample_type"] == "uint" and r["resources"][1]["dim"] == "2d"
    assert r["outputs"] == [{"location": 0, "name": "out_color", "type": "vec4<f32>"},
                            {"location": 1, "name": "out_ids", "type": "vec2<u32>"}]
    assert r["inputs"][2]["interpolation"] == "flat"
    assert r["builtins"]["inputs"] == ["position"]
    c = translated["comp"]["reflection"]
    assert c["workgroup_size"] == [64, 1, 1]
    ssbo = c["resources"][0]
    assert ssbo["kind"] == "storage_buffer" and ssbo["access"] == "read_write"
    assert ssbo["members"][0]["size"] is None and ssbo["members"][0]["stride"] == 4
    m = translated["frag_more"]["reflection"]
    assert m["push_constants"]["size"] == 32
    assert [x["name"] for x in m["push_constants"]["members"]] == ["tint", "mode", "bias"]
    byb = {(x["set"], x["binding"]): x for x in m["resources"]}
    assert byb[(0, 0)]["sample_type"] == "depth" and byb[(0, 1)]["comparison"] is True
    assert byb[(0, 2)]["dim"] == "cube" and byb[(0, 4)]["arrayed"] is True
    assert byb[(1, 0)]["members"][0]["stride"] == 32 and byb[(1, 0)]["members"][0]["length"] == 4
    assert byb[(1, 1)]["access"] == "read"
    cm = {(x["set"], x["binding"]): x for x in translated["comp_more"]["reflection"]["resources"]}
    assert (cm[(0, 0)]["kind"], cm[(0, 0)]["format"], cm[(0, 0)]["access"]) == ("storage_texture", "rgba8unorm", "write")
    assert cm[(0, 2)]["format"] == "rgba16float" and cm[(1, 0)]["format"] == "r32uint"


def test_hlsl_sampler_heap_bindings(translated):
    b = translated["frag"]["outputs"]["hlsl"]["bindings"]
    assert b["sampler_heap"] == {"name": "nagaSamplerHeap", "register": "s0", "space": 250, "size": 2048}
    assert b["comparison_sampler_heap"]["space"] == 251
    assert b["sampler_index_arrays"] == [{"group": 1, "name": "nagaGroup1SamplerIndexArray", "register": "t1",
                                          "space": 252, "min_length": 2}]
    assert b["samplers"] == [{"set": 1, "binding": 1, "name": "albedo_smp", "comparison": False,
                              "heap": "nagaSamplerHeap", "index_array": "nagaGroup1SamplerIndexArray", "index": 1}]
    text = translated["frag"]["outputs"]["hlsl"]["text"]
    assert "nagaSamplerHeap[nagaGroup1SamplerIndexArray[1]]" in text
    assert "StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t1, space252);" in text
    assert "register(t0, space1)" in text and "register(t2, space1)" in text
    more = translated["frag_more"]["outputs"]["hlsl"]
    assert more["bindings"]["push_constants"]["register"] == "b0"
    assert more["bindings"]["push_constants"]["space"] == 254
    assert "register(b0, space254)" in more["text"]
    assert {s["index"] for s in more["bindings"]["samplers"]} == {1, 3, 5}
    assert [a["group"] for a in more["bindings"]["sampler_index_arrays"]] == [0, 2]
    assert "nagaComparisonSamplerHeap[nagaGroup0SamplerIndexArray[1]]" in more["text"]
    assert translated["frag"]["outputs"]["hlsl"]["entry_point"] == "main"


def test_hlsl_bindings_match_text(translated):
    """Every reported register is the one naga wrote (naga omits `, space0`)."""
    import re
    for key in SHADERS:
        h = translated[key]["outputs"]["hlsl"]
        decls = {}
        for m in re.finditer(r"(\w+)(?:\[\d+\])?\s*:\s*register\((\w)(\d+)(?:,\s*space(\d+))?\)", h["text"]):
            decls[m.group(1)] = (m.group(2) + m.group(3), int(m.group(4) or 0))
        for r in h["bindings"]["resources"]:
            assert decls[r["name"]] == (r["register"], r["space"]), (key, r)
        for a in h["bindings"]["sampler_index_arrays"]:
            assert decls[a["name"]] == (a["register"], a["space"]), (key, a)
        if h["bindings"]["sampler_heap"]:
            assert decls["nagaSamplerHeap"] == ("s0", 250)
        pc = h["bindings"]["push_constants"]
        if pc:
            assert decls[pc["name"]] == (pc["register"], pc["space"])


def test_glsl_es_bindings(translated):
    b = translated["frag"]["outputs"]["glsl300es"]["bindings"]
    assert b["uniform_blocks"] == [{"name": "Frame_block_0Fragment", "set": 0, "binding": 0, "variable": "frame"}]
    s = {x["name"]: x for x in b["samplers"]}
    assert s["_group_1_binding_0_fs"]["texture"] == [1, 0] and s["_group_1_binding_0_fs"]["sampler"] == [1, 1]
    assert s["_group_1_binding_2_fs"]["sampler"] is None
    assert [v["location"] for v in b["varyings"]["inputs"]] == [0, 1, 2]
    assert [v["name"] for v in b["varyings"]["outputs"]] == ["_fs2p_location0", "_fs2p_location1"]
    vb = translated["vert"]["outputs"]["glsl300es"]["bindings"]
    assert [a["name"] for a in vb["attributes"]] == ["_p2vs_location0", "_p2vs_location1", "_p2vs_location2"]
    cb = translated["comp"]["outputs"]["glsl310es"]["bindings"]
    assert cb["storage_blocks"][0]["set"] == 0 and cb["storage_blocks"][0]["binding"] == 0
    assert cb["storage_blocks"][0]["gl_binding"] == 0
    more = translated["comp_more"]["outputs"]["glsl310es"]
    assert [(i["image"], i["gl_binding"]) for i in more["bindings"]["images"]] == [([0, 0], 0), ([0, 2], 1), ([1, 0], 2)]
    assert "layout(binding = 2,r32ui) writeonly uniform highp uimage2D _group_1_binding_0_cs;" in more["text"]
    assert "binding" not in translated["frag"]["outputs"]["glsl310es"]["text"].replace("_binding_", "")
    pc = translated["frag_more"]["outputs"]["glsl310es"]["bindings"]
    assert pc["push_constant"] is not None and len(pc["push_constant_items"]) == 3


def test_round_trips_to_vulkan(tmp_path, pool, compiled, translated):
    """hlsl_to_spirv / wgsl_to_spirv give valid Vulkan 1.1 SPIR-V with the original bindings."""
    _need_tools()
    reqs, keys = [], []
    for key in SHADERS:
        st = SHADERS[key][1]
        h = translated[key]["outputs"]["hlsl"]
        reqs.append({"op": "hlsl_to_spirv", "source": h["text"], "stage": st, "entry": h["entry_point"],
                     "invert_y": True, "storage_texture_formats": h["bindings"]["storage_texture_formats"]})
        reqs.append({"op": "wgsl_to_spirv", "source": translated[key]["outputs"]["wgsl"]["text"], "stage": st})
        keys += [(key, "hlsl"), (key, "wgsl")]
    for (key, via), resp in zip(keys, pool.run(reqs)):
        assert resp["ok"], (key, via, resp["log"])
        original = _descriptor_bindings(_cross(_write(tmp_path, f"{key}.spv", decode_spirv(compiled[key]["spirv"]))))
        path = _write(tmp_path, f"{key}.{via}.spv", decode_spirv(resp["spirv"]))
        v = _spirv_val(path)
        assert v.returncode == 0, (key, via, v.stdout + v.stderr)
        got = _descriptor_bindings(_cross(path))
        assert got == original, (key, via)
        if via == "hlsl":
            assert isinstance(resp["rewrites"], list)


def test_hlsl_rewrites_reported(pool, translated):
    frag = translated["frag"]["outputs"]["hlsl"]
    vert = translated["vert"]["outputs"]["hlsl"]
    comp = translated["comp_more"]["outputs"]["hlsl"]
    assert "sampler_heap" in frag["glslang_rewrites"]
    assert "static_call_init" in vert["glslang_rewrites"]
    assert {"push_constant", "storage_image_format", "array_zero_value"} <= set(comp["glslang_rewrites"])
    # the shipped text is never rewritten
    assert "nagaSamplerHeap" in frag["text"] and "[[spv::" not in comp["text"]
    r = pool.run([{"op": "hlsl_to_spirv", "source": frag["text"], "stage": "frag", "entry": "main",
                   "return_rewritten": True}])[0]
    assert r["ok"] and "SamplerState albedo_smp : register(s1, space1);" in r["rewritten_source"]


def test_error_location_from_line_directive(pool):
    src = ("#version 450\n#extension GL_GOOGLE_include_directive : require\n"
           "layout(location = 0) out vec4 o;\n"
           '#line 1 "include/toon/ramp.glsl"\n'
           "float ramp(float x) {\n    return x * undefined_thing;\n}\n"
           '#line 4 "shaders/toon.frag"\n'
           "void main() { o = vec4(ramp(0.5)); }\n")
    r = pool.run([{"op": "glsl_to_spirv", "source": src, "stage": "frag", "name": "shaders/toon.frag"}])[0]
    assert not r["ok"] and r["spirv"] is None
    assert "ERROR: include/toon/ramp.glsl:2: 'undefined_thing' : undeclared identifier" in r["log"]
    src2 = "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec3(1.0); }\n"
    r2 = pool.run([{"op": "glsl_to_spirv", "source": src2, "stage": "frag", "name": "shaders/x.frag"}])[0]
    assert not r2["ok"] and "ERROR: shaders/x.frag:3:" in r2["log"]


def test_deterministic(compiled, translated):
    """Same input -> same bytes and text, in a fresh process and in the same one."""
    with NativePool(1) as p:
        reqs = [{"op": "glsl_to_spirv", "source": src, "stage": st, "name": name} for name, st, src in SHADERS.values()]
        a = p.run(reqs)
        b = p.run(reqs)
        assert a == b
        assert [r["spirv"] for r in a] == [compiled[k]["spirv"] for k in SHADERS]
        treqs = [{"op": "naga_translate", "spirv": compiled[k]["spirv"], "stage": SHADERS[k][1], "targets": TARGETS}
                 for k in SHADERS]
        t1 = p.run(treqs)
        t2 = p.run(treqs)
        assert t1 == t2
        assert t1 == [translated[k] for k in SHADERS]
        assert json.dumps(t1) == json.dumps([translated[k] for k in SHADERS])   # key order too


def test_bad_requests_do_not_kill_the_server(pool):
    resps = pool.run([
        {"op": "nope"},
        {"op": "glsl_to_spirv", "stage": "frag"},
        {"op": "glsl_to_spirv", "source": "x", "stage": "geom"},
        {"op": "naga_translate", "spirv": "!!!", "stage": "frag"},
        {"op": "naga_translate", "spirv": encode_spirv(b"\x03\x02\x23\x07" + b"\x01" * 64), "stage": "frag"},
        {"op": "naga_translate", "spirv": encode_spirv(b"abc"), "stage": "frag"},
        {"op": "wgsl_to_spirv", "source": "fn main( {", "stage": "frag"},
        {"op": "hlsl_to_spirv", "source": "float4 main() : SV_Target { return undefined; }", "stage": "frag"},
        {"op": "glsl_es_check", "source": "#version 300 es\nvoid main() { gl_FragColor = 1; }\n", "stage": "frag"},
        {"op": "spirv_validate", "spirv": encode_spirv(b"")},
        {"op": "naga_translate", "spirv": encode_spirv(b""), "stage": "frag", "targets": ["msl"]},
    ])
    assert all(r["ok"] is False for r in resps), resps
    assert "unknown op" in resps[0]["error"]
    assert "source" in resps[1]["error"]
    assert "geom" in resps[2]["error"]
    assert "base64" in resps[3]["error"]
    assert "naga spv-in" in resps[4]["log"]
    assert "multiple of 4" in resps[5]["error"]
    assert resps[6]["log"]
    assert "ERROR" in resps[7]["log"]
    assert "ERROR" in resps[8]["log"]
    assert "msl" in resps[10]["error"]
    # raw protocol: a malformed line gets an error line, then the server goes on
    proc = subprocess.run([str(native.native_binary()), "serve"], input=b'{not json\n[1,2]\n{"id":7,"op":"version"}\n',
                          capture_output=True, timeout=60)
    lines = [json.loads(x) for x in proc.stdout.splitlines()]
    assert proc.returncode == 0 and len(lines) == 3
    assert lines[0]["ok"] is False and lines[0]["id"] is None and "bad JSON" in lines[0]["error"]
    assert lines[1]["ok"] is False
    assert lines[2]["id"] == 7 and lines[2]["ok"] and lines[2]["versions"]["glslang"] == "12.0.0"


def test_glsl_es_check(pool, translated):
    for key in ("vert", "frag"):
        for t in ("glsl300es", "glsl310es"):
            r = pool.run([{"op": "glsl_es_check", "source": translated[key]["outputs"][t]["text"],
                           "stage": SHADERS[key][1]}])[0]
            assert r["ok"], r["log"]


def test_batch_op(pool, compiled):
    r = pool.run([{"op": "batch", "requests": [
        {"id": "a", "op": "spirv_validate", "spirv": compiled["frag"]["spirv"]},
        {"id": "b", "op": "nope"},
    ]}])[0]
    assert r["ok"] is False
    assert [x["id"] for x in r["responses"]] == ["a", "b"]
    assert r["responses"][0]["ok"] and not r["responses"][1]["ok"]


def test_pool_spreads_and_orders(compiled):
    with NativePool(3) as p:
        reqs = [{"op": "spirv_validate", "spirv": compiled[k]["spirv"]} for k in SHADERS] * 7
        resps = p.run(reqs)
        assert len(resps) == len(reqs) and all(r["ok"] for r in resps)
        assert "id" not in resps[0]
        assert sum(w.proc is not None for w in p._workers) == 3
    with NativePool(4) as p:
        p.run([{"op": "version"}])
        assert sum(w.proc is not None for w in p._workers) == 1       # started lazily


FAKE = """#!{python}
import json, sys, os
if sys.argv[1] == "version":
    print(json.dumps({{"glslang": "fake"}})); sys.exit(0)
for line in sys.stdin:
    req = json.loads(line)
    if req.get("op") == "die":
        sys.stderr.write("fake worker dying\\n"); sys.stderr.flush()
        os._exit(3)
    if req.get("op") == "hang":
        import time; time.sleep(60)
    sys.stdout.write(json.dumps({{"id": req["id"], "ok": True, "pid": os.getpid()}}) + "\\n"); sys.stdout.flush()
"""


def test_worker_death_is_reported_and_restarted(tmp_path, monkeypatch):
    fake = tmp_path / "fake-native"
    fake.write_text(FAKE.format(python=sys.executable))
    fake.chmod(0o755)
    monkeypatch.setenv("TOONFLECT_NATIVE", str(fake))
    with NativePool(1) as p:
        first = p.run([{"op": "x"}])[0]
        with pytest.raises(NativeError) as e:
            p.run([{"op": "x"}, {"op": "die", "name": "shaders/boom.frag"}, {"op": "x"}])
        msg = str(e.value)
        assert "op='die'" in msg and "shaders/boom.frag" in msg and "exit code 3" in msg
        assert "fake worker dying" in msg
        again = p.run([{"op": "x"}])[0]
        assert again["ok"] and again["pid"] != first["pid"]
    with NativePool(1, timeout=0.5) as p:
        with pytest.raises(NativeError, match="timed out"):
            p.run([{"op": "hang"}])
        assert p.run([{"op": "x"}])[0]["ok"]


def test_missing_binary(tmp_path, monkeypatch):
    monkeypatch.setenv("TOONFLECT_NATIVE", str(tmp_path / "nope"))
    with pytest.raises(NativeError, match="make setup"):
        native.versions()
    with NativePool(1) as p:
        with pytest.raises(NativeError, match="make setup"):
            p.run([{"op": "version"}])


def test_timings(compiled):
    """Per-request costs (printed; see docs/native-protocol.md). Loose bounds only."""
    frag = {"op": "glsl_to_spirv", "source": FRAG, "stage": "frag", "name": "toon.frag"}
    with NativePool(1) as p:
        p.run([{"op": "version"}])                     # process start, outside the timing
        t0 = time.perf_counter()
        p.run([frag])
        first = time.perf_counter() - t0
        n = 50
        t0 = time.perf_counter()
        for _ in range(n):
            p.run([frag])
        later = (time.perf_counter() - t0) / n
        tr = {"op": "naga_translate", "spirv": compiled["frag"]["spirv"], "stage": "frag", "targets": TARGETS}
        p.run([tr])
        t0 = time.perf_counter()
        for _ in range(20):
            p.run([tr])
        translate = (time.perf_counter() - t0) / 20
    print(f"\nglsl_to_spirv first {first * 1e3:.1f} ms, then {later * 1e3:.2f} ms; "
          f"naga_translate (4 targets, validated) {translate * 1e3:.2f} ms")
    assert later < 0.05 and translate < 0.5


def test_naga_translate_reports_gap_fills_and_sampler_offset(pool):
    """The passes on naga's input are named in the reply: gap_fills (top level and in the
    reflection), combined_samplers with the requested sampler_binding_offset; a bad offset is
    a refused request, not a crash."""
    src = textwrap.dedent("""\
        #version 450
        layout(input_attachment_index = 0, set = 0, binding = 1) uniform subpassInput a;
        layout(set = 0, binding = 2) uniform sampler2D t;
        layout(location = 2) in struct { vec4 c; vec2 uv; } In;
        layout(location = 0) out vec4 o;
        void main() { o = subpassLoad(a) * In.c + texture(t, In.uv); }
        """)
    spv = pool.call({"op": "glsl_to_spirv", "source": src, "stage": "frag", "name": "f.frag", "target_env": "vulkan1.1"})
    assert spv["ok"], spv["log"]
    r = pool.call({"op": "naga_translate", "spirv": spv["spirv"], "sampler_binding_offset": 10})
    assert r["ok"], r["log"]
    assert r["gap_fills"] == ["subpass_input", "struct_varyings"] == r["reflection"]["gap_fills"]
    assert [(c["name"], c["binding"], c["sampler_binding"]) for c in r["combined_samplers"]] == [("t", 2, 12)]
    assert sorted(i["location"] for i in r["reflection"]["inputs"]) == [2, 3]
    bad = pool.call({"op": "naga_translate", "spirv": spv["spirv"], "sampler_binding_offset": -1})
    assert bad["ok"] is False and "sampler_binding_offset must be a non-negative integer" in bad["error"]
