"""tests/corpus/: 67 stages in the styles engines write, through `toonflect compile`: no
pair is an error, and every pair that is not ok is "unsupported" with the reason expected
here. The success rate is asserted as measured (93.1%, below the 95% goal: see
docs/compiling-your-own.md for what the rest needs)."""
from __future__ import annotations

import json
import re
from pathlib import Path

from conftest import toonflect

CORPUS = Path(__file__).parent / "corpus"
NO_COMPUTE = r"^glsl300es: GLSL ES 3\.00 has no compute shaders$"
NO_SSBO = r"^glsl300es: GLSL ES 3\.00 has no storage buffers"
EXPECTED = {
    **{(s, "glsl300es"): NO_COMPUTE for s in (
        "compute/bits.comp", "compute/blur_shared.comp", "compute/cull.comp", "compute/emboss.comp",
        "compute/histogram.comp", "compute/prefix_sum.comp", "compute/sdf_r32.comp", "compute/workgroup_spec.comp",
        "particles/simulate.comp", "pbr/brdf_lut.comp")},
    **{(s, "glsl300es"): NO_SSBO for s in ("instancing/ssbo_instances.vert", "particles/billboard.vert", "skinning/skinned.vert")},
    ("compute/emboss.comp", "glsl310es"): r"^glsl310es: read-write image 'img' has format Rgba8Unorm; GLSL ES allows read-write images only in r32f",
    ("pbr/brdf_lut.comp", "glsl310es"): r"^glsl310es: storage image 'lut' has format Rg16Float",
    **{("deferred/light_volume.frag", t): rf"^{t}: naga 30 cannot read this SPIR-V: naga spv-in: unsupported image dimension"
       for t in ("wgsl", "hlsl", "glsl300es", "glsl310es")},
    **{("ui/imgui.frag", t): rf"^{t}: naga 30 cannot read this SPIR-V: .*Only numeric scalars and vectors are allowed"
       for t in ("wgsl", "hlsl", "glsl300es", "glsl310es")},
}


def test_corpus_every_failure_is_unsupported_with_its_reason(tmp_path):
    p = toonflect("compile", CORPUS, "--out", tmp_path / "out", "--json", "--require", "spirv",
                  env={"TOONFLECT_CACHE_DIR": str(tmp_path / "c")}, check=0)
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
    c = rep["counts"]
    assert (c["ok"], c["unsupported"], c["error"]) == (312, 23, 0)
    m = json.loads((tmp_path / "out" / "manifest.json").read_text())["shaders"]
    assert m["deferred/gbuffer.vert"]["targets"]["hlsl"]["gap_fills"] == ["inverse"]
    assert {c["name"] for c in m["shadow/cascades_cmp.frag"]["combined_samplers"]} == {"cascade_shadow"}
    assert m["ssao/ssao.frag"]["spec_constants"][0]["name"] == "KERNEL_SIZE"
