#!/usr/bin/env python3
"""Browser runtimes against the reference: how far SwiftShader (Chromium's WebGL 2 and WebGPU)
is from lavapipe, frame by frame.

Every canonical scene at its own size, and toon-basics and reflectors at 1920 x 1080, rendered
(`render.render_scene`, the same path as `toonflect verify`) on vulkan-spirv, chromium-webgl2
and chromium-webgpu. Per frame and browser runtime: pixels that differ at all from
vulkan-spirv, their share, the compare.py metrics the thresholds bound (frac_over at
pixel_threshold 2, FLIP mean and p99, max_abs), the smallest non-zero per-channel difference
(a rounding level would be 1 or 2), and the share of differing pixels whose colour equals the
reference colour of one of their 8 neighbours (an edge moved by one pixel). And whether the two
browser runtimes agree bit for bit. Writes docs/figures/browser.md.

    .venv/bin/python bench/bench_browser.py [--scene S]... [--no-write]
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import ROOT, figure_header, figure_meta, scene_variant_text   # noqa: E402  (sets sys.path)

from toonflect_harness import compare, render   # noqa: E402
from toonflect_harness.scenes import SCENES_DIR, canonical   # noqa: E402

BROWSERS = ("chromium-webgl2", "chromium-webgpu")
REF = "vulkan-spirv"
LARGE = (("toon-basics", (1920, 1080)), ("reflectors", (1920, 1080)))
FIG = ROOT / "docs" / "figures" / "browser.md"


def neighbour_share(ref: np.ndarray, img: np.ndarray, diff: np.ndarray) -> float:
    """Of the pixels in `diff`, the share whose colour in `img` is the colour `ref` has at one
    of their 8 neighbours."""
    h, w = diff.shape
    pad = np.pad(ref[..., :3], ((1, 1), (1, 1), (0, 0)), mode="edge")
    hit = np.zeros_like(diff)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            if dy or dx:
                n = pad[1 + dy:1 + dy + h, 1 + dx:1 + dx + w]
                hit |= np.all(n == img[..., :3], axis=-1)
    return float((hit & diff).sum() / max(1, diff.sum()))


def measure(spec: str, label: str, tmp: Path) -> list[dict]:
    run = render.render_scene(spec, [REF, *BROWSERS], tmp / label, log=lambda m: None)
    if run.errors:
        raise SystemExit(f"bench_browser: {label}: {run.errors}")
    rows = []
    for i, ref in enumerate(run.images[REF]):
        row = {"scene": label, "frame": i, "size": f"{ref.shape[1]} x {ref.shape[0]}",
               "apis_equal": bool(np.array_equal(run.images[BROWSERS[0]][i], run.images[BROWSERS[1]][i]))}
        for rt in BROWSERS:
            img = run.images[rt][i]
            d = np.abs(img[..., :3].astype(int) - ref[..., :3].astype(int))
            diff = d.max(axis=-1) > 0
            c = compare.compare(ref, img, 2)
            row[rt] = {"differing": int(diff.sum()), "share": float(diff.mean()), **c.metrics(),
                       "smallest": int(d[d > 0].min()) if diff.any() else 0,
                       "neighbour": neighbour_share(ref, img, diff)}
        rows.append(row)
    return rows


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scene", action="append")
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="toonflect-browser-") as d:
        tmp = Path(d)
        for s in a.scene or canonical():
            rows += measure(s, s, tmp)
        for s, (w, h) in LARGE:
            if a.scene and s not in a.scene:
                continue
            p = tmp / f"{s}-{w}x{h}.toml"
            p.write_text(scene_variant_text(SCENES_DIR / f"{s}.toml", lambda data: data.update(size=[w, h])))
            rows += measure(str(p), f"{s} @ {w} x {h}", tmp)
    lines = figure_header("Browser runtimes against the reference", "bench/bench_browser.py", figure_meta())
    canon = [r for r in rows if "@" not in r["scene"]]
    big = [r for r in rows if "@" in r["scene"]]
    allb = [r[rt] for r in rows for rt in BROWSERS]
    cb = [r[rt] for r in canon for rt in BROWSERS]
    bb = [r[rt] for r in big for rt in BROWSERS]
    worst = max(canon, key=lambda r: r[BROWSERS[0]]["frac_over"]) if canon else None
    import subprocess
    version = subprocess.run(["chromium", "--version"], capture_output=True, text=True).stdout.strip()
    lines += [f"Browser: {version}, headless (Playwright). {len(rows)} frames; Chromium's WebGL 2 and WebGPU "
              f"(both SwiftShader) against {REF} (lavapipe).", "",
              "## Summary", "",
              f"- The two browser runtimes are bit-identical to each other on {sum(r['apis_equal'] for r in rows)} "
              f"of {len(rows)} frames.",
              ]
    if cb:
        lines += [f"- Canonical sizes: {min(x['differing'] for x in cb)} to {max(x['differing'] for x in cb)} pixels "
                  f"a frame differ, {min(x['share'] for x in cb):.2%} to {max(x['share'] for x in cb):.2%} of the "
                  f"pixels; worst {worst['scene']} frame {worst['frame']}: frac_over "
                  f"{worst[BROWSERS[0]]['frac_over']:.3g}, flip_mean {worst[BROWSERS[0]]['flip_mean']:.3g}, "
                  f"flip_p99 {worst[BROWSERS[0]]['flip_p99']:.3g}."]
    if bb:
        lines += [f"- At 1920 x 1080: {min(x['share'] for x in bb):.3%} to {max(x['share'] for x in bb):.3%} of the pixels."]
    if allb:
        lines += [f"- The smallest per-channel difference of any differing pixel: {min(x['smallest'] for x in allb if x['differing'])} "
                  f"levels (a rounding step would be 1 or 2): every difference is a whole colour step.",
                  f"- Differing pixels whose colour is the reference colour of a neighbour (an edge moved by "
                  f"one pixel): {sum(x['neighbour'] * x['differing'] for x in allb) / max(1, sum(x['differing'] for x in allb)):.0%} "
                  f"over all frames (per frame: the table).", ""]
    lines += ["## Per frame", "",
              "| scene | frame | size | runtime | pixels differing | share | frac_over | flip_mean | flip_p99 | smallest | neighbour's colour | APIs equal |",
              "| --- | ---: | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    for r in rows:
        for rt in BROWSERS:
            x = r[rt]
            lines.append(f"| {r['scene']} | {r['frame']} | {r['size']} | {rt} | {x['differing']} | {x['share']:.3%} | "
                         f"{x['frac_over']:.3g} | {x['flip_mean']:.3g} | {x['flip_p99']:.3g} | {x['smallest']} | "
                         f"{x['neighbour']:.0%} | {'yes' if r['apis_equal'] else 'no'} |")
    lines.append("")
    text = "\n".join(lines)
    if a.no_write:
        print(text)
    else:
        FIG.write_text(text)
        print(f"wrote {FIG}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
