"""The frame planner: a scene in, a FrameScript (docs/framescript.md) out, through a frame graph.

Contract
- `decide(scene, skip=True, **options)` checks every object's params against its
  technique's declaration, lets each technique make its plan-wide choices, and builds one
  frame graph (graph.py) per frame:
  - the main view (the scene camera into `color`, the frame's output) and every view a
    draw reads (a reflector's mirrored camera, ...), each set up before its reader;
  - per view, a shade pass with one draw per object the view includes, minus the draws
    culled: outside the view frustum, wholly behind the view's clip plane, or what the
    object's technique reports (`Technique.cull`);
  - the passes techniques add after a view's shade pass (`Technique.post`, in post order:
    outlines, then what draws over the opaque scene);
  - then the graph orders the passes and culls every pass whose outputs nothing kept reads.
  With `skip=False` (`--no-skip`) nothing is culled and techniques take their widest
  choices; both give the same image, pixel for pixel (tests).
  `options` (keyword arguments, None meaning "not given") are passed to the techniques,
  which read their own: e.g. `radius` and the search of the outline technique.
- `emit(plan, manifest)` asks each kept pass for its FrameScript pass; uniform blocks are
  packed from the manifest's member offsets.
- The summary (`plan.json`) lists per frame the passes run, the draws and passes skipped
  with the reason, the variants used and skipped, and the graph: passes, edges, culled.
This module and graph.py name no technique: techniques are found in the `techniques`
package (docs/adding-a-technique.md).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from . import techniques
from .emit import EmitContext, Manifest, write  # noqa: F401  (re-exported for callers)
from .graph import FrameGraph, Node
from .scene import Scene, SceneObject
from .technique import Draw, PlanError, Technique, View  # noqa: F401

OUTPUT = "color"


def _corners(lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """The 8 corners of an axis-aligned box, homogeneous (8 x 4)."""
    return np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


def _outside_frustum(view_proj: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    """Conservative: True only when all 8 corners lie outside one clip plane (Vulkan clip)."""
    h = _corners(lo, hi) @ view_proj.T
    x, y, z, w = h[:, 0], h[:, 1], h[:, 2], h[:, 3]
    return bool(np.all(x < -w) or np.all(x > w) or np.all(y < -w) or np.all(y > w) or np.all(z < 0) or np.all(z > w))


def _behind(plane: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> bool:
    return bool(np.all(_corners(lo, hi) @ plane < 0.0))


def check_params(scene: Scene) -> dict[str, dict]:
    where = str(scene.path)
    out = {}
    for i, o in enumerate(scene.objects):
        t = techniques.REGISTRY.get(o.technique)
        at = f"{where}: objects[{i}]"
        if t is None:
            raise PlanError(f"{at}.technique: unknown technique '{o.technique}' "
                            f"(the harness draws: {', '.join(techniques.drawable())})")
        out[o.name] = t.checked_params(scene, o, at)
    return out


@dataclass
class PlanContext:
    """What a technique sees while a frame is set up."""
    scene: Scene
    params: dict[str, dict]
    skip: bool
    options: dict
    choices: dict = field(default_factory=dict)
    frame: int = 0
    views: dict[str, View] = field(default_factory=dict)

    def technique_of(self, obj: SceneObject) -> Technique:
        return techniques.REGISTRY[obj.technique]

    def sized(self, name: str, size: tuple[int, int]) -> str:
        """The texture name for a `size` version of a frame-sized texture."""
        return name if tuple(size) == tuple(self.scene.size) else f"{name}@{size[0]}x{size[1]}"

    def scaled(self, scale: float) -> tuple[int, int]:
        """The size of an offscreen view at `scale` times the frame (each side at least 1)."""
        w, h = self.scene.size
        return max(1, int(math.floor(w * scale + 0.5))), max(1, int(math.floor(h * scale + 0.5)))

    def depth(self, size) -> str:
        return self.sized("depth", size)


@dataclass
class FramePlan:
    graph: FrameGraph
    passes: list[Node]           # kept, in execution order
    skipped: list[str]           # "what: why"
    views: dict[str, View]


@dataclass
class Plan:
    scene: Scene
    params: dict[str, dict]
    skip: bool
    frames: list[FramePlan]
    choices: dict

    @property
    def radius_variant(self) -> str | None:
        return self.choices.get("radius_variant")

    def variants(self) -> dict[str, set[str]]:
        out: dict[str, set[str]] = {}
        for f in self.frames:
            for n in f.passes:
                for tech, variant in n.info.get("uses", []):
                    out.setdefault(tech, set()).add(variant)
        return out


def decide(scene: Scene, skip: bool = True, **options) -> Plan:
    params = check_params(scene)
    ctx = PlanContext(scene, params, skip, dict(options))
    for t in techniques.REGISTRY.values():
        t.choose(ctx)
    frames = []
    for f in range(scene.frames):
        ctx.frame, ctx.views = f, {}
        g = FrameGraph()
        skipped: list[str] = []
        view, proj = scene.view(f), scene.projection(f)
        main = View("main", "main", proj @ view, scene.camera_pose(f).position, view, OUTPUT, scene.size,
                    [*scene.background, 1.0])
        ctx.views["main"] = main
        _setup_view(ctx, g, main, skipped)
        kept = g.compile([OUTPUT], cull=skip)
        skipped += [f"{n.name}: {n.why}" for n in g.order if not n.kept]
        frames.append(FramePlan(g, kept, skipped, dict(ctx.views)))
    return Plan(scene, params, skip, frames, ctx.choices)


def _setup_view(ctx: PlanContext, g: FrameGraph, view: View, skipped: list[str]) -> None:
    scene, f = ctx.scene, ctx.frame
    drawn = []
    for o in scene.objects:
        if view.include is not None and not view.include(o):
            continue
        t, p = ctx.technique_of(o), ctx.params[o.name]
        for v in t.views(ctx, o, p, view):       # declared first; culled by the graph if nothing reads them
            if v.name not in ctx.views:
                ctx.views[v.name] = v
                _setup_view(ctx, g, v, skipped)
        if ctx.skip:
            lo, hi = scene.world_bounds(o, f)
            why = t.cull(ctx, o, p, view)
            if why is None and view.clip_plane is not None and _behind(view.clip_plane, lo, hi):
                why = view.clip_why
            elif why is None and _outside_frustum(view.view_proj, lo, hi):
                why = "outside the view frustum"
            if why:
                skipped.append(f"{view.pass_name('shade')} draw {o.name}: {why}")
                continue
        drawn.append((o, t, p))
    posts = []
    for t in sorted(techniques.REGISTRY.values(), key=lambda t: t.post_order):
        post = t.post(ctx, view, drawn)
        if isinstance(post, str):                # not applied, and why
            skipped.append(f"{view.pass_name(t.name)}: {post}")
        elif post is not None:
            view.targets.extend(post.targets)
            skipped.extend(post.skipped)
            posts.append(post)
    draws = [d for d in (t.draw(ctx, o, p, view) for o, t, p in drawn) if d is not None]
    reads = tuple(dict.fromkeys(r for d in draws for r in d.reads))
    writes = (view.color, ctx.depth(view.size), *(t.texture for t in view.targets))
    g.add(Node(view.pass_name("shade"), kind="shade", reads=reads, writes=writes, emit=_shade_emit(ctx, view, draws),
               info={"view": view.name, "camera": view.camera, "size": list(view.size),
                     "draws": [d.obj.name for d in draws],
                     "uses": sorted({(d.technique, d.variant) for d in draws})}))
    for post in posts:
        for n in post.nodes():
            g.add(n)


def _shade_emit(ctx: PlanContext, view: View, draws: list[Draw]):
    def emit(ec: EmitContext, fi: int) -> dict:
        ec.target_texture(view.color, "rgba8unorm", view.size)
        depth = ec.target_texture(ctx.depth(view.size), "depth32float", view.size, sampled=False)
        for t in view.targets:
            ec.target_texture(t.texture, t.format, view.size)
        return {"name": view.pass_name("shade"),
                "color": [{"texture": view.color, "clear": view.clear}]
                         + [{"texture": t.texture, "clear": t.clear} for t in view.targets],
                "depth": {"texture": depth, "clear": 1.0},
                "draws": [d.build(ec, fi) for d in draws]}
    return emit


def variants_for_scenes(specs: list[str]) -> dict[str, set[str]]:
    """Technique -> variant names the given scenes use (for `toonflect build --scene`)."""
    from .scenes import resolve_scene
    out: dict[str, set[str]] = {}
    for s in specs:
        plan = decide(resolve_scene(s))
        for t, vs in plan.variants().items():
            out.setdefault(t, set()).update(vs)
    return out


# --------------------------------------------------------------------------- emission
@dataclass
class Emitted:
    script: dict
    blobs: dict[str, bytes]
    summary: dict


def emit(plan: Plan, manifest: Manifest) -> Emitted:
    """The FrameScript for `plan` (shader paths absolute, into the pack)."""
    scene = plan.scene
    ec = EmitContext(scene, manifest, scene.lights[0] if scene.lights else None)
    frames_summary = []
    for fi, fp in enumerate(plan.frames):
        ec.frame, ec.fi = {"buffers": {}, "passes": [], "output": OUTPUT}, fi
        for n in fp.passes:
            ec.frame["passes"].append(n.emit(ec, fi))
        for bname, rel in ec.frame["buffers"].items():
            if ec.script["buffers"][bname]["data"] is None:       # initial contents: its first frame's
                ec.script["buffers"][bname]["data"] = rel
        ec.script["frames"].append(ec.frame)
        frames_summary.append({"passes": [n.name for n in fp.passes], "skipped": fp.skipped,
                               "draws": sum(len(n.info.get("draws", [])) for n in fp.passes),
                               "graph": fp.graph.dump()})
    used = plan.variants()
    in_pack = {t: set(e["variants"]) for t, e in manifest.doc.get("techniques", {}).items()}
    summary = {"scene": scene.name, "skip": plan.skip, "frames": frames_summary,
               "variants": {t: sorted(v) for t, v in sorted(used.items())},
               "variants_skipped": {t: sorted(vs - used.get(t, set())) for t, vs in sorted(in_pack.items())
                                    if vs - used.get(t, set())},
               "pipelines": len(ec.script["pipelines"])}
    return Emitted(ec.script, ec.blobs, summary)
