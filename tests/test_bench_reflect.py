"""Smoke tests of bench/bench_reflect.py: its core sweep on one scene, 1 run, scales 1 and 1/2;
and the type V transmission dimension on reflectors (1 run, scales 1 and 1/2, vulkan-spirv)."""
from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from conftest import import_bench

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def bench():
    return import_bench("bench_reflect")


def test_scene_variants_round_trip(bench):
    """The TOML writer gives back what tomllib read, for every canonical scene, and a variant
    changes only the reflectors' params."""
    from toonflect_harness.scenes import SCENES_DIR
    for p in sorted(SCENES_DIR.glob("*.toml")):
        data = tomllib.loads(p.read_text())
        assert tomllib.loads(bench.toml_dumps(data)) == data, p.name
    p = SCENES_DIR / "curved-reflectors.toml"
    data, var = tomllib.loads(p.read_text()), tomllib.loads(bench.variant_text(p, 0.5, 90.0))
    assert var["name"] == data["name"]
    for o, v in zip(data["objects"], var["objects"]):
        if o["technique"] == "curved_mirror":
            assert v["params"] == dict(o["params"], reflection_scale=0.5, fov_deg=90.0)
        else:
            assert v == o


def test_sweep_smoke(bench, tmp_path):
    res = bench.sweep_scene("planar-mirror", 1, tmp_path, scales=(1.0, 0.5), fovs=(),
                            runtime_names=("vulkan-spirv", "gles-glsl310es"), log=lambda *a: None)
    full, half = res["configs"]
    assert (full["label"], half["label"]) == ("scale 1", "scale 1/2")
    assert full["default"] and full["reference"] and not half["default"]
    assert full["reflection_sizes"] == ["320x240"] and half["reflection_sizes"] == ["160x120"]
    assert full["flip_mean"]["max"] == 0 and full["pixels_differing"]["max"] == 0
    assert half["flip_mean"]["max"] > 0 and half["pixels_differing"]["max"] > 0
    for c in (full, half):
        t = c["timings"]["vulkan-spirv"]
        assert t["gpu_ms"]["median"] > 0 and t["frame_ms"]["median"] > 0
        assert c["same_image_as_vulkan-spirv"] == {"gles-glsl310es": True}
    assert full["pareto"]        # nothing has less error; the half scale is on it unless slower
    meta = {"date": "2000-01-01", "command": "test", "machine": {"cores": 1, "cpu": "cpu"}, "versions": {"x": "1"}}
    md = bench.write_markdown([res], tmp_path / "reflection.md", meta, plot_name=None).read_text()
    rows = [line for line in md.splitlines() if line.startswith("| planar-mirror |")]
    assert len(rows) == 2
    assert "**scale 1 (default, reference)**" in rows[0] and "0.0000 (0.0000)" in rows[0]
    assert rows[1].split(" | ")[1] == "scale 1/2" and "0.0000 (0.0000)" not in rows[1]


def test_type_v_variant_sets_transmission_scale_on_the_type_v_surface_only(bench):
    from toonflect_harness.scenes import SCENES_DIR
    p = SCENES_DIR / "reflectors.toml"
    data, var = tomllib.loads(p.read_text()), tomllib.loads(bench.variant_text(p, tscale=0.25))
    for o, v in zip(data["objects"], var["objects"]):
        if o["technique"] == "reflect_transmit":
            assert v["params"] == dict(o["params"], transmission_scale=0.25)
        else:
            assert v == o


def test_sweep_type_v_smoke(bench, tmp_path):
    res = bench.sweep_scene("reflectors", 1, tmp_path, scales=(1.0, 0.5), fovs=(),
                            runtime_names=("vulkan-spirv",), log=lambda *a: None)
    assert res["type_v"] == ["pane_b"]
    cs = {c["label"]: c for c in res["configs"]}
    assert list(cs) == ["scale 1", "scale 1/2", "transmission 1/2", "both 1/2"]
    full = cs["scale 1"]
    assert full["default"] and full["reference"] and full["tscale"] == 1.0
    assert full["flip_mean"]["max"] == 0 and full["pixels_differing"]["max"] == 0
    sizes = {k: (c["reflection_sizes"], c["transmission_sizes"]) for k, c in cs.items()}
    assert sizes == {"scale 1": (["480x200"], ["480x200"]), "scale 1/2": (["240x100"], ["480x200"]),
                     "transmission 1/2": (["480x200"], ["240x100"]), "both 1/2": (["240x100"], ["240x100"])}
    for k in ("scale 1/2", "transmission 1/2", "both 1/2"):
        assert not cs[k]["default"] and cs[k]["flip_mean"]["max"] > 0 and cs[k]["pixels_differing"]["max"] > 0, k
    for c in cs.values():
        t = c["timings"]["vulkan-spirv"]
        assert t["gpu_ms"]["median"] > 0 and t["transmit_gpu_ms"]["median"] > 0
        assert t["transmit_gpu_ms"]["median"] < t["gpu_ms"]["median"]
    meta = {"date": "2000-01-01", "command": "test", "machine": {"cores": 1, "cpu": "cpu"}, "versions": {"x": "1"}}
    other = bench.sweep_scene("water", 1, tmp_path, scales=(1.0,), fovs=(), runtime_names=("vulkan-spirv",),
                              log=lambda *a: None)
    md = bench.write_markdown([res, other], tmp_path / "reflection.md", meta, plot_name=None).read_text()
    head = next(line for line in md.splitlines() if line.startswith("| scene |")).split(" | ")
    col = head.index("transmission scale (texture)")
    rows = {line.split(" | ")[1]: line.split(" | ") for line in md.splitlines() if line.startswith("| reflectors |")}
    assert rows["transmission 1/2"][col] == "1/2 (240x100)" and rows["scale 1/2"][col] == "1 (480x200)"
    assert rows["both 1/2"][col] == "1/2 (240x100)"
    water = next(line for line in md.splitlines() if line.startswith("| water |")).split(" | ")
    assert water[col] == "—"
