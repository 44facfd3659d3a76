"""water: cartoon water, Diepstraten & Ertl section 2, type III (shaders/water/).

The reflection acts like a shadow, not a mirror: the scene's reflected objects are rendered
from the main camera mirrored in the water plane into `reflection.<name>`, cleared to
transparent and without outlines (the paper leaves out the pen-and-ink lines of reflected
objects), so its alpha is a mask of the reflected objects. The water draw looks that mask
up at its framebuffer position shifted by a 2D displacement texture (in pixels, scrolled
over frames: the shadow wobbles), and shows `shadow_color` where the mask is set,
`water_color` elsewhere. Refraction is ignored. Needs a `plane` mesh (normal +y).
"""
from __future__ import annotations

import math

from .. import reflect, textures, xform
from ..emit import pack
from ._objects import reflector_bindings
from ..technique import Draw, Param, PlanError, Technique

MAX_OUTLINE_WIDTH = 8
SCROLL_DIRECTION = (1.0, 0.5)     # texture units per frame, times `speed`


class Water(Technique):
    name = "water"
    reflected = False
    summary = "Cartoon water: the mirrored mask of the reflected objects as a wavy shadow tone."
    params = (
        Param("water_color", "rgb", (0.3, 0.55, 0.85), "colour of open water"),
        Param("shadow_color", "rgb", (0.18, 0.36, 0.62), "the darker water tone where an object is reflected"),
        Param("displacement", "texture", doc="a name from [textures]: the 2D displacement (rg, 0.5 = none), "
                                             "e.g. generate = \"displacement\""),
        Param("amplitude", "float", 3.0, "largest shift of the mask lookup, pixels", 0.0, 256.0),
        Param("scale", "float", 0.4, "displacement texture repeats per world unit", 0.0, 1000.0),
        Param("speed", "float", 0.07, "scroll of the displacement texture per frame, texture units along (1, 0.5)", 0.0, 100.0),
        Param("outline_width", "int", 0, "outline width in pixels of the water surface itself (0: none)", 0, MAX_OUTLINE_WIDTH),
        Param("reflection_scale", "float", 1.0, "resolution of the reflection mask, relative to the frame", 0.05, 1.0),
    )

    def check(self, scene, obj, p, at):
        if obj.mesh.kind != "plane":
            raise PlanError(f"{at}.mesh.kind: water needs a 'plane' mesh, not '{obj.mesh.kind}'")

    def plane(self, ctx, obj):
        return xform.transform_plane(ctx.scene.model(obj, ctx.frame))

    def views(self, ctx, obj, p, view):
        return [reflect.reflection_view(ctx, name=f"reflect.{obj.name}", camera=obj.name,
                                        texture=f"reflection.{obj.name}", plane=self.plane(ctx, obj), by=obj.name,
                                        clear=[0.0, 0.0, 0.0, 0.0], outlines=False, scale=p["reflection_scale"])]

    def cull(self, ctx, obj, p, view):
        if not reflect.facing(self.plane(ctx, obj), view.eye):
            return "the water faces away from the camera"
        return None

    def draw(self, ctx, obj, p, view):
        variant = f"outline-{'on' if view.has_target('ids') else 'off'}"
        rview = ctx.views[f"reflect.{obj.name}"]

        def build(ec, fi):
            st = ec.manifest.stage(self.name, variant, "water.frag")
            pl = ec.pipeline(self.name, variant, "surface", view.formats(), view.mirrored)
            disp = ec.static_texture(f"tex.{p['displacement']}",
                                     lambda: textures.load(ctx.scene.textures[p["displacement"]]))
            sx, sy = (math.fmod(fi * p["speed"] * d, 1.0) for d in SCROLL_DIRECTION)
            block = pack(st, 1, 1, {"water_color": [*p["water_color"], 1.0], "shadow_color": [*p["shadow_color"], 1.0],
                                    "displacement": [p["amplitude"], p["scale"], sx, sy]})
            return ec.mesh_draw(obj, pl, reflector_bindings(ec, view, obj, st, p["water_color"], p["outline_width"],
                                                            (f"water.{obj.name}", block), rview.color,
                                                            (disp, "nearest_repeat")))
        return Draw(obj, self.name, variant, build, reads=(rview.color,))


TECHNIQUE = Water()
