"""Compile stage files to every target, through the cache and the native compiler pool.

Flow for one stage (docs/toolchain.md has the picture):
  canonical GLSL --flatten--> text --glslang--> SPIR-V --spirv-val
      SPIR-V --naga--> WGSL (naga validator [+ tint]), HLSL (glslang HLSL front end),
                       GLSL ES 3.00 / 3.10 (glslang ES profile); reflection from naga's IR.
Every step's result is cached by content (cache.py). All glslang work of a build goes to
one `toonflect-native` process per core (`-j`), so no step pays a process start or
glslang's built-in table set-up per file. With two workers the work is streamed between
them (`_streamed`); otherwise it runs in two phases over all workers (`_phased`).
"""
from __future__ import annotations

import base64
import hashlib
import shutil
import subprocess
import tempfile
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from . import diagnostics
from .cache import Cache, key_of
from .errors import CompileError, Diagnostic, UsageError, shown
from .paths import display
from .preprocess import Flattened, flatten

NATIVE_STAGE = {"vertex": "vert", "fragment": "frag", "compute": "comp"}
TRANSLATED = ["wgsl", "hlsl", "glsl300es", "glsl310es"]

from .warmup import SPLIT, plan as warm_plan  # noqa: E402  (the split of the work: warmup.py)


@dataclass
class Unit:
    source: Path
    stage: str                           # vertex | fragment | compute
    defines: dict[str, str]
    include_dirs: list[Path]
    root: Path | None = None             # a tree given to `compile`: includes may resolve inside it
    prelude: str = ""                    # text after #version (a writer gap fill's helpers)

    def __post_init__(self):
        # a name that is not UTF-8 cannot go into the manifest, the #line directives or the
        # native protocol: refused here, before anything is compiled
        for p in [self.source, *self.include_dirs, *([self.root] if self.root else [])]:
            check_name(p)


def check_name(path: Path) -> None:
    """A UsageError when `path` is not valid UTF-8 (a byte the file system allows but that
    no manifest can record); the message shows the bad bytes escaped."""
    s = str(path)
    try:
        s.encode("utf-8")
    except UnicodeEncodeError:
        raise UsageError(f"{shown(s)}: the file name is not valid UTF-8; rename it") from None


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
    # per target: the message of a target that failed (a validator rejected naga's output,
    # naga failed); `errors` are stage errors that leave no target (glslang, includes)
    target_errors: dict[str, str] = field(default_factory=dict)


class Compiler:
    """One build's compiler: a cache, a lazily started native pool, and tool versions."""

    def __init__(self, cache: Cache, jobs: int | None = None, sampler_binding_offset: int | None = None):
        from . import native
        self.sampler_binding_offset = sampler_binding_offset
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
        self._tint_on = False
        self._tint_pool = None
        self._tint_jobs: dict[int, object] = {}
        self.compiled = 0            # native glsl_to_spirv requests actually run
        self.translated = 0          # native naga_translate requests actually run

    def pool(self):
        if self._pool is None:
            # the workers a cold build started at its entry (entry.py), else new ones
            self._pool = self._native.take_prestarted(self.jobs) or self._native.NativePool(self.jobs)
        return self._pool

    def warm(self, targets: list[str]) -> None:
        """Start the workers and build glslang's tables for what each will do (see SPLIT)."""
        pool = self.pool()
        pool.warm(warm_plan(pool.workers, targets))

    def close(self):
        if self._tint_pool is not None:          # a build that failed before the tint verdicts
            self._tint_pool.shutdown(cancel_futures=True)
            self._tint_pool = None
        if self._pool is not None:
            self._pool.close()
            self._pool = None

    def _run(self, requests: list[dict]) -> list[dict]:
        if not requests:
            return []
        try:
            return self.pool().run(requests)
        except self._native.NativeError as e:
            raise CompileError(f"toonflect-native failed: {e}") from None

    def compile(self, units: list[Unit], targets: list[str]) -> list[StageResult]:
        results = []
        for u in units:
            try:
                flat = flatten(u.source, u.include_dirs, u.defines, root=u.root, prelude=u.prelude)
            except CompileError as e:       # an include problem: report it with every other error
                r = StageResult(u, Flattened("", [u.source]), "")
                r.errors.extend(e.diagnostics or [Diagnostic(display(u.source), None, None, str(e))])
                results.append(r)
                continue
            results.append(StageResult(u, flat, "sha256:" + hashlib.sha256(flat.text.encode()).hexdigest()))
        self._native.mark("sources flattened")
        translated = [t for t in targets if t in TRANSLATED]
        self._tint_on = "wgsl" in targets and bool(self.tint)
        todo = self._spirv_todo(results)
        if todo:
            self.warm(targets)
        if todo and self.pool().workers == 2:
            self._streamed(results, todo, translated)
        else:
            self._phased(results, todo, translated)
        self._finish(results, translated)
        self._native.mark("compiled and translated")
        if "wgsl" in targets and self.tint:
            self._tint([r for r in results if r.spirv is not None])
            self._native.mark("tint verdicts")
        return results

    # -- the two schedules --------------------------------------------------------------------
    def _phased(self, results, todo, targets) -> None:
        """All GLSL -> SPIR-V on any worker, then all translations on any worker."""
        resps = self._run([self._spirv_request(r) for r in todo.values()])
        self._accept_spirv_batch(list(todo.items()), resps, None)
        self._load_spirv(results)
        jobs = []
        for r in results:
            if r.spirv is not None:
                missing, keys = self._translate_plan(r, targets)
                if missing or r.reflection is None:
                    jobs.append((r, missing, keys))
        reqs = [self._translate_request(r, missing) for r, missing, _ in jobs]
        self.translated += len(reqs)
        for (r, missing, keys), resp in zip(jobs, self._run(reqs)):
            self._accept_translation(r, missing, keys, resp)

    def _streamed(self, results, todo, targets) -> None:
        """Two workers, each with the glslang tables of its share only (SPLIT): worker 0
        compiles every stage's GLSL and hands each SPIR-V on as it is made; then it
        translates its share (WGSL, ES 3.00, ES 3.10) of each stage while worker 1
        translates the other (HLSL, the largest validation) of each as it arrives. Each worker has its own feeding
        thread; this thread plans every translation (cache look-ups), accepts every answer
        (cache writes) and starts tint on each WGSL as it comes (so tint runs while worker 1
        is still busy). No worker waits for the other's last stage."""
        import queue
        pool = self.pool()
        events: queue.Queue = queue.Queue()    # ("spirv", r) | ("answer", r, part, keys, resp) | ("end", n)
        shares = {0: queue.Queue(), 1: queue.Queue()}
        done = object()
        failures: list[BaseException] = []
        waiting: dict[str, list[StageResult]] = {}
        for r in results:                       # stages whose SPIR-V is cached go first
            if self._load_spirv([r]):
                events.put(("spirv", r))
            elif not r.errors:
                waiting.setdefault(self._spirv_key(r), []).append(r)

        def translate(w: int) -> None:
            while (item := shares[w].get()) is not done:
                r, part, keys = item
                resp = None                     # None: not answered (a failure, reported below)
                if not failures:
                    try:
                        resp = pool.call_on(w, self._translate_request(r, part))
                    except BaseException as e:  # noqa: BLE001 - re-raised below
                        failures.append(e)
                events.put(("answer", r, part, keys, resp))

        def worker0():
            try:
                for k, r in todo.items():
                    resp = pool.call_on(0, self._spirv_request(r))
                    self._accept_spirv_batch([(k, r)], [resp], lambda req: pool.call_on(0, req))
                    for same in waiting.get(k, []):
                        if self._load_spirv([same]):
                            events.put(("spirv", same))
            except BaseException as e:  # noqa: BLE001 - re-raised below
                failures.append(e)
            finally:
                events.put(("end", None))
            translate(0)

        threads = [threading.Thread(target=worker0, daemon=True), threading.Thread(target=translate, args=(1,), daemon=True)]
        for t in threads:
            t.start()
        pending, compiling, n = 0, True, 0
        try:
            while compiling or pending:
                ev = events.get()
                if ev[0] == "end":
                    compiling = False
                    for q in shares.values():
                        q.put(done)
                elif ev[0] == "spirv":
                    r = ev[1]
                    missing, keys = self._translate_plan(r, targets)
                    n += bool(missing) or r.reflection is None
                    parts = ([x for x in missing if x not in SPLIT[1]], [x for x in missing if x in SPLIT[1]])
                    for w, part in enumerate(parts):
                        # worker 0 also asks for a reflection that no target brings
                        if part or (w == 0 and not missing and r.reflection is None):
                            shares[w].put((r, part, keys))
                            pending += 1
                    if not missing:
                        self._tint_submit(r)
                else:
                    _, r, part, keys, resp = ev
                    pending -= 1
                    if resp is not None:
                        self._accept_translation(r, part, keys, resp)
                        if "wgsl" in part:
                            self._tint_submit(r)
        finally:
            for q in shares.values():
                q.put(done)
            for t in threads:
                t.join()
        if failures:
            if isinstance(failures[0], self._native.NativeError):
                raise CompileError(f"toonflect-native failed: {failures[0]}") from None
            raise failures[0]
        self.translated += n

    def _call(self, worker: int, req: dict) -> dict:
        try:
            return self.pool().call_on(worker, req)
        except self._native.NativeError as e:
            raise CompileError(f"toonflect-native failed: {e}") from None

    # -- GLSL -> SPIR-V -----------------------------------------------------------------------
    def _spirv_key(self, r: StageResult) -> str:
        return key_of({"op": "glsl_to_spirv+validate", "text": r.flat.text, "stage": r.unit.stage,
                       "target_env": "vulkan1.1", "tools": self.key_tools})

    def _spirv_todo(self, results) -> dict:
        """cache key -> the first result that needs it compiled (one compile per distinct text)."""
        todo = {}
        self._fresh: dict[str, dict] = {}
        for r in results:
            if r.errors:
                continue
            k = self._spirv_key(r)
            if k not in todo and self.cache.get(k) is None:
                todo[k] = r
        return todo

    def _spirv_request(self, r: StageResult) -> dict:
        return {"op": "glsl_to_spirv", "source": r.flat.text, "stage": NATIVE_STAGE[r.unit.stage],
                "name": display(r.unit.source), "target_env": "vulkan1.1"}

    def _accept_spirv_batch(self, items, resps, call) -> None:
        """Record compile results; validate the SPIR-V of each success (spirv-val) through
        `call` (one request) or, when None, as one batch over the pool. Successes are cached."""
        self.compiled += len(items)
        val = []
        for (k, r), resp in zip(items, resps):
            if not resp.get("ok"):
                self._fresh[k] = {"ok": False, "log": resp.get("log") or resp.get("error", "")}
            else:
                self._fresh[k] = {"ok": True, "spirv": resp["spirv"], "log": resp.get("log", "")}
                val.append((k, {"op": "spirv_validate", "spirv": resp["spirv"], "target_env": "vulkan1.1"}))
        vresps = [call(req) for _, req in val] if call else self._run([req for _, req in val])
        for (k, _), resp in zip(val, vresps):
            if not resp.get("ok"):
                self._fresh[k] = {"ok": False, "stage": "spirv-val", "log": resp.get("log") or resp.get("error", "")}
            else:
                self.cache.put(k, self._fresh[k])

    def _load_spirv(self, results) -> bool:
        """Fill r.spirv (or r.errors) from this build's compiles or the cache; True when
        every result given now has SPIR-V."""
        ok = True
        for r in results:
            if r.spirv is not None or r.errors:
                ok &= r.spirv is not None
                continue
            k = self._spirv_key(r)
            entry = self._fresh.get(k) or self.cache.get(k)
            if entry is None:
                ok = False
                continue
            name = display(r.unit.source)
            if entry["ok"]:
                r.spirv = base64.b64decode(entry["spirv"])
                continue
            ok = False
            if entry.get("stage") == "spirv-val":
                r.errors.append(Diagnostic(name, None, None,
                                           f"spirv-val rejected the SPIR-V glslang produced: {entry['log'].strip()}"))
            else:
                diags = diagnostics.from_glslang(entry["log"], name)
                r.errors.extend(diags or [Diagnostic(name, None, None, entry["log"].strip() or "glslang failed")])
        return ok

    # -- SPIR-V -> targets --------------------------------------------------------------------
    def _translate_plan(self, r: StageResult, targets: list[str]):
        """(targets still to translate, cache keys); cached outputs and reflection are filled in."""
        sha = hashlib.sha256(r.spirv).hexdigest()
        opts = {} if self.sampler_binding_offset is None else {"sampler_binding_offset": self.sampler_binding_offset}
        keys = {t: key_of({"op": "naga_translate", "spirv": sha, "stage": r.unit.stage, "target": t,
                           "tools": self.key_tools, **opts}) for t in targets}
        keys["reflection"] = key_of({"op": "reflect", "spirv": sha, "stage": r.unit.stage, "tools": self.key_tools, **opts})
        missing = []
        for t, k in keys.items():
            v = self.cache.get(k)
            if v is None:
                if t != "reflection":
                    missing.append(t)
            elif t == "reflection":
                r.reflection = v
            else:
                r.outputs[t] = v
        return missing, keys

    def _translate_request(self, r: StageResult, targets: list[str]) -> dict:
        req = {"op": "naga_translate", "spirv": base64.b64encode(r.spirv).decode(),
               "stage": NATIVE_STAGE[r.unit.stage], "targets": targets}
        if self.sampler_binding_offset is not None:
            req["sampler_binding_offset"] = self.sampler_binding_offset
        return req

    def _accept_translation(self, r: StageResult, part: list[str], keys: dict, resp: dict) -> None:
        """Record one naga_translate answer. naga failing to read the SPIR-V fails every
        translated target of the stage: as "unsupported" when naga 30 cannot express what
        glslang produced (valid SPIR-V), else as that target's error. The reflection of a
        stage naga cannot read is an empty one: the SPIR-V target still ships."""
        if "error" in resp:                          # the request itself was refused
            for t in part:
                r.target_errors[t] = f"toonflect-native refused the request: {resp['error']}"
            return
        if resp.get("reflection") is None and not resp.get("outputs"):
            log = (resp.get("log") or "").strip() or "naga failed without a message"
            if r.reflection is None:
                r.reflection = empty_reflection(r.unit.stage, log)
            for t in part:
                if resp.get("unsupported"):
                    entry = {"ok": False, "unsupported": f"{t}: {log}", "text": "", "log": log,
                             "validated_by": [], "bindings": None, "entry_point": None}
                    r.outputs[t] = entry
                    self.cache.put(keys[t], entry)
                    self.cache.put(keys["reflection"], r.reflection)
                else:
                    r.target_errors[t] = f"naga could not read the SPIR-V glslang produced: {log}"
            return
        if r.reflection is None:
            r.reflection = dict(resp["reflection"], combined_samplers=resp.get("combined_samplers") or [],
                                texture_arrays=resp.get("texture_arrays") or [],
                                spec_constants=resp.get("spec_constants") or [])
            self.cache.put(keys["reflection"], r.reflection)
        for t in part:
            out = resp["outputs"].get(t)
            if out is None:
                r.target_errors[t] = "no output from toonflect-native"
                continue
            entry = {k: out.get(k) for k in ("ok", "unsupported", "text", "log", "validated_by", "bindings",
                                             "entry_point", "writer_gap")}
            r.outputs[t] = entry
            if entry["ok"] or entry.get("unsupported"):
                self.cache.put(keys[t], entry)

    def _finish(self, results: list[StageResult], targets: list[str]) -> None:
        for r in results:
            if r.spirv is None:
                continue
            name = display(r.unit.source)
            for t in targets:
                out = r.outputs.get(t)
                if out is None or out["ok"]:
                    continue
                if out.get("unsupported"):
                    r.warnings.append(f"{name}: warning: {t}: unsupported: {out['unsupported']}")
                else:
                    r.target_errors[t] = target_failure_message(t, out.get("log") or "")

    def _tint_submit(self, r: StageResult) -> None:
        """Start tint (when installed and WGSL is built) on the stage's WGSL now, in the
        background; _tint collects the verdicts."""
        if not self._tint_on or id(r) in self._tint_jobs:
            return
        out = r.outputs.get("wgsl") or {}
        if not out.get("ok"):
            return
        if self._tint_pool is None:
            # one tint at a time while the native workers run: it fills the first worker's idle
            # time instead of taking the second's core (measured: bench/bench_build.py)
            self._tint_pool = ThreadPoolExecutor(max_workers=1)
        self._tint_jobs[id(r)] = self._tint_pool.submit(self._tint_check, out["text"])

    def _tint_check(self, text: str):
        k = key_of({"op": "tint", "wgsl": hashlib.sha256(text.encode()).hexdigest(),
                    "tint": _file_sha(self.tint)})
        if self.cache.get(k) is not None:
            return None
        with tempfile.TemporaryDirectory(prefix="toonflect-tint-") as d:
            src = Path(d) / "stage.wgsl"
            src.write_text(text)
            p = subprocess.run([self.tint, "--format", "wgsl", "-o", "/dev/null", str(src)],
                               capture_output=True)
        if p.returncode == 0:
            self.cache.put(k, {"ok": True})
            return None
        return (p.stderr or p.stdout).decode(errors="replace").strip()

    def _tint(self, results: list[StageResult]) -> None:
        """Optional second WGSL validator (Chrome's tint), when a tint binary is installed:
        the stages whose tint has not started yet (never submitted, or still queued behind
        the one-at-a-time pool) run now on all cores, then every verdict is taken in the
        order of `results`."""
        jobs = [r for r in results if r.outputs.get("wgsl", {}).get("ok")]
        rest = [r for r in jobs if id(r) not in self._tint_jobs or self._tint_jobs[id(r)].cancel()]
        with ThreadPoolExecutor(max_workers=self.jobs or None) as ex:
            for r in rest:
                self._tint_jobs[id(r)] = ex.submit(self._tint_check, r.outputs["wgsl"]["text"])
            for r in jobs:
                err = self._tint_jobs[id(r)].result()
                if err is None:
                    self.tint_validated += 1
                else:
                    r.target_errors["wgsl"] = f"tint rejected naga's WGSL: {err}"
        if self._tint_pool is not None:
            self._tint_pool.shutdown()
            self._tint_pool = None
        self._tint_jobs = {}


_sha_cache: dict[str, str] = {}


def _file_sha(path: str) -> str:
    if path not in _sha_cache:
        _sha_cache[path] = hashlib.sha256(Path(path).read_bytes()).hexdigest()
    return _sha_cache[path]


VALIDATOR = {"wgsl": "naga's WGSL validator", "hlsl": "glslang's HLSL front end",
             "glsl300es": "glslang (GLSL ES 3.00)", "glsl310es": "glslang (GLSL ES 3.10)"}


def target_failure_message(target: str, log: str) -> str:
    """One target's failure, naming the tool: never empty."""
    log = log.strip()
    if not log:
        return f"naga's {target} output failed without a message"
    if log.startswith(("ERROR:", "WARNING:")) or "spirv-val" in log.splitlines()[0]:
        lines = [l for l in log.splitlines() if l.strip() and "compilation errors" not in l]
        return f"{VALIDATOR.get(target, 'the validator')} rejected naga's {target} output: " + " / ".join(lines)
    return log


def empty_reflection(stage: str, why: str) -> dict:
    """The reflection of a stage naga could not read (its SPIR-V still ships)."""
    return {"entry_point": "main", "workgroup_size": None, "inputs": [], "outputs": [], "builtins": {},
            "resources": [], "push_constants": None, "combined_samplers": [], "spec_constants": [],
            "unreadable": why}


def raise_errors(results: list[StageResult]) -> None:
    diags = [d for r in results for d in r.errors]
    diags += [Diagnostic(display(r.unit.source), None, None, f"{t} ({r.unit.stage}): {msg}")
              for r in results for t, msg in r.target_errors.items()]
    if diags:
        # the same error in a shared include shows once per stage that includes it: dedupe
        seen, uniq = set(), []
        for d in diags:
            if str(d) not in seen:
                seen.add(str(d))
                uniq.append(d)
        raise CompileError(diagnostics=uniq)
