"""The cross-compiling toolchain, end to end through the real `toonflect` command:
every output validated, the manifest's interface equal to the SPIR-V reference's,
errors at the canonical file and line, determinism, the cache, concurrent builds."""
from __future__ import annotations

import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from conftest import ROOT, toonflect

TARGETS = ["spirv", "wgsl", "hlsl", "glsl300es", "glsl310es"]
REQUIRED_VALIDATORS = {"spirv": ["spirv-val"], "wgsl": ["naga"], "hlsl": ["glslang-hlsl"],
                       "glsl300es": ["glslang-es"], "glsl310es": ["glslang-es"]}


def stages(manifest):
    for tname, t in manifest["techniques"].items():
        for vname, v in t["variants"].items():
            for sname, s in v["stages"].items():
                yield f"{tname}/{vname}/{sname}", s


# ----------------------------------------------------------------------------- outputs
def test_variants_that_compile_a_stage_alike_share_its_file(built_pack):
    """A stage's file is named by the values of the axes that touch it only, so the variants
    that compile it alike share one file (a stage no axis touches: beside the variant folders);
    every file of the pack is some manifest entry's, and within a technique no two files have
    the same bytes."""
    pack, _, manifest = built_pack
    paths = set()
    for key, s in stages(manifest):
        tname, vname, sname = key.split("/")
        feats = manifest["techniques"][tname]["variants"][vname]["features"]
        axes = sorted(a for a, f in manifest["techniques"][tname]["features"].items() if sname in f["stages"])
        folder = "/".join([tname] + (["_".join(f"{a}-{feats[a]}" for a in axes)] if axes else []))
        for t, te in s["targets"].items():
            if te.get("status") != "ok":
                continue
            assert te["path"].startswith(f"{t}/{folder}/{sname}"), (key, t, te["path"])
            paths.add(te["path"])
            if te.get("mediump"):
                paths.add(te["mediump"]["path"])
    files = {p.relative_to(pack).as_posix() for p in pack.rglob("*") if p.is_file() and p.name != "manifest.json"
             and not p.name.startswith(".")}
    assert files == paths
    seen = {}
    for f in sorted(files):
        k = (f.split("/")[1], hashlib.sha256((pack / f).read_bytes()).hexdigest())
        assert k not in seen, f"{f} has the bytes of {seen[k]}"
        seen[k] = f


def test_every_output_exists_and_is_validated(built_pack):
    pack, report, manifest = built_pack
    n = 0
    for key, s in stages(manifest):
        for t in TARGETS:
            te = s["targets"][t]
            assert te["status"] == "ok", (key, t, te)
            assert set(REQUIRED_VALIDATORS[t]) <= set(te["validated_by"]), (key, t)
            f = pack / te["path"]
            assert f.is_file() and f.stat().st_size > 0
            import hashlib
            assert hashlib.sha256(f.read_bytes()).hexdigest() == te["sha256"]
            n += 1
    assert n >= 5 * 10
    assert report["variants"] == sum(len(t["variants"]) for t in manifest["techniques"].values())


def test_outputs_pass_the_standalone_validators(built_pack):
    """Independent of the in-process validators: spirv-val and glslangValidator processes."""
    pack, _, manifest = built_pack
    for key, s in stages(manifest):
        spv = pack / s["targets"]["spirv"]["path"]
        p = subprocess.run(["spirv-val", "--target-env", "vulkan1.1", spv], capture_output=True, text=True)
        assert p.returncode == 0, (key, p.stdout, p.stderr)
        stage = {"vertex": "vert", "fragment": "frag", "compute": "comp"}[s["stage"]]
        for t in ("glsl300es", "glsl310es"):
            p = subprocess.run(["glslangValidator", "-S", stage, pack / s["targets"][t]["path"]],
                               capture_output=True, text=True)
            assert p.returncode == 0, (key, t, p.stdout)
        if shutil.which("tint"):
            p = subprocess.run(["tint", "--format", "wgsl", "-o", "/dev/null", pack / s["targets"]["wgsl"]["path"]],
                               capture_output=True, text=True)
            assert p.returncode == 0, (key, p.stdout, p.stderr)


def _reflect(spv: Path) -> dict:
    p = subprocess.run(["spirv-cross", str(spv), "--reflect"], capture_output=True, text=True, check=True)
    return json.loads(p.stdout)


def _spirv_cross_resources(r: dict) -> dict:
    out = {}
    for kind, key in (("ubos", "uniform_buffer"), ("ssbos", "storage_buffer"), ("separate_images", "texture"),
                      ("separate_samplers", "sampler"), ("images", "storage_texture")):
        for res in r.get(kind, []):
            out[(res["set"], res["binding"])] = (key, res)
    return out


def test_manifest_interface_matches_spirv_reference(built_pack):
    pack, _, manifest = built_pack
    for key, s in stages(manifest):
        r = _reflect(pack / s["targets"]["spirv"]["path"])
        ref = _spirv_cross_resources(r)
        mine = {(x["set"], x["binding"]): x for x in s["resources"]}
        assert set(mine) == set(ref), key
        for sb, (kind, res) in ref.items():
            assert mine[sb]["kind"] == kind, (key, sb)
            if kind == "uniform_buffer":
                t = r["types"][res["type"]]
                assert mine[sb]["size"] == res["block_size"], (key, sb)
                members = {m["name"]: m["offset"] for m in t["members"]}
                assert {m["name"]: m["offset"] for m in mine[sb]["members"]} == members, (key, sb)
        ins = sorted((i["location"], i["name"]) for i in r.get("inputs", []) if "location" in i)
        outs = sorted(o["location"] for o in r.get("outputs", []) if "location" in o)
        assert sorted(i["location"] for i in s["inputs"]) == [l for l, _ in ins], key
        assert sorted(o["location"] for o in s["outputs"]) == outs, key


def test_target_bindings_round_trip_to_the_same_sets_and_bindings(built_pack, tmp_path):
    """WGSL and HLSL compiled back to SPIR-V (naga; glslang's HLSL front end) carry the
    canonical set/binding of every resource, as the manifest says."""
    sys.path.insert(0, str(ROOT / "toolchain"))
    from toonflect import native
    import base64
    pack, _, manifest = built_pack
    reqs, keys = [], []
    for key, s in stages(manifest):
        st = {"vertex": "vert", "fragment": "frag", "compute": "comp"}[s["stage"]]
        wg = s["targets"]["wgsl"]
        reqs.append({"op": "wgsl_to_spirv", "source": (pack / wg["path"]).read_text(), "stage": st})
        keys.append((key, "wgsl", s))
        hl = s["targets"]["hlsl"]
        reqs.append({"op": "hlsl_to_spirv", "source": (pack / hl["path"]).read_text(), "stage": st,
                     "entry": hl["entry_point"], "invert_y": True})
        keys.append((key, "hlsl", s))
    with native.NativePool() as pool:
        resps = pool.run(reqs)
    for (key, t, s), resp in zip(keys, resps):
        assert resp["ok"], (key, t, resp.get("log"))
        spv = tmp_path / "x.spv"
        spv.write_bytes(base64.b64decode(resp["spirv"]))
        refl = _reflect(spv)
        got = _spirv_cross_resources(refl)
        # the stage interface keeps its locations (vertex inputs, varyings, colour outputs);
        # glslang's HLSL front end drops inputs the stage never reads
        got_in = {i["location"] for i in refl.get("inputs", []) if "location" in i}
        assert got_in <= {i["location"] for i in s["inputs"]}, (key, t, "inputs")
        if t == "wgsl" or s["stage"] == "vertex":
            assert got_in == {i["location"] for i in s["inputs"]}, (key, t, "inputs")
        assert sorted(o["location"] for o in refl.get("outputs", []) if "location" in o) == \
            sorted(o["location"] for o in s["outputs"]), (key, t, "outputs")
        used = {(x["set"], x["binding"]) for x in s["resources"] if x["used"]}
        declared = {(x["set"], x["binding"]) for x in s["resources"]}
        assert used <= set(got) <= declared, (key, t)      # the round trips may drop unused ones
        for x in s["resources"]:
            if (x["set"], x["binding"]) not in got:
                continue
            if t == "wgsl":
                assert x["targets"]["wgsl"] == {"group": x["set"], "binding": x["binding"]}
            if x["kind"] == "uniform_buffer":
                assert got[(x["set"], x["binding"])][1]["block_size"] == x["size"], (key, t)


def test_glsl_es_binding_names_exist_in_the_text(built_pack):
    pack, _, manifest = built_pack
    for key, s in stages(manifest):
        for t in ("glsl300es", "glsl310es"):
            te = s["targets"][t]
            text = (pack / te["path"]).read_text()
            for b in te["uniform_blocks"]:
                assert re.search(rf"\buniform\s+{re.escape(b['name'])}\b", text), (key, t, b)
            for smp in te["samplers"]:
                assert re.search(rf"\buniform\s+(?:\w+\s+)*\w*sampler\w*\s+{re.escape(smp['name'])}\s*;", text), (key, t, smp)
            units = [smp["unit"] for smp in te["samplers"]]
            assert units == list(range(len(units)))
            for r in s["resources"]:
                g = r["targets"][t]
                if not r["used"] and g == {"declared": False}:
                    continue          # naga's GLSL writer drops unused resources
                if r["kind"] == "uniform_buffer":
                    assert g["block"] in {b["name"] for b in te["uniform_blocks"]}
                elif r["kind"] in ("texture", "sampler"):
                    assert g["sampler_uniforms"], (key, t, r["name"])


def test_hlsl_resource_entries_name_what_the_text_declares(built_pack):
    """Every resource's `targets.hlsl` says where the shipped HLSL puts it: a register and space
    its declaration carries, or, for a sampler, the heap slot its `static const SamplerState`
    reads (never an empty entry for a resource the text declares)."""
    pack, _, manifest = built_pack
    seen = set()
    for key, s in stages(manifest):
        text = (pack / s["targets"]["hlsl"]["path"]).read_text()
        for r in s["resources"]:
            h = r["targets"]["hlsl"]
            declared = re.search(rf"\b{re.escape(r['name'])}\b", text)
            if not declared:
                continue
            assert h, (key, r["name"], "empty hlsl entry for a declared resource")
            seen.add(r["kind"])
            if r["kind"] == "sampler":
                assert re.search(rf"SamplerState\s+{re.escape(r['name'])}\s*=\s*{h['heap']}"
                                 rf"\[{h['index_array']}\[{h['index']}\]\]", text), (key, r["name"], h)
                assert re.search(rf"{h['heap']}\[\d+\]\s*:\s*register\({h['heap_register']},\s*space{h['heap_space']}\)",
                                 text), (key, h)
            else:
                space = f", space{h['space']}" if h["space"] else ""
                assert re.search(rf"\b{re.escape(h['name'])}\s*:\s*register\({h['register']}(?:{space})?\)", text), (key, r["name"], h)
    assert {"sampler", "texture", "uniform_buffer"} <= seen



def test_manifest_matches_its_schema(built_pack):
    import jsonschema
    schema = json.loads((ROOT / "docs" / "schemas" / "manifest.schema.json").read_text())
    jsonschema.Draft202012Validator(schema).validate(built_pack[2])


def test_committed_pack_is_up_to_date():
    toonflect("build", "--check", check=0)


def test_check_names_stale_files(built_pack, tmp_path):
    pack = tmp_path / "pack"
    shutil.copytree(built_pack[0], pack)
    victim = next(pack.glob("wgsl/toon/*/toon.frag.wgsl"))
    victim.write_text(victim.read_text() + "// edited by hand\n")
    (pack / "hlsl" / "stray.hlsl").write_text("x")
    p = toonflect("build", "--check", "--out", pack, check=1)
    assert victim.relative_to(pack).as_posix() in p.stderr
    assert "stray.hlsl" in p.stderr


# ----------------------------------------------------------------------------- determinism
def test_outputs_are_byte_identical_across_runs_and_parallelism(tmp_path):
    outs = []
    for i, jobs in enumerate(["1", "2", "3"]):
        out = tmp_path / f"pack{i}"
        toonflect("build", "--out", out, "-j", jobs, env={"TOONFLECT_CACHE_DIR": str(tmp_path / f"cache{i}")}, check=0)
        outs.append({p.relative_to(out).as_posix(): p.read_bytes() for p in sorted(out.rglob("*")) if p.is_file()})
    assert outs[0] == outs[1] == outs[2]
    assert (ROOT / "targets" / "manifest.json").read_bytes() == outs[0]["manifest.json"]


# ----------------------------------------------------------------------------- the cache
def _build(tree, out, cache, *extra):
    p = toonflect("build", "--shaders", tree / "shaders", "--include", tree / "include", "--out", out, "--json",
                  *extra, env={"TOONFLECT_CACHE_DIR": str(cache)}, check=0)
    return json.loads(p.stdout.strip().splitlines()[-1])


def test_noop_rebuild_compiles_nothing_and_include_edit_recompiles_only_its_users(shader_tree, tmp_path):
    out, cache = tmp_path / "out", tmp_path / "cache"
    cold = _build(shader_tree, out, cache)
    assert cold["compiled"] == cold["unique_stages"] > 0
    noop = _build(shader_tree, out, cache)
    assert noop["compiled"] == 0 and noop["translated"] == 0 and noop["written"] == []
    inc = shader_tree / "include" / "toon_ramp.glsl"
    inc.write_text(inc.read_text().replace("float u = clamp(dot(n, l), 0.0, 1.0);",
                                           "float u = clamp(dot(n, l) * 0.999, 0.0, 1.0);"))
    m = json.loads((out / "manifest.json").read_text())
    unique_users = {(st["source"], json.dumps(st["defines"], sort_keys=True)) for _, st in stages(m)
                    if any(i.endswith("toon_ramp.glsl") for i in st["includes"])}
    edit = _build(shader_tree, out, cache)
    assert edit["compiled"] == len(unique_users) == 2        # toon.frag, outline on and off
    assert edit["translated"] == 2
    assert all("toon.frag" in w or w == "manifest.json" for w in edit["written"]), edit["written"]


def test_up_to_date_stamp_never_hides_a_change(shader_tree, tmp_path):
    out, cache = tmp_path / "out", tmp_path / "cache"
    _build(shader_tree, out, cache)
    noop = _build(shader_tree, out, cache)
    assert noop.get("up_to_date") is True and noop["compiled"] == 0
    good = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    victim = next(out.glob("hlsl/toon/*/toon.frag.hlsl"))
    victim.write_text("broken")                             # an output edited by hand
    gone = next(out.glob("glsl300es/outline/*/outline_dilate.frag.glsl"))
    gone.unlink()                                           # and one deleted
    again = _build(shader_tree, out, cache)
    assert "up_to_date" not in again and again["compiled"] == 0
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == good
    os.utime(shader_tree / "include" / "toon_ramp.glsl")   # a touch: checked by content, nothing to do
    touched = _build(shader_tree, out, cache)
    assert "up_to_date" not in touched and touched["compiled"] == 0 and touched["written"] == []
    (shader_tree / "include" / "toon_ramp.glsl").write_text(
        (shader_tree / "include" / "toon_ramp.glsl").read_text() + "// an edit\n")
    edited = _build(shader_tree, out, cache)
    assert edited["compiled"] == 2


def test_corrupt_cache_entry_is_detected_and_rebuilt(shader_tree, tmp_path):
    out, cache = tmp_path / "out", tmp_path / "cache"
    _build(shader_tree, out, cache)
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    entries = sorted(cache.rglob("*.json"))
    entries[0].write_bytes(entries[0].read_bytes()[:-20] + b"garbage")
    entries[1].write_bytes(b"")
    again = _build(shader_tree, out, cache, "--force")     # past the up-to-date stamp
    assert again["cache_corrupt"] == 2
    assert {p: p.read_bytes() for p in out.rglob("*") if p.is_file()} == before


def test_two_concurrent_builds_share_one_cache(shader_tree, tmp_path):
    cache = tmp_path / "cache"
    env = dict(os.environ, TOONFLECT_CACHE_DIR=str(cache))
    procs = [subprocess.Popen([sys.executable, "-m", "toonflect", "build", "--shaders", shader_tree / "shaders",
                               "--include", shader_tree / "include", "--out", tmp_path / f"out{i}"],
                              env=env, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for i in range(2)]
    for p in procs:
        _, err = p.communicate(timeout=600)
        assert p.returncode == 0, err
    a = {p.relative_to(tmp_path / "out0"): p.read_bytes() for p in (tmp_path / "out0").rglob("*") if p.is_file()}
    b = {p.relative_to(tmp_path / "out1"): p.read_bytes() for p in (tmp_path / "out1").rglob("*") if p.is_file()}
    assert a == b
    third = _build(shader_tree, tmp_path / "out2", cache)
    assert third["compiled"] == 0 and third["cache_corrupt"] == 0


def test_killed_build_leaves_no_corrupt_entry_or_partial_output(shader_tree, tmp_path):
    cache, out = tmp_path / "cache", tmp_path / "out"
    env = dict(os.environ, TOONFLECT_CACHE_DIR=str(cache))
    for delay in (0.1, 0.25, 0.4):
        p = subprocess.Popen([sys.executable, "-m", "toonflect", "build", "--shaders", shader_tree / "shaders",
                              "--include", shader_tree / "include", "--out", out], env=env, cwd=ROOT,
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
        time.sleep(delay)
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()
    final = _build(shader_tree, out, cache)
    assert final["cache_corrupt"] == 0
    _build(shader_tree, tmp_path / "ref", tmp_path / "refcache")
    got = {p.relative_to(out): p.read_bytes() for p in out.rglob("*") if p.is_file() and not p.name.startswith(".")}
    want = {p.relative_to(tmp_path / "ref"): p.read_bytes() for p in (tmp_path / "ref").rglob("*") if p.is_file()}
    assert got == want
    assert not [p for p in out.rglob(".*") if p.is_file()], "temporary files left in the pack"


# ----------------------------------------------------------------------------- variants
def test_features_select_variants_and_report_skipped(tmp_path):
    p = toonflect("build", "--features", "outline=on", "--features", "radius=r2", "--out", tmp_path / "p", "--json",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, check=0)
    rep = json.loads(p.stdout.strip().splitlines()[-1])
    m = json.loads((tmp_path / "p" / "manifest.json").read_text())
    assert list(m["techniques"]["toon"]["variants"]) == ["outline-on"]
    assert list(m["techniques"]["outline"]["variants"]) == ["radius-r2"]
    assert sorted(m["techniques"]["mirror"]["variants"]) == ["highlight-off_outline-on", "highlight-on_outline-on"]
    assert list(m["techniques"]["curved_mirror"]["variants"]) == ["outline-on"]
    assert list(m["techniques"]["water"]["variants"]) == ["outline-on"]
    assert sorted(m["techniques"]["reflect_transmit"]["variants"]) == ["outline-on_shape-curved", "outline-on_shape-planar"]
    assert list(m["techniques"]["transparent"]["variants"]) == ["default"]      # no features: never filtered
    # toon, outline (r4, r8, r16, r32), mirror, curved_mirror, water, reflect_transmit
    assert rep["variants_skipped"] == 1 + 4 + 2 + 1 + 1 + 2


def test_scene_builds_only_the_variants_it_uses(tmp_path):
    p = toonflect("build", "--scene", "toon-basics", "--out", tmp_path / "p", "--json",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, check=0)
    m = json.loads((tmp_path / "p" / "manifest.json").read_text())
    assert {t: sorted(v["variants"]) for t, v in m["techniques"].items()} == {
        "outline": ["radius-r4"], "toon": ["outline-on"]}
    assert json.loads(p.stdout.strip().splitlines()[-1])["variants_skipped"] > 0


# ----------------------------------------------------------------------------- compile
def test_compile_a_teams_own_shaders(tmp_path):
    fx = ROOT / "tests" / "fixtures" / "team"
    out = tmp_path / "out"
    args = ("compile", "-I", ROOT / "include", "-I", fx / "inc", "-D", "HATCH_LEVELS=3",
            fx / "hatch.vert", fx / "hatch.frag", fx / "blur.comp", "--out", out)
    # by default every target is required: the compute stage has no GLSL ES 3.00
    p = toonflect(*args, env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, check=1)
    assert "1 stage x target pair(s) of required targets" in p.stderr
    p = toonflect(*args, "--require", "spirv,wgsl,hlsl,glsl310es", env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, check=0)
    for f in ("hatch.vert", "hatch.frag"):
        for t, ext in (("spirv", "spv"), ("wgsl", "wgsl"), ("hlsl", "hlsl"), ("glsl300es", "glsl"), ("glsl310es", "glsl")):
            assert (out / t / f"{f}.{ext}").stat().st_size > 0
    assert not (out / "glsl300es" / "blur.comp.glsl").exists()
    assert (out / "glsl310es" / "blur.comp.glsl").exists()
    assert re.search(r"blur\.comp +ok +ok +ok +unsupported +ok", p.stdout), p.stdout
    assert "blur.comp: glsl300es: GLSL ES 3.00 has no compute shaders" in p.stdout
    m = json.loads((out / "manifest.json").read_text())
    blur = m["shaders"]["blur.comp"]
    assert blur["targets"]["glsl300es"]["status"] == "unsupported" and blur["targets"]["glsl300es"]["reason"]
    assert blur["workgroup_size"] == [8, 8, 1]
    frag = m["shaders"]["hatch.frag"]
    assert frag["defines"] == {"HATCH_LEVELS": "3"}
    assert any(i.endswith("hatch_pars.glsl") for i in frag["includes"])
    res = {(r["set"], r["binding"]): r for r in frag["resources"]}
    assert res[(1, 0)]["kind"] == "uniform_buffer" and res[(1, 1)]["kind"] == "texture" and res[(1, 2)]["kind"] == "sampler"
    assert [m_["name"] for m_ in res[(1, 0)]["members"]] == ["model", "normal_matrix", "ink", "params"]
    assert [m_["offset"] for m_ in res[(1, 0)]["members"]] == [0, 64, 128, 144]
    vert = m["shaders"]["hatch.vert"]
    assert [(i["location"], i["type"]) for i in vert["inputs"]] == [(0, "vec3<f32>"), (1, "vec3<f32>"), (2, "vec2<f32>")]


# ----------------------------------------------------------------------------- errors
def _write(tmp_path, files):
    for rel, text in files.items():
        p = tmp_path / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)


def _compile_err(tmp_path, main, files, rc=1, extra=()):
    _write(tmp_path, files)
    return toonflect("compile", "-I", tmp_path / "inc", *extra, tmp_path / main, "--out", tmp_path / "out",
                     env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, check=rc)


FRAG = "#version 450\n#extension GL_GOOGLE_include_directive : require\n#include \"a.glsl\"\nlayout(location = 0) out vec4 o;\nvoid main() { o = vec4(f()); }\n"


def test_error_in_included_file_names_the_include_and_line(tmp_path):
    p = _compile_err(tmp_path, "s.frag", {"s.frag": FRAG, "inc/a.glsl": "// a\nfloat f() {\n    return 1.0 +;\n}\n"})
    assert re.search(r"inc/a\.glsl:3(:\d+)?: error: ", p.stderr), p.stderr
    assert not (tmp_path / "out" / "spirv").exists()     # the manifest records the error; no output


def test_type_error_names_file_line_and_column(tmp_path):
    src = "#version 450\nlayout(location = 0) out vec4 o;\nvoid main() {\n    vec3 v = vec2(1.0);\n    o = vec4(v, 1.0);\n}\n"
    p = _compile_err(tmp_path, "t.frag", {"t.frag": src, "inc/.keep": ""})
    assert re.search(r"t\.frag:4:\d+: error: .*", p.stderr), p.stderr


def test_missing_include(tmp_path):
    p = _compile_err(tmp_path, "s.frag", {"s.frag": FRAG.replace("a.glsl", "nope.glsl"), "inc/.keep": ""})
    assert re.search(r"s\.frag:3:\d+: error: cannot find include 'nope\.glsl'", p.stderr), p.stderr


def test_include_cycle(tmp_path):
    p = _compile_err(tmp_path, "s.frag", {"s.frag": FRAG, "inc/a.glsl": '#include "b.glsl"\nfloat f() { return 1.0; }\n',
                                          "inc/b.glsl": '#include "a.glsl"\n'})
    assert re.search(r"inc/b\.glsl:1:\d+: error: include cycle: .*a\.glsl -> .*b\.glsl -> .*a\.glsl", p.stderr), p.stderr


def test_include_outside_the_include_directories_is_refused(tmp_path):
    (tmp_path / "secret.glsl").write_text("float f() { return 1.0; }\n")
    p = _compile_err(tmp_path, "src/s.frag", {"src/s.frag": FRAG.replace('"a.glsl"', '"../secret.glsl"'), "inc/.keep": ""})
    assert re.search(r"s\.frag:3:\d+: error: include '\.\./secret\.glsl' resolves to .*outside the include directories", p.stderr), p.stderr


def test_unknown_target(tmp_path):
    p = toonflect("build", "--targets", "spirv,metal", "--out", tmp_path, check=2)
    assert "unknown target 'metal'" in p.stderr and "glsl300es" in p.stderr


def test_unknown_feature_axis(tmp_path):
    p = toonflect("build", "--features", "sparkle=on", "--out", tmp_path, check=2)
    assert "unknown feature axis 'sparkle'" in p.stderr


def test_unknown_feature_value(tmp_path):
    p = toonflect("build", "--features", "outline=maybe", "--out", tmp_path, check=2)
    assert "'maybe' is not a value of 'outline'" in p.stderr


@pytest.mark.parametrize("edit, field", [
    (lambda s: s.replace('values = { off = "0", on = "1" }', 'values = {}'), "features.outline.values"),
    (lambda s: s.replace('define = "TOON_OUTLINE"', 'define = "toon-outline"'), "features.outline.define"),
    (lambda s: s.replace('stages = ["toon.frag"]', 'stages = ["nope.frag"]'), "features.outline.stages[0]"),
    (lambda s: s.replace('fragment = "toon.frag"', 'fragment = "toon.vert"'), "programs.shade.fragment"),
    (lambda s: s.replace('[technique]', '[technique]\ncolour = 1'), "technique"),
    (lambda s: s.replace('summary = ', 'summary = 3 #'), "technique.summary"),
    (lambda s: s + "\n[broken\n", "TOML syntax error"),
])
def test_malformed_recipe_names_the_field(shader_tree, tmp_path, edit, field):
    r = shader_tree / "shaders" / "toon" / "technique.toml"
    r.write_text(edit(r.read_text()))
    p = toonflect("build", "--shaders", shader_tree / "shaders", "--include", shader_tree / "include",
                  "--out", tmp_path / "out", check=2)
    assert "technique.toml" in p.stderr and field in p.stderr, p.stderr
    assert not (tmp_path / "out").exists()


def test_failed_build_writes_nothing(shader_tree, tmp_path):
    out, cache = tmp_path / "out", tmp_path / "cache"
    _build(shader_tree, out, cache)
    before = {p: p.read_bytes() for p in out.rglob("*") if p.is_file()}
    f = shader_tree / "include" / "toon_ramp.glsl"
    f.write_text(f.read_text().replace("return texture", "return undefined_thing + texture"))
    p = toonflect("build", "--shaders", shader_tree / "shaders", "--include", shader_tree / "include", "--out", out,
                  env={"TOONFLECT_CACHE_DIR": str(cache)}, check=1)
    assert re.search(r"include/toon_ramp\.glsl:\d+:\d+: error: undeclared identifier 'undefined_thing'", p.stderr), p.stderr
    assert p.stderr.count("undefined_thing") == 1, "the same error is reported once, not once per variant"
    assert {p_: p_.read_bytes() for p_ in out.rglob("*") if p_.is_file()} == before


def test_missing_file_and_bad_define_are_usage_errors(tmp_path):
    p = toonflect("compile", tmp_path / "nope.frag", "--out", tmp_path / "o", check=2)
    assert "nope.frag: no such file" in p.stderr
    (tmp_path / "x.frag").write_text("#version 450\nvoid main() {}\n")
    p = toonflect("compile", "-D", "1BAD", tmp_path / "x.frag", "--out", tmp_path / "o", check=2)
    assert "not a valid macro name" in p.stderr
    (tmp_path / "x.glsl").write_text("")
    p = toonflect("compile", tmp_path / "x.glsl", "--out", tmp_path / "o", check=2)
    assert "unknown stage" in p.stderr


def test_manifest_text_is_plain_two_space_json(built_pack):
    """What orjson writes is exactly json.dumps(indent=2): stable diffs for reviewers."""
    text = (built_pack[0] / "manifest.json").read_text(encoding="utf-8")
    assert text == json.dumps(json.loads(text), indent=2, ensure_ascii=False) + "\n"


def test_missing_compiler_is_an_environment_error_naming_the_fix(tmp_path):
    p = toonflect("build", "--force", "--out", tmp_path / "o", env={"TOONFLECT_NATIVE": str(tmp_path / "nope")}, check=2)
    assert "toonflect-native not found" in p.stderr and "make setup" in p.stderr
    assert not (tmp_path / "o").exists()


def test_mangled_shaders_give_diagnostics_never_a_traceback(tmp_path):
    """Seeded random damage (deleted, duplicated and replaced characters and lines) to real
    stage files: every damaged file is reported with `file:line: error:` lines, never a
    crash, and nothing is written. The damage falls on code (never inside a `//` comment,
    where it could leave the file valid) and, with this seed, breaks every file: checked
    here, since each file must be named."""
    import random
    rng = random.Random(1213)
    srcs = [ROOT / "shaders" / "toon" / "toon.frag", ROOT / "shaders" / "mirror" / "mirror.frag",
            ROOT / "shaders" / "outline" / "outline_dilate.frag"]
    files = []
    for i in range(18):
        src = srcs[i % len(srcs)]
        text = src.read_text()
        for _ in range(rng.randint(1, 4)):
            code = [m.start() + k for m in re.finditer(r"[^\n]*", text)      # offsets outside // comments
                    for k in range(len(m.group().split("//")[0]))]
            pos = rng.choice(code)
            op = rng.choice(["del", "dup", "junk", "line"])
            if op == "del":
                text = text[:pos] + text[pos + rng.randint(1, 12):]
            elif op == "dup":
                text = text[:pos] + text[pos:pos + 20] + text[pos:]
            elif op == "junk":
                text = text[:pos] + rng.choice(["}", "{", ";;", "@", "#if 1", "\x00", "é", "#include \"x.glsl\""]) + text[pos:]
            else:
                lines = text.splitlines()
                lines.insert(rng.randrange(len(lines)), rng.choice(["#version 450", "#endif", "uniform", "layout(set = 9)"]))
                text = "\n".join(lines)
        assert text != src.read_text()
        f = tmp_path / f"m{i:02d}_{src.name}"
        f.write_text(text, encoding="utf-8")
        files.append(f)
    p = toonflect("compile", "-I", ROOT / "include", "-D", "TOON_OUTLINE=1", "-D", "MIRROR_HIGHLIGHT=1",
                  "-D", "MIRROR_OUTLINE=1", "-D", "OUTLINE_RADIUS=2", *files, "--out", tmp_path / "out",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, check=1)
    errs = [l for l in p.stderr.splitlines() if l.strip() and not l.startswith(" ")]   # indented: a tool's detail line
    assert all(re.match(r"^\S+?(:\d+)?(:\d+)?: (error|warning): ", l) for l in errs), errs[:5]
    named = {Path(re.match(r"^(\S+?)(:\d+)*: error: ", l).group(1)).name for l in errs if ": error: " in l}
    unreported = [f.name for f in files if f.name not in named]
    assert not unreported, f"damaged files without an error: {unreported}\n{p.stderr}"
    assert not [q for q in (tmp_path / "out").rglob("*") if q.is_file() and q.name != "manifest.json"]


def test_every_pack_stage_compiles_with_plain_glslang(tmp_path):
    """A team may compile the pack's sources with its own glslangValidator (no toonflect
    preprocessor, whose includes are once per stage): every stage of every variant must
    still compile, so no stage includes a file twice."""
    import shutil as _shutil
    from toonflect import recipe
    if _shutil.which("glslangValidator") is None:
        pytest.skip("glslangValidator is not installed")
    n = 0
    for tech in recipe.load_all(ROOT / "shaders").values():
        variants, _ = tech.variants()
        for v in variants:
            for st in tech.stages:
                kind = {"vertex": "vert", "fragment": "frag", "compute": "comp"}[tech.stage_kind(st)]
                p = subprocess.run(["glslangValidator", "-V", "--target-env", "vulkan1.1", "-S", kind,
                                    f"-I{ROOT / 'include'}", *[f"-D{k}={x}" for k, x in v.defines_for(tech, st).items()],
                                    str(tech.folder / st), "-o", str(tmp_path / "s.spv")], capture_output=True, text=True)
                assert p.returncode == 0, f"{tech.name}/{v.name}/{st}:\n{p.stdout}{p.stderr}"
                n += 1
    assert n > 50
