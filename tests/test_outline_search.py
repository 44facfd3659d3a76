"""The outline searches (harness/toonflect_harness/techniques/outline.py): the brute-force
dilation (the reference), the exact separable search and jump flooding, checked against the
paper's rule in NumPy (test_picture.dilate) over the G-buffer read back from the same frame,
on a crowded scene of thin and wide outlines, and against each other on every runtime.
"""
from __future__ import annotations

import numpy as np
import pytest

from framecheck import dump_scene, scene_data
from test_picture import dilate
from toonflect_harness import planner, render, runtimes
from toonflect_harness.scenes import resolve_scene
from toonflect_harness.techniques import outline

ALL = runtimes.EXACT          # the bit-exact runtimes (the browser ones: tests/test_exec_chromium.py)
JFA_MISS_BOUND = 1e-4        # share of pixels jump flooding may miss (measured: about 1e-6)


def crowded(tmp_path, seed: int = 13, size=(308, 143)) -> str:
    """toon-basics' floor and light with 26 random thin and fat objects, outline widths
    0 to 32: many ids meet within every radius."""
    rng = np.random.default_rng(seed)
    d = scene_data("toon-basics")
    d["size"], d["frames"], d["name"] = list(size), 1, f"crowded-{seed}"
    d["camera"]["keys"] = [dict(d["camera"]["keys"][0], frame=0)]
    ramp = next(iter(d["ramps"]))
    objs = [o for o in d["objects"] if o["mesh"]["kind"] == "plane"]
    for i in range(26):
        kind = ("box", "sphere", "cylinder", "torus")[i % 4]
        mesh = {"box": {"kind": "box", "size": [float(x) for x in rng.uniform(0.05, 1.2, 3)]},
                "sphere": {"kind": "sphere", "radius": float(rng.uniform(0.03, 0.7))},
                "cylinder": {"kind": "cylinder", "radius": float(rng.uniform(0.02, 0.4)),
                             "height": float(rng.uniform(0.1, 2))},
                "torus": {"kind": "torus", "radius": float(rng.uniform(0.2, 0.7)),
                          "tube": float(rng.uniform(0.03, 0.2))}}[kind]
        objs.append({"name": f"o{i}", "mesh": mesh,
                     "transform": {"translate": [float(x) for x in rng.uniform([-3, 0, -3], [3, 2, 2])],
                                   "rotate_deg": [float(x) for x in rng.uniform(0, 180, 3)]},
                     "technique": "toon",
                     "params": {"color": [0.5, 0.5, 0.5], "ramp": ramp,
                                "outline_width": int(rng.choice([0, 1, 2, 3, 5, 8, 13, 21, 32]))}})
    d["objects"] = objs
    p = tmp_path / f"{d['name']}.toml"
    p.write_text(dump_scene(d))
    return str(p)


def test_jump_flooding_steps_reach_the_radius():
    """Every offset up to the radius is a sum of -s, 0 or +s over the steps (what 9-tap passes
    can carry a candidate across), and no step is longer than the next ones' reach allows."""
    for r in range(1, 65):
        steps = outline.jfa_steps(r)
        shrinking = steps[:len(steps) - len(outline.JFA_EXTRA)]
        reach = {0}
        for st in shrinking:
            reach = {x + d * st for x in reach for d in (-1, 0, 1)}
        assert set(range(-r, r + 1)) <= reach, (r, steps)
        assert shrinking[-1] == 1 and shrinking == sorted(shrinking, reverse=True)
        assert all(st <= 2 * sum(shrinking[i + 1:]) + 1 for i, st in enumerate(shrinking)), (r, steps)
    assert [len(outline.jfa_steps(r)) for r in (2, 4, 8, 16, 32)] == [2, 2, 3, 4, 5]


def test_the_planner_picks_the_search_by_radius_and_option():
    for scene, opt, want in (("toon-basics", None, "separable"), ("water", None, "dilate"),
                             ("toon-basics", "fast", "jfa"), ("toon-basics", "dilate", "dilate")):
        plan = planner.decide(resolve_scene(scene), outline=opt)
        assert plan.choices["outline_search"] == want, (scene, opt)
        kinds = {n.kind for n in plan.frames[0].passes}
        assert {"dilate": "outline_dilate", "separable": "outline_sep_column", "jfa": "outline_jfa_resolve"}[want] in kinds
    with pytest.raises(planner.PlanError, match="outline search 'wide'"):
        planner.decide(resolve_scene("toon-basics"), outline="wide")


@pytest.mark.parametrize("radius", ["r8", "r32"])
def test_every_search_is_the_papers_dilation_of_the_g_buffer(tmp_path, radius):
    """On the crowded scene, the mask of the dilation and of the separable search is exactly
    the NumPy dilation of the read-back G-buffer (widths clamped to the radius); jump
    flooding only ever misses pixels (every candidate it keeps is a real pixel of another
    object), at most JFA_MISS_BOUND of them."""
    spec = crowded(tmp_path)
    R = outline.RADII[radius]
    masks = {}
    for how in ("dilate", "separable", "jfa"):
        run = render.render_scene(spec, ["vulkan-spirv"], tmp_path / how, radius=radius, outline=how,
                                  readback=["ids", "mask"], validation=True, log=lambda m: None)
        assert not run.errors and run.validation["vulkan-spirv"] == []
        assert run.plan.choices["outline_search"] == how
        rb = run.readbacks["vulkan-spirv"][0]
        ids, widths = rb["ids"][..., 0], np.minimum(rb["ids"][..., 1], R)
        want = dilate(ids, widths)
        masks[how] = got = rb["mask"][..., 3] > 0
        assert want.sum() > 0.1 * want.size
        if how == "jfa":
            assert not (got & ~want).any(), "jump flooding marked a pixel no object reaches"
            assert (want & ~got).sum() <= JFA_MISS_BOUND * want.size
        else:
            assert np.array_equal(got, want), f"{how}: {(got != want).sum()} pixels differ from the dilation"


@pytest.mark.parametrize("how", ["separable", "jfa"])
def test_each_search_is_bit_exact_on_every_runtime(tmp_path, how):
    run = render.render_scene("toon-basics", ALL, tmp_path, outline=how, radius="r8", log=lambda m: None)
    assert not run.errors, run.errors
    ref = run.images[runtimes.REFERENCE]
    base = render.render_scene("toon-basics", [runtimes.REFERENCE], tmp_path / "dilate", outline="dilate",
                               radius="r8", log=lambda m: None).images[runtimes.REFERENCE]
    assert len(ref) == len(base) == 2
    for i in range(len(ref)):
        assert np.array_equal(ref[i], base[i]), f"{how} frame {i} differs from the dilation"
    for rt in ALL:
        assert len(run.images[rt]) == len(ref), rt
        for i, img in enumerate(run.images[rt]):
            assert np.array_equal(img, ref[i]), f"{rt} frame {i}"
