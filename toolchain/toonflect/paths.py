"""Where things live: the repository root and its well-known folders; `display`, how a path
is shown in messages."""
from __future__ import annotations

import os
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SHADERS = ROOT / "shaders"
INCLUDE = ROOT / "include"
TARGETS = ROOT / "targets"
BUILD = ROOT / "build"
SCENES = ROOT / "harness" / "scenes"
GOLDEN = ROOT / "tests" / "golden"


def cache_dir() -> Path:
    """The content-addressed cache: $TOONFLECT_CACHE_DIR or build/cache."""
    env = os.environ.get("TOONFLECT_CACHE_DIR")
    return Path(env).resolve() if env else BUILD / "cache"


def display(path: Path) -> str:
    """A path as users see it in messages: relative to the repository when inside it. Never
    fails: a path that cannot be resolved (a symbolic link loop, a name too long) is shown
    as given, made absolute."""
    try:
        path = Path(path).resolve()
    except (OSError, RuntimeError):          # RuntimeError: Python 3.11's symlink loop
        path = Path(os.path.abspath(path))
    try:
        return path.relative_to(ROOT).as_posix()
    except ValueError:
        try:
            return path.relative_to(Path.cwd()).as_posix()
        except ValueError:
            return path.as_posix()
