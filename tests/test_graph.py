"""The frame graph: a core that names no technique, versions and culls by reads and writes,
and a plan.json that shows passes, edges and what was culled and why."""
from __future__ import annotations

import io
import json
import re
import sys
import tokenize

import pytest

from conftest import ROOT, toonflect

sys.path[:0] = [str(ROOT / "harness"), str(ROOT / "toolchain")]
from toonflect_harness import planner, techniques                 # noqa: E402
from toonflect_harness.graph import FrameGraph, GraphError, Node   # noqa: E402
from toonflect_harness.scenes import resolve_scene                 # noqa: E402

CORE = ["graph.py", "planner.py", "emit.py", "technique.py", "reflect.py"]


def _code_words(path):
    """Identifiers and words inside string literals of a Python file, docstrings and comments left out."""
    toks = list(tokenize.generate_tokens(io.StringIO(path.read_text()).readline))
    words = []
    prev = None
    for t in toks:
        if t.type == tokenize.STRING:
            is_doc = prev is None or prev.type in (tokenize.INDENT, tokenize.DEDENT, tokenize.NEWLINE) \
                or (prev.type == tokenize.OP and prev.string == ":")
            if not is_doc:
                words += [(t.start[0], w) for w in re.findall(r"[A-Za-z_]+", t.string)]
        elif t.type == tokenize.NAME:
            words.append((t.start[0], t.string))
        if t.type not in (tokenize.NL, tokenize.COMMENT):
            prev = t
    return words


def test_the_core_names_no_technique():
    names = set(techniques.REGISTRY) | {p.name for p in (ROOT / "shaders").iterdir() if p.is_dir()}
    assert {"toon", "outline", "mirror"} <= names
    hits = []
    for f in CORE:
        path = ROOT / "harness" / "toonflect_harness" / f
        for line, w in _code_words(path):
            if w in names:
                hits.append(f"{f}:{line}: {w}")
    assert not hits, hits


def test_every_shader_folder_that_draws_has_a_technique_module():
    for d in sorted((ROOT / "shaders").iterdir()):
        if d.is_dir():
            assert d.name in techniques.REGISTRY, f"shaders/{d.name} has no harness/toonflect_harness/techniques/{d.name}.py"


def _n(name, **kw):
    return Node(name, **kw)


def test_versions_bind_each_reader_to_the_write_before_it():
    g = FrameGraph()
    g.add(_n("a", writes=("ids", "color")))
    g.add(_n("a_use", reads=("ids",), writes=("mask",)))
    g.add(_n("b", writes=("ids",), modifies=("color",)))
    g.add(_n("b_use", reads=("ids", "mask"), modifies=("color",)))
    kept = g.compile(["color"])
    assert [n.name for n in kept] == ["a", "a_use", "b", "b_use"]
    d = {p["name"]: p for p in g.dump()["passes"]}
    assert d["a_use"]["reads"] == ["ids@1"] and d["b_use"]["reads"] == ["ids@2", "mask@1", "color@2"]
    # write after read: b overwrites ids, so it must run after a_use read the first version
    assert {"from": "a", "to": "a_use", "resource": "ids@1", "kept": True} in g.dump()["edges"]


def test_dead_passes_are_culled_back_from_the_output_with_a_reason():
    g = FrameGraph()
    g.add(_n("reflect.shade", writes=("reflection",)))
    g.add(_n("reflect.post", reads=("reflection",), modifies=("reflection",)))
    g.add(_n("shade", writes=("color",)))                 # the mirror draw that read it was culled
    g.add(_n("unused_probe", reads=("color",), writes=("probe",)))
    kept = g.compile(["color"])
    assert [n.name for n in kept] == ["shade"]
    culled = {p["name"]: p for p in g.dump()["passes"] if not p["kept"]}
    assert set(culled) == {"reflect.shade", "reflect.post", "unused_probe"}
    assert all("nothing kept reads" in p["why"] for p in culled.values())
    # without culling (--no-skip) everything runs, in order
    g2 = FrameGraph()
    for n in ("x", "y"):
        g2.add(_n(n, writes=(n,)))
    g2.add(_n("color", writes=("color",)))
    assert [n.name for n in g2.compile(["color"], cull=False)] == ["x", "y", "color"]


def test_a_read_of_nothing_and_a_missing_output_are_errors():
    g = FrameGraph()
    with pytest.raises(GraphError, match="reads 'ids', which no earlier pass writes"):
        g.add(_n("dilate", reads=("ids",)))
    g.add(_n("shade", writes=("color",)))
    with pytest.raises(GraphError, match="two passes named"):
        g.add(_n("shade", writes=("color",)))
    with pytest.raises(GraphError, match="frame output mask"):
        g.compile(["mask"])


def test_planar_mirror_graph_culls_the_mirror_that_faces_away(tmp_path):
    plan = planner.decide(resolve_scene("planar-mirror"))
    for f in plan.frames:
        dump = f.graph.dump()
        passes = {p["name"]: p for p in dump["passes"]}
        assert passes["reflect.mirror.shade"]["kept"] and not passes["reflect.back_mirror.shade"]["kept"]
        assert "nothing kept reads" in passes["reflect.back_mirror.shade"]["why"]
        # the mirror's draw in the main view reads its reflection after the reflection's outlines
        assert {"from": "reflect.mirror.outline_composite", "to": "shade",
                "resource": "reflection.mirror@2", "kept": True} in dump["edges"]
        assert any(s.startswith("shade draw back_mirror:") and "faces away" in s for s in f.skipped)
    em = planner.emit(plan, planner.Manifest(ROOT / "targets"))
    assert "reflection.back_mirror" not in em.script["textures"]
    # render writes the graph into plan.json
    toonflect("render", "--scene", "planar-mirror", "--runtime", "vulkan-spirv", "--out", tmp_path, check=0)
    pj = json.loads((tmp_path / "planar-mirror" / "plan.json").read_text())
    g0 = pj["frames"][0]["graph"]
    assert g0["outputs"] == ["color"] and g0["edges"]
    assert any(not p["kept"] and p["why"] for p in g0["passes"])


def test_params_come_from_the_technique_declarations():
    for name, t in techniques.REGISTRY.items():
        for p in t.params:
            assert p.doc, f"{name}.{p.name} has no doc"
            assert p.describe()
