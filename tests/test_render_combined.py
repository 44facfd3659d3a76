"""The render proof of what `toonflect compile` changes in a program (issue 8), on all 9
runtimes (every one in runtimes.RUNTIMES, the browsers included), each bit-exact with the
pixels computed in the fixture (tests/fixtures/combined/scene.py), so equal to the
reference too:
- combined image samplers, 2D and cube (split into texture + sampler for every target but
  SPIR-V; the cube a FrameScript "cube" texture);
- a specialization constant at its default (WGSL override, folded for HLSL and GLSL ES);
- a push constant block (Vulkan push constants, WGSL var<immediate> on wgpu and Dawn, a
  plain uniform on GLES);
- the gap fills: inverse() (naga's HLSL writer, rendered on vulkan-hlsl), struct-typed
  varyings, an array of combined samplers (one variable per element for naga's targets,
  a descriptor array on SPIR-V), signed modulo (integer operations for naga's targets) and
  input attachments (the subpass's inputs on SPIR-V, textures fetched at the fragment on
  naga's targets).
"""
from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import numpy as np
import pytest

FIX = Path(__file__).resolve().parent / "fixtures" / "combined"
_spec = importlib.util.spec_from_file_location("combined_scene", FIX / "scene.py")
scene = sys.modules.setdefault("combined_scene", importlib.util.module_from_spec(_spec))
if not hasattr(scene, "build"):
    _spec.loader.exec_module(scene)

from toonflect_harness import runtimes  # noqa: E402  (scene.py puts harness/ on sys.path)
from toonflect_harness.result import ExecutorError  # noqa: E402

SCRIPTS = ("combined", "cube", "push", "inverse", "varyings", "arrays", "modulo", "subpass")


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    root = tmp_path_factory.mktemp("combined")
    return {name: scene.build(root / name, name) for name in SCRIPTS}


def _run(built, name, rt_name, tmp_path):
    rt = runtimes.RUNTIMES[rt_name]
    ok, why = rt.available()
    if not ok:
        pytest.skip(f"{rt_name}: {why}")
    b = built[name]
    out = runtimes.prepare(rt, b["script"], b["dir"], tmp_path / rt_name)
    return rt.module().execute(out, validation=True, **rt.kwargs), json.loads((out / "frame.json").read_text())


@pytest.mark.parametrize("rt_name", list(runtimes.RUNTIMES))
@pytest.mark.parametrize("name", SCRIPTS)
def test_bit_exact_with_the_computed_pixels(built, name, rt_name, tmp_path):
    res, prepared = _run(built, name, rt_name, tmp_path)
    assert res.validation_messages == []
    want = scene.expected(name)
    got = res.images[0]
    assert got.shape == want.shape and int(np.abs(got.astype(int) - want.astype(int)).max()) == 0, (got[0, :2], want[0, :2])
    kinds = [b["kind"] for b in prepared["frames"][0]["passes"][0]["draws"][0]["bindings"]]
    if name in ("combined", "cube"):   # SPIR-V binds the combined sampler, every other target the split
        assert kinds == (["combined_image_sampler"] if rt_name == "vulkan-spirv" else ["texture", "sampler"])
    if name == "subpass":   # SPIR-V: input attachments of the pass; the others: textures
        assert kinds == (["input_attachment"] * 2 if rt_name == "vulkan-spirv" else ["texture"] * 2)
        assert ("inputs" in prepared["frames"][0]["passes"][0]) == (rt_name == "vulkan-spirv")
    if name == "arrays":    # SPIR-V: the array's 3 elements at binding 0; the others: each element's own
        bs = [b for b in prepared["frames"][0]["passes"][0]["draws"][0]["bindings"] if b["kind"] != "uniform_buffer"]
        if rt_name == "vulkan-spirv":
            assert [(b["binding"], b["array_element"]) for b in bs] == [(0, 0), (0, 1), (0, 2)]
        else:
            assert [(b["kind"], b["binding"]) for b in bs] == [("texture", 0), ("sampler", 100), ("texture", 2),
                                                               ("sampler", 102), ("texture", 3), ("sampler", 103)]


def test_the_manifest_says_what_each_target_made_of_them(built):
    m = built["combined"]["manifest"]["shaders"]
    spec = m["combined.frag"]["spec_constants"][0]
    assert (spec["id"], spec["name"], spec["default"]) == (0, "CHANNEL", 2)
    assert spec["targets"]["wgsl"] == {"override": True, "id": 0}
    assert all(spec["targets"][t] == {"folded": 2} for t in ("hlsl", "glsl300es", "glsl310es"))
    cs = m["combined.frag"]["combined_samplers"][0]
    assert (cs["binding"], cs["sampler_binding"]) == (0, 100)
    assert cs["targets"]["hlsl"]["texture"]["register"] == "t0"
    assert cs["targets"]["hlsl"]["sampler"]["heap"] == "nagaSamplerHeap"   # naga's sampler heap, index 100
    assert cs["targets"]["hlsl"]["sampler"]["index"] == 100
    cube = m["cube.frag"]["combined_samplers"][0]
    assert (cube["name"], cube["binding"], cube["sampler_binding"]) == ("env", 1, 101)
    assert "texture_cube<f32>" in (built["cube"]["dir"].parent / "compiled" / "pack" / "wgsl" / "cube.frag.wgsl").read_text()
    pc = m["push.frag"]["push_constants"]
    assert [(x["name"], x["offset"]) for x in pc["members"]] == [("tint", 0), ("scale", 16)]
    assert m["push.frag"]["targets"]["glsl300es"]["push_constant"] == "_immediates_binding_fs"
    arr = m["arrays.frag"]["texture_arrays"][0]
    assert (arr["name"], arr["size"], [e["binding"] for e in arr["elements"]]) == ("texs", 3, [0, 2, 3])
    assert all("texture_arrays" in m["arrays.frag"]["targets"][t]["gap_fills"] for t in ("wgsl", "hlsl", "glsl300es", "glsl310es"))
    assert all(m["modulo.frag"]["targets"][t]["gap_fills"] == ["signed_modulo"] for t in ("wgsl", "hlsl", "glsl300es", "glsl310es"))
    assert all(m["subpass.frag"]["targets"][t]["gap_fills"] == ["subpass_input"] for t in ("wgsl", "hlsl", "glsl300es", "glsl310es"))


def test_an_array_element_missing_from_the_draw_is_a_located_error(built, tmp_path):
    rt = runtimes.RUNTIMES["vulkan-spirv"]
    ok, why = rt.available()
    if not ok:
        pytest.skip(why)
    b = built["arrays"]
    for change, pattern in (
            (lambda bs: bs.pop(2), r"uses set 0 binding 0, an array of 3; the draw does not bind element\(s\) \[2\]"),
            (lambda bs: bs[1].update(array_element=3), r"binding 1 \(set 0, binding 0\): array_element 3 is not an element of the shader's array of 3"),
            (lambda bs: bs[1].update(array_element=0), r"set 0 binding 0 element 0 is bound twice")):
        script = json.loads(json.dumps(b["script"]))
        change(script["frames"][0]["passes"][0]["draws"][0]["bindings"])
        out = runtimes.prepare(rt, script, b["dir"], tmp_path / "bad")
        with pytest.raises(ExecutorError, match=pattern):
            rt.module().execute(out)


def test_input_attachments_that_do_not_match_the_pass_are_located_errors(built, tmp_path):
    rt = runtimes.RUNTIMES["vulkan-spirv"]
    ok, why = rt.available()
    if not ok:
        pytest.skip(why)
    b = built["subpass"]

    def swap(s):
        p = s["frames"][0]["passes"][0]
        p["inputs"] = p["inputs"][::-1]

    def drop(s):
        s["frames"][0]["passes"][0]["inputs"].pop()

    def not_sampled(s):
        s["textures"]["light"]["sampled"] = False
    for change, pattern in (
            (swap, r"binding 0 \(set 0, binding 0\): the shader reads input_attachment_index 0 there; 'albedo' is the pass's input 1"),
            (drop, r"binding 1 \(set 0, binding 1\): texture 'light' is not one of the pass's inputs \['albedo'\]"),
            (not_sampled, r"input 1: texture 'light' is not declared \"sampled\": true")):
        script = json.loads(json.dumps(b["script"]))
        change(script)
        out = runtimes.prepare(rt, script, b["dir"], tmp_path / "bad")
        with pytest.raises(ExecutorError, match=pattern):
            rt.module().execute(out)


def test_push_constants_missing_from_the_draw_is_a_located_error(built, tmp_path):
    rt = runtimes.RUNTIMES["vulkan-spirv"]
    ok, why = rt.available()
    if not ok:
        pytest.skip(why)
    b = built["push"]
    script = json.loads(json.dumps(b["script"]))
    del script["frames"][0]["passes"][0]["draws"][0]["push_constants"]
    out = runtimes.prepare(rt, script, b["dir"], tmp_path / "bad")
    with pytest.raises(ExecutorError, match=r"pipeline 'push' has push constants; the draw gives no \"push_constants\" blob"):
        rt.module().execute(out)
    del script["pipelines"]["push"]["push_constants"]
    out = runtimes.prepare(rt, script, b["dir"], tmp_path / "bad2")
    with pytest.raises(ExecutorError, match=r"uses push constants; pipeline 'push' declares no"):
        rt.module().execute(out)


@pytest.fixture(scope="module")
def index_script(tmp_path_factory):
    return scene.build(tmp_path_factory.mktemp("index"), "index")


@pytest.mark.parametrize("rt_name", list(runtimes.RUNTIMES))
def test_first_vertex_and_first_instance_per_target(index_script, rt_name, tmp_path):
    """gl_VertexIndex counts from the draw's first vertex on every runtime, gl_InstanceIndex
    from its first instance on every runtime that has base-instance draws (GLES and WebGL 2
    have none: a located error). vulkan-hlsl included: glslang maps SV_VertexID / SV_InstanceID to Vulkan's
    VertexIndex / InstanceIndex, which include the bases (D3D's do not: docs/targets/hlsl)."""
    rt = runtimes.RUNTIMES[rt_name]
    ok, why = rt.available()
    if not ok:
        pytest.skip(f"{rt_name}: {why}")
    gles = rt_name.startswith("gles") or rt_name == "chromium-webgl2"      # no base-instance draws
    script = json.loads(json.dumps(index_script["script"]))
    if gles:
        script["frames"] = script["frames"][:1]
    out = runtimes.prepare(rt, script, index_script["dir"], tmp_path / "ok")
    res = rt.module().execute(out, validation=True, **rt.kwargs)
    assert res.validation_messages == []
    for fi, img in enumerate(res.images):
        assert (img == scene.expected("index", fi)).all(), (fi, img[0, 0])
    assert len(res.images) == (1 if gles else 2)
    if gles:
        script = json.loads(json.dumps(index_script["script"]))
        out = runtimes.prepare(rt, script, index_script["dir"], tmp_path / "bad")
        with pytest.raises(ExecutorError, match="first_instance 3: (OpenGL ES|WebGL 2) has no base-instance draws"):
            rt.module().execute(out, **rt.kwargs)
