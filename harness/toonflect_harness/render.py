"""`toonflect render` and `toonflect verify`: scenes in, images, timings and verdicts out.

render: scene -> plan (planner.decide) -> FrameScript (planner.emit) -> for each runtime,
prepare its script (runtimes.prepare) and execute it -> `DIR/<scene>/<runtime>/<frame>.png`
and `DIR/<scene>/<runtime>/timings.json`, plus `DIR/<scene>/plan.json` (passes run and
skipped, variants used).
verify: render every scene on every runtime; compare each runtime with the reference runtime
(this machine, goal: bit-exact) and with the goldens in tests/golden/<scene>/<runtime>/;
write build/report/index.html; fail when any comparison is over its threshold (data:
tests/golden/thresholds.toml, per scene and runtime), a golden is missing, a runtime or the
golden folder has a different number of frames than the scene, a runtime did not render, the
reference runtime did not render (then nothing can be compared with it, whether or not it
was asked for with --runtime), or validation reported anything. `--bless` writes the
goldens instead (and removes golden frames the scene no longer has).

Outputs: a run holds an exclusive lock on its output folder (`DIR/.toonflect.lock`, and
`.report.lock` beside verify's report folder; fcntl.flock, so a killed run never leaves it
held): two renders or verifies into one folder run one after the other, the second saying
it waits. A runtime's frames are written into a temporary folder beside
`DIR/<scene>/<runtime>/` and renamed over it, so that folder is either the old render or
the whole new one. PNGs get the umask's mode, as any new file. An output folder that cannot
be made or written is an `OSError` naming the path (the CLI: one line, exit 2).
"""
from __future__ import annotations

import contextlib
import errno
import fcntl
import html
import json
import os
import shutil
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

from toonflect.cache import Cache
from toonflect.paths import BUILD, GOLDEN, TARGETS, cache_dir, display

from . import compare as cmp
from . import planner, runtimes
from .result import ExecutorError
from .scenes import resolve_scene


@dataclass
class SceneRun:
    scene: str
    plan_summary: dict
    images: dict[str, list] = field(default_factory=dict)        # runtime -> frames
    timings: dict[str, dict] = field(default_factory=dict)
    errors: dict[str, str] = field(default_factory=dict)         # runtime -> why it did not render
    validation: dict[str, list[str]] = field(default_factory=dict)
    frames: int = 0                                              # frames of the FrameScript
    readbacks: dict[str, list] = field(default_factory=dict)     # runtime -> Result.readbacks
    plan: planner.Plan | None = None                             # what was rendered
    emitted: planner.Emitted | None = None


def render_scene(spec: str, runtime_names: list[str], out: Path, *, skip: bool = True,
                 radius: str | None = None, outline: str | None = None, validation: bool = False,
                 pack: Path = TARGETS, pool=None,
                 log=print, device: str | None = None, readback: list[str] | tuple = ()) -> SceneRun:
    """`skip`, `radius` and `outline` go to `planner.decide` (`radius`: force the outline
    search radius variant, a name from techniques/outline.py RADII; None: the planner's
    choice, the widest with skip=False; `outline`: the outline search, "exact" (default),
    "fast" or a search by name).
    `readback`: textures every frame reads back besides its output (FrameScript
    "readback", docs/framescript.md); the arrays land in `run.readbacks[runtime]` for the
    runtimes that read them back (the Vulkan ones), `[]` for the others."""
    scene = resolve_scene(spec)
    plan = planner.decide(scene, skip=skip, radius=radius, outline=outline)
    emitted = planner.emit(plan, planner.Manifest(pack))
    if readback:
        for frame in emitted.script["frames"]:
            frame["readback"] = list(readback)
    with out_lock(Path(out), log):
        return _render(scene, plan, emitted, runtime_names, Path(out), validation=validation,
                       pool=pool, log=log, device=device)


def out_dir(d: Path) -> Path:
    """Folder `d`, made with its parents; an OSError naming it when it cannot be."""
    d = Path(d)
    if d.exists() and not d.is_dir():
        raise NotADirectoryError(errno.ENOTDIR, "exists and is not a folder", str(d))
    d.mkdir(parents=True, exist_ok=True)
    return d


@contextlib.contextmanager
def out_lock(folder: Path, log=print, name: str = ".toonflect.lock"):
    """An exclusive lock on output folder `folder` (made if missing) while the block runs: a
    second holder waits (and `log`s that it does). The lock file stays; the lock goes with
    the process, however it ends."""
    folder = out_dir(folder)
    path = folder / name
    fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o666)
    try:
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            log(f"waiting for another toonflect run that writes into {display(folder)} (lock {display(path)})")
            fcntl.flock(fd, fcntl.LOCK_EX)
        yield folder
    finally:
        os.close(fd)          # releases the lock


def _render(scene, plan, emitted, runtime_names: list[str], out: Path, *, validation: bool, pool,
            log, device) -> SceneRun:
    """render_scene's part under the output lock: the script, then every runtime's frames."""
    sdir = Path(out) / scene.name
    sdir.mkdir(parents=True, exist_ok=True)
    for stale in sdir.glob(".*.tmp-*"):          # a killed run's half-written frames
        shutil.rmtree(stale, ignore_errors=True)
    script_dir = planner.write(emitted, sdir / "_script")
    (sdir / "plan.json").write_text(json.dumps(emitted.summary, indent=1) + "\n")
    run = SceneRun(scene.name, emitted.summary, frames=len(emitted.script["frames"]), plan=plan, emitted=emitted)
    cache = Cache(cache_dir())
    from tqdm import tqdm
    for name in tqdm(runtime_names, desc=scene.name, unit="runtime", leave=False, disable=None, file=sys.stderr):
        rt = runtimes.RUNTIMES[name]
        ok, why = rt.available()
        if not ok:
            run.errors[name] = f"unavailable: {why}"
            log(f"  {scene.name} / {name}: unavailable ({why})")
            continue
        rdir = sdir / name
        try:
            t0 = time.perf_counter()
            prepared = runtimes.prepare(rt, emitted.script, script_dir, sdir / f"_script.{name}", pool, cache)
            t1 = time.perf_counter()
            res = rt.module().execute(prepared, validation=validation, device=device, **rt.kwargs)
        except (ExecutorError, RuntimeError, OSError) as e:
            run.errors[name] = str(e).splitlines()[0] if str(e) else type(e).__name__
            log(f"  {scene.name} / {name}: FAILED: {run.errors[name]}")
            continue
        tmp = sdir / f".{name}.tmp-{os.getpid()}"
        for i, img in enumerate(res.images):
            cmp.write_png(tmp / f"{i:03d}.png", img)
        timings = dict(res.timings, prepare_ms=(t1 - t0) * 1000.0, device=res.device)
        (tmp / "timings.json").write_text(json.dumps(timings, indent=1) + "\n")
        if rdir.exists():
            shutil.rmtree(rdir)
        os.replace(tmp, rdir)
        run.images[name] = res.images
        run.timings[name] = timings
        run.validation[name] = list(res.validation_messages)
        run.readbacks[name] = list(res.readbacks)
    return run


# ------------------------------------------------------------------------------- verify
@dataclass
class Check:
    scene: str
    runtime: str
    frame: int
    against: str                      # "reference" | "golden"
    metrics: dict | None
    failures: list[str]
    images: dict = field(default_factory=dict)   # role -> path relative to the report


def verify(scene_specs: list[str], runtime_names: list[str], *, bless: bool = False, out: Path = BUILD / "render",
           report_dir: Path = BUILD / "report", golden_dir: Path = GOLDEN, skip: bool = True,
           validation: bool = False, log=print, outline: str | None = None) -> tuple[bool, list[Check]]:
    with out_lock(Path(report_dir).parent, log, name=f".{Path(report_dir).name}.lock"):
        return _verify(scene_specs, runtime_names, bless=bless, out=out, report_dir=Path(report_dir),
                       golden_dir=golden_dir, skip=skip, validation=validation, log=log, outline=outline)


def _verify(scene_specs, runtime_names, *, bless, out, report_dir, golden_dir, skip, validation, log, outline):
    th = cmp.load_thresholds(golden_dir / "thresholds.toml")
    checks: list[Check] = []
    runs: list[SceneRun] = []
    if report_dir.exists():
        shutil.rmtree(report_dir)
    (report_dir / "img").mkdir(parents=True)
    names = list(runtime_names)
    if runtimes.REFERENCE not in names:
        names = [runtimes.REFERENCE] + names
    from toonflect.native import NativePool
    pool = NativePool()        # one pool for every scene's round trips (processes start on a cache miss only)
    for spec in scene_specs:
        log(f"{spec}: rendering on {len(names)} runtimes")
        run = render_scene(spec, names, out, skip=skip, outline=outline, validation=validation, log=log, pool=pool)
        runs.append(run)
        checks += _scene_checks(run, runtime_names, th, report_dir, golden_dir, bless)
    pool.close()               # (on an exception NativePool.__del__ closes it)
    write_report(report_dir, runs, checks, runtime_names)
    ok = all(not c.failures for c in checks)
    return ok, checks


def _scene_checks(run: SceneRun, runtime_names: list[str], th: dict, report_dir: Path, golden_dir: Path,
                  bless: bool) -> list[Check]:
    """Every check of one rendered scene: render failures, validation messages, frame counts,
    each frame against the reference runtime and against its golden."""
    checks: list[Check] = []
    REF = runtimes.REFERENCE
    ref = run.images.get(REF)
    for i, img in enumerate(ref or []):
        cmp.write_png(report_dir / "img" / run.scene / REF / f"{i:03d}.actual.png", img)
    # The reference renders even when --runtime leaves it out: what is wrong with it is a
    # failure too, since every comparison depends on it.
    ref_failure = f"the reference runtime {REF} failed: {run.errors[REF]}" if REF in run.errors else None
    if REF not in runtime_names and ref is not None:
        if run.validation.get(REF):
            v = run.validation[REF]
            checks.append(Check(run.scene, REF, -1, "validation", None,
                                [f"reference runtime: {len(v)} validation messages, first: {v[0]}"]))
        for i in range(len(ref), run.frames):
            checks.append(Check(run.scene, REF, i, "render", None,
                                [f"no frame {i:03d}: the reference runtime rendered {len(ref)} frames, "
                                 f"the scene has {run.frames}"]))
    for rt in runtime_names:
        if rt in run.errors:
            checks.append(Check(run.scene, rt, -1, "render", None, [run.errors[rt]]))
            continue
        if rt != REF and ref_failure:
            checks.append(Check(run.scene, rt, -1, "reference", None,
                                [f"{ref_failure}; nothing to compare {rt} with"]))
        if run.validation.get(rt):
            checks.append(Check(run.scene, rt, -1, "validation", None,
                                [f"{len(run.validation[rt])} validation messages, first: {run.validation[rt][0]}"]))
        imgs = run.images[rt]
        for i in range(len(imgs), run.frames):
            checks.append(Check(run.scene, rt, i, "render", None,
                                [f"no frame {i:03d}: {rt} rendered {len(imgs)} frames, the scene has {run.frames}"]))
        gdir = golden_dir / run.scene / rt
        for i, img in enumerate(imgs):
            if i >= run.frames:
                checks.append(Check(run.scene, rt, i, "render", None,
                                    [f"frame {i:03d} rendered, but the scene has only {run.frames} frames"]))
                continue
            gpath = gdir / f"{i:03d}.png"
            tag = f"{run.scene}/{rt}/{i:03d}"
            actual = report_dir / "img" / f"{tag}.actual.png"
            if not actual.exists():             # the reference's frames are written above
                cmp.write_png(actual, img)
            if bless:
                cmp.write_png(gpath, img)
            if rt != REF and ref is not None and not ref_failure:
                lim = cmp.limits_for(th, run.scene, rt, "reference")
                if i >= len(ref):
                    checks.append(Check(run.scene, rt, i, "reference", None,
                                        [f"the reference runtime {REF} has no frame {i:03d}"]))
                else:
                    try:
                        c = cmp.compare(ref[i], img, lim["pixel_threshold"], want_map=True)
                    except ValueError as e:
                        checks.append(Check(run.scene, rt, i, "reference", None, [str(e)]))
                    else:
                        diff = report_dir / "img" / f"{tag}.vs-reference.png"
                        cmp.write_png(diff, c.error_map)
                        checks.append(Check(run.scene, rt, i, "reference", c.metrics(), c.failures(lim),
                                            {"expected": f"img/{run.scene}/{REF}/{i:03d}.actual.png",
                                             "actual": f"img/{tag}.actual.png",
                                             "difference": f"img/{tag}.vs-reference.png"}))
            if not gpath.exists():
                checks.append(Check(run.scene, rt, i, "golden", None, [
                    f"no golden {display(gpath)}; "
                    f"bless it with `toonflect verify --scene {run.scene} --runtime {rt} --bless`"]))
                continue
            gold = cmp.read_png(gpath)
            lim = cmp.limits_for(th, run.scene, rt, "golden")
            try:
                c = cmp.compare(gold, img, lim["pixel_threshold"], want_map=True)
            except ValueError as e:
                checks.append(Check(run.scene, rt, i, "golden", None, [str(e)]))
                continue
            gcopy = report_dir / "img" / f"{tag}.golden.png"
            cmp.write_png(gcopy, gold)
            diff = report_dir / "img" / f"{tag}.vs-golden.png"
            cmp.write_png(diff, c.error_map)
            checks.append(Check(run.scene, rt, i, "golden", c.metrics(), c.failures(lim),
                                {"expected": f"img/{tag}.golden.png", "actual": f"img/{tag}.actual.png",
                                 "difference": f"img/{tag}.vs-golden.png"}))
        # golden frames beyond what was rendered: stale (bless removes them) or a missing render
        extra = sorted(p for p in gdir.glob("[0-9][0-9][0-9].png") if int(p.stem) >= len(imgs)) if gdir.is_dir() else []
        for p in extra:
            if bless and int(p.stem) >= run.frames:
                p.unlink()
                continue
            checks.append(Check(run.scene, rt, int(p.stem), "golden", None, [
                f"golden {display(p)} has no rendered frame to compare with ({rt} rendered {len(imgs)} "
                f"frames, the scene has {run.frames})"
                + (f"; remove it or re-bless with `toonflect verify --scene {run.scene} --runtime {rt} --bless`"
                   if int(p.stem) >= run.frames else "")]))
    return checks


def _check_id(c: Check) -> str:
    """The HTML id of a check's full row: c-<scene>-<runtime>-<frame>-<against> (frame -1: "all")."""
    return f"c-{c.scene}-{c.runtime}-{f'{c.frame:03d}' if c.frame >= 0 else 'all'}-{c.against}"


def _thumb(report_dir: Path, src: str, href: str, caption: str, failed: bool) -> str:
    """One linked thumbnail, outlined when it belongs to a failure; "" when its image was not
    written (a frame that did not render has nothing to show)."""
    if not (report_dir / src).is_file():
        return ""
    e = html.escape
    return (f"<a class='thumb {'fail' if failed else 'pass'}' href='#{e(href)}' title='{e(caption)}'>"
            f"<img src='{e(src)}' alt='{e(caption)}'></a>")


def write_report(report_dir: Path, runs: list[SceneRun], checks: list[Check], runtime_names: list[str]) -> Path:
    """build/report/index.html, in this order:
    1. the count of comparisons and of those over threshold;
    2. "Over threshold": every failing check as linked thumbnails (expected, actual,
       difference), or its message when it has no image (a runtime that did not render);
    3. the thumbnail grid: scenes (those with a failure first) x runtimes, each cell the
       frames side by side (the runtime's rendered image), a frame with a failing check and a
       cell with any failure outlined, the worst max diff and FLIP under it; every thumbnail
       links to its full row below (the failing one where there is one);
    4. the full rows: failing checks unfolded, then per scene its frame plan and its passing
       checks, folded. A link to a folded row unfolds it (a line of script, no other).
    Every <img> points at a file written into report_dir/img/."""
    e = html.escape

    def check_html(c: Check, open_: bool) -> str:
        head = f"{e(c.scene)} / {e(c.runtime)}" + (f" / frame {c.frame:03d}" if c.frame >= 0 else "") + f" vs {e(c.against)}"
        status = ("<b class=fail>" + e("; ".join(c.failures)) + "</b>") if c.failures else "<span class=pass>within thresholds</span>"
        figs = e(", ".join(f"{k} {v:.4g}" for k, v in c.metrics.items())) if c.metrics else ""
        imgs = "".join(f"<figure><img src='{e(p)}'><figcaption>{e(role)}</figcaption></figure>" for role, p in c.images.items())
        return (f"<details class=check id='{e(_check_id(c))}'{' open' if open_ else ''}><summary>{head}: {status} "
                f"<code>{figs}</code></summary>{imgs}</details>")

    bad = [c for c in checks if c.failures]
    rows = [f"<h1>toonflect verify</h1><p>{len(checks)} comparisons, "
            f"<b class={'fail' if bad else 'pass'}>{len(bad)} over threshold</b>. Thresholds: tests/golden/thresholds.toml. "
            "Click a picture for its full row.</p>"]
    if bad:
        cards = []
        for c in bad:
            label = f"{c.scene} / {c.runtime}" + (f" / {c.frame:03d}" if c.frame >= 0 else "") + f" vs {c.against}"
            thumbs = "".join(f"<figure>{t}<figcaption>{e(role)}</figcaption></figure>" for role, src in c.images.items()
                             if (t := _thumb(report_dir, src, _check_id(c), f"{label}: {role}", True)))
            cards.append(f"<div class='card fail'><a href='#{e(_check_id(c))}'>{e(label)}</a><br>"
                         + (thumbs or f"<small>{e('; '.join(c.failures))}</small>") + "</div>")
        rows.append("<h2 class=fail id=over-threshold>Over threshold</h2><div class=cards>" + "".join(cards) + "</div>")

    by_cell: dict[tuple[str, str], list[Check]] = {}
    for c in checks:
        by_cell.setdefault((c.scene, c.runtime), []).append(c)
    failing_scenes = {c.scene for c in bad}
    ordered = [r for r in runs if r.scene in failing_scenes] + [r for r in runs if r.scene not in failing_scenes]
    grid = ["<h2 id=grid>Every scene on every runtime</h2><table class=grid><tr><th>scene</th>"
            + "".join(f"<th>{e(r)}</th>" for r in runtime_names) + "</tr>"]
    for run in ordered:
        cells = []
        for rt in runtime_names:
            cs = by_cell.get((run.scene, rt), [])
            fails = [c for c in cs if c.failures]
            thumbs = []
            for i in range(max(run.frames, len(run.images.get(rt) or []))):
                fcs = [c for c in cs if c.frame == i]
                target = next((c for c in fcs if c.failures), None) or next((c for c in fcs if c.against == "golden"), None) \
                    or (fcs[0] if fcs else None)
                src = f"img/{run.scene}/{rt}/{i:03d}.actual.png"
                if target is not None:
                    thumbs.append(_thumb(report_dir, src, _check_id(target), f"{run.scene} / {rt} / frame {i:03d}",
                                         any(c.failures for c in fcs)))
            worst = max((c.metrics["max_abs"] for c in cs if c.metrics), default=0)
            flip = max((c.metrics["flip_mean"] for c in cs if c.metrics), default=0.0)
            # failures without a thumbnail of their own (a runtime that did not render, a missing frame)
            whole = [c for c in fails if c.frame < 0 or not (report_dir / f"img/{run.scene}/{rt}/{c.frame:03d}.actual.png").is_file()]
            note = "".join(f"<br><a class=fail href='#{e(_check_id(c))}'>{e(c.against)}: {e(c.failures[0][:80])}</a>" for c in whole)
            cells.append(f"<td class={'fail' if fails else 'pass'}><div class=thumbs>{''.join(thumbs)}</div>"
                         f"<small>{'FAIL' if fails else 'ok'}, max diff {worst}, FLIP {flip:.4f}</small>{note}</td>")
        grid.append(f"<tr><th><a href='#{e(run.scene)}'>{e(run.scene)}</a></th>{''.join(cells)}</tr>")
    grid.append("</table>")
    rows += grid
    if bad:
        rows.append("<h2 class=fail>Over threshold: full rows</h2>" + "".join(check_html(c, True) for c in bad))
    for run in runs:
        rows.append(f"<h2 id='{e(run.scene)}'>{e(run.scene)}</h2>")
        rows.append(f"<details><summary>frame plan: passes run and skipped, variants</summary>"
                    f"<pre>{e(json.dumps(run.plan_summary, indent=1))}</pre></details>")
        rows.extend(check_html(c, False) for c in checks if c.scene == run.scene and not c.failures)
    style = ("body{font-family:sans-serif;margin:1em} .fail{color:#b00} .pass{color:#070}"
             " td,th{border:1px solid #ccc;padding:4px 8px} table{border-collapse:collapse}"
             " details.check{margin:2px 0} figure{display:inline-block;margin:4px}"
             " img{image-rendering:pixelated;border:1px solid #888} summary{cursor:pointer}"
             " table.grid td{vertical-align:top} td.fail{background:#fee;outline:2px solid #d00}"
             " .thumbs{display:grid;grid-template-columns:repeat(2,56px);gap:3px}"
             " .thumb img{width:56px;height:auto;display:block;image-rendering:auto}"
             " .card .thumb img{width:96px} .thumb.fail img{outline:3px solid #d00;outline-offset:-1px}"
             " .cards{display:flex;flex-wrap:wrap;gap:8px} .card{border:2px solid #d00;padding:4px;background:#fee}"
             " .card figure{margin:2px} .card figcaption{font-size:small}")
    # a link to a folded row unfolds it
    script = ("<script>function openTarget(){const d=document.getElementById(decodeURIComponent(location.hash.slice(1)));"
              "if(d&&d.tagName==='DETAILS'){d.open=true;d.scrollIntoView()}}"
              "addEventListener('hashchange',openTarget);openTarget()</script>")
    path = report_dir / "index.html"
    path.write_text(f"<!doctype html><meta charset=utf-8><title>toonflect verify</title><style>{style}</style>"
                    f"{''.join(rows)}{script}\n")
    return path
