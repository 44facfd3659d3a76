#!/usr/bin/env python3
"""Compile benchmark: one `toonflect compile` over a 300-stage tree against a per-file shell
loop of glslangValidator and the naga CLI, side by side (issue 8: goal >= 10x).

    .venv/bin/python bench/bench_compile.py [--runs 3] [--stages 300]

Contract
- The tree is generated (`make_tree`): the stages of tests/corpus/ (the engine styles:
  deferred, PBR + IBL, shadows, SSAO, compute, particles, skinning, UI, sky, post) cycled
  to `--stages` files under `v<k>/<corpus path>`, copy k with a private global
  `float bench_variant_<k>` after the directives, so every stage's text and SPIR-V are
  distinct (no cache or dedup shortcut inside a run). The includes are copied beside them.
- toonflect: `toonflect compile TREE --out OUT --require spirv --json`, every target,
  every output validated, with a fresh empty `TOONFLECT_CACHE_DIR` per run (cold).
- The shell loop (`loop_script`): one bash script, per stage `glslangValidator -V`,
  `spirv-val`, naga to WGSL and naga re-reading it (validation), tint on the WGSL when
  installed (toonflect runs it too), naga to HLSL and `glslangValidator -D` on it, naga
  to GLSL ES 3.00 (not for compute) and 3.10 and `glslangValidator` on each: the same
  targets and validators. A failing command does not stop the loop (`|| true`), as a
  team's CI loop that collects results would; its failures are counted, not timed apart.
- Runs alternate (toonflect, loop) `--runs` times; the figure reports min / median / max
  of each and the ratio of medians, then where toonflect's time goes: one more cold run
  under cProfile (compile/translate, tint, gap fills, writing OUT and making it durable) and
  toonflect-native's own per-phase timings. Where the ratio is below 10x it says so.
- Writes docs/figures/compile.md (header: bench/_common.py figure_header) unless
  `--no-write`; prints the same table.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _common import ROOT, figure_header, figure_meta, profile_cumulative, spread  # noqa: E402

CORPUS = ROOT / "tests" / "corpus"
FIGURE = ROOT / "docs" / "figures" / "compile.md"
STAGES = (".vert", ".frag", ".comp")
DIRECTIVE = re.compile(r"^\s*#\s*(version|extension)\b")


def corpus_stages() -> list[Path]:
    return sorted(p for p in CORPUS.rglob("*") if p.suffix in STAGES)


def variant_text(text: str, k: int) -> str:
    """`text` with a private global `bench_variant_<k>` after its #version/#extension lines
    (glslang keeps it: the SPIR-V differs per copy)."""
    lines = text.splitlines(keepends=True)
    at = max((i + 1 for i, line in enumerate(lines) if DIRECTIVE.match(line)), default=0)
    return "".join(lines[:at] + [f"float bench_variant_{k} = {k}.0;\n"] + lines[at:])


def make_tree(root: Path, n: int) -> list[str]:
    """Generate `n` stages under `root`; returns their paths relative to it."""
    src = corpus_stages()
    includes = sorted(p for p in CORPUS.rglob("*.glsl"))
    copies = -(-n // len(src))
    rels = []
    for k in range(copies):
        for inc in includes:
            d = root / f"v{k}" / inc.relative_to(CORPUS)
            d.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(inc, d)
    for i in range(n):
        k, s = divmod(i, len(src))
        rel = f"v{k}/{src[s].relative_to(CORPUS).as_posix()}"
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(variant_text(src[s].read_text(), k))
        rels.append(rel)
    return rels


def loop_script(root: Path, rels: list[str], work: Path, naga: str, tint: str | None) -> str:
    """The per-file shell loop, as a team would write it."""
    lines = ["#!/bin/bash", "fail=0", f"cd {root}"]
    for i, rel in enumerate(rels):
        st = Path(rel).suffix[1:]
        o = work / str(i)
        cmds = [f"mkdir -p {o}",
                f"glslangValidator -V --target-env vulkan1.1 {rel} -o {o}/s.spv",
                f"spirv-val --target-env vulkan1.1 {o}/s.spv",
                f"{naga} {o}/s.spv {o}/s.wgsl", f"{naga} {o}/s.wgsl"]
        if tint:
            cmds.append(f"{tint} --format wgsl -o /dev/null {o}/s.wgsl")
        cmds += [f"{naga} {o}/s.spv {o}/s.hlsl",
                 f"glslangValidator -D -V -e main -S {st} {o}/s.hlsl -o {o}/h.spv"]
        for prof in ("es300", "es310"):
            if prof == "es300" and st == "comp":
                continue
            cmds += [f"{naga} {o}/s.spv {o}/{prof}.{st} --profile {prof}", f"glslangValidator {o}/{prof}.{st}"]
        lines += [f"{c} >/dev/null 2>&1 || fail=$((fail+1))" for c in cmds]
    lines.append("echo $fail")
    return "\n".join(lines) + "\n"


def tool_version(cmd: list[str]) -> str:
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except OSError:
        return "missing"
    return (p.stdout or p.stderr).strip().splitlines()[0] if (p.stdout or p.stderr).strip() else "?"


def toonflect_compile(tree: Path, out: Path, cache: Path, timing: bool = False) -> tuple[float, dict]:
    env = dict(os.environ, TOONFLECT_CACHE_DIR=str(cache))
    t = time.perf_counter()
    p = subprocess.run([sys.executable, "-m", "toonflect", "compile", str(tree), "--out", str(out),
                        "--require", "spirv", "--json"], cwd=ROOT, env=env, capture_output=True, text=True)
    dt = time.perf_counter() - t
    if p.returncode != 0:
        raise SystemExit(f"bench_compile: toonflect compile exited {p.returncode}:\n{p.stderr[-2000:]}")
    return dt, json.loads(p.stdout)


def shell_loop(script: Path) -> tuple[float, int]:
    t = time.perf_counter()
    p = subprocess.run(["bash", str(script)], capture_output=True, text=True)
    dt = time.perf_counter() - t
    return dt, int(p.stdout.strip().splitlines()[-1])


PROFILED = (  # (label, file suffix, function name) of the cold run's profile
    ("whole run (compile_tree)", "toonflect/tree.py", "compile_tree"),
    ("compile + translate + validate (Compiler.compile, waits on the native workers)", "toonflect/compiler.py", "compile"),
    ("  of which tint on the WGSL (one process per file)", "toonflect/compiler.py", "_tint"),
    ("  of which the HLSL inverse gap fill's second compile", "toonflect/tree.py", "_gap_fills"),
    ("writing OUT (writer.write_tree: atomic, one syncfs)", "toonflect/writer.py", "write_tree"),
    ("  of which making it durable (writer._durable)", "toonflect/writer.py", "_durable"),
)


def profile_phases(tree: Path, tmp: Path) -> list[tuple[str, float]]:
    """One more cold `toonflect compile` under cProfile: cumulative seconds of its phases."""
    env = dict(os.environ, TOONFLECT_CACHE_DIR=str(tmp / "cache-prof"))
    return profile_cumulative(["toonflect", "compile", tree, "--out", tmp / "out-prof", "--require", "spirv", "--json"],
                              env, PROFILED, tmp)


def native_phases(tree: Path, rels: list[str]) -> dict:
    """toonflect-native's own time per phase over the tree, one warm process (ms, summed)."""
    from toonflect import native
    from toonflect.compiler import Compiler, Unit
    from toonflect.cache import Cache
    from toonflect.tree import STAGE_SUFFIX
    tot = {"glsl_to_spirv": 0.0}
    with tempfile.TemporaryDirectory() as c:
        comp = Compiler(Cache(Path(c)))
        try:
            units = [Unit((tree / r).resolve(), STAGE_SUFFIX[Path(r).suffix], {}, [], tree.resolve()) for r in rels]
            res = comp.compile(units, ["spirv"])
        finally:
            comp.close()
        with native.NativePool(workers=1) as pool:
            for r in res:
                if r.spirv is None:
                    continue
                a = pool.call({"op": "glsl_to_spirv", "source": r.flat.text, "stage": Path(r.unit.source).suffix[1:],
                               "name": r.unit.source.name, "target_env": "vulkan1.1", "timing": True})
                tot["glsl_to_spirv"] += a.get("time_ms", 0.0)
                b = pool.call({"op": "naga_translate", "spirv": native.encode_spirv(r.spirv), "timing": True})
                for k, v in (b.get("timings_ms") or {}).items():
                    tot[k] = tot.get(k, 0.0) + v
    return tot


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--stages", type=int, default=300)
    ap.add_argument("--no-write", action="store_true", help="print only; leave docs/figures/compile.md")
    a = ap.parse_args(argv)
    naga = shutil.which("naga") or str(ROOT / "build" / "tools" / "bin" / "naga")
    if "30.0.1" not in tool_version([naga, "--version"]):
        raise SystemExit(f"bench_compile: need naga-cli 30.0.1 (cargo install naga-cli --version 30.0.1 --locked); "
                         f"{naga}: {tool_version([naga, '--version'])}")
    tint = shutil.which("tint")
    meta = figure_meta()
    res = {"toonflect": [], "loop": []}
    with tempfile.TemporaryDirectory(prefix="toonflect-bench-compile-") as tmp:
        tmp = Path(tmp)
        tree = tmp / "tree"
        rels = make_tree(tree, a.stages)
        report = None
        loop_fail = 0
        for i in range(a.runs):
            dt, report = toonflect_compile(tree, tmp / f"out{i}", tmp / f"cache{i}")
            res["toonflect"].append(dt)
            work = tmp / f"loop{i}"
            script = tmp / f"loop{i}.sh"
            script.write_text(loop_script(tree, rels, work, naga, tint))
            dt, loop_fail = shell_loop(script)
            res["loop"].append(dt)
            shutil.rmtree(work, ignore_errors=True)
            print(f"run {i + 1}/{a.runs}: toonflect {res['toonflect'][-1]:.2f} s, loop {res['loop'][-1]:.2f} s",
                  file=sys.stderr)
        ph = native_phases(tree, rels)
        prof = profile_phases(tree, tmp)
    s = {k: spread(v) for k, v in res.items()}
    ratio = s["loop"]["median"] / s["toonflect"]["median"]
    c = report["counts"]
    n_cmds = loop_script(tree, rels, tmp, naga, tint).count("|| fail=")
    versions = dict(meta["versions"])
    versions["naga-cli"] = tool_version([naga, "--version"])
    versions["glslangValidator"] = tool_version(["glslangValidator", "--version"]).split(":")[-1].strip()
    if tint:
        versions["tint"] = "installed (" + tint + ")"
    meta["versions"] = {k: v for k, v in versions.items() if k not in ("numpy", "vulkan", "PyOpenGL", "flip-evaluator", "matplotlib", "Mesa (mesa-vulkan-drivers)")}
    lines = figure_header("Compiling a team's tree: one `toonflect compile` against a per-file shell loop",
                          "bench/bench_compile.py", meta,
                          " (shared with other work; toonflect uses every core, the loop one process at a time)")
    lines += [f"Tree: {a.stages} stages generated from tests/corpus/ (copies made distinct; "
              f"{sum(r.endswith('.vert') for r in rels)} vertex, {sum(r.endswith('.frag') for r in rels)} fragment, "
              f"{sum(r.endswith('.comp') for r in rels)} compute), 5 targets each, every output validated; "
              f"cold cache (a fresh `TOONFLECT_CACHE_DIR`) every run. {a.runs} runs, alternating.", "",
              "| | min s | median s | max s | per stage (median) |", "| --- | ---: | ---: | ---: | ---: |"]
    for k, label in (("toonflect", "`toonflect compile TREE --out OUT --require spirv --json`"),
                     ("loop", f"shell loop: {n_cmds} commands (glslangValidator, spirv-val, naga, "
                              f"{'tint, ' if tint else ''}per stage and target)")):
        lines.append(f"| {label} | {s[k]['min']:.2f} | {s[k]['median']:.2f} | {s[k]['max']:.2f} | "
                     f"{1000 * s[k]['median'] / a.stages:.1f} ms |")
    lines += ["", f"**loop / toonflect = {ratio:.1f}x** (medians; goal >= 10x: {'reached' if ratio >= 10 else 'NOT reached'}).", "",
              f"toonflect's result: {c['ok']} ok, {c['unsupported']} unsupported, {c['error']} errors. "
              f"The loop's commands that failed (exit status not 0) in the last run: {loop_fail} of {n_cmds} "
              "(naga's CLI cannot read combined image samplers, naga's raw HLSL needs toonflect's rewrites for "
              "glslang, ...): it is also the less complete check.", "",
              "Where toonflect's time goes: one more cold run under cProfile (cumulative seconds; cProfile "
              "slows the Python side a little):", "",
              "| phase | s |", "| --- | ---: |"]
    lines += [f"| {k} | {v:.2f} |" for k, v in prof]
    whole = prof[0][1]
    top = max((x for x in prof[1:] if not x[0].startswith(" ")), key=lambda x: x[1])
    fs = dict(prof).get("  of which fsync", 0.0)
    lines += ["", f"The phase that costs most: {top[0]}, {top[1]:.1f} s of {whole:.1f} s"
              + (f"; fsync alone {fs:.1f} s (writer.py makes every output file durable before the renames)" if fs > 0.2 * whole else "")
              + "."]
    lines += ["", "and inside toonflect-native (its own per-request timings over the same tree, one warm process, "
              "summed over the stages; the run spreads this over the cores):", "",
              "| phase | ms |", "| --- | ---: |"]
    lines += [f"| {k} | {v:.0f} |" for k, v in ph.items()]
    text = "\n".join(lines) + "\n"
    print(text)
    if not a.no_write:
        FIGURE.parent.mkdir(parents=True, exist_ok=True)
        FIGURE.write_text(text)
        print(f"wrote {FIGURE.relative_to(ROOT)}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
