"""The curved_mirror and water techniques in the committed pack (every variant and stage
built and validated for every target, uniform block layouts the planner packs by name) and
the texture generators they use (band highlight ramp, tileable water displacement)."""
from __future__ import annotations

import json

import numpy as np
import pytest

from conftest import ROOT
from toonflect_harness import textures

TARGETS = ["spirv", "wgsl", "hlsl", "glsl300es", "glsl310es"]
BLOCKS = {
    "curved_mirror": ("CurvedMirrorUniforms", ["reflect_view_proj", "plane", "highlight", "surface"],
                      {"curved_reflection_tex": 2, "curved_reflection_smp": 3,
                       "curved_highlight_tex": 4, "curved_highlight_smp": 5}),
    "water": ("WaterUniforms", ["water_color", "shadow_color", "displacement"],
              {"water_reflection_tex": 2,
               "water_displacement_tex": 4}),
}


@pytest.fixture(scope="module")
def manifest():
    return json.loads((ROOT / "targets" / "manifest.json").read_text())


@pytest.mark.parametrize("technique", sorted(BLOCKS))
def test_every_variant_and_stage_ok(manifest, technique):
    t = manifest["techniques"][technique]
    assert set(t["variants"]) == {"outline-off", "outline-on"}
    for vname, v in t["variants"].items():
        assert set(v["stages"]) == {f"{technique}.vert", f"{technique}.frag"}, vname
        for sname, s in v["stages"].items():
            for target in TARGETS:
                assert s["targets"][target]["status"] == "ok", (vname, sname, target)


@pytest.mark.parametrize("technique", sorted(BLOCKS))
def test_uniform_block_and_bindings(manifest, technique):
    type_name, members, bindings = BLOCKS[technique]
    frag = manifest["techniques"][technique]["variants"]["outline-on"]["stages"][f"{technique}.frag"]
    res = {r["name"]: r for r in frag["resources"]}
    block = next(r for r in frag["resources"] if r.get("type_name") == type_name)
    assert (block["set"], block["binding"], block["kind"]) == (1, 1, "uniform_buffer")
    assert [m["name"] for m in block["members"]] == members
    assert all(m["offset"] % 16 == 0 for m in block["members"])
    for name, binding in bindings.items():
        assert (res[name]["set"], res[name]["binding"]) == (1, binding), name
    assert [o["location"] for o in frag["outputs"]] == [0, 1]
    off = manifest["techniques"][technique]["variants"]["outline-off"]["stages"][f"{technique}.frag"]
    assert [o["location"] for o in off["outputs"]] == [0]


@pytest.mark.parametrize("size,start,end", [(64, 0.0, 0.25), (16, 0.3, 0.7), (7, 0.5, 0.5), (100, 0.0, 1.0)])
def test_band_white_exactly_in_range(size, start, end):
    img = textures.band(size=size, start=start, end=end)
    assert img.shape == (1, size, 4) and img.dtype == np.uint8
    centres = (np.arange(size) + 0.5) / size
    want = np.where((centres >= start) & (centres <= end), 255, 0)
    for ch in range(3):
        assert (img[0, :, ch] == want).all()
    assert (img[..., 3] == 255).all()
    assert (textures.band(size=size, start=start, end=end) == img).all()


def test_band_soft_edges_fade():
    img = textures.band(size=32, start=0.25, end=0.5, soft=4)[0, :, 0].astype(int)
    centres = (np.arange(32) + 0.5) / 32
    assert (img[(centres >= 0.25) & (centres <= 0.5)] == 255).all()
    assert img[0] == 0 and img[-1] == 0 and 0 < img[7] < 255


@pytest.mark.parametrize("params", [{}, {"size": 32, "seed": 7, "octaves": 2}, {"size": 128, "octaves": 4}])
def test_displacement_deterministic_tileable(params):
    img = textures.displacement(**params)
    size = params.get("size", 64)
    assert img.shape == (size, size, 4) and img.dtype == np.uint8
    assert (textures.displacement(**params) == img).all()
    assert (img[..., 2] == 0).all() and (img[..., 3] == 255).all()
    rg = img[..., :2].astype(int)
    for axis in (0, 1):
        inner = np.abs(np.diff(rg, axis=axis)).max()
        wrap = np.abs(np.take(rg, 0, axis=axis) - np.take(rg, -1, axis=axis)).max()
        assert wrap <= inner, (axis, wrap, inner)
        assert inner <= 64                       # smooth: no jumps between neighbours
    for ch in range(2):
        assert abs(rg[..., ch].mean() - 128) < 4
        assert rg[..., ch].min() < 64 and rg[..., ch].max() > 192   # uses the range


def test_displacement_seed_changes_it():
    assert (textures.displacement(seed=1) != textures.displacement(seed=2)).any()


@pytest.mark.parametrize("gen,params", [("band", {"size": 1}), ("band", {"start": 0.6, "end": 0.2}),
                                        ("band", {"end": 1.5}), ("band", {"soft": -1}),
                                        ("displacement", {"size": 4}), ("displacement", {"octaves": 0}),
                                        ("displacement", {"size": 16, "octaves": 4})])
def test_generator_params_validated(gen, params):
    with pytest.raises(ValueError, match=gen):
        textures.GENERATORS[gen](**params)
