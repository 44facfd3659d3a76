"""Shared test fixtures: run the real `toonflect` command, one freshly built pack, and a
benchmark module of bench/ imported by name (`import_bench`)."""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def toonflect(*args, cwd=ROOT, env=None, check=None, timeout=600):
    """Run `python -m toonflect ARGS`; returns CompletedProcess (text). `check` = expected rc."""
    e = dict(os.environ)
    e.update(env or {})
    p = subprocess.run([sys.executable, "-m", "toonflect", *map(str, args)], cwd=cwd, env=e,
                       capture_output=True, text=True, timeout=timeout)
    if check is not None:
        assert p.returncode == check, f"rc {p.returncode} != {check}\nstdout:\n{p.stdout}\nstderr:\n{p.stderr}"
    assert "Traceback" not in p.stderr, p.stderr
    return p


@pytest.fixture(scope="session")
def built_pack(tmp_path_factory):
    """The whole pack built from the repository's sources into a temporary folder, with its
    own cold cache. Returns (pack_dir, report dict, manifest dict)."""
    d = tmp_path_factory.mktemp("pack")
    p = toonflect("build", "--out", d / "pack", "--json", env={"TOONFLECT_CACHE_DIR": str(d / "cache")}, check=0)
    report = json.loads(p.stdout.strip().splitlines()[-1])
    manifest = json.loads((d / "pack" / "manifest.json").read_text())
    return d / "pack", report, manifest


@pytest.fixture
def shader_tree(tmp_path):
    """A private copy of shaders/ and include/ to edit."""
    shutil.copytree(ROOT / "shaders", tmp_path / "shaders")
    shutil.copytree(ROOT / "include", tmp_path / "include")
    return tmp_path


def import_bench(name: str):
    """The module bench/<name>.py (bench/ is on sys.path while it imports, as when a bench runs)."""
    import importlib
    sys.path.insert(0, str(ROOT / "bench"))
    try:
        return importlib.import_module(name)
    finally:
        sys.path.remove(str(ROOT / "bench"))
