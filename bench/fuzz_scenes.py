"""Scene fuzz: generated and mutated scenes through the loader, the planner and emit, with
every outcome counted (issue 10). Not part of CI time; tests/test_bad_input.py runs a small
seeded slice of it in-process and uses its oracle for the property-based tests.

    .venv/bin/python bench/fuzz_scenes.py                 # 10,000 cases, seed 1, 2 workers
    .venv/bin/python bench/fuzz_scenes.py --count 500 --seed 7 --no-figure

Contract
- `case(seed, i)` is case i of a run: a canonical scene (frames cut to at most 3) with 1 to 4
  mutations drawn from `MUTATIONS` by a `random.Random` seeded from (seed, i), as TOML text
  (one case in three has only `m_edge` mutations: numbers at the schema's bounds, which
  should mostly plan, so the planner's arithmetic meets them); one case in ten also has its
  text mutated (a line dropped, duplicated or cut, a character
  replaced). Same seed and index, same text, on every machine.
- `outcome(text, path, manifest)` parses the text as the scene file `path`, plans and emits
  it, and classifies what happened:
  - `ok`: planned and emitted, and the script is finite: every uniform blob read as float32
    (tests/framecheck.py `uniform_floats_finite`), every vertex buffer, and frame.json written
    with `allow_nan=False`;
  - `error`: a SceneError (PlanError included) whose every line names the scene file and then
    a field or a line (`<file>: <field>: <what>` or `<file>:<line>:<col>: ...`);
  - `unlocated`: a SceneError with a line that does not (a located error is the contract);
  - `nonfinite`: emitted, but NaN or Inf reached the script (silent wrong output);
  - `internal`: any other exception.
  The runner adds `hang` (a case over `--timeout` seconds; its worker is killed) and `crash`
  (the worker process died). Goal: 0 unlocated, nonfinite, internal, hang, crash.
- Cases run in `--jobs` worker processes; the parent keeps the counts, the slowest cases and
  the first cases of every bad outcome (seed and index: `case(seed, i)` reproduces one).
- The figure `docs/figures/fuzz-scenes.md` (skipped with --no-figure) records the counts,
  the error kinds, the slowest cases, the machine and the tools.
Frames stay at most 8, after the mutations too (planning is linear in frames, about 10 to 30 ms a frame, so the
schema's 100000 frames would take minutes: a cost, not a hang).
"""
from __future__ import annotations

import argparse
import copy
import json
import math
import multiprocessing as mp
import random
import re
import sys
import tempfile
import time
import tomllib
from collections import Counter
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, figure_header, figure_meta, toml_dumps   # noqa: E402

sys.path.insert(0, str(ROOT / "tests"))
import numpy as np                                                 # noqa: E402
from framecheck import uniform_floats_finite                       # noqa: E402
from toonflect_harness import planner, techniques                  # noqa: E402
from toonflect_harness.scene import SceneError, parse_scene        # noqa: E402
from toonflect_harness.scenes import SCENES_DIR, canonical         # noqa: E402

FIGURE = ROOT / "docs" / "figures" / "fuzz-scenes.md"
BAD = ("unlocated", "nonfinite", "internal", "hang", "crash")
OUTCOMES = ("ok", "error") + BAD

# numbers a scene should survive: non-finite, at and beyond the float32 and float64 edges,
# denormals, signed zero, and the schema's own bounds
EXTREMES = (math.nan, math.inf, -math.inf, 0.0, -0.0, 5e-324, -5e-324, 1e-300, 1e-45, 1e-39, 1e-12, 1e-9,
            1e-7, 1e-6, 0.01, 0.5, 1.0, -1.0, 179.9, 180.0, 1e6, 1000000.5, -1e6, 1e9, 3.4e38, 3.5e38,
            -3.5e38, 1e300, 1.7976931348623157e308, -1.7976931348623157e308)
# valid but extreme: at the schema's bounds and the loader's limits
EDGES = (1e6, -1e6, 999999.5, 1e-6, -1e-6, 1.5e-6, 1e-9, 1.1e-9, 0.01, 179.9, 1e9, 0.0, 1.0, 0.999999, 1e-5, 1000.0)
INTS = (0, -1, 1, 2, 3, 8, 9, 255, 256, 4096, 4097, 16384, 16385, 100000, 2 ** 31, 2 ** 63 - 1, -2 ** 63)
WRONG = ("x", "", True, [], [1, 2], [1.0, 2.0, 3.0, 4.0], {}, {"k": 1}, 0, -1, 2.5, "two_tone")
PATHS = ("../../../../etc/passwd", "/etc/passwd", "nope.glb", "out.gltf", "in.gltf", "loop.gltf", ".", "",
         "a\u0000b", "x" * 300, "data:application/octet-stream;base64,AAAA")


# ------------------------------------------------------------------------------ the oracle


def located(line: str, where: str) -> bool:
    """`<file>: <field>: <what>` or `<file>:<line>:<col>: ...`."""
    return bool(re.match(re.escape(where) + r"(:\d+:\d+: \S|: [^:]+: \S)", line))


def script_finite(em) -> str | None:
    """Why the emitted script is not finite, or None."""
    if not uniform_floats_finite(em):
        return "a uniform blob holds NaN or Inf"
    for name, b in em.script["buffers"].items():
        if b["usage"] == "vertex" and b["data"] and not np.all(np.isfinite(np.frombuffer(em.blobs[b["data"]], "<f4"))):
            return f"vertex buffer {name} holds NaN or Inf"
    try:
        json.dumps(em.script, allow_nan=False)
    except ValueError as e:
        return f"frame.json: {e}"
    return None


def outcome(text: str, path: Path, manifest) -> tuple[str, str]:
    """(outcome, detail) of one scene text (module docstring)."""
    where = str(path)
    try:
        em = planner.emit(planner.decide(parse_scene(text, path)), manifest)
    except SceneError as e:
        lines = str(e).splitlines()
        bad = [ln for ln in lines if not located(ln, where)]
        if not lines or bad:
            return "unlocated", (bad or ["(empty message)"])[0][:300]
        return "error", lines[0][len(where) + 1:][:300]
    except Exception as e:      # noqa: BLE001 - what the fuzz is for
        return "internal", f"{type(e).__name__}: {e}"[:300]
    why = script_finite(em)
    return ("nonfinite", why) if why else ("ok", "")


# ------------------------------------------------------------------------------ generation
def _leaves(v, path=()):
    """(path, value) of every scalar and every list of scalars in nested tables and arrays."""
    if isinstance(v, dict):
        for k, x in v.items():
            yield from _leaves(x, path + (k,))
    elif isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
        for i, x in enumerate(v):
            yield from _leaves(x, path + (i,))
    else:
        yield path, v
        if isinstance(v, list):
            for i, x in enumerate(v):
                yield from _leaves(x, path + (i,))


def numeric_leaves(d: dict) -> list[tuple]:
    """Paths of the numbers (not booleans) in a scene table, params included."""
    return [p for p, v in _leaves(d) if isinstance(v, (int, float)) and not isinstance(v, bool)]


def set_leaf(d: dict, path: tuple, value) -> None:
    for k in path[:-1]:
        d = d[k]
    d[path[-1]] = value


def _tables(v, path=()):
    if isinstance(v, dict):
        yield path, v
        for k, x in v.items():
            yield from _tables(x, path + (k,))
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from _tables(x, path + (i,))


def _number(r: random.Random):
    roll = r.random()
    if roll < 0.5:
        return r.choice(EXTREMES)
    if roll < 0.75:
        return r.choice(INTS)
    return r.choice((-1, 1)) * 10.0 ** r.uniform(-320, 308)


def m_number(d, r):
    leaves = numeric_leaves(d)
    if leaves:
        set_leaf(d, r.choice(leaves), _number(r))


def m_edge(d, r):
    leaves = numeric_leaves(d)
    for _ in range(r.randint(1, 6)):
        set_leaf(d, r.choice(leaves), r.choice(EDGES))


def m_vector(d, r):
    vecs = [p for p, v in _leaves(d) if isinstance(v, list) and len(v) == 3 and all(isinstance(x, (int, float)) for x in v)]
    if vecs:
        x = r.choice(EXTREMES)
        set_leaf(d, r.choice(vecs), r.choice(([x, 0.0, 0.0], [x, x, x], [0.0, 0.0, 0.0], [0.0, x, 0.0])))


def m_type(d, r):
    leaves = [p for p, _ in _leaves(d) if p]
    set_leaf(d, r.choice(leaves), copy.deepcopy(r.choice(WRONG)))


def m_delete(d, r):
    tables = [(p, t) for p, t in _tables(d) if t]
    _, t = r.choice(tables)
    del t[r.choice(list(t))]


def m_unknown_key(d, r):
    _, t = r.choice(list(_tables(d)))
    t[r.choice(("zz", "colour", "frame", "kind", "params"))] = r.choice(WRONG)


def m_camera(d, r):
    keys = d.get("camera", {}).get("keys") or [{}]
    k = r.choice(keys)
    if not isinstance(k, dict):
        return
    p = k.get("position", [0.0, 0.0, 5.0])
    choice = r.randrange(4)
    if choice == 0:
        k["target"] = copy.deepcopy(p)
    elif choice == 1 and isinstance(p, list) and len(p) == 3 and isinstance(k.get("target"), list):
        k["up"] = [float(a) - float(b) for a, b in zip(k["target"], p)
                   if isinstance(a, (int, float)) and isinstance(b, (int, float))]
    elif choice == 2:
        keys.reverse()
    else:
        d.setdefault("camera", {})["fov_y_deg"] = r.choice((0.01, 0.5, 45.0, 179.0, 179.9))


def m_size(d, r):
    d["size"] = list(r.choice(((1, 1), (16384, 1), (1, 16384), (16384, 16384), (0, 5), (16385, 1), (3, 2),
                               (1920, 1080), (3840, 2160), (4096, 1))))


def m_technique(d, r):
    objs = d.get("objects") or []
    if objs and isinstance(objs[0], dict):
        r.choice(objs)["technique"] = r.choice(list(techniques.REGISTRY) + ["nope", ""])


def m_param(d, r):
    objs = [o for o in d.get("objects") or [] if isinstance(o, dict)]
    if not objs:
        return
    o = r.choice(objs)
    t = techniques.REGISTRY.get(o.get("technique"))
    names = [p.name for p in t.params] if t else []
    name = r.choice(names + ["nope"])
    value = r.choice((_number(r), [_number(r), 0.5, 0.5], r.choice(WRONG), r.choice(list(d.get("ramps", {})) or ["x"])))
    if not isinstance(o.get("params"), dict):
        o["params"] = {}
    o["params"][name] = value


def m_file(d, r):
    if r.random() < 0.5 and d.get("objects"):
        o = r.choice(d["objects"])
        if isinstance(o, dict):
            o["mesh"] = {"kind": "gltf", "path": r.choice(PATHS)}
    else:
        d.setdefault("textures", {})["img"] = {"image": r.choice(PATHS)}
        objs = [o for o in d.get("objects") or [] if isinstance(o, dict) and o.get("technique") == "mirror"]
        if objs:
            objs[0].setdefault("params", {})["streaks"] = "img"


def m_keys(d, r):
    objs = [o for o in d.get("objects") or [] if isinstance(o, dict)]
    if objs:
        ch = r.choice(("translate", "rotate_deg", "scale"))
        o = r.choice(objs)
        o.get("transform", {}).pop(ch, None) if isinstance(o.get("transform"), dict) else None
        o["keys"] = [{"frame": f, ch: r.choice((_number(r), [_number(r), 1.0, 1.0], 1.0, -1.0))}
                     for f in sorted(r.sample(range(6), r.randint(1, 3)))]


def m_generator(d, r):
    name = r.choice(list(d.get("textures", {})) or ["g"])
    d.setdefault("textures", {})[name] = {"generate": r.choice(("streaks", "band", "displacement", "nope")),
                                          "params": {r.choice(("size", "count", "seed", "widths", "start", "end",
                                                               "soft", "octaves", "zz")): r.choice(
                                              (_number(r), [], [0], ["a"], "x", [1e300]))}}


def m_frames(d, r):
    d["frames"] = r.randint(1, 8)


MUTATIONS = (m_number, m_number, m_number, m_vector, m_type, m_delete, m_unknown_key, m_camera, m_size,
             m_technique, m_param, m_param, m_file, m_keys, m_generator, m_frames)


def _text_mutation(text: str, r: random.Random) -> str:
    lines = text.splitlines(keepends=True)
    i = r.randrange(len(lines))
    k = r.randrange(4)
    if k == 0:
        del lines[i]
    elif k == 1:
        lines.insert(i, lines[i])
    elif k == 2:
        lines[i] = lines[i][:r.randrange(len(lines[i]) + 1)]
    else:
        s = lines[i]
        j = r.randrange(len(s)) if s else 0
        lines[i] = s[:j] + r.choice('[]{}="#,.\\\x00\xff\ud7ff0x') + s[j + 1:]
    return "".join(lines)


_BASES: dict[str, dict] = {}


def case(seed: int, i: int) -> str:
    """The TOML text of case i of run `seed` (module docstring)."""
    r = random.Random(seed * 1_000_003 + i)
    if not _BASES:
        for s in canonical():
            _BASES[s] = tomllib.loads((SCENES_DIR / f"{s}.toml").read_text())
    d = copy.deepcopy(_BASES[r.choice(sorted(_BASES))])
    d["frames"] = min(d.get("frames", 1), 3)
    edge_only = r.random() < 1 / 3
    for _ in range(r.randint(1, 4)):
        try:
            (m_edge if edge_only else r.choice(MUTATIONS))(d, r)
        except (KeyError, IndexError, TypeError, AttributeError, ValueError):
            pass                   # a mutation that found nothing to change where it looked
    if isinstance(d.get("frames"), int) and not isinstance(d["frames"], bool) and d["frames"] > 8:
        d["frames"] = 8            # module docstring: planning cost is linear in frames
    text = toml_dumps(d)
    return _text_mutation(text, r) if r.random() < 0.1 else text


def folder(d: Path) -> Path:
    """A scene folder with what the file mutations point at: a glTF inside (in.gltf), a symlink
    to one outside it (out.gltf) and a symlink loop (loop.gltf). Returns the scene path."""
    d.mkdir(parents=True, exist_ok=True)
    fixture = ROOT / "tests" / "fixtures" / "gltf" / "tetrahedron.gltf"
    (d / "in.gltf").write_bytes(fixture.read_bytes())
    for name, target in (("out.gltf", fixture), ("loop.gltf", d / "loop.gltf")):
        if not (d / name).is_symlink():
            (d / name).symlink_to(target)
    return d / "fuzz.toml"


# ------------------------------------------------------------------------------ the runner
def _worker(conn, seed: int, scene_dir: str):
    from toonflect.paths import TARGETS
    manifest = planner.Manifest(TARGETS)
    path = folder(Path(scene_dir))
    while True:
        i = conn.recv()
        if i is None:
            return
        t0 = time.perf_counter()
        kind, detail = outcome(case(seed, i), path, manifest)
        conn.send((i, kind, detail, time.perf_counter() - t0))


class _Slot:
    def __init__(self, seed: int, scene_dir: str):
        self.seed, self.scene_dir = seed, scene_dir
        self.conn, child = mp.Pipe()
        self.proc = mp.Process(target=_worker, args=(child, seed, scene_dir), daemon=True)
        self.proc.start()
        self.case, self.since = None, 0.0

    def give(self, i: int):
        self.case, self.since = i, time.perf_counter()
        self.conn.send(i)

    def kill(self):
        self.proc.kill()
        self.proc.join()


def run(count: int, seed: int, jobs: int, timeout: float, log=print) -> dict:
    """Every case through a worker; {"counts", "errors", "bad", "slowest", "seconds"}."""
    counts, errors, bad, times = Counter(), Counter(), {}, []
    todo = list(range(count))[::-1]
    t_start = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix="fuzz-scenes-") as tmp:
        slots = [_Slot(seed, f"{tmp}/w{k}") for k in range(jobs)]
        done = 0

        def record(i, kind, detail, secs):
            nonlocal done
            done += 1
            counts[kind] += 1
            times.append((secs, i))
            if kind == "error":
                errors[re.sub(r"[-+]?\d[\d.e+-]*|'[^']*'|\"[^\"]*\"|\[[^\]]*\]", "#", detail.split(": ", 1)[-1])[:90]] += 1
            elif kind in BAD and len(bad.setdefault(kind, [])) < 20:
                bad[kind].append({"case": i, "detail": detail})
            if done % 1000 == 0:
                log(f"{done}/{count} cases, {dict(counts)}")

        for s in slots:
            if todo:
                s.give(todo.pop())
        while any(s.case is not None for s in slots):
            ready = mp.connection.wait([s.conn for s in slots if s.case is not None], timeout=0.5)
            now = time.perf_counter()
            for k, s in enumerate(slots):
                if s.case is None:
                    continue
                died = not s.proc.is_alive()
                if s.conn in ready:
                    try:
                        i, kind, detail, secs = s.conn.recv()
                    except (EOFError, OSError):
                        died = True
                    else:
                        record(i, kind, detail, secs)
                        s.case = None
                if s.case is not None and (died or now - s.since > timeout):
                    kind = "crash" if died else "hang"
                    record(s.case, kind, f"exit code {s.proc.exitcode}" if died else f"over {timeout:g} s", now - s.since)
                    s.kill()
                    slots[k] = s = _Slot(seed, s.scene_dir)
                if s.case is None and todo:
                    s.give(todo.pop())
        for s in slots:
            s.conn.send(None)
            s.proc.join(timeout=5)
    times.sort(reverse=True)
    return {"count": count, "seed": seed, "counts": {k: counts.get(k, 0) for k in OUTCOMES},
            "errors": errors.most_common(), "bad": bad, "slowest": times[:5],
            "median_ms": 1000 * sorted(t for t, _ in times)[len(times) // 2] if times else 0.0,
            "seconds": time.perf_counter() - t_start}


def figure(res: dict, meta: dict) -> str:
    lines = figure_header("Scene fuzz: loader, planner, emit", "bench/fuzz_scenes.py", meta)
    c = res["counts"]
    lines += [f"{res['count']} cases (seed {res['seed']}) in {res['seconds']:.0f} s, median "
              f"{res['median_ms']:.1f} ms a case. Goal: 0 in every row below `error`.", "",
              "| outcome | cases | meaning |", "| --- | --- | --- |"]
    meaning = {"ok": "planned and emitted, every uniform and vertex value finite, frame.json without NaN",
               "error": "refused with a SceneError or PlanError naming the file and the field (or line)",
               "unlocated": "refused, but a line names no file and field",
               "nonfinite": "emitted with NaN or Inf in the script (silent wrong output)",
               "internal": "another exception (an internal error)",
               "hang": "over the per-case timeout", "crash": "the worker process died"}
    lines += [f"| {k} | {c[k]} | {meaning[k]} |" for k in OUTCOMES]
    for kind in BAD:
        for b in res["bad"].get(kind, []):
            lines.append(f"- {kind}: case {b['case']} (`case({res['seed']}, {b['case']})`): {b['detail']}")
    lines += ["", "Most frequent errors (numbers, names and arrays replaced by #):", "",
              "| cases | message |", "| --- | --- |"]
    lines += [f"| {n} | `{m.replace('|', '/').replace('`', '')}` |" for m, n in res["errors"][:25]]
    lines += ["", "Slowest cases: " + ", ".join(f"{i} ({1000 * t:.0f} ms)" for t, i in res["slowest"]) + "."]
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=10000)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--timeout", type=float, default=30.0, help="seconds a case may take before it is a hang")
    ap.add_argument("--no-figure", action="store_true", help=f"print only; do not write {FIGURE.relative_to(ROOT)}")
    a = ap.parse_args(argv)
    res = run(a.count, a.seed, a.jobs, a.timeout, log=lambda m: print(m, file=sys.stderr))
    text = figure(res, figure_meta())
    print(text)
    if not a.no_figure:
        FIGURE.write_text(text)
    return 1 if any(res["counts"][k] for k in BAD) else 0


if __name__ == "__main__":
    sys.exit(main())
