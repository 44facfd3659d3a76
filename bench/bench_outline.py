#!/usr/bin/env python3
"""Outline benchmark: run time against error of the outline searches, over outline widths.

Every canonical scene is rendered at 1280 x 720 (its first two frames), with every object
that has an outline given width w, for w in 1, 2, 4, 8, 16 and 32 (the search radius is the
smallest variant that covers w: r2 .. r32), by each search of the outline technique
(harness/toonflect_harness/techniques/outline.py):
- `dilate`: the (2R+1)^2 brute-force dilation, the reference;
- `separable`: exact, a row pass and a column pass of 2R+1 taps;
- `jfa`: jump flooding, len(outline.jfa_steps(R)) passes of 9 taps, approximate.
on vulkan-spirv and gles-glsl310es. Configurations run N times (default 3; the dilation at
radius 16 and 32, which takes seconds a frame, once), interleaved, each run starting at
another configuration, so a slow spell of the shared machine falls on all alike.

Time: the outline search's passes of a frame (every view's; not the composite), the mean
over the frames after the first (frame 0 includes the JIT warm-up): on vulkan-spirv the sum
of their timestamp-query GPU times, on gles-glsl310es the sum of their wall times up to
glFinish (llvmpipe's GL timer queries miss most of the work); min / median / max over runs.
Error: each frame of a search against the dilation's same frame on the same runtime: pixels
that differ, and NVIDIA FLIP mean (compare.py); the max over frames.

Writes docs/figures/outline.md (tables per runtime, the goals: speed-up at width 8, growth
from width 1 to 32; date, machine, tools, command) and docs/figures/outline.png (time
against width per search and runtime; needs matplotlib).

    .venv/bin/python bench/bench_outline.py [--runs 3] [--scene S]... [--width W]... [--runtime R]... [--json out.json] [--no-write]
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import ROOT, figure_header, figure_meta, scene_variant_text, spread   # noqa: E402  (sets sys.path)

from toonflect_harness import compare, render, runtimes     # noqa: E402
from toonflect_harness.scenes import canonical, resolve_scene   # noqa: E402
from toonflect_harness.techniques import outline            # noqa: E402

WIDTHS = (1, 2, 4, 8, 16, 32)
SEARCHES = ("dilate", "separable", "jfa")
RUNTIMES = ("vulkan-spirv", "gles-glsl310es")
SIZE = (1280, 720)
FRAMES = 2
HEAVY = {("dilate", 16), ("dilate", 32)}       # run once: seconds a frame on a CPU rasterizer
FIG_MD = ROOT / "docs" / "figures" / "outline.md"
FIG_PNG = ROOT / "docs" / "figures" / "outline.png"


def radius_for(width: int) -> str:
    return next(n for n, r in sorted(outline.RADII.items(), key=lambda kv: kv[1]) if r >= width)


def scene_at_width(scene: str, width: int, out_dir: Path) -> Path:
    """An edited copy of canonical `scene`: 1280 x 720, FRAMES frames, every outlined object
    at `width` (the name is kept)."""
    def edit(d):
        d["size"] = list(SIZE)
        d["frames"] = min(d["frames"], FRAMES)
        for o in d["objects"]:
            if o.get("params", {}).get("outline_width", 0) > 0:
                o["params"]["outline_width"] = width
    path = out_dir / f"{scene}-w{width}" / f"{scene}.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(scene_variant_text(resolve_scene(scene).path, edit))
    return path


def search_ms(timings: dict, runtime: str) -> float | None:
    """The outline search's time per frame (mean over frames after the first)."""
    key = "gpu_ms" if runtime.startswith("vulkan") else "cpu_ms"
    per = []
    for fr in timings["frames"][1:] or timings["frames"]:
        vals = [p[key] for p in fr["passes"] if ".outline_" in f".{p['name']}" and not p["name"].endswith("outline_composite")]
        if any(v is None for v in vals):
            return None
        per.append(sum(vals))
    return float(np.mean(per)) if per else None


def measure(scenes, widths, searches, runtimes_, runs: int, work: Path, log=print) -> list[dict]:
    configs = [(s, w, h, rt) for s in scenes for w in widths for h in searches for rt in runtimes_]
    times: dict[tuple, list] = {c: [] for c in configs}
    images: dict[tuple, list] = {}
    paths = {(s, w): scene_at_width(s, w, work) for s in scenes for w in widths}
    for rep in range(runs):
        order = configs[rep % len(configs):] + configs[:rep % len(configs)]
        for c in order:
            s, w, how, rt = c
            if rep > 0 and (how, w) in HEAVY:
                continue
            run = render.render_scene(str(paths[(s, w)]), [rt], work / "out" / f"{s}-{w}-{how}",
                                      radius=radius_for(w), outline=how, log=lambda m: None)
            if run.errors:
                raise SystemExit(f"{s} w{w} {how} {rt}: {run.errors[rt]}")
            assert run.plan.choices["outline_search"] == how
            times[c].append(search_ms(run.timings[rt], rt))
            images.setdefault(c, run.images[rt])
        log(f"run {rep + 1}/{runs} done")
    rows = []
    for c in configs:
        s, w, how, rt = c
        ref = images[(s, w, "dilate", rt)] if "dilate" in searches else None
        differ = flip = None
        if ref is not None:
            assert len(ref) == len(images[c])
            differ = max(int(np.any(a != b, axis=-1).sum()) for a, b in zip(ref, images[c]))
            flip = max(compare.compare(a, b).flip_mean for a, b in zip(ref, images[c]))
        rows.append({"scene": s, "width": w, "radius": radius_for(w), "search": how, "runtime": rt,
                     "ms": spread(times[c]), "runs": len([t for t in times[c] if t is not None]),
                     "pixels_differ": differ, "share_differ": None if differ is None else differ / (SIZE[0] * SIZE[1]),
                     "flip_mean": flip})
    return rows


def summary(rows: list[dict]) -> dict:
    """Per runtime and search, the median over scenes of the median time at each width; the
    speed-up over the dilation at width 8; the growth from width 1 to 32."""
    out = {}
    for rt in sorted({r["runtime"] for r in rows}):
        for how in sorted({r["search"] for r in rows}, key=SEARCHES.index):
            by_w = {}
            for w in sorted({r["width"] for r in rows}):
                ms = [r["ms"]["median"] for r in rows if (r["runtime"], r["search"], r["width"]) == (rt, how, w) and r["ms"]]
                by_w[w] = float(np.median(ms)) if ms else None
            out[(rt, how)] = by_w
    goals = {}
    for (rt, how), by_w in out.items():
        base = out.get((rt, "dilate"), {})
        goals[(rt, how)] = {
            "speedup_w8": (base.get(8) / by_w[8]) if base.get(8) and by_w.get(8) else None,
            "growth_1_32": (by_w[32] / by_w[1]) if by_w.get(32) and by_w.get(1) else None}
    return {"by_width": out, "goals": goals}


def fmt_ms(m) -> str:
    return "—" if not m else f"{m['median']:.1f} ({m['min']:.1f}–{m['max']:.1f})"


def write_md(rows, summ, meta, runs: int) -> str:
    lines = figure_header("Outline searches: time against error, by width", "bench/bench_outline.py", meta)
    lines += [f"Canonical scenes at {SIZE[0]} x {SIZE[1]}, their first {FRAMES} frames, every outlined object at "
              f"width w (radius: the smallest variant >= w). Search time per frame: vulkan-spirv GPU timestamps, "
              f"gles-glsl310es wall time to glFinish; median (min–max) over {runs} runs (the dilation at width 16 "
              f"and 32: 1 run). Error against the dilation (the exact reference) on the same runtime: pixels that "
              f"differ in the final image and FLIP mean, the max over frames.", ""]
    lines += ["## Goals", "",
              "| runtime | search | speed-up over the dilation at width 8 | time at width 32 / width 1 | "
              "max pixels differing (any scene, width) |", "| --- | --- | --- | --- | --- |"]
    for (rt, how), g in summ["goals"].items():
        worst = max((r["pixels_differ"] or 0) for r in rows if (r["runtime"], r["search"]) == (rt, how))
        sp = "—" if g["speedup_w8"] is None else f"{g['speedup_w8']:.1f}x"
        gr = "—" if g["growth_1_32"] is None else f"{g['growth_1_32']:.1f}x"
        lines.append(f"| {rt} | `{how}` | {sp} | {gr} | {worst} |")
    lines += ["", "Median over scenes of each configuration's median search time (ms):", "",
              "| runtime | search | " + " | ".join(f"w {w}" for w in WIDTHS) + " |",
              "| --- | --- | " + " | ".join("---" for _ in WIDTHS) + " |"]
    for (rt, how), by_w in summ["by_width"].items():
        lines.append(f"| {rt} | `{how}` | " + " | ".join("—" if by_w.get(w) is None else f"{by_w[w]:.1f}" for w in WIDTHS) + " |")
    for rt in sorted({r["runtime"] for r in rows}):
        lines += ["", f"## {rt}", "", "| scene | width | radius | search | search ms | pixels differing | FLIP mean |",
                  "| --- | --- | --- | --- | --- | --- | --- |"]
        for r in rows:
            if r["runtime"] != rt:
                continue
            flip = "—" if r["flip_mean"] is None else f"{r['flip_mean']:.5f}"
            lines.append(f"| {r['scene']} | {r['width']} | {r['radius']} | `{r['search']}` | {fmt_ms(r['ms'])} | "
                         f"{r['pixels_differ']} | {flip} |")
    lines += ["", "![search time against width](outline.png)", ""]
    return "\n".join(lines)


def plot(summ, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    rts = sorted({rt for rt, _ in summ["by_width"]})
    fig, axes = plt.subplots(1, len(rts), figsize=(5.5 * len(rts), 4), squeeze=False)
    for ax, rt in zip(axes[0], rts):
        for (r, how), by_w in summ["by_width"].items():
            if r != rt:
                continue
            ws = [w for w in WIDTHS if by_w.get(w)]
            ax.plot(ws, [by_w[w] for w in ws], marker="o", label=how)
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks(WIDTHS, [str(w) for w in WIDTHS])
        ax.set_xlabel("outline width (px)")
        ax.set_ylabel("search ms per frame (median over scenes)")
        ax.set_title(f"{rt}, {SIZE[0]} x {SIZE[1]}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--scene", action="append")
    ap.add_argument("--width", type=int, action="append")
    ap.add_argument("--search", action="append", choices=SEARCHES)
    ap.add_argument("--runtime", action="append", choices=list(runtimes.RUNTIMES))
    ap.add_argument("--json", type=Path)
    ap.add_argument("--no-write", action="store_true", help="do not write docs/figures")
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        rows = measure(a.scene or canonical(), a.width or WIDTHS, a.search or SEARCHES, a.runtime or RUNTIMES,
                       a.runs, Path(tmp), log=lambda m: print(m, file=sys.stderr))
    summ = summary(rows)
    meta = figure_meta()
    if a.json:
        a.json.write_text(json.dumps({"rows": rows, "meta": meta}, indent=1))
    if not a.no_write:
        FIG_MD.write_text(write_md(rows, summ, meta, a.runs))
        plot(summ, FIG_PNG)
        print(f"wrote {FIG_MD.relative_to(ROOT)} and {FIG_PNG.relative_to(ROOT)}")
    for (rt, how), g in summ["goals"].items():
        print(rt, how, g)
    return 0


if __name__ == "__main__":
    sys.exit(main())
