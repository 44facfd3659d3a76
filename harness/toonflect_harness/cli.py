"""The harness's commands, registered on the `toonflect` CLI: runtimes, render, verify."""
from __future__ import annotations

import sys
from pathlib import Path

import click

from toonflect.errors import UsageError


SHOW_MESSAGES = 3          # validation messages printed per runtime by `render --validation`


def _runtimes(specs) -> list[str]:
    from .runtimes import RUNTIMES
    names = []
    for spec in specs or []:
        for n in filter(None, (s.strip() for s in spec.split(","))):
            if n not in RUNTIMES:
                raise UsageError(f"--runtime {n}: unknown runtime (known: {', '.join(RUNTIMES)})")
            names.append(n)
    return names or list(RUNTIMES)


def _scenes(specs) -> list[str]:
    from .scenes import canonical
    out = [s for spec in specs or [] for s in spec.split(",") if s.strip()]
    return out or canonical()


def _scene_errors(fn):
    """SceneError / PlanError become usage errors (a line per problem, exit 2); an OSError (an
    output folder that cannot be made or written, a full disk) one line naming the path and
    the system's reason, exit 2."""
    import functools

    @functools.wraps(fn)
    def wrapper(*a, **k):
        from .scene import SceneError          # imported late: `toonflect build` never pays numpy's import
        try:
            return fn(*a, **k)
        except SceneError as e:
            raise UsageError(str(e)) from None
        except OSError as e:
            where = e.filename if e.filename is not None else ""
            raise UsageError(f"{where}: {e.strerror or e}" if where else f"{e.strerror or e}") from None
    return wrapper


def register(cli):
    @cli.command("runtimes")
    def runtimes_cmd():
        """List the runtimes and whether each can run on this machine."""
        from .runtimes import RUNTIMES, REFERENCE
        for name, rt in RUNTIMES.items():
            ok, why = rt.available()
            ref = " (reference)" if name == REFERENCE else ""
            click.echo(f"{name:16} {rt.target:10} {'yes' if ok else 'no':4} {why if not ok else ''}{ref}".rstrip())

    @cli.command()
    @click.option("--scene", "scenes", multiple=True, metavar="NAME|PATH", help="Scene (default: all canonical scenes).")
    @click.option("--runtime", "runtime_specs", multiple=True, metavar="R", help="Runtime (default: all).")
    @click.option("--out", type=click.Path(path_type=Path), required=True)
    @click.option("--no-skip", is_flag=True, help="Run every pass and draw, even those the image does not need.")
    @click.option("--outline", "outline", type=click.Choice(["exact", "fast", "dilate", "separable", "jfa"]), default=None,
                  help="Outline search: exact (default: the cheapest exact one), fast (jump flooding: cost grows with "
                       "log(width), may miss rare pixels), "
                       "or one by name.")
    @click.option("--validation", is_flag=True, help="Enable API validation (Vulkan layers, GL debug output).")
    @click.option("--device", default=None, metavar="NAME",
                  help="Device/adapter name substring for the runtimes (default: lavapipe / llvmpipe).")
    @click.option("--pack", type=click.Path(path_type=Path, file_okay=False), default=None, metavar="DIR",
                  help="Compiled pack to render with (default: targets/; e.g. a `toonflect build --out DIR`).")
    @_scene_errors
    def render(scenes, runtime_specs, out, no_skip, outline, validation, device, pack):
        """Render scenes to DIR/<scene>/<runtime>/<frame>.png with per-pass timings."""
        from toonflect.native import NativePool
        from toonflect.paths import TARGETS
        from .render import render_scene
        failed = False
        pool = NativePool()            # shared by every scene's round trips
        for spec in _scenes(scenes):
            run = render_scene(spec, _runtimes(runtime_specs), out, skip=not no_skip, outline=outline,
                               validation=validation,
                               log=lambda m: click.echo(m, err=True), device=device, pool=pool,
                               pack=pack or TARGETS)
            sk = sum(len(f["skipped"]) for f in run.plan_summary["frames"])
            nv = sum(len(v) for v in run.plan_summary["variants"].values())
            vs = sum(len(v) for v in run.plan_summary["variants_skipped"].values())
            click.echo(f"{run.scene}: {len(run.images)} runtimes rendered; {sk} passes/draws skipped over "
                       f"{len(run.plan_summary['frames'])} frames; {nv} variants used, {vs} of the pack's skipped "
                       f"(see {Path(out) / run.scene / 'plan.json'})")
            failed |= bool(run.errors)
            for rt, msgs in run.validation.items():
                if msgs:
                    failed = True
                    click.echo(f"{run.scene} / {rt}: {len(msgs)} validation message{'s' * (len(msgs) != 1)}"
                               + (f" (first {SHOW_MESSAGES})" if len(msgs) > SHOW_MESSAGES else ""), err=True)
                    for m in msgs[:SHOW_MESSAGES]:
                        click.echo(f"    {m}", err=True)
        pool.close()
        sys.exit(1 if failed else 0)

    @cli.command()
    @click.option("--scene", "scenes", multiple=True, metavar="NAME|PATH")
    @click.option("--runtime", "runtime_specs", multiple=True, metavar="R")
    @click.option("--bless", is_flag=True, help="Write the rendered images as the new goldens.")
    @click.option("--validation/--no-validation", default=False, help="Enable API validation.")
    @click.option("--no-skip", is_flag=True, help="Render with every pass and draw.")
    @click.option("--outline", "outline", type=click.Choice(["exact", "fast", "dilate", "separable", "jfa"]), default=None,
                  help="Outline search: exact (default: the cheapest exact one), fast (jump flooding: cost grows with "
                       "log(width), may miss rare pixels), "
                       "or one by name.")
    @click.option("--golden-dir", type=click.Path(path_type=Path), default=None, help="Goldens (default: tests/golden).")
    @click.option("--report", "report_dir", type=click.Path(path_type=Path), default=None,
                  help="Report folder (default: build/report).")
    @_scene_errors
    def verify(scenes, runtime_specs, bless, validation, no_skip, outline, golden_dir, report_dir):
        """Render, compare with the reference runtime and the goldens, write build/report/index.html."""
        from .render import verify as run_verify
        from toonflect.paths import BUILD, GOLDEN
        report_dir = report_dir or BUILD / "report"
        ok, checks = run_verify(_scenes(scenes), _runtimes(runtime_specs), bless=bless, validation=validation,
                                skip=not no_skip, outline=outline, golden_dir=golden_dir or GOLDEN,
                                report_dir=report_dir,
                                out=report_dir.parent / (report_dir.name + "-render"),
                                log=lambda m: click.echo(m, err=True))
        bad = [c for c in checks if c.failures]
        for c in bad:
            where = f"{c.scene} / {c.runtime}" + (f" / frame {c.frame:03d}" if c.frame >= 0 else "")
            click.echo(f"FAIL {where} vs {c.against}: {'; '.join(c.failures)}", err=True)
        click.echo(f"{len(checks) - len(bad)}/{len(checks)} comparisons within thresholds; report: {report_dir / 'index.html'}")
        if bless:
            click.echo("goldens written under tests/golden/")
        sys.exit(0 if ok else 1)

    @cli.command()
    @click.option("--scene", "scenes", multiple=True, metavar="NAME|PATH", help="Scene (default: all canonical scenes).")
    @click.option("--out", type=click.Path(path_type=Path, file_okay=False), default=None,
                  help="Gallery folder (default: build/gallery).")
    @click.option("--pack", type=click.Path(path_type=Path, file_okay=False), default=None, metavar="DIR",
                  help="Compiled pack (default: targets/).")
    @click.option("--build-only", is_flag=True, help="Write the folder (for hosting) and do not serve it.")
    @click.option("--port", type=click.IntRange(0, 65535), default=8765, show_default=True,
                  help="Port on 127.0.0.1 (0: any free one).")
    @_scene_errors
    def gallery(scenes, out, pack, build_only, port):
        """Build the live gallery (every scene rendered in the browser, with controls) and serve it."""
        from toonflect.paths import BUILD
        from .gallery import build, serve
        out = out or BUILD / "gallery"
        index = build(out, list(_scenes(scenes)), pack=pack, log=lambda m: click.echo(m, err=True))
        click.echo(f"gallery: {index}")
        if not build_only:
            serve(out, port, log=click.echo)

