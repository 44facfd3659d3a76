"""transparent: completely transparent surfaces, Diepstraten & Ertl section 2, type IV (shaders/transparent/).

Glass draws nothing in a view's shade pass. It is drawn after the opaque scene is in the
colour and depth buffers, as passes after the shade pass (`post`, post order 1: after the
outlines, which belong to the opaque scene), one pass for all the glass of a view:

- `transparent_flatten` (option `flatten`): the glass drawn with no depth attachment,
  reading the shade pass's depth texture at its own pixel. Where the opaque scene is nearer (the glass is
  hidden) or nothing lies behind (background depth 1), the fragment is discarded; elsewhere
  the flat colour is painted in with a weight that grows with the distance of what lies
  behind from `flatten_near` (drawn as usual) to `flatten_far` (only the flat colour): so only
  the shapes of far objects read (Figure 1). Between, the weight is a 4 x 4 ordered-dither
  screen tone (16 levels), exact on every runtime, where an alpha blend rounds differently.
  "Behind the glass" is thus found per pixel from the depth buffer, exactly, without a
  stencil or an extra render of the scene.
- `transparent`: the binary streak texture blended with MAX, depth test on and depth write off.
  Black texels leave the frame untouched; only the white streaks change it. The streaks move
  with the viewer as on a planar perfect mirror (type I): the same offset.

Curved glass is drawn the same way (refraction is not considered). A pane (a `plane` mesh) is
seen from both sides (no face culling); a closed mesh shows its front faces, one layer. Skipped (lossless): the
flatten pass when no drawn object's screen rectangle meets the glass's, the highlight pass of
a glass whose highlight is off (with neither, the glass draws nothing at all). With --no-skip
they run: a highlight-off glass then draws a black highlight, which MAX leaves invisible.
"""
from __future__ import annotations

import numpy as np

from .. import textures
from ..emit import MAX_BLEND, pack
from ..graph import Node
from ._objects import object_block, surface_frame
from ..technique import Draw, Param, PlanError, Post, Technique

NO_STREAKS = "tex.transparent.none"      # a 1 x 1 black texture: the highlight of a highlight-off glass (--no-skip)


def screen_rect(view_proj: np.ndarray, lo: np.ndarray, hi: np.ndarray):
    """The NDC rectangle (x0, y0, x1, y1) the box (lo, hi) covers, conservatively: the whole
    screen when a corner lies on or behind the eye plane."""
    c = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
    h = c @ view_proj.T
    if np.any(h[:, 3] <= 1e-9):
        return (-1.0, -1.0, 1.0, 1.0)
    xy = h[:, :2] / h[:, 3:4]
    return (float(xy[:, 0].min()), float(xy[:, 1].min()), float(xy[:, 0].max()), float(xy[:, 1].max()))


def _overlap(a, b) -> bool:
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


class Transparent(Technique):
    name = "transparent"
    post_order = 1
    summary = "Glass: a MAX-blended binary streak highlight over the finished frame, optionally flattening what lies behind."
    params = (
        Param("highlight", "bool", True, "draw the binary streak highlight (false: the glass shows nothing of itself)"),
        Param("streaks", "texture", None, "a name from [textures]: the binary streak texture (required with highlight)"),
        Param("highlight_color", "rgb", (1.0, 1.0, 1.0), "colour of the streaks (MAX-blended: only brighter channels show)"),
        Param("streak_weight", "float", 0.5, "weight of the view-dependent streak offset", -100.0, 100.0),
        Param("flatten", "bool", False, "paint what lies behind the glass in `flatten_color`"),
        Param("flatten_color", "rgb", (0.55, 0.62, 0.7), "the one colour of the objects behind the glass"),
        Param("flatten_near", "float", 0.0, "distance from the eye up to which objects behind are drawn as usual", 0.0, 1e6),
        Param("flatten_far", "float", 0.0, "distance from which objects behind are only the flat colour "
                                           "(a 16-level screen tone between; far <= near: a step at near)", 0.0, 1e6),
    )

    def check(self, scene, obj, p, at):
        if p["highlight"] and p["streaks"] is None:
            raise PlanError(f"{at}.params.streaks: required when highlight = true (a name from [textures])")

    def cull(self, ctx, obj, p, view):
        if not p["highlight"] and not p["flatten"]:
            return "highlight and flatten are off: the glass draws nothing"
        return None

    def draw(self, ctx, obj, p, view):
        return None                      # nothing in the shade pass: see post

    def post(self, ctx, view, drawn):
        glass = [(o, p) for o, t, p in drawn if t is self]
        if not glass:
            return None
        others = [o for o, t, _ in drawn if t is not self]
        rects = [screen_rect(view.view_proj, *ctx.scene.world_bounds(o, ctx.frame)) for o in others]
        skipped, flat, shine = [], [], []
        for o, p in glass:
            if p["flatten"]:
                mine = screen_rect(view.view_proj, *ctx.scene.world_bounds(o, ctx.frame))
                if ctx.skip and not any(_overlap(mine, r) for r in rects):
                    skipped.append(f"{view.pass_name('transparent_flatten')} draw {o.name}: nothing drawn lies behind the glass")
                else:
                    flat.append((o, p))
            if p["highlight"] or not ctx.skip:
                shine.append((o, p))
            else:
                skipped.append(f"{view.pass_name('transparent')} draw {o.name}: its highlight is off")
        depth = ctx.depth(view.size)
        inv = np.linalg.inv(view.view_proj)
        uses = [[self.name, "default"]]

        def bindings(ec, o, p, st, vert, fi, extra):
            frame_o = surface_frame(ctx.scene, o, fi)
            center, u, width, v, height = frame_o
            block = pack(st, 1, 1, {"inv_view_proj": inv, "center": [*center, 1.0], "axis_u": [*u, width],
                                    "axis_v": [*v, height],
                                    "highlight": [*(p["highlight_color"] if p["highlight"] else (0.0, 0.0, 0.0)),
                                                  p["streak_weight"]],
                                    "flatten": [*p["flatten_color"], 1.0],
                                    "fade": [p["flatten_near"], p["flatten_far"], 0.0, 0.0]})
            return [{"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": ec.camera_block(view)},
                    {"set": 1, "binding": 0, "kind": "uniform_buffer",
                     "resource": object_block(ec, o, ec.manifest.stage(self.name, "default", vert), (1.0, 1.0, 1.0))},
                    {"set": 1, "binding": 1, "kind": "uniform_buffer",
                     "resource": ec.frame_buffer(f"{view.pass_name('transparent')}.{o.name}", block)}, *extra]

        def flatten_pass(ec, fi):
            draws = []
            for o, p in flat:
                st = ec.manifest.stage(self.name, "default", "transparent_flatten.frag")
                pl = ec.pipeline(self.name, "default", "flatten", [{"format": "rgba8unorm"}], view.mirrored,
                                 depth=False, two_sided=o.mesh.kind == "plane")
                tex = ec.target_texture(depth, "depth32float", view.size, sampled=True)
                draws.append(ec.mesh_draw(o, pl, bindings(ec, o, p, st, "transparent_flatten.vert", fi, [
                    {"set": 1, "binding": 2, "kind": "texture", "resource": tex}])))
            return {"name": view.pass_name("transparent_flatten"), "color": [{"texture": view.color, "clear": None}],
                    "depth": None, "draws": draws}

        def highlight_pass(ec, fi):
            draws = []
            for o, p in shine:
                st = ec.manifest.stage(self.name, "default", "transparent_highlight.frag")
                pl = ec.pipeline(self.name, "default", "highlight", [{"format": "rgba8unorm"}], view.mirrored,
                                 blend=MAX_BLEND, depth_write=False, two_sided=o.mesh.kind == "plane")
                if p["streaks"] is not None:
                    tex = ec.static_texture(f"tex.{p['streaks']}", lambda p=p: textures.load(ctx.scene.textures[p["streaks"]]))
                else:
                    tex = ec.static_texture(NO_STREAKS, lambda: np.zeros((1, 1, 4), np.uint8))
                draws.append(ec.mesh_draw(o, pl, bindings(ec, o, p, st, "transparent.vert", fi, [
                    {"set": 1, "binding": 4, "kind": "texture", "resource": tex},
                    {"set": 1, "binding": 5, "kind": "sampler", "resource": "nearest_repeat"}])))
            return {"name": view.pass_name("transparent"), "color": [{"texture": view.color, "clear": None}],
                    "depth": {"texture": depth, "clear": None}, "draws": draws}

        def nodes():
            out = []
            if flat:
                out.append(Node(view.pass_name("transparent_flatten"), kind="transparent_flatten", reads=(depth,),
                                modifies=(view.color,), emit=flatten_pass,
                                info={"view": view.name, "draws": [o.name for o, _ in flat], "uses": uses}))
            if shine:
                out.append(Node(view.pass_name("transparent"), kind="transparent", reads=(depth,), modifies=(view.color,),
                                emit=highlight_pass,
                                info={"view": view.name, "draws": [o.name for o, _ in shine], "uses": uses}))
            return out
        return Post([], nodes, skipped)


TECHNIQUE = Transparent()
