"""`toonflect build` and `toonflect compile`: from canonical sources to a pack on disk.

Contract
- Everything is compiled and validated before anything is written: a failed build writes
  nothing. Only files whose bytes change are written, through writer.py: atomic as a whole
  (a reader never sees a manifest that does not match the files beside it; an interrupted
  write leaves the old pack or an "incomplete" marker that the next write heals), under a
  lock on the folder. Files under `<out>/<target>/` that the build did not produce are
  removed, so the folder is exactly the pack.
- The pack layout is `<out>/<target>/<technique>/<variant>/<stage>.<ext>`, where a stage's
  folder names only the axes that touch it (recipe.Technique.stage_folder: one file for the
  variants that compile it alike; `<technique>/<stage>` for a stage no axis touches), plus
  `<out>/manifest.json`; `compile` writes `<out>/<target>/<file>.<ext>` plus
  `<out>/manifest.json`.
- `check` builds in memory and lists every file whose committed bytes differ, and an
  incomplete folder (writer.py), reading under a shared lock.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from . import manifest as mf
from . import precision, recipe, targets as tg, writer
from .cache import Cache
from .compiler import Compiler, Unit, raise_errors
from .errors import UsageError
from .paths import INCLUDE, SHADERS, cache_dir, display


@dataclass
class Report:
    variants: int = 0
    variants_skipped: int = 0
    stages: int = 0
    unique_stages: int = 0
    compiled: int = 0
    translated: int = 0
    cache_hits: int = 0
    cache_misses: int = 0
    cache_corrupt: int = 0
    tint_validated: int = 0
    written: list[str] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)
    unchanged: int = 0
    warnings: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        from dataclasses import asdict
        return asdict(self)

    def summary(self) -> str:
        return (f"{self.variants} variants ({self.variants_skipped} skipped), {self.stages} stage builds "
                f"({self.unique_stages} unique); compiled {self.compiled}, translated {self.translated}; "
                f"cache {self.cache_hits} hits / {self.cache_misses} misses"
                + (f" / {self.cache_corrupt} corrupt entries rebuilt" if self.cache_corrupt else "")
                + (f"; tint validated {self.tint_validated} WGSL" if self.tint_validated else "")
                + f"; {len(self.written)} files written, {len(self.removed)} removed, {self.unchanged} unchanged")


def _compiler(jobs: int | None, target_names: list[str]) -> Compiler:
    """A compiler for one build. Its native workers start at the first cache miss (starting
    them earlier, to overlap glslang's table set-up with reading the recipes, measured
    slower on 2 cores: three busy processes)."""
    return Compiler(Cache(cache_dir()), jobs)


def _compile_units(comp: Compiler, units: list[Unit], target_names: list[str], report: Report):
    """Compile each distinct unit once; returns results aligned with `units`."""
    cache = comp.cache
    try:
        keyed: dict[tuple, int] = {}
        uniq: list[Unit] = []
        index = []
        for u in units:
            k = (str(u.source), u.stage, tuple(sorted(u.defines.items())), tuple(map(str, u.include_dirs)))
            if k not in keyed:
                keyed[k] = len(uniq)
                uniq.append(u)
            index.append(keyed[k])
        results = comp.compile(uniq, target_names)
        raise_errors(results)
        precision.attach(comp, results, target_names)   # the GLSL ES mediump variants, while the pool is up
    finally:
        comp.close()
    report.stages += len(units)
    report.unique_stages += len(uniq)
    report.compiled += comp.compiled
    report.translated += comp.translated
    report.cache_hits += cache.hits
    report.cache_misses += cache.misses
    report.cache_corrupt += cache.corrupt
    report.tint_validated += comp.tint_validated
    for r in results:
        report.warnings.extend(r.warnings)
    return [results[i] for i in index], comp.versions


# the one writer of packs and compile folders (tree.py imports it by this name)
_write_tree = writer.write_tree


def pack_files(target_names: list[str], selection: dict[str, set[str]] | None, jobs: int | None,
               report: Report, variant_filter: dict[str, set[str]] | None = None,
               shaders_dir: Path = SHADERS, include_dir: Path = INCLUDE) -> dict[str, bytes]:
    if not Path(shaders_dir).is_dir():
        raise UsageError(f"{display(shaders_dir)}: no such directory")
    comp = _compiler(jobs, target_names)
    try:
        return _pack_files(comp, target_names, selection, report, variant_filter, shaders_dir, include_dir)
    finally:
        comp.close()


def _pack_files(comp, target_names, selection, report, variant_filter, shaders_dir, include_dir) -> dict[str, bytes]:
    techs = recipe.load_all(shaders_dir)
    if not techs:
        raise UsageError(f"{display(shaders_dir)}: no technique folders (with technique.toml)")
    tdefs = tg.load_all()
    units, where = [], []
    for tname, tech in techs.items():
        variants, skipped = tech.variants(selection)
        if variant_filter is not None:
            keep = variant_filter.get(tname, set())
            skipped += sum(1 for v in variants if v.name not in keep)
            variants = [v for v in variants if v.name in keep]
        report.variants += len(variants)
        report.variants_skipped += skipped
        for v in variants:
            for st in tech.stages:
                units.append(Unit(tech.folder / st, tech.stage_kind(st), v.defines_for(tech, st), [Path(include_dir)]))
                where.append((tech, v, st))
    results, versions = _compile_units(comp, units, target_names, report)
    files: dict[str, bytes] = {}
    techniques: dict[str, dict] = {}
    for (tech, v, st), res in zip(where, results):
        rels = {t: f"{t}/{tech.stage_folder(st, v)}/{tg.output_name(st, tdefs[t])}" for t in target_names}
        for t, rel in rels.items():
            data = mf.output_bytes(res, t)
            if data is not None:
                files[rel] = data
        files.update(precision.files(res, rels))
        tentry = techniques.setdefault(tech.name, mf.technique_entry(tech))
        ventry = tentry["variants"].setdefault(v.name, {"features": dict(v.features), "stages": {}})
        ventry["stages"][st] = mf.stage_entry(res, target_names, rels)
    doc = mf.document(versions, {t: tdefs[t] for t in target_names}, techniques=techniques)
    files["manifest.json"] = mf.dumps(doc)
    return files


def build(out: Path, target_names: list[str], selection=None, jobs=None, variant_filter=None,
          shaders_dir: Path = SHADERS, include_dir: Path = INCLUDE) -> Report:
    from . import native
    native.mark("build started")
    report = Report()
    files = pack_files(target_names, selection, jobs, report, variant_filter, shaders_dir, include_dir)
    native.mark("manifest made")
    _write_tree(Path(out), files, target_names, report)
    native.mark("pack written")
    return report


def check(out: Path, target_names: list[str], jobs=None, shaders_dir: Path = SHADERS,
          include_dir: Path = INCLUDE) -> tuple[Report, list[str]]:
    """Rebuild in memory and compare with the committed pack; returns the stale paths."""
    report = Report()
    files = pack_files(target_names, None, jobs, report, None, shaders_dir, include_dir)
    out = Path(out)
    if not out.is_dir():
        return report, [f"{display(out)} (missing folder)"]
    with writer.locked(out, exclusive=False):
        return report, _stale(out, files, target_names)


def _stale(out: Path, files: dict[str, bytes], target_names: list[str]) -> list[str]:
    stale = []
    if writer.incomplete(out):
        stale.append(f"{display(out)} (incomplete: an interrupted build was writing it; rerun `toonflect build`)")
    for rel, data in sorted(files.items()):
        p = out / rel
        if not p.is_file():
            stale.append(f"{display(p)} (missing)")
        elif p.read_bytes() != data:
            stale.append(f"{display(p)} (differs)")
    for t in target_names:
        base = out / t
        if base.exists():
            for p in sorted(base.rglob("*")):
                if p.is_file() and p.relative_to(out).as_posix() not in files:
                    stale.append(f"{display(p)} (not produced by the sources)")
    return stale


STAGE_SUFFIX = {".vert": "vertex", ".frag": "fragment", ".comp": "compute"}


def compile_files(paths: list[Path], out: Path, target_names: list[str], include_dirs: list[Path],
                  defines: dict[str, str], jobs=None) -> Report:
    report = Report()
    for d in include_dirs:
        if not Path(d).is_dir():
            raise UsageError(f"-I {d}: no such directory")
    units = []
    for p in paths:
        p = Path(p)
        if not p.is_file():
            raise UsageError(f"{p}: no such file")
        kind = STAGE_SUFFIX.get(p.suffix)
        if kind is None:
            raise UsageError(f"{p}: unknown stage (name stage files *.vert, *.frag or *.comp)")
        units.append(Unit(p.resolve(), kind, dict(defines), [Path(d).resolve() for d in include_dirs]))
    names = [u.source.name for u in units]
    dup = {n for n in names if names.count(n) > 1}
    if dup:
        raise UsageError(f"two input files share the name {sorted(dup)[0]}: outputs would collide")
    comp = _compiler(jobs, target_names)
    try:
        results, versions = _compile_units(comp, units, target_names, report)
    finally:
        comp.close()
    tdefs = tg.load_all()
    files, shaders = {}, {}
    for u, res in zip(units, results):
        rels = {t: f"{t}/{tg.output_name(u.source.name, tdefs[t])}" for t in target_names}
        for t, rel in rels.items():
            data = mf.output_bytes(res, t)
            if data is not None:
                files[rel] = data
        files.update(precision.files(res, rels))
        shaders[u.source.name] = mf.stage_entry(res, target_names, rels)
    doc = mf.document(versions, {t: tdefs[t] for t in target_names}, shaders=shaders)
    files["manifest.json"] = mf.dumps(doc)
    _write_tree(Path(out), files, [], report)
    return report
