"""outline: screen-space outlines (Diepstraten & Ertl section 3; shaders/outline/).

A post technique: on every view that allows outlines and draws something with
`outline_width > 0` (any technique may declare that param), it adds the G-buffer target
`ids` (rg32uint: object id, width) to the view's shade pass, then two full-screen passes:
`outline_dilate` (ids -> mask, the dilation filter) and `outline_composite` (mask blended
over the view's colour). The search radius variant (r2, r4, r8) is the smallest that covers
the widest outline in the scene (r8 with --no-skip), or the one forced by the `radius`
option.
"""
from __future__ import annotations

from ..emit import ALPHA_BLEND, pack
from ..graph import Node
from ..technique import PlanError, Post, Target, Technique

RADII = {"r2": 2, "r4": 4, "r8": 8}
WIDEST = "r8"
COLOR = (0.0, 0.0, 0.0, 1.0)


class Outline(Technique):
    name = "outline"
    summary = "Dilation of the id/width G-buffer into outlines, composited over the view."

    def choose(self, ctx):
        forced = ctx.options.get("radius")
        widths = [p.get("outline_width", 0) for p in ctx.params.values()]
        if forced is not None:
            if forced not in RADII:
                raise PlanError(f"outline radius {forced!r}: not one of {', '.join(RADII)}")
            r = forced
        elif ctx.skip:
            need = max(widths, default=0)
            r = next((n for n, v in sorted(RADII.items(), key=lambda kv: kv[1]) if v >= need), WIDEST)
        else:
            r = WIDEST
        ctx.choices["radius_variant"] = r

    def post(self, ctx, view, drawn):
        if not view.outlines:
            return None
        if ctx.skip and not any(p.get("outline_width", 0) > 0 for _, _, p in drawn):
            return f"nothing drawn in {view.pass_name('shade')} has an outline"
        variant = f"radius-{ctx.choices['radius_variant']}"
        ids, mask = ctx.sized("ids", view.size), ctx.sized("mask", view.size)
        uses = [[self.name, variant]]

        def dilate(ec, fi):
            st = ec.manifest.stage(self.name, variant, "outline_dilate.frag")
            style = ec.static_buffer("outline.style", "uniform", pack(st, 0, 0, {"color": COLOR}))
            ec.target_texture(mask, "rgba8unorm", view.size)
            pl = ec.pipeline(self.name, variant, "dilate", [{"format": "rgba8unorm"}], False, depth=False)
            return {"name": view.pass_name("outline_dilate"), "color": [{"texture": mask, "clear": [0, 0, 0, 0]}],
                    "depth": None, "draws": [ec.fullscreen(pl, [
                        {"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": style},
                        {"set": 0, "binding": 1, "kind": "texture", "resource": ids}])]}

        def composite(ec, fi):
            pl = ec.pipeline(self.name, variant, "composite", [{"format": "rgba8unorm"}], False,
                             blend=ALPHA_BLEND, depth=False)
            return {"name": view.pass_name("outline_composite"), "color": [{"texture": view.color, "clear": None}],
                    "depth": None, "draws": [ec.fullscreen(pl, [
                        {"set": 0, "binding": 2, "kind": "texture", "resource": mask}])]}

        def nodes():
            return [Node(view.pass_name("outline_dilate"), kind="outline_dilate", reads=(ids,), writes=(mask,),
                         emit=dilate, info={"view": view.name, "uses": uses}),
                    Node(view.pass_name("outline_composite"), kind="outline_composite", reads=(mask,),
                         modifies=(view.color,), emit=composite, info={"view": view.name, "uses": uses})]
        return Post([Target(ids, "rg32uint", [0, 0, 0, 0])], nodes)


TECHNIQUE = Outline()
