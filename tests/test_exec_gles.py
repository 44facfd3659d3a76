"""exec_gles: the cross-runtime fixture (tests/fixtures/xruntime) on OpenGL ES 3.2 / llvmpipe,
both GLSL ES 300 and 310 as naga writes them: exact pixels, identical images, timings, errors."""
from __future__ import annotations

import importlib.util
import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

FIX = Path(__file__).resolve().parent / "fixtures" / "xruntime"
_spec = importlib.util.spec_from_file_location("xruntime_scene", FIX / "scene.py")
scene = sys.modules.setdefault("xruntime_scene", importlib.util.module_from_spec(_spec))
if not hasattr(scene, "build"):
    _spec.loader.exec_module(scene)

from toonflect_harness import exec_gles  # noqa: E402  (scene.py puts harness/ on sys.path)
from toonflect_harness.result import ExecutorError, Result  # noqa: E402

GLSL = ["glsl300es", "glsl310es"]


@pytest.fixture(scope="module")
def script(tmp_path_factory):
    ok, why = exec_gles.available()
    if not ok:
        pytest.skip(why)
    return scene.build(tmp_path_factory.mktemp("xruntime_gles"))


@pytest.fixture(scope="module")
def results(script):
    return {g: exec_gles.execute(script.dir, glsl=g, validation=True) for g in GLSL}


def test_available_names_llvmpipe():
    ok, why = exec_gles.available()
    if not ok:
        pytest.skip(why)
    assert "llvmpipe" in why and "OpenGL ES 3.2" in why


@pytest.mark.parametrize("glsl", GLSL)
def test_exact_pixels(results, script, glsl):
    res = results[glsl]
    assert isinstance(res, Result)
    assert "llvmpipe" in res.device
    scene.check(res, script, glsl)


def test_300es_and_310es_identical(results):
    assert len(results["glsl300es"].images) == len(results["glsl310es"].images) > 0
    for a, b in zip(results["glsl300es"].images, results["glsl310es"].images):
        assert int(np.abs(a.astype(int) - b.astype(int)).max()) == 0


def test_frames_differ_by_uniform_rewrite(results):
    a, b = results["glsl300es"].images
    assert (a != b).any()


@pytest.mark.parametrize("glsl", GLSL)
def test_timings_and_validation(results, glsl):
    res = results[glsl]
    t = res.timings
    assert t["pipeline_create_ms"] > 0
    assert len(t["frames"]) == 2
    for f in t["frames"]:
        assert f["frame_ms"] > 0
        assert [p["name"] for p in f["passes"]] == ["geom", "post"]
        for p in f["passes"]:
            assert p["cpu_ms"] > 0
            assert p["gpu_ms"] is None or p["gpu_ms"] >= 0
    # GL_EXT_disjoint_timer_query is present on Mesa llvmpipe
    assert all(p["gpu_ms"] is not None for f in t["frames"] for p in f["passes"])
    assert res.validation_messages == [], res.validation_messages


def test_instance_names_accepted(script, tmp_path):
    """uniform_blocks[].name may also be the name of naga's one block member (_group_G_binding_B_fs)."""
    d = tmp_path / "inst"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    for m in fs["shader_modules"].values():
        e = m["glsl300es"]
        for ub in e["uniform_blocks"]:
            ub["name"] = f"_group_{ub['set']}_binding_{ub['binding']}_{'vs' if m['stage'] == 'vertex' else 'fs'}"
    (d / "frame.json").write_text(json.dumps(fs))
    scene.check(exec_gles.execute(d), script, "instance names")


def test_compile_error_names_file_and_log(script, tmp_path):
    d = tmp_path / "bad"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    bad = d / "bad.frag"
    bad.write_text("#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = undefined_thing; }\n")
    fs["shader_modules"]["post_frag"]["glsl300es"]["path"] = str(bad)
    (d / "frame.json").write_text(json.dumps(fs))
    with pytest.raises(ExecutorError) as e:
        exec_gles.execute(d)
    assert "bad.frag" in str(e.value) and "undefined_thing" in str(e.value)


def test_missing_binding_is_an_error(script, tmp_path):
    d = tmp_path / "nobind"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    for fr in fs["frames"]:
        fr["passes"][1]["draws"][0]["bindings"].pop()          # drop the Post UBO
    (d / "frame.json").write_text(json.dumps(fs))
    with pytest.raises(ExecutorError, match="set 2 binding 2"):
        exec_gles.execute(d)


def test_matches_vulkan_if_present(script, results):
    try:
        from toonflect_harness import exec_vulkan
    except Exception as e:  # written by another engineer; optional here
        pytest.skip(f"exec_vulkan not importable: {e}")
    ok, why = exec_vulkan.available()
    if not ok:
        pytest.skip(why)
    vk = exec_vulkan.execute(script.dir)
    assert len(vk.images) == len(results["glsl300es"].images) > 0
    for a, b in zip(vk.images, results["glsl300es"].images):
        assert int(np.abs(a.astype(int) - b.astype(int)).max()) == 0


@pytest.mark.parametrize("kind", ["ids_preloaded", "depth_preloaded"])
def test_initial_texture_data(script, tmp_path, kind):
    """Integer and depth textures with initial data are uploaded as they are."""
    d = scene.variant(script, tmp_path / kind, kind)
    scene.check(exec_gles.execute(d), script, kind)


def test_unknown_uniform_block_name_is_an_error(script, tmp_path):
    d = tmp_path / "badname"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    fs["shader_modules"]["post_frag"]["glsl300es"]["uniform_blocks"][0]["name"] = "NoSuchBlock"
    (d / "frame.json").write_text(json.dumps(fs))
    with pytest.raises(ExecutorError, match="NoSuchBlock"):
        exec_gles.execute(d)


def test_fresh_process_execute(script):
    """execute() as the first call of a process (no available() before it, no env set up)."""
    import os
    import subprocess
    env = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "EGL_PLATFORM")}
    code = ("import sys; sys.path.insert(0, sys.argv[1]); "
            "from toonflect_harness import exec_gles; "
            "r = exec_gles.execute(sys.argv[2]); print(r.images[0].shape, r.device)")
    p = subprocess.run([sys.executable, "-c", code, str(scene.REPO / "harness"), str(script.dir)],
                       capture_output=True, text=True, env=env, timeout=120)
    assert p.returncode == 0, p.stderr
    assert "(48, 64, 4)" in p.stdout and "llvmpipe" in p.stdout
