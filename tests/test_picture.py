"""Independent picture checks: each technique's rule from the paper, evaluated with NumPy
over buffers read back from the same frame on the reference runtime (vulkan-spirv).

Goldens are blessed from the code they check, so they catch change, not error. Here the
expected values come from the scene file and the paper alone (Lake et al. hard shading;
Diepstraten & Ertl's outline dilation and type I streak highlight), never from the shaders
or the planner's numbers; the intermediate buffers come from the FrameScript's "readback"
(docs/framescript.md). Each check also shows that it can fail: a plausible wrong rule (a
square neighbourhood, a zero or negated streak offset, another object's colour) must
disagree with the picture.
"""
from __future__ import annotations

import sys

import numpy as np
import pytest

from conftest import ROOT
from framecheck import EDGE_TOLERANCE, Streaks, mirror_uv, render_reference, streak_offset

sys.path[:0] = [str(ROOT / "harness"), str(ROOT / "toolchain")]
from toonflect_harness import textures                      # noqa: E402

OUTLINE_RGB = (0, 0, 0)            # the pack's outline colour: black, as in the paper's figures


@pytest.fixture(scope="module")
def frames(tmp_path_factory):
    cache = {}

    def get(spec: str):
        if spec not in cache:
            cache[spec] = render_reference(spec, tmp_path_factory.mktemp(spec), ["ids", "mask"])
        return cache[spec]
    return get


# --------------------------------------------------------------------------------- toon
def unorm8(x) -> np.ndarray:
    return np.floor(np.asarray(x, np.float64) * 255.0 + 0.5).astype(int)


@pytest.mark.parametrize("spec", ["toon-basics", "planar-mirror"])
def test_toon_pixels_are_colour_times_light_times_a_ramp_value(frames, spec):
    """Lake et al.: a toon surface's colour is material colour x light colour x ramp(N.L),
    so every pixel of a toon object (the "ids" G-buffer says which, outline pixels left
    out) is colour x light x one of its ramp's 8-bit texels, to +-1 level of rounding. The
    background is the scene's background colour."""
    fr = frames(spec)
    sc = fr.scene
    light = np.array(sc.lights[0].color)
    for f in range(sc.frames):
        img = fr.images[f][..., :3].astype(int)
        ids, outline = fr.ids(f), fr.outline(f)
        for k, o in enumerate(sc.objects):
            if o.technique != "toon":
                continue
            ramp = sc.ramps[o.params["ramp"]].rgba8()[0, :, :3] / 255.0          # as uploaded
            bands = np.unique(unorm8(np.array(o.params["color"]) * light * ramp), axis=0)
            px = img[(ids == k + 1) & ~outline]
            assert len(px) > 500, (f, o.name, len(px))
            off = np.abs(px[:, None, :] - bands[None]).max(axis=-1)              # pixels x bands
            worst = off.min(axis=1)
            bad = np.flatnonzero(worst > 1)
            assert not len(bad), (f"{spec} frame {f} {o.name}: {len(bad)} of {len(px)} pixels are no band of "
                                  f"its ramp, e.g. {px[bad[0]]} (bands {bands.tolist()})")
            used = set(off.argmin(axis=1).tolist())
            if o.mesh.kind in ("sphere", "torus", "cylinder"):                     # curved: N.L crosses a band edge
                assert len(used) >= 2, (f, o.name, used)
            # the check can fail: another object's colour is not this object's bands
            other = next(p for p in sc.objects if p.technique == "toon" and p.params["color"] != o.params["color"])
            wrong = np.unique(unorm8(np.array(other.params["color"]) * light * ramp), axis=0)
            assert (np.abs(px[:, None, :] - wrong[None]).max(axis=-1).min(axis=1) > 1).mean() > 0.5
        bg = (ids == 0) & ~outline
        assert bg.sum() > 1000 and np.array_equal(np.unique(img[bg], axis=0), unorm8(sc.background)[None])


# ------------------------------------------------------------------------------ outline
def dilate(ids: np.ndarray, widths: np.ndarray, shape: str = "disc") -> np.ndarray:
    """Diepstraten & Ertl's outline rule in NumPy: pixel p is an outline pixel when some
    pixel q with id(q) != id(p) and id(q) != 0 lies within width(q) of p: Euclidean
    (dx^2 + dy^2 <= width^2, a disc) or, for comparison, Chebyshev (a square). Outside the
    image there is no object."""
    h, w = ids.shape
    r = int(widths.max())
    pid = np.pad(ids, r)
    pw = np.pad(widths.astype(np.int64), r)
    cover = np.zeros((h, w), bool)
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            qid = pid[r + dy:r + dy + h, r + dx:r + dx + w]
            qw = pw[r + dy:r + dy + h, r + dx:r + dx + w]
            reach = dx * dx + dy * dy <= qw * qw if shape == "disc" else max(abs(dx), abs(dy)) <= qw
            cover |= (qid != ids) & (qid != 0) & reach
    return cover


@pytest.mark.parametrize("spec", ["toon-basics", "planar-mirror"])
def test_outline_mask_is_the_dilation_of_the_id_buffer(frames, spec):
    """The read-back "mask" is exactly the dilation of the read-back "ids" G-buffer by each
    object's width, over a disc: include/outline_dilate.glsl tests dx*dx + dy*dy <=
    width*width (its search is a square of OUTLINE_RADIUS, the test inside it a disc), so
    the expected mask here uses the disc, and a square neighbourhood must give another
    mask. The G-buffer's widths are the scene's outline_width of each object, and the final
    colour on every outline pixel is the outline colour."""
    fr = frames(spec)
    sc = fr.scene
    for f in range(sc.frames):
        gbuf, mask, img = fr.readbacks[f]["ids"], fr.readbacks[f]["mask"], fr.images[f]
        ids, widths = gbuf[..., 0], gbuf[..., 1]
        assert set(np.unique(ids).tolist()) <= set(range(len(sc.objects) + 1))
        assert np.all(widths[ids == 0] == 0)
        for k, o in enumerate(sc.objects):
            assert np.all(widths[ids == k + 1] == o.params.get("outline_width", 0)), (f, o.name)
        want = dilate(ids, widths)
        assert 0.005 < want.mean() < 0.2, want.mean()
        assert set(np.unique(mask[..., 3]).tolist()) <= {0, 255}            # binary coverage
        got = mask[..., 3] == 255
        if not np.array_equal(got, want):
            ys, xs = np.nonzero(got != want)
            pytest.fail(f"{spec} frame {f}: {len(ys)} mask pixels differ from the dilation, first at row {ys[0]} "
                        f"col {xs[0]} (mask {got[ys[0], xs[0]]}, rule {want[ys[0], xs[0]]})")
        assert np.all(mask[..., :3] == OUTLINE_RGB)
        assert np.all(img[want][:, :3] == OUTLINE_RGB), "an outline pixel is not the outline colour"
        square = dilate(ids, widths, "square")
        assert (square & ~want).sum() > 20, "the picture cannot tell a disc from a square"


# ------------------------------------------------------------------------ mirror streaks
EDGE_TOLERANCE = 0.01      # texels: a mismatch is allowed only this close to a streak edge


def test_planar_mirror_streaks_follow_the_view_dependent_offset(frames):
    """Type I planar mirror: the streak texture, offset per frame by the paper's formula
    (evaluated here from the camera and the mirror's transform), sampled nearest with repeat
    at each mirror pixel's surface coordinates (its view ray intersected with the mirror
    plane), predicts exactly which mirror pixels are the white streak colour. A mismatch is
    allowed only where the sample point lies within EDGE_TOLERANCE (1/100) of a texel of a
    streak edge (float rounding). With the offset zero or negated, thousands of pixels
    disagree: the check depends on the offset, which moves with the camera."""
    fr = frames("planar-mirror")
    sc = fr.scene
    mi = fr.object_index("mirror")
    mirror = sc.objects[mi]
    assert mirror.params["highlight"] and mirror.params.get("reflectivity", 1.0) == 1.0
    white = np.array(mirror.params.get("highlight_color", [1.0, 1.0, 1.0]))
    assert np.all(white == 1.0)         # the streak colour is pure white
    tex = Streaks(textures.streaks(**sc.textures[mirror.params["streaks"]].params))
    streak, far_from_edge = tex.at, tex.far_from_edge

    offsets = [streak_offset(sc, mirror, f) for f in range(sc.frames)]
    assert len({tuple(o) for o in offsets}) == sc.frames            # the camera moves: so does the offset
    for f in range(sc.frames):
        on_mirror = (fr.ids(f) == mi + 1) & ~fr.outline(f)
        assert on_mirror.sum() > 5000
        shown = np.all(fr.images[f][..., :3] == 255, axis=-1)
        assert not (shown & ~on_mirror).any(), "pure white outside the mirror"
        uv = mirror_uv(sc, mirror, f)
        errors = {}
        for name, off in (("paper", offsets[f]), ("zero", 0 * offsets[f]), ("negated", -offsets[f])):
            st = uv + off
            predicted = streak(st)
            wrong = on_mirror & (predicted != shown) & far_from_edge(st, predicted)
            errors[name] = int(wrong.sum())
            if name == "paper" and errors[name]:
                ys, xs = np.nonzero(wrong)
                pytest.fail(f"frame {f}: {errors[name]} of {on_mirror.sum()} mirror pixels disagree with the "
                            f"streaks at offset {off}, first at row {ys[0]} col {xs[0]}")
        assert 200 < (shown & on_mirror).sum() < 0.6 * on_mirror.sum()
        assert errors["zero"] > 1000 and errors["negated"] > 1000, errors
