"""Smoke test of bench/bench_type_v.py: a threshold strip of 2 tiles and a t strip of 1 on
reflectors / pane_b (vulkan-spirv), checked against the NumPy model of the blend; the script's
--out and --no-write, writing only into a temporary folder."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from conftest import import_bench

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def bench():
    return import_bench("bench_type_v")


@pytest.fixture(scope="module")
def strips(bench, tmp_path_factory):
    tmp = tmp_path_factory.mktemp("type-v")
    return {"threshold": bench.strip("threshold", [0.0, 0.3], {}, tmp / "threshold", log=lambda *a: None),
            "t": bench.strip("t", [0.5], {"threshold": 1.0}, tmp / "t", log=lambda *a: None)}


def test_region_shares_sum_to_one_and_the_model_is_the_render(strips):
    for s in strips.values():
        assert s["same_surface_pixels"]
        for t in s["tiles"]:
            assert t["pixels"] > 1000
            assert sum(t["shares"].values()) == pytest.approx(1.0, abs=1e-12), (s["param"], t["shares"])
            assert t["model_equals_render"] >= 0.995, (s["param"], t["model_equals_render"])
    zero, scene = strips["threshold"]["tiles"]
    assert (zero["threshold"], scene["threshold"], scene["t"]) == (0.0, 0.3, 0.5) and scene["default"]
    blend = strips["t"]["tiles"][0]
    assert blend["threshold"] == 1.0 and blend["shares"]["important alone"] == 0.0


def test_threshold_zero_is_the_important_part_alone_wherever_the_intensities_differ(bench, strips):
    t = strips["threshold"]["tiles"][0]
    assert t["threshold"] == 0.0 and t["params"]["importance"] == "transmission"
    differ = t["_surface"] & (np.abs(t["_i_r"] - t["_i_t"]) > 0)
    assert differ.sum() > 1000
    assert np.all(t["_region"][differ] == bench.IMPORTANT)
    assert t["shares"]["important alone"] == pytest.approx(differ.sum() / t["_surface"].sum())
    judged = differ & ~t["_outline"]                   # the outline is drawn over the blend
    assert judged.sum() > 1000
    assert np.array_equal(t["_image"][..., :3][judged], t["_important"][judged])


def test_the_crop_covers_the_surface(strips):
    s = strips["threshold"]
    x0, y0, x1, y1 = s["crop"]
    W, H = s["size"]
    assert 0 <= x0 < x1 <= W and 0 <= y0 < y1 <= H
    surf = s["tiles"][0]["_surface"]
    inside = np.zeros_like(surf)
    inside[y0:y1, x0:x1] = True
    assert surf.any() and not np.any(surf & ~inside)


def test_main_writes_only_where_told(bench, tmp_path):
    pytest.importorskip("matplotlib")
    out, none = tmp_path / "out", tmp_path / "none"
    bench.main(["--threshold", "0.3", "--t", "1", "--out", str(out)])
    assert sorted(p.name for p in out.iterdir()) == ["type-v-t.png", "type-v-threshold.png", "type-v.md"]
    md = (out / "type-v.md").read_text()
    assert "](type-v-threshold.png)" in md and "](type-v-t.png)" in md and "Machine:" in md
    assert len([line for line in md.splitlines() if line.startswith("| threshold") or line.startswith("| t |")]) == 2
    bench.main(["--threshold", "0.3", "--t", "1", "--out", str(none), "--no-write"])
    assert not none.exists()
