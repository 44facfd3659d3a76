"""Positive controls for GLES validation capture: a shader misuse that Mesa reports through
KHR_debug output must arrive in Result.validation_messages (the Vulkan ones are in
tests/test_exec_vulkan.py; the end-to-end `toonflect render --validation` one is in
tests/test_harness.py). Without them, "validation reported nothing" could mean that the
capture is broken."""
from __future__ import annotations

import importlib.util
import json
import re
import sys
from pathlib import Path

import pytest

FIX = Path(__file__).resolve().parent / "fixtures" / "xruntime"
_spec = importlib.util.spec_from_file_location("xruntime_scene", FIX / "scene.py")
scene = sys.modules.setdefault("xruntime_scene", importlib.util.module_from_spec(_spec))
if not hasattr(scene, "build"):
    _spec.loader.exec_module(scene)

from toonflect_harness import exec_gles  # noqa: E402  (scene.py puts harness/ on sys.path)


@pytest.fixture(scope="module")
def script(tmp_path_factory):
    ok, why = exec_gles.available()
    if not ok:
        pytest.skip(why)
    return scene.build(tmp_path_factory.mktemp("xruntime_validation"))


@pytest.mark.parametrize("glsl", ["glsl300es", "glsl310es"])
def test_gles_debug_output_reports_a_shader_misuse(script, tmp_path, glsl):
    """The post-pass fragment shader, as shipped, plus a local variable read before it is
    written. It still compiles and links (the script runs), but Mesa's GLSL compiler warns
    "`<name>' used uninitialized", which KHR_debug delivers at severity high."""
    import uuid
    fs = json.loads((script.dir / "frame.json").read_text())
    entry = fs["shader_modules"]["post_frag"][glsl]
    src = Path(entry["path"]).read_text()
    assert src.count("void main() {") == 1
    # A name new to every run: Mesa's on-disk shader cache skips the compile, and with it the
    # warning, for a source it has seen before.
    var = f"toonflect_u_{uuid.uuid4().hex[:12]}"
    bad = tmp_path / f"post_uninitialised.{glsl}.frag"
    bad.write_text(src.replace("void main() {", f"void main() {{\n    float {var};\n    {var} = {var} + 1.0;", 1))
    entry["path"] = str(bad)
    d = tmp_path / "script"
    d.mkdir()
    (d / "frame.json").write_text(json.dumps(fs))
    for rel in script.dir.iterdir():                 # blobs are relative to the script folder
        if rel.name != "frame.json":
            (d / rel.name).symlink_to(rel)
    checked = exec_gles.execute(d, glsl=glsl, validation=True)
    assert len(checked.images) == 2
    assert any(re.match(rf"gl high \S+: .*`{var}' used uninitialized", m) for m in checked.validation_messages), \
        checked.validation_messages
    assert exec_gles.execute(d, glsl=glsl).validation_messages == []
    # the shader as shipped: clean
    assert exec_gles.execute(script.dir, glsl=glsl, validation=True).validation_messages == []
