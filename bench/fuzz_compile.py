"""Compile fuzz: mutated stage sources through `toonflect compile`, every outcome counted
(issue 10). Not part of CI time; tests/test_toolchain_faults.py runs a small seeded slice.

    .venv/bin/python bench/fuzz_compile.py                   # 10,000 mutants, seed 1, 2 workers
    .venv/bin/python bench/fuzz_compile.py --count 300 --seed 7 --no-figure

Contract
- `mutant(seed, i)` is mutant i of a run: one of the stage files of shaders/ and tests/corpus/
  with 1 to 3 mutations (3 mutants in 5 have one) from `MUTATIONS` (byte flips, truncations, inserted tokens, bad
  #include lines, bad #version lines, huge numbers) drawn by a `random.Random` seeded from
  (seed, i). Same seed and index, same bytes, on every machine.
- Each worker process copies shaders/, include/ and tests/corpus/ into its own temporary
  folder (with its own cache), writes a batch of mutants beside the files they came from
  (so their includes resolve as the originals' do) and runs the real command line in process:
  `toonflect compile M... --out OUT -I include -I corpus --json -j 1` (`toonflect.cli.main`).
  Outcomes, per mutant:
  - `ok`: every target ok or unsupported (with its reason);
  - `error1`: exit 1, and every error names a file on its first line (`path:line[:col]: ...`
    or `path: target: tool ...`; a validator's quoted report may follow);
  - `error2`: exit 2 (a usage or environment error) with one located line;
  - `unlocated`: an error line that names no file;
  - `internal`: `toonflect: internal error`, or any exception out of the command;
  - `hang`: over `--timeout` seconds (the worker is killed and replaced);
  - `crash`: the worker process died, or toonflect-native failed.
  A batch that ends in exit 2, an internal error, a hang or a crash is rerun in halves down
  to single mutants, so every outcome belongs to one mutant. Goal: 0 unlocated, internal, hang, crash.
- `docs/figures/fuzz-compile.md` (skipped with --no-figure) records the counts per outcome
  and per mutation kind, the first bad mutants (seed and index reproduce one), the time, the
  machine and the tools.
"""
from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import random
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, figure_header, figure_meta   # noqa: E402

FIGURE = ROOT / "docs" / "figures" / "fuzz-compile.md"
OUTCOMES = ("ok", "error1", "error2", "unlocated", "internal", "hang", "crash")
BAD = ("unlocated", "internal", "hang", "crash")
SUFFIXES = (".vert", ".frag", ".comp")


def sources() -> list[str]:
    """Every stage file the mutants start from, as repository-relative paths (sorted)."""
    out = []
    for base in ("shaders", "tests/corpus"):
        out += sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / base).rglob("*") if p.suffix in SUFFIXES)
    return out


# ----------------------------------------------------------------------------- mutations
TOKENS = ["{", "}", "(", ")", ";", "[", "]", ",", "=", "#if 1", "#endif", "#else", "#define X(a) a",
          "#undef main", "#define main junk", "#pragma once", "#extension GL_FOO : require", "#error boom",
          "#line 99999999", "#line 0 \"x\"", "uniform", "layout(binding = 99)", "layout(location = 31)",
          "float", "vec4 v", "struct S {", "return", "discard;", "#", "\\", "/*", "*/", "//", "\"", "'",
          "\u00e9", "\t", "\0", "\r", "main", "void main() {}", "texture(", "gl_FragCoord", "buffer B { float x[]; };"]
INCLUDES = ['#include "nonexistent.glsl"', '#include "../../../../../../etc/passwd"', "#include <frame_pars.glsl>",
            "#include", '#include "', '#include ""', '#include "."', '#include "common"', '#include "/etc/hostname"',
            '#include "frame_pars.glsl" junk', '#include "' + "a" * 300 + '.glsl"', "#include __FILE__",
            '#extension GL_GOOGLE_include_directive : require\n#include "toon_ramp.glsl"']
VERSIONS = ["#version 999", "#version 450 es", "#version 300 es", "#version 100", "#version", "#version 450 core junk",
            "#version 4294967296", "#version -1", "#version 460", "#version 330"]
HUGE = ["1e999", "99999999999999999999", "0xFFFFFFFFFFFF", "4294967296", "2147483648", "-2147483649", "1e-999",
        "340282366920938463463374607431768211456", "0.0000000000000000000000000000000000000000001",
        "9" * 400]
HUGE_LINES = ["#if 1 << 99999999999", "#if 9999999999999999999999 * 99999999999999999999999", "#if (1 << 63) / -1",
              "#if 0x7FFFFFFFFFFFFFFF + 1", "float big[2147483647];", "layout(local_size_x = 100000) in;",
              "layout(location = 2147483647) out vec4 junk;", "layout(set = 99999, binding = 99999) uniform U { float u; };",
              "#endif\n#endif", "#if " + "(" * 2000 + "1" + ")" * 2000, "#if " + " + ".join(["1"] * 5000)]


def m_flip(b: bytes, r: random.Random) -> bytes:
    b = bytearray(b)
    for _ in range(r.randint(1, 8)):
        if b:
            b[r.randrange(len(b))] = r.randrange(256)
    return bytes(b)


def m_truncate(b: bytes, r: random.Random) -> bytes:
    return b[:r.randrange(len(b) + 1)]


def _lines(b: bytes) -> list[bytes]:
    return b.split(b"\n")


def _insert_line(b: bytes, line: str, r: random.Random, after_version=False) -> bytes:
    ls = _lines(b)
    lo = 1 if after_version and len(ls) > 1 else 0
    ls.insert(r.randint(lo, len(ls)), line.encode("utf-8"))
    return b"\n".join(ls)


def m_token(b: bytes, r: random.Random) -> bytes:
    for _ in range(r.randint(1, 4)):
        k = r.randrange(len(b) + 1)
        b = b[:k] + (" " + r.choice(TOKENS) + " ").encode("utf-8") + b[k:]
    return b


def m_include(b: bytes, r: random.Random) -> bytes:
    ls = _lines(b)
    inc = [k for k, l in enumerate(ls) if l.lstrip().startswith(b"#include")]
    if inc and r.random() < 0.5:
        ls[r.choice(inc)] = r.choice(INCLUDES).encode("utf-8")
        return b"\n".join(ls)
    return _insert_line(b, r.choice(INCLUDES), r, after_version=True)


def m_version(b: bytes, r: random.Random) -> bytes:
    ls = _lines(b)
    v = [k for k, l in enumerate(ls) if l.lstrip().startswith(b"#version")]
    choice = r.random()
    if v and choice < 0.4:
        ls[v[0]] = r.choice(VERSIONS).encode()
    elif v and choice < 0.6:
        del ls[v[0]]
    else:
        ls.insert(r.randint(0, len(ls)), r.choice(VERSIONS + ["#version 450"]).encode())
    return b"\n".join(ls)


def m_huge(b: bytes, r: random.Random) -> bytes:
    if r.random() < 0.5:
        nums = list(re.finditer(rb"(?<![\w.])\d+(\.\d+)?", b))
        if nums:
            m = r.choice(nums)
            return b[:m.start()] + r.choice(HUGE).encode() + b[m.end():]
    return _insert_line(b, r.choice(HUGE_LINES), r, after_version=True)


MUTATIONS = {"flip": m_flip, "truncate": m_truncate, "token": m_token, "include": m_include,
             "version": m_version, "huge": m_huge}


def mutant(seed: int, i: int, srcs: list[str] | None = None) -> tuple[str, list[str], bytes]:
    """(source path, mutation kinds, bytes) of mutant i of the run with `seed`."""
    srcs = srcs or sources()
    r = random.Random(f"toonflect-fuzz-compile:{seed}:{i}")
    src = r.choice(srcs)
    b = (ROOT / src).read_bytes()
    kinds = [r.choice(sorted(MUTATIONS)) for _ in range(r.choice((1, 1, 1, 2, 3)))]
    for k in kinds:
        b = MUTATIONS[k](b, r)
    return src, kinds, b


# ----------------------------------------------------------------------------- one worker
_LOCATED = re.compile(r"^(?P<path>[^:\s][^:]*):(\d+:(\d+:)?)? ")


def located(line: str, known) -> bool:
    """The line names a file: `path:line[:col]: ...` or `path: ...` with a path that exists
    or is one of `known` (the mutants' display names)."""
    m = _LOCATED.match(line)
    if not m:
        return False
    p = m.group("path")
    return p in known or Path(p).exists() or (ROOT / p).exists()


def classify(rc: int, out: str, err: str, names: dict[str, str]) -> dict[str, tuple[str, str]]:
    """Outcome per mutant of one `compile --json` run over the mutants `names`
    (rel name -> display path). A whole-run outcome (exit 2, internal) is given to every one."""
    known = set(names.values())
    lines = [l for l in err.splitlines() if l.strip()]
    if "toonflect: internal error" in err:
        return {n: ("internal", err.strip()[-300:]) for n in names}
    if "toonflect-native failed" in err:
        return {n: ("crash", err.strip()[-300:]) for n in names}
    if rc == 2:
        bad = [l for l in lines if not l.startswith("toonflect: warning:")]
        kind = "error2" if len(bad) == 1 and (located(bad[0], known) or bad[0].startswith(tuple(known))) else "unlocated"
        return {n: (kind, " / ".join(bad)[:300]) for n in names}
    try:
        doc = json.loads(out[out.index("{"):])
    except ValueError:
        return {n: ("internal", f"exit {rc}, no JSON report: {err.strip()[-200:]}") for n in names}
    res = {}
    for n in names:
        st = doc["stages"].get(n)
        if st is None:
            res[n] = ("internal", "no stage entry in the report")
            continue
        msgs = [v["message"] for v in st["targets"].values() if v["status"] == "error"]
        if not msgs:
            res[n] = ("ok", "")
            continue
        # each error's first line names the file; a validator's report may follow it (naga
        # quotes the WGSL it rejected)
        bad = [m.splitlines()[0] for m in msgs if not m.strip() or not located(m.splitlines()[0], known)]
        res[n] = ("unlocated", bad[0][:300]) if bad else ("error1", msgs[0].splitlines()[0][:300])
    return res


def _worker() -> None:
    """Reads batches as JSON lines on stdin ({"mutants": [[i, src, base64 bytes], ...]}),
    answers {"i": [kind, detail], ...} per batch on stdout."""
    import base64
    root = Path(tempfile.mkdtemp(prefix="toonflect-fuzz-"))
    for d in ("shaders", "include"):
        shutil.copytree(ROOT / d, root / d)
    shutil.copytree(ROOT / "tests" / "corpus", root / "tests" / "corpus")
    os.environ["TOONFLECT_CACHE_DIR"] = str(root / "cache")
    os.chdir(root)
    from toonflect import cli
    from toonflect.paths import display
    real_out = sys.stdout
    for line in sys.stdin:
        job = json.loads(line)
        paths, names, owner = [], {}, {}
        for i, src, data in job["mutants"]:
            p = root / Path(src).parent / f"m{i}_{Path(src).name}"
            p.write_bytes(base64.b64decode(data))
            paths.append(p)
            names[p.name] = display(p)
            owner[p.name] = i
        out, err = io.StringIO(), io.StringIO()
        rc = 0
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                cli.main(["compile", *map(str, paths), "--out", str(root / "out"), "-I", str(root / "include"),
                          "-I", str(root / "tests" / "corpus"), "--json", "-j", "1"])
            except SystemExit as e:
                rc = e.code if isinstance(e.code, int) else 1
            except BaseException as e:      # noqa: BLE001 - counted, never raised
                rc = -1
                print(f"toonflect: internal error: {type(e).__name__}: {e}", file=err)
        got = classify(rc, out.getvalue(), err.getvalue(), names)
        for p in paths:
            p.unlink()
        real_out.write(json.dumps({str(owner[n]): v for n, v in got.items()}) + "\n")
        real_out.flush()


class Worker:
    def __init__(self):
        self.p = subprocess.Popen([sys.executable, __file__, "--worker"], stdin=subprocess.PIPE,
                                  stdout=subprocess.PIPE, text=True, cwd=ROOT)
        self.job = None
        self.since = 0.0

    def give(self, job: list, srcs, seed):
        import base64
        muts = []
        for i in job:
            src, _, data = mutant(seed, i, srcs)
            muts.append([i, src, base64.b64encode(data).decode()])
        self.p.stdin.write(json.dumps({"mutants": muts}) + "\n")
        self.p.stdin.flush()
        self.job, self.since = job, time.time()

    def kill(self):
        self.p.kill()
        self.p.wait()


def _halves(job: list[int]) -> list[list[int]]:
    return [job[:len(job) // 2], job[len(job) // 2:]]


def run(count: int, seed: int, jobs: int = 2, timeout: float = 30.0, batch: int = 40, log=print) -> dict:
    """Mutants 0..count-1 of `seed`: counts per outcome and per mutation kind, first bad ones."""
    srcs = sources()
    kinds_of = {i: mutant(seed, i, srcs)[1] for i in range(count)}
    queue = [list(range(k, min(k + batch, count))) for k in range(0, count, batch)]
    singles: list[list[int]] = []
    results: dict[int, tuple[str, str]] = {}
    workers = [Worker() for _ in range(max(1, jobs))]
    t0 = time.time()
    try:
        while queue or singles or any(w.job for w in workers):
            for k, w in enumerate(workers):
                if w.job is None and (singles or queue):
                    w.give(singles.pop(0) if singles else queue.pop(0), srcs, seed)
            busy = [w for w in workers if w.job]
            ready, _, _ = select.select([w.p.stdout for w in busy], [], [], 0.5)
            now = time.time()
            for k, w in enumerate(workers):
                if not w.job:
                    continue
                limit = timeout * (1 if len(w.job) == 1 else 1 + len(w.job) / 4)
                line = w.p.stdout.readline() if w.p.stdout in ready else None
                if line:
                    got = {int(i): tuple(v) for i, v in json.loads(line).items()}
                    whole = len(w.job) > 1 and any(v[0] not in ("ok", "error1", "unlocated") for v in got.values())
                    if whole:                       # a run-level outcome: find whose, by halves
                        singles[:0] = _halves(w.job)
                    else:
                        results.update(got)
                    w.job = None
                elif line == "" or now - w.since > limit:      # died, or over its time
                    kind = "crash" if line == "" else "hang"
                    if len(w.job) == 1:
                        results[w.job[0]] = (kind, f"{now - w.since:.1f} s")
                    else:
                        singles[:0] = _halves(w.job)
                    w.kill()
                    workers[k] = Worker()
    finally:
        for w in workers:
            w.kill()
    secs = time.time() - t0
    counts = Counter(v[0] for v in results.values())
    by_kind: dict[str, Counter] = {}
    for i, (o, _) in results.items():
        for k in set(kinds_of[i]):
            by_kind.setdefault(k, Counter())[o] += 1
    bad = [(i, results[i]) for i in sorted(results) if results[i][0] in BAD]
    return {"count": count, "seed": seed, "seconds": secs, "counts": {o: counts.get(o, 0) for o in OUTCOMES},
            "by_kind": {k: dict(v) for k, v in sorted(by_kind.items())},
            "bad": [{"i": i, "source": mutant(seed, i, srcs)[0], "kinds": kinds_of[i], "outcome": o, "detail": d}
                    for i, (o, d) in bad[:20]],
            "examples": {o: next(((i, d) for i, (oo, d) in sorted(results.items()) if oo == o), None)
                         for o in ("error1", "error2")}}


def figure(res: dict, jobs: int) -> str:
    meta = figure_meta()
    c = res["counts"]
    lines = figure_header("Compile fuzz: mutated stage sources through `toonflect compile`",
                          "bench/fuzz_compile.py", meta)
    lines += [f"{res['count']:,} mutants of the {len(sources())} stage files of `shaders/` and `tests/corpus/` "
              f"(seed {res['seed']}; 1 to 3, mostly 1, of: byte flips, truncations, inserted tokens, bad `#include`, "
              f"bad `#version`, huge numbers), through `toonflect compile --json` in {jobs} worker processes, "
              f"in {res['seconds']:.0f} s.", "",
              "| outcome | mutants | what it is |", "| --- | ---: | --- |"]
    what = {"ok": "every target ok or unsupported with its reason",
            "error1": "exit 1, every error names the file (and the line where glslang gives one) on its first line",
            "error2": "exit 2: one located line (a file-system error at an `#include` line, such as a name too long)",
            "unlocated": "an error line naming no file", "internal": "`toonflect: internal error` or an exception",
            "hang": "over the time limit", "crash": "the worker or toonflect-native died"}
    lines += [f"| {o} | {c[o]:,} | {what[o]} |" for o in OUTCOMES]
    lines += ["", "Goal: 0 unlocated, internal, hang and crash: "
              + ("**reached**." if not any(c[o] for o in BAD) else "**not reached**."), "",
              "| mutation | " + " | ".join(OUTCOMES) + " |", "| --- |" + " ---: |" * len(OUTCOMES)]
    for k, v in res["by_kind"].items():
        lines.append(f"| {k} | " + " | ".join(f"{v.get(o, 0):,}" for o in OUTCOMES) + " |")
    lines += ["", "A mutant counts under every mutation kind it had."]
    for o, ex in res["examples"].items():
        if ex:
            lines.append(f"Example {o} (mutant {ex[0]}): `{ex[1]}`")
    if res["bad"]:
        lines += ["", "First bad mutants (`mutant(seed, i)` reproduces one):", ""]
        lines += [f"- {b['i']} ({b['source']}, {', '.join(b['kinds'])}): {b['outcome']}: `{b['detail'][:200]}`"
                  for b in res["bad"]]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--count", type=int, default=10_000, help="mutants (default 10000)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2, help="worker processes")
    ap.add_argument("--batch", type=int, default=40, help="mutants per compile run")
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds for one mutant (a batch gets more)")
    ap.add_argument("--no-figure", action="store_true")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args(argv)
    if a.worker:
        _worker()
        return 0
    res = run(a.count, a.seed, a.jobs, a.timeout, a.batch)
    print(json.dumps({k: res[k] for k in ("count", "seed", "seconds", "counts")}))
    for b in res["bad"]:
        print(f"bad: {b}")
    if not a.no_figure:
        FIGURE.write_text(figure(res, a.jobs))
        print(f"wrote {FIGURE.relative_to(ROOT)}")
    return 1 if any(res["counts"][o] for o in BAD) else 0


if __name__ == "__main__":
    sys.exit(main())
