"""Technique recipes: the declarative file beside each technique's sources.

`shaders/<technique>/technique.toml` (schema: docs/schemas/technique.schema.json) names the
stage files, the programs (vertex + fragment, or compute) an engine builds from them, and
the feature axes. Each axis sets one #define in the stages it lists; a variant is one value
per axis. All combinations are valid except those `[variants].exclude` lists. A stage that no
axis touches is compiled once and shared by every variant (one file in the pack: stage_folder).
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path

from .errors import UsageError
from .paths import SHADERS, display
from .schema import load_toml

STAGE_KINDS = {"vert": "vertex", "frag": "fragment", "comp": "compute"}


@dataclass(frozen=True)
class Feature:
    name: str
    define: str
    stages: tuple[str, ...]
    values: dict[str, str]          # value name -> #define value, in recipe order
    doc: str


@dataclass(frozen=True)
class Variant:
    technique: str
    name: str                       # "default" or "axis-value_axis-value" (axes sorted)
    features: dict[str, str]

    def defines_for(self, tech: "Technique", stage: str) -> dict[str, str]:
        out = {}
        for axis, value in self.features.items():
            f = tech.features[axis]
            if stage in f.stages:
                out[f.define] = f.values[value]
        return out


@dataclass
class Technique:
    name: str
    folder: Path
    recipe_path: Path
    summary: str
    reference: str
    stages: list[str]
    programs: dict[str, dict]
    features: dict[str, Feature]
    excludes: list[dict[str, str]]

    def stage_folder(self, stage: str, variant: "Variant") -> str:
        """Where `variant`'s `stage` goes in the pack, under `<target>/`: named by the values of
        only the axes that touch the stage (the variants that agree on those compile it to the
        same output and share the file): `<technique>/<variant>` when every axis does, e.g.
        `reflect_transmit/outline-on_shape-curved`; `reflect_transmit/shape-curved` for a
        stage only `shape` touches; `<technique>` for one that no axis touches."""
        axes = sorted(a for a, f in self.features.items() if stage in f.stages)
        return "/".join([self.name, *(["_".join(f"{a}-{variant.features[a]}" for a in axes)] if axes else [])])

    def stage_kind(self, stage: str) -> str:
        return STAGE_KINDS[stage.rsplit(".", 1)[1]]

    def variants(self, selection: dict[str, set[str]] | None = None) -> tuple[list[Variant], int]:
        """The valid variants, restricted to `selection` (axis -> allowed values).
        Returns (variants, number of valid variants the selection skipped)."""
        axes = sorted(self.features)
        combos = itertools.product(*[list(self.features[a].values) for a in axes])
        out, skipped = [], 0
        for combo in combos:
            feats = dict(zip(axes, combo))
            if any(all(feats.get(k) == v for k, v in ex.items()) for ex in self.excludes):
                continue
            if selection and any(a in selection and feats[a] not in selection[a] for a in axes):
                skipped += 1
                continue
            name = "_".join(f"{a}-{feats[a]}" for a in axes) or "default"
            out.append(Variant(self.name, name, feats))
        return out, skipped

    def variant_by_features(self, feats: dict[str, str]) -> Variant:
        vs, _ = self.variants({a: {v} for a, v in feats.items()})
        if len(vs) != 1:
            raise UsageError(f"{display(self.recipe_path)}: no single valid variant for {feats}")
        return vs[0]


def load(folder: Path) -> Technique:
    folder = Path(folder)
    path = folder / "technique.toml"
    data = load_toml(path, "technique")
    where = display(path)
    tech = data["technique"]
    stages = list(tech["stages"])
    for i, st in enumerate(stages):
        if not (folder / st).is_file():
            raise UsageError(f"{where}: technique.stages[{i}]: stage file '{st}' does not exist in {display(folder)}")
    for pname, prog in data["programs"].items():
        for key in ("vertex", "fragment", "compute"):
            if key in prog:
                st = prog[key]
                if st not in stages:
                    raise UsageError(f"{where}: programs.{pname}.{key}: '{st}' is not one of technique.stages {stages}")
                if STAGE_KINDS[st.rsplit('.', 1)[1]] != key:
                    raise UsageError(f"{where}: programs.{pname}.{key}: '{st}' is not a {key} stage")
    features = {}
    for fname, f in data.get("features", {}).items():
        for i, st in enumerate(f["stages"]):
            if st not in stages:
                raise UsageError(f"{where}: features.{fname}.stages[{i}]: '{st}' is not one of technique.stages {stages}")
        features[fname] = Feature(fname, f["define"], tuple(f["stages"]), dict(f["values"]), f.get("doc", ""))
    excludes = data.get("variants", {}).get("exclude", [])
    for i, ex in enumerate(excludes):
        for k, v in ex.items():
            if k not in features:
                raise UsageError(f"{where}: variants.exclude[{i}].{k}: unknown feature axis (known: {sorted(features)})")
            if v not in features[k].values:
                raise UsageError(f"{where}: variants.exclude[{i}].{k}: '{v}' is not one of {list(features[k].values)}")
    return Technique(folder.name, folder, path, tech["summary"], tech.get("reference", ""), stages,
                     dict(data["programs"]), features, excludes)


def load_all(shaders_dir: Path = SHADERS) -> dict[str, Technique]:
    techs = {}
    for folder in sorted(p for p in Path(shaders_dir).iterdir() if p.is_dir()):
        if (folder / "technique.toml").exists():
            techs[folder.name] = load(folder)
    return techs


def parse_feature_selection(specs: list[str], techs: dict[str, Technique]) -> dict[str, set[str]]:
    """`--features outline=on,radius=r4` (repeatable) -> {axis: {values}}; unknown axes and
    values are usage errors naming what is known."""
    known: dict[str, set[str]] = {}
    for t in techs.values():
        for a, f in t.features.items():
            known.setdefault(a, set()).update(f.values)
    sel: dict[str, set[str]] = {}
    for spec in specs:
        for item in filter(None, (s.strip() for s in spec.split(","))):
            axis, eq, value = item.partition("=")
            if not eq or not value:
                raise UsageError(f"--features {item}: expected AXIS=VALUE")
            if axis not in known:
                raise UsageError(f"--features {item}: unknown feature axis '{axis}' (known: {', '.join(sorted(known))})")
            if value not in known[axis]:
                raise UsageError(f"--features {item}: '{value}' is not a value of '{axis}' (values: {', '.join(sorted(known[axis]))})")
            sel.setdefault(axis, set()).add(value)
    return sel
