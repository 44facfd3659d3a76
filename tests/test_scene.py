"""Scene format, procedural and glTF meshes, matrix math (no GPU needed)."""
from __future__ import annotations

import base64
import copy
import importlib.util
import inspect
import json
import math
import re
import struct
import sys
from pathlib import Path

import jsonschema
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT / "harness") not in sys.path:          # until pyproject puts harness/ on the path
    sys.path.insert(0, str(ROOT / "harness"))

from toonflect_harness import meshes, xform  # noqa: E402
from toonflect_harness.scene import SceneError, load_scene, parse_scene, schema  # noqa: E402

FIXTURES = ROOT / "tests" / "fixtures" / "gltf"


# ----------------------------------------------------------------------------- helpers

def toml_value(v) -> str:
    """Minimal TOML writer (inline forms only) for the tests' scene dicts."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, float)):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{json.dumps(k)} = {toml_value(x)}" for k, x in v.items()) + "}"
    raise TypeError(v)


def to_toml(d: dict) -> str:
    return "".join(f"{json.dumps(k)} = {toml_value(v)}\n" for k, v in d.items())


BASE = {
    "name": "t",
    "size": [64, 48],
    "frames": 3,
    "background": [0.5, 0.7, 0.9],
    "camera": {"fov_y_deg": 45.0, "near": 0.1, "far": 100.0,
               "keys": [{"frame": 0, "position": [0.0, 2.0, 6.0], "target": [0.0, 0.0, 0.0]}]},
    "lights": [{"kind": "directional", "direction": [-0.4, -1.0, -0.3], "color": [1.0, 1.0, 1.0]}],
    "ramps": {"two_tone": {"values": [0.4, 0.4, 1.0, 1.0]}},
    "textures": {"streaks": {"generate": "streaks", "params": {"count": 5, "seed": 3}}},
    "objects": [
        {"name": "ball", "mesh": {"kind": "sphere", "radius": 1.0, "segments": 16, "rings": 8},
         "technique": "toon", "params": {"color": [1.0, 0.3, 0.2], "ramp": "two_tone", "outline_width": 2}},
        {"name": "floor", "mesh": {"kind": "plane", "size": [10.0, 10.0]},
         "transform": {"translate": [0.0, -1.0, 0.0]}, "technique": "mirror",
         "params": {"highlight": "streaks", "mode": "planar"}},
    ],
}


def write(tmp_path: Path, d: dict | str, name: str = "x.toml") -> Path:
    p = tmp_path / name
    p.write_text(d if isinstance(d, str) else to_toml(d), encoding="utf-8")
    return p


def errors_of(tmp_path: Path, d: dict | str) -> list[str]:
    p = write(tmp_path, d)
    with pytest.raises(SceneError) as e:
        load_scene(p)
    lines = str(e.value).splitlines()
    assert lines == e.value.errors
    for line in lines:
        assert line.startswith(f"{p}:"), line
    return [line[len(str(p)):] for line in lines]       # ":<field>: message" or ":<line>:<col>: ..."


def mutated(f) -> dict:
    d = copy.deepcopy(BASE)
    f(d)
    return d


# ------------------------------------------------------------------------ schema + loading

def test_schema_is_valid_2020_12():
    jsonschema.Draft202012Validator.check_schema(schema())
    assert schema()["$schema"] == "https://json-schema.org/draft/2020-12/schema"


def test_schema_mesh_defaults_match_mesh_functions():
    funcs = {"plane": meshes.plane, "box": meshes.box, "sphere": meshes.sphere,
             "torus": meshes.torus, "cylinder": meshes.cylinder, "gltf": meshes.load_gltf}
    kinds = schema()["$defs"]["mesh"]["properties"]["kind"]["enum"]
    assert tuple(kinds) == meshes.KINDS
    for kind, fn in funcs.items():
        props = schema()["$defs"][f"mesh_{kind}"]["properties"]
        sig = {n: p for n, p in inspect.signature(fn).parameters.items()
               if not (kind == "gltf" and n == "root")}       # root: the scene's folder, not a field
        assert set(props) - {"kind"} == set(sig), kind
        for name, p in sig.items():
            if "default" in props[name]:
                d = props[name]["default"]
                assert (tuple(d) if isinstance(d, list) else d) == p.default, (kind, name)


def test_valid_scene_loads(tmp_path):
    s = load_scene(write(tmp_path, BASE))
    assert (s.name, s.width, s.height, s.frames, s.aspect) == ("t", 64, 48, 3, 64 / 48)
    assert s.background == (0.5, 0.7, 0.9)
    assert [o.name for o in s.objects] == ["ball", "floor"]
    assert s.object("floor").technique == "mirror"
    assert s.objects[0].mesh.kwargs == {"radius": 1.0, "segments": 16, "rings": 8}
    assert s.object("floor").mesh.kwargs == {"size": (10.0, 10.0), "subdivisions": 1}
    assert s.mesh("ball").vertex_count == 17 * 9
    assert s.lights[0].kind == "directional"
    np.testing.assert_allclose(np.linalg.norm(s.lights[0].to_light), 1.0)
    assert s.lights[0].to_light[1] > 0
    np.testing.assert_array_equal(s.ramps["two_tone"].rgba8()[0, :, 0], [102, 102, 255, 255])
    assert s.ramps["two_tone"].rgba8().shape == (1, 4, 4)
    assert s.textures["streaks"].generate == "streaks"
    assert s.textures["streaks"].params == {"count": 5, "seed": 3}
    lo, hi = s.world_bounds("floor", 0)
    np.testing.assert_allclose(lo, [-5, -1, -5])
    np.testing.assert_allclose(hi, [5, -1, 5])


def test_defaults_and_name_from_file(tmp_path):
    d = {"size": [8, 8], "camera": {"keys": [{"frame": 0, "position": [0, 0, 3], "target": [0, 0, 0]}]},
         "objects": [{"name": "a", "mesh": {"kind": "torus"}, "technique": "toon"}]}
    s = load_scene(write(tmp_path, d, "my-scene.toml"))
    assert s.name == "my-scene" and s.frames == 1 and s.background == (0.0, 0.0, 0.0)
    assert s.lights == () and s.ramps == {} and s.textures == {}
    assert (s.camera.fov_y_deg, s.camera.near, s.camera.far) == (45.0, 0.1, 100.0)
    assert s.camera.keys[0].up == (0.0, 1.0, 0.0)
    o = s.objects[0]
    assert o.mesh.kwargs == {"radius": 1.0, "tube": 0.25, "segments": 48, "sides": 16}
    assert o.params == {} and o.keys == ()
    np.testing.assert_array_equal(s.model("a", 0), np.eye(4))


def test_docs_example_loads():
    text = (ROOT / "docs" / "scenes.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```toml\n(.*?)```", text, re.S)
    assert blocks, "docs/scenes.md has no ```toml example"
    s = parse_scene(blocks[0], ROOT / "harness" / "scenes" / "example.toml")
    assert s.frames >= 1 and len(s.objects) >= 3
    refs = {(r.object, r.kind, r.name) for r in s.resource_refs()}
    assert refs, "the docs example should show ramp / texture references"


# Each case: a change to BASE (or raw text) and the exact message lines after the file name.
ERROR_CASES = {
    "wrong type": (lambda d: d.update(frames="3"), [": frames: expected integer, got string '3'"]),
    "float for an integer": (lambda d: d.update(frames=3.0), [": frames: expected integer, got float 3.0"]),
    "wrong type in array": (lambda d: d["objects"][0]["mesh"].update(radius="big"),
                            [": objects[0].mesh.radius: expected number, got string 'big'"]),
    "table instead of value": (lambda d: d.update(size={"w": 1}), [": size: expected array, got table {w}"]),
    "unknown key": (lambda d: d["objects"][1].update(colour=[1, 0, 0]),
                    [": objects[1].colour: unknown key; allowed keys: name, mesh, transform, technique, params, keys"]),
    "unknown top-level key": (lambda d: d.update(frame=3),
                              [": frame: unknown key; allowed keys: name, size, frames, background, outline_color, camera, "
                               "lights, ramps, textures, objects"]),
    "unknown mesh parameter": (lambda d: d["objects"][0]["mesh"].update(radus=2),
                               [": objects[0].mesh.radus: unknown key; allowed keys: kind, radius, segments, rings"]),
    "missing required": (lambda d: d["objects"][0].pop("technique"),
                         [": objects[0].technique: required key is missing"]),
    "missing camera": (lambda d: d.pop("camera"), [": camera: required key is missing"]),
    "missing gltf path": (lambda d: d["objects"][0].update(mesh={"kind": "gltf"}),
                          [": objects[0].mesh.path: required key is missing"]),
    "bad enum": (lambda d: d["objects"][2 - 2]["mesh"].update(kind="cube"),
                 [": objects[0].mesh.kind: 'cube' is not one of "
                  "['plane', 'box', 'sphere', 'torus', 'cylinder', 'gltf']"]),
    "bad light kind": (lambda d: d["lights"][0].update(kind="point"),
                       [": lights[0].kind: 'point' is not one of ['directional']"]),
    "wrong array length": (lambda d: d.update(size=[320]), [": size: expected exactly 2 items, got 1"]),
    "too few ramp values": (lambda d: d["ramps"]["two_tone"].update(values=[1.0]),
                            [": ramps.two_tone.values: expected at least 2 items, got 1"]),
    "ramp value out of range": (lambda d: d["ramps"]["two_tone"].update(values=[0.0, 1.5]),
                                [": ramps.two_tone.values[1]: 1.5 is greater than the maximum of 1"]),
    "ramp rgb entry too short": (lambda d: d["ramps"]["two_tone"].update(values=[0.0, [1.0, 0.5]]),
                                 [": ramps.two_tone.values[1]: expected exactly 3 items, got 2"]),
    "no objects": (lambda d: d.update(objects=[]), [": objects: expected at least 1 item, got 0"]),
    "bad resource name": (lambda d: d["ramps"].update({"my ramp": {"values": [0, 1]}}),
                          [": ramps: 'my ramp' is not a valid name: use letters, digits, '_' and '-', "
                           "starting with a letter or '_'"]),
    "texture with generate and image": (lambda d: d["textures"]["streaks"].update(image="a.png"),
                                        [": textures.streaks: give exactly one of 'generate' (a generator "
                                         "name, with optional 'params') or 'image' (a file path)"]),
    "texture with params but image": (lambda d: d["textures"].update(t2={"image": "a.png", "params": {}}),
                                      [": textures.t2: 'params' belongs with 'generate' (image textures take "
                                       "no params)"]),
    "object key without channels": (lambda d: d["objects"][0].update(keys=[{"frame": 0}]),
                                    [": objects[0].keys[0]: a key needs at least one of translate, rotate_deg, "
                                     "scale besides frame"]),
    "negative fov": (lambda d: d["camera"].update(fov_y_deg=-1),
                     [": camera.fov_y_deg: -1 is less than the minimum of 0.01"]),
    # checks beyond the schema
    "missing image file": (lambda d: d["textures"].update(pic={"image": "assets/nope.png"}),
                           None),
    "duplicate object names": (lambda d: d["objects"][1].update(name="ball"),
                               [": objects[1].name: 'ball' is already the name of objects[0]"]),
    "ramp and texture share a name": (lambda d: d["textures"].update(two_tone={"generate": "x"}),
                                      [": textures.two_tone: 'two_tone' is also the name of a ramp; ramps and "
                                       "textures share one namespace"]),
    "far before near": (lambda d: d["camera"].update(near=5.0, far=1.0),
                        [": camera.far: 1.0 must be greater than camera.near (5.0)"]),
    "camera keys out of order": (lambda d: d["camera"]["keys"].append(
        {"frame": 0, "position": [1, 1, 1], "target": [0, 0, 0]}),
        [": camera.keys[1].frame: 0 must be greater than the previous key's frame (0); keys go in increasing "
         "frame order"]),
    "camera looks at itself": (lambda d: d["camera"]["keys"][0].update(target=[0.0, 2.0, 6.0]),
                               [": camera.keys[0]: camera position and target are the same point"]),
    "camera up along view": (lambda d: d["camera"]["keys"][0].update(position=[0, 5, 0], up=[0, 1, 0]),
                             [": camera.keys[0]: camera up vector is parallel to the view direction"]),
    "camera degenerate between keys": (lambda d: d["camera"].update(keys=[
        {"frame": 0, "position": [0, 0, 5], "target": [0, 0, 0]},
        {"frame": 2, "position": [0, 0, -5], "target": [0, 0, 0]}]),
        [": camera.keys (frame 1, between two keys): camera position and target are the same point"]),
    "zero light direction": (lambda d: d["lights"][0].update(direction=[0, 0, 0]),
                             [": lights[0].direction: must not be the zero vector"]),
    "zero scale": (lambda d: d["objects"][1]["transform"].update(scale=[1, 0, 1]),
                   [": objects[1].transform.scale: a scale component is 0, which makes the model matrix "
                    "singular"]),
    "scale through zero in keys": (lambda d: d["objects"][0].update(keys=[{"frame": 0, "scale": 1.0},
                                                                         {"frame": 2, "scale": -1.0}]),
                                   [": objects[0].keys (frame 1): a scale component is 0, which makes the model "
                                    "matrix singular"]),
    "transform channel also keyed": (lambda d: d["objects"][1].update(keys=[{"frame": 0, "translate": [0, 0, 0]}]),
                                     [": objects[1].transform.translate: is also set by objects[1].keys, which "
                                      "replace it; give it in the keys only"]),
    "object keys out of order": (lambda d: d["objects"][0].update(keys=[{"frame": 2, "translate": [0, 0, 0]},
                                                                       {"frame": 1, "translate": [1, 0, 0]}]),
                                 [": objects[0].keys[1].frame: 1 must be greater than the previous key's frame "
                                  "(2); keys go in increasing frame order"]),
    "torus tube too thick": (lambda d: d["objects"][0].update(mesh={"kind": "torus", "radius": 1.0, "tube": 2.0}),
                             [": objects[0].mesh: torus: tube (2.0) must be smaller than radius (1.0)"]),
    "missing gltf file": (lambda d: d["objects"][0].update(mesh={"kind": "gltf", "path": "nope.glb"}), None),
}


@pytest.mark.parametrize("case", list(ERROR_CASES))
def test_error_messages(tmp_path, case):
    change, expected = ERROR_CASES[case]
    got = errors_of(tmp_path, mutated(change))
    if expected is not None:
        assert got == expected
    elif case == "missing image file":
        assert got == [f": textures.pic.image: file 'assets/nope.png' not found (looked for "
                       f"{(tmp_path / 'assets' / 'nope.png').resolve()})"]
    else:
        assert got == [f": objects[0].mesh.path: file 'nope.glb' not found (looked for "
                       f"{(tmp_path / 'nope.glb').resolve()})"]


def test_existing_image_is_accepted(tmp_path):
    (tmp_path / "assets").mkdir()
    (tmp_path / "assets" / "s.png").write_bytes(b"\x89PNG")
    s = load_scene(write(tmp_path, mutated(lambda d: d["textures"].update(pic={"image": "assets/s.png"}))))
    assert s.textures["pic"].image == (tmp_path / "assets" / "s.png").resolve()
    assert s.textures["pic"].generate is None and s.textures["pic"].params == {}


def test_several_errors_reported_together(tmp_path):
    def change(d):
        d["frames"] = 0
        d["objects"][0]["mesh"]["kind"] = "cube"
        d["objects"][1]["oops"] = 1
    got = errors_of(tmp_path, mutated(change))
    assert len(got) == 3
    assert ": frames: 0 is less than the minimum of 1" in got
    assert any(g.startswith(": objects[0].mesh.kind: 'cube'") for g in got)
    assert any(g.startswith(": objects[1].oops: unknown key") for g in got)


def test_toml_syntax_error_names_line(tmp_path):
    text = 'name = "t"\nsize = [64, 48]\nframes = 3\nbackground = [0.5 0.7]\n'
    got = errors_of(tmp_path, text)
    assert len(got) == 1
    assert re.fullmatch(r":4:\d+: TOML syntax error: .+", got[0]), got


def test_toml_duplicate_key_is_syntax_error(tmp_path):
    got = errors_of(tmp_path, 'frames = 1\nframes = 2\n')
    assert re.fullmatch(r":2:\d+: TOML syntax error: .+", got[0]), got


def test_missing_and_non_utf8_files(tmp_path):
    with pytest.raises(SceneError, match=r"nope\.toml: cannot read: "):
        load_scene(tmp_path / "nope.toml")
    p = tmp_path / "bad.toml"
    p.write_bytes(b'name = "\xff"\n')
    with pytest.raises(SceneError, match=r"bad\.toml: not UTF-8 text"):
        load_scene(p)


def _leaf_paths(v, path=()):
    yield path
    if isinstance(v, dict):
        for k, x in v.items():
            yield from _leaf_paths(x, path + (k,))
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from _leaf_paths(x, path + (i,))


def test_no_traceback_for_any_wrong_value(tmp_path):
    """Every value of the base scene replaced by values of every other type: the loader
    either accepts it or raises SceneError with file-and-field lines, never anything else."""
    wrong = ["x", 0, -1, 2.5, True, [], [1, 2, 3], {}, {"k": 1}]
    p = tmp_path / "x.toml"
    count = 0
    for path in _leaf_paths(BASE):
        if not path:
            continue
        for w in wrong:
            d = copy.deepcopy(BASE)
            parent = d
            for k in path[:-1]:
                parent = parent[k]
            parent[path[-1]] = copy.deepcopy(w)
            p.write_text(to_toml(d), encoding="utf-8")
            try:
                load_scene(p)
            except SceneError as e:
                assert e.errors and all(line.startswith(f"{p}: ") for line in e.errors), e.errors
            count += 1
    assert count > 300


def test_resource_refs(tmp_path):
    d = mutated(lambda d: d["objects"][0]["params"].update(
        layers=[{"tex": "streaks"}, {"tex": "two_tone"}], mode="two_tone_not"))
    s = load_scene(write(tmp_path, d))
    refs = [(r.object, r.param, r.kind, r.name) for r in s.resource_refs()]
    assert refs == [("ball", "ramp", "ramp", "two_tone"),
                    ("ball", "layers[0].tex", "texture", "streaks"),
                    ("ball", "layers[1].tex", "ramp", "two_tone"),
                    ("floor", "highlight", "texture", "streaks")]
    assert [r.name for r in s.resource_refs("floor")] == ["streaks"]


# ------------------------------------------------------------------------- animation

def test_camera_interpolation(tmp_path):
    d = mutated(lambda d: d.update(frames=9, camera={"keys": [
        {"frame": 2, "position": [0, 0, 5], "target": [0, 0, 0]},
        {"frame": 4, "position": [4, 0, 5], "target": [0, 2, 0], "up": [0, 1, 0]},
        {"frame": 8, "position": [4, 4, 5], "target": [0, 2, 0], "up": [1, 1, 0]}]}))
    s = load_scene(write(tmp_path, d))
    p = lambda f: s.camera_pose(f).position  # noqa: E731
    np.testing.assert_array_equal(p(0), [0, 0, 5])         # hold before the first key
    np.testing.assert_array_equal(p(2), [0, 0, 5])
    np.testing.assert_allclose(p(3), [2, 0, 5])
    np.testing.assert_array_equal(p(4), [4, 0, 5])
    np.testing.assert_allclose(p(5), [4, 1, 5])
    np.testing.assert_allclose(p(7), [4, 3, 5])
    np.testing.assert_array_equal(p(8), [4, 4, 5])
    np.testing.assert_array_equal(p(100), [4, 4, 5])       # hold after the last key
    np.testing.assert_allclose(s.camera_pose(3).target, [0, 1, 0])
    np.testing.assert_allclose(s.camera_pose(6).up, [0.5, 1, 0])
    # the view matrix puts the camera at the origin and the target on -z
    for f in range(9):
        pose, v = s.camera_pose(f), s.view(f)
        np.testing.assert_allclose(xform.transform_points(v, [pose.position])[0], 0, atol=1e-12)
        t = xform.transform_points(v, [pose.target])[0]
        np.testing.assert_allclose(t[:2], 0, atol=1e-12)
        assert t[2] < 0
        np.testing.assert_allclose(np.linalg.norm(pose.forward), 1.0)


def test_object_keys_per_channel(tmp_path):
    def change(d):
        d["frames"] = 5
        d["objects"][0]["transform"] = {"scale": 2.0}
        d["objects"][0]["keys"] = [{"frame": 0, "translate": [0, 0, 0]},
                                   {"frame": 2, "rotate_deg": [0, 0, 0]},
                                   {"frame": 4, "translate": [4, 0, 0], "rotate_deg": [0, 180, 0]}]
    s = load_scene(write(tmp_path, mutated(change)))
    o = s.object("ball")
    assert o.animated and not s.object("floor").animated
    t1, t3 = o.transform_at(1), o.transform_at(3)
    assert t1.translate == (1.0, 0.0, 0.0) and t1.rotate_deg == (0.0, 0.0, 0.0) and t1.scale == (2.0, 2.0, 2.0)
    assert t3.translate == (3.0, 0.0, 0.0) and t3.rotate_deg == (0.0, 90.0, 0.0)
    np.testing.assert_allclose(s.model("ball", 3), xform.model_matrix((3, 0, 0), (0, 90, 0), 2.0))
    np.testing.assert_allclose(s.normal_matrix(0, 3)[:3, :3], np.linalg.inv(s.model(0, 3)[:3, :3]).T)


# ----------------------------------------------------------------------------- xform

def test_perspective_vulkan_depth_and_y():
    near, far = 0.5, 50.0
    p = xform.perspective(60.0, 2.0, near, far)
    ndc = xform.transform_points(p, [[0, 0, -near], [0, 0, -far], [0, 0, -5.0]])
    np.testing.assert_allclose(ndc[:, 2], [0.0, 1.0, ndc[2, 2]], atol=1e-12)
    assert 0 < ndc[2, 2] < 1
    # a point at the top edge of the frustum lands at y = -1 (Vulkan: the top row)
    h = 5.0 * math.tan(math.radians(30.0))
    top = xform.transform_points(p, [[0, h, -5.0], [2 * h, 0, -5.0]])
    np.testing.assert_allclose(top[0, :2], [0, -1], atol=1e-12)
    np.testing.assert_allclose(top[1, :2], [1, 0], atol=1e-12)   # x right, aspect 2
    with pytest.raises(ValueError):
        xform.perspective(45, 1, 1.0, 1.0)


def test_model_matrix_order():
    m = xform.model_matrix((1, 2, 3), (0, 90, 0), (2, 1, 1))
    np.testing.assert_allclose(xform.transform_points(m, [[1, 0, 0]])[0], [1, 2, 1], atol=1e-12)
    # X first, then Y: (0,1,0) -X90-> (0,0,1) -Y90-> (1,0,0)
    r = xform.rotate_euler_deg((90, 90, 0))
    np.testing.assert_allclose((r @ [0, 1, 0, 1])[:3], [1, 0, 0], atol=1e-12)
    # a plane rotated by X 90 faces +z (a wall mirror facing the default camera), exactly
    np.testing.assert_array_equal(xform.rotate_x(90)[:3, :3] @ [0, 1, 0], [0, 0, 1])
    np.testing.assert_array_equal(xform.scale(3.0), np.diag([3.0, 3.0, 3.0, 1.0]))


def test_reflection_matrix():
    r = xform.reflection((0, 1, 0), (0, 1, 0))           # the plane y = 1
    np.testing.assert_allclose(xform.transform_points(r, [[2, 3, 4]])[0], [2, -1, 4])
    np.testing.assert_allclose(r @ r, np.eye(4), atol=1e-12)
    rng = np.random.default_rng(1)
    for _ in range(20):
        n, q, p = rng.normal(size=3), rng.normal(size=3), rng.normal(size=3)
        r = xform.reflection(n, q)
        np.testing.assert_allclose(r @ r, np.eye(4), atol=1e-12)
        assert np.linalg.det(r) == pytest.approx(-1.0)
        m = xform.transform_points(r, [p])[0]
        nu = n / np.linalg.norm(n)
        np.testing.assert_allclose(np.cross(m - p, nu), 0, atol=1e-12)   # moved along the normal
        assert (0.5 * (m + p) - q) @ nu == pytest.approx(0.0, abs=1e-12)  # midpoint on the plane
        np.testing.assert_allclose(xform.reflection(xform.plane(n, q)), r)


def test_transform_plane_and_normal_matrix():
    m = xform.model_matrix((0, 1, -3), (90, 0, 0), (4, 1, 2))     # a wall mirror
    pl = xform.transform_plane(m)
    np.testing.assert_allclose(pl, [0, 0, 1, 3], atol=1e-12)        # z = -3, facing +z
    # normals stay perpendicular to surfaces under non-uniform scale
    m = xform.model_matrix((0, 0, 0), (10, 20, 30), (3, 1, 0.5))
    tangent, normal = np.array([1.0, 1.0, 0.0]), np.array([1.0, -1.0, 0.0])
    t2 = m[:3, :3] @ tangent
    n2 = (xform.normal_matrix(m) @ [*normal, 0])[:3]
    assert t2 @ n2 == pytest.approx(0.0, abs=1e-12)
    assert xform.normal_matrix(m).shape == (4, 4)
    np.testing.assert_array_equal(xform.normal_matrix(m)[3], [0, 0, 0, 1])


def test_look_at_and_degenerate():
    v = xform.look_at((0, 0, 5), (0, 0, 0))
    np.testing.assert_allclose(v, xform.translate((0, 0, -5)), atol=1e-12)
    with pytest.raises(ValueError, match="same point"):
        xform.look_at((1, 1, 1), (1, 1, 1))
    with pytest.raises(ValueError, match="parallel"):
        xform.look_at((0, 5, 0), (0, 0, 0), (0, 1, 0))


def test_oblique_near_plane():
    p = xform.perspective(50.0, 1.5, 0.1, 100.0)
    n = np.array([0.3, 0.2, -1.0])
    n /= np.linalg.norm(n)
    c = np.array([*n, -2.0])                       # n . x - 2 = 0, camera on the negative side
    po = xform.oblique_near_plane(p, c)
    rng = np.random.default_rng(7)
    for _ in range(20):
        on = n * 2.0 + np.cross(n, rng.normal(size=3))          # points on the clip plane
        assert xform.transform_points(po, [on])[0, 2] == pytest.approx(0.0, abs=1e-9)
    behind = xform.transform_points(po, [n * 1.0])[0, 2]
    front = xform.transform_points(po, [n * 4.0])[0, 2]
    assert behind < 0 < front
    np.testing.assert_array_equal(po[[0, 1, 3]], p[[0, 1, 3]])   # only the depth row changes


def test_mat4_bytes_column_major():
    b = xform.mat4_bytes(xform.translate((1, 2, 3)))
    assert len(b) == 64
    assert struct.unpack("<16f", b)[12:15] == (1.0, 2.0, 3.0)


# ---------------------------------------------------------------------------- meshes

MESH_CASES = [
    ("plane", {}), ("plane", {"size": (2.0, 3.0), "subdivisions": 4}),
    ("box", {}), ("box", {"size": (1.0, 2.0, 3.0)}),
    ("sphere", {}), ("sphere", {"radius": 2.0, "segments": 3, "rings": 2}),
    ("sphere", {"radius": 0.5, "segments": 7, "rings": 5}),
    ("torus", {}), ("torus", {"radius": 2.0, "tube": 0.5, "segments": 5, "sides": 3}),
    ("cylinder", {}), ("cylinder", {"radius": 1.0, "height": 3.0, "segments": 5, "caps": False}),
]


def check_mesh(m: meshes.Mesh):
    assert m.vertices.dtype == np.float32 and m.vertices.shape[1] == 8 and m.vertices.flags.c_contiguous
    assert m.indices.dtype == np.uint32 and m.indices.ndim == 1 and len(m.indices) % 3 == 0
    assert len(m.vertex_bytes()) == 32 * m.vertex_count and len(m.index_bytes()) == 4 * m.index_count
    assert int(m.indices.max()) < m.vertex_count
    pos, nrm = m.positions.astype(np.float64), m.normals.astype(np.float64)
    np.testing.assert_allclose(np.linalg.norm(nrm, axis=1), 1.0, atol=1e-6)
    tri = m.indices.reshape(-1, 3)
    e = np.cross(pos[tri[:, 1]] - pos[tri[:, 0]], pos[tri[:, 2]] - pos[tri[:, 0]])
    area = np.linalg.norm(e, axis=1)
    assert (area > 1e-9).all(), "degenerate triangles"
    avg = nrm[tri].sum(axis=1)
    cos = (e * avg).sum(axis=1) / (area * np.linalg.norm(avg, axis=1))
    assert (cos > 0.5).all(), f"{(cos <= 0.5).sum()} triangles wound against their normals"
    np.testing.assert_array_equal(m.bounds_min, pos.min(axis=0))
    np.testing.assert_array_equal(m.bounds_max, pos.max(axis=0))


@pytest.mark.parametrize("kind,params", MESH_CASES)
def test_procedural_mesh_invariants(kind, params):
    m = meshes.build(kind, **params)
    check_mesh(m)
    again = meshes.build(kind, **params)
    assert m.vertex_bytes() == again.vertex_bytes() and m.index_bytes() == again.index_bytes()
    if kind != "plane":          # closed and star-shaped about the origin: normals point outwards
        pos, nrm = m.positions.astype(np.float64), m.normals.astype(np.float64)
        if kind == "torus":
            ring = pos.copy()
            ring[:, 1] = 0
            ring = ring / np.linalg.norm(ring, axis=1, keepdims=True) * params.get("radius", 1.0)
            assert ((pos - ring) * nrm).sum(axis=1).min() > 0
        else:
            assert ((pos * nrm).sum(axis=1) > 0).all()
    else:
        np.testing.assert_array_equal(m.normals, np.tile([0, 1, 0], (m.vertex_count, 1)))


def test_mesh_counts_and_bounds():
    b = meshes.box((1, 2, 3))
    assert (b.vertex_count, b.index_count) == (24, 36)
    np.testing.assert_array_equal(b.bounds_min, [-0.5, -1, -1.5])
    np.testing.assert_array_equal(b.extent, [1, 2, 3])
    p = meshes.plane((2, 3), 4)
    assert (p.vertex_count, p.index_count) == (25, 4 * 4 * 6)
    np.testing.assert_array_equal(p.uvs.min(axis=0), [0, 0])
    np.testing.assert_array_equal(p.uvs.max(axis=0), [1, 1])
    corner = np.argmin(p.positions[:, 0] + p.positions[:, 2])           # (-w/2, 0, -d/2)
    np.testing.assert_array_equal(p.uvs[corner], [0, 0])
    s = meshes.sphere(2.0, 8, 4)
    assert s.vertex_count == 9 * 5 and s.index_count == 6 * 8 * (4 - 1)
    np.testing.assert_allclose(s.bounds_max, [2, 2, 2], atol=1e-6)
    # the seam column repeats the first exactly (watertight along u = 0 / 1)
    grid = s.positions.reshape(5, 9, 3)
    np.testing.assert_array_equal(grid[:, 0], grid[:, -1])
    t = meshes.torus(1.0, 0.25, 8, 8)
    np.testing.assert_allclose(t.bounds_max, [1.25, 0.25, 1.25], atol=1e-6)
    c = meshes.cylinder(0.5, 2.0, 8)
    assert c.vertex_count == 2 * 9 + 2 * 9 and c.index_count == 8 * 6 + 2 * 8 * 3
    assert meshes.VERTEX_LAYOUT["stride"] == meshes.STRIDE == 32


def test_mesh_bad_parameters():
    with pytest.raises(meshes.MeshError, match="sphere"):
        meshes.sphere(segments=2)
    with pytest.raises(meshes.MeshError, match="unknown mesh kind 'cube'"):
        meshes.build("cube")


# ------------------------------------------------------------------------------ glTF

def load_fixture_module():
    spec = importlib.util.spec_from_file_location("make_fixtures", FIXTURES / "make_fixtures.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_fixtures_are_up_to_date():
    for name, data in load_fixture_module().fixtures().items():
        assert (FIXTURES / name).read_bytes() == data, f"run tests/fixtures/gltf/make_fixtures.py ({name})"


def test_gltf_embedded_tetrahedron_flat_normals():
    m = meshes.load_gltf(FIXTURES / "tetrahedron.gltf")
    check_mesh(m)
    assert (m.vertex_count, m.index_count) == (12, 12)           # unindexed for flat normals
    np.testing.assert_array_equal(m.uvs, 0)
    np.testing.assert_array_equal(m.bounds_min, [-1, -1, -1])
    np.testing.assert_array_equal(m.bounds_max, [1, 1, 1])
    tri = m.normals.reshape(4, 3, 3)
    assert (tri == tri[:, :1]).all()                             # one normal per face
    centres = m.positions.reshape(4, 3, 3).mean(axis=1)
    assert ((centres * tri[:, 0]).sum(axis=1) > 0).all()         # pointing outwards
    assert meshes.load_gltf(FIXTURES / "tetrahedron.gltf", "tetra").vertex_bytes() == m.vertex_bytes()


def test_glb_two_primitives_merged():
    m = meshes.load_gltf(FIXTURES / "panels.glb")
    check_mesh(m)
    assert (m.vertex_count, m.index_count) == (7, 9)
    np.testing.assert_array_equal(m.indices, [0, 1, 2, 0, 2, 3, 4, 5, 6])
    np.testing.assert_array_equal(m.positions[4:], [[2, 0, 1], [3, 0, 1], [2, 1, 1]])   # interleaved view
    np.testing.assert_array_equal(m.normals, np.tile([0, 0, 1], (7, 1)))
    np.testing.assert_array_equal(m.uvs[:4], [[0, 1], [1, 1], [1, 0], [0, 0]])
    np.testing.assert_array_equal(m.uvs[4:], [[0, 1], [1, 1], [0, 0]])                  # normalized ushort
    np.testing.assert_array_equal(m.bounds_max, [3, 1, 1])


def test_gltf_errors():
    with pytest.raises(meshes.MeshError, match=r"panels\.glb: mesh 1 primitive 0: mode 1 \(LINES\) is not supported"):
        meshes.load_gltf(FIXTURES / "panels.glb", 1)
    with pytest.raises(meshes.MeshError, match=r"panels\.glb: mesh 2 does not exist \(the file has 2 meshes\)"):
        meshes.load_gltf(FIXTURES / "panels.glb", 2)
    with pytest.raises(meshes.MeshError, match=r"no mesh named 'car' \(the file has: 'panels', 'wire'\)"):
        meshes.load_gltf(FIXTURES / "panels.glb", "car")


def _write_doc(tmp_path, doc, name="m.gltf"):
    p = tmp_path / name
    p.write_text(json.dumps(doc))
    return p


def test_gltf_external_buffer_and_corrupt_files(tmp_path):
    mod = load_fixture_module()
    doc, buf = mod.tetrahedron_doc(uri="tetra%20data.bin")
    (tmp_path / "tetra data.bin").write_bytes(buf)
    m = meshes.load_gltf(_write_doc(tmp_path, doc))
    assert m.vertex_bytes() == meshes.load_gltf(FIXTURES / "tetrahedron.gltf").vertex_bytes()

    def fails(d, pattern, name="m.gltf"):
        with pytest.raises(meshes.MeshError, match=pattern):
            meshes.load_gltf(_write_doc(tmp_path, d, name))

    d = copy.deepcopy(doc)
    d["buffers"][0]["uri"] = "missing.bin"
    fails(d, r"m\.gltf: buffers\[0\]: cannot read 'missing\.bin'")
    d = copy.deepcopy(doc)
    d["accessors"][1]["count"] = 13
    fails(d, r"m\.gltf: mesh 0 primitive 0 indices \(accessor 1\): reads past the end of bufferView 1")
    d = copy.deepcopy(doc)
    d["accessors"][0]["count"] = 3
    fails(d, r"m\.gltf: mesh 0 primitive 0: index 3 is out of range \(3 vertices\)")
    d = copy.deepcopy(doc)
    d["accessors"][0]["componentType"] = 5123
    fails(d, r"POSITION \(accessor 0\): componentType 5123 \(UNSIGNED_SHORT\), expected FLOAT")
    d = copy.deepcopy(doc)
    d["asset"]["version"] = "1.0"
    fails(d, r"asset\.version is '1\.0'; only glTF 2\.x is supported")
    d = copy.deepcopy(doc)
    d["extensionsRequired"] = ["KHR_draco_mesh_compression"]
    fails(d, r"requires extension\(s\) KHR_draco_mesh_compression")
    d = copy.deepcopy(doc)
    d["meshes"][0]["primitives"][0]["attributes"] = {}
    fails(d, r"mesh 0 primitive 0: has no POSITION attribute")
    d = copy.deepcopy(doc)
    del d["meshes"][0]["primitives"][0]["indices"]
    d["accessors"][0]["count"] = 4
    fails(d, r"mesh 0 primitive 0: 4 vertices is not a multiple of 3")
    (tmp_path / "junk.gltf").write_text("{ not json")
    with pytest.raises(meshes.MeshError, match=r"junk\.gltf: not a glTF file"):
        meshes.load_gltf(tmp_path / "junk.gltf")
    (tmp_path / "short.glb").write_bytes((FIXTURES / "panels.glb").read_bytes()[:100])
    with pytest.raises(meshes.MeshError, match=r"short\.glb: \.glb header says \d+ bytes but the file has 100"):
        meshes.load_gltf(tmp_path / "short.glb")
    with pytest.raises(meshes.MeshError, match=r"nothing\.glb: cannot read"):
        meshes.load_gltf(tmp_path / "nothing.glb")


def test_gltf_sparse_accessor(tmp_path):
    """A sparse POSITION accessor with no bufferView: zeros, with two vertices replaced."""
    mod = load_fixture_module()
    doc, buf = mod.tetrahedron_doc()
    extra = struct.pack("<2H", 1, 3) + struct.pack("<6f", 1, 0, 0, 0, 0, 1)
    full = buf + extra
    doc["buffers"][0] = {"byteLength": len(full), "uri": "data:application/gltf-buffer;base64,"
                         + base64.b64encode(full).decode()}
    doc["bufferViews"] += [{"buffer": 0, "byteOffset": len(buf), "byteLength": 4},
                           {"buffer": 0, "byteOffset": len(buf) + 4, "byteLength": 24}]
    doc["accessors"][0] = {"componentType": 5126, "count": 4, "type": "VEC3",
                           "sparse": {"count": 2, "indices": {"bufferView": 2, "componentType": 5123},
                                      "values": {"bufferView": 3}}}
    m = meshes.load_gltf(_write_doc(tmp_path, doc))
    assert sorted(map(tuple, np.unique(m.positions, axis=0))) == [(0, 0, 0), (0, 0, 1), (1, 0, 0)]


def test_scene_with_gltf_meshes(tmp_path):
    (tmp_path / "assets").mkdir()
    for f in ("tetrahedron.gltf", "panels.glb"):
        (tmp_path / "assets" / f).write_bytes((FIXTURES / f).read_bytes())

    def change(d):
        d["objects"][0]["mesh"] = {"kind": "gltf", "path": "assets/tetrahedron.gltf"}
        d["objects"][1]["mesh"] = {"kind": "gltf", "path": "assets/panels.glb", "mesh": "panels"}
    s = load_scene(write(tmp_path, mutated(change)))
    assert s.mesh("ball").vertex_count == 12 and s.mesh("floor").vertex_count == 7
    assert s.objects[0].mesh.kwargs == {"path": (tmp_path / "assets" / "tetrahedron.gltf").resolve(), "mesh": 0}
    got = errors_of(tmp_path, mutated(lambda d: d["objects"][1].update(
        mesh={"kind": "gltf", "path": "assets/panels.glb", "mesh": 1})))
    assert got == [f": objects[1].mesh: {(tmp_path / 'assets' / 'panels.glb').resolve()}: mesh 1 primitive 0: "
                   "mode 1 (LINES) is not supported; only TRIANGLES (4)"]
