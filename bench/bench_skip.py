#!/usr/bin/env python3
"""Skip benchmark: the frame-time gain of each skip rule of the planner, apart from the outline radius.

What it measures. `planner.decide(scene, skip=False)` (the CLI's `--no-skip`) culls nothing
AND gives the outline technique its widest search radius (`outline.WIDEST`), so "no-skip
minus skip" mixes two effects. Here every comparison of skip with no-skip holds the radius
fixed at the one the skipping plan chooses (`planner.decide(scene).radius_variant`, passed to
both sides as `render_scene(..., radius=...)`), and the radius effect is measured on its own:
no-skip at the chosen radius against no-skip at the widest, and skip at the chosen radius
against skip at the widest.

Rows. One row per skip rule, on an edited copy of a canonical scene (the TOML data edited,
written to the scratch folder; the copy keeps the scene's name) in which that rule is the
only one that culls anything: every skipped draw or pass of the skip plan, in every frame,
carries the row's reason, lies inside a view whose shade pass the graph culled (moot), or is
a pass the graph culled because nothing kept reads it (the consequence of the rule). Then
one row per canonical scene as it is (all rules together). Where a canonical scene as it is
already isolates a rule (planar-mirror, curved-reflectors), the rule row is that scene, and
the measurement is shared. Configurations whose FrameScripts are identical (a scene where
skipping culls nothing, a radius no outline pass uses) are rendered once and shared.

Checks, before any timing (fail loudly, exit status 1): the no-skip plan skips nothing; the
skip plan lists the row's reason in every frame and nothing else (as above); both sides use
the same radius; and on every runtime the skip and no-skip images are identical
(np.array_equal, every frame), as are the images at the chosen radius and at the widest.

How. `toonflect_harness.render.render_scene(spec, [runtime], out, skip=, radius=)` per
execution, on vulkan-spirv and gles-glsl310es (or --runtime). After one check round (not
timed), every configuration is rendered N times (--runs, default 5), interleaved: each run
renders every configuration once, starting at the next configuration, so that a slow spell
of the shared machine falls on all alike. Per execution: the mean over the frames after the
first (frame 0 includes the JIT warm-up) of the frame's wall time (`frame_ms`, the headline)
and of the sum of its passes' GPU timestamps (`gpu_ms`; a frame with a pass that has no
timestamp counts as none). Per side min / median / max over executions. Gain = median
(no-skip) - median (skip), in ms and as % of the no-skip median; its whiskers are the widest
difference the two sides' ranges allow (min(no-skip) - max(skip) to max(no-skip) - min(skip)),
"within noise" when they include 0. Passes and draws run per frame (mean over frames) come
from the plan summary.

Writes docs/figures/skip.md (tables per runtime: rules, canonical scenes, radius effect;
date, machine, tool versions, the command) and docs/figures/skip.png (bar chart of the frame
time gains with whiskers; needs matplotlib); --no-write writes neither (tests); --json FILE
the numbers.

    .venv/bin/python bench/bench_skip.py [--runs 5] [--runtime R]... [--out SCRATCH] [--json FILE] [--no-write]
"""
from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import numpy as np

from _common import ROOT, figure_header, figure_meta, scene_variant_text, spread, toml_dumps   # noqa: E402  (sets sys.path)

from toonflect.paths import TARGETS                     # noqa: E402
from toonflect_harness import planner, render, runtimes   # noqa: E402
from toonflect_harness.scene import parse_scene         # noqa: E402
from toonflect_harness.scenes import SCENES_DIR, canonical, resolve_scene   # noqa: E402
from toonflect_harness.techniques.outline import WIDEST   # noqa: E402
from toonflect_harness.techniques.transparent import screen_rect   # noqa: E402

RUNTIMES = ("vulkan-spirv", "gles-glsl310es")
FIGURES = ROOT / "docs" / "figures"
METRICS = ("frame_ms", "gpu_ms")


class NotLossless(AssertionError):
    """Skip and no-skip (or two radii) rendered different images: a skip rule is wrong."""


class BadPlan(AssertionError):
    """A row's plans are not what the row claims (the rule did not fire, another one did, ...)."""


# ------------------------------------------------------------------------ the rows
def _obj(d: dict, name: str) -> dict:
    return next(o for o in d["objects"] if o["name"] == name)


def _params(d: dict, name: str, **kw) -> None:
    _obj(d, name).setdefault("params", {}).update(kw)


def _transform(d: dict, name: str, **kw) -> None:
    _obj(d, name).setdefault("transform", {}).update(kw)


def _drop(d: dict, *names: str) -> None:
    d["objects"] = [o for o in d["objects"] if o["name"] not in names]


def _keep_clear_of(glass: str):
    """Edit: keep only the objects whose screen rectangle never meets `glass`'s (and that stay
    in the view frustum), in every frame: nothing drawn then lies behind the glass."""
    def edit(d: dict) -> None:
        scene = parse_scene(toml_dumps(d), SCENES_DIR / f"{d['name']}.toml")
        drop = set()
        for f in range(scene.frames):
            vp = scene.projection(f) @ scene.view(f)
            g = screen_rect(vp, *scene.world_bounds(glass, f))
            for o in scene.objects:
                if o.name == glass:
                    continue
                r = screen_rect(vp, *scene.world_bounds(o, f))
                outside = r[2] < -1 or r[0] > 1 or r[3] < -1 or r[1] > 1
                if outside or (g[0] <= r[2] and r[0] <= g[2] and g[1] <= r[3] and r[1] <= g[3]):
                    drop.add(o.name)
        _drop(d, *drop)
    return edit


def _no_outlines(d: dict) -> None:
    for o in d["objects"]:
        if "outline_width" in o.get("params", {}):
            o["params"]["outline_width"] = 0


@dataclass
class Case:
    key: str                        # short id (file names, JSON)
    label: str                      # what the row measures
    scene: str                      # canonical scene
    copy: str                       # how the copy differs from it ("as it is")
    edit: Callable[[dict], None] | None = None
    claim: tuple[str, ...] = ()     # reasons the skip plan must give, every frame (rule rows)
    kind: str = "rule"              # "rule" | "scene"


RULES = (
    Case("typev-away", "type V surface faces away: no reflection / transmission image", "reflectors",
         "pane_b turned away (rotate_deg [-90, 0, 0]); the other reflectors removed",
         lambda d: (_drop(d, "mirror_a", "chrome_c", "copper_d"), _transform(d, "pane_b", rotate_deg=[-90.0, 0.0, 0.0])),
         ("the surface faces away from the camera",)),
    Case("glass-flatten", "nothing drawn lies behind the glass: no flatten pass", "car-windshield",
         "only the objects whose screen rectangle never meets the windshield's", _keep_clear_of("windshield"),
         ("nothing drawn lies behind the glass",)),
    Case("glass-nothing", "glass with highlight and flatten off draws nothing", "car-windshield",
         "windshield highlight = false, flatten = false",
         lambda d: _params(d, "windshield", highlight=False, flatten=False),
         ("the glass draws nothing",)),
    Case("glass-highlight", "glass highlight off: no highlight pass", "car-windshield",
         "windshield highlight = false (flatten stays on)",
         lambda d: _params(d, "windshield", highlight=False),
         ("its highlight is off",)),
    Case("mirror-away", "mirror faces away: no reflection image", "planar-mirror", "as it is (back_mirror)",
         None, ("the mirror faces away from the camera",)),
    Case("mirror-frustum", "mirror outside the view frustum: no reflection image", "planar-mirror",
         "back_mirror turned to face the camera (rotate_deg [-90, 0, 0]), still behind it",
         lambda d: _transform(d, "back_mirror", rotate_deg=[-90.0, 0.0, 0.0]),
         ("outside the view frustum",)),
    Case("object-frustum", "object outside the view frustum: one draw less", "toon-basics",
         "post moved behind the camera (translate [0.9, 0.8, 9.0])",
         lambda d: _transform(d, "post", translate=[0.9, 0.8, 9.0]),
         ("outside the view frustum",)),
    Case("behind-plane", "draws wholly behind the reflection plane", "curved-reflectors", "as it is",
         None, ("wholly behind the reflection plane",)),
    Case("no-outline", "nothing drawn has an outline: no outline passes", "toon-basics",
         "outline_width = 0 on every object", _no_outlines, ("has an outline",)),
)


def scene_cases() -> tuple[Case, ...]:
    return tuple(Case(f"scene-{s}", s, s, "as it is", None, (), "scene") for s in canonical())


def all_cases() -> tuple[Case, ...]:
    return RULES + scene_cases()


# ------------------------------------------------------------------------ plans
def _short(why: str) -> str:
    if why.startswith("culled:"):
        return "pass culled by the graph"
    if why.startswith("nothing drawn in ") and why.endswith(" has an outline"):
        return "nothing drawn has an outline"
    return why


def frame_skips(fp: planner.FramePlan) -> dict:
    """The skip entries of one frame plan, sorted: `graph` (passes the graph culled: nothing
    kept reads them), `moot` (entries inside a view whose shade pass the graph culled: they
    save nothing of their own), `effective` (the rest: what the rules themselves culled)."""
    culled = {n.name for n in fp.graph.order if not n.kept}
    dead = {v.name for v in fp.views.values() if v.pass_name("shade") in culled}
    out = {"graph": [], "moot": [], "effective": []}
    for s in fp.skipped:
        what, why = s.split(": ", 1)
        if why.startswith("culled:"):
            out["graph"].append(s)
            continue
        pname = what.split(" draw ")[0]
        views = [v for v in fp.views if v != "main" and pname.startswith(v + ".")]
        view = max(views, key=len) if views else "main"
        out["moot" if view in dead else "effective"].append(s)
    return out


def check_plans(case: Case, skip_plan: planner.Plan, noskip_plan: planner.Plan) -> list[dict]:
    """BadPlan unless: the no-skip plan skips nothing; the radius is the same on both sides;
    for a rule row, every frame lists the claimed reason and nothing else that saves work.
    Returns the per-frame skip entries (frame_skips)."""
    at = f"{case.key} ({case.scene}, {case.copy})"
    for i, fp in enumerate(noskip_plan.frames):
        if fp.skipped:
            raise BadPlan(f"{at}: the no-skip plan skips something in frame {i}: {fp.skipped[:3]}")
    if skip_plan.radius_variant != noskip_plan.radius_variant:
        raise BadPlan(f"{at}: radius {skip_plan.radius_variant} with skip, {noskip_plan.radius_variant} without")
    frames = [frame_skips(fp) for fp in skip_plan.frames]
    for i, fs in enumerate(frames):
        for c in case.claim:
            if not any(c in s.split(": ", 1)[1] for s in fs["effective"]):
                raise BadPlan(f"{at}: frame {i} of the skip plan does not skip for {c!r}; it skips: {skip_plan.frames[i].skipped}")
        if case.claim:
            other = [s for s in fs["effective"] if not any(c in s.split(": ", 1)[1] for c in case.claim)]
            if other:
                raise BadPlan(f"{at}: not isolated: frame {i} of the skip plan also skips {other}")
    return frames


def skip_summary(frames: list[dict]) -> dict:
    """{reason: mean entries per frame}, effective ones, then the graph's, then the moot ones."""
    n = len(frames) or 1
    out: dict[str, float] = {}
    for kind in ("effective", "graph", "moot"):
        for fs in frames:
            for s in fs[kind]:
                k = _short(s.split(": ", 1)[1]) + (" (inside a culled view)" if kind == "moot" else "")
                out[k] = out.get(k, 0.0) + 1.0 / n
    return out


def scene_spec(case: Case, scratch: Path) -> Path:
    """The scene file a case renders: the canonical file, or its edited copy written to
    `scratch`/scenes/<key>.toml."""
    src = SCENES_DIR / f"{case.scene}.toml"
    if case.edit is None:
        return src
    path = Path(scratch) / "scenes" / f"{case.key}.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(scene_variant_text(src, case.edit))
    return path


def sides_of(chosen: str) -> list[tuple[str, bool, str]]:
    """(side, skip, radius) of a row: skip and no-skip at the chosen radius, and (when it is
    not the widest) both at the widest, for the radius effect."""
    out = [("skip", True, chosen), ("noskip", False, chosen)]
    if chosen != WIDEST:
        out += [("skip_widest", True, WIDEST), ("noskip_widest", False, WIDEST)]
    return out


# ------------------------------------------------------------------------ configurations
@dataclass
class Config:
    """One rendered configuration: a scene file planned with `skip` and `radius`."""
    spec: Path
    skip: bool
    radius: str
    summary: dict
    digest: str
    index: int = 0
    samples: dict = field(default_factory=dict)      # runtime -> [{"frame_ms", "gpu_ms"}]
    images: dict = field(default_factory=dict)       # runtime -> frames (check round)
    devices: dict = field(default_factory=dict)
    deterministic: dict = field(default_factory=dict)

    @property
    def per_frame(self) -> dict:
        fr = self.summary["frames"]
        return {"passes": float(np.mean([len(f["passes"]) for f in fr])), "draws": float(np.mean([f["draws"] for f in fr]))}


def _digest(em: planner.Emitted) -> str:
    h = hashlib.sha256(json.dumps(em.script, sort_keys=True, default=str).encode())
    for k in sorted(em.blobs):
        h.update(k.encode() + b"\0" + hashlib.sha256(em.blobs[k]).digest())
    return h.hexdigest()


def frame_sample(frames: list[dict]) -> dict:
    """One execution's numbers: means over the frames after the first. A frame's GPU time is
    the sum of its passes' timestamps, None when a pass has none (then the execution's too)."""
    fs = frames[1:] or frames
    gpu = [sum(p["gpu_ms"] for p in f["passes"]) if f["passes"] and all(p["gpu_ms"] is not None for p in f["passes"])
           else None for f in fs]
    return {"frame_ms": float(np.mean([f["frame_ms"] for f in fs])),
            "gpu_ms": float(np.mean(gpu)) if None not in gpu else None}


def check_lossless(what: str, runtime: str, a: list, b: list) -> None:
    """NotLossless unless both frame lists are identical, pixel for pixel."""
    if len(a) != len(b):
        raise NotLossless(f"{what} on {runtime}: {len(a)} frames against {len(b)}")
    for i, (x, y) in enumerate(zip(a, b)):
        if not np.array_equal(x, y):
            n = int(np.any(np.asarray(x) != np.asarray(y), axis=-1).sum()) if np.shape(x) == np.shape(y) else -1
            raise NotLossless(f"{what} on {runtime}: frame {i} differs ({n} pixels"
                              f"{'' if n >= 0 else ', another size'}): the skip is not lossless")


def gain(base: dict | None, other: dict | None) -> dict | None:
    """base - other from two spreads: {"ms" (median - median), "pct" (of base's median), "low",
    "high" (the widest the ranges allow), "within_noise"}."""
    if base is None or other is None:
        return None
    ms = base["median"] - other["median"]
    low, high = base["min"] - other["max"], base["max"] - other["min"]
    return {"ms": ms, "pct": 100.0 * ms / base["median"] if base["median"] else float("nan"),
            "low": low, "high": high, "within_noise": low <= 0.0 <= high}


# ------------------------------------------------------------------------ the bench
def measure(cases=None, runs: int = 5, runtime_names=RUNTIMES, scratch: Path | None = None,
            log=lambda *a: print(*a, file=sys.stderr)) -> dict:
    """Plan, check, render and time every case (default all_cases()). Returns
    {"runtimes", "runs", "devices", "rows": [...]}; raises BadPlan / NotLossless, SystemExit
    when a runtime fails to render."""
    cases = list(all_cases() if cases is None else cases)
    if scratch is not None:
        return _measure(cases, runs, runtime_names, Path(scratch), log)
    with tempfile.TemporaryDirectory(prefix="toonflect-skip-") as tmp:
        return _measure(cases, runs, runtime_names, Path(tmp), log)


def _measure(cases, runs, runtime_names, scratch: Path, log) -> dict:
    rts = []
    for name in runtime_names:
        ok, why = runtimes.RUNTIMES[name].available()
        if ok:
            rts.append(name)
        else:
            log(f"{name} unavailable ({why}), left out")
    if not rts:
        raise SystemExit(f"none of {', '.join(runtime_names)} is available")
    manifest = planner.Manifest(TARGETS)
    configs: dict[str, Config] = {}

    def config(spec: Path, skip: bool, radius: str) -> tuple[Config, planner.Plan]:
        """The configuration that renders this plan (an earlier one when the FrameScript is the
        same: e.g. two scenes whose skip plans cull the same, for other reasons), and the plan."""
        plan = planner.decide(resolve_scene(str(spec)), skip=skip, radius=radius)
        em = planner.emit(plan, manifest)
        d = _digest(em)
        if d not in configs:
            configs[d] = Config(spec, skip, radius, em.summary, d, len(configs), {rt: [] for rt in rts})
        return configs[d], plan

    rows = []
    for case in cases:
        spec = scene_spec(case, scratch)
        chosen = planner.decide(resolve_scene(str(spec))).radius_variant
        sides, plans = {}, {}
        for side, skip, radius in sides_of(chosen):
            sides[side], plans[side] = config(spec, skip, radius)
            if plans[side].radius_variant != radius:
                raise BadPlan(f"{case.key}: {side} planned with radius {plans[side].radius_variant}, not {radius}")
        frames = check_plans(case, plans["skip"], plans["noskip"])
        rows.append({"case": case, "spec": spec, "radius": chosen, "sides": sides, "skips": skip_summary(frames),
                     "radii": {side: plan.radius_variant for side, plan in plans.items()},
                     "frames": len(frames)})
    order = sorted(configs.values(), key=lambda c: c.index)
    log(f"{len(rows)} rows, {len(order)} distinct configurations x {len(rts)} runtimes, "
        f"1 check round + {runs} timed run(s)")

    def execute(c: Config, rt: str):
        run = render.render_scene(str(c.spec), [rt], scratch / "render" / f"c{c.index}", skip=c.skip, radius=c.radius,
                                  log=lambda *a: None)
        if rt in run.errors:
            raise SystemExit(f"{c.spec} (skip={c.skip}, radius={c.radius}) on {rt}: {run.errors[rt]}")
        if run.plan_summary != c.summary:
            raise BadPlan(f"{c.spec}: render_scene planned another frame than the bench (skip={c.skip}, radius={c.radius})")
        return run

    for c in order:                                   # the check round: not timed
        for rt in rts:
            run = execute(c, rt)
            c.images[rt], c.devices[rt], c.deterministic[rt] = run.images[rt], run.timings[rt]["device"], True
    for row in rows:
        s, key = row["sides"], row["case"].key
        row["lossless"] = {}
        for rt in rts:
            check_lossless(f"{key}: skip against no-skip at radius {row['radius']}", rt,
                           s["skip"].images[rt], s["noskip"].images[rt])
            if "skip_widest" in s:
                check_lossless(f"{key}: no-skip at {row['radius']} against {WIDEST}", rt,
                               s["noskip"].images[rt], s["noskip_widest"].images[rt])
                check_lossless(f"{key}: skip at {row['radius']} against {WIDEST}", rt,
                               s["skip"].images[rt], s["skip_widest"].images[rt])
            row["lossless"][rt] = True
    log("lossless: every row's images identical on " + ", ".join(rts))

    for r in range(runs):                             # interleaved, each run starting at another configuration
        k = r % len(order)
        for c in order[k:] + order[:k]:
            for rt in rts:
                run = execute(c, rt)
                c.samples[rt].append(frame_sample(run.timings[rt]["frames"]))
                if not all(np.array_equal(a, b) for a, b in zip(c.images[rt], run.images[rt])):
                    c.deterministic[rt] = False
                    log(f"{c.spec.name} (skip={c.skip}, radius={c.radius}) / {rt}: run {r + 1} rendered another image")
        log(f"run {r + 1}/{runs} done")

    devices = {}
    for c in order:
        devices.update(c.devices)
    return {"runtimes": rts, "runs": runs, "devices": devices, "rows": [_row_result(row, rts) for row in rows]}


def _row_result(row: dict, rts: list[str]) -> dict:
    case, sides = row["case"], row["sides"]
    out = {"key": case.key, "label": case.label, "kind": case.kind, "scene": case.scene, "copy": case.copy,
           "claim": list(case.claim), "radius": row["radii"], "chosen_radius": row["radius"],
           "skips_per_frame": row["skips"], "frames": row["frames"], "lossless": row["lossless"],
           "same_framescript": sides["skip"] is sides["noskip"],
           "configs": {k: c.index for k, c in sides.items()},
           "per_frame": {k: c.per_frame for k, c in sides.items()},
           "deterministic": {rt: all(c.deterministic[rt] for c in sides.values()) for rt in rts},
           "timings": {}, "gain": {}, "radius_effect": {}}
    for rt in rts:
        t = {k: {m: spread([s[m] for s in c.samples[rt]]) for m in METRICS} for k, c in sides.items()}
        out["timings"][rt] = t
        out["gain"][rt] = {m: gain(t["noskip"][m], t["skip"][m]) for m in METRICS}
        if "skip_widest" in t:
            out["radius_effect"][rt] = {m: {"noskip": gain(t["noskip_widest"][m], t["noskip"][m]),
                                            "skip": gain(t["skip_widest"][m], t["skip"][m]),
                                            "both": gain(t["noskip_widest"][m], t["skip"][m])} for m in METRICS}
    return out


# ------------------------------------------------------------------------ figures
def _ms(s: dict | None) -> str:
    return "-" if s is None else f"{s['median']:.2f} ({s['min']:.2f}-{s['max']:.2f})"


def _gain(g: dict | None, pct: bool = True) -> str:
    if g is None:
        return "-"
    txt = f"{g['ms']:+.2f} [{g['low']:+.2f}, {g['high']:+.2f}]"
    if pct:
        txt += f" ({g['pct']:+.1f}%)"
    return txt + (" ~noise" if g["within_noise"] else "")


def _num(x: float) -> str:
    return f"{x:.3g}"


def _skips(row: dict) -> str:
    return "; ".join(f"{_num(n)}x {k}" for k, n in row["skips_per_frame"].items()) or "nothing"


def skip_table(res: dict, rt: str, kind: str) -> list[str]:
    head = ["rule" if kind == "rule" else "scene", *(["scene copy"] if kind == "rule" else []),
            "skipped per frame (skip side)", "radius", "passes / frame: skip, no-skip", "draws / frame: skip, no-skip",
            "frame ms, skip", "frame ms, no-skip", "gain, frame ms", "gain, GPU ms", "images identical"]
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for r in res["rows"]:
        if r["kind"] != kind:
            continue
        t, g, pf = r["timings"][rt], r["gain"][rt], r["per_frame"]
        same = r["same_framescript"]
        cells = [f"**{r['label']}**" if kind == "rule" else f"**{r['scene']}**",
                 *([f"{r['scene']}: {r['copy']}"] if kind == "rule" else []), _skips(r), r["chosen_radius"],
                 f"{_num(pf['skip']['passes'])}, {_num(pf['noskip']['passes'])}",
                 f"{_num(pf['skip']['draws'])}, {_num(pf['noskip']['draws'])}",
                 _ms(t["skip"]["frame_ms"]), _ms(t["noskip"]["frame_ms"]),
                 "0 (same FrameScript)" if same else _gain(g["frame_ms"]),
                 "0 (same FrameScript)" if same else _gain(g["gpu_ms"]),
                 "yes" if r["lossless"].get(rt) else "NO"]
        rows.append("| " + " | ".join(cells) + " |")
    return rows


def radius_table(res: dict, rt: str) -> list[str]:
    head = ["row", "chosen radius", "no-skip at chosen", f"no-skip at {WIDEST}", "radius effect, no-skip",
            "skip at chosen", f"skip at {WIDEST}", "radius effect, skip", f"`--no-skip` ({WIDEST}) - skip: both effects"]
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    seen = set()
    for r in sorted(res["rows"], key=lambda r: r["kind"] != "scene"):
        cfg = tuple(sorted(r["configs"].values()))
        if cfg in seen:                   # a rule row that is a canonical scene as it is
            continue
        seen.add(cfg)
        name = r["scene"] if r["kind"] == "scene" else f"{r['label']} ({r['scene']} copy)"
        t, e = r["timings"][rt], r["radius_effect"].get(rt)
        if e is None:
            rows.append("| " + " | ".join([name, r["chosen_radius"], _ms(t["noskip"]["frame_ms"]), "(the same)", "-",
                                            _ms(t["skip"]["frame_ms"]), "(the same)", "-", _gain(r["gain"][rt]["frame_ms"])]) + " |")
            continue
        same_s = r["configs"]["skip"] == r["configs"]["skip_widest"]
        rows.append("| " + " | ".join([
            name, r["chosen_radius"], _ms(t["noskip"]["frame_ms"]), _ms(t["noskip_widest"]["frame_ms"]),
            _gain(e["frame_ms"]["noskip"]), _ms(t["skip"]["frame_ms"]), _ms(t["skip_widest"]["frame_ms"]),
            "0 (same FrameScript: no outline pass)" if same_s else _gain(e["frame_ms"]["skip"]),
            _gain(e["frame_ms"]["both"])]) + " |")
    return rows


def write_markdown(res: dict, path: Path, meta: dict, plot_name: str | None = "skip.png") -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    lines = [
        *figure_header("Skip rules: frame-time gain of each, apart from the outline radius", "bench/bench_skip.py",
                       meta, " (shared: the numbers are noisy, hence min / median / max)")[:-1],
        *([f"Load average (1 min) at the start and the end of the run: {meta['load'][0]:.2f}, {meta['load'][1]:.2f}."]
          if meta.get("load") else []),
        "",
        f"`--no-skip` culls nothing **and** plans the widest outline search radius ({WIDEST}), so comparing it "
        f"with the skipping plan mixes two effects. Here the radius is held fixed: both sides of every skip "
        f"row render at the radius the skipping plan chooses (`planner.decide(scene).radius_variant`, forced "
        f"with `render_scene(..., radius=)`), so the gain is the skip rules' alone; the radius effect is "
        f"reported in its own table (no-skip at the chosen radius against no-skip at {WIDEST}, and skip "
        f"against skip), next to the mixed `--no-skip` comparison. Rule rows are edited copies of a "
        f"canonical scene in which that rule is the only one that culls anything: every other skip entry lies "
        f"inside a view the graph culled as a consequence (moot), or is such a culled pass. Before timing, "
        f"every row was checked: the no-skip plan skips nothing, the skip plan gives the row's reason in every "
        f"frame, both sides use the same radius, and skip, no-skip and both radii render identical images "
        f"(np.array_equal, every frame) on each runtime.",
        "",
        f"{res['runs']} timed execution(s) per configuration and runtime (after one untimed check round), "
        f"interleaved (each run starting at the next configuration); per execution the mean over the frames "
        f"after the first; times are median (min-max) over executions, ms. \"frame ms\" is the frame's wall "
        f"time (uniform upload to the end of the readback), the headline; \"GPU ms\" the sum of the per-pass "
        f"timestamp queries (GLES: timer queries around the draws, not the clears). Gain = median(no-skip) - "
        f"median(skip), ms [whiskers: min(no-skip) - max(skip), max(no-skip) - min(skip)] (% of the no-skip "
        f"median); \"~noise\": the whiskers include 0. Skipped per frame: the skip plan's entries, mean per "
        f"frame. Configurations with identical FrameScripts are rendered once (gain 0 by construction).",
        "",
    ]
    for rt in res["runtimes"]:
        rule = [r for r in res["rows"] if r["kind"] == "rule" and not r["same_framescript"]]
        noisy = [r["key"] for r in rule if r["gain"][rt]["frame_ms"]["within_noise"]]
        lines += [f"## {rt}", "", f"Device: {res['devices'].get(rt, '?')}.", "", "### One rule at a time", "",
                  *skip_table(res, rt, "rule"), "",
                  f"Frame-time gain within noise (whiskers include 0) on {len(noisy)} of {len(rule)} rule rows"
                  + (f": {', '.join(noisy)}." if noisy else "."), "",
                  "### Canonical scenes as they are (all rules together)", "",
                  *skip_table(res, rt, "scene"), "", f"### Outline radius: the chosen one against {WIDEST}", "",
                  *radius_table(res, rt), ""]
    nondet = [f"{r['key']} on {rt}" for r in res["rows"] for rt, ok in r["deterministic"].items() if not ok]
    if nondet:
        lines += ["Rendered another image in a timed run than in the check round: " + ", ".join(nondet) + ".", ""]
    if plot_name:
        lines += [f"![frame-time gain per skip rule, canonical scene and radius, per runtime]({plot_name})", ""]
    path.write_text("\n".join(lines))
    return path


def _bars(res: dict) -> tuple[list, list]:
    """(skip bars, radius bars): (label, colour, {runtime: gain or None (same FrameScript)})."""
    rts = res["runtimes"]
    skip, radius = [], []
    for kind, colour in (("rule", "tab:blue"), ("scene", "0.45")):
        for r in res["rows"]:
            if r["kind"] == kind:
                where = r["scene"] + (" as it is" if r["copy"].startswith("as it is") else " copy")
                label = r["label"] + f"\n({where})" if kind == "rule" else f"{r['scene']} as it is (all rules)"
                skip.append((label, colour,
                             {rt: None if r["same_framescript"] else r["gain"][rt]["frame_ms"] for rt in rts}))
    for r in res["rows"]:
        if r["kind"] == "scene" and all(rt in r["radius_effect"] for rt in rts):
            for side, colour in (("noskip", "tab:orange"), ("skip", "tab:red")):
                same = r["configs"][side] == r["configs"][f"{side}_widest"]
                radius.append((f"{r['scene']}: {side.replace('noskip', 'no-skip')} {WIDEST} vs {r['chosen_radius']}", colour,
                               {rt: None if same else r["radius_effect"][rt]["frame_ms"][side] for rt in rts}))
    return skip, radius


def plot(res: dict, path: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch
    groups = [g for g in _bars(res) if g]
    rts = res["runtimes"]
    fig, axes = plt.subplots(len(groups), len(rts), figsize=(5.4 * len(rts) + 3.2, 0.38 * sum(map(len, groups)) + 2.2),
                             squeeze=False, sharey="row", gridspec_kw={"height_ratios": [len(g) + 1.5 for g in groups]})
    for gi, bars in enumerate(groups):
        y = np.arange(len(bars))[::-1]
        for ax, rt in zip(axes[gi], rts):
            for yi, (label, colour, gs) in zip(y, bars):
                g = gs[rt]
                if g is None:
                    ax.text(0, yi, " 0: same FrameScript", va="center", fontsize=6.5, color="0.35")
                    continue
                ax.barh([yi], [g["ms"]], color=colour, height=0.62, alpha=0.4 if g["within_noise"] else 0.9)
                ax.errorbar([g["ms"]], [yi], xerr=[[g["ms"] - g["low"]], [g["high"] - g["ms"]]], fmt="none",
                            ecolor="0.15", capsize=2.5, lw=0.9)
                ax.text(max(g["high"], 0), yi, f" {g['pct']:+.0f}%", va="center", fontsize=6.5)
            ax.axvline(0, color="0.2", lw=0.8)
            ax.grid(axis="x", alpha=0.3)
            ax.margins(x=0.12, y=0.5 / len(bars))
            ax.tick_params(axis="x", labelsize=7.5)
            what = "skip gain, radius held fixed" if gi == 0 else "radius effect alone"
            ax.set_title(f"{rt}: {what}", fontsize=9)
            ax.set_xlabel("frame ms saved (median - median; whiskers: min/max of the two sides)", fontsize=7.5)
        axes[gi][0].set_yticks(y, [b[0] for b in bars], fontsize=7)
    fig.legend(handles=[Patch(color="tab:blue", label="one skip rule"),
                        Patch(color="0.45", label="canonical scene, all rules"),
                        Patch(color="tab:orange", label=f"no-skip at {WIDEST} vs the chosen radius"),
                        Patch(color="tab:red", label=f"skip at {WIDEST} vs the chosen radius"),
                        Patch(color="0.6", alpha=0.4, label="pale: within noise (whiskers include 0)")],
               loc="lower center", ncol=5, fontsize=7.5, frameon=False)
    fig.suptitle(f"Skip rules: frame-time gain (wall ms per frame), {res['runs']} run(s) per configuration", fontsize=11)
    fig.tight_layout(rect=(0, 0.035, 1, 1))
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    return Path(path)


def _finite(x):
    """JSON without NaN/Infinity (they become null)."""
    if isinstance(x, float):
        return x if math.isfinite(x) else None
    if isinstance(x, dict):
        return {k: _finite(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_finite(v) for v in x]
    return x


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--runtime", action="append", help=f"default: {', '.join(RUNTIMES)}")
    ap.add_argument("--out", type=Path, help="scratch folder for scene copies and renders (default: a temporary one)")
    ap.add_argument("--json", type=Path, help="write the numbers here")
    ap.add_argument("--no-write", action="store_true", help="do not write docs/figures/skip.md and skip.png")
    a = ap.parse_args(argv)
    load = os.getloadavg()[0]
    try:
        res = measure(runs=a.runs, runtime_names=a.runtime or RUNTIMES, scratch=a.out)
    except (BadPlan, NotLossless) as e:
        raise SystemExit(f"bench_skip: {type(e).__name__}: {e}")
    meta = dict(figure_meta(res["devices"]), load=[load, os.getloadavg()[0]])
    for rt in res["runtimes"]:
        print(f"\n{rt}\n" + "\n".join(skip_table(res, rt, "rule") + [""] + skip_table(res, rt, "scene")
                                     + [""] + radius_table(res, rt)))
    if not a.no_write:
        try:
            png = plot(res, FIGURES / "skip.png")
        except ImportError as e:
            print(f"no plot ({e}): install matplotlib into .venv", file=sys.stderr)
            png = None
        md = write_markdown(res, FIGURES / "skip.md", meta, png.name if png else None)
        print(f"\nwrote {md}" + (f" and {png}" if png else ""), file=sys.stderr)
    if a.json:
        a.json.write_text(json.dumps(_finite({"meta": meta, **res}), indent=1))


if __name__ == "__main__":
    main()
