"""The `toonflect` command. Exit codes: 0 success; 1 a shader failed to compile or validate
(or a render/verify comparison failed); 2 usage or environment error."""
from __future__ import annotations

import json
import os
import sys
from pathlib import Path

import click

from .errors import ToonflectError, UsageError
from .paths import TARGETS


def _targets(spec):
    from . import targets as tg
    return tg.parse_targets(spec, tg.load_all())


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="toonflect")
def cli():
    """toonflect: toon-shading shader pack and cross-compiling toolchain."""


@cli.command()
@click.option("--targets", "targets_spec", metavar="LIST", help="Comma-separated targets (default: all).")
@click.option("--features", multiple=True, metavar="AXIS=VALUE[,...]", help="Build only variants with these feature values.")
@click.option("--scene", "scenes", multiple=True, metavar="NAME|PATH", help="Build only the variants these scenes use.")
@click.option("--check", is_flag=True, help="Rebuild in a temporary place; fail naming stale committed outputs.")
@click.option("--out", type=click.Path(path_type=Path), default=None, help="Pack folder (default: targets/).")
@click.option("--shaders", "shaders_dir", type=click.Path(path_type=Path), default=None, help="Technique folders (default: shaders/).")
@click.option("--include", "include_dir", type=click.Path(path_type=Path), default=None, help="Include folder (default: include/).")
@click.option("-j", "--jobs", type=click.IntRange(1, 256), default=None, help="Compiler processes (default: all cores).")
@click.option("--json", "as_json", is_flag=True, help="Print the build report as JSON.")
@click.option("--force", is_flag=True, help="Re-check every input by content (ignore the up-to-date stamp).")
def build(targets_spec, features, scenes, check, out, shaders_dir, include_dir, jobs, as_json, force):
    """Compile every technique in shaders/ to every target, into the pack under targets/."""
    from . import build as b, recipe
    from .paths import INCLUDE, SHADERS
    names = _targets(targets_spec)
    out = out or TARGETS
    shaders_dir, include_dir = shaders_dir or SHADERS, include_dir or INCLUDE
    if check:
        if features or scenes:
            raise UsageError("--check compares the whole committed pack; it takes no --features or --scene")
        report, stale = b.check(out, names, jobs, shaders_dir, include_dir)
        if stale:
            click.echo(f"stale pack: {len(stale)} file(s) differ from what the sources build; run `toonflect build`:", err=True)
            for s in stale:
                click.echo(f"  {s}", err=True)
            sys.exit(1)
        click.echo(f"pack is up to date ({report.summary()})")
        return
    selection = recipe.parse_feature_selection(list(features), recipe.load_all(shaders_dir)) if features else None
    variant_filter = None
    if scenes:
        from toonflect_harness.planner import variants_for_scenes
        from toonflect_harness.scene import SceneError
        try:
            variant_filter = variants_for_scenes(list(scenes))
        except SceneError as e:
            raise UsageError(str(e)) from None
    report = b.build(out, names, selection, jobs, variant_filter, shaders_dir, include_dir)
    for w in report.warnings:
        click.echo(w, err=True)
    click.echo(json.dumps(report.as_dict()) if as_json else report.summary())
    if not scenes:
        from . import stamp
        stamp.record([a for a in _ARGV if a != "--force"], report.as_dict())


@cli.command()
@click.argument("paths", nargs=-1, required=True, type=click.Path(path_type=Path))
@click.option("--out", type=click.Path(path_type=Path), required=True, help="Output folder: OUT/<target>/<relpath>.<ext>.")
@click.option("-I", "include_dirs", multiple=True, type=click.Path(path_type=Path), help="Include directory (repeatable).")
@click.option("-D", "defines", multiple=True, metavar="NAME[=VALUE]", help="Preprocessor define (repeatable).")
@click.option("--targets", "targets_spec", metavar="LIST", help="Comma-separated targets (default: all).")
@click.option("--require", "require_spec", metavar="LIST",
              help="Targets every stage must reach (default: all targets compiled); exit 1 otherwise.")
@click.option("--sampler-binding-offset", type=click.IntRange(1, 999), default=None,
              help="Binding of a split combined sampler's sampler: its binding + N (default 100).")
@click.option("-j", "--jobs", type=click.IntRange(1, 256), default=None)
@click.option("--json", "as_json", is_flag=True, help="Print the report as JSON instead of the table.")
def compile(paths, out, include_dirs, defines, targets_spec, require_spec, sampler_binding_offset, jobs, as_json):
    """Cross-compile stage files and folders (*.vert, *.frag, *.comp, recursively) to every target."""
    from . import tree
    from .preprocess import parse_define
    defs = dict(parse_define(d) for d in defines)
    names = _targets(targets_spec)
    require = None
    if require_spec is not None:
        from . import targets as tg
        require = tg.parse_targets(require_spec, tg.load_all()) if require_spec.strip() else []
    report = tree.compile_tree(list(paths), out, names, list(include_dirs), defs, jobs, require,
                               sampler_binding_offset)
    seen = set()
    for s in report.stages.values():                   # errors as `path:line: error:` lines
        for t in names:
            v = s["targets"][t]
            if v["status"] == "error" and v["message"] not in seen:
                seen.add(v["message"])
                click.echo(v["message"], err=True)
    click.echo(json.dumps(report.as_dict(), indent=1) if as_json else tree.table(report))
    failed = report.failed_required()
    if failed:
        click.echo(f"toonflect: error: {len(failed)} stage x target pair(s) of required targets "
                   f"({', '.join(report.require)}) not ok", err=True)
        sys.exit(1)


try:
    from toonflect_harness.cli import register as _register_harness
except ModuleNotFoundError as e:      # toolchain installed without the harness
    if not (e.name or "").startswith("toonflect_harness"):
        raise
else:
    _register_harness(cli)


_ARGV: list[str] = []


def main(argv=None):
    global _ARGV
    _ARGV = list(sys.argv[1:] if argv is None else argv)
    try:
        cli.main(args=argv, prog_name="toonflect", standalone_mode=False)
    except click.exceptions.Abort:
        click.echo("aborted", err=True)
        sys.exit(130)
    except click.ClickException as e:
        e.show()
        sys.exit(2 if isinstance(e, click.UsageError) else e.exit_code)
    except ToonflectError as e:
        click.echo(str(e), err=True)
        sys.exit(e.exit_code)
    except KeyboardInterrupt:
        click.echo("interrupted", err=True)
        sys.exit(130)
    except SystemExit:
        raise
    except OSError as e:    # the environment refused (a file system error): its path and reason, exit 2
        if os.environ.get("TOONFLECT_DEBUG"):
            raise
        from .errors import os_error_line
        click.echo(os_error_line(e), err=True)
        sys.exit(2)
    except Exception as e:  # a bug: one line, the traceback only on request
        if os.environ.get("TOONFLECT_DEBUG"):
            raise
        click.echo(f"toonflect: internal error: {type(e).__name__}: {e} (TOONFLECT_DEBUG=1 shows the traceback)", err=True)
        sys.exit(1)
    sys.exit(0)
