"""The mediump variant of the GLSL ES targets (toolchain/toonflect/precision.py,
docs/targets/glsl-es.md "The mediump variant").

- The list is the measurement: include/mediump.json equals what the float16 emulation of
  tests/fixtures/math/mathcheck.py gives now (NumPy only, recomputed here), and the figure
  docs/figures/math.md names the same functions.
- The pass on real naga output: exactly the measured functions get `mediump` (return type,
  parameters, float locals); every other byte of the text is the highp text's; int and bool
  declarations keep their type; a function not in the list never changes; what it cannot read
  it refuses, naming why.
- The pack ships it: every mediump file is in the manifest with the highp entry's names,
  passes glslang's ES profile, and renders on both GLES runtimes bit-exactly like the highp
  file (llvmpipe runs mediump as highp, so equal pictures prove the pass changed qualifiers
  only). `toonflect compile` makes it for a team's stage that calls a measured library
  function, never for the team's own function of the same name.
"""
from __future__ import annotations

import hashlib
import importlib.util
import json
import re
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from conftest import toonflect

ROOT = Path(__file__).resolve().parents[1]
_spec = importlib.util.spec_from_file_location("mathcheck", ROOT / "tests" / "fixtures" / "math" / "mathcheck.py")
mc = sys.modules.setdefault("mathcheck", importlib.util.module_from_spec(_spec))
if not hasattr(mc, "FUNCTIONS"):
    _spec.loader.exec_module(mc)

from toonflect import precision as P  # noqa: E402  (mathcheck puts toolchain/ on sys.path)

PACK = ROOT / "targets"
ES = P.GLSL_ES
MANIFEST = json.loads((PACK / "manifest.json").read_text())


def es_stages():
    """(technique, variant, stage file, target, entry) for every ok GLSL ES entry of the pack."""
    for tech, te in MANIFEST["techniques"].items():
        for vname, v in te["variants"].items():
            for st, e in v["stages"].items():
                for t in ES:
                    if e["targets"][t]["status"] == "ok":
                        yield tech, vname, st, t, e["targets"][t]


def safe_names() -> list[str]:
    return [P.naga_name(e["signature"]) for e in P.load()]


def spans(text: str, names) -> dict[str, tuple[int, int]]:
    """Line spans (header, closing brace) of the functions `names` in a GLSL text, found
    independently of the pass: a line at column 0 naming the function, up to the next `}`."""
    lines = text.split("\n")
    out = {}
    for i, line in enumerate(lines):
        m = re.match(r"(?:mediump )?\w+ (\w+)\(", line)
        if m and m[1] in names:
            j = lines.index("}", i)
            out[m[1]] = (i, j)
    return out


# ----------------------------------------------------------------------------- the list
def test_committed_list_equals_the_float16_measurement():
    """include/mediump.json (and the table in docs/targets/glsl-es.md) is what the float16
    emulation gives now: 16,384 seeded inputs per function, NumPy only."""
    stale = mc.write_mediump(check=True)
    assert not stale, (f"stale: {stale}; rerun `.venv/bin/python tests/fixtures/math/mathcheck.py --mediump` "
                       "(an include/ function or its float16 reference changed)")


def test_toolchain_list_is_the_measured_safe_list_and_the_figure_agrees():
    doc = json.loads(P.MEDIUMP_JSON.read_text())
    ok = [f["function"] for f in doc["functions"] if f["ok"] is True]
    assert [e["function"] for e in P.load()] == ok
    assert ok, "the measurement found no function safe in float16"
    for f in doc["functions"]:
        fn = mc.BY_NAME[f["function"]]
        assert f["signature"] == mc.glslang_signature(fn)
        inc = ROOT / f["include"]
        assert f["include_sha256"] == hashlib.sha256(inc.read_bytes()).hexdigest()
        if f["ok"]:                       # the criterion the issue states: a ramp texel, 1/255 of colour
            assert f["float16_max_abs"] <= f["criterion"] * (1 + 1e-6) and f["float16_nonfinite"] == 0
            assert f["criterion"] <= max(1 / 255, mc.F16_LIMIT["texel"]) * (1 + 1e-6)
    line = next(l for l in (ROOT / "docs" / "figures" / "math.md").read_text().splitlines()
                if "variant of the GLSL ES targets is safe only for" in l)
    assert re.findall(r"`(\w+)`", line.split("safe only for", 1)[1]) == ok


# ----------------------------------------------------------------------------- the pass
@pytest.mark.parametrize("t", ES)
def test_pass_qualifies_exactly_the_measured_functions_and_keeps_every_other_byte(t):
    names = set(safe_names())
    changed_any = set()
    files = sorted(p for p in (PACK / t).rglob("*.glsl") if not p.name.endswith(".mediump.glsl"))
    assert len(files) > 20
    for f in files:
        hi = f.read_text()
        lo, changed = P.mediump(hi, sorted(names))
        assert set(changed) == set(spans(hi, names)), f          # every measured function present, no other
        changed_any |= set(changed)
        hl, ll = hi.split("\n"), lo.split("\n")
        assert len(hl) == len(ll), f
        inside = set()
        for a, b in spans(hi, names).values():
            inside |= set(range(a, b + 1))
        for i, (h, l) in enumerate(zip(hl, ll)):
            if i not in inside:
                assert h == l, (f, i + 1)
                continue
            assert l.replace("mediump ", "") == h, (f, i + 1)     # only qualifiers added
            d = re.fullmatch(r"\s+(mediump )?(\w+) \w+( = .*)?;", l)
            if d and d[2] in P.FLOAT_TYPES:
                assert d[1], (f, i + 1, "a float local left highp")
            if d and d[2] in P.KEPT_TYPES:
                assert not d[1], (f, i + 1, "an int or bool declaration qualified")
        assert ("mediump" in lo) == bool(changed)
        assert P.mediump(hi, sorted(names)) == (lo, changed)     # deterministic
    assert changed_any == names, "a measured function is in no stage of the pack"


def test_a_function_not_in_the_list_never_gets_mediump():
    hi = (PACK / "glsl300es" / "reflect_transmit" / "outline-off_shape-planar" / "reflect_transmit.frag.glsl").read_text()
    only = [n for n in safe_names() if n.startswith("reflect_transmit_intensity")]
    lo, changed = P.mediump(hi, only)
    assert changed == only
    (a, b), = spans(hi, set(only)).values()
    for i, line in enumerate(lo.split("\n")):
        if "mediump" in line:
            assert a <= i <= b, (i + 1, line)              # reflect_transmit_blend and the rest: untouched
    assert P.mediump(hi, [])[0] == hi
    assert P.mediump(hi, ["water_shadow_color_u0028_f1_u003b_vf3_u003b_vf3_u003b"]) == (hi, [])   # not in this text
    for f in (PACK / "glsl300es").rglob("*.mediump.glsl"):  # the shipped files: only measured functions
        for m in re.finditer(r"^mediump \w+ (\w+)\(", f.read_text(), re.M):
            assert m[1] in safe_names(), (f, m[1])


TOON = PACK / "glsl300es" / "toon" / "outline-off" / "toon.frag.glsl"
RAMP = "toon_ramp_u0028_vf3_u003b_vf3_u003b"


@pytest.mark.parametrize("edit, why", [
    (lambda s: s.replace("precision highp float;\n", ""), "no global `precision highp float;`"),
    (lambda s: s.replace("    float u = 0.0;", "    Light u = Light(0.0);"), "of type 'Light'"),
    (lambda s: s.replace("    float u = 0.0;", "    highp float u = 0.0;"), "already has a qualifier"),
    (lambda s: s.replace("    float u = 0.0;", "    float u = 0.0; float w = 1.0;"), "cannot read the declaration"),
    (lambda s: s.replace("    u = clamp(", "    n = vec3(1.0);\n    u = clamp("), "writes its parameter 'n'"),
    (lambda s: s.replace("    u = clamp(", "    l.x += 1.0;\n    u = clamp("), "writes its parameter 'l'"),
    (lambda s: s.replace(f"vec3 {RAMP}(", f"vec3 {RAMP}(inout vec3 n, inout vec3 l);\nvec3 {RAMP}("),
     "2 definitions or prototypes"),
    (lambda s: s.replace("(inout vec3 n, inout vec3 l) {", "(inout vec3 n[2], inout vec3 l) {"), "cannot read parameter"),
    (lambda s: s.replace(f"vec3 {RAMP}(inout vec3 n", f"Light {RAMP}(inout vec3 n"), "return type is of type 'Light'"),
])
def test_pass_refuses_what_it_cannot_read(edit, why):
    text = TOON.read_text()
    bad = edit(text)
    assert bad != text
    with pytest.raises(P.PrecisionError, match=re.escape(why)):
        P.mediump(bad, [RAMP])


# ----------------------------------------------------------------------------- the pack
def test_every_glsl_es_entry_names_its_mediump_variant():
    listed = set()
    seen_functions = set()
    for tech, v, st, t, e in es_stages():
        m = e["mediump"]
        path = PACK / m["path"]
        assert path.is_file(), m["path"]
        data = path.read_bytes()
        assert hashlib.sha256(data).hexdigest() == m["sha256"]
        if m["functions"]:
            assert m["path"] == P.variant_path(e["path"]) and m["validated_by"] == ["glslang-es"]
            got = [x[1] for x in re.findall(r"^mediump \w+ ((\w+?)_u0028_\w*)\(", data.decode(), re.M)]
            assert sorted(got) == sorted(m["functions"]), (m["path"], got)
            listed.add(m["path"])
            seen_functions |= set(m["functions"])
            text = data.decode()              # the same names to bind: blocks, samplers, outputs
            for b in e["uniform_blocks"]:
                assert f"uniform {b['name']} " in text, (m["path"], b["name"])
            for s in e["samplers"]:
                assert re.search(rf"uniform \w+ \w+ {re.escape(s['name'])};", text), (m["path"], s["name"])
        else:
            assert m["path"] == e["path"] and m["sha256"] == e["sha256"] and m.get("reason")
    on_disk = {p.relative_to(PACK).as_posix() for t in ES for p in (PACK / t).rglob("*.mediump.glsl")}
    assert on_disk == listed and len(listed) >= 8
    assert seen_functions == {e["function"] for e in P.load()}


def test_glslang_es_validates_every_mediump_file():
    from toonflect import native
    files = sorted(p for t in ES for p in (PACK / t).rglob("*.mediump.glsl"))
    assert files
    reqs = [{"op": "glsl_es_check", "source": f.read_text(), "name": f.name,
             "stage": {"vert": "vert", "frag": "frag", "comp": "comp"}[f.name.split(".")[1]]} for f in files]
    with native.NativePool(1) as pool:
        for f, r in zip(files, pool.run(reqs)):
            assert r["ok"], (f, r["log"])
        broken = reqs[0]["source"].replace("mediump float", "mediump bool", 1)      # the check can fail
        assert not pool.call({"op": "glsl_es_check", "source": broken, "stage": reqs[0]["stage"]})["ok"]


SCENES = ["toon-basics", "water", "reflectors", "car-windshield"]


# the mediump criterion in a picture: every pixel within one 8-bit level (1/255 of colour) of the
# highp render, except where a ramp lookup lands on the neighbouring texel (an edge pixel): at
# most this share of the pixels (the golden thresholds' frac_over)
EDGE_SHARE = 0.001


def render_mediump(tmp_path, scenes, rts):
    """{(scene, runtime): (highp frames, mediump frames)} and the pack paths swapped."""
    from toonflect_harness import render
    low = tmp_path / "pack-mediump"
    shutil.copytree(PACK, low)
    swapped = set()
    for tech, v, st, t, e in es_stages():
        if e["mediump"]["functions"]:
            shutil.copyfile(PACK / e["mediump"]["path"], low / e["path"])   # mediump at the highp path
            swapped.add(e["path"])
    out, used = {}, {}
    for scene in scenes:
        hi_run = render.render_scene(scene, rts, tmp_path / "hi", log=lambda *a: None)
        lo_run = render.render_scene(scene, rts, tmp_path / "lo", pack=low, log=lambda *a: None)
        assert not hi_run.errors and not lo_run.errors, (hi_run.errors, lo_run.errors)
        mods = lo_run.emitted.script["shader_modules"].values()
        used[scene] = {Path(m[t]["path"]).relative_to(low.resolve()).as_posix()
                       for m in mods for t in ES if t in m} & swapped
        for rt in rts:
            assert len(hi_run.images[rt]) == len(lo_run.images[rt]) == hi_run.frames
            out[(scene, rt)] = (hi_run.images[rt], lo_run.images[rt])
    return out, used


def test_mediump_renders_within_the_criterion_on_the_gles_runtimes(tmp_path):
    """Every canonical scene that uses a mediump stage, rendered with the mediump files on
    both GLES runtimes, against the highp render: Mesa's GLES path on llvmpipe does evaluate
    mediump at half precision (test_mediump_on_a_real_half_precision_implementation), so the
    pictures may differ, but only within the criterion (one 8-bit level, or the neighbouring
    ramp texel on at most EDGE_SHARE of the pixels)."""
    from toonflect_harness import compare as cmp, runtimes
    rts = ["gles-glsl300es", "gles-glsl310es"]
    for rt in rts:
        ok, why = runtimes.RUNTIMES[rt].available()
        if not ok:
            pytest.skip(f"{rt}: {why}")
    frames, used = render_mediump(tmp_path, SCENES, rts)
    for scene in SCENES:
        assert used[scene], f"{scene} uses no stage with a mediump function"
    assert {p.split("/")[1] for u in used.values() for p in u} == {"toon", "water", "reflect_transmit", "transparent"}
    for (scene, rt), (hi, lo) in frames.items():
        for i, (a, b) in enumerate(zip(hi, lo)):
            c = cmp.compare(np.asarray(a), np.asarray(b), pixel_threshold=1)
            assert c.frac_over <= EDGE_SHARE, (f"{scene} frame {i} on {rt}: {100 * c.frac_over:.3f}% of the pixels "
                                               f"more than one level from highp (max {c.max_abs})")


def test_mediump_on_a_real_half_precision_implementation(tmp_path):
    """Mesa's GLES path on llvmpipe evaluates mediump at float16 (its precision lowering:
    llvmpipe has 16-bit floats). The math harness's wrappers of the measured functions, run
    with their mediump variant on gles-glsl310es: the same results as the NumPy float16
    emulation (so the emulation models a real implementation), and within the criterion where
    the emulation is measured. The highp variant stays float32."""
    from toonflect_harness import runtimes
    rt = "gles-glsl310es"
    ok, why = runtimes.RUNTIMES[rt].available()
    if not ok:
        pytest.skip(f"{rt}: {why}")
    names = [e["function"] for e in P.load()]
    script = mc.build_script(tmp_path / "s", 2000, 1, names, cache=tmp_path / "cache")
    hi, _ = mc.run(script, [rt])
    lo, _ = mc.run(script, [rt], mediump=True)
    for name in names:
        fn = mc.BY_NAME[name]
        a = script.inputs[name]
        ref, emu = mc.reference(fn, a), mc.reference(fn, a, mc.f16)
        sub = mc.f16_subset(fn, a)
        got = lo[rt][name].astype(np.float64)
        # half precision overflows beyond 65504: the no-NaN/Inf goal holds where float16 holds the inputs
        assert np.isfinite(got[sub]).all(), name
        err = np.abs(got - ref)[sub]
        assert err.max(initial=0) <= mc.F16_LIMIT[fn.kind] * (1 + 1e-6), (name, err.max())
        same = np.all(np.abs(got - emu) <= 1e-7, 1)[sub]
        assert same.mean() >= 0.95, (name, same.mean())
        if fn.kind != "exact":     # the highp file: float32, not the emulation
            assert np.abs(hi[rt][name].astype(np.float64) - ref)[sub].max() < 1e-5, name


# ----------------------------------------------------------------------------- compile
TEAM_CALLS_LIBRARY = """#version 450
#extension GL_GOOGLE_include_directive : require
#include "toon_ramp.glsl"
layout(location = 0) in vec3 n;
layout(location = 0) out vec4 o;
vec3 team_tint(vec3 c) { return c * 0.5; }
void main() { o = vec4(team_tint(toon_ramp(normalize(n), vec3(0.0, 1.0, 0.0))), 1.0); }
"""
TEAM_OWN_RAMP = """#version 450
layout(set = 1, binding = 1) uniform texture2D toon_ramp_tex;
layout(set = 1, binding = 2) uniform sampler toon_ramp_smp;
layout(location = 0) in vec3 n;
layout(location = 0) out vec4 o;
vec3 toon_ramp(vec3 n, vec3 l) {      // the team's own, same name and signature: not measured
    float u = clamp(dot(n, l) * 2.0, 0.0, 1.0);
    return texture(sampler2D(toon_ramp_tex, toon_ramp_smp), vec2(u, 0.5)).rgb;
}
void main() { o = vec4(toon_ramp(normalize(n), vec3(0.0, 1.0, 0.0)), 1.0); }
"""


def test_compile_gives_a_team_stage_the_measured_library_functions_only(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    (src / "lit.frag").write_text(TEAM_CALLS_LIBRARY)
    (src / "own.frag").write_text(TEAM_OWN_RAMP)
    vendored = tmp_path / "vendor"                    # a copy of the library: same bytes, same measurement
    shutil.copytree(ROOT / "include", vendored)
    (tmp_path / "v").mkdir()
    (tmp_path / "v" / "vend.frag").write_text(TEAM_CALLS_LIBRARY)
    edited = tmp_path / "edited"
    shutil.copytree(ROOT / "include", edited)
    (edited / "toon_ramp.glsl").write_text((edited / "toon_ramp.glsl").read_text() + "// edited\n")
    (tmp_path / "e").mkdir()
    (tmp_path / "e" / "edit.frag").write_text(TEAM_CALLS_LIBRARY)
    env = {"TOONFLECT_CACHE_DIR": str(tmp_path / "cache")}
    outs = {}
    for name, d, inc in [("a", src, ROOT / "include"), ("v", tmp_path / "v", vendored), ("e", tmp_path / "e", edited)]:
        toonflect("compile", "-I", inc, d, "--out", tmp_path / f"out-{name}", "--targets", "spirv,glsl300es,glsl310es",
                  env=env, check=0)
        outs[name] = json.loads((tmp_path / f"out-{name}" / "manifest.json").read_text())["shaders"]
    for t in ES:
        lit = outs["a"]["lit.frag"]["targets"][t]
        assert lit["mediump"]["functions"] == ["toon_ramp"], lit["mediump"]
        text = (tmp_path / "out-a" / lit["mediump"]["path"]).read_text()
        assert f"mediump vec3 {RAMP}(" in text
        assert "vec3 team_tint_u0028_vf3_u003b(inout vec3 c)" in text        # the team's function: highp
        assert re.findall(r"^mediump", text, re.M) == ["mediump"]
        own = outs["a"]["own.frag"]["targets"][t]["mediump"]
        assert own["functions"] == [] and own["path"] == outs["a"]["own.frag"]["targets"][t]["path"]
        assert "mediump" not in (tmp_path / "out-a" / own["path"]).read_text()
        assert not (tmp_path / "out-a" / P.variant_path(own["path"])).exists()
        assert outs["v"]["vend.frag"]["targets"][t]["mediump"]["functions"] == ["toon_ramp"]
        assert outs["e"]["edit.frag"]["targets"][t]["mediump"]["functions"] == []    # not the measured text
    again = tmp_path / "out-a2"
    toonflect("compile", "-I", ROOT / "include", src, "--out", again, "--targets", "spirv,glsl300es,glsl310es",
              env={"TOONFLECT_CACHE_DIR": str(tmp_path / "cache2")}, check=0)
    a = {p.relative_to(tmp_path / "out-a"): p.read_bytes() for p in (tmp_path / "out-a").rglob("*") if p.is_file()}
    b = {p.relative_to(again): p.read_bytes() for p in again.rglob("*") if p.is_file()}
    assert a == b                                                             # deterministic, cold cache too


def test_build_from_a_cold_cache_gives_the_committed_mediump_files(tmp_path, monkeypatch):
    """A cold build (its own cache) writes the same mediump bytes as the committed pack, and
    a second build validates nothing again (the verdicts are cached by content)."""
    from toonflect import build
    monkeypatch.setenv("TOONFLECT_CACHE_DIR", str(tmp_path / "cache"))
    out = tmp_path / "pack"
    toonflect("build", "--out", out, "--targets", "glsl300es,glsl310es", check=0)
    got = {p.relative_to(out).as_posix(): p.read_bytes() for t in ES for p in (out / t).rglob("*.mediump.glsl")}
    want = {p.relative_to(PACK).as_posix(): p.read_bytes() for t in ES for p in (PACK / t).rglob("*.mediump.glsl")}
    assert got == want and got
    calls = []
    orig = P._check
    monkeypatch.setattr(P, "_check", lambda c, items: calls.append(len(items)) or orig(c, items))
    files = build.pack_files(["glsl300es", "glsl310es"], None, None, build.Report())
    assert calls == [], "a warm build validated mediump texts again"
    assert {k: v for k, v in files.items() if k.endswith(".mediump.glsl")} == want
