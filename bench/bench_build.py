#!/usr/bin/env python3
"""Build benchmark: toonflect's in-process, cached, parallel build against the naive script.

Reports medians of N runs (default 5), side by side in one run on one machine:
  cold       `toonflect build` with an empty cache (every stage compiled and validated)
  noop       the same build again (nothing to compile)
  edit       after editing one include file (include/toon_ramp.glsl: only its users recompile)
  touch      after touching that file without changing it (content-addressed: a no-op)
  naive      one glslangValidator and one naga CLI process per variant, stage and target,
             run one after another, with the same validation: spirv-val; naga (WGSL parse and
             validate); glslangValidator's HLSL front end on the rewritten copy; glslangValidator
             in the ES profile; tint on the WGSL when installed
Goals: cold >= 20x faster than naive; noop < 0.25 s and < 5% of cold. Then one more cold
build under cProfile gives where its time goes (cumulative seconds per phase, in the Python
process; the native workers' own work shows as the time the build waits on them).

Writes docs/figures/build.md (min / median / max of every case, the ratios against the
goals, the phases; date, machine, tools, command; says whether tint validated the WGSL).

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

from _common import ROOT, figure_header, figure_meta, profile_cumulative, spread, timed_run   # noqa: E402  (sets sys.path)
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


def toonflect_build(tree: Path, out: Path, cache: Path) -> float:
    env = dict(os.environ, TOONFLECT_CACHE_DIR=str(cache))
    return timed_run(TOONFLECT + ["build", "--shaders", tree / "shaders", "--include", tree / "include", "--out", out], env)


def naive_jobs(tree: Path):
    """(stage file, kind, defines, variant) for every variant and stage: what a team's script loops over."""
    for tech in recipe.load_all(tree / "shaders").values():
        variants, _ = tech.variants()
        for v in variants:
            for st in tech.stages:
                yield tech.folder / st, tech.stage_kind(st), v.defines_for(tech, st), f"{tech.name}/{v.name}"


def naive(tree: Path, work: Path, naga: str, hlsl_fixed: dict) -> float:
    """The naive script, timed as a whole."""
    tint = shutil.which("tint")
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
            subprocess.run([tint, "--format", "wgsl", "-o", "/dev/null", str(d / "s.wgsl")], check=True, capture_output=True)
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
    return time.perf_counter() - t0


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


PHASES = (  # (label, file suffix, function name) of a cold build's profile
    ("whole build (build.build)", "toonflect/build.py", "build"),
    ("recipes and target definitions read and validated (recipe.load_all)", "toonflect/recipe.py", "load_all"),
    ("compile + translate + validate (Compiler.compile, waits on the native workers)", "toonflect/compiler.py", "compile"),
    ("  of which tint on the WGSL (one process per file)", "toonflect/compiler.py", "_tint"),
    ("writing the pack (writer.write_tree: atomic, one syncfs)", "toonflect/writer.py", "write_tree"),
    ("  of which making it durable (writer._durable)", "toonflect/writer.py", "_durable"),
)


def write_md(res: dict, phases: list, n_jobs: int, runs: int, meta: dict) -> str:
    m = {k: spread(v) for k, v in res.items()}
    ratio = m["naive"]["median"] / m["cold"]["median"]
    tint = shutil.which("tint")
    lines = figure_header("Build time: toonflect build against the naive script", "bench/bench_build.py", meta)
    lines += [f"The pack's {n_jobs} variant-stages, {runs} runs, every case side by side in each run; seconds, "
              f"min / median / max. WGSL validated by naga{' and tint (' + tint + ')' if tint else ' only (tint is not installed: scripts/setup.sh does not install it)'}.",
              "", "| case | min | median | max | what it is |", "| --- | ---: | ---: | ---: | --- |"]
    what = {"cold": "empty cache: every stage compiled, translated and validated",
            "noop": "nothing changed: the up-to-date stamp answers",
            "edit": "one include edited (include/toon_ramp.glsl): its users recompiled",
            "touch": "that include touched, not changed: inputs re-read and hashed, nothing compiled",
            "naive": "one glslangValidator / naga / spirv-val (/ tint) process per variant, stage and target, same validation"}
    for k in ("cold", "noop", "touch", "edit", "naive"):
        lines.append(f"| {k} | {m[k]['min']:.3f} | {m[k]['median']:.3f} | {m[k]['max']:.3f} | {what[k]} |")
    noop = m["noop"]["median"]
    lines += ["", "| goal | measured (medians) | reached |", "| --- | --- | --- |",
              f"| naive / cold >= 20x | {ratio:.1f}x | {'yes' if ratio >= 20 else 'no'} |",
              f"| no-op < 0.25 s | {noop:.3f} s | {'yes' if noop < 0.25 else 'no'} |",
              f"| no-op / cold < 5% | {100 * noop / m['cold']['median']:.1f}% | {'yes' if noop / m['cold']['median'] < 0.05 else 'no'} |",
              "", "Where a cold build's time goes (one more cold build under cProfile, cumulative seconds; cProfile "
              "slows the Python side a little):", "", "| phase | s |", "| --- | ---: |"]
    lines += [f"| {label} | {sec:.3f} |" for label, sec in phases]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    naga = naga_cli()
    res = {k: [] for k in ("cold", "noop", "edit", "touch", "naive")}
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
            res["cold"].append(toonflect_build(tree, out, cache))
            res["noop"].append(toonflect_build(tree, out, cache))
            inc.write_text(inc.read_text() + f"// bench edit {i}\n")
            res["edit"].append(toonflect_build(tree, out, cache))
            os.utime(inc)
            res["touch"].append(toonflect_build(tree, out, cache))
            res["naive"].append(naive(tree, tmp / f"naive{i}", naga, fixed))
            print(f"run {i + 1}/{args.runs}: " + ", ".join(f"{k} {v[-1]:.3f}s" for k, v in res.items()), file=sys.stderr)
        env = dict(os.environ, TOONFLECT_CACHE_DIR=str(tmp / "cache-prof"))
        phases = profile_cumulative(["toonflect", "build", "--shaders", tree / "shaders", "--include", tree / "include",
                                     "--out", tmp / "out-prof"], env, PHASES, tmp)
    meta = figure_meta()
    text = write_md(res, phases, n_jobs, args.runs, meta)
    print(text)
    if args.json:
        args.json.write_text(json.dumps({"runs": res, "phases": phases, "meta": meta}, indent=1))
    if not args.no_write:
        out = ROOT / "docs" / "figures" / "build.md"
        out.write_text(text)
        print(f"wrote {out.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()
