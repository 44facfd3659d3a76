"""The dawn-wgsl executor (harness/dawn/exec_dawn.mjs through exec_dawn.py), rendering for real.

GLSL 450 fixtures in tests/fixtures/dawn/ are compiled with the project's own compiler
(`toonflect compile`, in-process) into a tmp dir; the FrameScripts are built here and the
images are checked against values computed from Vulkan's conventions (row 0 = top = Vulkan
NDC y = -1, texture row 0 = v = 0, counter-clockwise = front as seen in the image).
"""
from __future__ import annotations

import atexit
import importlib
import json
import os
import shutil
import sys
import tempfile
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "harness"))
sys.path.insert(0, str(ROOT / "toolchain"))

from toonflect_harness import exec_dawn  # noqa: E402
from toonflect_harness.result import ExecutorError, Result  # noqa: E402

FIXTURES = Path(__file__).resolve().parent / "fixtures" / "dawn"
W, H = 64, 48

_ok, _why = exec_dawn.available()
needs_dawn = pytest.mark.skipif(not _ok, reason=f"dawn-wgsl unavailable: {_why}")


# --- building FrameScripts ----------------------------------------------------------------------

_CACHE: str | None = None
SHADERS = "shaders"      # compiler output folder inside a FrameScript dir


def compile_fixtures(names, d: Path) -> dict:
    """One `toonflect compile` of tests/fixtures/dawn/<names> into d/shaders (SPIR-V, WGSL and
    the manifest), with a compile cache private to this test process; the FrameScript
    shader_modules entries, keyed by file name, from the manifest (WGSL paths relative to d)."""
    global _CACHE
    from toonflect import build as tbuild
    if _CACHE is None:
        _CACHE = tempfile.mkdtemp(prefix="toonflect-test-cache-")
        atexit.register(shutil.rmtree, _CACHE, True)
    out = d / SHADERS
    saved = os.environ.get("TOONFLECT_CACHE_DIR")
    os.environ["TOONFLECT_CACHE_DIR"] = _CACHE
    try:
        tbuild.compile_files([FIXTURES / n for n in names], out, ["spirv", "wgsl"], [FIXTURES], {})
    finally:
        if saved is None:
            del os.environ["TOONFLECT_CACHE_DIR"]
        else:
            os.environ["TOONFLECT_CACHE_DIR"] = saved
    shaders = json.loads((out / "manifest.json").read_text())["shaders"]
    mods = {}
    for n in names:
        t = shaders[n]["targets"]
        assert t["spirv"]["status"] == "ok" and t["wgsl"]["status"] == "ok", (n, t)
        mods[n] = {"stage": shaders[n]["stage"],
                   "spirv": {"path": str(out / t["spirv"]["path"]), "entry": t["spirv"]["entry_point"]},
                   "wgsl": {"path": f"{SHADERS}/{t['wgsl']['path']}", "entry": t["wgsl"]["entry_point"]}}
    return mods


def compile_fixture(name: str, d: Path) -> dict:
    """One module's FrameScript entry (see compile_fixtures)."""
    return compile_fixtures([name], d)[name]


def u8(*v: int) -> list[float]:
    return [x / 255.0 for x in v]


def quad(x0, y0, x1, y1, z, color, ident, moves):
    """Four vertices (Vulkan NDC, y down) wound counter-clockwise as seen: TL, BL, BR, TR."""
    extra = [*color, float(ident), float(moves)]
    return [[x0, y0, z, *extra], [x0, y1, z, *extra], [x1, y1, z, *extra], [x1, y0, z, *extra]]


COLOR_A = u8(255, 64, 0)      # quad A: static, far (z 0.5), top-left, id 1
COLOR_B = u8(32, 255, 0)      # quad B: moves with u_offset, near (z 0.25), id 2
FINAL_CLEAR = u8(64, 0, 0, 0)
IDS_CLEAR = [0, 7, 0, 0]
RAMP = np.array([[[i * 60 + 10, j * 60 + 20, 100, 255] for i in range(4)] for j in range(4)],
                dtype=np.uint8)   # RAMP[row j][column i], rows top to bottom
OFFSETS = [0.0, 0.25]         # quad B's x offset per frame (NDC): 0 and 8 pixels


def build_scene(d: Path, *, frames: int = 2, mutate=None) -> Path:
    """gbuffer pass (indexed, depth-tested, UBO, MRT rgba8 + rg32uint) then a composite pass
    (full-screen, texelFetch ids, sampled colour and ramp, MAX blending). Returns the dir."""
    d.mkdir(parents=True, exist_ok=True)
    (d / "blobs").mkdir(exist_ok=True)
    mods = compile_fixtures(["mesh.vert", "mesh.frag", "fullscreen.vert", "composite.frag"], d)
    verts = (quad(-0.5, -0.5, 0.25, 1.0, 0.25, COLOR_B, 2, 1)
             + quad(-1.0, -1.0, 0.5, 0.5, 0.5, COLOR_A, 1, 0)
             # a triangle wound clockwise as seen (TL, TR, BL) in the bottom-right corner, id 3,
             # nearest of all: culled by cull "back" with front_face "ccw"
             + [[0.5, 0.5, 0.1, 1, 1, 1, 3, 0], [1.0, 0.5, 0.1, 1, 1, 1, 3, 0],
                [0.5, 1.0, 0.1, 1, 1, 1, 3, 0]])
    # B first, then A: A is only hidden where B is, by the depth test
    indices = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7, 8, 9, 10]
    vb = np.array(verts, dtype=np.float32)
    assert vb.shape[1] == 8
    vb.tofile(d / "blobs/vertices.bin")
    np.array(indices, dtype=np.uint32).tofile(d / "blobs/indices.bin")
    RAMP.tofile(d / "blobs/ramp.bin")
    frame_list = []
    for f in range(frames):
        ubo = np.zeros(12, dtype=np.float32)
        ubo[0] = OFFSETS[f % 2]
        ubo[4:7] = 1.0
        ubo[8:12] = np.array([f + 1, 0, 0, 0], dtype=np.uint32).view(np.float32)
        ubo.tofile(d / f"blobs/frame{f}.bin")
        frame_list.append({
            "buffers": {"frame": f"blobs/frame{f}.bin"},
            "passes": [
                {"name": "gbuffer",
                 "color": [{"texture": "albedo", "clear": [0, 0, 0, 1]},
                           {"texture": "ids", "clear": IDS_CLEAR}],
                 "depth": {"texture": "depth", "clear": 1.0},
                 "draws": [{"pipeline": "mesh", "vertex_buffer": "vertices",
                            "index_buffer": "indices", "count": len(indices),
                            "bindings": [{"set": 0, "binding": 0, "kind": "uniform_buffer",
                                          "resource": "frame"}]}]},
                {"name": "composite",
                 "color": [{"texture": "final", "clear": FINAL_CLEAR}],
                 "depth": None,
                 "draws": [{"pipeline": "composite", "vertex_buffer": None, "index_buffer": None,
                            "count": 3,
                            "bindings": [
                                {"set": 1, "binding": 0, "kind": "texture", "resource": "ids"},
                                {"set": 1, "binding": 1, "kind": "texture", "resource": "albedo"},
                                {"set": 1, "binding": 2, "kind": "texture", "resource": "ramp"},
                                {"set": 1, "binding": 3, "kind": "sampler", "resource": "nearest"}]}]},
            ],
            "output": "final"})
    script = {
        "version": 1, "width": W, "height": H,
        "textures": {
            "albedo": {"width": W, "height": H, "format": "rgba8unorm", "data": None,
                       "sampled": True, "render_target": True},
            "ids": {"width": W, "height": H, "format": "rg32uint", "data": None,
                    "sampled": True, "render_target": True},
            "depth": {"width": W, "height": H, "format": "depth32float", "data": None,
                      "sampled": False, "render_target": True},
            "final": {"width": W, "height": H, "format": "rgba8unorm", "data": None,
                      "sampled": False, "render_target": True},
            "ramp": {"width": 4, "height": 4, "format": "rgba8unorm", "data": "blobs/ramp.bin",
                     "sampled": True, "render_target": False},
        },
        "samplers": {"nearest": {"filter": "nearest", "address": "clamp"}},
        "buffers": {
            "vertices": {"usage": "vertex", "size": vb.nbytes, "data": "blobs/vertices.bin"},
            "indices": {"usage": "index", "size": 4 * len(indices), "data": "blobs/indices.bin"},
            "frame": {"usage": "uniform", "size": 48, "data": "blobs/frame0.bin"},
        },
        "shader_modules": mods,
        "pipelines": {
            "mesh": {"vertex": "mesh.vert", "fragment": "mesh.frag",
                     "vertex_layout": {"stride": 32, "attributes": [
                         {"location": 0, "format": "float32x3", "offset": 0},
                         {"location": 1, "format": "float32x3", "offset": 12},
                         {"location": 2, "format": "float32x2", "offset": 24}]},
                     "topology": "triangle-list", "cull": "back", "front_face": "ccw",
                     "depth": {"format": "depth32float", "test": "less", "write": True},
                     "color": [{"format": "rgba8unorm", "blend": None, "write_mask": "rgba"},
                               {"format": "rg32uint", "blend": None, "write_mask": "rgba"}]},
            "composite": {"vertex": "fullscreen.vert", "fragment": "composite.frag",
                          "vertex_layout": None, "topology": "triangle-list", "cull": "none",
                          "front_face": "ccw", "depth": None,
                          "color": [{"format": "rgba8unorm",
                                     "blend": {"color": {"op": "max", "src": "one", "dst": "one"},
                                               "alpha": {"op": "max", "src": "one", "dst": "one"}},
                                     "write_mask": "rgba"}]},
        },
        "frames": frame_list,
    }
    if mutate:
        mutate(script, d)
    (d / "frame.json").write_text(json.dumps(script, indent=1))
    return d


def expected_image(frame: int, blend: str | None = "max") -> np.ndarray:
    """The composite as Vulkan defines it, pixel for pixel (blend None: the shader's output)."""
    ids = np.zeros((H, W, 2), np.int64)
    ids[..., 1] = IDS_CLEAR[1]
    albedo = np.zeros((H, W, 3), np.int64)
    # NDC [-1, 1] -> pixels: x = (ndc + 1) * W / 2, edges on pixel boundaries
    px = lambda v, n: int(round((v + 1) * n / 2))  # noqa: E731
    a = (slice(px(-1.0, H), px(0.5, H)), slice(px(-1.0, W), px(0.5, W)))
    off = OFFSETS[frame % 2]
    b = (slice(px(-0.5, H), px(1.0, H)), slice(px(-0.5 + off, W), px(0.25 + off, W)))
    ids[a] = [1, frame + 1]
    albedo[a] = [255, 64, 0]
    ids[b] = [2, frame + 1]           # drawn first, nearer: wins over A by the depth test
    albedo[b] = [32, 255, 0]
    out = np.zeros((H, W, 4), np.int64)
    ys, xs = np.mgrid[0:H, 0:W]
    ramp = RAMP[ys // (H // 4), xs // (W // 4)].astype(np.int64)   # row 0 of the data at the top
    bg = ids[..., 0] == 0
    out[bg] = np.concatenate([ramp[bg][:, :3], ids[bg][:, 1:2]], axis=1)
    obj = ~bg
    out[obj] = np.stack([albedo[obj][:, 0], albedo[obj][:, 1], ids[obj][:, 0] * 16 + ids[obj][:, 1],
                         np.full(obj.sum(), 255)], axis=1)
    if blend is None:
        return out.astype(np.uint8)
    clear = np.round(np.array(FINAL_CLEAR) * 255).astype(np.int64)
    return np.maximum(out, clear).astype(np.uint8)     # MAX blending against the clear colour


# --- tests --------------------------------------------------------------------------------------

def test_available_reports_a_reason():
    ok, why = exec_dawn.available()
    assert isinstance(ok, bool) and isinstance(why, str) and why
    if not ok:
        assert "node" in why or "npm ci" in why or "adapter" in why


def test_unavailable_reason_names_setup(monkeypatch, tmp_path):
    monkeypatch.setattr(exec_dawn, "WEBGPU_PACKAGE", tmp_path / "missing" / "package.json")
    exec_dawn._probe.cache_clear()
    try:
        ok, why = exec_dawn.available()
        assert not ok and "make setup" in why and "npm ci --prefix harness/dawn" in why
        with pytest.raises(ExecutorError, match="npm ci"):
            exec_dawn.execute(tmp_path)
    finally:
        exec_dawn._probe.cache_clear()


def test_device_strings_and_error_lines():
    assert exec_dawn._backend_args(None) == ["--backend=opengles"]
    assert exec_dawn._backend_args("vulkan:NVIDIA") == ["--backend=vulkan", "--adapter=NVIDIA"]
    assert exec_dawn._backend_args("llvmpipe") == ["--backend=opengles", "--adapter=llvmpipe"]
    stderr = ("Warning: maxDynamicUniformBuffersPerPipelineLayout artificially reduced\n"
              "exec_dawn: pipeline 'mesh': bad\nWarning: later noise\n")
    assert exec_dawn._error_line(stderr, 1) == "pipeline 'mesh': bad"
    assert "signal 11" in exec_dawn._error_line("Warning: x\n", -11)


@needs_dawn
def test_scene_renders_exactly(tmp_path):
    d = build_scene(tmp_path / "scene")
    res = exec_dawn.execute(d)
    assert isinstance(res, Result)
    assert len(res.images) == 2
    for f, img in enumerate(res.images):
        assert img.shape == (H, W, 4) and img.dtype == np.uint8
        exp = expected_image(f)
        bad = np.argwhere(np.any(img != exp, axis=2))
        assert bad.size == 0, (f"frame {f}: {len(bad)} pixels differ, first at (row, col) "
                               f"{tuple(bad[0])}: got {img[tuple(bad[0])]}, want {exp[tuple(bad[0])]}")
    assert not np.array_equal(res.images[0], res.images[1])
    assert res.validation_messages == []
    assert res.device.startswith("Dawn ")


@needs_dawn
def test_orientation_matches_vulkan(tmp_path):
    """Row 0 is the top (Vulkan NDC y = -1): quad A (top-left, id 1) is in the first rows; the
    ramp's data row 0 (v = 0) is sampled in the top rows; the clockwise triangle is culled."""
    img = exec_dawn.execute(build_scene(tmp_path / "s", frames=1)).images[0]
    assert tuple(img[0, 0]) == (255, 64, 16 + 1, 255)           # quad A at the top-left
    assert tuple(img[H - 1, 0, :3]) == (64, 3 * 60 + 20, 100)    # ramp row 3 at the bottom
    assert tuple(img[0, W - 1, :3]) == (3 * 60 + 10, 20, 100)    # ramp row 0, column 3
    assert tuple(img[H - 1, W - 1, :3]) == (190, 200, 100)       # culled triangle: ramp shows


@needs_dawn
def test_timings_shape(tmp_path):
    res = exec_dawn.execute(build_scene(tmp_path / "s"), validation=True)
    t = res.timings
    assert t["pipeline_create_ms"] > 0
    assert len(t["frames"]) == 2
    for fr in t["frames"]:
        assert fr["frame_ms"] > 0
        assert [p["name"] for p in fr["passes"]] == ["gbuffer", "composite"]
        for p in fr["passes"]:
            assert p["cpu_ms"] >= 0 and (p["gpu_ms"] is None or p["gpu_ms"] >= 0)
    # validation mode still renders the same
    assert np.array_equal(res.images[0], expected_image(0))
    assert all(isinstance(m, str) for m in res.validation_messages)


def _raises(tmp_path, mutate, *patterns):
    d = build_scene(tmp_path / "broken", frames=1, mutate=mutate)
    with pytest.raises(ExecutorError) as ei:
        exec_dawn.execute(d)
    msg = str(ei.value)
    assert "\n" not in msg and "    at " not in msg, msg
    for p in patterns:
        assert p in msg, msg
    return msg


@needs_dawn
def test_unknown_resource_is_named(tmp_path):
    def m(s, d):
        s["frames"][0]["passes"][1]["draws"][0]["bindings"][0]["resource"] = "no_such_ids"
    _raises(tmp_path, m, "composite", "no_such_ids")


@needs_dawn
def test_bad_wgsl_names_the_module(tmp_path):
    def m(s, d):
        (d / SHADERS / "wgsl" / "composite.frag.wgsl").write_text("fn main( {")
    _raises(tmp_path, m, "composite.frag")


@needs_dawn
def test_missing_blob_is_named(tmp_path):
    def m(s, d):
        s["textures"]["ramp"]["data"] = "blobs/nope.bin"
    _raises(tmp_path, m, "ramp", "nope.bin")


@needs_dawn
def test_binding_kind_mismatch_is_named(tmp_path):
    def m(s, d):
        s["frames"][0]["passes"][1]["draws"][0]["bindings"][3] = {
            "set": 1, "binding": 3, "kind": "texture", "resource": "ramp"}
    _raises(tmp_path, m, "composite", "binding 3")


@needs_dawn
def test_declared_but_unbound_resource_stays_out_of_the_layout(tmp_path):
    """naga keeps declarations the entry point never uses (a shared header's resources): one
    that no draw binds is left out of the bind group layout, as exec_vulkan leaves it out."""
    def m(s, d):
        w = d / SHADERS / "wgsl" / "composite.frag.wgsl"
        w.write_text("@group(1) @binding(7)\nvar t_unused: texture_2d<f32>;\n"
                     "@group(2) @binding(0)\nvar<uniform> u_unused: vec4<f32>;\n" + w.read_text())
    res = exec_dawn.execute(build_scene(tmp_path / "s", frames=1, mutate=m))
    assert np.array_equal(res.images[0], expected_image(0))


@needs_dawn
def test_used_but_unbound_resource_is_named(tmp_path):
    def m(s, d):
        del s["frames"][0]["passes"][1]["draws"][0]["bindings"][3]      # the sampler
    _raises(tmp_path, m, "pipeline 'composite'", "@binding(3)")


@needs_dawn
def test_compat_mode_refuses_per_target_blend(tmp_path):
    """Compatibility mode: every colour target must have the same blend state (and write mask),
    so blending only the rgba8 target of an rgba8 + rg32uint MRT pipeline is refused."""
    def m(s, d):
        s["pipelines"]["mesh"]["color"][0]["blend"] = {
            "color": {"op": "add", "src": "one", "dst": "zero"},
            "alpha": {"op": "add", "src": "one", "dst": "zero"}}
    _raises(tmp_path, m, "pipeline 'mesh'", "blend")


@needs_dawn
def test_compat_mode_refuses_per_target_write_mask(tmp_path):
    def m(s, d):
        s["pipelines"]["mesh"]["color"][0]["write_mask"] = "rgb"
    _raises(tmp_path, m, "pipeline 'mesh'", "writeMask")


@needs_dawn
def test_vertex_and_index_buffers_rewritten_per_frame(tmp_path):
    """Frame 1 moves quad B through new vertex data (and a new index buffer) instead of the
    UBO offset: the same image as the UBO-driven frame 1."""
    def m(s, d):
        vb = np.fromfile(d / "blobs/vertices.bin", dtype=np.float32).reshape(-1, 8)
        vb[0:4, 0] += OFFSETS[1]
        vb.tofile(d / "blobs/vertices1.bin")
        ib = np.fromfile(d / "blobs/indices.bin", dtype=np.uint32)
        ib[:6] = [1, 2, 0, 2, 3, 0]                   # quad B's triangles, rotated
        ib.tofile(d / "blobs/indices1.bin")
        f1 = s["frames"][1]
        f1["buffers"] = {"frame": "blobs/frame0.bin", "vertices": "blobs/vertices1.bin",
                         "indices": "blobs/indices1.bin"}
        ubo = np.fromfile(d / "blobs/frame0.bin", dtype=np.uint32)
        ubo[8] = 2                                        # frame tag of frame 1
        ubo.tofile(d / "blobs/frame0_tag2.bin")
        f1["buffers"]["frame"] = "blobs/frame0_tag2.bin"
    res = exec_dawn.execute(build_scene(tmp_path / "s", mutate=m))
    assert np.array_equal(res.images[0], expected_image(0))
    assert np.array_equal(res.images[1], expected_image(1))


@needs_dawn
def test_linear_repeat_sampler(tmp_path):
    """A linear sampler gets a "filtering" layout; sampling the colour target at texel centres
    gives the texel exactly, so only the (ramp) background changes."""
    def m(s, d):
        s["samplers"]["nearest"] = {"filter": "linear", "address": "repeat"}
    img = exec_dawn.execute(build_scene(tmp_path / "s", frames=1, mutate=m)).images[0]
    exp = expected_image(0)
    objects = exp[..., 3] == 255
    assert np.array_equal(img[objects], exp[objects])
    assert not np.array_equal(img[~objects], exp[~objects])


@needs_dawn
def test_add_blend(tmp_path):
    def m(s, d):
        s["pipelines"]["composite"]["color"][0]["blend"] = {
            "color": {"op": "add", "src": "one", "dst": "one"},
            "alpha": {"op": "add", "src": "one", "dst": "one"}}
    img = exec_dawn.execute(build_scene(tmp_path / "s", frames=1, mutate=m)).images[0]
    src = expected_image(0, blend=None).astype(np.int64)
    clear = np.round(np.array(FINAL_CLEAR) * 255).astype(np.int64)
    assert np.array_equal(img, np.minimum(src + clear, 255).astype(np.uint8))


@needs_dawn
def test_compat_flat_takes_the_last_vertex(tmp_path):
    """Compatibility mode has no `@interpolate(flat, first)`: exec_dawn.mjs rewrites naga's
    `@interpolate(flat)` to `flat, either`, and GLES then takes the last vertex of a triangle
    (Vulkan: the first). Flat varyings agree with Vulkan only when constant per primitive."""
    def m(s, d):
        tri = [[-1, -1, 0.5, 1, 1, 1, 1, 0], [-1, 3, 0.5, 1, 1, 1, 2, 0], [3, -1, 0.5, 1, 1, 1, 3, 0]]
        np.array(tri, dtype=np.float32).tofile(d / "blobs/vertices.bin")
        np.array([0, 1, 2], dtype=np.uint32).tofile(d / "blobs/indices.bin")
        s["buffers"]["vertices"]["size"] = 3 * 32
        s["buffers"]["indices"]["size"] = 12
        s["frames"][0]["passes"][0]["draws"][0]["count"] = 3
    img = exec_dawn.execute(build_scene(tmp_path / "s", frames=1, mutate=m)).images[0]
    assert set(np.unique(img[..., 2])) == {3 * 16 + 1}       # id 3: the last vertex (Vulkan: 1)


def _other_executor(name: str):
    try:
        mod = importlib.import_module(f"toonflect_harness.{name}")
    except ImportError as e:
        pytest.skip(f"{name} not importable: {e}")
    ok, why = mod.available()
    if not ok:
        pytest.skip(f"{name} unavailable: {why}")
    return mod


@needs_dawn
@pytest.mark.parametrize("other", ["exec_vulkan", "exec_wgpu"])
def test_same_as_other_runtime_when_there(tmp_path, other):
    """Optional cross-check: exec_vulkan (glslang's SPIR-V on Vulkan, the reference) and
    exec_wgpu (the same WGSL on wgpu), where those executors exist and run here."""
    mod = _other_executor(other)
    d = build_scene(tmp_path / "s")
    a = exec_dawn.execute(d).images
    try:
        b = mod.execute(d).images
    except ExecutorError as e:       # that executor's own trouble, not dawn-wgsl's
        pytest.skip(f"{other} failed on the scene: {e}")
    for f in range(2):
        assert np.array_equal(a[f], b[f]), f"frame {f}: dawn-wgsl and {other} differ"


@needs_dawn
def test_compute_pass_storage_texture_and_buffer(tmp_path):
    """The compute extension exec_vulkan also runs: a "kind": "compute" pass whose dispatch
    writes a storage texture (the frame's output) from a storage buffer."""
    d = tmp_path / "compute"
    (d / "blobs").mkdir(parents=True)
    lut = np.array([10, 20, 30, 40], dtype=np.uint32)
    lut.tofile(d / "blobs/lut.bin")
    script = {
        "version": 1, "width": W, "height": H,
        "textures": {"image": {"width": W, "height": H, "format": "rgba8unorm", "data": None,
                               "sampled": False, "render_target": False, "storage": True}},
        "samplers": {},
        "buffers": {"lut": {"usage": "storage", "size": 16, "data": "blobs/lut.bin"}},
        "shader_modules": {"fill": compile_fixture("fill.comp", d)},
        "pipelines": {"fill": {"compute": "fill"}},
        "frames": [{"buffers": {}, "output": "image", "passes": [
            {"name": "fill", "kind": "compute", "dispatches": [
                {"pipeline": "fill", "groups": [W // 8, H // 8, 1], "bindings": [
                    {"set": 0, "binding": 0, "kind": "storage_texture", "resource": "image"},
                    {"set": 0, "binding": 1, "kind": "storage_buffer", "resource": "lut"}]}]}]}],
    }
    (d / "frame.json").write_text(json.dumps(script))
    img = exec_dawn.execute(d).images[0]
    ys, xs = np.mgrid[0:H, 0:W]
    exp = np.stack([xs * 4, ys * 5, lut[(xs + ys) & 3], np.full_like(xs, 255)], axis=-1)
    assert np.array_equal(img, exp.astype(np.uint8))
