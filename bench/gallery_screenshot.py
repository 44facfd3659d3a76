#!/usr/bin/env python3
"""The gallery as a reader sees it: docs/figures/gallery.png (and docs/figures/gallery.md).

Builds the gallery (`toonflect_harness.gallery.build`) into a scratch folder, serves it on
127.0.0.1, opens it in headless Chromium (Debian's `chromium` through Playwright, WebGL 2 on
SwiftShader), waits until every scene has rendered, stops the camera paths on frame 0 and
takes a screenshot of the top of the page. The .md records the date, machine, browser and
renderer, and what each scene's live frames measured against the reference frames (pixels
that differ), as the page itself shows them.

    .venv/bin/python bench/gallery_screenshot.py [--api webgl2|webgpu]
"""
from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
import threading
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path[:0] = [str(ROOT / "harness"), str(ROOT / "toolchain"), str(HERE)]

from _common import figure_header, figure_meta  # noqa: E402
from toonflect_harness import gallery  # noqa: E402

FLAGS = ["--no-sandbox", "--enable-unsafe-webgpu", "--use-webgpu-adapter=swiftshader", "--enable-unsafe-swiftshader"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--api", choices=["webgl2", "webgpu"], default="webgl2")
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "figures")
    args = ap.parse_args()
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        print("gallery_screenshot: no chromium on PATH (scripts/setup.sh installs it)", file=sys.stderr)
        return 2
    from playwright.sync_api import sync_playwright
    with tempfile.TemporaryDirectory(prefix="toonflect-gallery-") as tmp:
        site = Path(tmp) / "gallery"
        gallery.build(site, log=lambda m: None)
        urls: list[str] = []
        threading.Thread(target=gallery.serve, args=(site, 0), kwargs={"log": lambda m: None, "ready": urls.append},
                         daemon=True).start()
        while not urls:
            threading.Event().wait(0.05)
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=chromium, args=FLAGS)
            page = browser.new_page(viewport={"width": 1400, "height": 1500})
            errors: list[str] = []
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.goto(f"{urls[0]}?api={args.api}")
            page.evaluate("gallery.ready")
            page.evaluate("() => { document.getElementById('play').checked = false;"
                          " for (const v of Object.values(gallery.views)) v.show(0); }")
            about = page.evaluate("document.getElementById('status').textContent")
            stats = page.evaluate("() => Object.fromEntries(Object.keys(gallery.views).map(n => [n, gallery.stats(n)]))")
            counts = page.evaluate("() => Object.fromEntries(Object.entries(gallery.views).map(([n, v]) =>"
                                   " [n, [v.doc.controls.length, v.doc.not_offered.length]]))")
            args.out.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(args.out / "gallery.png"))
            version = browser.version
            browser.close()
    if errors:
        print("gallery_screenshot: console errors:\n  " + "\n  ".join(errors), file=sys.stderr)
        return 1
    meta = figure_meta()
    lines = figure_header("The live gallery", "bench/gallery_screenshot.py", meta)
    lines += [f"Browser: Chromium {version}, headless; {about}.", "",
              "![the gallery, top of the page](gallery.png)", "",
              "Each scene's live frames against the reference runtime's golden frames (pixels whose largest "
              "channel differs at all), as the page shows them under each scene:", "",
              "| scene | controls | not offered | pixels differing per frame |", "| --- | ---: | ---: | --- |"]
    for name, st in stats.items():
        lines.append(f"| {name} | {counts[name][0]} | {counts[name][1]} | "
                     + ", ".join(str(s["differing"]) for s in st) + " |")
    lines += ["", "Thresholds that apply (SwiftShader is not llvmpipe): `[runtime.chromium-webgl2.reference]` and "
              "`[runtime.chromium-webgpu.reference]` in tests/golden/thresholds.toml; tests/test_gallery.py "
              "checks them.", ""]
    (args.out / "gallery.md").write_text("\n".join(lines))
    print(f"wrote {args.out / 'gallery.png'} and {args.out / 'gallery.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
