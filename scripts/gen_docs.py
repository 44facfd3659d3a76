#!/usr/bin/env python3
"""Generate the tables of the technique documentation from the declarations.

    .venv/bin/python scripts/gen_docs.py           # rewrite the generated regions
    .venv/bin/python scripts/gen_docs.py --check   # exit 1, naming each stale file

Only the text between `<!-- generated:NAME -->` and `<!-- /generated:NAME -->` is
rewritten; everything else in a page is hand-written and kept as it is. The regions:

- docs/techniques/<name>.md, one page per technique of harness/toonflect_harness/techniques:
  - `params`: the technique's `Param` declarations (name, Param.describe(), default, doc);
  - `bindings`: per program of the technique, from targets/manifest.json, the resources of
    one representative variant (the one that uses the most) with set/binding, kind, uniform
    block members and offsets, and what each becomes on spirv, wgsl, hlsl and glsl300es;
    then what every other feature value changes;
  - `variants`: the variants in the pack and the feature values that select them.
- docs/techniques/README.md: `index`, one line per technique.
- docs/scenes.md: `technique-params`, every technique's parameter table.

A technique without a page gets one made from a stub (the hand-written sections left as
TODO). A page without one of its regions, or with a region this script does not know, is an
error: put the markers where the table belongs.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "harness"))

from toonflect_harness import techniques  # noqa: E402
from toonflect_harness.technique import REQUIRED, Param  # noqa: E402

MANIFEST = ROOT / "targets" / "manifest.json"
PAGES = ROOT / "docs" / "techniques"
SCENES_MD = ROOT / "docs" / "scenes.md"
INDEX_MD = PAGES / "README.md"
TARGETS = ("spirv", "wgsl", "hlsl", "glsl300es")
PAGE_REGIONS = ("params", "bindings", "variants")

REGION = re.compile(r"(<!-- generated:(?P<name>[a-z0-9_-]+) -->\n)(?P<body>.*?)(<!-- /generated:(?P=name) -->)", re.S)
OPEN = re.compile(r"<!-- generated:([a-z0-9_-]+) -->")


class DocError(Exception):
    pass


def rel(p: Path) -> str:
    """`p` relative to the repository (as given when it lies elsewhere, e.g. in a test's copy)."""
    try:
        return str(p.relative_to(ROOT))
    except ValueError:
        return str(p)


# ------------------------------------------------------------------------------ formatting
def cell(s) -> str:
    """Text for one markdown table cell (pipes escaped, no line breaks)."""
    return str(s).replace("|", "\\|").replace("\n", " ")


def code(s) -> str:
    return f"`{s}`"


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (tuple, list)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, str):
        return json.dumps(v)
    return repr(v)


def default_text(p: Param) -> str:
    if p.default is REQUIRED:
        return "required"
    if p.default is None:
        return "none"
    return code(toml_value(p.default))


def table(head: list[str], rows: list[list[str]]) -> str:
    out = ["| " + " | ".join(head) + " |", "| " + " | ".join("---" for _ in head) + " |"]
    out += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]
    return "\n".join(out) + "\n"


# ------------------------------------------------------------------------------ params
def params_table(t) -> str:
    if not t.params:
        return f"`{t.name}` declares no per-object parameters (no scene object uses it as its technique).\n"
    rows = [[code(p.name), p.describe(), default_text(p), p.doc] for p in t.params]
    return table(["param", "kind / range", "default", "doc"], rows)


def gen_params(t, manifest) -> str:
    return params_table(t)


def gen_technique_params(manifest) -> str:
    parts = ["Generated from each technique's `params` declaration (harness/toonflect_harness/techniques/); "
             "`required` means the scene must set it.\n"]
    for name, t in techniques.REGISTRY.items():
        parts.append(f"#### `{name}` ([techniques/{name}.md](techniques/{name}.md))\n\n{t.summary}\n\n{params_table(t)}")
    return "\n".join(parts)


def gen_index(manifest) -> str:
    lines = []
    for name, t in techniques.REGISTRY.items():
        ref = manifest["techniques"].get(name, {}).get("reference", "")
        lines.append(f"- [`{name}`]({name}.md): {t.summary}" + (f" ({ref})" if ref else ""))
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------------------ bindings
def tech_entry(manifest, name: str) -> dict:
    e = manifest["techniques"].get(name)
    if e is None:
        raise DocError(f"{rel(MANIFEST)}: no technique {name!r} (is the pack built?)")
    return e


def program_stages(entry: dict, prog: dict) -> list[str]:
    return [prog[k] for k in ("vertex", "fragment", "compute") if k in prog]


def weight(variant: dict) -> int:
    return sum(sum(1 for r in s["resources"] if r.get("used")) + len(s.get("outputs", []))
               for s in variant["stages"].values())


def representative(entry: dict) -> str:
    """The variant that uses the most resources and outputs; the last name among equals."""
    names = sorted(entry["variants"])
    return max(reversed(names), key=lambda n: weight(entry["variants"][n]))


def kind_text(r: dict) -> str:
    k = r["kind"]
    if k == "texture":
        extra = [r.get("dim", "?"), r.get("sample_type", "?")]
        if r.get("arrayed"):
            extra.append("array")
        if r.get("multisampled"):
            extra.append("multisampled")
        k = f"texture ({', '.join(extra)})"
    elif k == "sampler" and r.get("comparison"):
        k = "comparison sampler"
    return k if r.get("used", True) else f"{k}, unused"


def members_text(r: dict) -> str:
    if r["kind"] not in ("uniform_buffer", "storage_buffer"):
        return ""
    head = f"`{r.get('type_name', '?')}`, {r.get('size', '?')} B"
    mem = [f"{m['offset']}: `{m['name']}` `{m['type']}`" for m in r.get("members", [])]
    return "<br>".join([head, *mem])


def hlsl_sampler(stage: dict, r: dict) -> str | None:
    b = stage["targets"].get("hlsl", {}).get("bindings") or {}
    for s in b.get("samplers", []):
        if s["set"] == r["set"] and s["binding"] == r["binding"]:
            return f"`{s['index_array']}[{s['index']}]` into `{s['heap']}`"
    return None


def target_text(target: str, stage: dict, r: dict) -> str:
    x = r.get("targets", {}).get(target)
    if x is None:
        return "—"
    if x.get("declared") is False:
        return "not declared"
    if target == "spirv":
        return f"set {x['set']}, binding {x['binding']}"
    if target == "wgsl":
        return f"`@group({x['group']}) @binding({x['binding']})`"
    if target == "hlsl":
        if "register" in x:
            return f"`register({x['register']}, space{x['space']})`"
        if r["kind"] == "sampler":
            return hlsl_sampler(stage, r) or "not in the sampler heap"
        return "—"
    if target.startswith("glsl"):
        if "block" in x:
            return f"block `{x['block']}`"
        out = []
        for su in x.get("sampler_uniforms", []):
            if r["kind"] == "sampler":
                out.append(f"in `{su['name']}` (unit {su['texture_unit']})")
            else:
                extra = "" if su.get("sampler") is not None else ", no sampler"
                out.append(f"`{su['name']}` unit {su['texture_unit']}{extra}")
        return "<br>".join(out) or "—"
    return json.dumps(x, sort_keys=True)


def hlsl_heaps(stages: dict, order: list[str]) -> list[str]:
    seen: list[str] = []
    for sn in order:
        b = stages[sn]["targets"].get("hlsl", {}).get("bindings") or {}
        if not b.get("samplers"):
            continue
        h = b.get("sampler_heap")
        if h:
            seen.append(f"`{h['name']}` at `register({h['register']}, space{h['space']})` ({h['size']} samplers)")
        for a in b.get("sampler_index_arrays", []):
            seen.append(f"`{a['name']}` (set {a['group']}) at `register({a['register']}, space{a['space']})`, "
                        f"at least {a['min_length']} entries")
    return list(dict.fromkeys(seen))


def io_text(items: list[dict]) -> str:
    return ", ".join(f"{i['location']} `{i['name']}` `{i['type']}`" for i in items) or "none"


def same_glsl_es(entry: dict) -> bool:
    for v in entry["variants"].values():
        for s in v["stages"].values():
            for r in s["resources"]:
                if r["targets"].get("glsl300es") != r["targets"].get("glsl310es"):
                    return False
    return True


def variant_with(entry: dict, base: str, axis: str, value: str) -> str | None:
    want = dict(entry["variants"][base]["features"], **{axis: value})
    for n, v in sorted(entry["variants"].items()):
        if v["features"] == want:
            return n
    return None


def rkey(r: dict) -> tuple:
    return (r["set"], r["binding"])


def stage_diff(sn: str, a: dict, b: dict) -> list[str]:
    """What stage `sn` of another variant (b) has different from the representative (a)."""
    out = []
    ra, rb = {rkey(r): r for r in a["resources"]}, {rkey(r): r for r in b["resources"]}
    label = lambda r: f"`{r['name']}` ({r['set']}/{r['binding']})"
    for k, r in ra.items():
        if k not in rb:
            out.append(f"no {label(r)}")
    for k, r in rb.items():
        if k not in ra:
            out.append(f"adds {label(r)}")
            continue
        old, what = ra[k], []
        if old.get("used") and not r.get("used"):
            what.append("unused")
        elif not old.get("used") and r.get("used"):
            what.append("used")
        if old.get("members") != r.get("members") or old.get("size") != r.get("size"):
            what.append("another block layout")
        undeclared = []
        for t in TARGETS:
            if old["targets"].get(t) == r["targets"].get(t):
                continue
            if r["targets"].get(t, {}).get("declared") is False:
                undeclared.append(t)
            else:
                what.append(f"{t}: {target_text(t, b, r)}")
        if undeclared:
            what.append(f"not declared on {', '.join(undeclared)}")
        if what:
            out.append(f"{label(r)} {', '.join(what)}")
    oa = {(o["location"], o["name"], o["type"]) for o in a.get("outputs", [])}
    ob = {(o["location"], o["name"], o["type"]) for o in b.get("outputs", [])}
    for o in sorted(oa - ob):
        out.append(f"no output location {o[0]} (`{o[1]}` `{o[2]}`)")
    for o in sorted(ob - oa):
        out.append(f"adds output location {o[0]} (`{o[1]}` `{o[2]}`)")
    ia = {(i["location"], i["name"], i["type"]) for i in a.get("inputs", [])}
    ib = {(i["location"], i["name"], i["type"]) for i in b.get("inputs", [])}
    if ia != ib:
        out.append(f"inputs {io_text(b.get('inputs', []))}")
    return [f"`{sn}`: " + "; ".join(out)] if out else []


def feature_notes(entry: dict, rep: str) -> list[str]:
    notes = []
    base = entry["variants"][rep]
    for axis, feat in sorted(entry["features"].items()):
        for value, define in feat["values"].items():
            if value == base["features"][axis]:
                continue
            other = variant_with(entry, rep, axis, value)
            head = f"- `{axis}={value}` (`{feat['define']}={define}` in {', '.join(code(s) for s in feat['stages'])})"
            if other is None:
                notes.append(f"{head}: not in the pack with the other features of `{rep}`.")
                continue
            ov = entry["variants"][other]
            diffs = []
            for sn in base["stages"]:
                if sn in ov["stages"]:
                    diffs += stage_diff(sn, base["stages"][sn], ov["stages"][sn])
            what = "; ".join(diffs) if diffs else "same resources, bindings and outputs (only the code differs)"
            notes.append(f"{head}, variant `{other}`: {what}.")
    return notes


def gen_bindings(t, manifest) -> str:
    entry = tech_entry(manifest, t.name)
    rep = representative(entry)
    stages = entry["variants"][rep]["stages"]
    feats = ", ".join(f"{a}={v}" for a, v in sorted(entry["variants"][rep]["features"].items()))
    parts = [f"From `targets/manifest.json`, variant `{rep}`" + (f" ({feats})" if feats else "")
             + ": the one that uses the most resources. `set/binding` is the canonical GLSL's "
             "(and SPIR-V's); the other columns are what the resource becomes on that target"
             + (" (glsl310es: the same names and units as glsl300es)" if same_glsl_es(entry) else "") + ".\n"]
    for pname, prog in entry["programs"].items():
        order = program_stages(entry, prog)
        parts.append(f"#### Program `{pname}`: {' + '.join(code(s) for s in order)}\n\n{prog.get('doc', '')}\n")
        rows = []
        for sn in order:
            st = stages[sn]
            for r in st["resources"]:
                rows.append([f"{code(sn)} ({st['stage']})", f"{r['set']}/{r['binding']}", code(r["name"]),
                             kind_text(r), members_text(r), *(target_text(tg, st, r) for tg in TARGETS)])
        if rows:
            parts.append(table(["stage", "set/binding", "resource", "kind", "block members (offset: name type)",
                                *TARGETS], rows))
        else:
            parts.append("No resources.\n")
        bullets = []
        for sn in order:
            st = stages[sn]
            bi = st.get("builtins") or {}
            used = [f"{d} {', '.join(code(b) for b in bi.get(k, []))}" for k, d in (("inputs", "in"), ("outputs", "out"))
                    if bi.get(k)]
            bullets.append(f"- `{sn}` inputs: {io_text(st.get('inputs', []))}; outputs: {io_text(st.get('outputs', []))}"
                           + (f"; built-ins {', '.join(used)}" if used else ""))
        heaps = hlsl_heaps(stages, order)
        if heaps:
            bullets.append("- HLSL samplers are indices into naga's sampler heap: " + "; ".join(heaps))
        parts.append("\n".join(bullets) + "\n")
    notes = feature_notes(entry, rep)
    if notes:
        parts.append(f"What the other feature values change, against `{rep}`:\n\n" + "\n".join(notes) + "\n")
    return "\n".join(parts)


# ------------------------------------------------------------------------------ variants
def recipe_excludes(name: str) -> list[dict]:
    p = ROOT / "shaders" / name / "technique.toml"
    if not p.exists():
        return []
    return tomllib.loads(p.read_text(encoding="utf-8")).get("variants", {}).get("exclude", [])


def gen_variants(t, manifest) -> str:
    entry = tech_entry(manifest, t.name)
    axes = sorted(entry["features"])
    parts = []
    if axes:
        parts.append(table(["feature", "#define", "in stages", "values", "doc"], [
            [code(a), code(entry["features"][a]["define"]),
             ", ".join(code(s) for s in entry["features"][a]["stages"]),
             ", ".join(f"`{v}` = {d}" for v, d in entry["features"][a]["values"].items()),
             entry["features"][a].get("doc", "")] for a in axes]))
    rows = [[code(n), *(code(v["features"].get(a, "")) for a in axes)] for n, v in sorted(entry["variants"].items())]
    parts.append(f"{len(rows)} variant{'s' if len(rows) != 1 else ''} in the pack:\n\n" + table(["variant", *axes], rows))
    ex = recipe_excludes(t.name)
    if ex:
        parts.append("Excluded by the recipe: " + "; ".join(
            ", ".join(f"{k}={v}" for k, v in sorted(e.items())) for e in ex) + ".\n")
    return "\n".join(parts)


# ------------------------------------------------------------------------------ pages
PAGE_GENERATORS = {"params": gen_params, "bindings": gen_bindings, "variants": gen_variants}

STUB = """# `{name}`

{summary}

TODO: the paper's section and type, what it draws, its passes in the frame graph, culling,
numerical notes, an image.

## Parameters

<!-- generated:params -->
<!-- /generated:params -->

## Variants

<!-- generated:variants -->
<!-- /generated:variants -->

## Bindings

<!-- generated:bindings -->
<!-- /generated:bindings -->
"""


def fill(path: Path, text: str, gens: dict, required: tuple[str, ...]) -> str:
    rel_path = rel(path)
    opened = OPEN.findall(text)
    found = [m.group("name") for m in REGION.finditer(text)]
    if len(opened) != len(found):
        raise DocError(f"{rel_path}: a `<!-- generated:NAME -->` marker without its `<!-- /generated:NAME -->`")
    for n in found:
        if n not in gens:
            raise DocError(f"{rel_path}: unknown generated region {n!r} (known here: {', '.join(gens)})")
        if found.count(n) > 1:
            raise DocError(f"{rel_path}: generated region {n!r} appears twice")
    for n in required:
        if n not in found:
            raise DocError(f"{rel_path}: no generated region {n!r}: add `<!-- generated:{n} -->` and "
                           f"`<!-- /generated:{n} -->` where it belongs")

    def sub(m):
        body = gens[m.group("name")]()
        if not body.endswith("\n"):
            body += "\n"
        return f"{m.group(1)}{body}{m.group(4)}"
    return REGION.sub(sub, text)


def outputs(manifest) -> dict[Path, tuple[str | None, str]]:
    """path -> (committed text or None, generated text)."""
    out: dict[Path, tuple[str | None, str]] = {}
    for name, t in techniques.REGISTRY.items():
        path = PAGES / f"{name}.md"
        old = path.read_text(encoding="utf-8") if path.exists() else None
        src = old if old is not None else STUB.format(name=name, summary=t.summary)
        gens = {k: (lambda f=f, t=t: f(t, manifest)) for k, f in PAGE_GENERATORS.items()}
        out[path] = (old, fill(path, src, gens, PAGE_REGIONS))
    extra = [(INDEX_MD, {"index": lambda: gen_index(manifest)}),
             (SCENES_MD, {"technique-params": lambda: gen_technique_params(manifest)})]
    for path, gens in extra:
        if not path.exists():
            raise DocError(f"{rel(path)}: missing")
        old = path.read_text(encoding="utf-8")
        out[path] = (old, fill(path, old, gens, tuple(gens)))
    for path in sorted(PAGES.glob("*.md")):
        if path != INDEX_MD and path.stem not in techniques.REGISTRY:
            raise DocError(f"{rel(path)}: no technique {path.stem!r} in harness/toonflect_harness/techniques")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="exit 1 if a generated region differs from the file")
    a = ap.parse_args(argv)
    try:
        manifest = json.loads(MANIFEST.read_text(encoding="utf-8"))
        files = outputs(manifest)
    except DocError as e:
        print(f"gen_docs: {e}", file=sys.stderr)
        return 1
    stale = [p for p, (old, new) in files.items() if old != new]
    if a.check:
        for p in stale:
            what = "missing" if files[p][0] is None else "stale"
            print(f"{rel(p)}: {what}; run .venv/bin/python scripts/gen_docs.py", file=sys.stderr)
        return 1 if stale else 0
    for p in stale:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(files[p][1], encoding="utf-8")
        print(f"wrote {rel(p)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
