"""exec_wgpu: the cross-runtime fixture (tests/fixtures/xruntime) as naga's WGSL through
wgpu-py on lavapipe: exact pixels, identical to GLES (300 es, 310 es) and, when its executor
is there, to Vulkan; timings; errors."""
from __future__ import annotations

import importlib.util
import json
import shutil
import struct
import sys
from pathlib import Path

import numpy as np
import pytest

FIX = Path(__file__).resolve().parent / "fixtures" / "xruntime"
_spec = importlib.util.spec_from_file_location("xruntime_scene", FIX / "scene.py")
scene = sys.modules.setdefault("xruntime_scene", importlib.util.module_from_spec(_spec))
if not hasattr(scene, "build"):
    _spec.loader.exec_module(scene)

from toonflect_harness import exec_wgpu  # noqa: E402  (scene.py puts harness/ on sys.path)
from toonflect_harness.result import ExecutorError, Result  # noqa: E402


@pytest.fixture(scope="module")
def script(tmp_path_factory):
    ok, why = exec_wgpu.available()
    if not ok:
        pytest.skip(why)
    return scene.build(tmp_path_factory.mktemp("xruntime_wgpu"))


@pytest.fixture(scope="module")
def result(script):
    return exec_wgpu.execute(script.dir, validation=True)


def _maxdiff(a, b):
    return int(np.abs(a.astype(int) - b.astype(int)).max())


def test_available_is_lavapipe_on_vulkan():
    ok, why = exec_wgpu.available()
    if not ok:
        pytest.skip(why)
    assert "llvmpipe" in why and "Vulkan" in why


def test_exact_pixels(result, script):
    assert isinstance(result, Result)
    assert "llvmpipe" in result.device and "Vulkan" in result.device
    scene.check(result, script, "wgpu")


def test_timings_and_validation(result):
    t = result.timings
    assert t["pipeline_create_ms"] > 0
    assert len(t["frames"]) == 2
    for f in t["frames"]:
        assert f["frame_ms"] > 0
        assert [p["name"] for p in f["passes"]] == ["geom", "post"]
        for p in f["passes"]:
            assert p["cpu_ms"] > 0
            # lavapipe has timestamp-query
            assert p["gpu_ms"] is not None and 0 <= p["gpu_ms"] <= p["cpu_ms"] + 1.0, p
    assert result.validation_messages == [], result.validation_messages


@pytest.mark.parametrize("glsl", ["glsl300es", "glsl310es"])
def test_identical_to_gles(result, script, glsl):
    from toonflect_harness import exec_gles
    ok, why = exec_gles.available()
    if not ok:
        pytest.skip(why)
    gles = exec_gles.execute(script.dir, glsl=glsl)
    assert len(result.images) == len(gles.images) == 2
    for a, b in zip(result.images, gles.images):
        assert _maxdiff(a, b) == 0
    # including triangle D's interpolated gradient, which has no exact expectation
    assert len(result.images) == len(gles.images) == 2


def test_identical_to_vulkan_if_present(result, script):
    try:
        from toonflect_harness import exec_vulkan
    except Exception as e:  # written by another engineer; optional here
        pytest.skip(f"exec_vulkan not importable: {e}")
    ok, why = exec_vulkan.available()
    if not ok:
        pytest.skip(why)
    vk = exec_vulkan.execute(script.dir)
    assert len(result.images) == len(vk.images) > 0
    for a, b in zip(result.images, vk.images):
        assert _maxdiff(a, b) == 0


def test_depth_initial_data_and_linear_sampler(script, tmp_path):
    """A depth32float with initial data (drawn through frag_depth) and a linear sampler."""
    d = tmp_path / "depthdata"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    # depth 0.3 everywhere, loaded instead of cleared: quad B (z 0.5) fails, A (0.25) passes
    (d / "blobs" / "depth.bin").write_bytes(struct.pack("<f", 0.3) * (scene.W * scene.H))
    fs["textures"]["depth"]["data"] = "blobs/depth.bin"
    fs["samplers"]["tile"]["filter"] = "linear"
    fs["frames"] = fs["frames"][:1]
    fs["frames"][0]["passes"][0]["depth"]["clear"] = None
    (d / "frame.json").write_text(json.dumps(fs))
    img = exec_wgpu.execute(d).images[0]
    x0, y0, x1, y1 = scene.RECT_B
    ax0, ay0, ax1, ay1 = scene.RECT_A0
    assert (img[y1 - 2, x1 - 2, :3] != [51, 153, 255]).any()           # B hidden by depth 0.3
    assert img[ay0 + 1, ax0 + 1, 0] == 204                              # A drawn
    from toonflect_harness import exec_gles
    ok, _ = exec_gles.available()
    if ok:
        assert _maxdiff(img, exec_gles.execute(d).images[0]) == 0


def test_bad_wgsl_is_an_executor_error(script, tmp_path):
    d = tmp_path / "bad"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    bad = d / "bad.wgsl"
    bad.write_text("@fragment fn main() -> @location(0) vec4<f32> { return undefined_thing; }\n")
    fs["shader_modules"]["post_frag"]["wgsl"]["path"] = str(bad)
    (d / "frame.json").write_text(json.dumps(fs))
    with pytest.raises(ExecutorError) as e:
        exec_wgpu.execute(d)
    assert "post_frag" in str(e.value) and "undefined_thing" in str(e.value)


def test_unknown_adapter_is_an_executor_error(script):
    with pytest.raises(ExecutorError, match="no Vulkan adapter"):
        exec_wgpu.execute(script.dir, device="no-such-gpu")


@pytest.mark.parametrize("kind", ["ids_preloaded", "depth_preloaded"])
def test_initial_texture_data(script, tmp_path, kind):
    """Integer and depth textures with initial data are uploaded as they are."""
    d = scene.variant(script, tmp_path / kind, kind)
    scene.check(exec_wgpu.execute(d), script, kind)


def test_missing_binding_is_an_error(script, tmp_path):
    d = tmp_path / "nobind"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    for fr in fs["frames"]:
        fr["passes"][1]["draws"][0]["bindings"].pop()          # drop the Post UBO
    (d / "frame.json").write_text(json.dumps(fs))
    with pytest.raises(ExecutorError, match=r"(?s)render pipeline 'post'.*group: 2, binding: 2"):
        exec_wgpu.execute(d)


def test_fresh_process_execute(script):
    """execute() as the first call of a process (no available() before it, no env set up)."""
    import os
    import subprocess
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "EGL_PLATFORM")}
    code = ("import sys; sys.path.insert(0, sys.argv[1]); "
            "from toonflect_harness import exec_wgpu; "
            "r = exec_wgpu.execute(sys.argv[2]); print(r.images[0].shape, r.device)")
    p = subprocess.run([sys.executable, "-c", code, str(scene.REPO / "harness"), str(script.dir)],
                       capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "(48, 64, 4)" in p.stdout and "llvmpipe" in p.stdout
