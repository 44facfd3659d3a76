"""The browser runtimes: a FrameScript in Debian's real Chromium, headless, driven by Playwright.

    available(api="webgpu") -> (ok, adapter / renderer, or why not)
    execute(script_dir, *, device=None, validation=False, api="webgpu"|"webgl2") -> Result

`chromium-webgpu` runs the shipped WGSL through the browser's WebGPU (navigator.gpu: Dawn
inside Chromium, core WebGPU, on SwiftShader's Vulkan), `chromium-webgl2` the shipped GLSL ES
3.00 text through WebGL 2 (ANGLE on SwiftShader's Vulkan). Both run the same page script,
harness/web/page.mjs, which uses harness/web/framescript_webgpu.mjs (the interpreter Dawn under
Node uses too) or harness/web/framescript_webgl2.mjs (exec_gles.py's semantics in WebGL 2);
their top comments are the contract.

One browser per `execute`: Playwright starts the system `chromium` (never Playwright's own
browser download) with the flags in `FLAGS`, opens a page on the fake origin `ORIGIN`, and
answers every request of the page from disk with `page.route` (no network server: an https
origin, so the page is a secure context and navigator.gpu exists): `/harness/web/*.mjs` the
modules, `/fs/<absolute path>` the files the FrameScript names (frame.json, blobs, shader
texts), nothing else (403). Frames come back as base64 strings from one `page.evaluate`.

Failures are ExecutorError with one line: the page's own message (it names the frame / pass /
draw / resource), or a browser console error or page error, named with the pass the page
announced last (page.mjs logs `toonflect-step: <where>` before each pass). With
`validation=True` the browser's console warnings (WebGL errors the browser reports, WebGPU
warnings) are validation messages; compiler warnings of the shaders always are.

`device`: None takes the browser's adapter / renderer; a string must be a substring
(case-insensitive) of it, else ExecutorError. Timings: as the other executors, plus
`startup` (launch_ms: Playwright and the browser; page_ms: page and module load; load_ms: the
script and its files; device_ms: adapter and device, or the WebGL 2 context) and `adapter`
(what the browser offered: WebGPU adapter info, features and core/compat, or the WebGL
renderer, version and extensions); `toonflect render` writes both into timings.json.
Environment: TOONFLECT_CHROMIUM (the browser binary; default `chromium` on PATH),
TOONFLECT_CHROMIUM_TIMEOUT (seconds per execute, default 300).
"""
from __future__ import annotations

import base64
import functools
import json
import os
import shutil
import time
from pathlib import Path
from urllib.parse import unquote, urlsplit

import numpy as np

from . import framescript
from .result import ExecutorError, Result

ORIGIN = "https://toonflect.local"
WEB_DIR = Path(__file__).resolve().parent.parent / "web"
FLAGS = ["--headless=new", "--no-sandbox", "--enable-unsafe-webgpu", "--use-webgpu-adapter=swiftshader",
         "--enable-unsafe-swiftshader"]
APIS = {"webgpu": "chromium-webgpu", "webgl2": "chromium-webgl2"}
SETUP_HINT = "run `make setup` (scripts/setup.sh installs Debian's chromium and Playwright)"
STEP = "toonflect-step: "
# Console messages that say nothing about the script: the browser's notice about software
# WebGL, and ANGLE's performance notes (readPixels waits for the GPU: that is the readback).
_NOTICES = ("Automatic fallback to software WebGL has been deprecated", "GL Driver Message (OpenGL, Performance,")


def _browser() -> str | None:
    return os.environ.get("TOONFLECT_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")


def _needs() -> str | None:
    """Why nothing can start, or None."""
    if not _browser():
        return f"no chromium on PATH: {SETUP_HINT}"
    if not os.access(_browser(), os.X_OK):
        return f"TOONFLECT_CHROMIUM={_browser()} is not an executable file"
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError as e:
        return f"Playwright for Python is not importable ({e}): {SETUP_HINT}"
    return None


class _Session:
    """One browser, one page on ORIGIN whose requests are answered from disk."""

    def __init__(self, files: set[Path] = frozenset(), folders: tuple[Path, ...] = ()):
        from playwright.sync_api import sync_playwright
        self.files, self.folders = {p.resolve() for p in files}, tuple(f.resolve() for f in folders)
        self.console: list[tuple[str, str, str]] = []       # (type, text, the pass announced last)
        self.step = "loading the page"
        t = time.perf_counter()
        self._pw = sync_playwright().start()
        try:
            self.browser = self._pw.chromium.launch(executable_path=_browser(), args=FLAGS, headless=True)
        except Exception as e:
            self._pw.stop()
            raise ExecutorError(f"cannot start {_browser()}: {str(e).splitlines()[0]}") from None
        self.launch_ms = (time.perf_counter() - t) * 1000.0
        t = time.perf_counter()
        self.page = self.browser.new_page()
        self.page.on("console", self._on_console)
        self.page.on("pageerror", lambda exc: self.console.append(("pageerror", str(exc), self.step)))
        self.page.route(f"{ORIGIN}/**", self._serve)
        self.page.goto(f"{ORIGIN}/", wait_until="load")
        self.page.evaluate("async () => { window.toonflectPage = await import('/harness/web/page.mjs'); }")
        self.page_ms = (time.perf_counter() - t) * 1000.0

    def _on_console(self, msg):
        text = msg.text
        if text.startswith(STEP):
            self.step = text[len(STEP):]
        elif msg.type in ("error", "warning") and not any(n in text for n in _NOTICES):
            self.console.append((msg.type, text, self.step))

    def _allowed(self, p: Path) -> bool:
        return p in self.files or any(p.is_relative_to(f) for f in self.folders)

    def _serve(self, route):
        path = unquote(urlsplit(route.request.url).path)
        if path == "/":
            return route.fulfill(status=200, content_type="text/html",
                                 body="<!doctype html><meta charset=utf-8><title>toonflect</title>")
        if path.startswith("/harness/web/") and "/" not in path[len("/harness/web/"):]:
            f = WEB_DIR / path[len("/harness/web/"):]
            if f.suffix == ".mjs" and f.is_file():
                return route.fulfill(status=200, content_type="text/javascript", path=str(f))
            return route.fulfill(status=404, body="not found")
        if path.startswith("/fs/"):
            f = Path(path[3:]).resolve()
            if not self._allowed(f):
                return route.fulfill(status=403, body="not a file of the script")
            if not f.is_file():
                return route.fulfill(status=404, body="not found")
            return route.fulfill(status=200, content_type="application/octet-stream", path=str(f))
        return route.fulfill(status=404, body="not found")

    def close(self):
        try:
            self.browser.close()
        finally:
            self._pw.stop()


def _script_files(script_dir: Path, who: str) -> set[Path]:
    """Every file the FrameScript names (blobs, shader texts), resolved: all the page may read."""
    fs = framescript.load(script_dir, who)
    rels = [d.get("data") for sec in ("textures", "buffers") for d in fs.get(sec, {}).values()]
    for fr in fs.get("frames", []):
        rels += list((fr.get("buffers") or {}).values())
        rels += [d.get("push_constants") for p in fr.get("passes", []) for d in p.get("draws", []) + p.get("dispatches", [])]
    for m in fs.get("shader_modules", {}).values():
        rels += [e.get("path") for e in m.values() if isinstance(e, dict)]
    return {framescript.resolve(script_dir, r) for r in rels if isinstance(r, str) and r}


@functools.lru_cache(maxsize=None)
def _probe() -> dict:
    why = _needs()
    if why:
        return {"webgpu": {"ok": False, "why": why}, "webgl2": {"ok": False, "why": why}}
    try:
        s = _Session()
    except ExecutorError as e:
        return {k: {"ok": False, "why": str(e)} for k in APIS}
    except Exception as e:   # Playwright's driver failing to start, etc.
        why = f"cannot start Playwright / chromium: {str(e).splitlines()[0] if str(e) else type(e).__name__}"
        return {k: {"ok": False, "why": why} for k in APIS}
    try:
        return s.page.evaluate("() => window.toonflectPage.probe()")
    finally:
        s.close()


def _describe(api: str, d: dict) -> str:
    if api == "webgpu":
        return (f"Chromium WebGPU ({'core' if d.get('core', d.get('feature_level') == 'core') else 'compatibility'}): "
                + " ".join(x for x in (d.get("vendor"), d.get("architecture"), d.get("device"), d.get("description")) if x))
    return f"{d.get('renderer', '')} / {d.get('version', '')}"


def available(api: str = "webgpu") -> tuple[bool, str]:
    """(True, the adapter / renderer) when chromium, Playwright and that API are there."""
    if api not in APIS:
        return False, f"api must be one of {', '.join(APIS)}, not {api!r}"
    why = _needs()
    if why:
        return False, why
    r = _probe()[api]
    if not r.get("ok"):
        extra = (" (the browser runs with " + " ".join(FLAGS) + ")") if api == "webgpu" else ""
        return False, f"no {api} in chromium: {r.get('why')}{extra}"
    return True, _describe(api, r)


def execute(script_dir: Path, *, device: str | None = None, validation: bool = False, api: str = "webgpu",
            **kw) -> Result:
    if api not in APIS:
        raise ExecutorError(f"chromium: api must be one of {', '.join(APIS)}, not {api!r}")
    name = APIS[api]
    why = _needs()
    if why:
        raise ExecutorError(f"{name}: {why}")
    script_dir = Path(script_dir).resolve()
    files = _script_files(script_dir, name) | {script_dir / "frame.json"}
    timeout = float(os.environ.get("TOONFLECT_CHROMIUM_TIMEOUT", "300"))
    try:
        s = _Session(files, (script_dir,))
    except ExecutorError as e:
        raise ExecutorError(f"{name}: {e}") from None
    try:
        s.page.set_default_timeout(timeout * 1000.0)
        s.step = "loading the script"
        try:
            out = s.page.evaluate("(a) => window.toonflectPage.run(a)",
                                  {"api": api, "script": f"/fs{script_dir}", "validation": validation})
        except Exception as e:
            first = str(e).splitlines()[0] if str(e) else type(e).__name__
            raise ExecutorError(f"{name}: {s.step}: the page failed: {first}") from None
    finally:
        s.close()
    if not out.get("ok"):             # the page's own message: it says where (a failed fetch's
        raise ExecutorError(f"{name}: {out.get('error')}")     # console error is its echo)
    errors = [c for c in s.console if c[0] in ("error", "pageerror")]
    if errors:
        kind, text, where = errors[0]
        raise ExecutorError(f"{name}: {where}: browser {'page error' if kind == 'pageerror' else 'console error'}: "
                            f"{' '.join(text.split())}")
    d = out["device"]
    desc = _describe(api, d)
    if device and device.lower() not in desc.lower():
        raise ExecutorError(f"{name}: the browser's {'adapter' if api == 'webgpu' else 'renderer'} is {desc!r}, not {device!r}")
    fs = json.loads((script_dir / "frame.json").read_text())
    w, h = int(fs["width"]), int(fs["height"])
    images = []
    for i, b64 in enumerate(out["frames"]):
        raw = np.frombuffer(base64.b64decode(b64), np.uint8)
        if raw.size != w * h * 4:
            raise ExecutorError(f"{name}: frame {i} has {raw.size} bytes, expected {w * h * 4}")
        images.append(raw.reshape(h, w, 4))
    timings = dict(out["timings"])
    timings["startup"] = {"launch_ms": s.launch_ms, "page_ms": s.page_ms, **out.get("startup", {})}
    timings["adapter"] = d
    messages = list(out.get("validation_messages", []))
    if validation:
        messages += [f"chromium {kind} ({where}): {' '.join(text.split())}" for kind, text, where in s.console]
    return Result(images=images, timings=timings, device=desc, validation_messages=messages)
