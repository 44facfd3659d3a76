"""HLSL as shipped through a second front end (Slang, pip slangpy 0.43.1), no rewrites:
docs/figures/compile-hlsl-slang.md is current (bench/hlsl_slang.py --check), and what it
says about the six glslang rewrites holds: naga's sampler heap is refused by Slang too,
and Slang, like glslang, numbers HLSL stage inputs in declaration order, not by LOC<n>."""
from __future__ import annotations

import importlib.util
import re
import shutil
import subprocess
import sys

import pytest

from conftest import ROOT

pytestmark = pytest.mark.skipif(importlib.util.find_spec("slangpy") is None or shutil.which("g++") is None,
                                reason="needs slangpy==0.43.1 (pip install -e '.[test]') and g++")
FIGURE = ROOT / "docs" / "figures" / "compile-hlsl-slang.md"


def test_the_figure_is_current():
    p = subprocess.run([sys.executable, str(ROOT / "bench" / "hlsl_slang.py"), "--check"], cwd=ROOT,
                       capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stdout + p.stderr


def test_what_the_rewrites_hide():
    text = FIGURE.read_text()
    row = {m.group(1): m.groups()[1:] for m in re.finditer(r"^\| `(\w+)` \| (\d+) \| (\d+) \| (.*) \|$", text, re.M)}
    need, ok, why = row["sampler_heap"]
    assert int(need) > 0 and int(ok) == 0 and "E31226" in why          # the shipped text is refused too
    for rw in ("push_constant", "storage_image_format", "array_zero_value", "static_call_init"):
        assert int(row[rw][1]) > 0, rw                                  # glslang-only: Slang takes some as shipped
    m = re.search(r"locations equal naga's LOC<n> in (\d+) of (\d+)", row["interface_location"][2])
    assert m and int(m.group(1)) < int(m.group(2))                     # some differ: declaration order wins
    assert "| `pack: transparent/transparent.vert.hlsl` | static_call_init, interface_location | ok (locations differ from LOC<n>) |" in text
