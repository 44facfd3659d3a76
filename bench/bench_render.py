#!/usr/bin/env python3
"""Render benchmark: what a frame costs on each runtime, and what `make verify` costs.

1. Per canonical scene and runtime: pipeline creation (ms per execution), frame time (wall,
   ms) and the sum of the per-pass GPU times (timestamp queries; GLES: llvmpipe's timer
   queries, which measure the draws only; Dawn on GLES has none), over the frames after the
   first (frame 0 includes the JIT warm-up), min / median / max over N executions (default
   5) of one prepared FrameScript; and per pass on vulkan-spirv (median GPU ms).
2. `make verify`'s cost: the wall time of `toonflect verify` (every scene, every runtime,
   with the report) and of `toonflect render --runtime R` per runtime (every scene; each
   includes the Python start, imports and planning), in fresh processes, min / median / max
   over M runs (default 3).
Skipping's gain is bench_skip.py's figure, the outline search's bench_outline.py's.

Writes docs/figures/render.md (date, machine, tools, command).

    .venv/bin/python bench/bench_render.py [--runs 5] [--verify-runs 3] [--scene S]... [--runtime R]... [--json out.json] [--no-write]
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from _common import ROOT, figure_header, figure_meta, med, spread, timed_run   # noqa: E402  (sets sys.path)
from toonflect.cache import Cache                       # noqa: E402
from toonflect.paths import TARGETS, cache_dir          # noqa: E402
from toonflect_harness import planner, runtimes         # noqa: E402
from toonflect_harness.scenes import canonical, resolve_scene  # noqa: E402

FIG_MD = ROOT / "docs" / "figures" / "render.md"
TOONFLECT = [sys.executable, "-m", "toonflect"]


def frame_costs(scene_name: str, rt_name: str, runs: int, tmp: Path) -> dict:
    rt = runtimes.RUNTIMES[rt_name]
    plan = planner.decide(resolve_scene(scene_name))
    em = planner.emit(plan, planner.Manifest(TARGETS))
    sdir = planner.write(em, tmp / scene_name / "_script")
    prepared = runtimes.prepare(rt, em.script, sdir, tmp / scene_name / rt_name, None, Cache(cache_dir()))
    create, frame, gpu, passes = [], [], [], {}
    for _ in range(runs):
        res = rt.module().execute(prepared, **rt.kwargs)
        create.append(res.timings["pipeline_create_ms"])
        fr = res.timings["frames"][1:] or res.timings["frames"]
        frame.append(sum(f["frame_ms"] for f in fr) / len(fr))
        sums = [sum(p["gpu_ms"] for p in f["passes"]) if all(p["gpu_ms"] is not None for p in f["passes"]) else None
                for f in fr]
        gpu.append(None if None in sums else sum(sums) / len(sums))
        for f in fr:
            for p in f["passes"]:
                passes.setdefault(p["name"], []).append(p["gpu_ms"])
    return {"pipelines": len(em.script["pipelines"]), "passes_per_frame": len(em.script["frames"][0]["passes"]),
            "pipeline_create_ms": spread(create), "frame_ms": spread(frame), "gpu_ms": spread(gpu),
            "gpu_ms_per_pass": {k: med(v) for k, v in passes.items()}}


def verify_costs(rts: list[str], runs: int, tmp: Path) -> dict:
    out = {"verify": [], **{rt: [] for rt in rts}}
    env = dict(os.environ)
    for i in range(runs):
        out["verify"].append(timed_run(TOONFLECT + ["verify", "--report", tmp / f"report{i}"], env))
        for rt in rts:
            out[rt].append(timed_run(TOONFLECT + ["render", "--runtime", rt, "--out", tmp / f"render{i}-{rt}"], env))
        print(f"verify run {i + 1}/{runs}: {out['verify'][-1]:.1f} s", file=sys.stderr)
    return {k: spread(v) for k, v in out.items()}


def f1(m, unit="") -> str:
    return "—" if not m else f"{m['median']:.1f}{unit} ({m['min']:.1f}–{m['max']:.1f})"


def write_md(results: dict, verify: dict | None, meta: dict, runs: int, vruns: int) -> str:
    lines = figure_header("Render cost per runtime", "bench/bench_render.py", meta)
    lines += [f"Canonical scenes at their own size (320 x 240; reflectors 480 x 200), with the planner's skipping. "
              f"Per execution of one prepared FrameScript: pipeline creation, and the mean over the frames after the "
              f"first of the frame's wall time and of the sum of its passes' GPU times (timestamp queries; GLES: "
              f"llvmpipe's timer queries measure the draws only; dawn-wgsl has none). Median (min–max) over {runs} "
              f"executions, ms.", "",
              "| scene | runtime | pipelines | passes | create ms | frame ms | GPU ms |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    for (s, rt), x in results.items():
        lines.append(f"| {s} | {rt} | {x['pipelines']} | {x['passes_per_frame']} | {f1(x['pipeline_create_ms'])} | "
                     f"{f1(x['frame_ms'])} | {f1(x['gpu_ms'])} |")
    lines += ["", "Per pass on vulkan-spirv (median GPU ms):", ""]
    for (s, rt), x in results.items():
        if rt == "vulkan-spirv":
            lines.append(f"- {s}: " + ", ".join(f"{p} {v:.2f}" for p, v in x["gpu_ms_per_pass"].items() if v is not None))
    if verify:
        lines += ["", f"## `make verify`", "",
                  f"Wall time in fresh processes, median (min–max) over {vruns} runs, seconds: `toonflect verify` "
                  f"(every canonical scene on every runtime, comparisons and the report), and `toonflect render "
                  f"--runtime R` alone for each runtime (every scene; each includes Python's start, imports and "
                  f"planning).", "", "| what | s |", "| --- | --- |",
                  f"| `toonflect verify` | {f1(verify['verify'])} |"]
        lines += [f"| `toonflect render --runtime {rt}` | {f1(v)} |" for rt, v in verify.items() if rt != "verify"]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--verify-runs", type=int, default=3, help="0: leave out the make verify figures")
    ap.add_argument("--scene", action="append")
    ap.add_argument("--runtime", action="append", choices=list(runtimes.RUNTIMES))
    ap.add_argument("--json", type=Path)
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args(argv)
    scenes, rts = a.scene or canonical(), a.runtime or list(runtimes.RUNTIMES)
    results = {}
    with tempfile.TemporaryDirectory(prefix="toonflect-rbench-") as tmp:
        for s in scenes:
            for r in rts:
                results[(s, r)] = frame_costs(s, r, a.runs, Path(tmp))
                print(f"{s}/{r} done", file=sys.stderr)
        verify = verify_costs(rts, a.verify_runs, Path(tmp)) if a.verify_runs else None
    meta = figure_meta()
    if a.json:
        a.json.write_text(json.dumps({"frames": {f"{s}/{r}": x for (s, r), x in results.items()},
                                      "verify": verify, "meta": meta}, indent=1))
    text = write_md(results, verify, meta, a.runs, a.verify_runs)
    if a.no_write:
        print(text)
    else:
        FIG_MD.write_text(text)
        print(f"wrote {FIG_MD.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
