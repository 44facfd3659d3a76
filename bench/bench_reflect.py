#!/usr/bin/env python3
"""Reflection benchmark: run time against error of the reflection (and transmission) texture's resolution.

For each reflecting scene (planar-mirror, curved-reflectors, water, reflectors) the reflectors'
`reflection_scale` is swept over 1, 1/2 and 1/4 of the frame size (set on every object whose
technique has the param, in an edited copy of the scene TOML; the scene keeps its name), and
for scenes with curved mirrors `fov_deg` over 90, 120 and 150 at scale 1. A scene with a type V
surface (technique with a `transmission_scale` param: reflect_transmit, whose second offscreen
image is the scene behind the surface) sweeps that image too: the reflection-scale rows
("scale s") keep transmission 1; "transmission s" rows set transmission_scale s with reflection
1; "both s" rows set both to s (s over the same scales but 1); the fov rows keep transmission 1.
The table's transmission column says "—" for scenes without a type V surface. Every
configuration is rendered N times (default 5) on vulkan-spirv and gles-glsl310es, interleaved,
each run starting at another configuration, so that a slow spell of the shared machine falls on
all configurations alike (configurations that plan the same render are one row, their labels
joined by "="). Per execution the frame time is the mean over the frames after the first
(frame 0 includes the JIT warm-up): "GPU" the sum of the per-pass timestamp-query times, of it
the `reflect.*` passes ("reflection passes") and the `behind.*` passes ("transmission
passes"), "frame" the wall time of the frame; min / median / max over executions. Error: each
frame of vulkan-spirv against the same frame of the reference configuration (scale 1, the
scene's own fov, transmission 1), NVIDIA FLIP mean (compare.py, as verify uses it) and the
share of pixels that differ at all; the max (and mean) over frames. Each row says whether it
is the scene's default (what the scene file uses) and whether it is on the Pareto front of
(median GPU ms, max FLIP) within its scene's sweep.

Writes docs/figures/reflection.md (table, date, machine, tool versions, command) and
docs/figures/reflection.png (time against FLIP per scene; needs matplotlib).

    .venv/bin/python bench/bench_reflect.py [--runs 5] [--scene S]... [--runtime R]... [--out DIR] [--json out.json]
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import (ROOT, figure_header, figure_meta, frac, scene_variant_text,   # noqa: E402,F401  (sets sys.path;
                     spread, toml_dumps)                                              # toml_dumps: for the tests)

from toonflect.cache import Cache                       # noqa: E402
from toonflect.paths import TARGETS, cache_dir          # noqa: E402
from toonflect_harness import compare, planner, runtimes, techniques   # noqa: E402
from toonflect_harness.scene import parse_scene         # noqa: E402
from toonflect_harness.scenes import resolve_scene      # noqa: E402

SCENES = ("planar-mirror", "curved-reflectors", "water", "reflectors")
SCALES = (1.0, 0.5, 0.25)
FOVS = (90.0, 120.0, 150.0)
RUNTIMES = ("vulkan-spirv", "gles-glsl310es")
TIMED = runtimes.REFERENCE          # error, GPU time and the Pareto front come from this runtime
OUT = ROOT / "docs" / "figures"


def _techniques_with(param: str) -> set[str]:
    return {n for n, t in techniques.REGISTRY.items() if any(p.name == param for p in t.params)}


# ------------------------------------------------------------------------ scene variants
def variant_text(scene_path: Path, scale: float | None = None, fov: float | None = None,
                 tscale: float | None = None) -> str:
    """The scene's TOML with `reflection_scale = scale` on every reflector, `fov_deg = fov` on
    every object whose technique has it and `transmission_scale = tscale` on every type V
    surface (None: as the file has it)."""
    sets = [(p, v, _techniques_with(p)) for p, v in
            (("reflection_scale", scale), ("fov_deg", fov), ("transmission_scale", tscale)) if v is not None]

    def edit(data):
        for o in data.get("objects", []):
            for param, value, techs in sets:
                if o.get("technique") in techs:
                    o.setdefault("params", {})[param] = float(value)
    return scene_variant_text(scene_path, edit)



def has_type_v(scene) -> bool:
    return any(o.technique in _techniques_with("transmission_scale") for o in scene.objects)


def configurations(scene, scales=SCALES, fovs=FOVS) -> list[dict]:
    """[{"label", "scale", "fov", "tscale"}]: the reflection scale sweep with the scene's fov
    (and, with a type V surface, transmission scale 1); with a type V surface the transmission
    scale sweep at reflection scale 1 ("transmission s") and both at once ("both s"); then
    (if the scene has an object with a fov_deg param) the fov sweep at scale 1."""
    typev = has_type_v(scene)
    t1 = 1.0 if typev else None
    out = [{"label": f"scale {frac(s)}", "scale": float(s), "fov": None, "tscale": t1} for s in scales]
    if typev:
        out += [{"label": f"transmission {frac(s)}", "scale": 1.0, "fov": None, "tscale": float(s)} for s in scales if s != 1]
        out += [{"label": f"both {frac(s)}", "scale": float(s), "fov": None, "tscale": float(s)} for s in scales if s != 1]
    if any(o.technique in _techniques_with("fov_deg") for o in scene.objects):
        out += [{"label": f"fov {f:g}, scale 1", "scale": 1.0, "fov": float(f), "tscale": t1} for f in fovs]
    return out


# ------------------------------------------------------------------------ the sweep
def _frame_sample(frames: list[dict]) -> dict:
    """One execution's numbers: means over the frames after the first."""
    fs = frames[1:] or frames
    gpu = [sum(p["gpu_ms"] for p in f["passes"] if p["gpu_ms"] is not None)
           if any(p["gpu_ms"] is not None for p in f["passes"]) else None for f in fs]
    part = lambda prefix: [sum(p["gpu_ms"] or 0.0 for p in f["passes"] if p["name"].startswith(prefix)) for f in fs]
    mean = lambda xs: float(np.mean(xs)) if xs and None not in xs else None
    return {"gpu_ms": mean(gpu), "frame_ms": mean([f["frame_ms"] for f in fs]),
            "reflect_gpu_ms": mean(part("reflect.")) if gpu[0] is not None else None,
            "transmit_gpu_ms": mean(part("behind.")) if gpu[0] is not None else None}


def sweep_scene(scene_name: str, runs: int, tmp: Path, scales=SCALES, fovs=FOVS,
                runtime_names=RUNTIMES, log=lambda *a: print(*a, file=sys.stderr)) -> dict:
    """The whole sweep of one scene: every configuration rendered `runs` times on each runtime,
    timed, compared with the reference configuration, marked default and Pareto."""
    base = resolve_scene(scene_name)
    base_params = planner.check_params(base)
    rts = []
    for name in runtime_names:
        ok, why = runtimes.RUNTIMES[name].available()
        if ok:
            rts.append(runtimes.RUNTIMES[name])
        else:
            log(f"{scene_name}: {name} unavailable ({why}), left out")
    if TIMED not in [r.name for r in rts]:
        raise SystemExit(f"{TIMED} is needed for the error and GPU times and is not in / not available among {runtime_names}")
    configs = []
    for c in configurations(base, scales, fovs):
        scene = parse_scene(variant_text(base.path, c["scale"], c["fov"], c["tscale"]), base.path)
        params = planner.check_params(scene)
        same = next((x for x in configs if x["_params"] == params), None)
        if same is not None:                  # the same render under another name
            same["label"] += f" = {c['label']}"
            continue
        configs.append(dict(c, _scene=scene, _params=params, default=params == base_params))
    if not any(c["default"] for c in configs):
        configs.append({"label": "as the scene has it", "scale": None, "fov": None, "tscale": None, "_scene": base,
                        "_params": base_params, "default": True})
    ref = next((c for c in configs if c["scale"] == 1.0 and c["fov"] is None and c["tscale"] in (None, 1.0)), None)
    if ref is None:
        raise SystemExit(f"{scene_name}: the sweep has no reference configuration (scale 1 with the scene's fov"
                         f"{', transmission 1' if has_type_v(base) else ''})")
    cache = Cache(cache_dir())
    manifest = planner.Manifest(TARGETS)
    for i, c in enumerate(configs):
        plan = planner.decide(c["_scene"])
        c["reference"] = c is ref
        sizes = lambda keep: sorted({f"{v.size[0]}x{v.size[1]}" for fp in plan.frames for v in fp.views.values()
                                     if v.name != "main" and keep(v)}, key=lambda s: -int(s.split("x")[0]))
        c["reflection_sizes"] = sizes(lambda v: not v.color.startswith("transmission."))
        c["transmission_sizes"] = sizes(lambda v: v.color.startswith("transmission."))
        em = planner.emit(plan, manifest)
        sdir = planner.write(em, tmp / scene_name / f"c{i}" / "_script")
        c["_prepared"] = {rt.name: runtimes.prepare(rt, em.script, sdir, tmp / scene_name / f"c{i}" / rt.name, None, cache)
                          for rt in rts}
        c["_samples"] = {rt.name: [] for rt in rts}
        c["_images"] = {}
    for r in range(runs):                     # interleaved: each run executes every configuration once,
        for c in configs[r % len(configs):] + configs[:r % len(configs)]:     # each run starting at another
            for rt in rts:
                res = rt.module().execute(c["_prepared"][rt.name], **rt.kwargs)
                c["_samples"][rt.name].append(_frame_sample(res.timings["frames"]))
                if rt.name not in c["_images"]:
                    c["_images"][rt.name] = res.images
                    c.setdefault("_devices", {})[rt.name] = res.device
                elif not all(np.array_equal(a, b) for a, b in zip(c["_images"][rt.name], res.images)):
                    log(f"{scene_name} / {c['label']} / {rt.name}: run {r + 1} rendered another image than run 1")
        log(f"{scene_name}: run {r + 1}/{runs} done ({len(configs)} configurations x {len(rts)} runtimes)")
    ref_imgs = ref["_images"][TIMED]
    devices = {}
    for c in configs:
        cs = [compare.compare(a, b, pixel_threshold=0) for a, b in zip(ref_imgs, c["_images"][TIMED])]
        flips, offs = [x.flip_mean for x in cs], [x.frac_over for x in cs]
        c["flip_mean"] = {"max": max(flips), "mean": float(np.mean(flips)), "per_frame": flips}
        c["pixels_differing"] = {"max": max(offs), "mean": float(np.mean(offs)), "per_frame": offs}
        c["same_image_as_" + TIMED] = {rt: all(np.array_equal(a, b) for a, b in zip(imgs, c["_images"][TIMED]))
                                       for rt, imgs in c["_images"].items() if rt != TIMED}
        c["timings"] = {rt: {k: spread([s[k] for s in ss]) for k in ("gpu_ms", "frame_ms", "reflect_gpu_ms", "transmit_gpu_ms")}
                        for rt, ss in c["_samples"].items()}
        devices.update(c.get("_devices", {}))
    mark_pareto(configs)
    for c in configs:
        for k in [k for k in c if k.startswith("_")]:
            del c[k]
    widened = _techniques_with("fov_deg")
    fov_in_file = {o.name: base_params[o.name]["fov_deg"] for o in base.objects if o.technique in widened}
    return {"scene": base.name, "size": list(base.size), "frames": base.frames, "runs": runs, "fov_in_file": fov_in_file,
            "type_v": [o.name for o in base.objects if o.technique in _techniques_with("transmission_scale")],
            "runtimes": [rt.name for rt in rts], "devices": devices, "configs": configs}


def time_of(c: dict) -> float:
    t = c["timings"][TIMED]
    return (t["gpu_ms"] or t["frame_ms"])["median"]


def mark_pareto(configs: list[dict]) -> None:
    """c["pareto"]: no other configuration has both lower-or-equal median time and
    lower-or-equal max FLIP, one of them strictly; else c["dominated_by"] names one that has."""
    for c in configs:
        t, e = time_of(c), c["flip_mean"]["max"]
        dom = [d for d in configs if d is not c and time_of(d) <= t and d["flip_mean"]["max"] <= e
               and (time_of(d) < t or d["flip_mean"]["max"] < e)]
        c["pareto"] = not dom
        c["dominated_by"] = min(dom, key=time_of)["label"] if dom else None


# ------------------------------------------------------------------------ figures
def _ms(s: dict | None) -> str:
    return "-" if s is None else f"{s['median']:.1f} ({s['min']:.1f}-{s['max']:.1f})"


def _tscale(res: dict, c: dict) -> str:
    """The transmission scale cell: "—" without a type V surface, else scale (texture size)."""
    if not res.get("type_v"):
        return "—"
    scale = "as the file has it" if c["tscale"] is None else frac(c["tscale"])
    return f"{scale} ({', '.join(c['transmission_sizes'])})"


def table_rows(results: list[dict]) -> list[str]:
    gles = [rt for rt in RUNTIMES if rt != TIMED]
    head = ["scene", "configuration", "reflection texture", "transmission scale (texture)",
            f"GPU ms ({TIMED})", f"frame ms ({TIMED})",
            *[f"frame ms ({rt})" for rt in gles], "reflection passes GPU ms", "transmission passes GPU ms",
            "FLIP mean: max (mean)", "pixels differing: max (mean)",
            *[f"{rt} = {TIMED}" for rt in gles], "Pareto front"]
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for res in results:
        for c in res["configs"]:
            t = c["timings"]
            tags = [t for t, on in (("default", c["default"]), ("reference", c["reference"])) if on]
            label = c["label"] + (f" ({', '.join(tags)})" if tags else "")
            refl, trans = t[TIMED]["reflect_gpu_ms"], t[TIMED].get("transmit_gpu_ms")
            same = c["same_image_as_" + TIMED]
            cells = [res["scene"], f"**{label}**" if c["default"] else label, ", ".join(c["reflection_sizes"]),
                     _tscale(res, c), _ms(t[TIMED]["gpu_ms"]), _ms(t[TIMED]["frame_ms"]),
                     *[_ms(t[rt]["frame_ms"]) if rt in t else "-" for rt in gles],
                     "-" if refl is None else f"{refl['median']:.1f}",
                     "—" if not res.get("type_v") else "-" if trans is None else f"{trans['median']:.1f}",
                     f"{c['flip_mean']['max']:.4f} ({c['flip_mean']['mean']:.4f})",
                     f"{100 * c['pixels_differing']['max']:.2f}% ({100 * c['pixels_differing']['mean']:.2f}%)",
                     *[("yes" if same[rt] else "NO") if rt in same else "-" for rt in gles],
                     "yes" if c["pareto"] else f"no (dominated by {c['dominated_by']})"]
            rows.append("| " + " | ".join(cells) + " |")
    return rows


def write_markdown(results: list[dict], path: Path, meta: dict, plot_name: str | None = "reflection.png") -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    runs = results[0]["runs"] if results else 0
    lines = [
        *figure_header("Reflection resolution: run time against error", "bench/bench_reflect.py", meta,
                       " (shared: the numbers are noisy, hence min / median / max)"),
        f"Each configuration sets `reflection_scale` on every reflector of the scene (and, for curved "
        f"mirrors, `fov_deg` on every one); the scene's own file is the **default**. On a type V surface "
        f"(reflection and transmission blended, `reflect_transmit`) `reflection_scale` sizes its reflection "
        f"image and `transmission_scale` its transmission image (the scene behind it): the \"scale s\" rows "
        f"keep the transmission at 1, the \"transmission s\" rows keep the reflection at 1, the \"both s\" "
        f"rows set both to s; \"—\" in the transmission column: the scene has no type V surface. "
        f"{runs} execution(s) per "
        f"configuration and runtime, interleaved (each run starting at the next configuration); per execution the mean over the frames after the first; "
        f"times are median (min-max) over executions, ms. \"GPU\" is the sum of the per-pass timestamp "
        f"queries on {TIMED} (lavapipe); \"reflection passes\" the part of it spent in the `reflect.*` passes, "
        f"\"transmission passes\" the part in the `behind.*` passes (the type V surface's transmission view). "
        f"Error: every frame of {TIMED} against the same frame of the reference (scale 1, the scene's own "
        f"fov, transmission 1): NVIDIA FLIP mean (harness compare.py) and the share of pixels with any channel differing, "
        f"max over the frames (mean in brackets). Pareto front: within a scene, no other configuration has "
        f"both lower-or-equal median GPU ms and lower-or-equal max FLIP, one strictly.",
        "",
        *table_rows(results),
        "",
    ]
    for res in results:
        if res.get("fov_in_file"):
            lines += [f"{res['scene']}: the scale and transmission rows keep each curved mirror's `fov_deg` as the file has it ("
                      + ", ".join(f"{k} {v:g}" for k, v in res["fov_in_file"].items())
                      + "); the fov rows set it on all of them.", ""]
        if res.get("type_v"):
            lines += [f"{res['scene']}: type V surface(s) {', '.join(res['type_v'])}; the \"scale s\" rows set "
                      f"`reflection_scale` on every reflector, its own reflection image included.", ""]
    if plot_name:
        lines += [f"![median GPU ms against max FLIP per scene, default marked]({plot_name})", ""]
    path.write_text("\n".join(lines))
    return path


MARKERS = {"reflection": "o", "transmission": "s", "both": "D"}


def _kind(c: dict) -> str:
    """Which texture a configuration scales: "reflection" (and fov rows), "transmission" or "both"."""
    if c["tscale"] is None or c["tscale"] == 1.0:
        return "reflection"
    return "transmission" if c["scale"] == 1.0 else "both"


def plot(results: list[dict], path: Path) -> Path:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    ncols = 2 if len(results) > 2 else len(results)
    nrows = -(-len(results) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(6.4 * ncols, 4.6 * nrows), squeeze=False)
    for ax in axes.flat[len(results):]:
        ax.set_visible(False)
    for ax, res in zip(axes.flat, results):
        cs = res["configs"]
        for c in cs:
            s = c["timings"][TIMED]["gpu_ms"] or c["timings"][TIMED]["frame_ms"]
            x, y = s["median"], c["flip_mean"]["max"]
            ax.errorbar([x], [y], xerr=[[x - s["min"]], [s["max"] - x]], fmt="none", ecolor="0.6", capsize=3, lw=1)
            kind = _kind(c)
            ax.plot([x], [y], marker="*" if c["default"] else MARKERS[kind], ms=15 if c["default"] else 7,
                    color="tab:red" if c["default"] else ("tab:blue" if c["pareto"] else "0.5"),
                    mec="tab:blue" if c["pareto"] else "0.5", mew=1.5, zorder=3)
            ax.annotate(c["label"], (x, y), textcoords="offset points", fontsize=7.5,      # type V rows: other corners
                        xytext=(8, -12) if c["default"] or kind == "both" else (-6, 5) if kind == "transmission" else (6, 5),
                        ha="right" if kind == "transmission" and not c["default"] else "left")
        front = sorted((c for c in cs if c["pareto"]), key=time_of)
        ax.step([time_of(c) for c in front], [c["flip_mean"]["max"] for c in front], where="post",
                color="tab:blue", lw=1, alpha=0.6)
        tv = f"; type V: {', '.join(res['type_v'])}" if res.get("type_v") else ""
        ax.set_title(f"{res['scene']} ({res['size'][0]}x{res['size'][1]}, {res['frames']} frames{tv})", fontsize=10)
        ax.set_xlabel(f"frame GPU ms, {TIMED} (median, min-max)")
        ax.set_ylabel("FLIP mean, max over frames")
        ax.grid(alpha=0.3)
        ax.margins(x=0.25, y=0.15)
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], marker="*", ls="", color="tab:red", ms=12, label="default (the scene file)"),
               Line2D([], [], marker="o", ls="", color="tab:blue", label="on the Pareto front (blue edge)"),
               Line2D([], [], marker="o", ls="", color="0.5", label="dominated")]
    if any(r.get("type_v") for r in results):
        handles += [Line2D([], [], marker=MARKERS[k], ls="", color="w", mec="k", label=text)
                    for k, text in (("transmission", "type V: transmission scale swept"),
                                    ("both", "type V: reflection and transmission scale"))]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle("Reflection (and type V transmission) resolution: run time against error", fontsize=11)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110, metadata={"Software": None})
    plt.close(fig)
    return Path(path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--scene", action="append", help=f"default: {', '.join(SCENES)}")
    ap.add_argument("--runtime", action="append", help=f"default: {', '.join(RUNTIMES)}")
    ap.add_argument("--out", type=Path, default=OUT, help="folder of reflection.md and reflection.png (default docs/figures)")
    ap.add_argument("--json", type=Path)
    a = ap.parse_args()
    results = []
    with tempfile.TemporaryDirectory(prefix="toonflect-reflect-") as tmp:
        for s in a.scene or SCENES:
            results.append(sweep_scene(s, a.runs, Path(tmp), runtime_names=a.runtime or RUNTIMES))
    devices = {}
    for r in results:
        devices.update(r["devices"])
    meta = figure_meta(devices)
    try:
        png = plot(results, a.out / "reflection.png")
    except ImportError as e:
        print(f"no plot ({e}): install matplotlib into .venv", file=sys.stderr)
        png = None
    md = write_markdown(results, a.out / "reflection.md", meta, png.name if png else None)
    print("\n".join(table_rows(results)))
    print(f"\nwrote {md}" + (f" and {png}" if png else ""), file=sys.stderr)
    if a.json:
        a.json.write_text(json.dumps({"meta": meta, "scenes": results}, indent=1))


if __name__ == "__main__":
    main()
