"""Independent picture checks of the transmissive surfaces (Diepstraten & Ertl, section 2,
types IV and V), their culling and their outline policy.

The expected pixels come from the paper's rules evaluated with NumPy over buffers read back
from the same frame (the depth buffer, the type V surface's two offscreen images, the
G-buffer), the scene file and the plane geometry, never from the shaders or the planner's
uniform blocks. Each check also shows that it can fail: a plausible wrong rule must disagree
with the picture.

- Type IV (technique `transparent`): under MAX blending every pixel outside the predicted
  streaks equals the image without the glass, every streak pixel is max(that image, the
  highlight colour) channel by channel; `flatten` paints exactly the pixels behind the
  visible glass whose distance weight beats their screen tone.
- Type V (technique `reflect_transmit`): the blend equation, pixel for pixel on every
  runtime, from the reflection and transmission images the frame used.
"""
from __future__ import annotations

import numpy as np
import pytest

from framecheck import (Streaks, obj, plane_hit, render_reference, scene_variant, streak_offset,
                        uniform_floats_finite)
from toonflect_harness import planner, render, runtimes, textures     # noqa: E402
from toonflect_harness.scenes import resolve_scene                      # noqa: E402

ALL = runtimes.EXACT          # the bit-exact runtimes (the browser ones: tests/test_exec_chromium.py)
PLANE_MARGIN = 2e-3        # surface coordinates this close to the glass's edge are left out
DEPTH_MARGIN = 1e-5        # depth-buffer values this close to the glass's are left out


def unorm8(x) -> np.ndarray:
    return np.floor(np.asarray(x, np.float64) * 255.0 + 0.5).astype(int)


def _edit_glass(**params):
    def edit(d):
        obj(d, "windshield")["params"].update(params)
    return edit


def _no_glass(d):
    d["objects"] = [o for o in d["objects"] if o["technique"] != "transparent"]


@pytest.fixture(scope="module")
def car(tmp_path_factory):
    """car-windshield variants rendered on the reference runtime with the depth read back."""
    cache = {}

    def get(key: str, edit=None):
        if key not in cache:
            t = tmp_path_factory.mktemp(key)
            cache[key] = render_reference(scene_variant("car-windshield", t, edit), t / "r", readback=["depth"])
        return cache[key]
    return get


def glass_pixels(sc, glass, f, depth):
    """(surely visible, surely not visible) glass pixels: the view ray meets the pane inside
    its rectangle, nearer than what the depth buffer holds; margins left out of both."""
    uv, z = plane_hit(sc, glass, f)
    inside = np.all((uv > PLANE_MARGIN) & (uv < 1 - PLANE_MARGIN), axis=-1)
    outside = np.any((uv < -PLANE_MARGIN) | (uv > 1 + PLANE_MARGIN), axis=-1)
    front = (z > 0) & (z < depth - DEPTH_MARGIN)
    hidden = (z <= 0) | (z > depth + DEPTH_MARGIN)
    return inside & front, outside | hidden, uv


# -------------------------------------------------------------------------------- type IV
def test_glass_highlight_is_max_blended_over_the_frame_without_it(car):
    """The binary streak texture is drawn with blend MAX after the opaque scene: a pixel the
    streaks (the mirror's moving offset, sampled at the pane's surface coordinates) cover on
    the visible glass is max(image without the glass, highlight colour) per channel, every
    other pixel is exactly the image without the glass. A non-grey highlight colour shows
    the MAX per channel; a negated offset must disagree."""
    hc = [1.0, 0.6, 0.0]
    a = car("highlight", _edit_glass(flatten=False, highlight_color=hc))
    b = car("no-glass", _no_glass)
    sc = a.scene
    glass = sc.object("windshield")
    tex = Streaks(textures.streaks(**sc.textures[glass.params["streaks"]].params))
    offsets = [streak_offset(sc, glass, f) for f in range(sc.frames)]
    assert len({tuple(o) for o in offsets}) == sc.frames            # the highlight moves
    assert len(a.images) == len(b.images) == sc.frames
    for f in range(sc.frames):
        A, B = a.images[f][..., :3].astype(int), b.images[f][..., :3].astype(int)
        assert np.array_equal(a.readbacks[f]["depth"], b.readbacks[f]["depth"])   # glass writes no depth
        visible, invisible, uv = glass_pixels(sc, glass, f, b.readbacks[f]["depth"])
        lit = np.maximum(B, unorm8(hc))
        changed = np.any(A != B, axis=-1)
        assert changed.sum() > 100, f"frame {f}: no highlight"
        assert np.all(A[changed] == lit[changed]), "a changed pixel is not max(frame, highlight colour)"
        assert not (changed & invisible).any(), "the highlight shows where the glass is hidden or absent"
        wrong = {}
        for name, off in (("paper", offsets[f]), ("negated", -offsets[f])):
            st = uv + off
            on = tex.at(st)
            sure = visible & tex.far_from_edge(st, on)
            want = np.where(on[..., None], lit, B)
            wrong[name] = int((sure & np.any(A != want, axis=-1)).sum())
        assert wrong["paper"] == 0, f"frame {f}: {wrong['paper']} glass pixels disagree with the streaks"
        assert wrong["negated"] > 100, wrong


def bayer4(h: int, w: int) -> np.ndarray:
    """The 4 x 4 ordered-dither thresholds (b + 0.5) / 16 of each pixel (Bayer 1973)."""
    m = np.array([[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]])
    ys, xs = np.mgrid[0:h, 0:w]
    return (m[ys % 4, xs % 4] + 0.5) / 16.0


def flatten_expected(fr, base, f, near, far, color, tone=True):
    """(expected image, pixels the model is sure of, weights) of a flatten-only glass: behind
    the visible glass, where something is drawn (depth < 1), the flat colour when the distance
    weight clamp((d - near) / (far - near), 0, 1) beats the pixel's screen tone (`tone`
    False: beats 0.5); elsewhere the image without the glass."""
    sc = fr.scene
    glass = sc.object("windshield")
    depth = fr.readbacks[f]["depth"].astype(np.float64)
    visible, invisible, _ = glass_pixels(sc, glass, f, depth)
    h, w = depth.shape
    ys, xs = np.mgrid[0:h, 0:w]
    ndc = np.stack([(xs + 0.5) / w * 2 - 1, (ys + 0.5) / h * 2 - 1, depth, np.ones_like(depth)], -1)
    p = ndc @ np.linalg.inv(sc.projection(f) @ sc.view(f)).T
    dist = np.linalg.norm(p[..., :3] / p[..., 3:] - sc.camera_pose(f).position, axis=-1)
    weight = np.clip((dist - near) / (far - near), 0, 1) if far > near else (dist >= near).astype(float)
    thr = bayer4(h, w) if tone else np.full((h, w), 0.5)
    behind = visible & (depth < 1.0)
    flat = behind & (weight > thr)
    expected = np.where(flat[..., None], unorm8(color), base)
    sure = (visible | invisible) & (np.abs(weight - thr) > 1e-3)
    return expected, sure, weight, behind


def test_flatten_paints_what_lies_behind_the_glass_by_distance(car):
    """flatten: behind the visible glass, where the depth buffer holds an object, its weight
    clamp((d - near) / (far - near)) (d its distance from the eye, from the depth buffer)
    beats the 4 x 4 screen tone: the flat colour; everything else is the image without the
    glass. Near objects stay as drawn, far ones are flat, between the tone mixes them. A
    plain threshold (no tone) disagrees."""
    a = car("flatten", _edit_glass(highlight=False))
    b = car("no-glass", _no_glass)
    g = a.scene.object("windshield").params
    near, far, color = g["flatten_near"], g["flatten_far"], g["flatten_color"]
    assert 0 < near < far
    seen = {"near": 0, "far": 0, "between": 0}
    for f in range(a.scene.frames):
        img = a.images[f][..., :3].astype(int)
        base = b.images[f][..., :3].astype(int)
        want, sure, weight, behind = flatten_expected(a, base, f, near, far, color)
        bad = sure & np.any(img != want, axis=-1)
        assert not bad.any(), f"frame {f}: {bad.sum()} pixels disagree with the flatten model"
        seen["near"] += int((behind & (weight == 0)).sum())
        seen["far"] += int((behind & (weight == 1)).sum())
        seen["between"] += int((behind & (weight > 0.2) & (weight < 0.8)).sum())
        plain, sure2, _, _ = flatten_expected(a, base, f, near, far, color, tone=False)
        if f == a.scene.frames - 1:
            assert (sure2 & np.any(img != plain, axis=-1)).sum() > 20, "cannot tell the tone from a threshold"
    assert all(v > 50 for v in seen.values()), seen


def test_flatten_without_distances_leaves_only_the_flat_colour_or_an_outline(car):
    """near = far = 0: every pixel behind the visible glass where an object is drawn is the
    flat colour; the rest of the frame, outlines over the sky included, is the image
    without the glass."""
    a = car("flat-all", _edit_glass(highlight=False, flatten_near=0.0, flatten_far=0.0))
    b = car("no-glass", _no_glass)
    color = unorm8(a.scene.object("windshield").params["flatten_color"])
    for f in range(a.scene.frames):
        img, base = a.images[f][..., :3].astype(int), b.images[f][..., :3].astype(int)
        depth = a.readbacks[f]["depth"]
        visible, invisible, _ = glass_pixels(a.scene, a.scene.object("windshield"), f, depth)
        behind = visible & (depth < 1.0)
        assert behind.sum() > 500
        assert np.all(img[behind] == color)
        assert np.array_equal(img[invisible], base[invisible])
        assert np.array_equal(img[visible & (depth == 1.0)], base[visible & (depth == 1.0)])


def _lossless(path, tmp_path):
    a = render.render_scene(str(path), ["vulkan-spirv"], tmp_path / "a", validation=True, log=lambda m: None)
    b = render.render_scene(str(path), ["vulkan-spirv"], tmp_path / "b", skip=False, validation=True,
                            log=lambda m: None)
    assert not a.errors and not b.errors
    assert a.validation["vulkan-spirv"] == [] and b.validation["vulkan-spirv"] == []
    ia, ib = a.images["vulkan-spirv"], b.images["vulkan-spirv"]
    assert len(ia) == len(ib) == resolve_scene(str(path)).frames
    for i, (x, y) in enumerate(zip(ia, ib)):
        assert np.array_equal(x, y), f"frame {i} differs with --no-skip"
    assert all(not f["skipped"] for f in b.plan_summary["frames"])
    return a.plan_summary


def test_no_flatten_pass_when_nothing_lies_behind_the_glass(tmp_path):
    """The car lifted into the sky: no object's screen rectangle meets the shield's, so the
    flatten pass is culled (lossless); the highlight pass still runs."""
    def edit(d):
        d["objects"] = [o for o in d["objects"] if o["name"] == "windshield"]
        d["frames"] = 2
    s = _lossless(scene_variant("car-windshield", tmp_path, edit), tmp_path)
    for f in s["frames"]:
        assert "transparent" in f["passes"] and "transparent_flatten" not in f["passes"], f["passes"]
        assert any("draw windshield: nothing drawn lies behind the glass" in x for x in f["skipped"])


def test_a_glass_without_highlight_or_flatten_draws_nothing(tmp_path):
    def edit(d):
        obj(d, "windshield")["params"].update(highlight=False, flatten=False)
        d["frames"] = 2
    s = _lossless(scene_variant("car-windshield", tmp_path, edit), tmp_path)
    for f in s["frames"]:
        assert not any(p.startswith("transparent") for p in f["passes"]), f["passes"]
        assert any("draw windshield: highlight and flatten are off" in x for x in f["skipped"])


def test_a_glass_without_highlight_runs_only_its_flatten_pass(tmp_path):
    def edit(d):
        obj(d, "windshield")["params"].update(highlight=False)
        d["frames"] = 2
    s = _lossless(scene_variant("car-windshield", tmp_path, edit), tmp_path)
    for f in s["frames"]:
        assert "transparent_flatten" in f["passes"] and "transparent" not in f["passes"]
        assert any("transparent draw windshield: its highlight is off" in x for x in f["skipped"])


def test_glass_runs_after_the_outlines_and_before_nothing(tmp_path):
    """The graph orders the glass after every opaque pass of its view, outlines included."""
    plan = planner.decide(resolve_scene("car-windshield"))
    for fp in plan.frames:
        names = [n.name for n in fp.passes]
        assert names[-2:] == ["transparent_flatten", "transparent"], names
        assert names.index("outline_composite") < names.index("transparent_flatten")


# -------------------------------------------------------------------------------- type V
W601, WPAPER = (0.299, 0.587, 0.114), (0.59, 0.3, 0.11)
PANE = "pane_b"
READ = [f"reflection.{PANE}", f"transmission.{PANE}", "ids", "mask"]


def _texels(img: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """`img` (th x tw x 4) looked up at every frame pixel's centre, nearest: H x W x 4."""
    w, h = size
    th, tw = img.shape[:2]
    xs = np.floor((np.arange(w) + 0.5) * tw / w).astype(int)
    ys = np.floor((np.arange(h) + 0.5) * th / h).astype(int)
    return img[ys[:, None], xs[None, :]]


def type_v_model(refl, trans, p, weights):
    """The paper's type V output (float32 as the shader computes it) and the pixels where it
    is decided away from a boundary (|diff| - threshold and i_other - t beyond 1e-5), plus the
    branch per pixel: 0 important only, 1 darkened (k_sub), 2 lightened (k_add)."""
    f32 = np.float32
    R, T = refl[..., :3].astype(f32) / f32(255), trans[..., :3].astype(f32) / f32(255)
    w = [f32(x) for x in weights]
    i_r = w[0] * R[..., 0] + w[1] * R[..., 1] + w[2] * R[..., 2]
    i_t = w[0] * T[..., 0] + w[1] * T[..., 1] + w[2] * T[..., 2]
    refl_imp = p["importance"] == "reflection"
    imp, i_other = (R, i_t) if refl_imp else (T, i_r)
    diff = np.abs(i_r - i_t)
    alone = diff > f32(p["threshold"])
    dark = i_other <= f32(p["t"])
    k = np.where(dark, f32(p["k_sub"]), f32(p["k_add"])).astype(f32)
    out = np.where(alone[..., None], imp, np.clip(imp * (k * i_other)[..., None], 0, 1))
    sure = (np.abs(diff - f32(p["threshold"])) > 1e-5) & (alone | (np.abs(i_other - f32(p["t"])) > 1e-5))
    branch = np.where(alone, 0, np.where(dark, 1, 2))
    return unorm8(out), sure, branch


TYPE_V_CONFIGS = {
    "scene": {},
    "reflection-important-paper": {"importance": "reflection", "intensity": "paper", "threshold": 0.6},
    "blend-everywhere": {"threshold": 3.0, "t": 0.7, "k_sub": 0.6, "k_add": 1.4},
    "custom-weights": {"intensity": "custom", "weights": [0.2, 0.2, 0.6], "threshold": 0.2, "t": 0.4},
}


@pytest.mark.parametrize("config", list(TYPE_V_CONFIGS))
def test_type_v_blend_is_the_papers_rule_pixel_for_pixel_on_every_runtime(config, tmp_path):
    """Every pixel of the type V pane (G-buffer id, outline mask left out) on every runtime
    is the paper's blend of the reflection and transmission texels that pixel looks up, as
    read back from the same frame: the important part alone where the intensities differ by
    more than the threshold, else important * k_sub * i_other (i_other <= t) or important *
    k_add * i_other, clamped. Pixels within 1e-5 of a decision boundary are left out (at most
    0.5%). Swapping the intensity weights (Rec. 601 against the paper's), or the importance,
    disagrees."""
    edits = TYPE_V_CONFIGS[config]

    def edit(d):
        obj(d, PANE)["params"].update(edits)
    path = scene_variant("reflectors", tmp_path, edit)
    run = render.render_scene(str(path), ALL, tmp_path / "all", readback=READ, log=lambda m: None)
    assert not run.errors, run.errors
    sc = run.plan.scene
    pane = sc.object(PANE)
    p = run.plan.params[PANE]
    weights = tuple(p["weights"]) if p["intensity"] == "custom" else (WPAPER if p["intensity"] == "paper" else W601)
    other_weights = W601 if weights != W601 else WPAPER
    flipped = dict(p, importance="reflection" if p["importance"] == "transmission" else "transmission")
    branches = np.zeros(3, int)
    for f in range(sc.frames):
        rb = run.readbacks[runtimes.REFERENCE][f]
        on = (rb["ids"][..., 0] == pane.index + 1) & (rb["mask"][..., 3] == 0)
        assert on.sum() > 3000
        refl, trans = _texels(rb[f"reflection.{PANE}"], sc.size), _texels(rb[f"transmission.{PANE}"], sc.size)
        want, sure, branch = type_v_model(refl, trans, p, weights)
        assert (on & ~sure).sum() <= 0.005 * on.sum()
        check = on & sure
        for rt in ALL:
            img = run.images[rt][f][..., :3].astype(int)
            bad = check & np.any(img != want, axis=-1)
            assert not bad.any(), (f"{rt} frame {f}: {bad.sum()} of {check.sum()} pane pixels disagree with "
                                   f"the type V model, first at {tuple(np.argwhere(bad)[0])}")
        img = run.images[runtimes.REFERENCE][f][..., :3].astype(int)
        for wrong in (type_v_model(refl, trans, p, other_weights), type_v_model(refl, trans, flipped, weights)):
            assert (check & np.any(img != wrong[0], axis=-1)).sum() > 50
        branches += np.bincount(branch[check], minlength=3)
    if config in ("scene", "custom-weights"):
        assert np.all(branches > 100), f"not every decision region is exercised: {branches}"


def test_type_v_intensity_presets():
    """The paper's formula as printed swaps the usual red and green weights."""
    from toonflect_harness.techniques import reflect_transmit as rt
    assert rt.WEIGHTS["rec601"] == W601 and rt.WEIGHTS["paper"] == WPAPER


@pytest.mark.parametrize("importance,policy,outlined", [
    ("transmission", "important", {"behind"}), ("reflection", "important", {"reflect"}),
    ("transmission", "both", {"behind", "reflect"})])
def test_type_v_outline_policy(importance, policy, outlined, tmp_path):
    """outlines = "important": only the important image's view gets outline passes."""
    def edit(d):
        obj(d, PANE)["params"].update(importance=importance, outlines=policy)
    plan = planner.decide(resolve_scene(str(scene_variant("reflectors", tmp_path, edit))))
    names = [n.name for n in plan.frames[0].passes]
    for view in ("behind", "reflect"):
        has = f"{view}.{PANE}.outline_composite" in names
        assert has == (view in outlined), (view, names)
        assert f"{view}.{PANE}.shade" in names


def test_no_type_v_images_for_a_pane_facing_away_or_off_screen(tmp_path):
    def edit(d):
        obj(d, PANE)["transform"]["rotate_deg"] = [-90.0, 0.0, 0.0]          # faces the back wall
        obj(d, "mirror_a")["transform"]["translate"] = [-2.7, 31.0, -1.0]    # far above the view
    s = _lossless(scene_variant("reflectors", tmp_path, edit), tmp_path)
    for f in s["frames"]:
        assert not any(PANE in n or "mirror_a" in n for n in f["passes"]), f["passes"]
        assert any(f"draw {PANE}: the surface faces away" in x for x in f["skipped"])
        assert any("draw mirror_a: outside the view frustum" in x for x in f["skipped"])
        assert any(x.startswith(f"behind.{PANE}.shade") for x in f["skipped"])
    s = planner.decide(resolve_scene("reflectors")).frames[0].skipped
    assert "behind.pane_b.shade draw red_block: wholly in front of the surface (not seen through it)" in s


def test_curved_type_v_on_every_runtime(tmp_path):
    """A curved type V surface (reflected in its facing box side, plus the N.V highlight)
    renders the same on all 7 runtimes, with finite uniforms and read-backs."""
    def edit(d):
        o = obj(d, PANE)
        o["mesh"] = {"kind": "sphere", "radius": 0.75, "segments": 48, "rings": 24}
        o["transform"] = {"translate": [-0.9, 0.85, -1.0]}
        o["params"].update(shape="curved", highlight_ramp="rim", threshold=0.5)
    path = scene_variant("reflectors", tmp_path, edit)
    run = render.render_scene(str(path), ALL, tmp_path / "all", validation=True, log=lambda m: None)
    assert not run.errors, run.errors
    ref = run.images[runtimes.REFERENCE]
    for rt in ALL:
        assert run.validation[rt] == [], (rt, run.validation[rt][:2])
        assert len(run.images[rt]) == len(ref)
        for i, img in enumerate(run.images[rt]):
            assert np.array_equal(img, ref[i]), f"{rt} frame {i}"
    fr = render_reference(path, tmp_path / "rb", readback=READ)
    assert uniform_floats_finite(fr)
    assert fr.plan.variants()["reflect_transmit"] == {"outline-on_shape-curved"}
    on = fr.ids(0) == fr.object_index(PANE) + 1
    white = np.all(fr.images[0][..., :3] == 255, axis=-1)
    assert (on & white).sum() > 30, "no curvature highlight on the curved pane"


# ------------------------------------------------------------------------------ stress
def test_stress_glass_poses_and_shapes(tmp_path):
    """Camera on the shield's plane, inside the car, grazing the pane and behind it; a curved
    (sphere) glass with flatten from 0 to 1e6 beside it: every runtime renders the same, with
    finite uniforms and read-backs."""
    from test_reflectors import _all_runtimes_exact_and_finite
    from framecheck import cameras

    def edit(d):
        g = obj(d, "windshield")
        cameras(d, [([0.0, 1.18, 0.35], [0.0, 1.4, 5.0]),           # at the pane's centre
                    ([0.0, 1.1, -0.2], [0.0, 1.1, 5.0]),            # inside the car, looking out
                    ([3.0, 1.31, 0.93], [-3.0, 1.1, -0.1]),         # grazing the pane (1.3, 0.9: a pixel centre on a shared toon edge, the GL tie-break of test_harness)
                    ([0.0, 2.5, -3.0], [0.0, 1.0, 1.0])])           # behind the car
        d["objects"].append({"name": "bubble", "mesh": {"kind": "sphere", "radius": 0.5, "segments": 24, "rings": 12},
                             "transform": {"translate": [1.6, 1.0, 1.5]}, "technique": "transparent",
                             "params": {"streaks": g["params"]["streaks"], "flatten": True,
                                        "flatten_near": 0.0, "flatten_far": 1e6}})
        g["params"].update(flatten_near=1e6, flatten_far=1e6)
    path = scene_variant("car-windshield", tmp_path, edit, as_name="stress-glass")
    _all_runtimes_exact_and_finite(path, tmp_path, ["depth"])


def test_stress_type_v_poses(tmp_path):
    """Camera on the pane's plane, grazing it, behind it (the draw is culled), and a curved
    type V box next to it with thresholds at their extremes."""
    from test_reflectors import _all_runtimes_exact_and_finite
    from framecheck import cameras

    def edit(d):
        cameras(d, [([-0.9, 1.05, -1.0], [-0.9, 1.05, 5.0]),        # in the pane
                    ([-0.9, 1.05, -0.98], [3.0, 1.0, -1.0]),        # grazing it
                    ([-0.9, 1.5, -3.5], [-0.9, 1.0, 3.0])])         # behind it
        obj(d, PANE)["params"].update(threshold=0.0, t=0.0, k_sub=16.0, k_add=0.0)
        d["objects"].append({"name": "glass_box", "mesh": {"kind": "box", "size": [0.6, 0.9, 0.6]},
                             "transform": {"translate": [0.0, 0.45, 0.6], "rotate_deg": [0.0, 30.0, 0.0]},
                             "technique": "reflect_transmit",
                             "params": {"shape": "curved", "highlight_ramp": "rim", "threshold": 3.0, "t": 3.0,
                                        "transmission_scale": 0.05, "reflection_scale": 0.05, "outline_width": 1}})
    path = scene_variant("reflectors", tmp_path, edit, as_name="stress-type-v")
    _all_runtimes_exact_and_finite(path, tmp_path, [f"reflection.{PANE}", f"transmission.{PANE}"])


def test_glass_is_drawn_in_a_mirrors_reflection_too(tmp_path):
    """A pane between the camera and planar-mirror's mirror: the reflection view runs its own
    glass passes over its own depth (`reflect.mirror.transparent*`), the pane is two-sided, and
    the reflection shows its streaks (a green highlight: MAX only raises green)."""
    def add_pane(d):
        d["textures"]["pane_streaks"] = {"generate": "streaks", "params": {"size": 64, "count": 3, "seed": 3}}
        d["objects"].append({"name": "pane", "mesh": {"kind": "plane", "size": [1.2, 1.2]},
                             "transform": {"translate": [0.0, 0.8, 1.5], "rotate_deg": [90.0, 0.0, 0.0]},
                             "technique": "transparent",
                             "params": {"streaks": "pane_streaks", "highlight_color": [0.0, 1.0, 0.0],
                                        "flatten": True}})
    with_pane = render_reference(scene_variant("planar-mirror", tmp_path, add_pane, as_name="mirror-pane"),
                                 tmp_path / "ra", readback=["reflection.mirror"])
    without = render_reference("planar-mirror", tmp_path / "rb", readback=["reflection.mirror"])
    names = [n.name for n in with_pane.plan.frames[0].passes]
    assert {"reflect.mirror.transparent", "reflect.mirror.transparent_flatten"} <= set(names)
    assert names.index("reflect.mirror.transparent") < names.index("shade")
    for f in range(with_pane.scene.frames):
        a = with_pane.readbacks[f]["reflection.mirror"][..., :3].astype(int)
        b = without.readbacks[f]["reflection.mirror"][..., :3].astype(int)
        streak = (a[..., 1] == 255) & (b[..., 1] < 255) & (a[..., 0] == b[..., 0]) & (a[..., 2] == b[..., 2])
        assert streak.sum() > 50, f"frame {f}: no streaks of the pane in the reflection"
