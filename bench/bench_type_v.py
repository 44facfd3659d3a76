#!/usr/bin/env python3
"""Type V decision regions: how `threshold` and `t` split a reflecting and transparent surface
into the paper's three cases, as image strips.

Contract. The surface is `pane_b` of harness/scenes/reflectors.toml (Diepstraten & Ertl,
Figure 2 right, panel b; technique reflect_transmit). Two strips, each tile an edited copy of
the scene TOML (the scene keeps its name) with one param of pane_b changed and everything else
as the file has it:
- "threshold": threshold over 0, 0.1, 0.2, 0.3, 0.5, 1.0, t as the file has it;
- "t": t over 0, 0.25, 0.5, 0.75, 1.0, threshold 1.0 (intensities with weights summing to 1
  lie in [0, 1], so |i_r - i_t| > 1 nowhere: every pixel blends).
Each tile renders the scene on vulkan-spirv (toonflect_harness.render.render_scene) with the
surface's reflection and transmission images, the "ids" G-buffer and the outline "mask" read
back; only frame 0 is used. In NumPy, from the two images of that same frame: every frame pixel
(x, y) looks up texel (floor((x + 0.5) * tw / W), floor((y + 0.5) * th / H)) of a (tw, th)
image (nearest at the pixel centre, as the shader's screen-space lookup of a planar surface),
intensities i_r, i_t with the surface's weights in float32 in the shader's order, and the
branch of include/reflect_transmit_blend.glsl: "important" (|i_r - i_t| > threshold: the
important part alone), "k_sub" (else i_other <= t: important * k_sub * i_other) or "k_add"
(else: important * k_add * i_other); i_other is the intensity of the part that is not the
important one. Pixels of the surface: ids == its object index + 1 (the index is its position
in the scene's objects list). Per tile: the share of the surface's pixels in each region
(they sum to 1) and the share of its pixels not under an outline where the model's colour,
rounded to 8 bits, equals the rendered pixel ("model = render"; 100% says the map is what the
shader did). The crop: the bounding rectangle of the surface's pixels over the strip's tiles
(the geometry does not change along a strip), 4 pixels of margin; the same in every tile.

Writes docs/figures/type-v-threshold.png and docs/figures/type-v-t.png (per tile the rendered
crop beside the false-colour region map; needs matplotlib) and docs/figures/type-v.md (image
links, the table, date, machine, tool versions, command). `--no-write` prints the table only.

    .venv/bin/python bench/bench_type_v.py [--threshold V...] [--t V...] [--out DIR | --no-write] [--json out.json]
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
from pathlib import Path

import numpy as np

from _common import ROOT, figure_header, figure_meta, scene_variant_text   # noqa: E402  (sets sys.path)

from toonflect_harness import planner, render, runtimes, techniques      # noqa: E402
from toonflect_harness.scene import parse_scene                          # noqa: E402
from toonflect_harness.scenes import resolve_scene                       # noqa: E402

SCENE, OBJECT = "reflectors", "pane_b"
THRESHOLDS = (0.0, 0.1, 0.2, 0.3, 0.5, 1.0)
TS = (0.0, 0.25, 0.5, 0.75, 1.0)
BLEND_THRESHOLD = 1.0            # the t strip's threshold: every pixel blends
RUNTIME = runtimes.REFERENCE
MARGIN = 4
OUT = ROOT / "docs" / "figures"
NOT_SURFACE, IMPORTANT, K_SUB, K_ADD = -1, 0, 1, 2
REGIONS = {IMPORTANT: "important alone", K_SUB: "k_sub branch", K_ADD: "k_add branch"}
COLOURS = {NOT_SURFACE: (0.80, 0.80, 0.80), IMPORTANT: (0.0, 0.447, 0.698),      # grey, blue,
           K_SUB: (0.835, 0.369, 0.0), K_ADD: (0.941, 0.894, 0.259)}           # vermillion, yellow


# ------------------------------------------------------------------------ the model
def lookup(tex: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """`tex` (th x tw x C) sampled nearest at the centre of every pixel of a W x H frame."""
    W, H = size
    th, tw = tex.shape[:2]
    xs = np.minimum(((np.arange(W) + 0.5) * tw / W).astype(int), tw - 1)
    ys = np.minimum(((np.arange(H) + 0.5) * th / H).astype(int), th - 1)
    return tex[ys[:, None], xs[None, :]]


def intensity(rgb: np.ndarray, w) -> np.ndarray:
    """w.r * r + w.g * g + w.b * b in float32, left to right (reflect_transmit_intensity)."""
    w = np.asarray(w, np.float32)
    return (w[0] * rgb[..., 0] + w[1] * rgb[..., 1]) + w[2] * rgb[..., 2]


def model(reflection: np.ndarray, transmission: np.ndarray, p: dict, size: tuple[int, int]) -> dict:
    """The blend of include/reflect_transmit_blend.glsl at every pixel of the frame, from the two
    read-back images (uint8 RGBA) and the surface's params: {"i_r", "i_t", "region" (IMPORTANT,
    K_SUB, K_ADD), "colour" (the 8-bit result), "important" (the important part's 8-bit texel)}."""
    R = lookup(reflection, size)[..., :3]
    T = lookup(transmission, size)[..., :3]
    r, t = R.astype(np.float32) / np.float32(255), T.astype(np.float32) / np.float32(255)
    w = techniques.REGISTRY["reflect_transmit"].weights(p)
    i_r, i_t = intensity(r, w), intensity(t, w)
    refl = p["importance"] == "reflection"
    important, i_other = (r, i_t) if refl else (t, i_r)
    alone = np.abs(i_r - i_t) > np.float32(p["threshold"])
    sub = i_other <= np.float32(p["t"])
    region = np.where(alone, IMPORTANT, np.where(sub, K_SUB, K_ADD))
    k = np.where(sub, np.float32(p["k_sub"]), np.float32(p["k_add"])).astype(np.float32)
    blended = np.clip(important * (k * i_other)[..., None], 0, 1)
    out = np.where(alone[..., None], important, blended)
    return {"i_r": i_r, "i_t": i_t, "region": region, "colour": np.round(out * 255).astype(np.uint8),
            "important": R if refl else T}


def shares(region: np.ndarray, surface: np.ndarray) -> dict:
    """{region name: share of the surface's pixels}; they sum to 1."""
    n = int(surface.sum())
    return {REGIONS[k]: float((region[surface] == k).sum()) / n if n else 0.0 for k in REGIONS}


# ------------------------------------------------------------------------ rendering
def variant_text(scene_path: Path, obj: str, params: dict) -> str:
    """The scene's TOML with `params` set on object `obj`."""
    def edit(data):
        o = next(o for o in data["objects"] if o["name"] == obj)
        o.setdefault("params", {}).update({k: float(v) for k, v in params.items()})
    return scene_variant_text(scene_path, edit)


def render_tile(scene_path: Path, obj: str, params: dict, tmp: Path) -> dict:
    """Frame 0 of the scene with `params` on `obj`, rendered with the readbacks the model needs;
    the model evaluated on them."""
    tmp.mkdir(parents=True, exist_ok=True)
    path = tmp / Path(scene_path).name
    path.write_text(variant_text(scene_path, obj, params))
    plan = planner.decide(parse_scene(path.read_text(), path))
    views = plan.frames[0].views
    refl, trans = views[f"reflect.{obj}"].color, views[f"behind.{obj}"].color    # "@WxH" when scaled
    run = render.render_scene(str(path), [RUNTIME], tmp / "render", readback=[refl, trans, "ids", "mask"],
                              log=lambda m: None)
    if run.errors:
        raise SystemExit(f"{path}: {run.errors}")
    assert run.frames == len(run.images[RUNTIME]) == len(run.readbacks[RUNTIME]) >= 1
    rb, img = run.readbacks[RUNTIME][0], run.images[RUNTIME][0]
    scene = run.plan.scene
    p = run.plan.params[obj]
    m = model(rb[refl], rb[trans], p, scene.size)
    surface = rb["ids"][..., 0] == scene.object(obj).index + 1
    outline = rb["mask"][..., 3] > 0
    judged = surface & ~outline
    same = np.all(m["colour"] == img[..., :3], axis=-1)
    return {"threshold": p["threshold"], "t": p["t"], "params": {k: p[k] for k in ("importance", "k_sub", "k_add", "intensity")},
            "textures": {"reflection": list(rb[refl].shape[1::-1]), "transmission": list(rb[trans].shape[1::-1])},
            "pixels": int(surface.sum()), "shares": shares(m["region"], surface),
            "model_equals_render": float(same[judged].mean()) if judged.any() else None,
            "device": run.timings[RUNTIME]["device"],
            "_image": img, "_surface": surface, "_outline": outline, **{f"_{k}": v for k, v in m.items()}}


def crop_rect(masks: list[np.ndarray], margin: int = MARGIN) -> tuple[int, int, int, int]:
    """(x0, y0, x1, y1), x1 and y1 exclusive: the bounding rectangle of the union of `masks`,
    `margin` pixels wider on every side, within the frame."""
    u = np.logical_or.reduce(masks)
    if not u.any():
        raise SystemExit("the surface covers no pixel of frame 0")
    ys, xs = np.nonzero(u)
    H, W = u.shape
    return (max(0, xs.min() - margin), max(0, ys.min() - margin), min(W, xs.max() + 1 + margin), min(H, ys.max() + 1 + margin))


def strip(param: str, values, fixed: dict, tmp: Path, scene: str = SCENE, obj: str = OBJECT,
          log=lambda *a: print(*a, file=sys.stderr)) -> dict:
    """One strip: `param` of `obj` over `values`, `fixed` params besides; the tiles and their
    common crop rectangle."""
    base = resolve_scene(scene)
    tiles = []
    for i, v in enumerate(values):
        tiles.append(render_tile(base.path, obj, {**fixed, param: v}, Path(tmp) / f"{param}-{i}"))
        log(f"{param} = {v:g}: " + ", ".join(f"{k} {s:.1%}" for k, s in tiles[-1]["shares"].items()))
    default = planner.check_params(base)[obj]
    for t in tiles:
        t["default"] = t["threshold"] == default["threshold"] and t["t"] == default["t"]
    same = all(np.array_equal(t["_surface"], tiles[0]["_surface"]) for t in tiles)
    if not same:
        log(f"{param}: the surface's pixels differ between tiles; the crop covers them all")
    return {"param": param, "values": [float(v) for v in values], "fixed": fixed, "scene": base.name, "object": obj,
            "size": list(base.size), "crop": [int(c) for c in crop_rect([t["_surface"] for t in tiles])],
            "same_surface_pixels": same, "tiles": tiles}


def region_image(tile: dict) -> np.ndarray:
    """The false-colour region map of a tile, H x W x 3 float."""
    reg = np.where(tile["_surface"], tile["_region"], NOT_SURFACE)
    out = np.zeros(reg.shape + (3,))
    for k, c in COLOURS.items():
        out[reg == k] = c
    return out


# ------------------------------------------------------------------------ figures
def _fixed_text(s: dict) -> str:
    return ", ".join(f"{k} = {v:g}" for k, v in s["fixed"].items()) or "the rest as the scene has it"


def _title(s: dict) -> str:
    p = s["tiles"][0]["params"]
    other = "t" if s["param"] == "threshold" else "threshold"
    fixed = _fixed_text(s) if s["fixed"] else f"{other} = {s['tiles'][0][other]:g} (the scene's)"
    return (f"{s['scene']} / {s['object']}, frame 0: {s['param']} swept, {fixed}; importance = {p['importance']}, "
            f"k_sub = {p['k_sub']:g}, k_add = {p['k_add']:g}")


def plot_strip(s: dict, path: Path, per_row: int = 3) -> Path:
    """The strip as a PNG: frame 0 with the crop marked, then per value (`per_row` to a row) the
    rendered crop beside its region map, the shares under the map; a legend of the regions."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.patches import Patch, Rectangle
    x0, y0, x1, y1 = s["crop"]
    n = len(s["tiles"])
    cols = min(n, per_row)
    rows = -(-n // cols)
    W, H = s["size"]
    pair_w, img_h = 2.4, 1.12 * (y1 - y0) / (x1 - x0)        # inches: a tile (two crops) and a crop's height
    frame_w = img_h * W / H + 0.2
    fig = plt.figure(figsize=(frame_w + pair_w * cols, rows * (img_h + 0.75) + 0.55), layout="constrained")
    gs = fig.add_gridspec(rows, cols + 1, width_ratios=[frame_w] + [pair_w] * cols, wspace=0.015, hspace=0.02)
    head = fig.add_subfigure(gs[:, 0])
    ctx = head.subplots()
    ctx.imshow(s["tiles"][0]["_image"][..., :3], interpolation="nearest")
    ctx.add_patch(Rectangle((x0 - 0.5, y0 - 0.5), x1 - x0, y1 - y0, fill=False, ec="red", lw=1.5))
    ctx.set_xticks([])
    ctx.set_yticks([])
    ctx.set_title(f"{s['scene']}, frame 0: {s['object']} in red", fontsize=8)
    subs = [fig.add_subfigure(gs[i // cols, 1 + i % cols]) for i in range(n)]
    imp = s["tiles"][0]["params"]["importance"]
    for sf, t, v in zip(subs, s["tiles"], s["values"]):
        a, b = sf.subplots(1, 2)
        a.imshow(t["_image"][y0:y1, x0:x1, :3], interpolation="nearest")
        b.imshow(region_image(t)[y0:y1, x0:x1], interpolation="nearest")
        for ax in (a, b):
            ax.set_xticks([])
            ax.set_yticks([])
        a.set_title("render", fontsize=8)
        b.set_title("regions", fontsize=8)
        b.set_xlabel(" / ".join(f"{x:.0%}" for x in t["shares"].values()), fontsize=8)
        sf.suptitle(f"{s['param']} = {v:g}" + (" (scene)" if t["default"] else ""), fontsize=10,
                    fontweight="bold" if t["default"] else "normal")
    o = "r" if imp == "transmission" else "t"
    fig.legend(handles=[Patch(color=COLOURS[IMPORTANT], label=f"important ({imp}) alone: |i_r - i_t| > threshold"),
                        Patch(color=COLOURS[K_SUB], label=f"k_sub branch: important * k_sub * i_{o}, i_{o} <= t"),
                        Patch(color=COLOURS[K_ADD], label=f"k_add branch: important * k_add * i_{o}, i_{o} > t"),
                        Patch(color=COLOURS[NOT_SURFACE], label=f"not {s['object']} (hidden or outside)")],
               loc="outside lower center", ncol=2, fontsize=8, frameon=False)
    fig.suptitle(_title(s) + "\nunder each map: share of the surface's pixels important alone / k_sub / k_add", fontsize=9)
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=120, metadata={"Software": None})
    plt.close(fig)
    return Path(path)


def table_rows(strips: list[dict]) -> list[str]:
    head = ["strip", "threshold", "t", *[f"{r} (share of pixels)" for r in REGIONS.values()],
            "pixels of the surface", "model = render"]
    rows = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for s in strips:
        for t in s["tiles"]:
            b = (lambda x: f"**{x}**") if t["default"] else (lambda x: x)
            me = t["model_equals_render"]
            rows.append("| " + " | ".join([s["param"] + (" (scene's values)" if t["default"] else ""),
                                           b(f"{t['threshold']:g}"), b(f"{t['t']:g}"),
                                           *[f"{100 * x:.1f}%" for x in t["shares"].values()], str(t["pixels"]),
                                           "-" if me is None else f"{100 * me:.2f}%"]) + " |")
    return rows


def write_markdown(strips: list[dict], path: Path, meta: dict, pngs: dict) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    s0 = strips[0]
    p = s0["tiles"][0]["params"]
    lines = [
        *figure_header("Type V: decision regions over threshold and t", "bench/bench_type_v.py", meta),
        f"The type V surface `{s0['object']}` of `{s0['scene']}` (reflect_transmit: reflection and transmission "
        f"images blended, importance = {p['importance']}, intensity {p['intensity']}, k_sub {p['k_sub']:g}, "
        f"k_add {p['k_add']:g}), frame 0 rendered on {RUNTIME} for each value, one param changed in an edited "
        f"copy of the scene. Beside each rendered crop, the region map computed in NumPy from the reflection "
        f"and transmission images read back from that same frame (nearest texel at each pixel centre, "
        f"intensities in float32 as the shader): **important alone** where |i_r - i_t| > threshold, else the "
        f"**k_sub branch** (important * k_sub * i_other, i_other <= t) or the **k_add branch** (important * "
        f"k_add * i_other, i_other > t); grey: not the surface (ids G-buffer). Shares are of the surface's "
        f"pixels (outlined ones included: the outline is drawn over the blend); \"model = render\": the share "
        f"of the surface's pixels not under an outline where the model's 8-bit colour equals the render. "
        f"Crop: x {s0['crop'][0]}-{s0['crop'][2] - 1}, y {s0['crop'][1]}-{s0['crop'][3] - 1} of "
        f"{s0['size'][0]}x{s0['size'][1]} (the surface's bounding rectangle, {MARGIN} pixels of margin), the "
        f"same in every tile. Bold: the scene's own values.",
        "",
    ]
    for s in strips:
        if s["param"] in pngs:
            lines += [f"![{s['param']} swept: rendered crops and region maps of {s['object']}]({pngs[s['param']]})", ""]
        lines += [f"{s['param']} over {', '.join(f'{v:g}' for v in s['values'])}; "
                  + (_fixed_text(s) if s["fixed"] else "the rest as the scene has it") + ".", ""]
    lines += [*table_rows(strips), ""]
    path.write_text("\n".join(lines))
    return path


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--threshold", type=float, nargs="+", default=list(THRESHOLDS), help="the threshold strip's values")
    ap.add_argument("--t", type=float, nargs="+", default=list(TS), help=f"the t strip's values (threshold {BLEND_THRESHOLD:g})")
    ap.add_argument("--out", type=Path, default=OUT, help="folder of type-v.md and the PNGs (default docs/figures)")
    ap.add_argument("--no-write", action="store_true", help="print the table, write no figure")
    ap.add_argument("--json", type=Path)
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="toonflect-type-v-") as tmp:
        strips = [strip("threshold", a.threshold, {}, Path(tmp) / "threshold"),
                  strip("t", a.t, {"threshold": BLEND_THRESHOLD}, Path(tmp) / "t")]
    print("\n".join(table_rows(strips)))
    meta = figure_meta({RUNTIME: strips[0]["tiles"][0]["device"]})
    if not a.no_write:
        pngs = {}
        try:
            for s in strips:
                pngs[s["param"]] = plot_strip(s, a.out / f"type-v-{s['param']}.png").name
        except ImportError as e:
            print(f"no strips ({e}): install matplotlib into .venv", file=sys.stderr)
        md = write_markdown(strips, a.out / "type-v.md", meta, pngs)
        print(f"\nwrote {md}" + "".join(f" and {a.out / n}" for n in pngs.values()), file=sys.stderr)
    if a.json:
        clean = [{**s, "tiles": [{k: v for k, v in t.items() if not k.startswith("_")} for t in s["tiles"]]} for s in strips]
        a.json.write_text(json.dumps({"meta": meta, "strips": clean}, indent=1))
    return strips


if __name__ == "__main__":
    main()
