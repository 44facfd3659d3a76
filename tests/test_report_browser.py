"""The verify report as a reader sees it: build/report/index.html (render.write_report), made by a
real `toonflect verify` into a tmp folder and opened in headless Chromium (Debian's `chromium`,
driven by Playwright with the system browser as its executable; scripts/setup.sh installs both).

For a passing report and for one with a deliberately failing frame (a tampered golden in a copied
golden folder), it checks: every image loads (naturalWidth > 0); the thumbnail grid comes first,
scene x runtime with every frame; failures come first (the "Over threshold" cards with their
images, then the failing scene's grid row), outlined; every thumbnail links to a row that exists,
and following a link unfolds that row; there are no console errors. Skipped, with the reason, only
when no Chromium is installed."""
from __future__ import annotations

import shutil
import sys
from pathlib import Path

import pytest

from conftest import ROOT, toonflect

sys.path[:0] = [str(ROOT / "harness"), str(ROOT / "toolchain")]
from toonflect_harness import compare  # noqa: E402

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = pytest.mark.skipif(CHROMIUM is None, reason="no chromium on PATH (scripts/setup.sh installs Debian's chromium)")

SCENES = ["toon-basics", "planar-mirror"]          # toon-basics comes first in the scene order
RUNTIMES = ["vulkan-wgsl", "gles-glsl300es"]
VICTIM = ("planar-mirror", "gles-glsl300es", 1)


def _verify(tmp: Path, golden: Path, rc: int) -> Path:
    args = [a for s in SCENES for a in ("--scene", s)] + [a for r in RUNTIMES for a in ("--runtime", r)]
    toonflect("verify", *args, "--golden-dir", golden, "--report", tmp / "report", check=rc)
    return tmp / "report" / "index.html"


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=["--no-sandbox"])
        yield b
        b.close()


def _open(browser, index: Path):
    """The page, loaded (every image settled), and the console errors and page errors it had."""
    page = browser.new_page(viewport={"width": 1200, "height": 900})
    errors: list[str] = []
    page.on("console", lambda m: errors.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda exc: errors.append(f"page error: {exc}"))
    page.on("requestfailed", lambda r: errors.append(f"request failed: {r.url}"))
    page.goto(index.as_uri(), wait_until="load")
    return page, errors


# document order of every thumbnail: (is it in a failure card, is it outlined as failing, its link)
THUMBS = """() => [...document.querySelectorAll('a.thumb')].map(a => ({
  card: !!a.closest('.card'), fail: a.classList.contains('fail'), href: a.getAttribute('href'),
  src: a.querySelector('img').getAttribute('src'),
  outline: getComputedStyle(a.querySelector('img')).outlineStyle}))"""
IMAGES = "() => [...document.images].map(i => ({src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0}))"


def _check_common(page, errors, index: Path):
    imgs = page.evaluate(IMAGES)
    assert imgs, "the report has no images"
    broken = [i["src"] for i in imgs if not i["ok"]]
    assert not broken, f"images that did not load: {broken}"
    thumbs = page.evaluate(THUMBS)
    # the grid: one cell per scene x runtime, every frame of it a thumbnail of that runtime's image
    grid = [t for t in thumbs if not t["card"]]
    for s in SCENES:
        frames = len(list((index.parent / "img" / s / "vulkan-spirv").glob("*.actual.png")))
        for rt in RUNTIMES:
            got = sorted(t["src"] for t in grid if t["src"].startswith(f"img/{s}/{rt}/"))
            assert got == [f"img/{s}/{rt}/{i:03d}.actual.png" for i in range(frames)], (s, rt, got)
    # the grid is above the full rows: the first thumbnail comes before the first row
    assert page.evaluate("() => !!(document.querySelector('a.thumb').compareDocumentPosition("
                         "document.querySelector('details.check')) & Node.DOCUMENT_POSITION_FOLLOWING)")
    # every link leads to a row that exists
    for href in {t["href"] for t in thumbs}:
        assert page.evaluate("h => document.getElementById(h) !== null", href[1:]), f"link to nothing: {href}"
    return thumbs


def test_passing_report_in_the_browser(browser, tmp_path):
    index = _verify(tmp_path, ROOT / "tests" / "golden", 0)
    page, errors = _open(browser, index)
    thumbs = _check_common(page, errors, index)
    assert not any(t["fail"] or t["card"] for t in thumbs), "a passing report shows a failure"
    assert page.locator("#over-threshold").count() == 0
    rows = page.evaluate("() => [...document.querySelectorAll('table.grid tr th a')].map(a => a.textContent)")
    assert rows == SCENES                                   # no failures: the scenes in their order
    # following a thumbnail's link unfolds its (folded) row
    href = thumbs[0]["href"]
    assert page.evaluate("h => document.getElementById(h).open", href[1:]) is False
    page.click(f"a.thumb[href='{href}']")
    page.wait_for_function("h => document.getElementById(h).open", arg=href[1:])
    assert not errors, errors


def test_failing_frame_comes_first_with_its_images(browser, tmp_path):
    gold = tmp_path / "golden"
    shutil.copytree(ROOT / "tests" / "golden", gold)
    scene, rt, frame = VICTIM
    victim = gold / scene / rt / f"{frame:03d}.png"
    img = compare.read_png(victim)
    img[100:112, 150:162, :3] = 255 - img[100:112, 150:162, :3]       # a 12 x 12 region
    compare.write_png(victim, img)
    index = _verify(tmp_path, gold, 1)
    page, errors = _open(browser, index)
    thumbs = _check_common(page, errors, index)
    tag = f"{scene}/{rt}/{frame:03d}"
    row = f"#c-{scene}-{rt}-{frame:03d}-golden"
    # first in the page: the failure card, with expected (the tampered golden), actual and difference
    n_card = sum(t["card"] for t in thumbs)
    assert n_card == 3 and all(t["card"] for t in thumbs[:3])
    assert [t["src"] for t in thumbs[:3]] == [f"img/{tag}.golden.png", f"img/{tag}.actual.png", f"img/{tag}.vs-golden.png"]
    assert all(t["fail"] and t["outline"] == "solid" and t["href"] == row for t in thumbs[:3])
    # in the grid the failing scene's row comes first, and exactly the failing frame is outlined
    rows = page.evaluate("() => [...document.querySelectorAll('table.grid tr th a')].map(a => a.textContent)")
    assert rows == [scene] + [s for s in SCENES if s != scene]
    outlined = [(t["src"], t["href"]) for t in thumbs[n_card:] if t["fail"]]
    assert outlined == [(f"img/{tag}.actual.png", row)]
    assert all(t["outline"] == "none" for t in thumbs[n_card:] if not t["fail"])
    assert page.evaluate("() => document.querySelector('table.grid td.fail') !== null")
    # the card's link and the failing row: unfolded already, with its three images loaded
    assert page.evaluate("h => document.getElementById(h).open", row[1:]) is True
    loaded = page.evaluate("h => [...document.getElementById(h).querySelectorAll('img')].map(i => i.naturalWidth)", row[1:])
    assert len(loaded) == 3 and min(loaded) > 0
    assert not errors, errors
