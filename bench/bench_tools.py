#!/usr/bin/env python3
"""What the compilers cost, measured: the figures docs/toolchain.md, docs/toolchain-facts.md and
docs/native-protocol.md rest on (one process per file against the in-process server).

Each run (default 10) measures, in fresh processes:
  start-up    each tool run to completion on nothing or a one-line input (python, toonflect-native
              version, glslangValidator --version, spirv-val --version, naga --version, tint on a
              one-line WGSL file when installed)
  per file    one process per step on one shader, the toon fragment stage (shaders/toon/toon.frag,
              its first variant, includes flattened): glslangValidator -V / -E / the HLSL front end
              on naga's rewritten HLSL / the ES profile on naga's GLSL ES 3.10; naga SPIR-V to WGSL,
              HLSL and GLSL ES 3.10 and WGSL to SPIR-V; spirv-val; spirv-cross to GLSL; tint on the WGSL
  tables      glslang's built-in symbol table set-up per language inside toonflect-native: a fresh
              `serve` per language sends the same one-line shader twice; set-up = the first
              request's server time less the second's. Also ES 3.10 in a process that already
              built ES 3.00, and ES 3.00 after GLSL 4.50: whether one table serves another
  native      one `toonflect-native serve` process on the toon fragment: start + `version`
              round trip; glsl_to_spirv, spirv_validate and naga_translate (all four targets,
              each validated) the first time and each time after (median of 20), in the server
              and wall (with the Python pipe round trip); naga_translate's phases per target
              (naga writer, validator)
Every figure is min / median / max over the runs (seconds or milliseconds as labelled).

Writes docs/figures/tools.md (date, machine, tools, command).

    .venv/bin/python bench/bench_tools.py [--runs 10] [--json out.json] [--no-write]
"""
from __future__ import annotations

import argparse
import base64
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _common import ROOT, figure_header, figure_meta, spread   # noqa: E402  (sets sys.path)
from toonflect import native, recipe  # noqa: E402
from toonflect.preprocess import flatten  # noqa: E402

REPEATS = 20          # requests after the first, per native process


def toon_fragment() -> tuple[str, dict]:
    """The flattened text of the toon fragment stage (its first variant) and its defines."""
    tech = recipe.load_all(ROOT / "shaders")["toon"]
    variants, _ = tech.variants()
    st = next(s for s in tech.stages if tech.stage_kind(s) == "fragment")
    defines = variants[0].defines_for(tech, st)
    return flatten(tech.folder / st, [ROOT / "include"], defines).text, defines


def run_ms(cmd: list, ok_codes=(0,)) -> float:
    """Milliseconds of running `cmd` to completion (a failure ends the bench)."""
    t0 = time.perf_counter()
    p = subprocess.run([str(c) for c in cmd], capture_output=True)
    dt = (time.perf_counter() - t0) * 1e3
    if p.returncode not in ok_codes:
        raise SystemExit(f"failed ({p.returncode}): {' '.join(map(str, cmd))}\n{p.stdout[-1500:]!r}{p.stderr[-1500:]!r}")
    return dt


class Server:
    """One `toonflect-native serve` process; `req` returns (response, wall ms)."""

    def __init__(self):
        self.t0 = time.perf_counter()
        self.p = subprocess.Popen([str(native.native_binary()), "serve"], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                  stderr=subprocess.DEVNULL, bufsize=0)
        self.n = 0

    def req(self, r: dict) -> tuple[dict, float]:
        self.n += 1
        t0 = time.perf_counter()
        self.p.stdin.write((json.dumps(dict(r, id=self.n, timing=True)) + "\n").encode())
        line = self.p.stdout.readline()
        wall = (time.perf_counter() - t0) * 1e3
        resp = json.loads(line)
        if resp.get("id") != self.n or "error" in resp:
            raise SystemExit(f"toonflect-native: {resp}")
        return resp, wall

    def close(self):
        self.p.stdin.close()
        self.p.wait(timeout=30)


# --------------------------------------------------------------------------- one run
def startup(tmp: Path) -> dict[str, float]:
    one = tmp / "one.wgsl"
    one.write_text("fn f() {}\n")
    out = {"python (.venv, `-c pass`)": run_ms([sys.executable, "-c", "pass"]),
           "toonflect-native version": run_ms([native.native_binary(), "version"]),
           "glslangValidator --version": run_ms(["glslangValidator", "--version"]),
           "spirv-val --version": run_ms(["spirv-val", "--version"]),
           "naga --version": run_ms([shutil.which("naga") or "naga", "--version"])}
    if shutil.which("tint"):
        out["tint on a one-line WGSL file"] = run_ms(["tint", "--format", "wgsl", "-o", "/dev/null", one])
    return out


def per_file(tmp: Path, files: dict[str, Path]) -> dict[str, float]:
    f = files
    naga = shutil.which("naga") or "naga"
    out = {"glslangValidator -V (GLSL to SPIR-V)": run_ms(["glslangValidator", "-V", "--target-env", "vulkan1.1", "-S", "frag", f["glsl"], "-o", tmp / "o.spv"]),
           "glslangValidator -E (preprocess only)": run_ms(["glslangValidator", "-E", "-S", "frag", f["glsl"]]),
           "glslangValidator -D -V (HLSL front end, naga's HLSL rewritten)": run_ms(["glslangValidator", "-D", "-V", "--nsf", "-e", "main", "-S", "frag", f["hlsl"], "-o", tmp / "h.spv"]),
           "glslangValidator, ES profile (naga's GLSL ES 3.10)": run_ms(["glslangValidator", f["es310"]]),
           "naga SPIR-V to WGSL": run_ms([naga, f["spv"], tmp / "o.wgsl"]),
           "naga SPIR-V to HLSL": run_ms([naga, f["spv"], tmp / "o.hlsl"]),
           "naga SPIR-V to GLSL ES 3.10": run_ms([naga, f["spv"], tmp / "o.frag", "--profile", "es310"]),
           "naga WGSL to SPIR-V": run_ms([naga, f["wgsl"], tmp / "w.spv"]),
           "spirv-val": run_ms(["spirv-val", "--target-env", "vulkan1.1", f["spv"]]),
           "spirv-cross to GLSL": run_ms(["spirv-cross", f["spv"], "--output", tmp / "x.glsl"])}
    if shutil.which("tint"):
        out["tint on naga's WGSL"] = run_ms(["tint", "--format", "wgsl", "-o", "/dev/null", f["wgsl"]])
    return out


TABLE_REQ = {
    "GLSL 4.50 (Vulkan)": {"op": "glsl_to_spirv", "source": "#version 450\nlayout(location = 0) out vec4 o; void main() { o = vec4(1.0); }\n",
                           "stage": "frag", "name": "one", "target_env": "vulkan1.1"},
    "HLSL": {"op": "hlsl_to_spirv", "source": "float4 main() : SV_Target0 { return 1; }\n", "stage": "frag", "entry": "main", "invert_y": False},
    "GLSL ES 3.00": {"op": "glsl_es_check", "source": "#version 300 es\nprecision highp float;\nlayout(location = 0) out vec4 o; void main() { o = vec4(1.0); }\n", "stage": "frag"},
    "GLSL ES 3.10": {"op": "glsl_es_check", "source": "#version 310 es\nprecision highp float;\nlayout(location = 0) out vec4 o; void main() { o = vec4(1.0); }\n", "stage": "frag"},
}


def tables() -> dict[str, float]:
    """Set-up ms per language in a fresh process, and after another language in the same one."""
    out = {}

    def setup(srv, lang):
        first, _ = srv.req(TABLE_REQ[lang])
        again, _ = srv.req(TABLE_REQ[lang])
        return first["time_ms"] - again["time_ms"], again["time_ms"]

    for lang in TABLE_REQ:
        srv = Server()
        out[f"{lang}: set-up in a fresh process"], out[f"{lang}: the same shader again"] = setup(srv, lang)
        srv.close()
    for first, then in (("GLSL ES 3.00", "GLSL ES 3.10"), ("GLSL 4.50 (Vulkan)", "GLSL ES 3.00"), ("GLSL 4.50 (Vulkan)", "GLSL ES 3.10")):
        srv = Server()
        setup(srv, first)
        out[f"{then}: set-up after {first} in the same process"] = setup(srv, then)[0]
        srv.close()
    return out


def phase_split(tm: dict) -> dict[str, float]:
    """naga_translate's timings_ms as naga's parse / validate / reflect, then per target its
    writer (the target's time less its validator's) and its validator."""
    out = {"naga parse + validate + reflect": tm["parse_validate_reflect"]} if "parse_validate_reflect" in tm else {}
    for t in ("wgsl", "hlsl", "glsl300es", "glsl310es"):
        if t in tm:
            out[f"{t}: naga writer"] = tm[t] - tm.get(f"{t}_validate", 0.0)
            out[f"{t}: validator"] = tm.get(f"{t}_validate", 0.0)
    return out


def native_round_trips(frag: str) -> dict[str, float]:
    out = {}
    srv = Server()
    v, wall = srv.req({"op": "version"})
    out["process start + first `version` answer (wall)"] = (time.perf_counter() - srv.t0) * 1e3
    out["`version` again (wall)"] = srv.req({"op": "version"})[1]
    comp = {"op": "glsl_to_spirv", "source": frag, "stage": "frag", "name": "toon.frag", "target_env": "vulkan1.1"}
    r, wall = srv.req(comp)
    out["glsl_to_spirv, first (server; includes GLSL 4.50 table set-up)"] = r["time_ms"]
    out["glsl_to_spirv, first (wall)"] = wall
    spirv = r["spirv"]
    val = {"op": "spirv_validate", "spirv": spirv, "target_env": "vulkan1.1"}
    tr = {"op": "naga_translate", "spirv": spirv, "stage": "frag"}
    r, wall = srv.req(tr)
    if not r.get("ok"):
        raise SystemExit(f"naga_translate failed: {r.get('log')}")
    out["naga_translate, 4 targets, first (server; HLSL, ES 3.00, ES 3.10 tables set up)"] = r["time_ms"]
    out["naga_translate, 4 targets, first (wall)"] = wall
    for k, ms in phase_split(r["timings_ms"]).items():
        out[f"  first: {k}"] = ms
    after: dict[str, list[float]] = {}
    for _ in range(REPEATS):
        for name, q in (("glsl_to_spirv", comp), ("spirv_validate", val), ("naga_translate, 4 targets", tr)):
            r, wall = srv.req(q)
            after.setdefault(f"{name}, each after (server)", []).append(r["time_ms"])
            after.setdefault(f"{name}, each after (wall)", []).append(wall)
            for k, ms in phase_split(r.get("timings_ms") or {}).items():
                after.setdefault(f"  each after: {k}", []).append(ms)
    srv.close()
    out.update({k: statistics.median(v) for k, v in after.items()})
    return out


def inputs(tmp: Path, frag: str) -> dict[str, Path]:
    """The files the per-process steps read: the flattened GLSL, its SPIR-V, naga's WGSL, its
    HLSL as rewritten for glslang, its GLSL ES 3.10 (all from toonflect-native)."""
    f = {"glsl": tmp / "toon.frag"}
    f["glsl"].write_text(frag)
    srv = Server()
    r, _ = srv.req({"op": "glsl_to_spirv", "source": frag, "stage": "frag", "name": "toon.frag", "target_env": "vulkan1.1"})
    f["spv"] = tmp / "toon.spv"
    f["spv"].write_bytes(base64.b64decode(r["spirv"]))
    t, _ = srv.req({"op": "naga_translate", "spirv": r["spirv"], "stage": "frag"})
    h, _ = srv.req({"op": "hlsl_to_spirv", "source": t["outputs"]["hlsl"]["text"], "stage": "frag", "entry": "main",
                    "invert_y": True, "return_rewritten": True})
    srv.close()
    for k, name, text in (("wgsl", "toon.wgsl", t["outputs"]["wgsl"]["text"]), ("hlsl", "toon.hlsl", h["rewritten_source"]),
                          ("es310", "toon.310es.frag", t["outputs"]["glsl310es"]["text"])):
        f[k] = tmp / name
        f[k].write_text(text)
    return f


# --------------------------------------------------------------------------- the figure
def table(title: str, unit: str, rows: list[dict[str, float]]) -> list[str]:
    keys = list(dict.fromkeys(k for r in rows for k in r))
    out = [title, "", f"| step | min {unit} | median {unit} | max {unit} |", "| --- | ---: | ---: | ---: |"]
    for k in keys:
        s = spread([r.get(k) for r in rows])
        label = k.replace("  ", "&nbsp;&nbsp;", 1) if k.startswith("  ") else k
        out.append(f"| {label} | {s['min']:.2f} | {s['median']:.2f} | {s['max']:.2f} |")
    return out + [""]


def write_md(res: dict, runs: int, meta: dict, defines: dict) -> str:
    lines = figure_header("Tool costs: one process per file against the in-process server", "bench/bench_tools.py", meta, meta.get("load", ""))
    lines += [f"{runs} runs, fresh processes in each; milliseconds, min / median / max over the runs. The shader is "
              f"the toon fragment stage (shaders/toon/toon.frag, defines {json.dumps(defines, sort_keys=True)}, "
              "includes flattened). " + ("tint is installed." if shutil.which("tint") else "tint is not installed."), ""]
    lines += table("Start-up: each tool run to completion on nothing or a one-line input.", "ms", res["startup"])
    lines += table("One process per step on the toon fragment (what a per-file script pays each time).", "ms", res["per_file"])
    lines += table("glslang's built-in symbol tables in toonflect-native, per language: the first one-line shader's "
                   "server time less the same shader's the second time (set-up), in a fresh process or after another "
                   "language in the same process.", "ms", res["tables"])
    lines += table(f"One toonflect-native process on the toon fragment: the first request of each kind and the median "
                   f"of the {REPEATS} after it, in the server (`time_ms`, `timings_ms`: naga's parse, validation and "
                   "reflection, then per target the writer and its validator, `<target>_validate`) and wall "
                   "(with the Python pipe round trip).", "ms", res["native"])
    return "\n".join(lines).rstrip() + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--json", type=Path)
    ap.add_argument("--no-write", action="store_true")
    args = ap.parse_args()
    load0 = os.getloadavg()[0]
    frag, defines = toon_fragment()
    res = {"startup": [], "per_file": [], "tables": [], "native": []}
    with tempfile.TemporaryDirectory(prefix="toonflect-tools-") as tmp:
        tmp = Path(tmp)
        files = inputs(tmp, frag)
        for i in range(args.runs):       # interleaved: every kind of measurement in each run
            res["startup"].append(startup(tmp))
            res["per_file"].append(per_file(tmp, files))
            res["tables"].append(tables())
            res["native"].append(native_round_trips(frag))
            print(f"run {i + 1}/{args.runs}", file=sys.stderr)
    meta = figure_meta()
    meta["load"] = f", load average {load0:.2f} at the start and {os.getloadavg()[0]:.2f} at the end (other work shares the machine)"
    text = write_md(res, args.runs, meta, defines)
    print(text)
    if args.json:
        args.json.write_text(json.dumps({"runs": res, "meta": meta}, indent=1))
    if not args.no_write:
        out = ROOT / "docs" / "figures" / "tools.md"
        out.write_text(text)
        print(f"wrote {out.relative_to(ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()
