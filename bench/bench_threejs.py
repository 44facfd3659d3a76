#!/usr/bin/env python3
"""The three.js example (examples/threejs) against the reference runtime: how many pixels differ.

Renders planar-mirror on vulkan-spirv (`render.render_scene`), opens examples/threejs/index.html
in headless Chromium (examples/threejs/measure.py: WebGL 2 on SwiftShader) and compares each
frame (compare.py: frac_over at pixel_threshold 2, FLIP mean and p99) and counts the pixels that
differ at all. Writes docs/figures/threejs.md.

    .venv/bin/python bench/bench_threejs.py [--no-write]
"""
from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import ROOT, figure_header, figure_meta   # noqa: E402  (sets sys.path)

sys.path.insert(0, str(ROOT / "examples" / "threejs"))
from measure import Page   # noqa: E402
from toonflect_harness import compare, render   # noqa: E402

SCENE = "planar-mirror"
FIG = ROOT / "docs" / "figures" / "threejs.md"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-write", action="store_true")
    a = ap.parse_args()
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("bench_threejs: no chromium on PATH (scripts/setup.sh installs it)", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="toonflect-threejs-") as d:
        run = render.render_scene(SCENE, ["vulkan-spirv"], Path(d), log=lambda m: None)
    refs = run.images["vulkan-spirv"]
    with Page(chromium) as page:
        got = [page.frame(i) for i in range(len(refs))]
        gpu, msgs = page.gpu, page.messages
    if msgs:
        print("bench_threejs: the page reported:\n  " + "\n  ".join(msgs), file=sys.stderr)
        return 1
    lines = figure_header("The three.js example against the reference", "bench/bench_threejs.py", figure_meta())
    lines += [f"examples/threejs draws {SCENE} with three.js and the shipped GLSL ES 3.00 in headless Chromium "
              f"({gpu}); each frame against a fresh vulkan-spirv render.", "",
              "| frame | pixels that differ | of | frac_over | flip_mean | flip_p99 |",
              "| ---: | ---: | ---: | ---: | ---: | ---: |"]
    for i, (ref, img) in enumerate(zip(refs, got)):
        c = compare.compare(ref, img)
        n = int((ref[..., :3] != img[..., :3]).any(-1).sum())
        lines.append(f"| {i} | {n} | {ref.shape[0] * ref.shape[1]:,} | {c.frac_over:.3%} | {c.flip_mean:.3g} | {c.flip_p99:.3g} |")
    lines += ["", "The test's bound (tests/test_threejs_example.py THRESHOLD) and why: examples/threejs/README.md.", ""]
    text = "\n".join(lines)
    if a.no_write:
        print(text)
    else:
        FIG.write_text(text)
        print(f"wrote {FIG}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
