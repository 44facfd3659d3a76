"""Helpers the render benchmarks share: the import path, statistics, and what a figure
records about the machine and the tools.

    from _common import ROOT, med           # (bench/ is on sys.path when a bench runs)
"""
from __future__ import annotations

import importlib.metadata
import os
import platform
import shlex
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
for _p in (ROOT / "harness", ROOT / "toolchain"):
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))


def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else None


def spread(xs) -> dict | None:
    """{"min", "median", "max"} of the values that are not None (None when there are none)."""
    xs = [x for x in xs if x is not None]
    return {"min": min(xs), "median": statistics.median(xs), "max": max(xs)} if xs else None


def machine() -> dict:
    """Cores and CPU model (from /proc/cpuinfo)."""
    model = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cores": os.cpu_count(), "cpu": model}


def _dpkg_version(pkg: str) -> str | None:
    try:
        p = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True, text=True, timeout=10)
    except (OSError, subprocess.TimeoutExpired):
        return None
    return (p.stdout.strip() or None) if p.returncode == 0 else None


def tool_versions(devices: dict | None = None) -> dict:
    """Versions of what renders and measures: the devices the executors reported (runtime ->
    device string), Mesa, the compilers the pack was built with (toonflect-native), Python
    and the Python packages the harness measures with."""
    out = {f"device {rt}": d for rt, d in (devices or {}).items()}
    mesa = _dpkg_version("mesa-vulkan-drivers")
    if mesa:
        out["Mesa (mesa-vulkan-drivers)"] = mesa
    try:
        from toonflect import native
        v = native.versions()
        out.update({"glslang": v.get("glslang"), "SPIRV-Tools": (v.get("spirv_tools") or "").removeprefix("SPIRV-Tools "), "naga": v.get("naga")})
    except Exception as e:           # a missing native binary is a line in the figure, not a crash
        out["toonflect-native"] = f"unavailable: {e}"
    out["Python"] = platform.python_version()
    for pkg in ("numpy", "vulkan", "PyOpenGL", "flip-evaluator", "matplotlib"):
        try:
            out[pkg] = importlib.metadata.version(pkg)
        except importlib.metadata.PackageNotFoundError:
            pass
    return {k: v for k, v in out.items() if v}


def command_line() -> str:
    """How this process was started, relative to the repository root where it can be."""
    def rel(p: str) -> str:
        try:
            return str(Path(p).absolute().relative_to(ROOT))
        except ValueError:
            return p
    exe = rel(sys.executable)
    if exe.startswith(".venv"):
        exe = ".venv/bin/python"
    return shlex.join([exe, rel(sys.argv[0]), *sys.argv[1:]])
