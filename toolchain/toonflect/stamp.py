"""Up-to-date stamps: a no-op `toonflect build` answered without reading a source.

Contract
- After every successful `toonflect build`, a stamp records the stat (size, mtime, ctime,
  inode) of everything the build read and wrote: every file under the shader and include
  folders (and include/mediump.json), the target definitions, the schemas, the toolchain's
  own Python files, the native compiler binary and tint, and every file of the pack (with
  the names at its top).
- A later `toonflect build` with the same arguments in the same folder whose stat list is
  equal prints the last report (nothing compiled, nothing written) and exits: nothing can
  have changed, since any edit of a file changes its ctime, which no tool can set back.
  Anything else (an edit, a touch, a deleted or added output, other arguments, `--force`,
  `--check`, `--scene`) takes the normal content-addressed path, which decides by content.
- The check must cost little more than starting Python, so this module imports only `os`,
  `sys` and `zlib`, and compares the stat list itself (no hashing): the stamp stores it.
"""
import os
import sys
import zlib

_ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
TARGETS = ["spirv", "wgsl", "hlsl", "glsl300es", "glsl310es"]
_VALUED = {"--targets", "--out", "--shaders", "--include", "-j", "--jobs", "--features"}
_FLAGS = {"--json"}


def _options(argv):
    """The build options this fast path understands, or None (take the normal path)."""
    opts = {}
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


def _which(name):
    for d in os.environ.get("PATH", "").split(os.pathsep):
        p = os.path.join(d, name)
        if os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    return None


def _state(opts) -> str:
    """The stat list of every input and output of this build, as one string."""
    def one(key, default):
        v = opts.get(key)
        return os.path.abspath(v[-1]) if v else default
    shaders = one("--shaders", os.path.join(_ROOT, "shaders"))
    include = one("--include", os.path.join(_ROOT, "include"))
    out = one("--out", os.path.join(_ROOT, "targets"))
    chosen = opts.get("--targets", [",".join(TARGETS)])[-1].split(",")
    native = os.environ.get("TOONFLECT_NATIVE") or os.path.join(_ROOT, "toolchain", "native", "target", "release", "toonflect-native")
    rows = []

    def add(p):
        try:
            st = os.stat(p)
            rows.append(f"{p} {st.st_size} {st.st_mtime_ns} {st.st_ctime_ns} {st.st_ino}")
        except OSError:
            rows.append(f"{p} -")

    def walk(d):
        try:
            entries = sorted(os.scandir(d), key=lambda e: e.name)
        except OSError:
            rows.append(f"{d} -")
            return
        for e in entries:
            walk(e.path) if e.is_dir(follow_symlinks=False) else add(e.path)

    for d in (shaders, include, os.path.join(_ROOT, "docs", "schemas"), os.path.join(_ROOT, "toolchain", "toonflect")):
        walk(d)
    # include/mediump.json: the mediump list (precision.py) is read from the repository's
    # include folder even when --include names another
    for p in [native, _which("tint") or "(no tint)", os.path.join(_ROOT, "include", "mediump.json")] + \
            [os.path.join(_ROOT, "targets", f"{t}.toml") for t in TARGETS]:
        add(p)
    for t in TARGETS:
        if t in chosen:
            walk(os.path.join(out, t))
    add(os.path.join(out, "manifest.json"))
    try:
        rows.append("top: " + " ".join(sorted(os.listdir(out))))   # e.g. a temporary file a killed build left
    except OSError:
        rows.append("top: -")
    return "\n".join(rows)


def _path(argv) -> str:
    ident = "\0".join([os.getcwd()] + argv)
    base = os.environ.get("TOONFLECT_CACHE_DIR") or os.path.join(_ROOT, "build", "cache")
    return os.path.join(os.path.abspath(base), "stamps", f"{zlib.crc32(ident.encode()):08x}-{len(ident)}.txt"), ident


def try_noop(argv) -> bool:
    """True (after printing the last report) when this build is a no-op by the stamp."""
    opts = _options(argv)
    if opts is None:
        return False
    path, ident = _path(argv)
    try:
        with open(path, encoding="utf-8") as f:
            got_ident, summary, report, state = f.read().split("\n\x1e\n", 3)
    except (OSError, ValueError):
        return False
    if got_ident != ident or state != _state(opts):
        return False
    if "--json" in opts:
        print(report)
    else:
        print(summary)
    return True


def record(argv, report: dict) -> None:
    """Write the stamp of a build that has just succeeded (atomically)."""
    opts = _options(argv)
    if opts is None:
        return
    import json
    from pathlib import Path
    from .cache import write_atomic
    n = report["unchanged"] + len(report["written"])
    summary = (f"{report['variants']} variants ({report['variants_skipped']} skipped), {n} files: up to date "
               f"(no input or output changed since the last build; --force re-checks every input)")
    noop = dict(report, compiled=0, translated=0, cache_hits=0, cache_misses=0, cache_corrupt=0, tint_validated=0,
                written=[], removed=[], unchanged=n, up_to_date=True)
    path, ident = _path(argv)
    text = "\n\x1e\n".join([ident, summary, json.dumps(noop), _state(opts)])
    try:
        write_atomic(Path(path), text.encode("utf-8", "surrogateescape"))
    except OSError as e:          # the cache folder cannot be written: the next build checks by content
        from .errors import warn
        warn(f"{path}: cannot record the up-to-date stamp ({e.strerror or e}); the next build checks by content")


if __name__ == "__main__":      # pragma: no cover
    sys.exit(0 if try_noop(sys.argv[1:]) else 1)
