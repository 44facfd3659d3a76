"""glslang's info log, turned into `path:line:col: error: message` diagnostics.

glslang 12 prints `ERROR: <file>:<line>: '<token>' : <message>`, with the file taken from
the `#line` directives the include flattener writes, so lines are already those of the
canonical file (through includes). glslang 12 has no column output; where the token it names
occurs on that source line, its first occurrence gives the column.
"""
from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

from .errors import Diagnostic
from .paths import ROOT

_LINE = re.compile(r"^(ERROR|WARNING): (.+?):(\d+): (.*)$")
_TOKEN = re.compile(r"^'(.*?)' : (.*)$")
_OTHER = re.compile(r"^(ERROR|WARNING): (.*)$")
_NOISE = ("compilation terminated", "compilation errors.  No code generated", "No code generated")


@lru_cache(maxsize=256)
def _source_lines(path: str) -> tuple[str, ...]:
    p = Path(path)
    if not p.is_absolute():
        p = ROOT / p if (ROOT / p).exists() else Path.cwd() / p
    try:
        return tuple(p.read_text(encoding="utf-8-sig").splitlines())    # as preprocess reads it
    except OSError:
        return ()


def from_glslang(log: str, default_path: str) -> list[Diagnostic]:
    out: list[Diagnostic] = []
    for raw in log.splitlines():
        raw = raw.rstrip()
        m = _LINE.match(raw)
        if m:
            sev, path, line, rest = m.group(1), m.group(2), int(m.group(3)), m.group(4).strip()
            tm = _TOKEN.match(rest)
            col = None
            if tm:
                token, msg = tm.group(1), tm.group(2).strip()
                if any(n in msg for n in _NOISE) and not token:
                    continue
                text = f"{msg} '{token}'" if token else msg
                lines = _source_lines(path)
                if token and 0 < line <= len(lines) and token in lines[line - 1]:
                    col = lines[line - 1].index(token) + 1
            else:
                text = rest
            out.append(Diagnostic(path, line, col, text, "error" if sev == "ERROR" else "warning"))
            continue
        m = _OTHER.match(raw)
        if m and not any(n in m.group(2) for n in _NOISE):
            out.append(Diagnostic(default_path, None, None, m.group(2).strip(),
                                  "error" if m.group(1) == "ERROR" else "warning"))
    return out
