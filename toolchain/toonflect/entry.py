"""The `toonflect` command's entry point. A `toonflect build` that the last successful build
left up to date is answered by toonflect.stamp without importing the toolchain; everything
else goes to toonflect.cli. A cold build (an empty cache) starts its native workers here,
so that glslang's table set-up overlaps the toolchain's imports (`_prestart`)."""
import os
import sys


def _prestart(argv) -> None:
    """Start and warm the native workers now when this build will compile everything: a
    `build` with options the stamp understands, into a cache folder that holds no entries.
    Any other build starts them lazily, at its first cache miss. TOONFLECT_PRESTART=0 turns
    this off (bench/bench_build.py measures both)."""
    from . import stamp
    if os.environ.get("TOONFLECT_PRESTART") == "0":
        return
    opts = stamp._options(argv)
    if opts is None:
        return
    cache = os.environ.get("TOONFLECT_CACHE_DIR") or os.path.join(stamp._ROOT, "build", "cache")
    try:
        if any(e != "stamps" for e in os.listdir(cache)):
            return
    except FileNotFoundError:
        pass
    except OSError:
        return
    targets = opts.get("--targets", [",".join(stamp.TARGETS)])[-1].split(",")
    jobs = opts.get("-j", []) + opts.get("--jobs", [])
    if any(t not in stamp.TARGETS for t in targets) or (jobs and not jobs[-1].isdigit()):
        return
    from . import native, warmup
    workers = int(jobs[-1]) if jobs else (os.cpu_count() or 1)
    if workers < 1:
        return
    try:
        native.prestart(workers, warmup.plan(workers, targets))
    except (native.NativeError, OSError):
        pass                    # the build reports a missing binary itself


def main() -> None:
    argv = sys.argv[1:]
    if argv[:1] == ["build"]:
        from . import stamp
        if stamp.try_noop(argv):
            sys.exit(0)
        _prestart(argv)
    from .cli import main as cli_main
    cli_main(argv)
