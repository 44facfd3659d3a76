"""examples/threejs: the three.js page renders planar-mirror like the reference runtime.

One headless Chromium (Debian's `chromium`, driven by Playwright with the system browser as its
executable; WebGL 2 is ANGLE on SwiftShader there) opens examples/threejs/index.html from a fake
http origin whose requests are answered from the repository (ES modules need an http origin).
The page draws each frame with three.js (its own PerspectiveCamera, Object3D and Matrix4 maths)
and the shipped GLSL ES 3.00 text bound from targets/manifest.json; each frame's picture is
compared with a fresh `toonflect render --runtime vulkan-spirv` of the same scene.

Threshold: not bit-exact (SwiftShader is another rasteriser than lavapipe); THRESHOLD below says
what was measured and why. Also checked: the committed export (planar-mirror.json) is what
export_scene.py writes from the canonical scene now; the picture is not blank and changes when a
param does (so the comparison can fail); a surface just beyond the near plane is drawn (the depth
range bridge, which the scene itself never tests); there are no console errors or warnings, page
errors or failed requests.

Skipped, with the reason, only when chromium or examples/threejs/node_modules is missing
(scripts/setup.sh installs both)."""
from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import ROOT, toonflect

sys.path[:0] = [str(ROOT / "harness"), str(ROOT / "examples" / "threejs")]
from toonflect_harness import compare  # noqa: E402
from measure import Page  # noqa: E402

EXAMPLE = ROOT / "examples" / "threejs"
CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
pytestmark = [
    pytest.mark.skipif(CHROMIUM is None, reason="no chromium on PATH (scripts/setup.sh installs Debian's chromium)"),
    pytest.mark.skipif(not (EXAMPLE / "node_modules" / "three").is_dir(),
                       reason="examples/threejs/node_modules is not installed (scripts/setup.sh runs npm ci there)"),
]

# SwiftShader (Chromium's WebGL 2 here) against lavapipe (the reference): measured by
# bench/bench_threejs.py (docs/figures/threejs.md): a few dozen pixels a frame, all on silhouettes,
# outline borders and streak edges. The uniform bytes equal the planner's (three.js's matrices, up to the y sign and 1e-16 for
# the cosine of 90 degrees), and flipping three's y to the pack's convention changes no pixel: the
# difference is SwiftShader's rasteriser and interpolation at edges, not the example. So the bound
# is about twice the measured one, and every differing pixel must take a colour the other image has
# within one pixel of it (an edge moved by at most a pixel; see examples/threejs/README.md).
THRESHOLD = {"pixel_threshold": 2, "max_abs": 255, "frac_over": 0.001, "flip_mean": 0.003, "flip_p99": 0.06}
EDGE_RADIUS = 1


def test_export_is_current():
    p = subprocess.run([sys.executable, str(EXAMPLE / "export_scene.py"), "--check"], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr


def _unexplained(a: np.ndarray, b: np.ndarray, r: int = EDGE_RADIUS) -> list[tuple[int, int]]:
    """Pixels where a and b differ and b's colour is nowhere within r pixels of that place in a."""
    h, w = a.shape[:2]
    ys, xs = np.nonzero((a[..., :3] != b[..., :3]).any(-1))
    return [(int(y), int(x)) for y, x in zip(ys, xs)
            if not (a[max(0, y - r):y + r + 1, max(0, x - r):x + r + 1, :3] == b[y, x, :3]).all(-1).any()]


def test_threejs_matches_reference(tmp_path):
    toonflect("render", "--scene", "planar-mirror", "--runtime", "vulkan-spirv", "--out", tmp_path, check=0)
    refs = [compare.read_png(f) for f in sorted((tmp_path / "planar-mirror" / "vulkan-spirv").glob("*.png"))]
    assert len(refs) == 3
    with Page(CHROMIUM) as page:
        gpu, shot = page.gpu, page.frame
        got = [shot(i) for i in range(len(refs))]
        for i, (ref, img) in enumerate(zip(refs, got)):
            c = compare.compare(ref, img)
            print(f"frame {i} on {gpu}: {c.metrics()}")
            assert not c.failures(THRESHOLD), (i, gpu, c.failures(THRESHOLD))
            assert not _unexplained(ref, img) and not _unexplained(img, ref), (i, _unexplained(ref, img)[:10])
        # the comparison can fail: the picture is not blank, the streaks move between frames,
        # and one param (the ball's outline width) changes it beyond the threshold
        assert len(np.unique(got[0].reshape(-1, 4), axis=0)) >= 6, "frame 0 is nearly blank (toon: few colours, but not one)"
        assert compare.compare(got[0], got[2]).frac_over > 0.01, "frames 0 and 2 are nearly the same picture"
        page.evaluate("() => { toonflect.scene.objects.find(o => o.name === 'ball').params.outline_width = 0; }")
        assert compare.compare(refs[0], shot(0)).failures(THRESHOLD), "the ball's outline width changes nothing"
        # depth: the ball's nearest point at 1.5 x near, straight ahead (N.L 0.54: the lit band). Had
        # three's -1..1 projection gone into the blocks unchanged (no DEPTH_0_1), naga's z * 2 - w
        # would clip everything nearer than about 2 x near, and the ball would not be there.
        page.evaluate("""() => { toonflect.scene.camera.poses[0] =
          { position: [-0.9, 0.6, 0.6 + 0.6 + 0.45], target: [-0.9, 0.6, 0.6], up: [0, 1, 0] }; }""")
        near = shot(0)[120, 160, :3]
        assert near.tolist() == [242, 89, 64], f"a surface at 1.5 x near is not drawn: the centre is {near.tolist()}"
        assert not page.messages, page.messages
