"""mirror: planar reflectors, Diepstraten & Ertl section 2 types I and II (shaders/mirror/).

An object of this technique (a `plane` mesh) reads one view: the scene (reflected objects
only) from the main camera mirrored in its plane, into `reflection.<name>`, with the near
plane on the mirror. Its draw looks that texture up at each fragment's framebuffer position
and, with `highlight`, adds the moving streak texture (type I); without, it is a partial
reflector mixed with its colour by `reflectivity` (type II). The draw is culled when the
mirror faces away from the camera; the graph then culls the reflection's passes.
"""
from __future__ import annotations

import numpy as np

from .. import reflect, textures, xform
from ._objects import OUTLINE_WIDTH, REFLECTION_SCALE, reflector_bindings, surface_frame
from ..technique import Draw, Param, PlanError, Technique



class Mirror(Technique):
    name = "mirror"
    reflected = False
    summary = "Planar mirror: the mirrored camera's image looked up in screen space, plus moving streaks."
    params = (
        Param("color", "rgb", (0.2, 0.2, 0.25), "surface colour (seen where reflectivity < 1)"),
        Param("reflectivity", "float", 1.0, "1: perfect mirror (type I); below 1 mixes with the colour (type II)", 0.0, 1.0),
        Param("highlight", "bool", True, "draw the moving streak highlight (type I); false: type II"),
        Param("streaks", "texture", None, "a name from [textures]: the binary streak texture (required with highlight)"),
        Param("highlight_color", "rgb", (1.0, 1.0, 1.0), "colour of the streaks"),
        Param("streak_weight", "float", 0.5, "weight of the view-dependent streak offset", -100.0, 100.0),
        OUTLINE_WIDTH,
        REFLECTION_SCALE,
    )

    def check(self, scene, obj, p, at):
        if p["highlight"] and p["streaks"] is None:
            raise PlanError(f"{at}.params.streaks: required when highlight = true (a name from [textures])")
        if obj.mesh.kind != "plane":
            raise PlanError(f"{at}.mesh.kind: a planar mirror needs a 'plane' mesh, not '{obj.mesh.kind}'")

    def plane(self, ctx, obj) -> np.ndarray:
        return xform.transform_plane(ctx.scene.model(obj, ctx.frame))

    def views(self, ctx, obj, p, view):
        bg = [*ctx.scene.background, 1.0]
        return [reflect.reflection_view(ctx, name=f"reflect.{obj.name}", camera=obj.name,
                                        texture=f"reflection.{obj.name}", plane=self.plane(ctx, obj), by=obj.name,
                                        clear=bg, scale=p["reflection_scale"])]

    def cull(self, ctx, obj, p, view):
        if not reflect.facing(self.plane(ctx, obj), view.eye):
            return "the mirror faces away from the camera"
        return None

    def draw(self, ctx, obj, p, view):
        variant = f"highlight-{'on' if p['highlight'] else 'off'}_outline-{'on' if view.has_target('ids') else 'off'}"
        texture = ctx.views[f"reflect.{obj.name}"].color

        def build(ec, fi):
            st = ec.manifest.stage(self.name, variant, "mirror.frag")
            pl = ec.pipeline(self.name, variant, "surface", view.formats(), view.mirrored)
            extra = None
            if p["highlight"]:
                extra = (ec.static_texture(f"tex.{p['streaks']}", lambda: textures.load(ctx.scene.textures[p["streaks"]])),
                         "nearest_repeat")
            binds = reflector_bindings(ec, view, obj, st, p["color"], p["outline_width"],
                                       (f"mirror.{obj.name}", mirror_block(st, ctx.scene, obj, fi, p)), texture, extra)
            return ec.mesh_draw(obj, pl, binds)
        return Draw(obj, self.name, variant, build, reads=(texture,))


def mirror_block(stage_entry, scene, obj, frame: int, p: dict) -> bytes:
    from ..emit import pack
    center, u, width, v, height = surface_frame(scene, obj, frame)
    return pack(stage_entry, 1, 1, {
        "center": [*center, 1.0],
        "axis_u": [*u, width],
        "axis_v": [*v, height],
        "highlight": [*p["highlight_color"], p["streak_weight"]],
        "surface": [p["reflectivity"], 0.0, 0.0, 0.0],
    })


TECHNIQUE = Mirror()
