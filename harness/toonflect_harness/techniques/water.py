"""water: cartoon water, Diepstraten & Ertl section 2, type III (shaders/water/).

The reflection acts like a shadow, not a mirror: the scene's reflected objects are rendered
from the main camera mirrored in the water plane into `reflection.<name>`, cleared to
transparent and without outlines (the paper leaves out the pen-and-ink lines of reflected
objects), so its alpha is a mask of the reflected objects. The water draw looks that mask
up at its framebuffer pixel shifted by a 2D displacement texture (whole pixels, scrolled
over frames: the shadow wobbles), and shows `shadow_color` where the mask is set,
`water_color` elsewhere. Refraction is ignored. Needs a `plane` mesh (normal +y).
The displacement texture is laid over the framebuffer (`cell` pixels per texel), not over the
water's surface, and every lookup is an integer texel fetch: so every target computes the
same pixel, which texture coordinates interpolated over the surface do not guarantee (a
texel edge hit by one rasteriser and missed by another flips a pixel between the tones).
"""
from __future__ import annotations

import math

from .. import reflect, textures, xform
from ..emit import pack
from ._objects import OUTLINE_WIDTH, REFLECTION_SCALE, reflector_bindings
from ..technique import Draw, Param, PlanError, Technique

SCROLL_DIRECTION = (1.0, 0.5)     # texels per frame, times `speed`


class Water(Technique):
    name = "water"
    reflected = False
    summary = "Cartoon water: the mirrored mask of the reflected objects as a wavy shadow tone."
    params = (
        Param("water_color", "rgb", (0.3, 0.55, 0.85), "colour of open water"),
        Param("shadow_color", "rgb", (0.18, 0.36, 0.62), "the darker water tone where an object is reflected"),
        Param("displacement", "texture", doc="a name from [textures]: the 2D displacement (rg, 0.5 = none), "
                                             "e.g. generate = \"displacement\""),
        Param("amplitude", "int", 3, "largest shift of the mask lookup, whole pixels", 0, 256),
        Param("cell", "int", 4, "framebuffer pixels per displacement texel (the ripple size)", 1, 256),
        Param("speed", "float", 4.0, "scroll of the displacement texture per frame, texels along (1, 0.5)", 0.0, 4096.0),
        OUTLINE_WIDTH,
        REFLECTION_SCALE,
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
            size = ec.script["textures"][disp]["width"], ec.script["textures"][disp]["height"]
            sx, sy = (math.floor(fi * p["speed"] * d) % n for d, n in zip(SCROLL_DIRECTION, size))
            block = pack(st, 1, 1, {"water_color": [*p["water_color"], 1.0], "shadow_color": [*p["shadow_color"], 1.0],
                                    "displacement": [p["amplitude"], p["cell"], sx, sy]})
            return ec.mesh_draw(obj, pl, reflector_bindings(ec, view, obj, st, p["water_color"], p["outline_width"],
                                                            (f"water.{obj.name}", block), rview.color,
                                                            (disp, None), reflection_sampler=None))
        return Draw(obj, self.name, variant, build, reads=(rview.color,))


TECHNIQUE = Water()
