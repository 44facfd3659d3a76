"""The `toonflect` command's entry point. A `toonflect build` that the last successful build
left up to date is answered by toonflect.stamp without importing the toolchain; everything
else goes to toonflect.cli."""
import sys


def main() -> None:
    argv = sys.argv[1:]
    if argv[:1] == ["build"]:
        from . import stamp
        if stamp.try_noop(argv):
            sys.exit(0)
    from .cli import main as cli_main
    cli_main(argv)
