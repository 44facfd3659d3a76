"""Errors that reach users: one clear line each, never a traceback.

`UsageError` (exit 2) is bad input to a command, a malformed recipe or scene, or a missing
tool, or an environment or file-system problem (an output folder or file that cannot be
written, a name the file system refuses: the path and the system's reason); `CompileError`
(exit 1) is a shader that does not compile or validate. Both carry diagnostics already
formatted as `path:line[:col]: error: message`. `warn` prints one `toonflect: warning:` line
on stderr (each distinct message once per process), for problems a run survives (a cache
that cannot be used, an interrupted earlier write it heals).
"""
from __future__ import annotations

import sys
from dataclasses import dataclass

_warned: set[str] = set()


def warn(message: str) -> None:
    if message not in _warned:
        _warned.add(message)
        print(f"toonflect: warning: {message}", file=sys.stderr, flush=True)


def shown(path) -> str:
    """A path for a message: bytes that are not UTF-8 escaped as \\xNN."""
    import os
    return os.fsencode(os.fspath(path)).decode("utf-8", "backslashreplace")


def os_error_line(e: OSError) -> str:
    """An OSError nobody expected as one line: the path(s) the system named and its reason."""
    where = ": ".join(shown(f) for f in (e.filename, e.filename2) if f not in (None, ""))
    return f"toonflect: error: {where + ': ' if where else ''}{e.strerror or e}"


@dataclass(frozen=True)
class Diagnostic:
    path: str
    line: int | None
    col: int | None
    message: str
    severity: str = "error"

    def __str__(self) -> str:
        where = self.path
        if self.line is not None:
            where += f":{self.line}"
            if self.col is not None:
                where += f":{self.col}"
        return f"{where}: {self.severity}: {self.message}"


class ToonflectError(Exception):
    exit_code = 2

    def __init__(self, message: str | None = None, diagnostics: list[Diagnostic] | None = None):
        self.diagnostics = list(diagnostics or [])
        super().__init__(message or "\n".join(str(d) for d in self.diagnostics))


class UsageError(ToonflectError):
    """Bad command-line input, malformed recipe/scene/target file, missing tool (exit 2)."""
    exit_code = 2


class CompileError(ToonflectError):
    """A shader failed to compile or validate (exit 1)."""
    exit_code = 1
