"""The contract between the planner and a technique module (harness/toonflect_harness/techniques/).

A technique is its `shaders/<name>/` folder plus one module `techniques/<name>.py` that
defines `TECHNIQUE`, an instance of a `Technique` subclass. The planner finds the modules by
listing the package; it never names one. A technique declares:

- `params`: its per-object parameters (`Param`: kind, default, range, doc). Scene checking
  and the parameter tables of docs/scenes.md come from these.
- `reflected`: whether its objects appear in other surfaces' views (a reflector's view does
  not draw reflectors: every surface reflects the others once).
- `views(ctx, obj, p, view)`: the extra views (offscreen renders of the scene from another
  camera) that its draw in `view` reads, e.g. a mirror's reflection. The planner sets them up
  before the view that reads them.
- `cull(ctx, obj, p, view)`: a reason why the object contributes nothing to `view` (facing
  away, ...), or None. The planner culls draws outside the view frustum itself.
- `draw(ctx, obj, p, view)`: a `Draw`: its variant, the transient resources it reads, and a
  `build(ec, frame)` that returns the FrameScript draw.
- `post(ctx, view, drawn)`: the extra render targets the view's shade pass must write and
  the passes that follow it (`Post`), or None, or a reason (str) why none are needed. Used by
  screen-space techniques (outlines) and by what draws after the opaque scene (glass). Posts
  are set up in `post_order` (then name order): a higher order runs on what the lower left.
- `choose(ctx)`: plan-wide choices (e.g. a search radius from the widest parameter in the
  scene); stored in `ctx.choices`.

Techniques only meet through resource names they declare (a G-buffer target name, a view's
colour texture), never by importing each other.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from .scene import SceneError

REQUIRED = object()


class PlanError(SceneError):
    """A scene that is valid as a file but not renderable (unknown technique, bad params)."""


@dataclass(frozen=True)
class Param:
    """One per-object parameter. kinds: rgb (3 numbers in 0..1), float (lo..hi), int (lo..hi),
    bool, ramp (a name from [ramps]), texture (a name from [textures]), choice (one of `choices`)."""
    name: str
    kind: str
    default: Any = REQUIRED
    doc: str = ""
    lo: float | None = None
    hi: float | None = None
    choices: tuple = ()

    def range(self) -> str:
        lo = "-inf" if self.lo is None else f"{self.lo:g}"
        hi = "inf" if self.hi is None else f"{self.hi:g}"
        return f"{lo}..{hi}"

    def describe(self) -> str:
        if self.kind == "rgb":
            return "[r, g, b], 0..1"
        if self.kind in ("float", "int"):
            return f"{'number' if self.kind == 'float' else 'integer'}, {self.range()}"
        if self.kind == "choice":
            return " | ".join(repr(c) for c in self.choices)
        return {"bool": "true | false", "ramp": "name of a ramp", "texture": "name of a texture"}[self.kind]

    def check(self, v, at: str, scene) -> Any:
        def fail(what):
            raise PlanError(f"{at}: expected {what}, got {v!r}")
        num = lambda x: isinstance(x, (int, float)) and not isinstance(x, bool)
        if self.kind == "rgb":
            if not (isinstance(v, list) and len(v) == 3 and all(num(x) and math.isfinite(x) and 0 <= x <= 1 for x in v)):
                fail("[r, g, b] with components in 0..1")
            return tuple(float(x) for x in v)
        if self.kind in ("float", "int"):
            ok = num(v) and math.isfinite(v) and (self.kind == "float" or isinstance(v, int))
            if ok and self.lo is not None and v < self.lo:
                ok = False
            if ok and self.hi is not None and v > self.hi:
                ok = False
            if not ok:
                fail(f"{'a number' if self.kind == 'float' else 'an integer'} in {self.range()}"
                     + (f" ({self.doc})" if self.doc else ""))
            return float(v) if self.kind == "float" else int(v)
        if self.kind == "bool":
            if not isinstance(v, bool):
                fail("true or false")
            return v
        if self.kind == "choice":
            if v not in self.choices:
                fail(f"one of {', '.join(repr(c) for c in self.choices)}")
            return v
        if self.kind == "ramp":
            if not isinstance(v, str) or v not in scene.ramps:
                raise PlanError(f"{at}: no ramp named {v!r} (ramps: {', '.join(scene.ramps) or 'none'})")
            return v
        if self.kind == "texture":
            if not isinstance(v, str) or v not in scene.textures:
                raise PlanError(f"{at}: no texture named {v!r} (textures: {', '.join(scene.textures) or 'none'})")
            return v
        raise AssertionError(self.kind)


@dataclass
class Target:
    """An extra colour attachment of a view's shade pass (location = its index + 1)."""
    texture: str
    format: str
    clear: list


@dataclass
class View:
    """One render of the scene from one camera into one colour texture."""
    name: str                      # "main", or e.g. "reflect.mirror"
    camera: str                    # its frame uniform block: buffer "frame.<camera>"
    view_proj: np.ndarray
    eye: np.ndarray
    view: np.ndarray
    color: str                     # colour texture it renders into
    size: tuple[int, int]
    clear: list
    mirrored: bool = False         # seen through a reflection: front faces are clockwise
    outlines: bool = True          # screen-space post passes (outlines) may run on it
    include: Callable[[Any], bool] | None = None     # which objects it draws (None: all)
    clip_plane: np.ndarray | None = None              # world plane; what lies wholly behind is culled
    clip_why: str = "wholly behind the reflection plane"   # the reason given for that cull
    by: str = ""                   # the object whose draw reads it
    targets: list[Target] = field(default_factory=list)

    def pass_name(self, n: str) -> str:
        return n if self.name == "main" else f"{self.name}.{n}"

    def formats(self) -> list[dict]:
        """Pipeline colour formats of the view's shade pass, in attachment order."""
        return [{"format": "rgba8unorm"}] + [{"format": t.format} for t in self.targets]

    def has_target(self, texture_prefix: str) -> bool:
        return any(t.texture.split("@")[0] == texture_prefix for t in self.targets)


@dataclass
class Draw:
    obj: Any
    technique: str
    variant: str
    build: Callable[..., dict]            # (emit context, frame index) -> FrameScript draw
    reads: tuple[str, ...] = ()           # transient resources (view colour textures) it samples


@dataclass
class Post:
    targets: list[Target]                 # extra attachments of the view's shade pass
    nodes: Callable[[], list]             # the passes after it (graph.Node), made once the shade pass is declared
    skipped: list[str] = field(default_factory=list)   # "what: why" of parts left out


class Technique:
    name: str = ""
    params: tuple[Param, ...] = ()
    reflected: bool = True
    summary: str = ""
    post_order: int = 0

    def check(self, scene, obj, p: dict, at: str) -> None:
        """Checks beyond single params (a required mesh kind, a param required by another)."""

    def choose(self, ctx) -> None:
        """Plan-wide choices, once per plan, into ctx.choices."""

    def views(self, ctx, obj, p: dict, view: View) -> list[View]:
        return []

    def cull(self, ctx, obj, p: dict, view: View) -> str | None:
        return None

    def draw(self, ctx, obj, p: dict, view: View) -> Draw | None:
        return None

    def post(self, ctx, view: View, drawn: list) -> Post | None:
        return None

    # -- shared by check_params
    def checked_params(self, scene, obj, at: str) -> dict:
        spec = {p.name: p for p in self.params}
        out = {}
        for k, v in obj.params.items():
            if k not in spec:
                raise PlanError(f"{at}.params.{k}: unknown parameter of technique '{self.name}' (known: {', '.join(spec)})")
            out[k] = spec[k].check(v, f"{at}.params.{k}", scene)
        for p in self.params:
            if p.name not in out and p.default is not REQUIRED:
                out[p.name] = p.default
        self.check(scene, obj, out, at)
        for p in self.params:
            if p.name not in out:
                raise PlanError(f"{at}.params.{p.name}: required ({p.doc})")
        return out
