"""Scale: the canonical scenes at 1920 x 1080 and 3840 x 2160 on vulkan-spirv and
gles-glsl310es, time and peak memory per frame, and the verify comparison at those sizes
(issue 10). Writes docs/figures/scale.md.

    .venv/bin/python bench/bench_scale.py                # every canonical scene, 3 runs
    .venv/bin/python bench/bench_scale.py --scene toon-basics --runs 1 --no-figure

Contract
- Each measurement is one fresh process (`--one SCENE W H RUNTIME OUT`): the scene at that
  size, cut to its first frame, rendered by `render.render_scene` on one runtime, frames
  written as PNGs. Its peak resident memory comes from the kernel (os.wait4's ru_maxrss: the
  whole process, Python, numpy and the driver included); its time is the executor's
  `frame_ms` (uniform upload to the end of readback) and the process's wall time. `--runs`
  runs each, the table gives min / median / max.
- Then, once per scene and size, what `verify` does with the two runtimes' frames, in one
  fresh process too (`--compare`): compare.compare(vulkan-spirv, gles-glsl310es) with the
  scene's `reference` thresholds from tests/golden/thresholds.toml, unchanged by the size,
  with the colour map; time, peak memory, the metrics and the verdict.
- Goal (issue 10): peak memory under 1 GB at 3840 x 2160, and time and memory growing no
  faster than the pixel count (the 4K / 1080p ratios, against 4.0, are in the table).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, figure_header, figure_meta, scene_variant_text, spread   # noqa: E402

SIZES = ((1920, 1080), (3840, 2160))
RUNTIMES = ("vulkan-spirv", "gles-glsl310es")
FIGURE = ROOT / "docs" / "figures" / "scale.md"


def _variant(scene: str, w: int, h: int, folder: Path) -> Path:
    from toonflect_harness.scenes import SCENES_DIR

    def edit(d):
        d["size"], d["frames"] = [w, h], 1
        d["name"] = f"{scene}-{w}x{h}"
    p = folder / f"{scene}-{w}x{h}.toml"
    p.write_text(scene_variant_text(SCENES_DIR / f"{scene}.toml", edit))
    return p


def one(scene: str, w: int, h: int, runtime: str, out: Path) -> dict:
    """In the measured process: render, return the executor's timings."""
    from toonflect_harness import render
    path = _variant(scene, w, h, out)
    run = render.render_scene(str(path), [runtime], out, log=lambda m: None)
    if run.errors:
        return {"error": run.errors[runtime]}
    t = run.timings[runtime]
    return {"frame_ms": [f["frame_ms"] for f in t["frames"]], "device": t["device"]}


def compare_one(scene: str, w: int, h: int, out: Path) -> dict:
    """In the measured process: what verify does with the two runtimes' frames."""
    from toonflect_harness import compare
    th = compare.load_thresholds(ROOT / "tests" / "golden" / "thresholds.toml")
    lim = compare.limits_for(th, scene, RUNTIMES[1], "reference")
    name = f"{scene}-{w}x{h}"
    a = compare.read_png(out / name / RUNTIMES[0] / "000.png")
    b = compare.read_png(out / name / RUNTIMES[1] / "000.png")
    t0 = time.perf_counter()
    c = compare.compare(a, b, lim["pixel_threshold"], want_map=True)
    compare.write_png(out / f"{name}.vs-reference.png", c.error_map)
    return {"compare_ms": (time.perf_counter() - t0) * 1000, "metrics": c.metrics(), "failures": c.failures(lim)}


def _measured(args: list[str]) -> tuple[dict, float, float]:
    """(JSON it printed, wall s, peak RSS MiB) of one fresh process of this script."""
    t0 = time.perf_counter()
    p = subprocess.Popen([sys.executable, __file__, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    out_text, err_text = p.stdout.read(), p.stderr.read()
    _, status, usage = os.wait4(p.pid, 0)
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        return {"error": (err_text.strip().splitlines() or [f"exit {p.returncode}"])[-1]}, wall, usage.ru_maxrss / 1024
    return json.loads(out_text.strip().splitlines()[-1]), wall, usage.ru_maxrss / 1024


def measure(scenes: list[str], runs: int, log=print) -> dict:
    rows, devices = [], {}
    with tempfile.TemporaryDirectory(prefix="bench-scale-") as tmp:
        out = Path(tmp)
        for scene in scenes:
            for w, h in SIZES:
                for rt in RUNTIMES:
                    frame_ms, walls, mems, err = [], [], [], None
                    for _ in range(runs):
                        res, wall, mem = _measured(["--one", scene, str(w), str(h), rt, str(out)])
                        if "error" in res:
                            err = res["error"]
                            break
                        devices[rt] = res["device"]
                        frame_ms += res["frame_ms"]
                        walls.append(wall)
                        mems.append(mem)
                    rows.append({"scene": scene, "size": [w, h], "runtime": rt, "frame_ms": spread(frame_ms),
                                 "wall_s": spread(walls), "rss_mib": spread(mems), "error": err})
                    log(f"{scene} {w}x{h} {rt}: {rows[-1]}")
                res, wall, mem = _measured(["--compare", scene, str(w), str(h), str(out)])
                rows.append({"scene": scene, "size": [w, h], "runtime": "compare", "wall_s": spread([wall]),
                             "rss_mib": spread([mem]), **res})
                log(f"{scene} {w}x{h} compare: {rows[-1]}")
    return {"rows": rows, "devices": devices, "runs": runs}


def _fmt(s: dict | None, f: str) -> str:
    return "-" if s is None else " / ".join(format(s[k], f) for k in ("min", "median", "max"))


def figure(res: dict, meta: dict) -> str:
    lines = figure_header("Scale: 1920 x 1080 and 3840 x 2160", "bench/bench_scale.py", meta)
    lines += [f"Each canonical scene's first frame, {res['runs']} runs each, every run a fresh process. "
              "Frame: the executor's `frame_ms` (upload to readback). Peak: the process's peak resident "
              "memory (kernel ru_maxrss; Python, numpy and the driver included). Goal: peak under 1 GB "
              "(953.7 MiB) at 3840 x 2160, and time and memory growing no faster than the pixel count "
              "(x 4.0 from 1080p to 4K).", "",
              "| scene | runtime | size | frame ms (min / median / max) | process s | peak MiB | 4K / 1080p time, memory |",
              "| --- | --- | --- | --- | --- | --- | --- |"]
    rows = res["rows"]
    by = {(r["scene"], r["runtime"], tuple(r["size"])): r for r in rows}
    worst = 0.0
    for r in rows:
        if r["runtime"] == "compare":
            continue
        key = (r["scene"], r["runtime"])
        ratio = ""
        small, big = by.get(key + (SIZES[0],)), by.get(key + (SIZES[1],))
        if tuple(r["size"]) == SIZES[1] and small and big and small["frame_ms"] and big["frame_ms"]:
            ratio = (f"{big['frame_ms']['median'] / small['frame_ms']['median']:.2f}, "
                     f"{big['rss_mib']['median'] / small['rss_mib']['median']:.2f}")
        if tuple(r["size"]) == SIZES[1] and r["rss_mib"]:
            worst = max(worst, r["rss_mib"]["max"])
        size = f"{r['size'][0]} x {r['size'][1]}"
        if r["error"]:
            lines.append(f"| {r['scene']} | {r['runtime']} | {size} | failed: {r['error']} | | | |")
        else:
            lines.append(f"| {r['scene']} | {r['runtime']} | {size} | {_fmt(r['frame_ms'], '.0f')} | "
                         f"{_fmt(r['wall_s'], '.1f')} | {_fmt(r['rss_mib'], '.0f')} | {ratio} |")
    lines += ["", f"Largest peak at 3840 x 2160: {worst:.0f} MiB ({'under' if worst < 953.7 else 'over'} 1 GB).", "",
              f"`verify` at these sizes: {RUNTIMES[1]} against {RUNTIMES[0]} with the scene's `reference` "
              "thresholds (tests/golden/thresholds.toml, the same at every size), colour map included, in a "
              "fresh process:", "",
              "| scene | size | compare s | peak MiB | max_abs | frac_over | flip_mean | flip_p99 | verdict |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        if r["runtime"] != "compare":
            continue
        size = f"{r['size'][0]} x {r['size'][1]}"
        if "metrics" not in r:
            lines.append(f"| {r['scene']} | {size} | failed: {r.get('error')} | | | | | | |")
            continue
        m = r["metrics"]
        lines.append(f"| {r['scene']} | {size} | {r['compare_ms'] / 1000:.1f} | {r['rss_mib']['max']:.0f} | "
                     f"{m['max_abs']} | {m['frac_over']:.2g} | {m['flip_mean']:.3g} | {m['flip_p99']:.3g} | "
                     f"{'; '.join(r['failures']) or 'within'} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", action="append", help="scene (repeatable; default: every canonical scene)")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--no-figure", action="store_true")
    ap.add_argument("--one", nargs=5, metavar=("SCENE", "W", "H", "RUNTIME", "OUT"), help=argparse.SUPPRESS)
    ap.add_argument("--compare", nargs=4, metavar=("SCENE", "W", "H", "OUT"), help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.one:
        s, w, h, rt, out = a.one
        print(json.dumps(one(s, int(w), int(h), rt, Path(out))))
        return 0
    if a.compare:
        s, w, h, out = a.compare
        print(json.dumps(compare_one(s, int(w), int(h), Path(out))))
        return 0
    from toonflect_harness.scenes import canonical
    res = measure(a.scene or canonical(), a.runs, log=lambda m: print(m, file=sys.stderr))
    text = figure(res, figure_meta(res["devices"]))
    print(text)
    if not a.no_figure:
        FIGURE.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
