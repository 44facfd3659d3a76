"""Image sizes at the limits of the scene schema (issue 10, "the 16384-wide bug").

What the bug was: nothing in the renderer. A 16384 x 1 image at fov_y_deg = 45 sees 179.98
degrees across (tan(fov_x / 2) = aspect * tan(fov_y / 2)), so a unit sphere 5 units away is
0.49 pixels wide; at an even width it sits on the boundary between pixels 8191 and 8192 and
covers no pixel centre, so the frame is the background (black by default). 16383 x 1 puts a
pixel centre on it; 16384 x 2 halves the aspect. Every runtime agrees because each one
rasterises correctly (the coverage below equals ray-sphere coverage of each pixel centre).
The fix is a located error for a horizontal field of view of 179 degrees or more
(tests/test_bad_input.py); here the limits render with a field of view that fits them:

- 1 x 1, 16384 x 1 and 1 x 16384 on every runtime: bit-exact with the reference, the sphere's
  coverage of the reference equal to the analytic one, and its outline (width 2) present;
- 16384 x 16384, the largest size the schema allows: planned and emitted (a script with
  every frame-sized target at that size); not rendered in the suite (a 1 GiB colour target
  and 2 GiB of ids on a CPU rasteriser), see bench/bench_scale.py for the large renders;
- compare.compare, which streams FLIP strip by strip for bounded memory, gives the values of
  one whole-image FLIP call.
"""
from __future__ import annotations

import numpy as np
import pytest

from conftest import ROOT
from framecheck import pixel_rays

from toonflect_harness import planner, render, runtimes   # noqa: E402
from toonflect_harness.scene import load_scene, schema     # noqa: E402

ALL = runtimes.EXACT          # the bit-exact runtimes (the browser ones: tests/test_exec_chromium.py)
BALL = (0.3, 0.0, 0.0), 1.0          # centre, radius


def _scene(tmp_path, w: int, h: int, fov: float):
    p = tmp_path / f"limit-{w}x{h}.toml"
    (cx, cy, cz), r = BALL
    p.write_text(f'''
name = "limit-{w}x{h}"
size = [{w}, {h}]
background = [0.2, 0.4, 0.6]
[camera]
fov_y_deg = {fov}
[[camera.keys]]
frame = 0
position = [0.0, 0.0, 5.0]
target = [0.0, 0.0, 0.0]
[[lights]]
kind = "directional"
direction = [0.0, 0.0, -1.0]
[ramps.r]
values = [0.5, 1.0]
[[objects]]
name = "ball"
mesh = {{kind = "sphere", radius = {r}, segments = 96, rings = 48}}
transform = {{translate = [{cx}, {cy}, {cz}]}}
technique = "toon"
params = {{color = [1.0, 0.5, 0.2], ramp = "r", outline_width = 2}}
''')
    return p


def _analytic(scene, size) -> np.ndarray:
    """Pixel centres whose ray meets the (ideal) sphere."""
    o, d = pixel_rays(scene.projection() @ scene.view(0), size)
    c, r = np.array(BALL[0]), BALL[1]
    oc = o - c
    b = (oc * d).sum(-1)
    return b * b - ((oc * oc).sum(-1) - r * r) > 0


@pytest.mark.parametrize("w,h,fov", [(1, 1, 45.0), (16384, 1, 0.5), (1, 16384, 45.0)])
def test_limit_sizes_render_the_same_everywhere(tmp_path, w, h, fov):
    path = _scene(tmp_path, w, h, fov)
    run = render.render_scene(str(path), ALL, tmp_path / "out", readback=["ids", "mask"], log=lambda m: None)
    assert not run.errors, run.errors
    ref = run.images[runtimes.REFERENCE][0]
    assert ref.shape == (h, w, 4)
    for rt in ALL:
        assert len(run.images[rt]) == 1, rt
        assert np.array_equal(run.images[rt][0], ref), rt
    ids = run.readbacks[runtimes.REFERENCE][0]["ids"][..., 0]
    want = _analytic(load_scene(path), (w, h))
    # the mesh is a tessellated sphere: its silhouette lies inside the ideal one, within a
    # fraction of a pixel of it; pixel centres that close to the edge may go either way
    diff = np.argwhere((ids > 0) != want)
    assert len(diff) <= max(2, 0.01 * want.sum()), (len(diff), int(want.sum()))
    if w * h > 1:
        assert want.sum() >= 20
        mask = run.readbacks[runtimes.REFERENCE][0]["mask"][..., 3] > 0
        assert mask.any() and not mask[ids > 0].any()           # around the ball, not on it
        colours = {tuple(c) for c in ref.reshape(-1, 4)[:, :3]}
        assert (0, 0, 0) in colours and (51, 102, 153) in colours          # outline and background


def test_largest_size_plans(tmp_path):
    w, h = (schema()["properties"]["size"]["items"][k] for k in ("maximum", "maximum"))
    assert (w, h) == (16384, 16384)
    em = planner.emit(planner.decide(load_scene(_scene(tmp_path, w, h, 45.0))), planner.Manifest(ROOT / "targets"))
    assert (em.script["width"], em.script["height"]) == (w, h)
    sized = [n for n, t in em.script["textures"].items() if t["render_target"]]
    assert sized and all((em.script["textures"][n]["width"], em.script["textures"][n]["height"]) == (w, h)
                         for n in sized)


def test_strip_comparison_equals_the_whole_image():
    """compare.compare streams FLIP in strips with a halo: the same per-pixel values as one
    call on the whole image (so the same 99th percentile), on an image taller than a few
    strips; the mean differs from FLIP's own only by its float32 summation."""
    import flip_evaluator as flip
    from toonflect_harness import compare
    rng = np.random.default_rng(5)
    h, w = 2 * compare.STRIP + 77, 96
    a = rng.integers(0, 256, (h, w, 4), dtype=np.uint8)
    b = np.clip(a.astype(int) + rng.integers(-9, 10, a.shape), 0, 255).astype(np.uint8)
    c = compare.compare(a, b, 2, want_map=True)
    e, mean, _ = flip.evaluate(a[..., :3].astype(np.float32) / 255, b[..., :3].astype(np.float32) / 255, "LDR",
                               applyMagma=False)
    e = np.asarray(e).reshape(h, w)
    assert c.flip_p99 == float(np.percentile(e, 99))
    assert c.flip_mean == pytest.approx(float(e.mean(dtype=np.float64)), rel=1e-12)
    assert c.flip_mean == pytest.approx(mean, rel=1e-4)
    cmap, _, _ = flip.evaluate(a[..., :3].astype(np.float32) / 255, b[..., :3].astype(np.float32) / 255, "LDR",
                               applyMagma=True, computeMeanError=False)
    assert np.array_equal(c.error_map, np.clip(np.asarray(cmap) * 255 + 0.5, 0, 255).astype(np.uint8))
    d = np.abs(a[..., :3].astype(int) - b[..., :3].astype(int)).max(-1)
    assert (c.max_abs, c.frac_over) == (int(d.max()), float((d > 2).mean()))
