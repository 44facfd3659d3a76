"""Writing a pack or a compile's output folder: atomic as a whole, locked, and healed.

Contract
- A reader never sees a `manifest.json` whose hashes do not match the files beside it.
  The write has two phases:
  1. every file whose bytes change (the manifest and an "incomplete" marker too) is written
     to a temporary file `.<name>.<random>.tmp` beside its destination, and then all are
     made durable at once (`syncfs(2)` of the output's file system; where that is missing,
     an fsync of each: one journal commit instead of one per file). Nothing
     the pack holds is touched yet: an error here (disk full, read-only, a name the file
     system refuses) removes the temporary files and leaves the old pack as it was.
  2. the marker `OUT/.toonflect-incomplete` is renamed into place and the old manifest is
     deleted (both made durable, fsync of the folder), then the files are renamed over the
     old ones and the files the run did not produce are removed, made durable at once the
     same way, then the new manifest is renamed into place and the marker deleted. When only the manifest changes, phase 2 is
     its one rename.
  So a run killed at any point leaves either the old complete pack (with at most stale
  temporary files), or the marker and no manifest (or the marker beside the new, complete
  manifest): `incomplete()` is true, `build --check` reports it, and the next write (build
  or compile) says so and heals it. Stale temporary files of ours are removed at the next
  write.
- A write holds an exclusive `flock` on the output folder itself (no lock file: the
  committed pack gets no extra file); a second writer waits for it and says so on stderr.
  `build --check` reads under a shared lock. The lock goes with the process, however it ends.
- Problems with the folder or its files are `UsageError`s (exit 2), one line naming the path
  and the system's reason, and saying what state the folder is in.
- Fault injection for tests: `TOONFLECT_FAULT_WRITE_STEP=N` ends the process abruptly
  (`os._exit(86)`, as a kill would: no clean-up runs) at the N-th step of the write (each
  temporary file, rename and deletion is a step, from 0).
"""
from __future__ import annotations

import contextlib
import ctypes
import fcntl
import functools
import os
import re
import shutil
import tempfile
from pathlib import Path

from .errors import UsageError, warn
from .paths import display

MARKER = ".toonflect-incomplete"
MANIFEST = "manifest.json"
ALL_TARGETS = ("spirv", "wgsl", "hlsl", "glsl300es", "glsl310es")
_TMP = re.compile(r"^\..+\.[A-Za-z0-9_]{8}\.tmp$")      # tempfile.mkstemp(prefix=".<name>.", suffix=".tmp")
_MARKER_TEXT = (b"An interrupted toonflect build or compile was writing this folder: the files may be a mix of\n"
                b"two runs and there is no manifest. Rerun the same command to finish it.\n")


def reason(e: OSError) -> str:
    return e.strerror or str(e)


def _oserror(path, e: OSError, state: str) -> UsageError:
    """One line: the path (the one the system named, unless that is our temporary file)
    and the system's reason, then the folder's state."""
    where = e.filename if isinstance(e.filename, (str, os.PathLike)) and e.filename else path
    if _TMP.match(Path(where).name):
        where = path
    return UsageError(f"{display(where)}: {reason(e)}{state}")


class _Steps:
    """The write's step counter, for the fault-injection hook."""

    def __init__(self):
        v = os.environ.get("TOONFLECT_FAULT_WRITE_STEP")
        self.fault = int(v) if v not in (None, "") else None
        self.n = 0

    def __call__(self) -> None:
        if self.fault is not None and self.n == self.fault:
            os._exit(86)
        self.n += 1


def out_dir(out: Path) -> Path:
    """`out`, made if missing; a UsageError naming it when it cannot be a folder."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise UsageError(f"{display(out)}: exists and is not a folder")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as e:
        raise UsageError(f"{display(out)}: cannot make the output folder: {reason(e)}") from None
    return out


@contextlib.contextmanager
def locked(out: Path, exclusive: bool = True):
    """flock on the folder `out` (which exists) while the block runs; waits, saying so."""
    try:
        fd = os.open(out, os.O_RDONLY | os.O_DIRECTORY)
    except OSError as e:
        raise UsageError(f"{display(out)}: cannot open the output folder: {reason(e)}") from None
    try:
        mode = fcntl.LOCK_EX if exclusive else fcntl.LOCK_SH
        try:
            fcntl.flock(fd, mode | fcntl.LOCK_NB)
        except BlockingIOError:
            warn(f"waiting for another toonflect run that writes into {display(out)}")
            fcntl.flock(fd, mode)
        yield
    finally:
        os.close(fd)


def incomplete(out: Path) -> bool:
    return (Path(out) / MARKER).exists()


def _fsync_dir(d: Path) -> None:
    fd = os.open(d, os.O_RDONLY | os.O_DIRECTORY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


@functools.lru_cache(maxsize=1)
def _syncfs_call():
    """libc's syncfs, or None where it does not exist."""
    try:
        return ctypes.CDLL(None, use_errno=True).syncfs
    except (OSError, AttributeError):
        return None


def _durable(out: Path, files=(), dirs=()) -> None:
    """`files` and folders `dirs` on disk: one syncfs(2) of `out`'s file system (one journal
    commit for everything written), else an fsync of each file and folder."""
    fn = _syncfs_call()
    if fn is not None:
        fd = os.open(out, os.O_RDONLY | os.O_DIRECTORY)
        try:
            if fn(fd) != 0:
                e = ctypes.get_errno()
                raise OSError(e, os.strerror(e), str(out))
        finally:
            os.close(fd)
        return
    for f in files:
        fd = os.open(f, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    for d in sorted(set(dirs) | {Path(f).parent for f in files}):
        if d.is_dir():
            _fsync_dir(d)


def _temp_beside(path: Path, data: bytes, made: list[Path]) -> Path:
    """`data` in a new temporary file beside `path` (mode 0644 less the umask); made durable
    with the others by `_durable`."""
    missing = []
    for d in [path.parent, *path.parent.parents]:
        if d.exists():
            break
        missing.append(d)
    path.parent.mkdir(parents=True, exist_ok=True)
    made.extend(reversed(missing))
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o666 & ~_umask())
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return Path(tmp)


def _umask() -> int:
    m = os.umask(0o022)
    os.umask(m)
    return m


def _current(path: Path) -> bytes | None:
    try:
        return path.read_bytes()
    except (FileNotFoundError, NotADirectoryError):
        return None
    except IsADirectoryError:
        return None


def clean_temporaries(out: Path) -> list[str]:
    """Delete our stale temporary files in `out` and its target folders (under the lock)."""
    gone = []
    for base in [out] + [out / t for t in ALL_TARGETS]:
        if not base.is_dir():
            continue
        found = base.glob(".*.tmp") if base == out else base.rglob(".*.tmp")
        for p in sorted(found):
            if _TMP.match(p.name) and p.is_file() and not p.is_symlink():
                p.unlink()
                gone.append(p.relative_to(out).as_posix())
    return gone


def write_tree(out: Path, files: dict[str, bytes], owned_dirs: list[str], report) -> None:
    """Write `files` (relative path -> bytes, with "manifest.json") into `out` as the contract
    says, and remove files under `owned_dirs` that are not in `files`. Fills
    report.written / removed / unchanged."""
    out = out_dir(out)
    with locked(out):
        try:
            _write_locked(out, files, owned_dirs, report)
        except OSError as e:        # phase 2 (renames, deletions) failing: rare, but say where
            state = ("; the folder is incomplete: rerun" if incomplete(out) else "")
            raise _oserror(out, e, state) from None


def _write_locked(out: Path, files: dict[str, bytes], owned_dirs: list[str], report) -> None:
    step = _Steps()
    clean_temporaries(out)
    was_incomplete = incomplete(out)
    if was_incomplete:
        warn(f"{display(out)}: the last write into it was interrupted (incomplete, no manifest); "
             f"writing it again")
    changed = {}
    for rel in sorted(files):
        if _current(out / rel) == files[rel]:
            report.unchanged += 1
        else:
            changed[rel] = files[rel]
    stale = []
    for d in owned_dirs:
        base = out / d
        if base.is_dir():
            stale += [p for p in sorted(base.rglob("*"))
                      if (p.is_file() or p.is_symlink()) and p.relative_to(out).as_posix() not in files]
    if not changed and not stale:
        if was_incomplete:
            (out / MARKER).unlink()
            _fsync_dir(out)
        return
    replacing = bool(stale) or any(rel != MANIFEST for rel in changed)
    if replacing and MANIFEST not in changed and MANIFEST in files:
        changed[MANIFEST] = files[MANIFEST]      # taken away below, so written again
        report.unchanged -= 1

    # phase 1: every new byte into temporary files; the pack is untouched
    temps: dict[str, Path] = {}
    made: list[Path] = []
    dest = out / MARKER
    try:
        if replacing and not was_incomplete:
            step()
            temps[MARKER] = _temp_beside(dest, _MARKER_TEXT, made)
        for rel, data in changed.items():
            dest = out / rel
            step()
            temps[rel] = _temp_beside(dest, data, made)
        dest = out
        _durable(out, temps.values())
    except OSError as e:
        for t in temps.values():
            with contextlib.suppress(OSError):
                t.unlink()
        for d in reversed(made):
            with contextlib.suppress(OSError):
                d.rmdir()
        state = ("; it was already incomplete: rerun when fixed" if was_incomplete
                 else f"; nothing in {display(out)} was changed")
        raise _oserror(dest, e, state) from None

    # phase 2: mark, take the manifest away, replace, remove, then the new manifest
    if replacing:
        if MARKER in temps:
            step()
            os.replace(temps.pop(MARKER), out / MARKER)
        step()
        with contextlib.suppress(FileNotFoundError):
            os.unlink(out / MANIFEST)
        _fsync_dir(out)
    dirs = set()
    for rel, tmp in temps.items():
        if rel == MANIFEST:
            continue
        dest = out / rel
        step()
        if dest.is_dir() and not dest.is_symlink():
            shutil.rmtree(dest)         # a folder where the pack has a file
        os.replace(tmp, dest)
        dirs.add(dest.parent)
        report.written.append(rel)
    for p in stale:
        step()
        p.unlink()
        dirs.add(p.parent)
        report.removed.append(p.relative_to(out).as_posix())
    for d in owned_dirs:
        base = out / d
        if base.is_dir():
            for p in sorted(base.rglob("*"), reverse=True):
                if p.is_dir() and not p.is_symlink() and not any(p.iterdir()):
                    p.rmdir()
                    dirs.add(p.parent)
    if temps or stale:
        _durable(out, dirs=dirs)     # the renames and deletions on disk before the manifest appears
    if MANIFEST in temps:
        step()
        os.replace(temps[MANIFEST], out / MANIFEST)
        report.written.append(MANIFEST)
    _fsync_dir(out)
    if replacing or was_incomplete:
        step()
        with contextlib.suppress(FileNotFoundError):
            (out / MARKER).unlink()
        _fsync_dir(out)
