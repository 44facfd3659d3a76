#!/usr/bin/env python3
"""Build benchmark: toonflect's in-process, cached, parallel build against the naive script.

Reports min / median / max of N runs (default 5), every case side by side in each run:
  cold        `toonflect build` with an empty cache (every stage compiled and validated);
              its native workers start at the entry point, before the toolchain's imports
  cold-lazy   the same with TOONFLECT_PRESTART=0: workers started at the first cache miss
  cold-notint the cold build without tint on PATH, as scripts/setup.sh installs it (only
              when a tint is installed)
  noop        the same build again (nothing to compile)
  edit        after editing one include file (include/toon_ramp.glsl: only its users recompile)
  touch       after touching that file without changing it (content-addressed: a no-op)
  naive       one glslangValidator and one naga CLI process per variant, stage and target,
              run one after another, with the same validation: spirv-val; naga (WGSL parse and
              validate); glslangValidator's HLSL front end on the rewritten copy; glslangValidator
              in the ES profile; tint on the WGSL when installed. naive-notint: the same runs
              less the time of their tint processes (each timed)
Goals: cold >= 20x faster than naive; noop < 0.25 s and < 5% of cold.

Where a cold build's time goes: one more cold build per run with TOONFLECT_TIMINGS (every
native request timed by the server, marks in the Python process, on the clock this process
shares): the serial Python phases, each native worker's busy time by phase (glslang's table
set-up per language, compile, spirv-val, naga, each target's writer and validator) and its
idle time. And the CPU time of every cold build (all its processes: getrusage of the
children) over the cores: the floor for that work on this machine.

Writes docs/figures/build.md (date, machine, tools, command; says whether tint validated the WGSL).

    .venv/bin/python bench/bench_build.py [--runs 5] [--json out.json] [--no-write]
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, figure_header, figure_meta, spread, timed_run, timed_run_cpu   # noqa: E402  (sets sys.path)
from toonflect import recipe  # noqa: E402

TOONFLECT = [sys.executable, "-m", "toonflect"]


def naga_cli() -> str:
    exe = shutil.which("naga") or str(ROOT / "build" / "tools" / "bin" / "naga")
    if not Path(exe).exists():
        print("installing naga-cli 30.0.1 for the naive baseline (cargo install, about a minute)", file=sys.stderr)
        subprocess.run(["cargo", "install", "naga-cli", "--version", "30.0.1", "--locked", "--root",
                        str(ROOT / "build" / "tools")], check=True)
    out = subprocess.run([exe, "--version"], capture_output=True, text=True).stdout.strip()
    if "30.0.1" not in out:
        raise SystemExit(f"{exe}: need naga-cli 30.0.1, found {out!r}")
    return exe


def build_cmd(tree: Path, out: Path) -> list:
    return TOONFLECT + ["build", "--shaders", tree / "shaders", "--include", tree / "include", "--out", out]


def toonflect_build(tree: Path, out: Path, cache: Path, **env) -> float:
    return timed_run(build_cmd(tree, out), dict(os.environ, TOONFLECT_CACHE_DIR=str(cache), **env))


def cold_build(tree: Path, out: Path, cache: Path, **env) -> tuple[float, float]:
    """(wall, CPU seconds of all its processes) of a build into an empty cache."""
    return timed_run_cpu(build_cmd(tree, out), dict(os.environ, TOONFLECT_CACHE_DIR=str(cache), **env))


def path_without_tint() -> str | None:
    """PATH without the folder of the installed tint (None when there is no tint, or when
    that folder holds the system's tools too)."""
    tint = shutil.which("tint")
    if not tint:
        return None
    d = os.path.dirname(tint)
    if d in ("/usr/bin", "/bin"):
        return None
    path = os.pathsep.join(p for p in os.environ.get("PATH", "").split(os.pathsep) if p and os.path.abspath(p) != d)
    return path if shutil.which("tint", path=path) is None else None


def timed_cold(tree: Path, out: Path, cache: Path, tmp: Path) -> dict:
    """A cold build with TOONFLECT_TIMINGS: {"wall", "marks" (name -> s since the start),
    "records" (the native requests, times in s since the start)}."""
    f = tmp / f"timings-{out.name}.json"
    env = dict(os.environ, TOONFLECT_CACHE_DIR=str(cache), TOONFLECT_TIMINGS=str(f))
    t0 = time.perf_counter()
    timed_run(build_cmd(tree, out), env)
    wall = time.perf_counter() - t0
    d = json.loads(f.read_text())
    for r in d["records"]:
        for k in ("sent", "received", "started"):
            if r.get(k) is not None:
                r[k] -= t0
    return {"wall": wall, "marks": {n: t - t0 for n, t in d["marks"]}, "records": d["records"]}


def naive_jobs(tree: Path):
    """(stage file, kind, defines, variant) for every variant and stage: what a team's script loops over."""
    for tech in recipe.load_all(tree / "shaders").values():
        variants, _ = tech.variants()
        for v in variants:
            for st in tech.stages:
                yield tech.folder / st, tech.stage_kind(st), v.defines_for(tech, st), f"{tech.name}/{v.name}"


def naive(tree: Path, work: Path, naga: str, hlsl_fixed: dict) -> tuple[float, float]:
    """The naive script, timed as a whole; (seconds, of which its tint processes)."""
    tint = shutil.which("tint")
    tint_s = 0.0
    t0 = time.perf_counter()
    for i, (src, kind, defines, _) in enumerate(naive_jobs(tree)):
        st = {"vertex": "vert", "fragment": "frag", "compute": "comp"}[kind]
        d = work / str(i)
        d.mkdir(parents=True, exist_ok=True)
        spv = d / "s.spv"
        subprocess.run(["glslangValidator", "-V", "--target-env", "vulkan1.1", "-S", st, "-I" + str(tree / "include"),
                        *[f"-D{k}={v}" for k, v in defines.items()], str(src), "-o", str(spv)],
                       check=True, capture_output=True)
        subprocess.run(["spirv-val", "--target-env", "vulkan1.1", str(spv)], check=True, capture_output=True)
        subprocess.run([naga, str(spv), str(d / "s.wgsl")], check=True, capture_output=True)
        subprocess.run([naga, str(d / "s.wgsl")], check=True, capture_output=True)          # parse + validate
        if tint:
            t1 = time.perf_counter()
            subprocess.run([tint, "--format", "wgsl", "-o", "/dev/null", str(d / "s.wgsl")], check=True, capture_output=True)
            tint_s += time.perf_counter() - t1
        subprocess.run([naga, str(spv), str(d / "s.hlsl")], check=True, capture_output=True)
        fixed = d / "s.fixed.hlsl"
        fixed.write_text(hlsl_fixed[(str(src), json.dumps(defines, sort_keys=True))])
        subprocess.run(["glslangValidator", "-D", "-V", "--nsf", "-e", "main", "-S", st, str(fixed), "-o", str(d / "h.spv")],
                       check=True, capture_output=True)
        for prof in ("es300", "es310"):
            if prof == "es300" and kind == "compute":
                continue
            g = d / f"s.{prof}.{st}"
            subprocess.run([naga, str(spv), str(g), "--profile", prof], check=True, capture_output=True)
            subprocess.run(["glslangValidator", str(g)], check=True, capture_output=True)
    return time.perf_counter() - t0, tint_s


def rewritten_hlsl(tree: Path) -> dict:
    """The HLSL copies the naive script validates: naga's HLSL with the glslang-12
    workarounds applied (not timed; the naive script would need the same edits)."""
    from toonflect.compiler import Compiler, Unit
    from toonflect.cache import Cache
    out = {}
    with tempfile.TemporaryDirectory() as c:
        comp = Compiler(Cache(Path(c)))
        try:
            units = [Unit(src, kind, d, [tree / "include"]) for src, kind, d, _ in naive_jobs(tree)]
            res = comp.compile(units, ["hlsl"])
            reqs = [{"op": "hlsl_to_spirv", "source": r.outputs["hlsl"]["text"], "invert_y": True, "return_rewritten": True,
                     "stage": {"vertex": "vert", "fragment": "frag", "compute": "comp"}[r.unit.stage],
                     "entry": r.outputs["hlsl"].get("entry_point") or "main"} for r in res]
            for u, resp in zip(units, comp.pool().run(reqs)):
                if not resp.get("ok"):
                    raise SystemExit(f"hlsl_to_spirv failed: {resp}")
                out[(str(u.source), json.dumps(u.defines, sort_keys=True))] = resp["rewritten_source"]
        finally:
            comp.close()
    return out


LANG = {("glsl_to_spirv", "450"): "GLSL 4.50 (Vulkan)", ("glsl_es_check", "300"): "GLSL ES 3.00",
        ("glsl_es_check", "310"): "GLSL ES 3.10", ("hlsl_to_spirv", None): "HLSL"}
VALIDATOR = {"wgsl": "naga re-parse + validate", "hlsl": "glslang HLSL + legalization + spirv-val",
             "glsl300es": "glslang ES", "glsl310es": "glslang ES"}
TARGET_ORDER = ("wgsl", "hlsl", "glsl300es", "glsl310es")


def _lang(q: dict) -> str:
    src = q.get("source") or ""
    ver = src.split()[1] if src.startswith("#version") and len(src.split()) > 1 else None
    return LANG.get((q["op"], ver), f"{q['op']} {ver or ''}".strip())


def phases_of(t: dict, tint: bool) -> dict[str, float]:
    """Seconds per phase of one timed cold build (see the module docstring); keys are labels."""
    m, out = t["marks"], {}
    out["Python: start-up, imports, target definitions (schemas checked: jsonschema)"] = m["build started"]
    out["Python: recipes, variants, include flattening, cache look-ups"] = m["sources flattened"] - m["build started"]
    out["native phase: first request to last answer (both workers" + (", tint alongside)" if tint else ")")] = \
        m["compiled and translated"] - m["sources flattened"]
    after = m["compiled and translated"]
    if tint and "tint verdicts" in m:
        out["tint verdicts still awaited after it"] = m["tint verdicts"] - after
        after = m["tint verdicts"]
    out["Python: manifest"] = m["manifest made"] - after
    out["Python: writing the pack (atomic, one syncfs)"] = m["pack written"] - m["manifest made"]
    out["Python: summary, up-to-date stamp, exit"] = t["wall"] - m["pack written"]
    out["whole cold build (this timed run)"] = t["wall"]
    for w in sorted({r["worker"] for r in t["records"]}):
        rs = [r for r in t["records"] if r["worker"] == w]
        p = f"worker {w}: "
        busy = sum(r["time_ms"] or 0 for r in rs) / 1e3
        out[p + "process started (s after the build's start)"] = min(r["started"] for r in rs if r.get("started") is not None)
        out[p + "busy (server time of all its requests)"] = busy
        out[p + "idle between its first request and its last answer"] = \
            max(r["received"] for r in rs) - min(r["sent"] for r in rs) - busy
        acc: dict[str, float] = {}

        def add(label, ms):
            acc[p + label] = acc.get(p + label, 0.0) + (ms or 0) / 1e3
        n = {}
        for r in rs:
            if r["op"] == "batch":
                for q in r.get("inner", []):
                    add(f"glslang table set-up, {_lang(q)} (warm-up: two one-line shaders)", q["time_ms"])
                continue
            n[r["op"]] = n.get(r["op"], 0) + 1
            if r["op"] == "glsl_to_spirv":
                add("GLSL to SPIR-V (glslang)", r["time_ms"])
            elif r["op"] == "spirv_validate":
                add("spirv-val of the SPIR-V", r["time_ms"])
            elif r["op"] == "naga_translate":
                tm = r.get("timings_ms") or {}
                add("naga: SPIR-V parse, validate, reflect", tm.get("parse_validate_reflect"))
                for tg in TARGET_ORDER:
                    if tg in tm:
                        add(f"{tg}: naga writer", tm[tg] - tm.get(f"{tg}_validate", 0))
                        add(f"{tg}: validation ({VALIDATOR[tg]})", tm.get(f"{tg}_validate"))
        out.update(acc)
    return out


def write_md(res: dict, cpu: dict, phases: list[dict], n_jobs: int, runs: int, meta: dict, notint: bool) -> str:
    m = {k: spread(v) for k, v in res.items() if v}
    tint = shutil.which("tint")
    cores = meta["machine"]["cores"]
    lines = figure_header("Build time: toonflect build against the naive script", "bench/bench_build.py", meta, meta.get("load", ""))
    lines += [f"The pack's {n_jobs} variant-stages, {runs} runs, every case side by side in each run; seconds, "
              f"min / median / max. WGSL validated by naga{' and tint (' + tint + ')' if tint else ' only (tint is not installed: scripts/setup.sh does not install it)'}"
              + ("; the -notint cases are what a user of scripts/setup.sh runs, without tint." if notint else "."),
              "", "| case | min | median | max | what it is |", "| --- | ---: | ---: | ---: | --- |"]
    what = {"cold": "empty cache: every stage compiled, translated and validated; native workers started at the entry point",
            "cold-lazy": "the same, TOONFLECT_PRESTART=0: workers started at the first cache miss, after the imports",
            "cold-notint": "the cold build with no tint on PATH (WGSL validated by naga only)",
            "noop": "nothing changed: the up-to-date stamp answers",
            "touch": "that include touched, not changed: inputs re-read and hashed, nothing compiled",
            "edit": "one include edited (include/toon_ramp.glsl): its users recompiled",
            "naive": "one glslangValidator / naga / spirv-val (/ tint) process per variant, stage and target, same validation",
            "naive-notint": "the same naive runs less their tint processes (each timed)"}
    for k in ("cold", "cold-lazy", "cold-notint", "noop", "touch", "edit", "naive", "naive-notint"):
        if k in m:
            lines.append(f"| {k} | {m[k]['min']:.3f} | {m[k]['median']:.3f} | {m[k]['max']:.3f} | {what[k]} |")
    lines += ["", f"CPU seconds of each cold build, all its processes (Python, native workers, tint; getrusage of "
              f"the children), and that over the {cores} cores: the floor for this work on this machine.", "",
              "| cold build | min | median | max |", "| --- | ---: | ---: | ---: |"]
    for k in ("cold", "cold-notint"):
        if cpu.get(k):
            c = spread(cpu[k])
            lines.append(f"| {k}: CPU s | {c['min']:.3f} | {c['median']:.3f} | {c['max']:.3f} |")
            lines.append(f"| {k}: CPU s / {cores} cores (floor) | {c['min'] / cores:.3f} | {c['median'] / cores:.3f} | {c['max'] / cores:.3f} |")
    ratio = m["naive"]["median"] / m["cold"]["median"]
    noop = m["noop"]["median"]
    lines += ["", "| goal | measured (medians) | reached |", "| --- | --- | --- |",
              f"| naive / cold >= 20x | {ratio:.1f}x | {'yes' if ratio >= 20 else 'no'} |"]
    if "cold-notint" in m:
        r2 = m["naive-notint"]["median"] / m["cold-notint"]["median"]
        lines.append(f"| naive-notint / cold-notint >= 20x (no tint) | {r2:.1f}x | {'yes' if r2 >= 20 else 'no'} |")
    floor = spread(cpu["cold"])["median"] / cores
    lines += [f"| naive / floor (cold CPU s / {cores} cores): the most this work allows | {m['naive']['median'] / floor:.1f}x | "
              f"{'20x reachable' if m['naive']['median'] / floor >= 20 else '20x needs less work'} |",
              f"| no-op < 0.25 s | {noop:.3f} s | {'yes' if noop < 0.25 else 'no'} |",
              f"| no-op / cold < 5% | {100 * noop / m['cold']['median']:.1f}% | {'yes' if noop / m['cold']['median'] < 0.05 else 'no'} |"]
    keys = list(dict.fromkeys(k for p in phases for k in p))
    lines += ["", f"Where a cold build's time goes: one more cold build per run with TOONFLECT_TIMINGS ({len(phases)} "
              "builds): marks in the Python process and every native request's own time, reported by toonflect-native; "
              "seconds, min / median / max. The serial Python phases and the native phase add up to the build; "
              "inside the native phase the two workers run at once, each row its own busy time.", "",
              "| phase | min | median | max |", "| --- | ---: | ---: | ---: |"]
    for k in keys:
        s = spread([p.get(k) for p in phases])
        lines.append(f"| {k} | {s['min']:.3f} | {s['median']:.3f} | {s['max']:.3f} |")
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    naga = naga_cli()
    notint_path = path_without_tint()
    res = {k: [] for k in ("cold", "cold-lazy", "cold-notint", "noop", "edit", "touch", "naive", "naive-notint")}
    cpu = {"cold": [], "cold-notint": []}
    phases = []
    with tempfile.TemporaryDirectory(prefix="toonflect-bench-") as tmp:
        tmp = Path(tmp)
        tree = tmp / "tree"
        shutil.copytree(ROOT / "shaders", tree / "shaders")
        shutil.copytree(ROOT / "include", tree / "include")
        inc = tree / "include" / "toon_ramp.glsl"
        fixed = rewritten_hlsl(tree)
        n_jobs = sum(1 for _ in naive_jobs(tree))
        for i in range(args.runs):
            cache, out = tmp / f"cache{i}", tmp / f"out{i}"
            wall, c = cold_build(tree, out, cache)
            res["cold"].append(wall)
            cpu["cold"].append(c)
            res["noop"].append(toonflect_build(tree, out, cache))
            inc.write_text(inc.read_text() + f"// bench edit {i}\n")
            res["edit"].append(toonflect_build(tree, out, cache))
            os.utime(inc)
            res["touch"].append(toonflect_build(tree, out, cache))
            res["cold-lazy"].append(cold_build(tree, tmp / f"out-lazy{i}", tmp / f"cache-lazy{i}", TOONFLECT_PRESTART="0")[0])
            if notint_path:
                wall, c = cold_build(tree, tmp / f"out-nt{i}", tmp / f"cache-nt{i}", PATH=notint_path)
                res["cold-notint"].append(wall)
                cpu["cold-notint"].append(c)
            phases.append(phases_of(timed_cold(tree, tmp / f"out-t{i}", tmp / f"cache-t{i}", tmp), bool(shutil.which("tint"))))
            total, tint_s = naive(tree, tmp / f"naive{i}", naga, fixed)
            res["naive"].append(total)
            if notint_path:
                res["naive-notint"].append(total - tint_s)
            print(f"run {i + 1}/{args.runs}: " + ", ".join(f"{k} {v[-1]:.3f}s" for k, v in res.items() if v), file=sys.stderr)
    meta = figure_meta()
    meta["load"] = f", load average {load0:.2f} at the start and {os.getloadavg()[0]:.2f} at the end (other work shares the machine)"
    text = write_md(res, cpu, phases, n_jobs, args.runs, meta, bool(notint_path))
    print(text)
    if args.json:
        args.json.write_text(json.dumps({"runs": res, "cpu": cpu, "phases": phases, "meta": meta}, indent=1))
    if not args.no_write:
        out = ROOT / "docs" / "figures" / "build.md"
        out.write_text(text)
        print(f"wrote {out.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()
