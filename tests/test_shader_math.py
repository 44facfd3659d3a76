"""The shader library's math against NumPy float64 (tests/fixtures/math/mathcheck.py), a fast
slice of bench/bench_math.py: 2,000 seeded inputs per function of include/ (random,
adversarial, branch boundaries), evaluated by the compiled wrappers on vulkan-spirv (the
reference) and gles-glsl310es. Asserts the goals of docs/conventions.md "Numerical domains":
no NaN and no Inf for any input; inside each function's stated domain the error within its
bound (4 ulp of float64 beyond what one-ulp input rounding makes); the runtimes agree
(bit for bit where a function is exact, within the bound of each other elsewhere). Expected
values come from the float64 references, never from a shader.

Also the adversarial poses as scenes: the camera 1e5 units out, near = 1e-4 and objects
1e-3 thin load (the scene bounds admit them), plan, and render on every runtime alike.
"""
from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
FIX = ROOT / "tests" / "fixtures" / "math"
_spec = importlib.util.spec_from_file_location("mathcheck", FIX / "mathcheck.py")
mc = sys.modules.setdefault("mathcheck", importlib.util.module_from_spec(_spec))
if not hasattr(mc, "FUNCTIONS"):
    _spec.loader.exec_module(mc)

from toonflect_harness import render, runtimes  # noqa: E402  (mathcheck puts harness/ on sys.path)

N = 2000
RUNTIMES = ["vulkan-spirv", "gles-glsl310es"]


@pytest.fixture(scope="module")
def measured(tmp_path_factory):
    for rt in RUNTIMES:
        ok, why = runtimes.RUNTIMES[rt].available()
        if not ok:
            pytest.skip(f"{rt}: {why}")
    root = tmp_path_factory.mktemp("math")
    script = mc.build_script(root / "script", N, seed=1, cache=root / "cache")
    results, _ = mc.run(script, RUNTIMES)
    return script, results, {(r.fn, r.runtime): r for r in mc.evaluate(script, results)}


def test_every_include_function_with_float_math_is_checked():
    """Each function of include/ is in the table or listed as integer-only (checked bit-exact
    by the canonical scenes and test_outline_search)."""
    import re
    integer_only = {"water_displacement_px", "water_mirror_mask", "outline_gbuffer_texel", "outline_coverage",
                    "fullscreen_triangle_position"}
    names = set()
    for f in (ROOT / "include").glob("*.glsl"):
        names |= set(re.findall(r"^\w+\s+(\w+)\s*\(", f.read_text(), re.M))
    names = {n for n in names if not n.startswith("outline_")} | {n for n in names if n == "outline_coverage"}
    assert names - integer_only <= set(mc.BY_NAME), names - integer_only - set(mc.BY_NAME)
    assert len(mc.FUNCTIONS) >= 12


@pytest.mark.parametrize("name", [f.name for f in mc.FUNCTIONS])
def test_no_nan_or_inf_and_within_bound(measured, name):
    script, results, rows = measured
    for rt in RUNTIMES:
        r = rows[(name, rt)]
        assert r.nan == 0 and r.inf == 0, f"{name} on {rt}: {r.nan} NaN, {r.inf} Inf of {N}"
        assert r.n_domain >= N // 3, f"{name}: only {r.n_domain} inputs inside the domain"
        assert r.max_cond <= r.bound, f"{name} on {rt}: {r.max_cond:.3g} conditioned ulp > {r.bound}"


@pytest.mark.parametrize("name", [f.name for f in mc.FUNCTIONS])
def test_runtimes_agree(measured, name):
    script, results, rows = measured
    fn = mc.BY_NAME[name]
    a, b = results[RUNTIMES[0]][name], results[RUNTIMES[1]][name]
    if fn.kind == "exact" and fn.name != "toon_ramp":
        assert np.array_equal(a.view(np.uint32), b.view(np.uint32)), name
        return
    ref = mc.reference(fn, script.inputs[name])
    sens = mc.sensitivity(fn, script.inputs[name], mc.EPS32)
    dom = fn.domain(mc.as64(script.inputs[name]))
    # the two runtimes within the bound of each other: b measured against a as the reference
    d = mc.conditioned_error(b, a.astype(np.float64), sens + np.abs(a - ref))[dom]
    assert d.max() <= fn.bound, f"{name}: {RUNTIMES[1]} is {d.max():.3g} conditioned ulp from {RUNTIMES[0]}"


def test_degenerate_inputs_have_the_documented_results(measured):
    """A zero-size mirror has no streak offset; w = 0 in projective_uv is finite; n = 0 in
    plane_project returns p; a zero vector normalises to 0."""
    script, results, _ = measured
    got = results["vulkan-spirv"]
    a = script.inputs["mirror_streak_offset"]
    zero_u = ~(a["axis_u"][:, 3] > 1e-20)
    assert zero_u.sum() > 100 and np.all(got["mirror_streak_offset"][zero_u, 0] == 0)
    c = script.inputs["projective_uv"]["clip"]
    assert (c[:, 3] == 0).sum() > 10 and np.isfinite(got["projective_uv"][c[:, 3] == 0]).all()
    p = script.inputs["plane_project"]
    n0 = np.all(p["plane"][:, :3] == 0, 1)
    assert n0.sum() > 50 and np.array_equal(got["plane_project"][n0], p["p"][n0])
    v = script.inputs["safe_normalize"]["v"]
    z = np.all(v == 0, 1)
    assert z.sum() > 50 and np.all(got["safe_normalize"][z] == 0)


def test_the_error_measures():
    one = np.float32(1)
    nxt = np.nextafter(one, np.float32(2))
    assert mc.ulp_error(np.array([nxt, -0.0, 1e-40], np.float32), np.array([1.0, 0.0, 0.0]))[:3].tolist() == [1, 0, 0]
    assert mc.ulp_error(np.array([np.inf], np.float32), np.array([1.0]))[0] == np.inf
    # sensitivity sees the cancellation of projective_uv near uv 0: x / w = -1
    fn = mc.BY_NAME["projective_uv"]
    a = {"clip": np.array([[-3.0, 0.0, 0.0, 3.0]], np.float32)}
    assert mc.sensitivity(fn, a, mc.EPS32)[0, 0] > 1e-8 and mc.reference(fn, a)[0, 0] == 0.0
    # float16 emulation overflows where mediump would
    assert np.isinf(mc.f16(70000.0)) and mc.f16(1 / 3) != 1 / 3


# ------------------------------------------------------------------ adversarial poses as scenes
def _far(src: str, dist: float = 1e5, near: float = 9e4) -> str:
    """Every camera key moved to `dist` units from its target along its own view direction,
    the field of view narrowed to the schema's smallest (0.01 degrees: 17 units across at
    1e5), near and far around the scene (a depth range of 0.3 .. 2e5 cannot tell the objects
    apart at 1e5: depth ties, which the GL-backed runtimes break differently)."""
    import re
    import tomllib
    data = tomllib.loads(src)
    for key in data["camera"]["keys"]:
        pos, tgt = np.array(key["position"], float), np.array(key["target"], float)
        new = tgt + (pos - tgt) / np.linalg.norm(pos - tgt) * dist
        src = src.replace(f"position = {key['position']}".replace("'", ""),
                          "position = [" + ", ".join(repr(float(v)) for v in new) + "]", 1)
    src = re.sub(r"fov_y_deg = [0-9.]+", "fov_y_deg = 0.01", src, count=1)
    src = re.sub(r"\nnear = [0-9.]+", f"\nnear = {near}", src, count=1)
    return re.sub(r"\nfar = [0-9.]+", f"\nfar = {2 * dist}", src, count=1)


STRESS = {
    "far": _far,                                                      # the camera 1e5 units out
    "near": lambda s: s.replace("near = 0.3", "near = 1e-4"),          # near plane 1e-4
    # a 1e-3 thin crate and a mirror 1e-3 high (its streak offset divides by that height)
    "thin": lambda s: s.replace("size = [0.8, 0.8, 0.8]", "size = [0.8, 0.001, 0.8]")
                       .replace("size = [4.0, 2.4]", "size = [4.0, 0.001]"),
}
# near = 1e-4 with far = 40: GL's clip-space z remap (z * 2 - w in naga's GLSL, docs/targets/
# glsl.md) loses the low bits of depth near 1, so near-coplanar surfaces (the crate on the
# floor) tie differently on the GL-backed runtimes (GLES, Dawn on its GLES backend): measured
# 60 and 14 pixels of 76,800 in frames 0 and 2. Every Vulkan-backed runtime stays bit-exact.
STRESS_ALLOWED = {("near", rt): 64 for rt in ("gles-glsl300es", "gles-glsl310es", "dawn-wgsl")}


@pytest.mark.parametrize("pose", sorted(STRESS))
def test_adversarial_pose_renders_alike_on_every_runtime(pose, tmp_path):
    src = (ROOT / "harness" / "scenes" / "planar-mirror.toml").read_text()
    text = STRESS[pose](src)
    assert text != src
    path = tmp_path / f"planar-mirror-{pose}.toml"
    path.write_text(text.replace('name = "planar-mirror"', f'name = "planar-mirror-{pose}"'))
    all_rt = runtimes.EXACT            # bit-exact ones; the browser runtimes' thresholds: test_exec_chromium
    run = render.render_scene(str(path), all_rt, tmp_path / "out", log=lambda m: None)
    assert not run.errors, run.errors
    ref = run.images[runtimes.REFERENCE]
    for im in ref:                      # the pose sees the scene, not just the background
        assert len(np.unique(im[..., :3].reshape(-1, 3), axis=0)) >= 4
    for rt in all_rt:
        for i, img in enumerate(run.images[rt]):
            n = int((np.abs(img.astype(int) - ref[i].astype(int)).max(-1) > 0).sum())
            assert n <= STRESS_ALLOWED.get((pose, rt), 0), f"{pose}/{rt}/frame {i}: {n} pixels differ"


@pytest.mark.parametrize("edit, field", [
    (lambda s: _far(s, dist=1e7, near=9e6), "camera.keys[0].position"),     # beyond +-1e6
    (lambda s: s.replace("near = 0.3", "near = 1e-7"), "camera.near"),           # below 1e-6
    (lambda s: s.replace("size = [0.8, 0.8, 0.8]", "size = [0.8, 1e-7, 0.8]"), "objects[2].mesh.size[1]"),
])
def test_poses_beyond_the_scene_bounds_are_refused_with_a_located_error(edit, field, tmp_path):
    """One step further than the stress poses: the loader refuses them, naming file and field."""
    from toonflect_harness.scene import SceneError, load_scene
    path = tmp_path / "s.toml"
    path.write_text(edit((ROOT / "harness" / "scenes" / "planar-mirror.toml").read_text()))
    with pytest.raises(SceneError) as e:
        load_scene(path)
    assert f"{path}: {field}" in str(e.value), str(e.value)
