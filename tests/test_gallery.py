"""The live gallery (`toonflect gallery`, harness/toonflect_harness/gallery.py, harness/gallery/)
built into a tmp folder, served on 127.0.0.1 and opened in headless Chromium (Debian's
`chromium` through Playwright, as the browser runtimes run it).

Checks:
- with default parameters every scene's live frames (WebGL 2, and WebGPU where the browser
  offers an adapter) are the reference runtime's golden frames within the chromium runtime's
  reference thresholds (tests/golden/thresholds.toml);
- moving a control changes the picture the way the technique's rule says: the water colour
  control repaints exactly the open-water pixels and nothing else; a ramp (a discrete control,
  a prepared FrameScript) and an outline width change the frame;
- a direct control's words, written with a value the build never tried, give exactly the
  planner's own FrameScript for that value (so the page can never show what the planner
  would not);
- there are no console errors or page errors, and every request succeeds.
Skipped, with the reason, only when no Chromium is installed."""
from __future__ import annotations

import base64
import json
import shutil
import sys
import threading

import numpy as np
import pytest

from conftest import ROOT

sys.path[:0] = [str(ROOT / "harness"), str(ROOT / "toolchain")]
from toonflect_harness import compare, gallery, planner  # noqa: E402
from toonflect_harness.scenes import canonical, resolve_scene  # noqa: E402

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = [pytest.mark.skipif(CHROMIUM is None, reason="no chromium on PATH (scripts/setup.sh installs Debian's chromium)"),
              pytest.mark.xdist_group("gallery")]      # one build and one browser (make test: --dist loadgroup)
FLAGS = ["--no-sandbox", "--enable-unsafe-webgpu", "--use-webgpu-adapter=swiftshader", "--enable-unsafe-swiftshader"]
RUNTIME = {"webgl2": "chromium-webgl2", "webgpu": "chromium-webgpu"}


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    out = tmp_path_factory.mktemp("gallery") / "gallery"
    gallery.build(out, log=lambda m: None)
    urls: list[str] = []
    t = threading.Thread(target=gallery.serve, args=(out, 0), kwargs={"log": lambda m: None, "ready": urls.append},
                         daemon=True)
    t.start()
    while not urls:
        t.join(0.05)
    return out, urls[0]


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield b
        b.close()


def _open(browser, url: str, api: str):
    page = browser.new_page(viewport={"width": 1400, "height": 1000})
    errors: list[str] = []
    page.on("console", lambda m: errors.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda exc: errors.append(f"page error: {exc}"))
    page.on("requestfailed", lambda r: errors.append(f"request failed: {r.url}"))
    page.on("response", lambda r: errors.append(f"HTTP {r.status}: {r.url}") if r.status >= 400 else None)
    page.goto(f"{url}?api={api}")
    page.evaluate("gallery.ready")
    return page, errors


def _frames(page, scene: str) -> list[np.ndarray]:
    sc = resolve_scene(scene)
    return [np.frombuffer(base64.b64decode(f), np.uint8).reshape(sc.height, sc.width, 4)
            for f in page.evaluate(f"gallery.frames({json.dumps(scene)})")]


@pytest.fixture(scope="module")
def pages(browser, site):
    """api -> (page, errors) for every API the browser offers (WebGL 2 always)."""
    _, url = site
    out = {"webgl2": _open(browser, url, "webgl2")}
    if out["webgl2"][0].evaluate("[...document.querySelectorAll('#api option')].some(o => o.value === 'webgpu')"):
        out["webgpu"] = _open(browser, url, "webgpu")
    yield out
    for page, errors in out.values():
        assert errors == []
        page.close()


@pytest.mark.parametrize("api", ["webgl2", "webgpu"])
@pytest.mark.parametrize("scene", canonical())
def test_default_frames_are_the_reference(pages, scene, api):
    if api not in pages:
        pytest.skip("the browser offers no WebGPU adapter here")
    page, errors = pages[api]
    assert page.evaluate("gallery.api") == api
    frames = _frames(page, scene)
    refs = sorted((ROOT / "tests" / "golden" / scene / "vulkan-spirv").glob("*.png"))
    assert len(frames) == len(refs) == resolve_scene(scene).frames
    lim = compare.limits_for(compare.load_thresholds(ROOT / "tests" / "golden" / "thresholds.toml"), scene,
                             RUNTIME[api], "reference")
    for i, (got, ref) in enumerate(zip(frames, refs)):
        c = compare.compare(compare.read_png(ref), got, lim["pixel_threshold"])
        assert not c.failures(lim), (scene, api, i, c.failures(lim), c.metrics())
    assert errors == []


def test_the_water_colour_control_repaints_open_water_only(pages):
    """Type III: the water shows `water_color` where the mirrored mask is empty. Set to pure red,
    exactly the pixels that showed the old colour turn red; every other pixel stays."""
    page, errors = pages["webgl2"]
    before = _frames(page, "water")
    ctl = next(c for c in json.loads(page.evaluate("JSON.stringify(gallery.views.water.doc.controls)"))
               if c["id"] == "water.water_color")
    old = np.round(np.array(ctl["default"]) * 255).astype(np.uint8)
    page.evaluate("gallery.set('water', 'water.water_color', [1, 0, 0])")
    after = _frames(page, "water")
    for b, a in zip(before, after):
        was_water = np.all(b[..., :3] == old, axis=-1)
        assert was_water.sum() > 1000
        assert np.all(a[was_water][:, :3] == [255, 0, 0])
        assert np.array_equal(a[~was_water], b[~was_water])
    page.evaluate(f"gallery.set('water', 'water.water_color', {json.dumps(ctl['default'])})")
    assert all(np.array_equal(x, y) for x, y in zip(_frames(page, "water"), before))
    assert errors == []


def test_the_outline_colour_control_repaints_the_outlines_only(pages):
    """The outline composite paints the scene's outline colour over every outline pixel: set to
    red, exactly the pixels that were the default black outline turn red."""
    page, errors = pages["webgl2"]
    before = _frames(page, "toon-basics")
    page.evaluate("gallery.set('toon-basics', 'scene.outline_color', [1, 0, 0])")
    after = _frames(page, "toon-basics")
    page.evaluate("gallery.set('toon-basics', 'scene.outline_color', [0, 0, 0])")
    for b, a in zip(before, after):
        outline = np.all(b[..., :3] == 0, axis=-1)
        assert outline.sum() > 500
        bad = ~np.all(a[outline][:, :3] == [255, 0, 0], axis=-1)
        assert not bad.any(), (bad.sum(), a[outline][bad][:5])
        assert np.array_equal(a[~outline], b[~outline])
    assert errors == []


def test_a_ramp_and_an_outline_width_change_the_frame(pages):
    page, errors = pages["webgl2"]
    before = _frames(page, "toon-basics")
    page.evaluate("gallery.set('toon-basics', 'toon.ramp', 'three_tone')")      # a prepared FrameScript
    ramp = _frames(page, "toon-basics")
    page.evaluate("gallery.set('toon-basics', 'toon.ramp', 'two_tone')")
    assert all(np.array_equal(x, y) for x, y in zip(_frames(page, "toon-basics"), before))
    page.evaluate("gallery.set('toon-basics', 'toon.outline_width', 0)")         # a direct control
    thin = _frames(page, "toon-basics")
    page.evaluate("gallery.set('toon-basics', 'toon.outline_width', 4)")
    for b, r, t in zip(before, ramp, thin):
        assert (r != b).any(axis=-1).sum() > 500
        black = lambda img: int(np.all(img[..., :3] == 0, axis=-1).sum())      # the outline colour
        assert black(t) < black(b)
    assert errors == []


def test_a_direct_control_written_anywhere_in_its_range_is_the_planners_frame(site):
    """The words gallery.py found, written with values it never sampled, equal the planner's
    FrameScript for those values byte for byte."""
    out, _ = site
    doc = json.loads((out / "gallery.json").read_text())
    water = next(s for s in doc["scenes"] if s["name"] == "water")
    scene = resolve_scene("water")
    pl = gallery._Planner(scene, planner.Manifest(ROOT / "targets"), {"radius": gallery.OUTLINE_RADIUS[0]})
    base = pl.emit({})
    checked = 0
    for c in water["controls"]:
        if c["mode"] != "direct":
            continue
        if c["kind"] == "rgb":
            v = [0.123, 0.456, 0.789]
        elif c["kind"] == "int":
            v = (c["min"] + c["max"]) // 2 + (1 if (c["min"] + c["max"]) // 2 != c["default"] else 0)
            v = min(v, c["max"])
        else:
            continue
        moved = (pl.emit({}, {c["param"]: tuple(v)}) if c["technique"] == "scene"
                 else pl.emit({o: {c["param"]: v} for o in c["objects"]}))
        assert gallery._apply(base, c["targets"], c["kind"], v) == moved.blobs, c["id"]
        checked += 1
    assert checked >= 4
