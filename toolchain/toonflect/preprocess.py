"""Include resolution: a canonical stage file plus its includes, flattened to one text.

Contract
- `#include "name"` (or <name>) is searched in the including file's folder, then in each
  include directory, in order. The resolved file must lie inside one of those roots (the
  top-level file's folder or an include directory); anything else is refused.
- Each file is included at most once per stage (as if every include had `#pragma once`);
  including a file that is still being included is an include cycle and an error.
- The output keeps every line's origin with `#line N "path"` directives
  (GL_GOOGLE_cpp_style_line_directive), so glslang reports errors at the canonical file and
  line. Defines are inserted right after `#version`, in sorted order, one line each: a name
  or value that would not stay on its line (a line break, NUL, a leading `#`, a trailing
  backslash, an open `/*`) is a UsageError naming the flag (`check_define`).
- A UTF-8 byte order mark at the start of a file is dropped (editors write one; it is not
  part of the text), so it never reads as "missing #version" and columns stay right.
- An `#include` inside a region that `#if`/`#ifdef`/`#ifndef`/`#elif`/`#else` make inactive
  (given the -D defines and the `#define`/`#undef` lines met so far) is not resolved: it
  becomes an empty line. A condition this module cannot evaluate (a function-like macro, an
  unknown operator) counts as active, so its includes are resolved as before.
- A file that cannot be read, or an include that the file system cannot resolve (a
  symbolic link loop, a name too long), is a UsageError (exit 2) at the include line,
  naming the path and the reason: the file system's state, not the shader's text.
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
    """`NAME` or `NAME=VALUE` from the command line (checked by `check_define`)."""
    name, _, value = spec.partition("=")
    value = value if value else "1"
    check_define(name, value, f"-D {_escaped(spec)}")
    return name, value


def _escaped(text: str) -> str:
    return "'" + text.encode("unicode_escape", "backslashreplace").decode("ascii").replace("'", "\\'") + "'"


def check_define(name: str, value: str, where: str) -> None:
    """A define becomes the one line `#define NAME VALUE` after `#version`: a UsageError
    (naming `where`) for a name that is not an identifier, or a value that would not stay
    on that line or would hide the lines after it: a line break or NUL, a `#` starting it,
    a trailing backslash (a line continuation), an unterminated `/*` comment."""
    if not _DEFINE_NAME.fullmatch(name):
        raise UsageError(f"{where}: {_escaped(name)} is not a valid macro name")
    why = None
    if any(c in value for c in "\n\r\v\f\x85\u2028\u2029"):
        why = "contains a line break (a define is one line)"
    elif "\0" in value:
        why = "contains a NUL character"
    elif value.lstrip().startswith("#"):
        why = "starts with '#' (a directive cannot be a define's value)"
    elif value.endswith("\\"):
        why = "ends with a backslash (it would continue onto the next line)"
    elif value.rfind("/*") > value.rfind("*/"):
        why = "opens a /* comment it does not close"
    if why:
        raise UsageError(f"{where}: the value {why}")


_DIRECTIVE = re.compile(r"^\s*#\s*(\w+)\s*(.*?)\s*(?://.*)?$")
_IDENT = re.compile(r"\b[A-Za-z_]\w*")        # not the x of 0x10 or the u of 1u
_DEFINED = re.compile(r"\bdefined\s*(?:\(\s*([A-Za-z_]\w*)\s*\)|([A-Za-z_]\w*))")


class _Unknown(Exception):
    pass


_MAX_EXPR = 4096          # characters of an #if expression this module evaluates


def _eval_int(expr: str) -> int:
    """A C preprocessor constant expression of integers (identifiers already replaced), in
    64-bit arithmetic as glslang's preprocessor does it (results wrap; a shift by 64 or more,
    a very long or very deep expression is _Unknown: counted as active, glslang decides)."""
    import ast
    if len(expr) > _MAX_EXPR:
        raise _Unknown(expr)
    e = re.sub(r"\b(0[xX][0-9a-fA-F]+|\d+)[uUlL]*\b", r"\1", expr)
    e = e.replace("&&", " and ").replace("||", " or ")
    e = re.sub(r"!(?!=)", " not ", e)
    try:
        tree = ast.parse(e.strip(), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError):     # ValueError: a NUL byte
        raise _Unknown(expr) from None
    def shift(a, b, left):
        if not 0 <= b < 64:
            raise _Unknown(expr)
        return a << b if left else a >> b
    ops = {ast.Add: lambda a, b: a + b, ast.Sub: lambda a, b: a - b, ast.Mult: lambda a, b: a * b,
           ast.FloorDiv: lambda a, b: int(a / b), ast.Div: lambda a, b: int(a / b), ast.Mod: lambda a, b: a % b,
           ast.LShift: lambda a, b: shift(a, b, True), ast.RShift: lambda a, b: shift(a, b, False),
           ast.BitAnd: lambda a, b: a & b,
           ast.BitOr: lambda a, b: a | b, ast.BitXor: lambda a, b: a ^ b}
    cmps = {ast.Eq: lambda a, b: a == b, ast.NotEq: lambda a, b: a != b, ast.Lt: lambda a, b: a < b,
            ast.LtE: lambda a, b: a <= b, ast.Gt: lambda a, b: a > b, ast.GtE: lambda a, b: a >= b}

    def ev(n):
        if isinstance(n, ast.Constant) and isinstance(n.value, int):
            return _wrap(n.value)
        if isinstance(n, ast.BoolOp):
            vals = [ev(v) for v in n.values]
            return int(all(vals)) if isinstance(n.op, ast.And) else int(any(vals))
        if isinstance(n, ast.UnaryOp):
            v = ev(n.operand)
            return {ast.Not: lambda: int(not v), ast.USub: lambda: -v, ast.UAdd: lambda: v, ast.Invert: lambda: ~v}[type(n.op)]()
        if isinstance(n, ast.BinOp) and type(n.op) in ops:
            return _wrap(ops[type(n.op)](ev(n.left), ev(n.right)))
        if isinstance(n, ast.Compare):
            left, res = ev(n.left), True
            for op_, c in zip(n.ops, n.comparators):
                right = ev(c)
                res = res and cmps[type(op_)](left, right)
                left = right
            return int(res)
        if isinstance(n, ast.IfExp):
            return ev(n.body) if ev(n.test) else ev(n.orelse)
        raise _Unknown(expr)
    try:
        return ev(tree.body)
    except (ZeroDivisionError, KeyError, TypeError, ValueError, RecursionError, OverflowError):
        raise _Unknown(expr) from None


def _wrap(v: int) -> int:
    """v as a signed 64-bit integer."""
    v &= (1 << 64) - 1
    return v - (1 << 64) if v >> 63 else v


class _Conditions:
    """Which lines are active, for deciding whether an #include is resolved."""

    def __init__(self):
        self.macros: dict[str, str | None] = {}     # None: function-like (cannot evaluate)
        self.stack: list[list] = []                 # [parent_active, active, taken, unknown]

    @property
    def active(self) -> bool:
        return not self.stack or self.stack[-1][1]

    def define(self, name: str, value: str) -> None:
        self.macros[name] = value

    def _value(self, expr: str) -> int | None:
        try:
            e = _DEFINED.sub(lambda m: "1" if (m.group(1) or m.group(2)) in self.macros else "0", expr)
            for _ in range(16):
                def sub(m):
                    name = m.group(0)
                    if name not in self.macros:
                        return "0"
                    if self.macros[name] is None:
                        raise _Unknown(name)
                    return f"({self.macros[name] or '0'})"
                new = _IDENT.sub(sub, e)
                if new == e:
                    break
                if len(new) > _MAX_EXPR:     # a macro that grows as it expands (#define A A+A)
                    raise _Unknown(expr)
                e = new
            return _eval_int(e)
        except _Unknown:
            return None

    def line(self, text: str) -> None:
        m = _DIRECTIVE.match(text)
        if not m:
            return
        d, rest = m.group(1), m.group(2)
        if d in ("if", "ifdef", "ifndef"):
            if d == "if":
                v = self._value(rest)
            else:
                name = rest.split()[0] if rest.split() else ""
                v = int((name in self.macros) == (d == "ifdef"))
            unknown = v is None
            on = self.active and (unknown or bool(v))
            self.stack.append([self.active, on, on and not unknown, unknown])
        elif d == "elif" and self.stack:
            f = self.stack[-1]
            v = self._value(rest)
            if f[2] and not f[3]:
                f[1] = False
            else:
                f[3] = f[3] or v is None
                f[1] = f[0] and (v is None or bool(v))
                f[2] = f[2] or (f[1] and v is not None)
        elif d == "else" and self.stack:
            f = self.stack[-1]
            f[1] = f[0] and (f[3] or not f[2])
            f[2] = True
        elif d == "endif" and self.stack:
            self.stack.pop()
        elif d == "define" and self.active:
            mm = re.match(r"([A-Za-z_]\w*)(\()?\s*(.*)$", rest)
            if mm:
                self.macros[mm.group(1)] = None if mm.group(2) else mm.group(3)
        elif d == "undef" and self.active:
            self.macros.pop(rest.split()[0] if rest.split() else "", None)


def flatten(path: Path, include_dirs: list[Path], defines: dict[str, str], root: Path | None = None,
            prelude: str = "") -> Flattened:
    path = Path(path).resolve()
    roots = [path.parent] + [Path(d).resolve() for d in include_dirs] + ([Path(root).resolve()] if root else [])
    out: list[str] = []
    files: list[Path] = []
    stack: list[Path] = []
    cond = _Conditions()

    def emit_file(file: Path, top: bool) -> None:
        stack.append(file)
        files.append(file)
        name = display(file)
        try:
            text = file.read_text(encoding="utf-8")
            lines = text.removeprefix("\ufeff").splitlines()     # a UTF-8 BOM is not text
        except UnicodeDecodeError as e:
            raise CompileError(diagnostics=[Diagnostic(name, None, None, f"not UTF-8 text ({e.reason})")])
        except OSError as e:
            raise UsageError(f"{name}: cannot read: {e.strerror or e}") from None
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
                    cond.define(key, defines[key])
                if prelude:
                    out.append(prelude.rstrip("\n"))
                out.append(f'#line {lineno + 1} "{name}"')
                continue
            m = _INCLUDE.match(line)
            if not m:
                cond.line(line)
                out.append(line)
                continue
            if not cond.active:
                out.append("")       # inside an inactive #if: not resolved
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
    for key in sorted(defines):
        check_define(key, defines[key], f"define {key}")
    emit_file(path, top=True)
    return Flattened("\n".join(out) + "\n", files)


def _resolve(target: str, file: Path, include_dirs: list[Path], roots: list[Path],
             name: str, lineno: int, line: str) -> Path:
    col = line.index(target) + 1 if target in line else None
    if "\0" in target or not target.strip():
        raise CompileError(diagnostics=[Diagnostic(
            name, lineno, col, f"include name {target!r} is not a file name"
                               + (" (it contains a NUL character)" if "\0" in target else ""))])
    candidates = [file.parent / target] + [Path(d) / target for d in include_dirs]
    for cand in candidates:
        try:
            cand = cand.resolve()
            found = cand.is_file()
        except RuntimeError:                 # Python 3.11's resolve() on a symbolic link loop
            raise UsageError(diagnostics=[Diagnostic(
                name, lineno, col, f"include '{target}': {display(cand)}: symbolic link loop")]) from None
        except OSError as e:                 # a name too long, a loop met by stat
            raise UsageError(diagnostics=[Diagnostic(
                name, lineno, col, f"include '{target}': {display(cand)}: {e.strerror or e}")]) from None
        if found:
            if not any(cand.is_relative_to(r) for r in roots):
                raise CompileError(diagnostics=[Diagnostic(
                    name, lineno, col,
                    f"include '{target}' resolves to {display(cand)}, outside the include directories "
                    f"({', '.join(display(r) for r in roots)}); refused")])
            return cand
    searched = ", ".join(display(Path(c).parent) for c in candidates)
    raise CompileError(diagnostics=[Diagnostic(name, lineno, col, f"cannot find include '{target}' (searched {searched})")])
