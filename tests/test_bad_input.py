"""Bad input never gets past where it enters (issue 10, the scene and harness half).

- Numbers: every number of a scene is finite and within its bounds, or a located error
  (file and field, exit 2 from the CLI); property-based (hypothesis): generated scenes with
  non-finite and extreme numbers either plan and emit a finite script, or are refused with
  located lines, never anything else; a couple of them are rendered.
- Files: glTF URIs, glTF mesh paths and image textures resolve inside the scene's folder
  (symlinks followed) or are refused, the field named.
- Output folders: `--out` that is a file or cannot be made: one line naming the path and the
  system's reason, exit 2; two renders into one folder serialise; PNG modes follow the umask.
- A seeded slice of bench/fuzz_scenes.py.
"""
from __future__ import annotations

import copy
import importlib
import json
import math
import os
import stat
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conftest import ROOT, toonflect
from framecheck import render_reference, scene_variant, uniform_floats_finite
from test_scene import BASE, errors_of, load_fixture_module, mutated, write

from toonflect_harness import compare, meshes, planner, render   # noqa: E402
from toonflect_harness.scene import SceneError, load_scene        # noqa: E402

sys.path.insert(0, str(ROOT / "bench"))
fuzz = importlib.import_module("fuzz_scenes")
MANIFEST = planner.Manifest(ROOT / "targets")
NAN, INF = math.nan, math.inf


def _obj(d, i):
    return d["objects"][i]


# ------------------------------------------------------------------------------ numbers
NUMBER_CASES = {
    "fov nan": (lambda d: d["camera"].update(fov_y_deg=NAN),
                "camera.fov_y_deg: nan is not a finite number (nan and inf are not allowed in a scene)"),
    "near nan": (lambda d: d["camera"].update(near=NAN),
                 "camera.near: nan is not a finite number (nan and inf are not allowed in a scene)"),
    "far inf": (lambda d: d["camera"].update(far=INF),
                "camera.far: inf is not a finite number (nan and inf are not allowed in a scene)"),
    "rotate inf": (lambda d: _obj(d, 0).update(transform={"rotate_deg": [INF, 0.0, 0.0]}),
                   "objects[0].transform.rotate_deg[0]: inf is not a finite number (nan and inf are not allowed "
                   "in a scene)"),
    "background nan": (lambda d: d.update(background=[NAN, 0.0, 0.0]),
                       "background[0]: nan is not a finite number (nan and inf are not allowed in a scene)"),
    "camera position -inf": (lambda d: d["camera"]["keys"][0].update(position=[0.0, -INF, 0.0]),
                             "camera.keys[0].position[1]: -inf is not a finite number (nan and inf are not "
                             "allowed in a scene)"),
    "light colour inf": (lambda d: d["lights"][0].update(color=[INF, 1.0, 1.0]),
                         "lights[0].color[0]: inf is not a finite number (nan and inf are not allowed in a scene)"),
    "ramp value nan": (lambda d: d["ramps"]["two_tone"].update(values=[NAN, 1.0]),
                       "ramps.two_tone.values[0]: nan is not a finite number (nan and inf are not allowed in a "
                       "scene)"),
    "param nan": (lambda d: _obj(d, 0)["params"].update(color=[NAN, 0.0, 0.0]),
                  "objects[0].params.color[0]: nan is not a finite number (nan and inf are not allowed in a scene)"),
    "generator param nan": (lambda d: d["textures"]["streaks"]["params"].update(seed=NAN),
                            "textures.streaks.params.seed: nan is not a finite number (nan and inf are not allowed "
                            "in a scene)"),
    "radius inf": (lambda d: _obj(d, 0)["mesh"].update(radius=INF),
                   "objects[0].mesh.radius: inf is not a finite number (nan and inf are not allowed in a scene)"),
    "light direction too short": (lambda d: d["lights"][0].update(direction=[1e-300, 0.0, 0.0]),
                                  "lights[0].direction: length 1e-300 is too small to normalise (at least 1e-09)"),
    "camera up too short": (lambda d: d["camera"]["keys"][0].update(up=[0.0, 1e-300, 0.0]),
                            "camera.keys[0].up: length 1e-300 is too small to normalise (at least 1e-09)"),
    "coordinate too large": (lambda d: d["camera"]["keys"][0].update(position=[1e300, 0.0, 0.0]),
                             "camera.keys[0].position[0]: 1e+300 is greater than the maximum of 1000000"),
    "scale too large": (lambda d: _obj(d, 0).update(transform={"scale": 1e300}),
                        "objects[0].transform.scale: 1e+300 is greater than the maximum of 1000000"),
    "scale nearly 0": (lambda d: _obj(d, 0).update(transform={"scale": [1.0, 1e-300, 1.0]}),
                       "objects[0].transform.scale: a scale component (1e-300) is closer to 0 than 1e-06, which "
                       "makes the model matrix singular in float32"),
    "scale nearly 0 in keys": (lambda d: _obj(d, 0).update(keys=[{"frame": 0, "scale": -1.0},
                                                                 {"frame": 2, "scale": 1.000001}]),
                               "objects[0].keys (frame 1): a scale component (5e-07) is closer to 0 than 1e-06, "
                               "which makes the model matrix singular in float32"),
    "fov too small": (lambda d: d["camera"].update(fov_y_deg=1e-300),
                      "camera.fov_y_deg: 1e-300 is less than the minimum of 0.01"),
    "near too small": (lambda d: d["camera"].update(near=1e-300),
                       "camera.near: 1e-300 is less than the minimum of 1e-06"),
    "horizontal fov of a 16384 x 1 image": (lambda d: d.update(size=[16384, 1]),
                                            "camera.fov_y_deg: 45.0 with a 16384 x 1 image gives a horizontal field "
                                            "of view of 179.98 degrees, at which objects shrink to slivers; it must "
                                            "be below 179 (at this size: fov_y_deg < 0.801)"),
}


@pytest.mark.parametrize("case", list(NUMBER_CASES))
def test_bad_numbers_are_refused_by_field(tmp_path, case):
    change, expected = NUMBER_CASES[case]
    d = mutated(change)
    d["camera"].setdefault("fov_y_deg", 45.0)
    assert errors_of(tmp_path, d) == [f": {expected}"]


def test_nonfinite_numbers_are_reported_once_each(tmp_path):
    """inf in a colour is one line (not also "greater than the maximum"); all of them at once."""
    def change(d):
        d["background"] = [INF, NAN, 0.5]
        d["lights"][0]["color"] = [1.0, -INF, 1.0]
    assert errors_of(tmp_path, mutated(change)) == [
        f": background[{i}]: {v} is not a finite number (nan and inf are not allowed in a scene)"
        for i, v in ((0, "inf"), (1, "nan"))] + [
        ": lights[0].color[1]: -inf is not a finite number (nan and inf are not allowed in a scene)"]


@pytest.mark.parametrize("field,value", [("camera.fov_y_deg", "nan"), ("camera.near", "nan"),
                                         ("objects[0].transform.rotate_deg[0]", "inf")])
def test_cli_bad_numbers_exit_2_with_one_line(tmp_path, field, value):
    """The three internal errors of issue 10, through `toonflect render` and `verify`."""
    text = (ROOT / "harness" / "scenes" / "toon-basics.toml").read_text()
    if field == "camera.fov_y_deg":
        text = text.replace("fov_y_deg = 45.0", "fov_y_deg = nan")
    elif field == "camera.near":
        text = text.replace("near = 0.5", "near = nan")
    else:
        text = text.replace('name = "ground"\n', 'name = "ground"\ntransform = {rotate_deg = [inf, 0.0, 0.0]}\n')
    scene = tmp_path / "bad.toml"
    scene.write_text(text)
    for cmd in (["render", "--scene", scene, "--runtime", "vulkan-spirv", "--out", tmp_path / "out"],
                ["verify", "--scene", scene, "--runtime", "vulkan-spirv", "--report", tmp_path / "report"]):
        p = toonflect(*cmd, check=2)
        lines = [ln for ln in p.stderr.splitlines() if not ln.endswith("rendering on 1 runtimes")]   # verify's progress
        assert lines == [f"{scene}: {field}: {value} is not a finite number (nan and inf are not "
                         "allowed in a scene)"], p.stderr
    assert not (tmp_path / "out" / "toon-basics").exists()


def test_gltf_values_must_be_finite(tmp_path):
    mod = load_fixture_module()
    for attr, value, msg in (("POSITION", NAN, "values must be finite"), ("POSITION", 3e38, r"within \+-1e\+06"),
                             ("NORMAL", INF, "values must be finite"), ("TEXCOORD_0", NAN, "values must be finite")):
        doc, buf = mod.tetrahedron_doc()
        n = {"POSITION": 3, "NORMAL": 3, "TEXCOORD_0": 2}[attr]
        extra = np.full((4, n), 0.5, "<f4")
        extra[2, 0] = value
        full = buf + extra.tobytes()
        doc["buffers"][0] = {"byteLength": len(full), "uri": "data:application/gltf-buffer;base64,"
                             + __import__("base64").b64encode(full).decode()}
        doc["bufferViews"].append({"buffer": 0, "byteOffset": len(buf), "byteLength": extra.nbytes})
        acc = {"bufferView": 2, "componentType": 5126, "count": 4, "type": f"VEC{n}"}
        if attr == "POSITION":
            doc["accessors"][0] = acc
        else:
            doc["accessors"].append(acc)
            doc["meshes"][0]["primitives"][0]["attributes"][attr] = len(doc["accessors"]) - 1
        p = tmp_path / "m.gltf"
        p.write_text(json.dumps(doc))
        with pytest.raises(meshes.MeshError, match=rf"m\.gltf: mesh 0 primitive 0 {attr}: element 2 is .*{msg}"):
            meshes.load_gltf(p)


# ----------------------------------------------------------------- property-based tests
BASES = {name: fuzz.tomllib.loads((ROOT / "harness" / "scenes" / f"{name}.toml").read_text())
         for name in ("toon-basics", "planar-mirror", "water", "reflectors")}
NUMBERS = st.one_of(st.sampled_from(fuzz.EXTREMES), st.floats(allow_nan=True, allow_infinity=True),
                    st.sampled_from(fuzz.INTS), st.integers(-2 ** 70, 2 ** 70))


def _scene(base: str, numbers) -> dict:
    """A small copy of a canonical scene with numbers replaced (leaf index, value)."""
    d = copy.deepcopy(BASES[base])
    d["frames"], d["size"] = 1, [48, 32]
    leaves = fuzz.numeric_leaves(d)
    for k, v in numbers:
        fuzz.set_leaf(d, leaves[k % len(leaves)], v)
    return d


@settings(max_examples=120, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(base=st.sampled_from(sorted(BASES)),
       numbers=st.lists(st.tuples(st.integers(0, 10 ** 6), NUMBERS), min_size=1, max_size=4))
def test_generated_numbers_plan_finite_or_are_located(tmp_path, base, numbers):
    """Plan and emit only (fast): the script is finite, or every line of the error names the
    file and a field."""
    path = tmp_path / "gen.toml"
    kind, detail = fuzz.outcome(fuzz.toml_dumps(_scene(base, numbers)), path, MANIFEST)
    assert kind in ("ok", "error"), detail


@settings(max_examples=3, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(numbers=st.lists(st.tuples(st.integers(0, 10 ** 6), st.sampled_from(fuzz.EDGES)), min_size=1, max_size=3))
def test_generated_edge_values_render_finite(tmp_path, numbers):
    """Numbers at the schema's bounds, rendered on the reference runtime (with validation):
    if the scene is accepted, no uniform blob holds NaN or Inf."""
    d = _scene("toon-basics", numbers)
    path = tmp_path / "edge.toml"
    path.write_text(fuzz.toml_dumps(d))
    try:
        load_scene(path)
    except SceneError as e:
        assert all(fuzz.located(line, str(path)) for line in str(e).splitlines()), str(e)
        return
    fr = render_reference(path, tmp_path / "out")
    assert uniform_floats_finite(fr)
    assert fr.images[0].shape == (32, 48, 4)


def test_extreme_but_valid_scene_renders(tmp_path):
    """Coordinates at +-1e6, scale 1e-6 and 1e6 components, near 1e-6 and far 1e9: renders, finite."""
    def change(d):
        d["frames"] = 1
        d["camera"].update(near=1e-6, far=1e9)
        d["camera"]["keys"][0].update(position=[0.0, 2.0, 6.0], target=[0.0, 0.0, -1e6])
        d["objects"][1]["transform"] = {"translate": [1e6, -1e6, -1e6], "scale": [1e-6, 1e6, 1.0]}
        d["lights"][0]["direction"] = [1e-9, 0.0, 0.0]
    path = scene_variant("toon-basics", tmp_path, change)
    fr = render_reference(path, tmp_path / "out")
    assert uniform_floats_finite(fr)


def test_fuzz_slice():
    """A seeded slice of bench/fuzz_scenes.py, in-process: every case plans to a finite script
    or is refused with located lines; the same seed gives the same texts."""
    assert fuzz.case(7, 3) == fuzz.case(7, 3)
    import tempfile
    with tempfile.TemporaryDirectory() as tmp:
        path = fuzz.folder(Path(tmp))
        counts = {}
        for i in range(150):
            kind, detail = fuzz.outcome(fuzz.case(7, i), path, MANIFEST)
            counts[kind] = counts.get(kind, 0) + 1
            assert kind in ("ok", "error"), f"case(7, {i}): {kind}: {detail}"
    assert counts.get("ok", 0) >= 5 and counts.get("error", 0) >= 50, counts


# ------------------------------------------------------------------------------- files
def _gltf_doc(uri: str) -> dict:
    doc, _ = load_fixture_module().tetrahedron_doc(uri=uri)
    return doc


def test_gltf_uris_must_stay_inside_the_scene_folder(tmp_path):
    scene_dir = tmp_path / "scene"
    (scene_dir / "assets").mkdir(parents=True)
    _, buf = load_fixture_module().tetrahedron_doc()
    (tmp_path / "secret.bin").write_bytes(buf)                    # outside the scene's folder
    (scene_dir / "tetra.bin").write_bytes(buf)
    (scene_dir / "assets" / "link.bin").symlink_to(tmp_path / "secret.bin")
    cases = {
        "../../secret.bin": r"buffers\[0\]\.uri: '\.\./\.\./secret\.bin' resolves to .*secret\.bin, outside the scene's folder",
        str(tmp_path / "secret.bin"): r"buffers\[0\]\.uri: '/.*' resolves to .*, outside the scene's folder",
        "link.bin": r"buffers\[0\]\.uri: 'link\.bin' resolves to .*secret\.bin, outside the scene's folder",
        "../" * 20 + "etc/passwd": r"buffers\[0\]\.uri: .* resolves to /etc/passwd, outside",
    }
    for uri, pattern in cases.items():
        (scene_dir / "assets" / "m.gltf").write_text(json.dumps(_gltf_doc(uri)))
        p = write(scene_dir, mutated(lambda d: _obj(d, 0).update(mesh={"kind": "gltf", "path": "assets/m.gltf"})))
        with pytest.raises(SceneError, match=rf"x\.toml: objects\[0\]\.mesh: .*m\.gltf: {pattern}"):
            load_scene(p)
    # inside the scene's folder (a parent of the glTF's own folder), and data: URIs, are fine
    (scene_dir / "assets" / "m.gltf").write_text(json.dumps(_gltf_doc("../tetra.bin")))
    assert load_scene(p).mesh("ball").vertex_count == 12
    doc = _gltf_doc(None)
    doc["images"] = [{"uri": "../../x.png"}]
    (scene_dir / "assets" / "m.gltf").write_text(json.dumps(doc))
    with pytest.raises(SceneError, match=r"images\[0\]\.uri: '\.\./\.\./x\.png' resolves to .*, outside"):
        load_scene(p)
    doc["images"] = [{"uri": "data:image/png;base64,AAAA"}, {"bufferView": 0, "mimeType": "image/png"}]
    (scene_dir / "assets" / "m.gltf").write_text(json.dumps(doc))
    assert load_scene(p).mesh("ball").vertex_count == 12


def test_scene_files_must_stay_inside_the_scene_folder(tmp_path):
    """The glTF mesh path and an image texture: outside (relative, absolute, through a
    symlink) refused by field; a symlink to a file inside is fine; a symlink loop is an error."""
    scene_dir = tmp_path / "scene"
    scene_dir.mkdir()
    outside = tmp_path / "out.png"
    compare.write_png(outside, np.zeros((2, 2, 4), np.uint8))
    compare.write_png(scene_dir / "in.png", np.zeros((2, 2, 4), np.uint8))
    (scene_dir / "link-out.png").symlink_to(outside)
    (scene_dir / "link-in.png").symlink_to(scene_dir / "in.png")
    (scene_dir / "loop.png").symlink_to(scene_dir / "loop.png")
    for rel in ("../out.png", str(outside), "link-out.png"):
        got = errors_of(scene_dir, mutated(lambda d: d["textures"].update(pic={"image": rel})))
        assert got == [f": textures.pic.image: {rel!r} resolves to {outside}, outside the scene's folder "
                       f"{scene_dir} (a scene reads files inside its own folder only)"]
        got = errors_of(scene_dir, mutated(lambda d: _obj(d, 0).update(mesh={"kind": "gltf", "path": rel})))
        assert got == [f": objects[0].mesh.path: {rel!r} resolves to {outside}, outside the scene's folder "
                       f"{scene_dir} (a scene reads files inside its own folder only)"]
    got = errors_of(scene_dir, mutated(lambda d: d["textures"].update(pic={"image": "loop.png"})))
    assert len(got) == 1 and got[0].startswith(": textures.pic.image: 'loop.png' cannot be resolved"), got
    s = load_scene(write(scene_dir, mutated(lambda d: d["textures"].update(pic={"image": "link-in.png"}))))
    assert s.textures["pic"].image == scene_dir / "in.png"


# ----------------------------------------------------------------------- output folders
def test_out_that_cannot_be_used_is_one_line_exit_2(tmp_path):
    f = tmp_path / "afile"
    f.write_text("x")
    for out, reason in ((f, "exists and is not a folder"), (f / "sub", "Not a directory"),
                        (Path("/proc/toonflect-test"), None)):
        p = toonflect("render", "--scene", "toon-basics", "--runtime", "vulkan-spirv", "--out", out, check=2)
        lines = p.stderr.splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"{out}: ") and "internal error" not in p.stderr, p.stderr
        if reason:
            assert lines[0] == f"{out}: {reason}"
    p = toonflect("verify", "--scene", "toon-basics", "--runtime", "vulkan-spirv", "--report", f / "r", check=2)
    assert p.stderr.splitlines() == [f"{f}: exists and is not a folder"], p.stderr
    assert f.read_text() == "x"


def test_two_renders_into_one_out_serialise(tmp_path):
    """Both succeed (the second waits for the first's lock) and leave complete frames."""
    cmd = [sys.executable, "-m", "toonflect", "render", "--scene", "toon-basics",
           "--runtime", "vulkan-spirv,gles-glsl310es", "--out", str(tmp_path / "out")]
    procs = [subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    for p in procs:
        out, err = p.communicate(timeout=300)
        assert p.returncode == 0, err
        assert "Traceback" not in err
    for rt in ("vulkan-spirv", "gles-glsl310es"):
        d = tmp_path / "out" / "toon-basics" / rt
        assert sorted(x.name for x in d.iterdir()) == ["000.png", "001.png", "timings.json"]
        for png in d.glob("*.png"):
            assert compare.read_png(png).shape == (240, 320, 4)
    assert not list((tmp_path / "out" / "toon-basics").glob(".*tmp*"))


@pytest.mark.parametrize("umask", [0o022, 0o077, 0o002])
def test_png_modes_follow_the_umask(tmp_path, umask):
    old = os.umask(umask)
    try:
        compare.write_png(tmp_path / "a.png", np.zeros((2, 3, 4), np.uint8))
        run = render.render_scene("toon-basics", ["vulkan-spirv"], tmp_path / "out", log=lambda m: None)
    finally:
        os.umask(old)
    assert not run.errors
    want = 0o666 & ~umask
    pngs = [tmp_path / "a.png", *(tmp_path / "out" / "toon-basics" / "vulkan-spirv").glob("*.png")]
    assert len(pngs) == 3
    for p in pngs:
        assert stat.S_IMODE(p.stat().st_mode) == want, (p, oct(p.stat().st_mode))
    assert [x.name for x in tmp_path.iterdir() if x.name.startswith(".")] == []    # no temp file left
