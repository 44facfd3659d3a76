"""reflect_transmit: partially reflecting and transparent surfaces, Diepstraten & Ertl section 2,
type V (shaders/reflect_transmit/).

An object of this technique reads two views rendered this frame:
- `reflect.<name>`: the scene's reflected objects from the viewer's camera mirrored in the
  surface's plane (planar), or in the side of its bounding box facing the viewer with a wide
  field of view (`shape = "curved"`, as type I curved), into `reflection.<name>`;
- `behind.<name>`: the scene without the surface (its reflected objects: no reflector is
  seen through another) from the viewer's own camera, into `transmission.<name>`. A planar
  surface culls from it what lies wholly in front of its plane.
Its draw looks both up in screen space (texture coordinates from the vertex stage's clip
position) and blends them by the paper's rule (include/reflect_transmit_blend.glsl):
intensities with constant weights (`intensity`: Rec. 601 by default, `paper` the formula as
printed, `custom` the `weights`), the `importance` of each part, `threshold`, `t`, `k_sub`
and `k_add`. `outlines = "important"` draws the outlines of the important image only (the
other view is rendered without outline passes), `"both"` of both. The draw is culled when a
planar surface faces away from the viewer; the graph then culls both views' passes.
"""
from __future__ import annotations

import numpy as np

from .. import reflect, textures, xform
from ..emit import pack
from ._objects import OUTLINE_WIDTH, REFLECTION_SCALE, reflector_bindings
from ..technique import Draw, Param, PlanError, Technique, View

WEIGHTS = {"rec601": (0.299, 0.587, 0.114), "paper": (0.59, 0.3, 0.11)}
DEFAULT_FOV_DEG = 120.0


class ReflectTransmit(Technique):
    name = "reflect_transmit"
    reflected = False
    summary = "Reflecting and transparent surface: reflection and transmission images blended by importance and intensity."
    params = (
        Param("importance", "choice", "transmission", "which part is important (drawn alone where the two differ)",
              choices=("transmission", "reflection")),
        Param("intensity", "choice", "rec601", "intensity weights: Rec. 601 (0.299, 0.587, 0.114), the paper's formula as "
              "printed (0.59, 0.3, 0.11: red and green swapped), or `weights`", choices=("rec601", "paper", "custom")),
        Param("weights", "rgb", (0.299, 0.587, 0.114), "the R, G, B intensity weights with intensity = \"custom\""),
        Param("threshold", "float", 0.3, "|i_reflection - i_transmission| above it: the important part alone", 0.0, 3.0),
        Param("t", "float", 0.5, "i_other <= t darkens by k_sub, above it lightens by k_add", 0.0, 3.0),
        Param("k_sub", "float", 1.2, "factor of the darkening branch: important * k_sub * i_other", 0.0, 16.0),
        Param("k_add", "float", 1.8, "factor of the lightening branch: important * k_add * i_other", 0.0, 16.0),
        Param("outlines", "choice", "important", "outlines of the important image only, or of both",
              choices=("important", "both")),
        Param("shape", "choice", "planar", "planar (a `plane` mesh) or curved (reflected in the facing box side, "
              "plus the curvature highlight)", choices=("planar", "curved")),
        Param("fov_deg", "float", DEFAULT_FOV_DEG, "curved: vertical field of view of the mirrored camera, degrees", 10.0, 170.0),
        Param("highlight_ramp", "texture", None, "curved: a name from [textures], the N x 1 curvature highlight ramp (red)"),
        Param("highlight_offset", "float", 0.0, "curved: added to N.V before the ramp lookup", -1.0, 1.0),
        Param("highlight_color", "rgb", (1.0, 1.0, 1.0), "curved: colour of the curvature highlight"),
        OUTLINE_WIDTH,
        REFLECTION_SCALE,
        Param("transmission_scale", "float", 1.0, "resolution of the transmission texture, relative to the frame", 0.05, 1.0),
    )

    def check(self, scene, obj, p, at):
        if p["shape"] == "planar" and obj.mesh.kind != "plane":
            raise PlanError(f"{at}.mesh.kind: a planar type V surface needs a 'plane' mesh, not '{obj.mesh.kind}' "
                            f"(or params.shape = \"curved\")")
        if p["shape"] == "curved" and p["highlight_ramp"] is None:
            raise PlanError(f"{at}.params.highlight_ramp: required when shape = \"curved\" (a name from [textures])")

    def plane(self, ctx, obj, view) -> np.ndarray:
        if ctx.params[obj.name]["shape"] == "curved":
            return reflect.box_side_plane(ctx.scene, obj, ctx.frame, view.eye)
        return xform.transform_plane(ctx.scene.model(obj, ctx.frame))

    @staticmethod
    def weights(p) -> tuple[float, float, float]:
        return tuple(p["weights"]) if p["intensity"] == "custom" else WEIGHTS[p["intensity"]]

    def views(self, ctx, obj, p, view):
        curved = p["shape"] == "curved"
        plane = self.plane(ctx, obj, view)
        bg = [*ctx.scene.background, 1.0]
        both = p["outlines"] == "both"
        rview = reflect.reflection_view(ctx, name=f"reflect.{obj.name}", camera=obj.name,
                                        texture=f"reflection.{obj.name}", plane=plane, by=obj.name, clear=bg,
                                        outlines=both or p["importance"] == "reflection",
                                        scale=p["reflection_scale"], fov_y_deg=p["fov_deg"] if curved else None)
        size = ctx.scaled(p["transmission_scale"])
        tview = View(name=f"behind.{obj.name}", camera=f"{obj.name}.behind", view_proj=view.view_proj, eye=view.eye,
                     view=view.view, color=ctx.sized(f"transmission.{obj.name}", size), size=size, clear=bg,
                     mirrored=view.mirrored, outlines=both or p["importance"] == "transmission",
                     include=lambda o: ctx.technique_of(o).reflected,
                     clip_plane=None if curved else -plane, by=obj.name,
                     clip_why="wholly in front of the surface (not seen through it)")
        return [rview, tview]

    def cull(self, ctx, obj, p, view):
        if p["shape"] == "planar" and not reflect.facing(self.plane(ctx, obj, view), view.eye):
            return "the surface faces away from the camera"
        return None

    def draw(self, ctx, obj, p, view):
        variant = f"outline-{'on' if view.has_target('ids') else 'off'}_shape-{p['shape']}"
        rview, tview = ctx.views[f"reflect.{obj.name}"], ctx.views[f"behind.{obj.name}"]
        curved = p["shape"] == "curved"

        def build(ec, fi):
            st = ec.manifest.stage(self.name, variant, "reflect_transmit.frag")
            pl = ec.pipeline(self.name, variant, "surface", view.formats(), view.mirrored)
            block = pack(st, 1, 1, {
                "reflect_view_proj": rview.view_proj, "plane": rview.clip_plane,
                "weights": [*self.weights(p), 1.0 if p["importance"] == "reflection" else 0.0],
                "blend": [p["threshold"], p["t"], p["k_sub"], p["k_add"]],
                "highlight": [*p["highlight_color"], p["highlight_offset"]]})
            binds = reflector_bindings(ec, view, obj, st, (1.0, 1.0, 1.0), p["outline_width"],
                                       (f"rt.{obj.name}", block), rview.color, (tview.color, None))
            if curved:
                ramp = ec.static_texture(f"tex.{p['highlight_ramp']}",
                                         lambda: textures.load(ctx.scene.textures[p["highlight_ramp"]]))
                binds += [{"set": 1, "binding": 6, "kind": "texture", "resource": ramp},
                          {"set": 1, "binding": 7, "kind": "sampler", "resource": "nearest_clamp"}]
            return ec.mesh_draw(obj, pl, binds)
        return Draw(obj, self.name, variant, build, reads=(rview.color, tview.color))


TECHNIQUE = ReflectTransmit()
