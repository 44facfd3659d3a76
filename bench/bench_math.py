"""The shader library against float64 (issue 9, section 2): every checked function of
include/ over seeded inputs on every runtime, against NumPy float64, and in a float16
emulation of mediump. Writes docs/figures/math.md.

    .venv/bin/python bench/bench_math.py                       # 16,384 inputs a function, 7 runtimes
    .venv/bin/python bench/bench_math.py -n 2000 --runtime vulkan-spirv --no-figure

Contract
- The harness is tests/fixtures/math/mathcheck.py (its docstring says how): one wrapper
  fragment shader per function compiled with `toonflect compile` to every target, one frame
  per function, the inputs as r32uint textures, each result's float bits as an rgba8 pixel;
  the FrameScript is prepared and executed per runtime by harness/toonflect_harness/
  runtimes.py, as render.render_scene does.
- Per function and runtime: max and 99th percentile error in ulp against float64 rounded to
  float32 inside the function's domain; the conditioned error (ulp beyond what rounding the
  inputs by one ulp makes; the goal is <= 4); NaN and Inf counts over all inputs; the share
  of inputs whose bits differ from vulkan-spirv's. Per function: the float16 emulation's
  absolute error beside float32's, and whether it stays within the mediump criterion; the
  toolchain's mediump variant of each safe function measured on the GLES runtimes (Mesa
  lowers mediump to float16 on llvmpipe). A default run (-n 16384, seed 1, every function)
  also writes include/mediump.json, the verdicts the toolchain reads.
- Deterministic: the inputs depend on -n and --seed only. Exit 1 when a goal is missed
  (a NaN or Inf, or a conditioned error over the bound), so `make bench` notices.
"""
from __future__ import annotations

import argparse
import importlib.util
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, figure_header, figure_meta   # noqa: E402  (bench/ is on sys.path)

_spec = importlib.util.spec_from_file_location("mathcheck", ROOT / "tests" / "fixtures" / "math" / "mathcheck.py")
mc = importlib.util.module_from_spec(_spec)
sys.modules["mathcheck"] = mc
_spec.loader.exec_module(mc)

FIGURE = ROOT / "docs" / "figures" / "math.md"
ALL = ["vulkan-spirv", "vulkan-wgsl", "vulkan-hlsl", "wgpu-wgsl", "dawn-wgsl", "gles-glsl300es", "gles-glsl310es"]


def _g(x: float) -> str:
    if x == 0:
        return "0"
    if x == float("inf"):
        return "inf"
    return f"{x:.3g}"


def render_figure(rows, devices, n, seed, seconds, meta, mediump=None) -> str:
    by = {}
    for r in rows:
        by.setdefault(r.fn, []).append(r)
    lines = figure_header("The shader library against float64", "bench/bench_math.py", meta)
    lines += [f"{n:,} inputs per function (seed {seed}), {len(by)} functions, on {len(devices)} runtimes "
              f"in {seconds:.1f} s. Harness and measures: tests/fixtures/math/mathcheck.py; domains: "
              "each function's comment in include/ and docs/conventions.md, \"Numerical domains\".", "",
              "- **ulp**: |result - float64 rounded to float32| in float32 steps (denormals count as 0: "
              "a GPU may flush them), inside the domain.",
              "- **cond.**: |result - float64| / (ulp(float64) + what rounding each input by one ulp "
              "changes, summed): the error beyond the problem's own conditioning. Goal <= 4 (the bound "
              "column). Large ulp with small cond. is cancellation (uv near 0, P - n s) or an input on "
              "a branch threshold (ramp texel edges, the type V thresholds), where either side is right.",
              "- **NaN / Inf**: over every input, inside the domain or not (0 is the goal).",
              "- **differs**: share of inputs whose result bits differ from vulkan-spirv's.", ""]
    lines += ["## float32, per function and runtime", "",
              "| function | runtime | in domain | max ulp | p99 ulp | max cond. | bound | NaN | Inf | differs |",
              "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for fn in mc.FUNCTIONS:
        for r in by.get(fn.name, []):
            lines.append(f"| `{r.fn}` | {r.runtime} | {r.n_domain:,} | {_g(r.max_ulp)} | {_g(r.p99_ulp)} | "
                         f"{_g(r.max_cond)} | {_g(r.bound)} | {r.nan} | {r.inf} | {100 * r.disagree:.2f}% |")
    lines += ["", "Notes per function (what limits the ulp column):", ""]
    lines += [f"- `{fn.name}`: {fn.note}." for fn in mc.FUNCTIONS if fn.name in by]
    lines += ["", "## float16 (mediump emulation) beside float32", "",
              "Inputs and every intermediate rounded to float16 in NumPy (mediump at half precision, "
              "as mobile GPUs run it; Mesa's GLES path on llvmpipe does too, measured in the next "
              "section; Vulkan, WGSL and HLSL have no mediump here). Over the domain inputs float16 can hold (0 or 6.1e-5 .. 65504), "
              "leaving out those where one float16 ulp of an input moves the float64 result by more "
              "than 0.02 (a branch threshold, or ill-conditioning). Criterion: one ramp texel "
              f"(1/{mc.RAMP_N}) for ramp coordinates and the neighbouring texel for a ramp lookup, 1/255 "
              "for colours and unit vectors, exact for exact functions; none for positions, offsets and "
              "uv (their tolerance depends on the texture size). A function most of whose domain inputs "
              "do not fit float16 fails.", "",
              "| function | kind | float32 max abs (vulkan-spirv) | float16 inputs | left out | float16 max abs "
              "| float16 p99 abs | float16 NaN/Inf | mediump ok |",
              "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |"]
    ok_list = []
    for fn in mc.FUNCTIONS:
        rs = by.get(fn.name)
        if not rs:
            continue
        r = next((x for x in rs if x.runtime == "vulkan-spirv"), rs[0])
        ok, why = mc.f16_verdict(fn, r)
        if ok:
            ok_list.append(fn.name)
        verdict = "n/a (no criterion)" if ok is None else (f"yes ({why})" if ok else f"**no** ({why})")
        lines.append(f"| `{fn.name}` | {fn.kind} | {_g(r.max_abs)} | {r.f16_n:,} | {r.f16_jumps:,} | "
                     f"{_g(r.f16_max_abs)} | {_g(r.f16_p99_abs)} | {r.f16_nonfinite} | {verdict} |")
    lines += ["", "A `precision mediump float` variant of the GLSL ES targets is safe only for: "
              + (", ".join(f"`{x}`" for x in ok_list) or "none") + ". The toolchain reads the verdicts "
              "from include/mediump.json (written with this table: `tests/fixtures/math/mathcheck.py "
              "--mediump`) and ships each GLSL ES stage's mediump variant beside the highp file "
              "(docs/targets/glsl-es.md, \"The mediump variant\").", ""]
    if mediump:
        lines += ["## mediump measured: the shipped mediump variant on the GLES runtimes", "",
                  "Mesa's GLES path on llvmpipe lowers mediump to 16-bit floats, so the toolchain's mediump "
                  "variant of each wrapper (the functions above with a yes) runs at half precision there. "
                  "Columns over the same inputs as the float16 columns: the largest |result - float64|, and "
                  "the share of inputs whose result equals the NumPy emulation's (within 1e-7).", "",
                  "| function | runtime | mediump max abs | float16 emulation max abs | equal to the emulation | criterion |",
                  "| --- | --- | ---: | ---: | ---: | --- |"]
        for fn in mc.FUNCTIONS:
            for rt, per in mediump.items():
                if fn.name in per:
                    m = per[fn.name]
                    lines.append(f"| `{fn.name}` | {rt} | {_g(m['max_abs'])} | {_g(m['emu_max_abs'])} | "
                                 f"{100 * m['equal']:.2f}% | {'within' if m['ok'] else '**over**'} "
                                 f"{_g(mc.F16_LIMIT[fn.kind])} |")
        lines.append("")
    lines += ["## Runtimes", ""] + [f"- {rt}: {d}" for rt, d in devices.items()] + [""]
    return "\n".join(lines)


def measure_mediump(script, gles: list[str]) -> dict:
    """{runtime: {fn: {max_abs, emu_max_abs, equal, ok}}}: the wrappers' mediump variants (the
    functions the toolchain qualifies) run on the GLES runtimes, over the float16 columns' inputs."""
    import numpy as np
    if not gles or not script.mediump:
        return {}
    got, _ = mc.run(script, gles, mediump=True)
    out = {}
    for rt, per in got.items():
        for fn in script.fns:
            if f"math_{fn.name}_frag" not in script.mediump:
                continue
            a = script.inputs[fn.name]
            sub = mc.f16_subset(fn, a)
            ref, emu = mc.reference(fn, a), mc.reference(fn, a, mc.f16)
            v = per[fn.name].astype(np.float64)
            with np.errstate(all="ignore"):
                err = np.abs(v - ref)[sub]
                err = np.where(np.isfinite(err), err, np.inf)
                eq = np.all(np.abs(v - emu) <= 1e-7, 1)[sub]
                emu_err = np.abs(emu - ref)[sub]
            mx = float(err.max()) if err.size else 0.0
            out.setdefault(rt, {})[fn.name] = {
                "max_abs": mx, "emu_max_abs": float(emu_err.max()) if emu_err.size else 0.0,
                "equal": float(eq.mean()) if eq.size else 1.0,
                # a float32 result: a texel is k / 255 within 1.5 float32 ulp, hence 1e-6
                "ok": mx <= mc.F16_LIMIT[fn.kind] * (1 + 1e-6)}
    return out


def goals_missed(rows) -> list[str]:
    out = []
    for r in rows:
        if r.nan or r.inf:
            out.append(f"{r.fn} on {r.runtime}: {r.nan} NaN, {r.inf} Inf")
        if r.max_cond > r.bound:
            out.append(f"{r.fn} on {r.runtime}: {r.max_cond:.3g} conditioned ulp > {r.bound}")
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("-n", type=int, default=16384, help="inputs per function (default 16384)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--runtime", action="append", help="runtime (repeatable; default: all 7)")
    ap.add_argument("--function", action="append", help="function (repeatable; default: all)")
    ap.add_argument("--no-figure", action="store_true")
    args = ap.parse_args(argv)
    rts = args.runtime or ALL
    with tempfile.TemporaryDirectory(prefix="toonflect-math-") as tmp:
        t0 = time.perf_counter()
        script = mc.build_script(Path(tmp), args.n, args.seed, args.function)
        results, devices = mc.run(script, rts)
        rows = mc.evaluate(script, results)
        mediump = measure_mediump(script, [r for r in rts if r.startswith("gles-") and r in results])
        seconds = time.perf_counter() - t0
    for rt, d in devices.items():
        if d.startswith("unavailable"):
            print(f"{rt}: {d}", file=sys.stderr)
    missed = goals_missed(rows)
    for m in missed:
        print(f"goal missed: {m}", file=sys.stderr)
    text = render_figure(rows, devices, args.n, args.seed, seconds, figure_meta(devices), mediump)
    if args.no_figure:
        print(text)
    else:
        FIGURE.parent.mkdir(parents=True, exist_ok=True)
        FIGURE.write_text(text)
        print(f"wrote {FIGURE.relative_to(ROOT)}")
        if (args.n, args.seed, args.function) == (mc.N_DEFAULT, mc.SEED_DEFAULT, None):
            for p in mc.write_mediump():          # the verdicts as data, for the toolchain
                print(f"wrote {p}")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
