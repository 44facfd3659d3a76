"""`toonflect compile`: a team's own stage files and folders to every target, per target.

Contract
- Inputs are files and folders; a folder is searched recursively for `*.vert`, `*.frag`
  and `*.comp` (sorted, so the order never depends on the file system). Geometry,
  tessellation, mesh, task and ray-tracing stages found there are listed as skipped, with
  the reason; other files are ignored. Each input gets a relative path: below the folder
  given, or the bare name for a file given directly. Two inputs with the same relative path
  are a usage error naming both.
- Includes resolve relative to the including file first, then each `-I` folder; a folder
  given is also a root that includes may resolve inside (preprocess.py).
- Every stage x target pair gets a status: `ok`; `unsupported` with a reason that names the
  target and the construct (the target or naga 30 cannot express it); or `error` with a
  message naming the file, the target and the tool (the shader does not compile, or a
  validator rejected what naga wrote). A stage that fails for one target still gets the
  others.
- Writer gap fills: where naga 30's HLSL writer lacks `inverse()`, the stage is compiled
  once more for HLSL with a GLSL helper (`toonflect_inverse`, exact cofactor formula)
  defined in place of the built-in, and that HLSL ships; the manifest lists the fill.
  For every naga target (not SPIR-V), input attachments (`subpassInput`) are read as a
  texture at the fragment position and struct-typed stage inputs/outputs are flattened
  to one location per member (toolchain/native/src/spirv_fill.rs); the manifest lists
  them as `subpass_input` / `struct_varyings` under `targets.<t>.gap_fills`.
- Outputs: `OUT/<target>/<relative path>.<ext>` for every ok pair, and `OUT/manifest.json`
  (under "shaders", keyed by relative path; per target the status and reason or the output,
  plus the split combined samplers, the specialization constants and what each target
  made of them). Files are written whatever failed elsewhere; files under `OUT/<target>/`
  that this run did not produce are removed, so the folder is exactly this run's result.
- Exit status (cli.py): 1 when a target in `require` is not ok for some stage, else 0.
- The summary table (`table`) and the JSON report (`TreeReport.as_dict`) list every pair.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from . import manifest as mf
from . import precision
from . import targets as tg
from .compiler import Unit
from .errors import UsageError
from .paths import display

STAGE_SUFFIX = {".vert": "vertex", ".frag": "fragment", ".comp": "compute"}
SKIPPED_SUFFIX = {
    ".geom": "geometry stages: no target but SPIR-V has them (WGSL, GLSL ES 3.x and naga have none)",
    ".tesc": "tessellation stages: WGSL and GLSL ES 3.x have none, naga 30 cannot read them",
    ".tese": "tessellation stages: WGSL and GLSL ES 3.x have none, naga 30 cannot read them",
    ".mesh": "mesh stages: not handled by toonflect (naga 30 has no SPIR-V mesh shaders)",
    ".task": "task stages: not handled by toonflect (naga 30 has no SPIR-V task shaders)",
    **{s: "ray-tracing stages: naga 30 cannot read them, WGSL and GLSL ES have none"
       for s in (".rgen", ".rint", ".rahit", ".rchit", ".rmiss", ".rcall")},
}

# glslang's GLSL built-in inverse(), written out for naga 30's HLSL writer, which has none.
# The cofactor expansion; the macro replaces every call of the built-in after it.
INVERSE_HELPER = """\
mat2 toonflect_inverse(mat2 m) {
    float d = m[0][0] * m[1][1] - m[1][0] * m[0][1];
    return mat2(m[1][1], -m[0][1], -m[1][0], m[0][0]) / d;
}
mat3 toonflect_inverse(mat3 m) {
    vec3 a = m[0], b = m[1], c = m[2];
    vec3 r0 = cross(b, c), r1 = cross(c, a), r2 = cross(a, b);
    float d = dot(a, r0);
    return transpose(mat3(r0, r1, r2)) / d;
}
mat4 toonflect_inverse(mat4 m) {
    float a00 = m[0][0], a01 = m[0][1], a02 = m[0][2], a03 = m[0][3];
    float a10 = m[1][0], a11 = m[1][1], a12 = m[1][2], a13 = m[1][3];
    float a20 = m[2][0], a21 = m[2][1], a22 = m[2][2], a23 = m[2][3];
    float a30 = m[3][0], a31 = m[3][1], a32 = m[3][2], a33 = m[3][3];
    float b00 = a00 * a11 - a01 * a10, b01 = a00 * a12 - a02 * a10, b02 = a00 * a13 - a03 * a10;
    float b03 = a01 * a12 - a02 * a11, b04 = a01 * a13 - a03 * a11, b05 = a02 * a13 - a03 * a12;
    float b06 = a20 * a31 - a21 * a30, b07 = a20 * a32 - a22 * a30, b08 = a20 * a33 - a23 * a30;
    float b09 = a21 * a32 - a22 * a31, b10 = a21 * a33 - a23 * a31, b11 = a22 * a33 - a23 * a32;
    float d = b00 * b11 - b01 * b10 + b02 * b09 + b03 * b08 - b04 * b07 + b05 * b06;
    return mat4(
        a11 * b11 - a12 * b10 + a13 * b09, a02 * b10 - a01 * b11 - a03 * b09, a31 * b05 - a32 * b04 + a33 * b03, a22 * b04 - a21 * b05 - a23 * b03,
        a12 * b08 - a10 * b11 - a13 * b07, a00 * b11 - a02 * b08 + a03 * b07, a32 * b02 - a30 * b05 - a33 * b01, a20 * b05 - a22 * b02 + a23 * b01,
        a10 * b10 - a11 * b08 + a13 * b06, a01 * b08 - a00 * b10 - a03 * b06, a30 * b04 - a31 * b02 + a33 * b00, a21 * b02 - a20 * b04 - a23 * b00,
        a11 * b07 - a10 * b09 - a12 * b06, a00 * b09 - a01 * b07 + a02 * b06, a31 * b01 - a30 * b03 - a32 * b00, a20 * b03 - a21 * b01 + a22 * b00) / d;
}
#define inverse toonflect_inverse
"""
GAP_FILLS = {"inverse": INVERSE_HELPER}


@dataclass
class Input:
    path: Path            # resolved
    rel: str              # posix path below the folder given (or the file name)
    root: Path | None     # the folder given, None for a file given directly


@dataclass
class TreeReport:
    targets: list[str]
    require: list[str]
    stages: dict[str, dict] = field(default_factory=dict)      # rel -> {stage, targets: {t: {status, ...}}}
    skipped: list[dict] = field(default_factory=list)
    compiled: int = 0
    translated: int = 0
    cache_hits: int = 0
    cache_misses: int = 0
    written: list[str] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)
    unchanged: int = 0

    def counts(self) -> dict[str, int]:
        c = {"ok": 0, "unsupported": 0, "error": 0}
        for s in self.stages.values():
            for v in s["targets"].values():
                c[v["status"]] += 1
        return c

    def failed_required(self) -> list[tuple[str, str]]:
        return [(rel, t) for rel, s in self.stages.items() for t in self.require
                if t in s["targets"] and s["targets"][t]["status"] != "ok"]

    def as_dict(self) -> dict:
        return {"targets": self.targets, "require": self.require, "counts": self.counts(),
                "failed_required": [list(x) for x in self.failed_required()],
                "stages": self.stages, "skipped": self.skipped, "compiled": self.compiled,
                "translated": self.translated, "cache_hits": self.cache_hits, "cache_misses": self.cache_misses,
                "written": len(self.written), "removed": len(self.removed), "unchanged": self.unchanged}


def discover(paths: list[Path]) -> tuple[list[Input], list[dict]]:
    inputs: list[Input] = []
    skipped: list[dict] = []
    for p in map(Path, paths):
        if p.is_dir():
            root = p.resolve()
            for f in sorted(root.rglob("*")):
                if not f.is_file():
                    continue
                rel = f.relative_to(root).as_posix()
                if f.suffix in STAGE_SUFFIX:
                    inputs.append(Input(f, rel, root))
                elif f.suffix in SKIPPED_SUFFIX:
                    skipped.append({"path": display(f), "reason": SKIPPED_SUFFIX[f.suffix]})
        elif p.is_file():
            if p.suffix in SKIPPED_SUFFIX:
                skipped.append({"path": display(p), "reason": SKIPPED_SUFFIX[p.suffix]})
            elif p.suffix in STAGE_SUFFIX:
                inputs.append(Input(p.resolve(), p.name, None))
            else:
                raise UsageError(f"{p}: unknown stage (name stage files *.vert, *.frag or *.comp)")
        else:
            raise UsageError(f"{p}: no such file or directory")
    seen: dict[str, Input] = {}
    for i in inputs:
        if i.rel in seen and seen[i.rel].path != i.path:
            raise UsageError(f"{display(seen[i.rel].path)} and {display(i.path)} would both be written as "
                             f"<target>/{i.rel}: give their common folder instead")
        seen[i.rel] = i
    uniq = list({i.rel: i for i in inputs}.values())
    return uniq, skipped


def _status(res, t: str) -> dict:
    if res.errors:
        return {"status": "error", "message": "\n".join(str(d) for d in res.errors)}
    if t == "spirv":
        return {"status": "ok"} if res.spirv is not None else {"status": "error", "message": "no SPIR-V"}
    if t in res.target_errors:
        return {"status": "error", "message": f"{display(res.unit.source)}: {t}: {res.target_errors[t]}"}
    out = res.outputs.get(t)
    if out is None:
        return {"status": "error", "message": f"{display(res.unit.source)}: {t}: no output"}
    if out.get("ok"):
        return {"status": "ok"}
    reason = out.get("unsupported") or ""
    return {"status": "unsupported", "reason": reason if reason.startswith(t) else f"{t}: {reason}"}


def compile_tree(paths: list[Path], out: Path, target_names: list[str], include_dirs: list[Path],
                 defines: dict[str, str], jobs=None, require: list[str] | None = None,
                 sampler_binding_offset: int | None = None) -> TreeReport:
    from .build import _write_tree, Report
    from .cache import Cache
    from .compiler import Compiler
    from .paths import cache_dir
    for d in include_dirs:
        if not Path(d).is_dir():
            raise UsageError(f"-I {d}: no such directory")
    require = list(target_names if require is None else require)
    for t in require:
        if t not in target_names:
            raise UsageError(f"--require: target '{t}' is not among the targets compiled ({', '.join(target_names)})")
    inputs, skipped = discover(paths)
    if not inputs and not skipped:
        raise UsageError("no stage files (*.vert, *.frag, *.comp) in " + ", ".join(map(str, paths)))
    incs = [Path(d).resolve() for d in include_dirs]
    units = [Unit(i.path, STAGE_SUFFIX[i.path.suffix], dict(defines), incs, i.root) for i in inputs]
    report = TreeReport(target_names, require, skipped=skipped)
    comp = Compiler(Cache(cache_dir()), jobs, sampler_binding_offset)
    try:
        results = comp.compile(units, target_names)
        fills = _gap_fills(comp, results) if "hlsl" in target_names else {}
        precision.attach(comp, results, target_names, strict=False)   # GLSL ES mediump variants
    finally:
        comp.close()
    report.compiled, report.translated = comp.compiled, comp.translated
    report.cache_hits, report.cache_misses = comp.cache.hits, comp.cache.misses
    tdefs = tg.load_all()
    files, shaders = {}, {}
    for inp, res in zip(inputs, results):
        rels = {t: f"{t}/{tg.output_name(inp.rel, tdefs[t])}" for t in target_names}
        st = {t: _status(res, t) for t in target_names}
        for t, rel in rels.items():
            data = mf.output_bytes(res, t) if st[t]["status"] == "ok" else None
            if data is not None:
                files[rel] = data
        files.update(precision.files(res, {t: r for t, r in rels.items() if st[t]["status"] == "ok"}))
        entry = {"stage": res.unit.stage, "source": display(res.unit.source)}
        if res.spirv is not None and res.reflection is not None:
            entry = mf.stage_entry(res, target_names, rels)
            entry["combined_samplers"] = mf.combined_sampler_entries(res, target_names, entry["resources"])
            entry["texture_arrays"] = mf.texture_array_entries(res, entry["resources"])
            entry["spec_constants"] = mf.spec_constant_entries(res, target_names)
            for t in target_names:
                got = (fills.get(inp.rel, []) if t == "hlsl" else []) + list(res.reflection.get("gap_fills", []))
                if t != "spirv" and got and st[t]["status"] == "ok":
                    entry["targets"][t]["gap_fills"] = got
        for t in target_names:
            if st[t]["status"] != "ok":
                entry.setdefault("targets", {})[t] = dict(st[t])
        shaders[inp.rel] = entry
        report.stages[inp.rel] = {"stage": res.unit.stage, "source": display(res.unit.source), "targets": st}
    doc = mf.document(comp.versions, {t: tdefs[t] for t in target_names}, shaders=shaders)
    if skipped:
        doc["skipped"] = skipped
    files["manifest.json"] = mf.dumps(doc)
    wr = Report()
    _write_tree(Path(out), files, target_names, wr)
    report.written, report.removed, report.unchanged = wr.written, wr.removed, wr.unchanged
    return report


def _gap_fills(comp, results) -> dict[str, list[str]]:
    """Recompile, for HLSL only, the stages naga's HLSL writer could not write for a known
    gap, with the gap's GLSL helper; their HLSL replaces the unsupported entry."""
    todo = [(k, r) for k, r in enumerate(results)
            if (r.outputs.get("hlsl") or {}).get("writer_gap") in GAP_FILLS]
    if not todo:
        return {}
    units = [Unit(r.unit.source, r.unit.stage, r.unit.defines, r.unit.include_dirs, r.unit.root,
                  prelude=GAP_FILLS[r.outputs["hlsl"]["writer_gap"]]) for _, r in todo]
    filled = comp.compile(units, ["hlsl"])
    done = {}
    for (k, r), f in zip(todo, filled):
        out = f.outputs.get("hlsl")
        if f.errors or not out or not out.get("ok"):
            continue            # the gap stays: the unsupported entry names it
        gap = r.outputs["hlsl"]["writer_gap"]
        r.outputs["hlsl"] = out
        r.target_errors.pop("hlsl", None)
        done[_rel_of(r)] = [gap]
    return done


def _rel_of(r) -> str:
    return r.unit.source.relative_to(r.unit.root).as_posix() if r.unit.root else r.unit.source.name


def table(report: TreeReport) -> str:
    """The stage x target summary: one row per stage, `ok`, `unsupported` or `ERROR` per
    target, then each non-ok pair with its reason."""
    ts = report.targets
    width = max([len("stage")] + [len(r) for r in report.stages])
    short = {"ok": "ok", "unsupported": "unsupported", "error": "ERROR"}
    cols = [max(len(t), len("unsupported")) for t in ts]
    lines = [f"{'stage':<{width}}  " + "  ".join(f"{t:<{w}}" for t, w in zip(ts, cols))]
    notes = []
    for rel, s in report.stages.items():
        lines.append(f"{rel:<{width}}  " + "  ".join(f"{short[s['targets'][t]['status']]:<{w}}"
                                                     for t, w in zip(ts, cols)))
        for t in ts:
            v = s["targets"][t]
            if v["status"] == "unsupported":
                notes.append(f"  {rel}: {v['reason']}")
            elif v["status"] == "error" and (t == "spirv" or s["targets"]["spirv"]["status"] == "ok"):
                notes.append(f"  {v['message']}")
    for sk in report.skipped:
        notes.append(f"  skipped {sk['path']}: {sk['reason']}")
    c = report.counts()
    total = sum(c.values())
    lines.append(f"{len(report.stages)} stages x {len(ts)} targets: {c['ok']} ok, {c['unsupported']} unsupported, "
                 f"{c['error']} errors" + (f" ({100.0 * c['ok'] / total:.1f}% ok)" if total else "")
                 + (f"; {len(report.skipped)} skipped" if report.skipped else ""))
    return "\n".join(lines + notes)
