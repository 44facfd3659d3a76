"""tests/corpus/: 71 stages in the styles engines write, through `toonflect compile`: no
pair is an error, and every pair that is not ok is "unsupported" with the reason expected
here; the gap fills (inverse for HLSL, input attachments, struct varyings and arrays of
textures for naga's targets) are in the manifest; what naga read after the passes on its
input is valid SPIR-V. The table in the docs (bench/corpus_table.py) is current."""
from __future__ import annotations

import json
import re
import subprocess
from pathlib import Path

from conftest import ROOT, toonflect

CORPUS = Path(__file__).parent / "corpus"
NO_COMPUTE = r"^glsl300es: GLSL ES 3\.00 has no compute shaders$"
NO_SSBO = r"^glsl300es: GLSL ES 3\.00 has no storage buffers"
EXPECTED = {
    **{(s, "glsl300es"): NO_COMPUTE for s in (
        "compute/bits.comp", "compute/blur_shared.comp", "compute/cull.comp", "compute/emboss.comp",
        "compute/histogram.comp", "compute/mip_downsample.comp", "compute/prefix_sum.comp", "compute/sdf_r32.comp", "compute/workgroup_spec.comp",
        "particles/simulate.comp", "pbr/brdf_lut.comp")},
    **{(s, "glsl300es"): NO_SSBO for s in ("instancing/ssbo_instances.vert", "particles/billboard.vert", "skinning/skinned.vert")},
    ("compute/emboss.comp", "glsl310es"): r"^glsl310es: read-write image 'img' has format Rgba8Unorm; GLSL ES allows read-write images only in r32f",
    ("pbr/brdf_lut.comp", "glsl310es"): r"^glsl310es: storage image 'lut' has format Rg16Float",
}
NAGA_TARGETS = ("wgsl", "hlsl", "glsl300es", "glsl310es")


def test_corpus_every_failure_is_unsupported_with_its_reason(tmp_path):
    dump = tmp_path / "naga_input"
    dump.mkdir()
    p = toonflect("compile", CORPUS, "--out", tmp_path / "out", "--json", "--require", "spirv",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c"), "TOONFLECT_NATIVE_DUMP_NAGA_INPUT": str(dump)}, check=0)
    rep = json.loads(p.stdout)
    assert len(rep["stages"]) >= 60
    assert [s["path"].endswith("misc/smoke.geom") for s in rep["skipped"]] == [True]
    got = {}
    for rel, s in rep["stages"].items():
        for t, v in s["targets"].items():
            assert v["status"] != "error", (rel, t, v)
            if v["status"] == "unsupported":
                got[(rel, t)] = v["reason"]
    assert set(got) == set(EXPECTED), sorted(set(got) ^ set(EXPECTED))
    for k, pattern in EXPECTED.items():
        assert re.search(pattern, got[k]), (k, got[k])
    # what naga read, after every pass on its input (gap fills, splits, folds), is valid SPIR-V
    modules = sorted(dump.glob("*.spv"))
    assert len(modules) >= len(rep["stages"])
    for spv in modules:
        v = subprocess.run(["spirv-val", "--target-env", "vulkan1.1", spv], capture_output=True, text=True)
        assert v.returncode == 0, (spv.name, v.stdout + v.stderr)
    c = rep["counts"]
    assert (c["ok"], c["unsupported"], c["error"]) == (339, 16, 0)
    assert c["ok"] / sum(c.values()) >= 0.95
    manifest = json.loads((tmp_path / "out" / "manifest.json").read_text())
    m = manifest["shaders"]
    assert m["deferred/gbuffer.vert"]["targets"]["hlsl"]["gap_fills"] == ["inverse"]
    for rel, fill in (("deferred/light_volume.frag", "subpass_input"), ("ui/imgui.frag", "struct_varyings"),
                      ("ui/imgui.vert", "struct_varyings")):
        assert "gap_fills" not in m[rel]["targets"]["spirv"]
        assert all(m[rel]["targets"][t]["gap_fills"] == [fill] for t in NAGA_TARGETS), rel
    assert {c["name"] for c in m["shadow/cascades_cmp.frag"]["combined_samplers"]} == {"cascade_shadow"}
    for rel, name, size in (("shadow/cascade_maps.frag", "cascade_maps", 4), ("pbr/material_array.frag", "material_textures", 8),
                            ("post/lut_blend.frag", "luts", 2), ("compute/mip_downsample.comp", "mips", 4)):
        assert [(a["name"], a["size"]) for a in m[rel]["texture_arrays"]] == [(name, size)], rel
        assert all(m[rel]["targets"][t].get("gap_fills") == ["texture_arrays"]
                   for t in NAGA_TARGETS if m[rel]["targets"][t]["status"] == "ok"), rel
    assert m["ssao/ssao.frag"]["spec_constants"][0]["name"] == "KERNEL_SIZE"
    # the docs' corpus table is this compile's (bench/corpus_table.py --check, without a second compile)
    import importlib.util
    import sys
    spec = importlib.util.spec_from_file_location("corpus_table", ROOT / "bench" / "corpus_table.py")
    ct = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(ct)
    sys.path.insert(0, str(ROOT / "toolchain"))
    from toonflect import native
    assert ct.stale(rep, manifest, native.versions()) == [], "run .venv/bin/python bench/corpus_table.py"
