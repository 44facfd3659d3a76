"""Include resolution: a canonical stage file plus its includes, flattened to one text.

Contract
- `#include "name"` (or <name>) is searched in the including file's folder, then in each
  include directory, in order. The resolved file must lie inside one of those roots (the
  top-level file's folder or an include directory); anything else is refused.
- Each file is included at most once per stage (as if every include had `#pragma once`);
  including a file that is still being included is an include cycle and an error.
- The output keeps every line's origin with `#line N "path"` directives
  (GL_GOOGLE_cpp_style_line_directive), so glslang reports errors at the canonical file and
  line. Defines are inserted right after `#version`, in sorted order.
- The flattened text is what the cache key covers: an edit to an include changes exactly the
  stages that include it.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from .errors import Diagnostic, UsageError, CompileError
from .paths import display

_INCLUDE = re.compile(r'^\s*#\s*include\s*(?:"([^"]*)"|<([^>]*)>)\s*(?://.*)?$')
_VERSION = re.compile(r"^\s*#\s*version\b")
_DEFINE_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


@dataclass
class Flattened:
    text: str
    files: list[Path] = field(default_factory=list)   # the top file, then its include closure in order


def parse_define(spec: str) -> tuple[str, str]:
    """`NAME` or `NAME=VALUE` from the command line."""
    name, _, value = spec.partition("=")
    if not _DEFINE_NAME.match(name):
        raise UsageError(f"-D {spec}: '{name}' is not a valid macro name")
    return name, value if value else "1"


def flatten(path: Path, include_dirs: list[Path], defines: dict[str, str]) -> Flattened:
    path = Path(path).resolve()
    roots = [path.parent] + [Path(d).resolve() for d in include_dirs]
    out: list[str] = []
    files: list[Path] = []
    stack: list[Path] = []

    def emit_file(file: Path, top: bool) -> None:
        stack.append(file)
        files.append(file)
        name = display(file)
        try:
            lines = file.read_text(encoding="utf-8").splitlines()
        except UnicodeDecodeError as e:
            raise CompileError(diagnostics=[Diagnostic(name, None, None, f"not UTF-8 text ({e.reason})")])
        seen_version = False
        for lineno, line in enumerate(lines, 1):
            if _VERSION.match(line):
                if not top:
                    raise CompileError(diagnostics=[Diagnostic(
                        name, lineno, None, "#version in an included file (only the stage file has one)")])
                if seen_version:
                    raise CompileError(diagnostics=[Diagnostic(name, lineno, None, "second #version")])
                seen_version = True
                out.append(line)
                out.append("#extension GL_GOOGLE_cpp_style_line_directive : require")
                for key in sorted(defines):
                    out.append(f"#define {key} {defines[key]}")
                out.append(f'#line {lineno + 1} "{name}"')
                continue
            m = _INCLUDE.match(line)
            if not m:
                out.append(line)
                continue
            target = m.group(1) if m.group(1) is not None else m.group(2)
            resolved = _resolve(target, file, include_dirs, roots, name, lineno, line)
            if resolved in stack:
                chain = " -> ".join(display(p) for p in stack[stack.index(resolved):] + [resolved])
                raise CompileError(diagnostics=[Diagnostic(
                    name, lineno, line.index("#") + 1, f"include cycle: {chain}")])
            if resolved in files:
                out.append("")       # already included: once per stage
                continue
            out.append(f'#line 1 "{display(resolved)}"')
            emit_file(resolved, top=False)
            out.append(f'#line {lineno + 1} "{name}"')
        if top and not seen_version:
            raise CompileError(diagnostics=[Diagnostic(name, 1, None, "missing #version (canonical sources are '#version 450')")])
        stack.pop()

    if not path.is_file():
        raise UsageError(f"{display(path)}: no such file")
    emit_file(path, top=True)
    return Flattened("\n".join(out) + "\n", files)


def _resolve(target: str, file: Path, include_dirs: list[Path], roots: list[Path],
             name: str, lineno: int, line: str) -> Path:
    col = line.index(target) + 1 if target in line else None
    candidates = [file.parent / target] + [Path(d) / target for d in include_dirs]
    for cand in candidates:
        cand = cand.resolve()
        if cand.is_file():
            if not any(cand.is_relative_to(r) for r in roots):
                raise CompileError(diagnostics=[Diagnostic(
                    name, lineno, col,
                    f"include '{target}' resolves to {display(cand)}, outside the include directories "
                    f"({', '.join(display(r) for r in roots)}); refused")])
            return cand
    searched = ", ".join(display(Path(c).parent) for c in candidates)
    raise CompileError(diagnostics=[Diagnostic(name, lineno, col, f"cannot find include '{target}' (searched {searched})")])
