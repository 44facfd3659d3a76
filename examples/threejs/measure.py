"""Drive examples/threejs/index.html in headless Chromium and read its frames back: what
tests/test_threejs_example.py checks and bench/bench_threejs.py measures.

    with Page(chromium) as page:       # Debian's chromium through Playwright, WebGL 2 on SwiftShader
        page.gpu                       # the WebGL renderer string
        page.frame(i)                  # frame i of the scene: H x W x 4 uint8, row 0 = the top
        page.evaluate(js)              # e.g. edit window.toonflect.scene before the next frame()
        page.messages                  # console errors and warnings, page errors, failed requests

The page is served from a fake http origin whose requests are answered from the repository
(ES modules need an http origin), so it reads ../../targets/manifest.json as a web server would.
"""
from __future__ import annotations

import base64
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
ORIGIN = "http://toonflect.local"
TYPES = {".html": "text/html", ".js": "text/javascript", ".json": "application/json", ".glsl": "text/plain"}
BENIGN = "GPU stall due to ReadPixels"     # Chromium's note on every readPixels (the readback), not the page's
PIXELS = """(frame) => { toonflect.draw(frame); const p = toonflect.pixels(); let s = '';
  for (let i = 0; i < p.length; i += 0x8000) s += String.fromCharCode.apply(null, p.subarray(i, i + 0x8000));
  return btoa(s); }"""
GPU = """() => { const gl = document.createElement('canvas').getContext('webgl2');
  const e = gl.getExtension('WEBGL_debug_renderer_info');
  return e ? gl.getParameter(e.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER); }"""


def _serve(route):
    rel = route.request.url[len(ORIGIN) + 1:].split("?")[0]
    path = (ROOT / rel).resolve()
    if ROOT not in path.parents or not path.is_file():
        return route.fulfill(status=404, body="not found")
    return route.fulfill(path=str(path), content_type=TYPES.get(path.suffix, "application/octet-stream"))


class Page:
    def __init__(self, chromium: str):
        self.chromium = chromium
        self.messages: list[str] = []

    def __enter__(self):
        from playwright.sync_api import sync_playwright
        self._pw = sync_playwright().start()
        self._browser = self._pw.chromium.launch(executable_path=self.chromium, args=["--no-sandbox"])
        page = self._page = self._browser.new_page()
        msgs = self.messages
        page.on("console", lambda m: msgs.append(f"console {m.type}: {m.text}")
                if m.type in ("error", "warning") and BENIGN not in m.text else None)
        page.on("pageerror", lambda e: msgs.append(f"page error: {e}"))
        page.on("requestfailed", lambda r: msgs.append(f"request failed: {r.url}"))
        page.route(ORIGIN + "/**", _serve)
        page.goto(f"{ORIGIN}/examples/threejs/index.html")
        page.wait_for_function("() => window.toonflect || null", timeout=60_000)
        self.gpu = page.evaluate(GPU)
        self.size = tuple(page.evaluate("toonflect.scene.size"))
        return self

    def __exit__(self, *exc):
        self._browser.close()
        self._pw.stop()

    def evaluate(self, js: str):
        return self._page.evaluate(js)

    def frame(self, i: int) -> np.ndarray:
        w, h = self.size
        return np.frombuffer(base64.b64decode(self._page.evaluate(PIXELS, i)), np.uint8).reshape(h, w, 4)
