"""The Vulkan executor (harness/toonflect_harness/exec_vulkan.py) on real FrameScripts.

Every script runs twice: with validation (which must report nothing: no API misuse, no
synchronisation hazard, no leak) and without (which must give the same images). Expected
images are computed exactly: every quad edge lies on a pixel boundary, and every colour is
k/255 or blends to an exact k/255.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "harness"))

from toonflect_harness import exec_vulkan  # noqa: E402
from toonflect_harness.result import ExecutorError  # noqa: E402

FIXTURES = Path(__file__).parent / "fixtures" / "vulkan"
W, H = 64, 48

ok, why = exec_vulkan.available()
pytestmark = pytest.mark.skipif(not ok, reason=why)


@pytest.fixture(autouse=True)
def no_layer_output(capfd):
    """The validation layer prints to stdout what reaches no messenger: none may appear."""
    yield
    out, err = capfd.readouterr()
    for text in (out, err):
        assert "Validation" not in text and "VUID" not in text, text


# ---------------------------------------------------------------------------------------------
# Helpers: SPIR-V, script directories, exact expected images
# ---------------------------------------------------------------------------------------------
@pytest.fixture(scope="session")
def spirv(tmp_path_factory):
    """Every fixture shader compiled once: name ("quad.vert") -> absolute .spv path."""
    if shutil.which("glslangValidator") is None:
        pytest.skip("glslangValidator is not installed")
    out = tmp_path_factory.mktemp("spirv")
    paths = {}
    for src in sorted(FIXTURES.iterdir()):
        if src.suffix not in (".vert", ".frag", ".comp"):
            continue
        dst = out / (src.name + ".spv")
        proc = subprocess.run(["glslangValidator", "-V", "--target-env", "vulkan1.1",
                               str(src), "-o", str(dst)], capture_output=True, text=True)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        paths[src.name] = str(dst)
    return paths


def modules(spirv, *names):
    stage = {".vert": "vertex", ".frag": "fragment", ".comp": "compute"}
    return {n: {"stage": stage[Path(n).suffix], "spirv": {"path": spirv[n], "entry": "main"}}
            for n in names}


def write_script(tmp_path: Path, script: dict, blobs: dict) -> Path:
    (tmp_path / "blobs").mkdir(exist_ok=True)
    for rel, data in blobs.items():
        (tmp_path / rel).write_bytes(data if isinstance(data, bytes) else data.tobytes())
    (tmp_path / "frame.json").write_text(json.dumps({"version": 1, "width": W, "height": H,
                                                     **script}, indent=1))
    return tmp_path


def run(script_dir: Path):
    """Execute with validation (no message allowed) and without (same images, same
    readbacks); one image and one readback dict per frame of the script."""
    checked = exec_vulkan.execute(script_dir, validation=True)
    assert checked.validation_messages == [], "\n".join(checked.validation_messages)
    plain = exec_vulkan.execute(script_dir)
    assert plain.validation_messages == []
    frames = len(json.loads((script_dir / "frame.json").read_text())["frames"])
    assert len(plain.images) == len(checked.images) == frames
    assert len(plain.readbacks) == len(checked.readbacks) == frames
    for a, b in zip(plain.images, checked.images):
        assert np.array_equal(a, b), "validation on/off gave different images"
    for a, b in zip(plain.readbacks, checked.readbacks):
        assert a.keys() == b.keys() and all(np.array_equal(a[k], b[k]) for k in a), \
            "validation on/off gave different readbacks"
    return plain


def edit(script_dir: Path, fn) -> Path:
    """Apply fn to the script's frame.json in place."""
    script = json.loads((script_dir / "frame.json").read_text())
    fn(script)
    (script_dir / "frame.json").write_text(json.dumps(script))
    return script_dir


def px(x_ndc: float, size: int) -> int:
    """NDC coordinate -> pixel boundary index (asserts it is one)."""
    v = (x_ndc + 1.0) / 2.0 * size
    assert v == int(v), f"{x_ndc} is not on a pixel boundary"
    return int(v)


def fill(img, x0, x1, y0, y1, rgba):
    """Paint the NDC rectangle [x0,x1] x [y0,y1] (y down: -1 is the top row)."""
    img[px(y0, H):px(y1, H), px(x0, W):px(x1, W)] = rgba


def solid(rgba):
    img = np.zeros((H, W, 4), np.uint8)
    img[:, :] = rgba
    return img


def assert_image(got, expected):
    assert got.shape == expected.shape and got.dtype == np.uint8
    bad = np.argwhere(np.any(got != expected, axis=2))
    if len(bad):
        y, x = bad[0]
        pytest.fail(f"{len(bad)} pixels differ, first at row {y} col {x}: got {got[y, x]}, "
                    f"expected {expected[y, x]}")


def quad(x0, x1, y0, y1, *rest):
    """Four corners (TL, TR, BR, BL) with the same extra attributes."""
    return [(x0, y0, *rest), (x1, y0, *rest), (x1, y1, *rest), (x0, y1, *rest)]


QUAD_INDICES = [0, 1, 2, 0, 2, 3]
FULLSCREEN_COLOR = [{"format": "rgba8unorm", "blend": None, "write_mask": "rgba"}]


def fullscreen_pipeline(fragment: str) -> dict:
    return {"vertex": "fullscreen.vert", "fragment": fragment, "vertex_layout": None,
            "topology": "triangle-list", "cull": "none", "front_face": "ccw", "depth": None,
            "color": FULLSCREEN_COLOR}


def target(fmt="rgba8unorm", sampled=False, **extra):
    return {"width": W, "height": H, "format": fmt, "data": None, "sampled": sampled,
            "render_target": True, **extra}


# ---------------------------------------------------------------------------------------------
# 1 + 6. Depth-tested indexed draw with a UBO, over two frames with different uniforms
# ---------------------------------------------------------------------------------------------
def depth_script(tmp_path, spirv):
    # B (green, z 0.3) comes first in the index buffer, A (red, z 0.6) second: where they
    # overlap only the depth test keeps B in front.
    a = quad(-0.75, 0.25, -0.5, 0.5, 0.6, 1.0, 0.0, 0.0)
    b = quad(-0.25, 0.75, -0.25, 0.75, 0.3, 0.0, 1.0, 0.0)
    vertices = np.array(b + a, np.float32)                       # pos.xyz, colour.rgb
    indices = np.array(QUAD_INDICES + [i + 4 for i in QUAD_INDICES], np.uint32)
    frame0 = np.array([1.0, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.0], np.float32)   # tint, offset
    frame1 = np.array([0.2, 0.6, 1.0, 1.0, 0.25, 0.0, 0.0, 0.0], np.float32)
    script = {
        "textures": {"color": target(), "depth": target("depth32float")},
        "samplers": {},
        "buffers": {"verts": {"usage": "vertex", "size": vertices.nbytes, "data": "blobs/v.bin"},
                    "idx": {"usage": "index", "size": indices.nbytes, "data": "blobs/i.bin"},
                    "frame": {"usage": "uniform", "size": 32, "data": None}},
        "shader_modules": modules(spirv, "quad.vert", "quad.frag"),
        "pipelines": {"quads": {
            "vertex": "quad.vert", "fragment": "quad.frag",
            "vertex_layout": {"stride": 24, "attributes": [
                {"location": 0, "format": "float32x3", "offset": 0},
                {"location": 1, "format": "float32x3", "offset": 12}]},
            "topology": "triangle-list", "cull": "back", "front_face": "cw",
            "depth": {"format": "depth32float", "test": "less", "write": True},
            "color": FULLSCREEN_COLOR}},
        "frames": [{
            "buffers": {"frame": f"blobs/frame{i}.bin"},
            "passes": [{"name": "shade",
                        "color": [{"texture": "color", "clear": [0.2, 0.4, 0.6, 1.0]}],
                        "depth": {"texture": "depth", "clear": 1.0},
                        "draws": [{"pipeline": "quads", "vertex_buffer": "verts",
                                   "index_buffer": "idx", "count": 12,
                                   "bindings": [{"set": 0, "binding": 0,
                                                 "kind": "uniform_buffer",
                                                 "resource": "frame"}]}]}],
            "output": "color"} for i in range(2)],
    }
    return write_script(tmp_path, script, {"blobs/v.bin": vertices, "blobs/i.bin": indices,
                                           "blobs/frame0.bin": frame0,
                                           "blobs/frame1.bin": frame1})


def test_depth_tested_indexed_quads_two_frames(tmp_path, spirv):
    result = run(depth_script(tmp_path, spirv))
    assert len(result.images) == 2
    clear = (51, 102, 153, 255)
    # Frame 0: tint 1, no offset.
    want = solid(clear)
    fill(want, -0.75, 0.25, -0.5, 0.5, (255, 0, 0, 255))         # A
    fill(want, -0.25, 0.75, -0.25, 0.75, (0, 255, 0, 255))       # B, in front of A
    assert_image(result.images[0], want)
    # Frame 1: tint (0.2, 0.6, 1.0), both quads moved right by 0.25.
    want = solid(clear)
    fill(want, -0.5, 0.5, -0.5, 0.5, (51, 0, 0, 255))
    fill(want, 0.0, 1.0, -0.25, 0.75, (0, 153, 0, 255))
    assert_image(result.images[1], want)
    assert not np.array_equal(result.images[0], result.images[1])


def test_culling_is_applied(tmp_path, spirv):
    """The quads are clockwise on screen: declared counter-clockwise, back-face culling
    removes them both."""
    script_dir = depth_script(tmp_path, spirv)
    script = json.loads((script_dir / "frame.json").read_text())
    script["pipelines"]["quads"]["front_face"] = "ccw"
    (script_dir / "frame.json").write_text(json.dumps(script))
    result = run(script_dir)
    assert_image(result.images[0], solid((51, 102, 153, 255)))


def test_driver_environment_is_left_as_found(tmp_path, spirv, monkeypatch):
    monkeypatch.delenv("VK_ICD_FILENAMES", raising=False)
    monkeypatch.delenv("VK_DRIVER_FILES", raising=False)
    script_dir = depth_script(tmp_path, spirv)
    assert "llvmpipe" in exec_vulkan.execute(script_dir, device="LLVMpipe").device
    assert "VK_ICD_FILENAMES" not in os.environ and "VK_DRIVER_FILES" not in os.environ
    icd = exec_vulkan._lavapipe_icd()
    if icd is not None:                     # a caller's choice is kept, not overwritten
        monkeypatch.setenv("VK_ICD_FILENAMES", icd)
        assert "llvmpipe" in exec_vulkan.execute(script_dir).device
        assert os.environ["VK_ICD_FILENAMES"] == icd and "VK_DRIVER_FILES" not in os.environ


def test_deterministic_and_timed(tmp_path, spirv):
    script_dir = depth_script(tmp_path, spirv)
    first = exec_vulkan.execute(script_dir)
    second = exec_vulkan.execute(script_dir)
    assert len(first.images) == len(second.images) == 2
    for a, b in zip(first.images, second.images):
        assert np.array_equal(a, b)
    assert "llvmpipe" in first.device
    t = first.timings
    assert t["pipeline_create_ms"] > 0
    assert len(t["frames"]) == 2
    for frame in t["frames"]:
        assert frame["frame_ms"] > 0
        (p,) = frame["passes"]
        assert p["name"] == "shade" and p["cpu_ms"] > 0
        assert p["gpu_ms"] is None or p["gpu_ms"] >= 0
        assert frame["frame_ms"] >= p["cpu_ms"]


# ---------------------------------------------------------------------------------------------
# 2. MRT rgba8 + rg32uint, then a full-screen pass reading the uint target with texelFetch
# ---------------------------------------------------------------------------------------------
MRT_QUADS = (((-1.0, 0.0, -1.0, 0.0), 1), ((0.25, 0.75, 0.0, 0.5), 2))   # NDC rect, object id


def mrt_script(tmp_path, spirv, extra_frame0=None) -> Path:
    """Two quads into rgba8 + rg32uint (id, pixel column), then a full-screen pass resolving
    the ids; frame 1 has no passes. `extra_frame0` is merged into frame 0."""
    rows = []
    for corners in (quad(-1.0, 0.0, -1.0, 0.0, 1), quad(0.25, 0.75, 0.0, 0.5, 2)):
        rows += [(x, y, i) for x, y, i in corners]
    vertex_dtype = np.dtype([("pos", np.float32, 2), ("id", np.uint32)])
    vertices = np.array([((x, y), i) for x, y, i in rows], vertex_dtype)
    indices = np.array(QUAD_INDICES + [i + 4 for i in QUAD_INDICES], np.uint32)
    script = {
        "textures": {"mrt_color": target(), "ids": target("rg32uint", sampled=True),
                     "final": target()},
        "samplers": {},
        "buffers": {"verts": {"usage": "vertex", "size": vertices.nbytes, "data": "blobs/v.bin"},
                    "idx": {"usage": "index", "size": indices.nbytes, "data": "blobs/i.bin"}},
        "shader_modules": modules(spirv, "ids.vert", "ids.frag", "fullscreen.vert",
                                  "resolve_ids.frag"),
        "pipelines": {
            "ids": {"vertex": "ids.vert", "fragment": "ids.frag",
                    "vertex_layout": {"stride": 12, "attributes": [
                        {"location": 0, "format": "float32x2", "offset": 0},
                        {"location": 1, "format": "uint32", "offset": 8}]},
                    "topology": "triangle-list", "cull": "none", "front_face": "ccw",
                    "depth": None,
                    "color": [{"format": "rgba8unorm", "blend": None, "write_mask": "rgba"},
                              {"format": "rg32uint", "blend": None, "write_mask": "rgba"}]},
            "resolve": fullscreen_pipeline("resolve_ids.frag")},
        "frames": [
            {"buffers": {},
             "passes": [
                 {"name": "ids", "color": [{"texture": "mrt_color", "clear": [0, 0, 0, 1]},
                                           {"texture": "ids", "clear": [7, 1000, 0, 0]}],
                  "depth": None,
                  "draws": [{"pipeline": "ids", "vertex_buffer": "verts", "index_buffer": "idx",
                             "count": 12, "bindings": []}]},
                 {"name": "resolve", "color": [{"texture": "final", "clear": None}],
                  "depth": None,
                  "draws": [{"pipeline": "resolve", "vertex_buffer": None, "index_buffer": None,
                             "count": 3, "bindings": [{"set": 0, "binding": 0, "kind": "texture",
                                                       "resource": "ids"}]}]}],
             "output": "final"},
            # A frame without passes: textures persist, so this reads back frame 0's colour.
            {"buffers": {}, "passes": [], "output": "mrt_color"}],
    }
    script["frames"][0].update(extra_frame0 or {})
    return write_script(tmp_path, script, {"blobs/v.bin": vertices, "blobs/i.bin": indices})


def test_mrt_uint_ids_resolved_by_fullscreen_pass(tmp_path, spirv):
    result = run(mrt_script(tmp_path, spirv))
    column = np.arange(W, dtype=np.uint8)[None, :]
    want = solid((7 * 30, 1000 & 255, 0, 255))                  # the integer clear value
    for (x0, x1, y0, y1), obj in MRT_QUADS:
        ys, xs = slice(px(y0, H), px(y1, H)), slice(px(x0, W), px(x1, W))
        want[ys, xs, 0] = obj * 30
        want[ys, xs, 1] = np.broadcast_to(column[:, xs], want[ys, xs, 1].shape)
    assert_image(result.images[0], want)
    want = solid((0, 0, 0, 255))
    fill(want, -1.0, 0.0, -1.0, 0.0, (51, 204, 0, 255))
    fill(want, 0.25, 0.75, 0.0, 0.5, (102, 153, 0, 255))
    assert_image(result.images[1], want)
    assert [p["name"] for p in result.timings["frames"][0]["passes"]] == ["ids", "resolve"]


def test_readback_of_intermediate_targets(tmp_path, spirv):
    """Frame 0 lists the id target (rg32uint), the MRT colour (rgba8) and an r32uint target
    that only a clear writes in "readback"; frame 1 lists none. The output images are those
    of the same script without readback."""
    key = 0xDEADBEEF                                  # all 32 bits of the r32uint clear survive

    def add(s):
        s["textures"]["count"] = {"width": W, "height": H, "format": "r32uint", "data": None,
                                  "sampled": False, "render_target": True}
        s["frames"][0]["passes"].append({"name": "count", "depth": None, "draws": [],
                                         "color": [{"texture": "count", "clear": [key, 0, 0, 0]}]})
        s["frames"][0]["readback"] = ["ids", "mrt_color", "count"]

    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    result = run(edit(mrt_script(tmp_path / "a", spirv), add))
    plain = run(mrt_script(tmp_path / "b", spirv))
    assert len(result.images) == len(plain.images) > 0
    for a, b in zip(result.images, plain.images):
        assert_image(a, b)
    rb0, rb1 = result.readbacks
    assert list(rb0) == ["ids", "mrt_color", "count"] and rb1 == {}
    ids, color, count = rb0["ids"], rb0["mrt_color"], rb0["count"]
    assert ids.shape == (H, W, 2) and ids.dtype == np.uint32
    assert color.shape == (H, W, 4) and color.dtype == np.uint8
    assert count.shape == (H, W) and count.dtype == np.uint32
    want_ids = np.empty((H, W, 2), np.uint32)
    want_ids[:] = (7, 1000)                                          # the clear value
    want_color = solid((0, 0, 0, 255))
    for (x0, x1, y0, y1), obj in MRT_QUADS:
        ys, xs = slice(px(y0, H), px(y1, H)), slice(px(x0, W), px(x1, W))
        want_ids[ys, xs, 0] = obj
        want_ids[ys, xs, 1] = np.arange(W)[xs]                       # uint(gl_FragCoord.x)
        want_color[ys, xs] = (51 * obj, 255 - 51 * obj, 0, 255)
    assert np.array_equal(ids, want_ids)
    assert_image(color, want_color)
    assert np.all(count == key)


def test_readback_of_the_depth_buffer(tmp_path, spirv):
    """depth32float comes back as H x W float32: the depth of the nearest quad, 1.0 (the
    clear) elsewhere; each frame's own."""
    result = run(edit(depth_script(tmp_path, spirv),
                      lambda s: [f.update(readback=["depth", "color"]) for f in s["frames"]]))
    for fi, dx in enumerate((0.0, 0.25)):
        depth = result.readbacks[fi]["depth"]
        assert depth.shape == (H, W) and depth.dtype == np.float32
        want = np.ones((H, W), np.float32)
        fill(want, -0.75 + dx, 0.25 + dx, -0.5, 0.5, np.float32(0.6))     # A
        fill(want, -0.25 + dx, 0.75 + dx, -0.25, 0.75, np.float32(0.3))   # B, in front
        assert np.abs(depth - want).max() <= 1e-6, np.abs(depth - want).max()
        assert_image(result.readbacks[fi]["color"], result.images[fi])


# ---------------------------------------------------------------------------------------------
# 3. A sampled texture (initial data) + nearest/repeat sampler, bound in set 1 only
# ---------------------------------------------------------------------------------------------
RAMP = np.array([[(i * 60, j * 60, 100 + 10 * (i + j), 255) for i in range(4)]
                 for j in range(4)], np.uint8)                 # 4x4, rows top to bottom


def sampled_script(tmp_path, spirv, filt, address):
    script = {
        "textures": {"ramp": {"width": 4, "height": 4, "format": "rgba8unorm",
                              "data": "blobs/ramp.bin", "sampled": True,
                              "render_target": False},
                     "color": target()},
        "samplers": {"smp": {"filter": filt, "address": address}},
        "buffers": {},
        "shader_modules": modules(spirv, "fullscreen.vert", "sample.frag"),
        "pipelines": {"show": fullscreen_pipeline("sample.frag")},
        "frames": [{"buffers": {}, "passes": [
            {"name": "sample", "color": [{"texture": "color", "clear": [0, 0, 0, 0]}],
             "depth": None,
             "draws": [{"pipeline": "show", "vertex_buffer": None, "index_buffer": None,
                        "count": 3,
                        "bindings": [{"set": 1, "binding": 0, "kind": "texture",
                                      "resource": "ramp"},
                                     {"set": 1, "binding": 1, "kind": "sampler",
                                      "resource": "smp"}]}]}],
            "output": "color"}],
    }
    return write_script(tmp_path, script, {"blobs/ramp.bin": RAMP})


@pytest.mark.parametrize("address", ["repeat", "mirror", "clamp"])
def test_sampled_texture_nearest(tmp_path, spirv, address):
    """uv = 2 * pixel centre / size covers the 4x4 texture twice; texture row 0 is the top."""
    result = run(sampled_script(tmp_path, spirv, "nearest", address))
    ys, xs = np.mgrid[0:H, 0:W]
    i, j = xs // 8, ys // 6                 # texel index in [0, 8): which of 8 texel widths
    if address == "repeat":
        i, j = i % 4, j % 4
    elif address == "mirror":
        i, j = np.where(i < 4, i, 7 - i), np.where(j < 4, j, 7 - j)
    else:
        i, j = np.minimum(i, 3), np.minimum(j, 3)
    assert_image(result.images[0], RAMP[j, i])


def test_sampled_texture_linear_clamp(tmp_path, spirv):
    """Bilinear filtering against a float reference (filter weights may round by one)."""
    result = run(sampled_script(tmp_path, spirv, "linear", "clamp"))
    ys, xs = np.mgrid[0:H, 0:W]

    def taps(coord):                         # texel indices and weight, clamped to the edge
        t = coord * 4 - 0.5
        i0 = np.floor(t)
        f = t - i0
        return (np.clip(i0, 0, 3).astype(int), np.clip(i0 + 1, 0, 3).astype(int), f)

    u = (xs + 0.5) / W * 2
    v = (ys + 0.5) / H * 2
    i0, i1, fu = taps(u)
    j0, j1, fv = taps(v)
    r = RAMP.astype(np.float64)
    want = ((1 - fv)[..., None] * ((1 - fu)[..., None] * r[j0, i0] + fu[..., None] * r[j0, i1])
            + fv[..., None] * ((1 - fu)[..., None] * r[j1, i0] + fu[..., None] * r[j1, i1]))
    diff = np.abs(result.images[0].astype(np.float64) - want)
    assert diff.max() <= 1.0, diff.max()


# ---------------------------------------------------------------------------------------------
# 4. MAX blending, alpha blending and a write mask over a cleared target
# ---------------------------------------------------------------------------------------------
def test_max_and_alpha_blending(tmp_path, spirv):
    quads = {  # pipeline -> one quad (pos.xy, colour.rgba), each in its own vertex buffer
        "max": quad(-1.0, 0.0, -1.0, 0.0, 0.4, 0.2, 1.0, 0.5),        # top left
        "over": quad(0.0, 1.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.5),        # top right
        "mask_g": quad(-1.0, 0.0, 0.0, 1.0, 0.0, 1.0, 0.0, 0.0),      # bottom left
    }
    vertices = {name: np.array(q, np.float32) for name, q in quads.items()}
    indices = np.array(QUAD_INDICES, np.uint32)
    layout = {"stride": 24, "attributes": [{"location": 0, "format": "float32x2", "offset": 0},
                                           {"location": 1, "format": "float32x4", "offset": 8}]}

    def pipeline(blend, mask="rgba"):
        return {"vertex": "blend.vert", "fragment": "blend.frag", "vertex_layout": layout,
                "topology": "triangle-list", "cull": "none", "front_face": "ccw",
                "depth": None,
                "color": [{"format": "rgba8unorm", "blend": blend, "write_mask": mask}]}

    maximum = {"op": "max", "src": "one", "dst": "one"}
    over = {"color": {"op": "add", "src": "src-alpha", "dst": "one-minus-src-alpha"},
            "alpha": {"op": "add", "src": "one", "dst": "one-minus-src-alpha"}}
    script = {
        "textures": {"color": target()},
        "samplers": {},
        "buffers": {"idx": {"usage": "index", "size": indices.nbytes, "data": "blobs/i.bin"},
                    **{f"v_{n}": {"usage": "vertex", "size": v.nbytes, "data": f"blobs/{n}.bin"}
                       for n, v in vertices.items()}},
        "shader_modules": modules(spirv, "blend.vert", "blend.frag"),
        "pipelines": {"max": pipeline({"color": maximum, "alpha": maximum}),
                      "over": pipeline(over), "mask_g": pipeline(None, "g")},
        "frames": [{"buffers": {}, "passes": [
            {"name": "blend", "color": [{"texture": "color", "clear": [0.2, 0.4, 0.8, 1.0]}],
             "depth": None,
             "draws": [{"pipeline": name, "vertex_buffer": f"v_{name}", "index_buffer": "idx",
                        "count": 6, "bindings": []} for name in quads]}],
            "output": "color"}],
    }
    blobs = {"blobs/i.bin": indices, **{f"blobs/{n}.bin": v for n, v in vertices.items()}}
    result = run(write_script(tmp_path, script, blobs))
    want = solid((51, 102, 204, 255))                             # bottom right: the clear
    fill(want, -1.0, 0.0, -1.0, 0.0, (102, 102, 255, 255))        # max(src, dst) per channel
    fill(want, 0.0, 1.0, -1.0, 0.0, (153, 51, 102, 255))          # 0.5 src + 0.5 dst
    fill(want, -1.0, 0.0, 0.0, 1.0, (51, 255, 204, 255))          # only green written
    assert_image(result.images[0], want)


# ---------------------------------------------------------------------------------------------
# 5. Compute: a storage buffer, then (next dispatch) a storage image, read by a render pass
# ---------------------------------------------------------------------------------------------
def compute_script(tmp_path, spirv):
    script = {
        "textures": {"painted": {"width": W, "height": H, "format": "rgba8unorm", "data": None,
                                 "sampled": True, "storage": True, "render_target": False},
                     "color": target()},
        "samplers": {},
        "buffers": {"vals": {"usage": "storage", "size": 4 * W, "data": None}},
        "shader_modules": modules(spirv, "fill.comp", "paint.comp", "fullscreen.vert",
                                  "show.frag"),
        "pipelines": {"fill": {"compute": "fill.comp"}, "paint": {"compute": "paint.comp"},
                      "show": fullscreen_pipeline("show.frag")},
        "frames": [{"buffers": {}, "passes": [
            {"name": "simulate", "kind": "compute", "dispatches": [
                {"pipeline": "fill", "groups": [W // 64, 1, 1],
                 "bindings": [{"set": 0, "binding": 0, "kind": "storage_buffer",
                               "resource": "vals"}]},
                {"pipeline": "paint", "groups": [W // 8, H // 8, 1],
                 "bindings": [{"set": 0, "binding": 0, "kind": "storage_buffer",
                               "resource": "vals"},
                              {"set": 0, "binding": 1, "kind": "storage_texture",
                               "resource": "painted"}]}]},
            {"name": "show", "color": [{"texture": "color", "clear": None}], "depth": None,
             "draws": [{"pipeline": "show", "vertex_buffer": None, "index_buffer": None,
                        "count": 3,
                        "bindings": [{"set": 0, "binding": 0, "kind": "texture",
                                      "resource": "painted"},
                                     {"set": 0, "binding": 1, "kind": "storage_buffer",
                                      "resource": "vals"}]}]}],
            "output": "color"}] * 2,        # twice: the second frame goes storage -> sampled again
    }
    return write_script(tmp_path, script, {})


def test_compute_storage_buffer_and_image(tmp_path, spirv):
    result = run(compute_script(tmp_path, spirv))
    ys, xs = np.mgrid[0:H, 0:W]
    want = np.stack([3 * xs + 1, 4 * ys, 3 * ys + 1, np.full_like(xs, 255)], axis=-1)
    for image in result.images:
        assert_image(image, want.astype(np.uint8))
    assert [p["name"] for p in result.timings["frames"][0]["passes"]] == ["simulate", "show"]


# ---------------------------------------------------------------------------------------------
# 7. Broken scripts fail with a clear ExecutorError
# ---------------------------------------------------------------------------------------------
def broken(tmp_path, spirv, edit):
    script_dir = depth_script(tmp_path, spirv)
    script = json.loads((script_dir / "frame.json").read_text())
    edit(script)
    (script_dir / "frame.json").write_text(json.dumps(script))
    return script_dir


@pytest.mark.parametrize("edit, message", [
    (lambda s: s["frames"][0]["passes"][0]["color"][0].update(texture="nope"),
     r"frame 0 pass 0 \('shade'\) color attachment 0: unknown texture 'nope'"),
    (lambda s: s["frames"][1]["passes"][0]["draws"][0]["bindings"][0].update(resource="nope"),
     r"frame 1 pass 0 \('shade'\) draw 0 binding 0 .*unknown buffer 'nope'"),
    (lambda s: s["frames"][0].update(output="nope"), r"frame 0 output: unknown texture 'nope'"),
    (lambda s: s["frames"][0]["passes"][0]["draws"][0].update(pipeline="nope"),
     r"unknown pipeline 'nope'"),
    (lambda s: s["pipelines"]["quads"].update(depth=None),
     r"pipeline 'quads' has depth None, the pass has depth attachment depth32float"),
    (lambda s: s["shader_modules"]["quad.frag"]["spirv"].update(path="/nonexistent.spv"),
     r"shader module 'quad.frag': cannot read data file '/nonexistent.spv'"),
    (lambda s: s["shader_modules"]["quad.frag"]["spirv"].update(entry="frag_main"),
     r"shader module 'quad.frag' .*no fragment entry point 'frag_main'"),
    (lambda s: s["textures"]["color"].update(format="rgba16float"),
     r"texture 'color': unsupported format 'rgba16float'"),
    # lavapipe segfaults on these if they reach the driver; they must not
    (lambda s: s["frames"][0]["passes"][0]["draws"][0].update(bindings=[]),
     r"frame 0 pass 0 \('shade'\) draw 0: shader 'quad.vert' of pipeline 'quads' uses set 0 "
     r"binding 0 as uniform_buffer; the draw does not bind it"),
    (lambda s: [s["buffers"]["frame"].update(usage=["uniform", "storage"])]
     + [f["passes"][0]["draws"][0]["bindings"][0].update(kind="storage_buffer")
        for f in s["frames"]],
     r"uses set 0 binding 0 as uniform_buffer; the draw binds it as storage_buffer"),
    (lambda s: s["pipelines"]["quads"]["vertex_layout"]["attributes"][1].update(location=2),
     r"pipeline 'quads': vertex shader 'quad.vert' reads location\(s\) \[1\], the vertex "
     r"layout provides \[0, 2\]"),
    # out-of-bounds index / vertex fetches are refused, not left to the driver
    (lambda s: s["frames"][0]["passes"][0]["draws"][0].update(count=15),
     r"draw 0: 15 indices, index buffer 'idx' holds 12"),
    (lambda s: s["pipelines"]["quads"]["vertex_layout"].update(stride=32),
     r"draw 0: fetches 8 vertices \(248 bytes at stride 32\), vertex buffer 'verts' has 192"),
    (lambda s: s["textures"]["color"].pop("width"),
     r"malformed entry in texture 'color' \(KeyError: 'width'\)"),
    (lambda s: s["frames"][1]["passes"][0].update(color="color"),
     r"malformed entry in frame 1 pass 0 \('shade'\)"),
    (lambda s: s["frames"][1].update(readback=["depth", "nope"]),
     r"frame 1 readback: unknown texture 'nope'"),
    (lambda s: s["frames"][0].update(readback="depth"),
     r"frame 0 readback: expected a list of texture names, got 'depth'"),
    (lambda s: s["frames"][0].update(readback=["color", "color"]),
     r"frame 0 readback: a texture is listed twice"),
])
def test_broken_script_raises_clear_error(tmp_path, spirv, edit, message):
    script_dir = broken(tmp_path, spirv, edit)
    with pytest.raises(ExecutorError, match=message):
        exec_vulkan.execute(script_dir, validation=True)


# ---------------------------------------------------------------------------------------------
# 8. Positive controls: misuse that only the validation layer sees must reach the messages
# ---------------------------------------------------------------------------------------------
def unconsumed_output(s):
    """The MRT draw (its fragment shader writes locations 0 and 1) in a pass and pipeline
    with the colour attachment only: location 1 goes nowhere."""
    s["pipelines"]["ids"]["color"] = s["pipelines"]["ids"]["color"][:1]
    s["frames"][0]["passes"][0]["color"] = s["frames"][0]["passes"][0]["color"][:1]


def uint_sampled_as_float(s):
    """The 4x4 texture of the sampling test made rg32uint: sample.frag declares it a float
    texture2D, so the view's numeric format does not match the shader's sampled type."""
    s["textures"]["ramp"]["format"] = "rg32uint"


@pytest.mark.parametrize("misuse, make, blob, expected", [
    (unconsumed_output, mrt_script, None,
     r"^\[warning\] .*OutputNotConsumed.*fragment shader writes to output location 1 with no "
     r"matching attachment"),
    (uint_sampled_as_float, lambda t, sp: sampled_script(t, sp, "nearest", "clamp"),
     ("blobs/ramp.bin", bytes(4 * 4 * 8)),
     r"^\[error\] VUID-vkCmdDraw-format-07753: .*requires FLOAT component type, but bound "
     r"descriptor format is VK_FORMAT_R32G32_UINT"),
], ids=["output-without-attachment", "uint-texture-as-float"])
def test_validation_reports_misuse_the_executor_lets_through(tmp_path, spirv, misuse, make, blob,
                                                             expected):
    """Proof that validation capture works: each script passes the executor's own checks
    and runs, but misuses the API in a way the Vulkan validation layers report on lavapipe
    (layers 1.3.239). The message must arrive in Result.validation_messages, and nothing
    without validation."""
    import re
    script_dir = edit(make(tmp_path, spirv), misuse)
    if blob:
        (script_dir / blob[0]).write_bytes(blob[1])
    checked = exec_vulkan.execute(script_dir, validation=True)
    assert checked.validation_messages, "the validation layer reported nothing"
    assert any(re.search(expected, m) for m in checked.validation_messages), \
        "\n".join(checked.validation_messages)
    assert exec_vulkan.execute(script_dir).validation_messages == []


def test_missing_script_and_unknown_device(tmp_path, spirv):
    with pytest.raises(ExecutorError, match="no FrameScript"):
        exec_vulkan.execute(tmp_path / "nothing")
    with pytest.raises(ExecutorError, match="no Vulkan device matches 'no-such-gpu'"):
        exec_vulkan.execute(depth_script(tmp_path, spirv), device="no-such-gpu")


def test_error_after_device_creation_still_runs_again(tmp_path, spirv):
    """A failure found only once the device exists (lavapipe has no storage depth32float)
    must tear everything down; the next run is clean."""
    (tmp_path / "bad").mkdir()
    bad = broken(tmp_path / "bad", spirv, lambda s: s["textures"]["depth"].update(storage=True))
    with pytest.raises(ExecutorError, match="texture 'depth': .* cannot use depth32float"):
        exec_vulkan.execute(bad, validation=True)
    (tmp_path / "good").mkdir()
    run(depth_script(tmp_path / "good", spirv))


def test_spirv_reader_finds_statically_used_resources(spirv):
    module = exec_vulkan._Spirv(Path(spirv["reflect.frag"]).read_bytes())
    assert list(module.entry_points) == [(4, "main")]
    assert exec_vulkan._Spirv(Path(spirv["quad.vert"]).read_bytes()).input_locations == {
        (0, "main"): [0, 1]}                    # gl_VertexIndex-style builtins are not listed
    assert module.used_resources("fragment", "main") == {(0, 3): "texture",
                                                         (1, 0): "storage_buffer"}


def test_compute_rg32uint_storage_texture_with_uniforms(tmp_path, spirv):
    """A dispatch reading a UBO writes an rg32uint storage texture; the resolve pass of the
    MRT test reads it with texelFetch. Two frames, two divisors."""
    script = {
        "textures": {"ids": {"width": W, "height": H, "format": "rg32uint", "data": None,
                             "sampled": True, "storage": True, "render_target": False},
                     "color": target()},
        "samplers": {},
        "buffers": {"params": {"usage": "uniform", "size": 16, "data": None}},
        "shader_modules": modules(spirv, "ids.comp", "fullscreen.vert", "resolve_ids.frag"),
        "pipelines": {"ids": {"compute": "ids.comp"},
                      "resolve": fullscreen_pipeline("resolve_ids.frag")},
        "frames": [{"buffers": {"params": f"blobs/params{i}.bin"}, "passes": [
            {"name": "ids", "kind": "compute", "dispatches": [
                {"pipeline": "ids", "groups": [W // 8, H // 8, 1],
                 "bindings": [{"set": 0, "binding": 0, "kind": "uniform_buffer",
                               "resource": "params"},
                              {"set": 0, "binding": 1, "kind": "storage_texture",
                               "resource": "ids"}]}]},
            {"name": "resolve", "color": [{"texture": "color", "clear": [0, 0, 0, 0]}],
             "depth": None,
             "draws": [{"pipeline": "resolve", "vertex_buffer": None, "index_buffer": None,
                        "count": 3, "bindings": [{"set": 0, "binding": 0, "kind": "texture",
                                                  "resource": "ids"}]}]}],
            "output": "color"} for i in range(2)],
    }
    divisors = (8, 16)
    blobs = {f"blobs/params{i}.bin": np.array([d, 0, 0, 0], np.uint32)
             for i, d in enumerate(divisors)}
    result = run(write_script(tmp_path, script, blobs))
    ys, xs = np.mgrid[0:H, 0:W]
    assert len(result.images) == len(divisors)
    for image, d in zip(result.images, divisors):
        want = np.stack([(xs // d) * 30, ys, np.zeros_like(xs), np.full_like(xs, 255)], -1)
        assert_image(image, want.astype(np.uint8))
