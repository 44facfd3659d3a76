#!/usr/bin/env python3
"""Render benchmark: per scene and runtime, pipeline creation time, per-pass GPU time (from
timestamp queries where the runtime has them) and whole-frame time, with the frame planner's
skipping and with --no-skip, side by side in one run; medians over N executions (default 5)
of every frame. Also checks that both modes give the same image (the benchmark of run time
against error: skipping must cost no error).

    .venv/bin/python bench/bench_render.py [--runs 5] [--scene S]... [--runtime R]... [--json out.json]
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import med                                  # noqa: E402  (sets sys.path)
from toonflect.cache import Cache                       # noqa: E402
from toonflect.paths import TARGETS, cache_dir          # noqa: E402
from toonflect_harness import planner, runtimes         # noqa: E402
from toonflect_harness.scenes import canonical, resolve_scene  # noqa: E402


def bench(scene_name, rt_name, runs, tmp: Path):
    rt = runtimes.RUNTIMES[rt_name]
    out = {}
    images = {}
    for mode, skip in (("skip", True), ("noskip", False)):
        scene = resolve_scene(scene_name)
        plan = planner.decide(scene, skip=skip)
        em = planner.emit(plan, planner.Manifest(TARGETS))
        sdir = planner.write(em, tmp / scene_name / mode / "_script")
        prepared = runtimes.prepare(rt, em.script, sdir, tmp / scene_name / mode / rt_name, None, Cache(cache_dir()))
        pc, frame, passes = [], [], {}
        for _ in range(runs):
            res = rt.module().execute(prepared, **rt.kwargs)
            pc.append(res.timings["pipeline_create_ms"])
            for f in res.timings["frames"][1:] or res.timings["frames"]:   # frame 0 includes JIT warm-up
                frame.append(f["frame_ms"])
                for p in f["passes"]:
                    passes.setdefault(p["name"], []).append(p["gpu_ms"] if p["gpu_ms"] is not None else None)
            images[mode] = res.images
        gpu_total = sum(v for v in (med(x) for x in passes.values()) if v is not None)
        out[mode] = {"pipelines": len(em.script["pipelines"]), "passes_per_frame": len(em.script["frames"][0]["passes"]),
                     "pipeline_create_ms": med(pc), "frame_ms": med(frame),
                     "gpu_ms_per_pass": {k: med(v) for k, v in passes.items()}, "gpu_ms_sum": gpu_total}
    same = all(np.array_equal(a, b) for a, b in zip(images["skip"], images["noskip"]))
    out["same_image"] = same
    out["frame_ratio_noskip_over_skip"] = out["noskip"]["frame_ms"] / out["skip"]["frame_ms"]
    return out


def radius_sweep(scene_name, runs, tmp: Path):
    """Run time against error: the outline dilation with each radius variant, against the
    widest (r8) as the reference image. The planner's choice (the smallest radius that covers
    the widest outline) must cost no error; smaller ones are faster and wrong."""
    from toonflect_harness import compare
    rt = runtimes.RUNTIMES["vulkan-spirv"]
    out = {}
    for radius in ("r8", "r4", "r2"):
        scene = resolve_scene(scene_name)
        em = planner.emit(planner.decide(scene, radius=radius), planner.Manifest(TARGETS))
        sdir = planner.write(em, tmp / scene_name / f"radius-{radius}" / "_script")
        prepared = runtimes.prepare(rt, em.script, sdir, tmp / scene_name / f"radius-{radius}" / "rt", None, Cache(cache_dir()))
        dil, frame, imgs = [], [], None
        for _ in range(runs):
            res = rt.module().execute(prepared)
            imgs = res.images
            for f in res.timings["frames"][1:] or res.timings["frames"]:
                frame.append(f["frame_ms"])
                dil += [p["gpu_ms"] for p in f["passes"] if p["name"].endswith("outline_dilate")]
        out[radius] = {"dilate_gpu_ms": med(dil), "frame_ms": med(frame), "images": imgs}
    ref = out["r8"]["images"]
    for radius, x in out.items():
        cs = [compare.compare(a, b) for a, b in zip(ref, x.pop("images"))]
        x["flip_mean"] = max(c.flip_mean for c in cs)
        x["pixels_differing"] = max(c.frac_over for c in cs)
        x["chosen_by_planner"] = radius == planner.decide(resolve_scene(scene_name)).radius_variant
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--scene", action="append")
    ap.add_argument("--runtime", action="append")
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    scenes = a.scene or canonical()
    rts = a.runtime or list(runtimes.RUNTIMES)
    results = {}
    with tempfile.TemporaryDirectory(prefix="toonflect-rbench-") as tmp:
        for s in scenes:
            for r in rts:
                results[f"{s}/{r}"] = x = bench(s, r, a.runs, Path(tmp))
                print(f"{s}/{r} done", file=sys.stderr)
    print(f"render benchmark: medians of {a.runs} executions (frames after the first), ms")
    print(f"{'scene/runtime':34} {'pipelines':>9} {'create':>8} {'frame':>8} {'gpu sum':>8} | {'noskip:pipes':>12} {'create':>8} {'frame':>8} {'gpu sum':>8} | {'ratio':>6} same")
    for k, x in results.items():
        s, n = x["skip"], x["noskip"]
        g = lambda v: f"{v:8.2f}" if v is not None else "       -"
        print(f"{k:34} {s['pipelines']:9d} {g(s['pipeline_create_ms'])} {g(s['frame_ms'])} {g(s['gpu_ms_sum'] or None)} | "
              f"{n['pipelines']:12d} {g(n['pipeline_create_ms'])} {g(n['frame_ms'])} {g(n['gpu_ms_sum'] or None)} | "
              f"{x['frame_ratio_noskip_over_skip']:6.2f} {'yes' if x['same_image'] else 'NO'}")
    print("\nper-pass GPU ms (skip mode, vulkan runtimes):")
    for k, x in results.items():
        if k.split("/")[1].startswith("vulkan"):
            print(f"  {k}: " + ", ".join(f"{p} {v:.2f}" for p, v in x["skip"]["gpu_ms_per_pass"].items() if v is not None))
    print("\nrun time against error: outline radius variants (vulkan-spirv), error against r8")
    print(f"{'scene':16} {'radius':6} {'dilate gpu ms':>13} {'frame ms':>9} {'FLIP mean':>10} {'pixels off':>11} planner")
    sweep = {}
    with tempfile.TemporaryDirectory(prefix="toonflect-rsweep-") as tmp:
        for s in scenes:
            sweep[s] = radius_sweep(s, a.runs, Path(tmp))
            for radius, x in sweep[s].items():
                print(f"{s:16} {radius:6} {x['dilate_gpu_ms']:13.2f} {x['frame_ms']:9.2f} {x['flip_mean']:10.5f} "
                      f"{100 * x['pixels_differing']:10.2f}% {'<- chosen' if x['chosen_by_planner'] else ''}")
    if a.json:
        a.json.write_text(json.dumps({"runtimes": results, "radius_sweep": sweep}, indent=1))


if __name__ == "__main__":
    main()
