"""The browser runtimes (exec_chromium: headless Debian chromium through Playwright), for real.

* the cross-runtime fixture (tests/fixtures/xruntime) on WebGPU and on WebGL 2: exact pixels in
  Vulkan's conventions (row 0 = the top, texture row 0 = v 0, a clockwise triangle culled, MAX
  blending, texelFetch of rg32uint ids, a repeat sampler), the same FrameScript as every other
  executor;
* a canonical scene against the reference runtime within tests/golden/thresholds.toml, the two
  browser APIs identical to each other (both are SwiftShader);
* broken scripts: a located ExecutorError (the shader module and its file, the resource and its
  blob), one line, no traceback.
Skipped, with the reason, only when chromium or Playwright is missing.
"""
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

from toonflect_harness import compare, exec_chromium, render, runtimes  # noqa: E402
from toonflect_harness.result import ExecutorError  # noqa: E402

APIS = ["webgpu", "webgl2"]
_why = exec_chromium._needs()
pytestmark = pytest.mark.skipif(_why is not None, reason=f"browser runtimes unavailable: {_why}")


@pytest.fixture(scope="module")
def script(tmp_path_factory):
    return scene.build(tmp_path_factory.mktemp("xruntime_chromium"))


@pytest.fixture(scope="module")
def results(script):
    return {api: exec_chromium.execute(script.dir, api=api, validation=True) for api in APIS}


def test_available_names_the_adapter_and_renderer():
    ok, why = exec_chromium.available("webgpu")
    assert ok, why
    assert why.startswith("Chromium WebGPU (core)") and "swiftshader" in why, why
    ok, why = exec_chromium.available("webgl2")
    assert ok, why
    assert "ANGLE" in why and "SwiftShader" in why and "WebGL 2.0" in why, why
    assert runtimes.RUNTIMES["chromium-webgpu"].available()[0] and runtimes.RUNTIMES["chromium-webgl2"].available()[0]
    assert exec_chromium.available("webgl1") == (False, "api must be one of webgpu, webgl2, not 'webgl1'")


@pytest.mark.parametrize("api", APIS)
def test_exact_pixels_orientation_and_winding(results, script, api):
    scene.check(results[api], script, api)
    assert (results[api].images[0] != results[api].images[1]).any()      # frame 1's UBO rewrite


@pytest.mark.parametrize("api", APIS)
def test_timings_device_and_validation(results, api):
    res = results[api]
    assert res.validation_messages == [], res.validation_messages
    t = res.timings
    assert t["pipeline_create_ms"] > 0 and len(t["frames"]) == 2
    for f in t["frames"]:
        assert f["frame_ms"] > 0
        assert [p["name"] for p in f["passes"]] == ["geom", "post"]
        assert all(p["cpu_ms"] >= 0 for p in f["passes"])
    assert {"launch_ms", "page_ms", "load_ms", "device_ms"} <= set(t["startup"]), t["startup"]
    a = t["adapter"]
    if api == "webgpu":
        assert a["feature_level"] == "core" and a["architecture"] == "swiftshader", a
        assert "timestamp-query" in a["features"]
        assert all(p["gpu_ms"] is not None for f in t["frames"] for p in f["passes"])
    else:
        assert "SwiftShader" in a["renderer"] and a["version"].startswith("WebGL 2.0"), a
        assert all(p["gpu_ms"] is None for f in t["frames"] for p in f["passes"])


@pytest.mark.parametrize("api", APIS)
def test_device_substring_is_checked(script, api):
    with pytest.raises(ExecutorError, match=r"chromium-web\w+: the browser's (adapter|renderer) is .*, not 'llvmpipe'"):
        exec_chromium.execute(script.dir, api=api, device="llvmpipe")


def test_canonical_scene_within_the_thresholds(tmp_path):
    names = [runtimes.REFERENCE, "chromium-webgpu", "chromium-webgl2"]
    run = render.render_scene("toon-basics", names, tmp_path, log=lambda m: None)
    assert not run.errors, run.errors
    th = compare.load_thresholds(Path(__file__).resolve().parent / "golden" / "thresholds.toml")
    ref = run.images[runtimes.REFERENCE]
    assert len(ref) == 2
    for rt in names[1:]:
        assert len(run.images[rt]) == len(ref), rt
        lim = compare.limits_for(th, "toon-basics", rt, "reference")
        for i, img in enumerate(run.images[rt]):
            c = compare.compare(ref[i], img, lim["pixel_threshold"])
            assert not c.failures(lim), (rt, i, c.failures(lim))
        assert "SwiftShader" in run.timings[rt]["device"] or "swiftshader" in run.timings[rt]["device"]
    # WebGPU and WebGL 2 are both SwiftShader's Vulkan: the same picture, bit for bit
    for a, b in zip(run.images["chromium-webgpu"], run.images["chromium-webgl2"]):
        assert np.array_equal(a, b)


def _broken(script, tmp_path, edit) -> Path:
    d = tmp_path / "broken"
    shutil.copytree(script.dir, d)
    fs = json.loads((d / "frame.json").read_text())
    edit(fs, d)
    (d / "frame.json").write_text(json.dumps(fs))
    return d


def _raises(d, api, *parts):
    with pytest.raises(ExecutorError) as e:
        exec_chromium.execute(d, api=api)
    msg = str(e.value)
    assert "\n" not in msg and "Traceback" not in msg and "    at " not in msg, msg
    for p in parts:
        assert p in msg, msg
    return msg


@pytest.mark.parametrize("api", APIS)
def test_bad_shader_names_the_module_and_its_file(script, tmp_path, api):
    target = "wgsl" if api == "webgpu" else "glsl300es"

    def edit(fs, d):
        bad = d / f"bad.{target}"
        bad.write_text("fn main( {" if api == "webgpu" else
                       "#version 300 es\nprecision highp float;\nout vec4 c;\nvoid main() { c = undefined_thing; }\n")
        fs["shader_modules"]["post_frag"][target]["path"] = str(bad)
    msg = _raises(_broken(script, tmp_path, edit), api, f"chromium-{api}: ", "post_frag", f"bad.{target}")
    if api == "webgl2":
        assert "undefined_thing" in msg


@pytest.mark.parametrize("api", APIS)
def test_missing_blob_names_the_resource(script, tmp_path, api):
    def edit(fs, d):
        fs["textures"]["pattern"]["data"] = "blobs/nope.bin"
    _raises(_broken(script, tmp_path, edit), api, "texture 'pattern'", "nope.bin", "HTTP 404")


def test_missing_binding_names_the_draw(script, tmp_path):
    def edit(fs, d):
        for fr in fs["frames"]:
            fr["passes"][1]["draws"][0]["bindings"].pop()          # the post pass's last binding
    _raises(_broken(script, tmp_path, edit), "webgl2", "frame 0 pass 'post' draw 0", "binding")
