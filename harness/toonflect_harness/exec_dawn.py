"""The `dawn-wgsl` executor: runs a FrameScript on WebGPU through Dawn (npm `webgpu`, Node).

The work is done by `harness/dawn/exec_dawn.mjs` (one Node process per `execute`); this module
runs it, reads its `frame_<i>.rgba` files and `result.json` back, and turns its one-line
failure message into an `ExecutorError`. See the comment at the top of exec_dawn.mjs for the
backends and the WebGPU compatibility-mode limits that apply on Mesa GLES.

`device` selects Dawn's backend: None or "opengles" (the default: featureLevel
"compatibility", the only Dawn adapter on lavapipe/llvmpipe machines), "vulkan" (core, a real
GPU's driver), optionally followed by ":NAME" to pick an adapter by name ("vulkan:NVIDIA");
any other string is an adapter name on the opengles backend ("llvmpipe"). Environment: TOONFLECT_NODE (node binary), TOONFLECT_DAWN_TIMEOUT (seconds,
default 300), TOONFLECT_DAWN_TRACE=1 (JavaScript stack traces on failure).

`validation=True` submits each pass on its own inside its own error scope (errors name the
exact pass) and adds Dawn's own warnings (its stderr "Warning:" lines) to
`validation_messages`. WebGPU's validation itself is always on in Dawn: any validation error
fails the run.
"""
from __future__ import annotations

import functools
import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from .result import ExecutorError, Result

NAME = "dawn-wgsl"
DAWN_DIR = Path(__file__).resolve().parent.parent / "dawn"
SCRIPT = DAWN_DIR / "exec_dawn.mjs"
WEBGPU_PACKAGE = DAWN_DIR / "node_modules" / "webgpu" / "package.json"
ERROR_PREFIX = "exec_dawn: "
SETUP_HINT = "run `make setup` or `npm ci --prefix harness/dawn`"


def _node() -> str | None:
    return os.environ.get("TOONFLECT_NODE") or shutil.which("node")


BACKENDS = ("opengles", "opengl", "vulkan", "null")


def _backend_args(device: str | None) -> list[str]:
    """None -> opengles; "vulkan" -> that backend; "vulkan:NVIDIA" -> backend + adapter name;
    anything else ("llvmpipe") -> an adapter name on the default opengles backend."""
    if not device:
        return ["--backend=opengles"]
    backend, sep, adapter = device.partition(":")
    if backend.lower() not in BACKENDS:
        backend, adapter = "opengles", device
    args = [f"--backend={backend.lower()}"]
    if adapter:
        args.append(f"--adapter={adapter}")
    return args


def _env() -> dict[str, str]:
    env = dict(os.environ)
    env.setdefault("EGL_PLATFORM", "surfaceless")
    return env


def _error_line(stderr: str, returncode: int) -> str:
    """exec_dawn.mjs's own message (Dawn prints "Warning: ..." lines of its own around it);
    for a process that died without one (a crash inside Dawn), the exit status and its last
    stderr line."""
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    ours = [line[len(ERROR_PREFIX):] for line in lines if line.startswith(ERROR_PREFIX)]
    if ours:
        return ours[-1]
    how = f"signal {-returncode}" if returncode < 0 else f"exit code {returncode}"
    last = f": {lines[-1]}" if lines else ""
    return (f"node {SCRIPT.name} died ({how}) without a message{last} "
            "(TOONFLECT_DAWN_TRACE=1 shows the step it reached)")


# Device set-up notices that say nothing about the script (Dawn lowers a limit it was asked
# for in full, because exec_dawn.mjs requests all of the adapter's limits).
_SETUP_NOTICES = ("artificially reduced",)


def _dawn_warnings(stderr: str) -> list[str]:
    return [f"dawn: {line.strip()}" for line in stderr.splitlines()
            if line.strip().startswith("Warning:") and not any(n in line for n in _SETUP_NOTICES)]


@functools.lru_cache(maxsize=None)
def _probe(device: str | None) -> tuple[bool, str]:
    node = _node()
    if not node:
        return False, "node (Node.js 18+) is not on PATH"
    if not WEBGPU_PACKAGE.is_file():
        return False, f"npm package webgpu is not installed in {DAWN_DIR}: {SETUP_HINT}"
    try:
        proc = subprocess.run([node, str(SCRIPT), "--probe", *_backend_args(device)],
                              capture_output=True, text=True, timeout=60, env=_env())
    except (OSError, subprocess.TimeoutExpired) as e:
        return False, f"node {SCRIPT.name} --probe failed: {e}"
    if proc.returncode != 0:
        return False, f"no Dawn adapter: {_error_line(proc.stderr, proc.returncode)}"
    try:
        info = json.loads(proc.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        return False, f"node {SCRIPT.name} --probe printed no JSON: {proc.stdout[:200]!r}"
    return True, info.get("device", "")


def available(device: str | None = None) -> tuple[bool, str]:
    """(True, adapter name) when node, the webgpu package and a Dawn adapter are there."""
    return _probe(device)


def execute(script_dir: Path, *, device: str | None = None, validation: bool = False) -> Result:
    script_dir = Path(script_dir)
    node = _node()
    if not node:
        raise ExecutorError(f"{NAME}: node (Node.js 18+) is not on PATH")
    if not WEBGPU_PACKAGE.is_file():
        raise ExecutorError(f"{NAME}: npm package webgpu is not installed in {DAWN_DIR}: {SETUP_HINT}")
    timeout = float(os.environ.get("TOONFLECT_DAWN_TIMEOUT", "300"))
    with tempfile.TemporaryDirectory(prefix="toonflect-dawn-") as tmp:
        out = Path(tmp)
        cmd = [node, str(SCRIPT), str(script_dir), str(out), *_backend_args(device)]
        if validation:
            cmd.append("--validation")
        try:
            proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=_env())
        except subprocess.TimeoutExpired:
            raise ExecutorError(f"{NAME}: {script_dir}: node {SCRIPT.name} ran past {timeout:.0f} s") from None
        except OSError as e:
            raise ExecutorError(f"{NAME}: cannot run {node}: {e}") from None
        if proc.returncode != 0:
            raise ExecutorError(f"{NAME}: {_error_line(proc.stderr, proc.returncode)}")
        try:
            res = json.loads((out / "result.json").read_text())
            frame = json.loads((script_dir / "frame.json").read_text())
            w, h = int(frame["width"]), int(frame["height"])
            images = []
            for i in range(len(res["timings"]["frames"])):
                raw = np.fromfile(out / f"frame_{i}.rgba", dtype=np.uint8)
                if raw.size != w * h * 4:
                    raise ExecutorError(f"{NAME}: frame_{i}.rgba has {raw.size} bytes, expected {w * h * 4}")
                images.append(raw.reshape(h, w, 4))
        except (OSError, ValueError, KeyError) as e:
            raise ExecutorError(f"{NAME}: cannot read the output of {SCRIPT.name}: {e}") from None
    messages = list(res.get("validation_messages", []))
    if validation:
        messages += _dawn_warnings(proc.stderr)
    return Result(images=images, timings=res["timings"], device=res.get("device", ""),
                  validation_messages=messages)
