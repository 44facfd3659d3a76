"""Up-to-date stamps: a no-op `toonflect build` answered without reading a source.

Contract
- After every successful `toonflect build`, a stamp records a fingerprint of everything the
  build read and wrote: the stat (size, mtime, ctime, inode) of every file under the shader
  and include folders, the target definitions, the schemas, the toolchain's own Python
  files, the native compiler binary and tint, and every file of the pack it wrote.
- A later `toonflect build` with the same arguments whose fingerprint is equal prints the
  last report (nothing compiled, nothing written) and exits: nothing can have changed, since
  any edit of a file changes its ctime, which no tool can set back. Anything else (an edit,
  a touch, a deleted output, other arguments, `--force`, `--check`, `--scene`) takes the
  normal content-addressed path, which decides by content what to rebuild.
- This module imports nothing but the standard library, so that the check costs little more
  than starting Python.
"""
from __future__ import annotations

import hashlib
import json
import os
import shutil
import sys

from .paths import ROOT, cache_dir

TARGETS = ["spirv", "wgsl", "hlsl", "glsl300es", "glsl310es"]
_VALUED = {"--targets", "--out", "--shaders", "--include", "-j", "--jobs", "--features"}
_FLAGS = {"--json"}


def _options(argv: list[str]) -> dict | None:
    """The build options this fast path understands, or None (take the normal path)."""
    opts: dict[str, list[str]] = {}
    it = iter(argv[1:])
    for a in it:
        key, eq, val = a.partition("=")
        if key in _FLAGS and not eq:
            opts[key] = ["1"]
        elif key in _VALUED:
            if not eq:
                val = next(it, None)
                if val is None:
                    return None
            opts.setdefault(key, []).append(val)
        else:
            return None
    return opts


def _stats(paths_or_dirs) -> list:
    out = []

    def add(p):
        try:
            st = os.stat(p)
        except FileNotFoundError:
            out.append((p, None))
            return
        out.append((p, st.st_size, st.st_mtime_ns, st.st_ctime_ns, st.st_ino))

    def walk(d):
        try:
            entries = sorted(os.scandir(d), key=lambda e: e.name)
        except FileNotFoundError:
            out.append((d, None))
            return
        for e in entries:
            if e.is_dir(follow_symlinks=False):
                walk(e.path)
            else:
                add(e.path)

    for kind, p in paths_or_dirs:
        walk(p) if kind == "dir" else add(p)
    return out


def _fingerprint(opts: dict) -> str:
    def one(key, default):
        v = opts.get(key)
        return os.path.abspath(v[-1]) if v else default
    shaders = one("--shaders", str(ROOT / "shaders"))
    include = one("--include", str(ROOT / "include"))
    out = one("--out", str(ROOT / "targets"))
    targets = [t for t in TARGETS if not opts.get("--targets") or t in opts["--targets"][-1].split(",")]
    native = os.environ.get("TOONFLECT_NATIVE") or str(ROOT / "toolchain" / "native" / "target" / "release" / "toonflect-native")
    items = [("dir", shaders), ("dir", include), ("dir", str(ROOT / "docs" / "schemas")),
             ("dir", str(ROOT / "toolchain" / "toonflect")), ("file", native)]
    items += [("file", str(ROOT / "targets" / f"{t}.toml")) for t in TARGETS]
    tint = shutil.which("tint")
    items.append(("file", tint or "(no tint)"))
    items += [("dir", os.path.join(out, t)) for t in targets] + [("file", os.path.join(out, "manifest.json"))]
    try:
        top = sorted(os.listdir(out))          # a temporary file a killed build left there
    except FileNotFoundError:
        top = None
    return hashlib.sha256(repr((_stats(items), top)).encode()).hexdigest()


def _path(argv: list[str]) -> str:
    key = hashlib.sha256(json.dumps([os.getcwd(), argv]).encode()).hexdigest()
    return str(cache_dir() / "stamps" / f"{key}.json")


def try_noop(argv: list[str]) -> bool:
    """True (after printing the report) when this build is a no-op by the stamp."""
    opts = _options(argv)
    if opts is None:
        return False
    try:
        with open(_path(argv)) as f:
            stamp = json.load(f)
        if stamp["fingerprint"] != _fingerprint(opts):
            return False
        rep = stamp["report"]
    except (OSError, ValueError, KeyError, TypeError):
        return False
    n = rep["unchanged"] + len(rep["written"])
    if "--json" in opts:
        print(json.dumps(dict(rep, compiled=0, translated=0, cache_hits=0, cache_misses=0, cache_corrupt=0,
                              tint_validated=0, written=[], removed=[], unchanged=n, warnings=[], up_to_date=True)))
    else:
        for w in rep.get("warnings", []):
            print(w, file=sys.stderr)
        print(f"{rep['variants']} variants ({rep['variants_skipped']} skipped), {n} files: up to date "
              f"(no input or output changed since the last build; --force re-checks every input)")
    return True


def record(argv: list[str], report: dict) -> None:
    """Write the stamp of a build that has just succeeded (atomically)."""
    opts = _options(argv)
    if opts is None:
        return
    from .cache import write_atomic
    from pathlib import Path
    write_atomic(Path(_path(argv)), json.dumps({"fingerprint": _fingerprint(opts), "report": report}).encode())
