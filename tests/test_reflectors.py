"""Curved mirrors (types I and II curved) and cartoon water (type III), checked against the
paper's rules computed here in NumPy over buffers read back from the same frame, not against
goldens; their culling proven lossless; and numerical stress poses."""
from __future__ import annotations

import numpy as np
import pytest

from framecheck import (ROOT, cameras, obj, pixel_rays, render_reference, scene_data,
                        scene_variant, uniform_floats_finite)
from toonflect_harness import planner, render, runtimes, textures, xform   # noqa: E402
from toonflect_harness.scenes import resolve_scene                           # noqa: E402
from toonflect_harness import reflect                                       # noqa: E402

ALL = runtimes.EXACT          # the bit-exact runtimes (the browser ones: tests/test_exec_chromium.py)


def _id(scene, name):
    return scene.object(name).index + 1


def _rgb8(c):
    return np.round(np.asarray(c) * 255.0)


# ------------------------------------------------------------------------------ water
@pytest.fixture(scope="module")
def water(tmp_path_factory):
    t = tmp_path_factory.mktemp("water")
    return render_reference(ROOT / "harness" / "scenes" / "water.toml", t, readback=["ids", "mask", "reflection.pond"])


def _pond_pixels(fr, i):
    """Pixels the pond covers and no outline covers."""
    rb = fr.readbacks[i]
    return (rb["ids"][..., 0] == _id(fr.plan.scene, "pond")) & (rb["mask"][..., 3] == 0)


def test_every_water_pixel_is_the_water_colour_or_the_shadow_tone(water):
    p = water.plan.params["pond"]
    wc, sc = _rgb8(p["water_color"]), _rgb8(p["shadow_color"])
    for i, img in enumerate(water.images):
        px = img[..., :3][_pond_pixels(water, i)].astype(float)
        is_w = np.all(np.abs(px - wc) <= 1, axis=-1)
        is_s = np.all(np.abs(px - sc) <= 1, axis=-1)
        assert len(px) > 5000 and np.all(is_w | is_s), f"frame {i}: {(~(is_w | is_s)).sum()} other pixels"
        assert is_s.sum() > 300 and is_w.sum() > 300            # both tones are there
        # the reflection is a mask: alpha 0 or 1, and it holds no outline-coloured texel
        refl = water.readbacks[i]["reflection.pond"]
        assert set(np.unique(refl[..., 3])) == {0, 255}
        assert not np.any(np.all(refl[..., :3] == 0, axis=-1) & (refl[..., 3] == 255))


def test_no_outline_passes_inside_the_water_reflection():
    for skip in (True, False):
        plan = planner.decide(resolve_scene("water"), skip=skip)
        for f in plan.frames:
            names = [n.name for n in f.passes]
            assert "reflect.pond.shade" in names
            assert not any(n.startswith("reflect.pond.outline") for n in names), names
            assert "outline_composite" in names       # the main view has its outlines


def test_the_shadow_wobbles_while_the_objects_stand_still(water):
    pond = [water.readbacks[i]["ids"][..., 0] == _id(water.plan.scene, "pond") for i in range(len(water.images))]
    assert len(water.images) >= 4
    for i in range(1, len(water.images)):
        outside = ~(pond[0] | pond[i])
        assert np.array_equal(water.images[0][outside], water.images[i][outside]), f"frame {i}: the banks moved"
        a = water.images[i - 1][..., :3][pond[i]]
        b = water.images[i][..., :3][pond[i]]
        changed = np.any(a != b, axis=-1).mean()
        assert changed > 0.005, f"frames {i - 1}/{i}: only {changed:.4%} of the pond changed"


def test_amplitude_zero_makes_the_shadow_the_exact_mirror_of_the_mask(tmp_path):
    path = scene_variant("water", tmp_path, lambda d: obj(d, "pond")["params"].update(amplitude=0))
    fr = render_reference(path, tmp_path, readback=["ids", "mask", "reflection.pond"])
    sc = _rgb8(fr.plan.params["pond"]["shadow_color"])
    for i, img in enumerate(fr.images):
        sel = _pond_pixels(fr, i)
        shadow = np.all(np.abs(img[..., :3].astype(float) - sc) <= 1, axis=-1)
        expect = fr.readbacks[i]["reflection.pond"][..., 3] >= 128
        assert np.array_equal(shadow[sel], expect[sel]), f"frame {i}: {(shadow[sel] != expect[sel]).sum()} pixels"
        assert expect[sel].sum() > 300


# ------------------------------------------------------------------------------ curved mirrors
def _independent_face(model: np.ndarray, centre_obj: np.ndarray, eye: np.ndarray) -> int:
    """Shear-warp's principal axis [LL94]: the object-space axis along which the direction to the
    eye has its largest component, each component scaled by that face normal's world length;
    the sign picks the side. Index as box_faces: 2 * axis + (0 for +, 1 for -)."""
    m3 = model[:3, :3]
    centre = model[:3, :3] @ centre_obj + model[:3, 3]
    d_obj = np.linalg.solve(m3, eye - centre)
    nlen = np.linalg.norm(np.linalg.inv(m3).T, axis=0)        # |N e_i|
    s = d_obj / nlen
    axis = int(np.argmax(np.abs(s)))
    return 2 * axis + (0 if s[axis] > 0 else 1)


def test_the_chosen_box_side_matches_numpy_for_100_random_views():
    sc = resolve_scene("curved-reflectors")
    rng = np.random.default_rng(61)
    for name in ("chrome_ball", "chrome_ring", "copper_can"):
        o = sc.object(name)
        model = sc.model(o, 0)
        centre = sc.mesh(o).center
        for _ in range(100):
            eye = rng.normal(size=3) * rng.uniform(0.5, 20.0) + model[:3, 3]
            got = reflect.facing_face(sc, o, 0, eye)
            assert got == _independent_face(model, centre, eye), (name, eye)
            n, c = reflect.box_faces(sc, o, 0)[got]
            assert float(n @ (eye - c)) > -1e-9 or np.linalg.norm(eye - model[:3, 3]) < 2.0   # faces the eye


def test_the_box_side_switches_as_the_camera_moves():
    plan = planner.decide(resolve_scene("curved-reflectors"))
    planes = [f.views["reflect.chrome_ball"].clip_plane[:3] for f in plan.frames]
    axes = [(int(np.argmax(np.abs(p))) + 1) * (1 if p[np.argmax(np.abs(p))] > 0 else -1) for p in planes]
    assert axes[0] == 3 and axes[-1] == 1, axes          # +z first, +x last (index+1, signed)


def test_the_curvature_highlight_lies_where_the_n_dot_v_ramp_says(tmp_path):
    """Chrome ball (type I, reflectivity 1, white highlight): a pixel is pure highlight exactly
    where the ramp texel at t = clamp(N.V + offset, 0, 1) is white, with N and V from a NumPy
    ray-sphere intersection. Pixels within `margin` of the band edge are not judged (the mesh
    is tessellated; its normals are interpolated)."""
    fr = render_reference(ROOT / "harness" / "scenes" / "curved-reflectors.toml", tmp_path, readback=["ids", "mask"])
    sc = fr.plan.scene
    o = sc.object("chrome_ball")
    p = fr.plan.params["chrome_ball"]
    band = textures.load(sc.textures[p["highlight_ramp"]])[0, :, 0]
    centre = sc.model(o, 0)[:3, 3]
    r = sc.mesh(o).extent[0] / 2
    margin = 0.03
    judged = 0
    for i, img in enumerate(fr.images):
        main = fr.plan.frames[i].views["main"]
        orig, d = pixel_rays(main.view_proj, sc.size)
        oc = orig - centre
        b = np.sum(oc * d, -1)
        disc = b * b - (np.sum(oc * oc, -1) - r * r)
        hit = disc > 0
        tt = -b - np.sqrt(np.where(hit, disc, 0))
        P = orig + d * tt[..., None]
        N = (P - centre) / r
        V = main.eye - P
        V /= np.linalg.norm(V, axis=-1, keepdims=True)
        t = np.clip(np.sum(N * V, -1) + p["highlight_offset"], 0, 1)
        texel = np.minimum((t * band.size).astype(int), band.size - 1)
        want = band[texel] == 255
        edges = np.flatnonzero(np.diff((band == 255).astype(int))) + 1       # texel index of each edge
        near_edge = np.any(np.abs(t[..., None] * band.size - edges[None, None, :]) < margin * band.size, axis=-1)
        sel = hit & (fr.readbacks[i]["ids"][..., 0] == _id(sc, "chrome_ball")) & (fr.readbacks[i]["mask"][..., 3] == 0) & ~near_edge
        got = np.all(img[..., :3] == 255, axis=-1)
        if sel.sum() == 0:
            continue                                   # the ball is hidden in this frame
        judged += sel.sum()
        assert want[sel].sum() > 50 and (~want[sel]).sum() > 50, f"frame {i}: the band is not on the ball"
        bad = (got != want) & sel
        assert bad.sum() == 0, f"frame {i}: {bad.sum()} of {sel.sum()} pixels disagree with the N.V ramp"
    assert judged > 3000


def test_type_ii_mixes_the_surface_colour_and_keeps_the_highlight():
    sc = resolve_scene("curved-reflectors")
    plan = planner.decide(sc)
    p = plan.params["copper_can"]
    assert 0 < p["reflectivity"] < 1 and p["highlight_ramp"]
    em = planner.emit(plan, planner.Manifest(ROOT / "targets"))
    blob = em.blobs[em.script["frames"][0]["buffers"]["curved.copper_can"]]
    vals = np.frombuffer(blob, "<f4")
    assert vals[24] == np.float32(p["reflectivity"])       # surface.x at offset 96
    assert np.allclose(vals[20:23], p["highlight_color"])  # highlight.rgb at offset 80


# ------------------------------------------------------------------------------ culling
def _lossless(path, tmp_path):
    a = render.render_scene(str(path), ["vulkan-spirv"], tmp_path / "a", log=lambda m: None)
    b = render.render_scene(str(path), ["vulkan-spirv"], tmp_path / "b", skip=False, log=lambda m: None)
    assert not a.errors and not b.errors
    ia, ib = a.images["vulkan-spirv"], b.images["vulkan-spirv"]
    assert len(ia) == len(ib) == resolve_scene(str(path)).frames
    for i, (x, y) in enumerate(zip(ia, ib)):
        assert np.array_equal(x, y), f"frame {i} differs with --no-skip"
    return a.plan_summary


def test_no_reflection_pass_for_water_off_screen_or_facing_away(tmp_path):
    def edit(d):
        cameras(d, [([0.0, 2.2, 8.5], [0.0, 2.5, 20.0]),        # looking away: the pond is behind
                    ([0.0, -1.0, 3.0], [0.0, -0.5, -2.0])])     # below the water: it faces away
    s = _lossless(scene_variant("water", tmp_path, edit), tmp_path)
    for f in s["frames"]:
        assert not any(n.startswith("reflect.pond") for n in f["passes"]), f["passes"]
    assert any("outside the view frustum" in x for x in s["frames"][0]["skipped"] if "draw pond" in x)
    assert any("faces away" in x for x in s["frames"][1]["skipped"] if "draw pond" in x)


def test_no_reflection_pass_for_a_curved_mirror_off_screen(tmp_path):
    def edit(d):
        obj(d, "chrome_ring")["transform"]["translate"] = [0.0, 30.0, 0.0]
    s = _lossless(scene_variant("curved-reflectors", tmp_path, edit), tmp_path)
    for f in s["frames"]:
        assert "reflect.chrome_ring.shade" not in f["passes"] and "reflect.chrome_ball.shade" in f["passes"]


def test_the_reflection_pass_draws_only_what_is_in_front_of_the_plane(tmp_path):
    def edit(d):
        d["objects"].append({"name": "sunken", "mesh": {"kind": "box", "size": [0.5, 0.5, 0.5]},
                             "transform": {"translate": [0.0, -1.0, 1.0]}, "technique": "toon",
                             "params": {"color": [0.5, 0.5, 0.5], "ramp": "two_tone", "outline_width": 1}})
    s = _lossless(scene_variant("water", tmp_path, edit), tmp_path)
    g = s["frames"][0]["graph"]
    shade = next(p for p in g["passes"] if p["name"] == "reflect.pond.shade")
    assert "sunken" not in shade["draws"] and "house" in shade["draws"] and "pond" not in shade["draws"]
    assert any("draw sunken: wholly behind the reflection plane" in x for x in s["frames"][0]["skipped"])


# ------------------------------------------------------------------------------ stress
def _all_runtimes_exact_and_finite(path, tmp_path, reflections):
    run = render.render_scene(str(path), ALL, tmp_path / "all", log=lambda m: None)
    assert not run.errors, run.errors
    ref = run.images[runtimes.REFERENCE]
    assert len(ref) == resolve_scene(str(path)).frames
    for rt in ALL:
        assert len(run.images[rt]) == len(ref), rt
        for i, img in enumerate(run.images[rt]):
            d = int(np.abs(img.astype(int) - ref[i].astype(int)).max())
            assert d == 0, f"{rt} frame {i}: max difference {d}"
    fr = render_reference(path, tmp_path / "rb", readback=reflections, skip=False)
    assert uniform_floats_finite(fr)
    for rb in fr.readbacks:
        for name, a in rb.items():
            assert np.all(np.isfinite(a.astype(np.float64))), name
    return fr


def test_stress_curved_mirror_poses(tmp_path):
    """Camera on the chosen box face's plane, inside the box, at a grazing angle, straight down
    a box axis; plus a zero-thickness box (a plane mesh as curved mirror)."""
    def edit(d):
        cameras(d, [([0.0, 0.8, 0.8], [0.0, 0.8, -3.0]),          # on the ball's +z face plane
                    ([0.0, 0.85, 0.1], [0.0, 0.8, -3.0]),         # inside the ball's box
                    ([4.0, 0.02, 4.0], [0.0, 0.8, 0.0]),          # grazing the floor
                    ([0.0, 0.8, 6.0], [0.0, 0.8, 0.0])])          # straight down the +z axis
        d["objects"].append({"name": "flat_chrome", "mesh": {"kind": "plane", "size": [1.0, 1.0]},
                             "transform": {"translate": [-0.8, 0.3, 1.5], "rotate_deg": [60.0, 0.0, 0.0]},
                             "technique": "curved_mirror", "params": {"highlight_ramp": "rim"}})
    path = scene_variant("curved-reflectors", tmp_path, edit, as_name="stress-curved")
    _all_runtimes_exact_and_finite(path, tmp_path, ["reflection.chrome_ball", "reflection.flat_chrome"])


@pytest.mark.parametrize("amplitude", [0, 50])
def test_stress_water_poses(tmp_path, amplitude):
    """Camera on the water plane and at grazing angles; displacement amplitude 0 and 50 px."""
    def edit(d):
        obj(d, "pond")["params"]["amplitude"] = amplitude
        cameras(d, [([0.0, 0.02, 6.0], [0.0, 0.02, -3.0]),        # on the water plane
                    ([0.0, 0.05, 6.0], [0.0, 0.3, -3.0]),         # grazing
                    ([0.0, 2.2, 8.5], [0.0, 0.6, -1.0])])
    path = scene_variant("water", tmp_path, edit, as_name=f"stress-water-{int(amplitude)}")
    _all_runtimes_exact_and_finite(path, tmp_path, ["reflection.pond"])
