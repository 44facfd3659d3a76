"""The mediump variant of the GLSL ES outputs: the measured float16-safe library functions
evaluated at `mediump`, everything else as shipped (`highp`).

Contract
- The list comes from the measurement, never typed here: `include/mediump.json` (written by
  `tests/fixtures/math/mathcheck.py --mediump`, the float16 emulation of every checked
  function of include/ against float64; tests/test_mediump.py recomputes it). A function is
  used when its entry says `"ok": true` AND the stage's include closure holds a file whose
  SHA-256 is the entry's `include_sha256` (the text that was measured: a team's own
  function of the same name, or an include edited since the measurement, never gets
  mediump).
- `mediump(text, names)` is a pure text pass over naga's GLSL ES output (which keeps each
  library function as a function named by glslang's mangled signature, e.g.
  `toon_ramp_u0028_vf3_u003b_vf3_u003b`, under a global `precision highp float;`). For each
  named function that is defined in the text it qualifies `mediump` the return type, the
  parameters and every local variable whose type is a float type (float, vecN, matN,
  matNxM); int and bool types and everything outside those functions are left byte for
  byte (the measurement models float mediump only). GLSL ES's precision rules then evaluate
  the function's float arithmetic at mediump. A name that is not in the text is skipped.
- It refuses (`PrecisionError`, with the reason) rather than guess when a function to
  change does not have the expected shape: no global `precision highp float;`, a header or
  parameter it cannot read, a prototype or a second definition, a declaration that already
  has a qualifier or is of a struct type, a line with more than one statement, or a write to
  a parameter (an `out`/`inout` copy-out would carry a mediump value back to the caller,
  which the measurement does not cover).
- `attach(compiler, results, targets)` (called by build.py before the native pool closes)
  runs the pass on every GLSL ES output, validates each changed text with glslang in the ES
  profile (the native `glsl_es_check` op, one batch request per worker, each language on the
  worker that compiler.SPLIT gives its glslang tables to), caches each verdict by content
  (key: the text's SHA-256, stage, tool versions), and stores the text in
  `result.outputs["<target>-mediump"]`. A text glslang rejects fails the build.
- `files(result, rels)` gives the files to write (`<stage>.mediump.glsl` beside the
  highp one); `manifest_entry` the stage's `targets.<glsl target>.mediump` object: always
  present for an `ok` GLSL ES target, its `path` the mediump file, or the highp one with
  `"functions": []` when the stage uses none of the functions (an engine reads one field).
Deterministic: the same text and list give the same bytes.
"""
from __future__ import annotations

import hashlib
import json
import re
import threading
from pathlib import Path

from .cache import key_of
from .errors import CompileError, Diagnostic, UsageError
from .paths import INCLUDE, display

MEDIUMP_JSON = INCLUDE / "mediump.json"
GLSL_ES = ("glsl300es", "glsl310es")
SUFFIX = "-mediump"                      # result.outputs key: "glsl300es-mediump"
NATIVE_STAGE = {"vertex": "vert", "fragment": "frag", "compute": "comp"}

FLOAT_TYPES = {"float", "vec2", "vec3", "vec4", "mat2", "mat3", "mat4",
               *(f"mat{c}x{r}" for c in (2, 3, 4) for r in (2, 3, 4))}
KEPT_TYPES = {"int", "ivec2", "ivec3", "ivec4", "uint", "uvec2", "uvec3", "uvec4",
              "bool", "bvec2", "bvec3", "bvec4"}
QUALIFIERS = {"const", "highp", "mediump", "lowp", "precise", "invariant", "in", "out", "inout",
              "uniform", "flat", "smooth", "centroid"}
STATEMENTS = {"return", "else", "case", "default", "break", "continue", "discard", "if", "while",
              "for", "do", "switch"}
GLOBAL_DEFAULT = "\nprecision highp float;\n"

_HEADER = re.compile(r"(?P<ret>[A-Za-z_]\w*) (?P<name>[A-Za-z_]\w*)\((?P<params>.*)\) \{")
_PARAM = re.compile(r"(?:(?P<q>inout|in|out) )?(?P<type>[A-Za-z_]\w*) (?P<var>[A-Za-z_]\w*)")
_LOOKS_DECL = re.compile(r"\s+(?P<type>[A-Za-z_]\w*)\s+(?P<var>[A-Za-z_]\w*)")
_DECL = re.compile(r"(?P<ind>\s+)(?P<type>[A-Za-z_]\w*) (?P<var>[A-Za-z_]\w*)(?P<arr>\[\d+\])?(?P<rest> = [^;]*)?;")


class PrecisionError(ValueError):
    """A function to qualify whose text does not have the shape the pass knows."""


def naga_name(signature: str) -> str:
    """glslang's mangled name as naga's GLSL writer spells it:
    "toon_ramp(vf3;vf3;" -> "toon_ramp_u0028_vf3_u003b_vf3_u003b"."""
    return signature.replace("(", "_u0028_").replace(";", "_u003b_").rstrip("_")


# ----------------------------------------------------------------------------- the list
def load(path: Path = MEDIUMP_JSON) -> list[dict]:
    """The functions include/mediump.json measured safe ("ok": true), in file order."""
    where = display(path)
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise UsageError(f"{where}: missing (write it: .venv/bin/python tests/fixtures/math/mathcheck.py --mediump)") from None
    except (OSError, ValueError) as e:
        raise UsageError(f"{where}: cannot be read as JSON ({e})") from None
    out = []
    fns = doc.get("functions") if isinstance(doc, dict) else None
    if not isinstance(fns, list):
        raise UsageError(f"{where}: no list \"functions\"")
    for i, f in enumerate(fns):
        if not isinstance(f, dict) or f.get("ok") not in (True, False, None):
            raise UsageError(f"{where}: functions[{i}]: not an object with ok true, false or null")
        if f["ok"] is not True:
            continue
        for k in ("function", "signature", "include", "include_sha256"):
            if not isinstance(f.get(k), str) or not f[k]:
                raise UsageError(f"{where}: functions[{i}].{k}: missing or not a string")
        if not f["signature"].startswith(f["function"] + "(") or not re.fullmatch(r"[\w(;]+", f["signature"]):
            raise UsageError(f"{where}: functions[{i}].signature: {f['signature']!r} is not a glslang mangled "
                             f"signature of {f['function']}")
        out.append({k: f[k] for k in ("function", "signature", "include", "include_sha256")})
    return out


def applicable(entries: list[dict], files: list[Path], memo: dict | None = None) -> list[dict]:
    """The entries whose measured include file (by SHA-256) is in `files` (a stage's closure)."""
    memo = {} if memo is None else memo
    shas = set()
    for p in files:
        k = str(p)
        if k not in memo:
            try:
                memo[k] = hashlib.sha256(Path(p).read_bytes()).hexdigest()
            except OSError:
                memo[k] = None
        shas.add(memo[k])
    return [e for e in entries if e["include_sha256"] in shas]


# ----------------------------------------------------------------------------- the pass
def _qualify(type_: str, what: str, fn: str) -> str:
    if type_ in FLOAT_TYPES:
        return f"mediump {type_}"
    if type_ in KEPT_TYPES or (type_ == "void" and what == "return type"):
        return type_
    if type_ in QUALIFIERS:
        raise PrecisionError(f"{fn}: {what} already has a qualifier ({type_!r})")
    raise PrecisionError(f"{fn}: {what} is of type {type_!r} (a struct or a type the pass does not know)")


def _function(lines: list[str], start: int, name: str) -> tuple[int, list[str], list[str]]:
    """(end line index, new lines, parameter names) for the function whose header is lines[start]."""
    m = _HEADER.fullmatch(lines[start])
    if not m or m["name"] != name:
        raise PrecisionError(f"{name}: cannot read its header {lines[start]!r}")
    params, names = [], []
    if m["params"].strip():
        for p in m["params"].split(", "):
            pm = _PARAM.fullmatch(p)
            if not pm:
                raise PrecisionError(f"{name}: cannot read parameter {p!r}")
            q = f"{pm['q']} " if pm["q"] else ""
            what = f"parameter {pm['var']!r}"
            params.append(f"{q}{_qualify(pm['type'], what, name)} {pm['var']}")
            names.append(pm["var"])
    out = [f"{_qualify(m['ret'], 'return type', name)} {name}({', '.join(params)}) {{"]
    writes = [re.compile(rf"\s+{re.escape(v)}\b(?:\[[^\]]*\]|\.\w+)*\s*(?:[-+*/%&|^]|<<|>>)?=(?!=)") for v in names]
    steps = [re.compile(rf"(?:\+\+|--)\s*{re.escape(v)}\b|\b{re.escape(v)}\b\s*(?:\+\+|--)") for v in names]
    i = start + 1
    while True:
        if i >= len(lines):
            raise PrecisionError(f"{name}: no closing '}}' at the start of a line")
        line = lines[i]
        if line == "}":
            break
        for v, w, s in zip(names, writes, steps):
            if w.match(line) or s.search(line):
                raise PrecisionError(f"{name}: writes its parameter {v!r} (a copy-out would carry mediump "
                                     f"to the caller): {line.strip()!r}")
        look = _LOOKS_DECL.match(line)
        if look and look["type"] not in STATEMENTS:
            if look["type"] in QUALIFIERS:
                raise PrecisionError(f"{name}: the declaration {line.strip()!r} already has a qualifier")
            d = _DECL.fullmatch(line)
            if not d or d["var"] in QUALIFIERS:
                raise PrecisionError(f"{name}: cannot read the declaration {line.strip()!r}")
            what = f"local {d['var']!r}"
            line = f"{d['ind']}{_qualify(d['type'], what, name)} {d['var']}{d['arr'] or ''}{d['rest'] or ''};"
        out.append(line)
        i += 1
    return i, out, names


def mediump(text: str, names: list[str]) -> tuple[str, list[str]]:
    """`text` with the functions `names` (naga's names) qualified mediump; returns the new text
    and the names changed, in text order. Text outside those functions is kept byte for byte."""
    wanted = set(names)
    lines = text.split("\n")
    starts: dict[str, list[int]] = {}
    for i, line in enumerate(lines):
        m = re.match(r"[A-Za-z_]\w* ([A-Za-z_]\w*)\(", line)
        if m and m[1] in wanted:
            starts.setdefault(m[1], []).append(i)
    if not starts:
        return text, []
    if GLOBAL_DEFAULT not in text:
        raise PrecisionError("the text has no global `precision highp float;` (not naga's GLSL ES output?)")
    for n, at in starts.items():
        if len(at) != 1:
            raise PrecisionError(f"{n}: {len(at)} definitions or prototypes (lines "
                                 f"{', '.join(str(i + 1) for i in at)}); the pass qualifies exactly one")
    out, changed, i = [], [], 0
    by_line = {at[0]: n for n, at in starts.items()}
    while i < len(lines):
        if i in by_line:
            end, new, _ = _function(lines, i, by_line[i])
            out.extend(new)
            out.append(lines[end])
            changed.append(by_line[i])
            i = end + 1
        else:
            out.append(lines[i])
            i += 1
    return "\n".join(out), changed


def variant_path(rel: str) -> str:
    """glsl300es/toon/outline-on/toon.frag.glsl -> glsl300es/toon/outline-on/toon.frag.mediump.glsl"""
    if not rel.endswith(".glsl"):
        raise ValueError(rel)
    return rel[: -len(".glsl")] + ".mediump.glsl"


# ----------------------------------------------------------------------------- the build
def attach(comp, results, targets: list[str], path: Path = MEDIUMP_JSON, strict: bool = True) -> int:
    """Run the pass on every GLSL ES output of `results` and validate what changed (see the
    contract); returns how many texts glslang checked now (the rest came from the cache).
    `strict` (build): a refusal or a rejected text is a CompileError. Not strict (`compile`
    of a team's tree, which reports per stage): that stage's mediump variant is the highp
    file, and its manifest entry says why."""
    ts = [t for t in GLSL_ES if t in targets]
    if not ts:
        return 0
    entries = load(path)
    by_name = {naga_name(e["signature"]): e["function"] for e in entries}
    memo: dict = {}
    todo: dict[str, tuple] = {}                 # cache key -> (target, request, [(result, target)])
    failed: list[Diagnostic] = []
    for r in results:
        if r.spirv is None or r.errors:
            continue
        use = [naga_name(e["signature"]) for e in applicable(entries, r.flat.files, memo)]
        for t in ts:
            o = r.outputs.get(t)
            if not use or not o or not o.get("ok"):
                continue
            try:
                text, changed = mediump(o["text"], use)
            except PrecisionError as e:
                failed.append(Diagnostic(display(r.unit.source), None, None, f"{t} mediump variant: {e}"))
                r.outputs[t + SUFFIX] = {"ok": False, "reason": f"the pass refused: {e}"}
                continue
            if not changed:
                continue
            r.outputs[t + SUFFIX] = {"ok": True, "text": text, "functions": [by_name[n] for n in changed],
                                     "validated_by": ["glslang-es"]}
            k = key_of({"op": "glsl_es_check", "text": hashlib.sha256(text.encode()).hexdigest(),
                        "stage": r.unit.stage, "tools": comp.key_tools})
            if k in todo:
                todo[k][2].append(r)
            elif comp.cache.get(k) is None:
                todo[k] = (t, {"op": "glsl_es_check", "source": text, "stage": NATIVE_STAGE[r.unit.stage],
                               "name": f"{display(r.unit.source)} ({t} mediump)"}, [r])
    if failed and strict:
        raise CompileError(diagnostics=failed)
    if not todo:
        return 0
    items = list(todo.items())
    resps = _check(comp, items)
    for (k, (t, _, rs)), resp in zip(items, resps):
        if resp.get("ok"):
            comp.cache.put(k, {"ok": True})
            continue
        log = " / ".join(l for l in (resp.get("log") or resp.get("error") or "").splitlines()
                         if l.strip() and "compilation errors" not in l)
        for r in rs:
            failed.append(Diagnostic(display(r.unit.source), None, None,
                                     f"{t} ({r.unit.stage}): glslang rejected the mediump variant: {log or 'no message'}"))
            r.outputs[t + SUFFIX] = {"ok": False, "reason": f"glslang rejected the mediump text: {log or 'no message'}"}
    if failed and strict:
        raise CompileError(diagnostics=failed)
    return len(items)


def _worker(t: str, workers: int) -> int:
    """The worker that builds target t's glslang tables in a build (compiler.SPLIT)."""
    from .compiler import SPLIT
    if workers < 2:
        return 0
    return next((w for w, ts in sorted(SPLIT.items()) if t in ts and w < workers), 0)


def _check(comp, items) -> list[dict]:
    """glsl_es_check every request: one batch per worker, each text on the worker that
    already has its language's glslang tables (building them again costs 10 to 65 ms)."""
    from . import native
    try:
        pool = comp.pool()
        share: dict[int, list[int]] = {}
        for i, (_, (t, _, _)) in enumerate(items):
            share.setdefault(_worker(t, pool.workers), []).append(i)
        resps: list[dict | None] = [None] * len(items)
        errors: list[BaseException] = []

        def run(w: int, idx: list[int]) -> None:
            try:
                got = pool.call_on(w, {"op": "batch", "requests": [items[i][1][1] for i in idx]})
                inner = got.get("responses")
                if not isinstance(inner, list) or len(inner) != len(idx):
                    raise native.NativeError(f"batch answered without its responses: {str(got)[:200]}")
                for i, resp in zip(idx, inner):
                    resps[i] = resp
            except BaseException as e:  # noqa: BLE001 - re-raised below
                errors.append(e)

        threads = [threading.Thread(target=run, args=(w, idx), daemon=True) for w, idx in sorted(share.items())]
        for th in threads:
            th.start()
        for th in threads:
            th.join()
        if errors:
            raise errors[0]
        return resps
    except native.NativeError as e:
        raise CompileError(f"toonflect-native failed: {e}") from None


def files(res, rels: dict[str, str]) -> dict[str, bytes]:
    """The mediump files of one stage: {path beside the highp file: bytes}."""
    out = {}
    for t in GLSL_ES:
        o = res.outputs.get(t + SUFFIX)
        if o is not None and o["ok"] and t in rels:
            out[variant_path(rels[t])] = o["text"].encode()
    return out


def manifest_entry(res, t: str, rel: str, highp: dict) -> dict:
    """`targets.<t>.mediump` of a stage whose `highp` entry (the target's) is ok."""
    o = res.outputs.get(t + SUFFIX)
    if o is None or not o["ok"]:
        why = ("none of the functions include/mediump.json measured safe in float16 is in this stage"
               if o is None else f"no mediump text ({o['reason']})")
        return {"path": highp["path"], "sha256": highp["sha256"], "functions": [],
                "validated_by": list(highp["validated_by"]), "reason": f"{why}: the highp file is the mediump variant"}
    return {"path": variant_path(rel), "sha256": hashlib.sha256(o["text"].encode()).hexdigest(),
            "functions": list(o["functions"]), "validated_by": list(o["validated_by"])}
