"""Reading a FrameScript (docs/framescript.md): the parts every Python executor shares.

`load` reads and version-checks frame.json; `blob` reads a data file (paths relative to
the script folder, or absolute); `module_text` finds a shader module's entry for one
target and reads its text. Errors are ExecutorError, prefixed with the runtime's name.
"""
from __future__ import annotations

import json
from pathlib import Path

from .result import ExecutorError


def load(script_dir: Path, who: str) -> dict:
    path = Path(script_dir) / "frame.json"
    try:
        fs = json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise ExecutorError(f"{who}: cannot read {path}: {e}") from e
    if not isinstance(fs, dict) or fs.get("version") != 1:
        raise ExecutorError(f"{who}: FrameScript version {fs.get('version') if isinstance(fs, dict) else None!r} is not 1")
    return fs


def resolve(script_dir: Path, rel: str) -> Path:
    p = Path(rel)
    return p if p.is_absolute() else Path(script_dir) / p


def blob(script_dir: Path, rel: str, who: str) -> bytes:
    p = resolve(script_dir, rel)
    try:
        return p.read_bytes()
    except OSError as e:
        raise ExecutorError(f"{who}: cannot read blob {p}: {e}") from e


def module_text(fs: dict, script_dir: Path, key: str, target: str, who: str):
    """(module, its `target` entry, path, text) of shader module `key`."""
    mods = fs.get("shader_modules", {})
    if key not in mods:
        raise ExecutorError(f"{who}: unknown shader module {key!r}")
    m = mods[key]
    entry = m.get(target)
    if not entry:
        raise ExecutorError(f"{who}: shader module {key!r} has no {target!r} entry")
    path = resolve(script_dir, entry["path"])
    try:
        return m, entry, path, path.read_text()
    except OSError as e:
        raise ExecutorError(f"{who}: cannot read shader {path}: {e}") from e
