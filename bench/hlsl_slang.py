#!/usr/bin/env python3
"""HLSL as shipped, through a second front end: Slang's compiler (pip slangpy 0.43.1), no
rewrites, against the six rewrites toonflect applies for glslang's HLSL front end.

    .venv/bin/python bench/hlsl_slang.py           # write docs/figures/compile-hlsl-slang.md
    .venv/bin/python bench/hlsl_slang.py --check   # exit 1 when the figure is stale

Contract
- Needs `slangpy==0.43.1` in the venv (`pip install slangpy==0.43.1`; its wheel carries
  libslang-compiler.so and slang.h) and g++: `toolchain/native/slang/slang_check.cpp` is
  built against them into a temporary folder. Without them: exit 2 with the reason.
- Inputs: every shipped `targets/hlsl/**/*.hlsl` of the pack, and the HLSL that
  `toonflect compile` writes for tests/corpus/ (push constants, storage images, arrays,
  the team styles), each compiled by Slang to SPIR-V 1.3 exactly as shipped, entry `main`.
  Slang's SPIR-V is checked with spirv-val after dropping its OpSource (SPIRV-Tools 2023.1
  does not know Slang's source language 11).
- For each file: the rewrites glslang needed (toonflect-native `hlsl_to_spirv`'s
  `rewrites`), Slang's result (ok, or its first error code and message), and, where
  glslang needed `interface_location`, whether Slang's stage input/output locations equal
  naga's `LOC<n>` semantics. The figure tabulates, per rewrite, how many files needed it
  and what Slang made of them: which rewrites hide a glslang bug only (Slang takes the
  shipped text) and which hide a problem of the shipped HLSL itself.
- The figure depends only on the files and tool versions (no date or machine), so
  `--check` compares bytes.
"""
from __future__ import annotations

import argparse
import collections
import json
import os
import re
import struct
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "toolchain"))
FIGURE = ROOT / "docs" / "figures" / "compile-hlsl-slang.md"
SLANGPY = "0.43.1"
REWRITES = ("sampler_heap", "push_constant", "storage_image_format", "array_zero_value",
            "static_call_init", "interface_location")
STAGES = {".vert": "vertex", ".frag": "fragment", ".comp": "compute"}


def slang_check(tmp: Path) -> Path:
    """Build slang_check against the installed slangpy wheel."""
    try:
        import importlib.metadata as md
        version = md.version("slangpy")
    except Exception:
        raise SystemExit(f"hlsl_slang: slangpy is not installed (pip install slangpy=={SLANGPY})")
    if version != SLANGPY:
        raise SystemExit(f"hlsl_slang: slangpy {version} installed, the figure is for {SLANGPY}")
    import importlib.util
    pkg = Path(importlib.util.find_spec("slangpy").origin).parent
    lib = sorted(pkg.glob("libslang-compiler.so*"))
    if not lib:
        raise SystemExit(f"hlsl_slang: no libslang-compiler.so in {pkg}")
    exe = tmp / "slang_check"
    p = subprocess.run(["g++", "-O1", "-std=c++17", f"-I{pkg / 'include'}", str(ROOT / "toolchain/native/slang/slang_check.cpp"),
                        "-o", str(exe), str(lib[0]), f"-Wl,-rpath,{pkg}"], capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"hlsl_slang: building slang_check failed:\n{p.stderr}")
    return exe


def strip_source(words: bytes) -> bytes:
    """The module without OpSource / OpSourceContinued / OpSourceExtension."""
    out, i = bytearray(words[:20]), 20
    while i < len(words):
        w = struct.unpack_from("<I", words, i)[0]
        n = (w >> 16) * 4
        if n == 0:
            break
        if w & 0xFFFF not in (2, 3, 4):
            out += words[i:i + n]
        i += n
    return bytes(out)


def spirv_locations(words: bytes) -> dict[str, list[int]]:
    """{"Input": [...], "Output": [...]} locations of the module's non-builtin interface."""
    loc, sc = {}, {}
    i = 20
    while i < len(words):
        w = struct.unpack_from("<I", words, i)[0]
        op, n = w & 0xFFFF, w >> 16
        ops = struct.unpack_from(f"<{n - 1}I", words, i + 4) if n > 1 else ()
        if op == 71 and len(ops) >= 3 and ops[1] == 30:          # OpDecorate Location
            loc[ops[0]] = ops[2]
        if op == 59 and len(ops) >= 3 and ops[2] in (1, 3):      # OpVariable Input/Output
            sc[ops[1]] = "Input" if ops[2] == 1 else "Output"
        i += 4 * n
    out = {"Input": [], "Output": []}
    for v, s in sc.items():
        if v in loc:
            out[s].append(loc[v])
    return {k: sorted(v) for k, v in out.items()}


def naga_locations(text: str) -> dict[str, list[int]]:
    """LOC<n> semantics of the entry point's inputs and outputs in naga's HLSL."""
    ins, outs = set(), set()
    for m in re.finditer(r"struct (\w+) \{(.*?)\};", text, re.S):
        locs = {int(x) for x in re.findall(r": LOC(\d+)", m.group(2))}
        (ins if m.group(1).startswith(("VertexInput", "FragmentInput")) else outs).update(locs)
    for m in re.finditer(r"\bmain\((.*?)\)", text, re.S):
        ins.update(int(x) for x in re.findall(r": LOC(\d+)", m.group(1)))
    # fragment outputs are SV_Target<n>: locations too
    for m in re.finditer(r"struct FragmentOutput\w* \{(.*?)\};", text, re.S):
        outs.update(int(x) for x in re.findall(r"SV_Target(\d+)", m.group(1)))
    if not outs:
        outs.update(int(x) for x in re.findall(r"\)\s*:\s*SV_Target(\d+)", text))
    return {"Input": sorted(ins), "Output": sorted(outs)}


def inputs(tmp: Path) -> list[tuple[str, str, str]]:
    """(label, stage, text) of every HLSL file checked: the pack's, then the corpus's."""
    out = []
    for f in sorted((ROOT / "targets" / "hlsl").rglob("*.hlsl")):
        out.append((f"pack: {f.relative_to(ROOT / 'targets' / 'hlsl').as_posix()}", STAGES[Path(f.stem).suffix], f.read_text()))
    env = dict(os.environ, TOONFLECT_CACHE_DIR=str(tmp / "cache"))
    subprocess.run([sys.executable, "-m", "toonflect", "compile", str(ROOT / "tests" / "corpus"), "--out", str(tmp / "corpus"),
                    "--targets", "spirv,hlsl", "--require", "spirv"], cwd=ROOT, env=env, capture_output=True, check=True)
    for f in sorted((tmp / "corpus" / "hlsl").rglob("*.hlsl")):
        out.append((f"corpus: {f.relative_to(tmp / 'corpus' / 'hlsl').as_posix()}", STAGES[Path(f.stem).suffix], f.read_text()))
    return out


def analyse(tmp: Path) -> list[dict]:
    from toonflect import native
    exe = slang_check(tmp)
    files = inputs(tmp)
    reqs = [{"op": "hlsl_to_spirv", "source": text, "stage": {"vertex": "vert", "fragment": "frag", "compute": "comp"}[st],
             "entry": "main", "invert_y": True} for _, st, text in files]
    with native.NativePool() as pool:
        resps = pool.run(reqs)
    rows = []
    for (label, st, text), resp in zip(files, resps):
        src, spv = tmp / "in.hlsl", tmp / "out.spv"
        src.write_text(text)
        spv.unlink(missing_ok=True)
        p = subprocess.run([str(exe), str(src), st, "main", str(spv)], capture_output=True, text=True)
        row = {"file": label, "rewrites": resp.get("rewrites") or [], "glslang_ok": bool(resp.get("ok"))}
        if p.returncode == 0:
            words = strip_source(spv.read_bytes())
            (tmp / "val.spv").write_bytes(words)
            v = subprocess.run(["spirv-val", "--target-env", "vulkan1.1", str(tmp / "val.spv")], capture_output=True, text=True)
            row["slang"] = "ok" if v.returncode == 0 else "spirv-val: " + (v.stderr or v.stdout).strip().splitlines()[0]
            if "interface_location" in row["rewrites"] and st != "compute":
                row["locations_match"] = spirv_locations(words) == naga_locations(text)
        else:
            m = re.search(r"error\[(E\d+)\]: (.*)", p.stderr)
            row["slang"] = f"{m.group(1)}: {m.group(2).strip()}" if m else (p.stderr.strip().splitlines() or ["failed"])[0]
        rows.append(row)
    return rows


def figure(rows: list[dict]) -> str:
    from toonflect import native
    v = native.versions()
    n_ok = sum(r["slang"] == "ok" for r in rows)
    lines = ["# HLSL as shipped, through Slang (a second HLSL front end, no rewrites)", "",
             "Generated by `bench/hlsl_slang.py`; do not edit, rerun it.",
             f"Tools: slangpy {SLANGPY} (libslang-compiler.so, SPIR-V 1.3 target; toolchain/native/slang/slang_check.cpp), "
             f"glslang {v.get('glslang')}, naga {v.get('naga')}, spirv-val on Slang's SPIR-V without its OpSource.", "",
             f"Files: the pack's shipped `targets/hlsl/**` and the HLSL `toonflect compile` writes for tests/corpus/: "
             f"{len(rows)} files, {n_ok} compiled by Slang as shipped and valid.", "",
             "| rewrite (for glslang) | files that need it | Slang takes them as shipped | what Slang says about the others |",
             "| --- | ---: | ---: | --- |"]
    for rw in REWRITES:
        need = [r for r in rows if rw in r["rewrites"]]
        ok = [r for r in need if r["slang"] == "ok"]
        why = collections.Counter(r["slang"] for r in need if r["slang"] != "ok")
        extra = ""
        if rw == "interface_location":
            checked = [r for r in ok if "locations_match" in r]
            extra = f"; of those compiled, locations equal naga's LOC<n> in {sum(r['locations_match'] for r in checked)} of {len(checked)}"
        lines.append(f"| `{rw}` | {len(need)} | {len(ok)} | "
                     + ("; ".join(f"{n} x {w}" for w, n in why.most_common()) or "-") + extra + " |")
    others = collections.Counter(r["slang"] for r in rows if r["slang"] != "ok" and not r["rewrites"])
    if others:
        lines += ["", "Files glslang took without a rewrite that Slang refuses: "
                  + "; ".join(f"{n} x {w}" for w, n in others.most_common()) + "."]
    lines += ["", "## Every file", "", "| file | glslang rewrites | Slang |", "| --- | --- | --- |"]
    for r in rows:
        loc = "" if "locations_match" not in r else (" (locations = LOC<n>)" if r["locations_match"] else " (locations differ from LOC<n>)")
        lines.append(f"| `{r['file']}` | {', '.join(r['rewrites']) or '-'} | {r['slang'].replace('|', '/')}{loc} |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true")
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as d:
        text = figure(analyse(Path(d)))
    if a.check:
        if not FIGURE.exists() or FIGURE.read_text() != text:
            print(f"stale: {FIGURE.relative_to(ROOT)} (run .venv/bin/python bench/hlsl_slang.py)")
            return 1
        return 0
    FIGURE.write_text(text)
    print(f"wrote {FIGURE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
