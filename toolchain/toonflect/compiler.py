"""Compile stage files to every target, through the cache and the native compiler pool.

Flow for one stage (docs/toolchain.md has the picture):
  canonical GLSL --flatten--> text --glslang--> SPIR-V --spirv-val
      SPIR-V --naga--> WGSL (naga validator [+ tint]), HLSL (glslang HLSL front end),
                       GLSL ES 3.00 / 3.10 (glslang ES profile); reflection from naga's IR.
Every step's result is cached by content (cache.py). All glslang work of a build goes to
one `toonflect-native` process per core, in two batches (GLSL -> SPIR-V, then SPIR-V ->
targets), so no step pays a process start or glslang's built-in table set-up per file.
"""
from __future__ import annotations

import base64
import hashlib
import shutil
import subprocess
import tempfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from . import diagnostics
from .cache import Cache, key_of
from .errors import CompileError, Diagnostic, UsageError
from .paths import display
from .preprocess import Flattened, flatten

NATIVE_STAGE = {"vertex": "vert", "fragment": "frag", "compute": "comp"}
TRANSLATED = ["wgsl", "hlsl", "glsl300es", "glsl310es"]

# glslang builds its built-in symbol tables once per process and language: GLSL 450 about
# 110 ms, GLSL ES 3.10 about 65 ms, HLSL about 35 ms, GLSL ES 3.00 about 10 ms (measured,
# docs/toolchain.md). With two or more workers the work is split so that each language's
# tables are built in one process only: worker 0 compiles GLSL and checks WGSL and ES 3.00,
# worker 1 checks HLSL and ES 3.10; and each worker builds its tables in the background
# while Python prepares the sources.
SPLIT = {0: ["wgsl", "glsl300es"], 1: ["hlsl", "glsl310es"]}
_V = "void main() { gl_Position = vec4(0.0); }"
_F = "layout(location = 0) out vec4 o; void main() { o = vec4(1.0); }"
WARMUP = {
    "glsl": [{"op": "glsl_to_spirv", "source": f"#version 450\n{_V}\n", "stage": "vert", "name": "warmup", "target_env": "vulkan1.1"},
             {"op": "glsl_to_spirv", "source": f"#version 450\n{_F}\n", "stage": "frag", "name": "warmup", "target_env": "vulkan1.1"}],
    "glsl300es": [{"op": "glsl_es_check", "source": f"#version 300 es\nprecision highp float;\n{s}\n", "stage": st}
                  for s, st in ((_V, "vert"), (_F, "frag"))],
    "glsl310es": [{"op": "glsl_es_check", "source": f"#version 310 es\nprecision highp float;\n{s}\n", "stage": st}
                  for s, st in ((_V, "vert"), (_F, "frag"))],
    "hlsl": [{"op": "hlsl_to_spirv", "source": "float4 main() : SV_Position { return 0; }\n", "stage": "vert", "entry": "main", "invert_y": False},
             {"op": "hlsl_to_spirv", "source": "float4 main() : SV_Target0 { return 1; }\n", "stage": "frag", "entry": "main", "invert_y": False}],
}


@dataclass
class Unit:
    source: Path
    stage: str                           # vertex | fragment | compute
    defines: dict[str, str]
    include_dirs: list[Path]


@dataclass
class StageResult:
    unit: Unit
    flat: Flattened
    source_hash: str
    spirv: bytes | None = None
    reflection: dict | None = None
    outputs: dict[str, dict] = field(default_factory=dict)
    errors: list[Diagnostic] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


class Compiler:
    """One build's compiler: a cache, a lazily started native pool, and tool versions."""

    def __init__(self, cache: Cache, jobs: int | None = None):
        from . import native
        self._native = native
        self.cache = cache
        self.jobs = jobs
        self._pool = None
        try:
            self.versions = native.versions()
            # cache keys also cover the exact native binary; the manifest records only versions
            self.key_tools = dict(self.versions, native_build=native.build_id())
        except native.NativeError as e:
            raise UsageError(str(e)) from None
        self.tint = shutil.which("tint")
        self.tint_validated = 0
        self.compiled = 0            # native glsl_to_spirv requests actually run
        self.translated = 0          # native naga_translate requests actually run

    def pool(self):
        if self._pool is None:
            self._pool = self._native.NativePool(self.jobs)
        return self._pool

    def warm(self, targets: list[str]) -> None:
        """Start the workers and build glslang's tables for what each will do (see SPLIT)."""
        pool = self.pool()
        if pool.workers == 1:
            plan = [WARMUP["glsl"] + [r for t in targets if t in WARMUP for r in WARMUP[t]]]
        else:
            plan = [WARMUP["glsl"] + [r for t in SPLIT[0] if t in targets for r in WARMUP.get(t, [])],
                    [r for t in SPLIT[1] if t in targets for r in WARMUP.get(t, [])]]
        pool.warm(plan)

    def _pinned(self) -> bool:
        return self.pool().workers >= 2

    def close(self):
        if self._pool is not None:
            self._pool.close()
            self._pool = None

    def _run(self, requests: list[dict], affinity=None) -> list[dict]:
        if not requests:
            return []
        try:
            return self.pool().run(requests, affinity)
        except self._native.NativeError as e:
            raise CompileError(f"toonflect-native failed: {e}") from None

    # -- the two phases -------------------------------------------------------------------
    def compile(self, units: list[Unit], targets: list[str]) -> list[StageResult]:
        results = []
        for u in units:
            flat = flatten(u.source, u.include_dirs, u.defines)
            results.append(StageResult(u, flat, "sha256:" + hashlib.sha256(flat.text.encode()).hexdigest()))
        self._targets = targets
        self._to_spirv(results)
        self._translate([r for r in results if r.spirv is not None], [t for t in targets if t in TRANSLATED])
        if "wgsl" in targets and self.tint:
            self._tint([r for r in results if r.spirv is not None])
        return results

    def _to_spirv(self, results: list[StageResult]) -> None:
        keys, todo = {}, {}
        for r in results:
            k = key_of({"op": "glsl_to_spirv+validate", "text": r.flat.text, "stage": r.unit.stage,
                        "target_env": "vulkan1.1", "tools": self.key_tools})
            keys[id(r)] = k
            if k not in todo and self.cache.get(k) is None:
                todo[k] = r
        if todo:
            self.warm(self._targets)
        reqs = []
        for k, r in todo.items():
            reqs.append({"op": "glsl_to_spirv", "source": r.flat.text, "stage": NATIVE_STAGE[r.unit.stage],
                         "name": display(r.unit.source), "target_env": "vulkan1.1"})
        self.compiled += len(reqs)
        resps = self._run(reqs, [0] * len(reqs) if self._pinned() and self.pool().workers == 2 else None)
        fresh: dict[str, dict] = {}
        val_reqs, val_keys = [], []
        for (k, r), resp in zip(todo.items(), resps):
            if not resp.get("ok"):
                fresh[k] = {"ok": False, "log": resp.get("log") or resp.get("error", "")}
                continue
            fresh[k] = {"ok": True, "spirv": resp["spirv"], "log": resp.get("log", "")}
            val_reqs.append({"op": "spirv_validate", "spirv": resp["spirv"], "target_env": "vulkan1.1"})
            val_keys.append(k)
        for k, resp in zip(val_keys, self._run(val_reqs, [0] * len(val_reqs) if self._pinned() and self.pool().workers == 2 else None)):
            if not resp.get("ok"):
                fresh[k] = {"ok": False, "stage": "spirv-val", "log": resp.get("log") or resp.get("error", "")}
            else:
                self.cache.put(k, fresh[k])         # only successes are cached
        for r in results:
            k = keys[id(r)]
            entry = fresh.get(k) or self.cache.get(k)
            name = display(r.unit.source)
            if entry["ok"]:
                r.spirv = base64.b64decode(entry["spirv"])
            elif entry.get("stage") == "spirv-val":
                r.errors.append(Diagnostic(name, None, None,
                                           f"spirv-val rejected the SPIR-V glslang produced: {entry['log'].strip()}"))
            else:
                diags = diagnostics.from_glslang(entry["log"], name)
                r.errors.extend(diags or [Diagnostic(name, None, None, entry["log"].strip() or "glslang failed")])

    def _translate(self, results: list[StageResult], targets: list[str]) -> None:
        versions = self.key_tools
        plan = []      # (result, spirv_sha, missing targets, keys)
        for r in results:
            sha = hashlib.sha256(r.spirv).hexdigest()
            keys = {t: key_of({"op": "naga_translate", "spirv": sha, "stage": r.unit.stage, "target": t,
                               "tools": versions}) for t in targets}
            keys["reflection"] = key_of({"op": "reflect", "spirv": sha, "stage": r.unit.stage, "tools": versions})
            have = {t: self.cache.get(k) for t, k in keys.items()}
            for t, v in have.items():
                if v is not None:
                    if t == "reflection":
                        r.reflection = v
                    else:
                        r.outputs[t] = v
            missing = [t for t in targets if have[t] is None]
            if missing or have["reflection"] is None:
                plan.append((r, missing, keys))
        # one request per (stage, worker share of the targets); a stage's reflection comes
        # with every share, the first one is kept
        reqs, where, affinity = [], [], []
        shares = [(None, None)] if not self._pinned() else [(w, ts) for w, ts in SPLIT.items()]
        for r, missing, keys in plan:
            for w, ts in shares:
                part = missing if ts is None else [t for t in missing if t in ts]
                if not part and (w not in (None, 0)):
                    continue
                reqs.append({"op": "naga_translate", "spirv": base64.b64encode(r.spirv).decode(),
                             "stage": NATIVE_STAGE[r.unit.stage], "targets": part})
                where.append((r, part, keys))
                affinity.append(w)
        self.translated += len(plan)
        failed: set[int] = set()
        for (r, part, keys), resp in zip(where, self._run(reqs, affinity if self._pinned() else None)):
            name = display(r.unit.source)
            if not resp.get("ok"):
                if id(r) not in failed:
                    failed.add(id(r))
                    r.errors.append(Diagnostic(name, None, None,
                                               "naga could not read the SPIR-V glslang produced: "
                                               + (resp.get("log") or resp.get("error") or "").strip()))
                continue
            if r.reflection is None:
                r.reflection = resp["reflection"]
                self.cache.put(keys["reflection"], r.reflection)
            for t in part:
                out = resp["outputs"].get(t)
                if out is None:
                    r.errors.append(Diagnostic(name, None, None, f"{t}: no output from toonflect-native"))
                    continue
                entry = {k: out.get(k) for k in ("ok", "unsupported", "text", "log", "validated_by", "bindings", "entry_point")}
                r.outputs[t] = entry
                if entry["ok"] or entry.get("unsupported"):
                    self.cache.put(keys[t], entry)
        for r in results:
            name = display(r.unit.source)
            for t in targets:
                out = r.outputs.get(t)
                if out is None or out["ok"]:
                    continue
                if out.get("unsupported"):
                    r.warnings.append(f"{name}: warning: {t}: unsupported: {out['unsupported']}")
                else:
                    r.errors.append(Diagnostic(name, None, None, f"{t} ({r.unit.stage}): " + (out.get("log") or "failed").strip()))

    def _tint(self, results: list[StageResult]) -> None:
        """Optional second WGSL validator (Chrome's tint), when a tint binary is installed."""
        jobs = [(r, r.outputs["wgsl"]["text"]) for r in results
                if r.outputs.get("wgsl", {}).get("ok")]

        def check(item):
            r, text = item
            k = key_of({"op": "tint", "wgsl": hashlib.sha256(text.encode()).hexdigest(),
                        "tint": _file_sha(self.tint)})
            if self.cache.get(k) is not None:
                return r, None
            with tempfile.TemporaryDirectory(prefix="toonflect-tint-") as d:
                src = Path(d) / "stage.wgsl"
                src.write_text(text)
                p = subprocess.run([self.tint, "--format", "wgsl", "-o", "/dev/null", str(src)],
                                   capture_output=True)
            if p.returncode == 0:
                self.cache.put(k, {"ok": True})
                return r, None
            return r, (p.stderr or p.stdout).decode(errors="replace").strip()

        with ThreadPoolExecutor(max_workers=self.jobs or None) as ex:
            for r, err in ex.map(check, jobs):
                if err is None:
                    self.tint_validated += 1
                else:
                    r.errors.append(Diagnostic(display(r.unit.source), None, None, f"wgsl: tint rejected naga's output: {err}"))


_sha_cache: dict[str, str] = {}


def _file_sha(path: str) -> str:
    if path not in _sha_cache:
        _sha_cache[path] = hashlib.sha256(Path(path).read_bytes()).hexdigest()
    return _sha_cache[path]


def raise_errors(results: list[StageResult]) -> None:
    diags = [d for r in results for d in r.errors]
    if diags:
        # the same error in a shared include shows once per stage that includes it: dedupe
        seen, uniq = set(), []
        for d in diags:
            if str(d) not in seen:
                seen.add(str(d))
                uniq.append(d)
        raise CompileError(diagnostics=uniq)
