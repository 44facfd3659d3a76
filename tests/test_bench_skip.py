"""Smoke test of bench/bench_skip.py: every rule row isolates its rule (plans only), and the
core bench on two rows, 1 run, vulkan-spirv only (nothing written into docs/)."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from conftest import import_bench

ROOT = Path(__file__).resolve().parents[1]
RT = "vulkan-spirv"


@pytest.fixture(scope="module")
def bench():
    return import_bench("bench_skip")


def _plans(bench, case, tmp_path):
    from toonflect_harness import planner
    from toonflect_harness.scenes import resolve_scene
    scene = resolve_scene(str(bench.scene_spec(case, tmp_path)))
    chosen = planner.decide(scene).radius_variant
    return planner.decide(scene, skip=True, radius=chosen), planner.decide(scene, skip=False, radius=chosen)


def test_rule_rows_isolate_their_rule(bench, tmp_path):
    """Each rule row's skip plan gives its reason in every frame and no other effective skip;
    the no-skip plan skips nothing; both sides plan the same radius."""
    for case in bench.RULES:
        skip, noskip = _plans(bench, case, tmp_path)
        frames = bench.check_plans(case, skip, noskip)
        assert skip.radius_variant == noskip.radius_variant
        for fs in frames:
            assert fs["effective"] and all(any(c in s for c in case.claim) for s in fs["effective"]), case.key


def test_check_plans_catches_a_wrong_claim(bench, tmp_path):
    """planar-mirror as it is skips for "faces away", not for the frustum: a row claiming
    the frustum rule there fails; so does a claim the plan does not make at all."""
    wrong = bench.Case("x", "x", "planar-mirror", "as it is", None, ("outside the view frustum",))
    with pytest.raises(bench.BadPlan, match="does not skip"):
        bench.check_plans(wrong, *_plans(bench, wrong, tmp_path))
    mixed = bench.Case("y", "y", "reflectors", "as it is", None, ("wholly behind the reflection plane",))
    with pytest.raises(bench.BadPlan, match="not isolated"):
        bench.check_plans(mixed, *_plans(bench, mixed, tmp_path))


def test_check_lossless_fails_loudly(bench):
    a = [np.zeros((4, 4, 4), np.uint8)]
    bench.check_lossless("same", RT, a, [a[0].copy()])
    b = [a[0].copy()]
    b[0][1, 2, 0] = 1
    with pytest.raises(bench.NotLossless, match="frame 0 differs \\(1 pixels"):
        bench.check_lossless("one pixel", RT, a, b)


def test_measure_smoke(bench, tmp_path, monkeypatch):
    calls = []
    real = bench.check_lossless

    def spy(what, runtime, a, b):
        calls.append((what, runtime))
        return real(what, runtime, a, b)

    monkeypatch.setattr(bench, "check_lossless", spy)
    cases = [c for c in bench.RULES if c.key in ("glass-nothing", "no-outline")]
    res = bench.measure(cases, runs=1, runtime_names=(RT,), scratch=tmp_path / "scratch", log=lambda *a: None)
    assert res["runtimes"] == [RT] and len(res["rows"]) == 2
    for row, case in zip(res["rows"], cases):
        assert row["key"] == case.key
        # the losslessness assertion ran on this row: skip against no-skip, and both radii
        assert (f"{case.key}: skip against no-skip at radius {row['chosen_radius']}", RT) in calls
        assert row["lossless"] == {RT: True}
        # the claimed reason is in the skip plan, once per frame
        hits = [n for k, n in row["skips_per_frame"].items() if case.claim[0] in k]
        assert hits == [pytest.approx(1.0)], row["skips_per_frame"]
        # the radius is the same on both sides (the skipping plan's choice); the widest for the radius effect
        assert row["radius"]["skip"] == row["radius"]["noskip"] == row["chosen_radius"] != bench.WIDEST
        assert row["radius"]["skip_widest"] == row["radius"]["noskip_widest"] == bench.WIDEST
        assert not row["same_framescript"]
        assert row["per_frame"]["skip"]["passes"] < row["per_frame"]["noskip"]["passes"]
        for m in ("frame_ms", "gpu_ms"):
            g = row["gain"][RT][m]
            assert all(math.isfinite(g[k]) for k in ("ms", "pct", "low", "high")), (case.key, m, g)
            for side in ("skip", "noskip"):
                assert row["timings"][RT][side][m]["median"] > 0
            assert math.isfinite(row["radius_effect"][RT][m]["noskip"]["ms"])
    no_outline = res["rows"][1]
    assert no_outline["configs"]["skip"] == no_outline["configs"]["skip_widest"]   # no outline pass: one render
    meta = {"date": "2000-01-01", "command": "test", "machine": {"cores": 1, "cpu": "cpu"}, "versions": {"x": "1"}}
    md = bench.write_markdown(res, tmp_path / "skip.md", meta, plot_name=None).read_text()
    assert md.count("| **glass with highlight and flatten off draws nothing** |") == 1
    assert "0 (same FrameScript: no outline pass)" in md
