"""curved_mirror: curved perfect mirrors and curved partial reflectors, Diepstraten & Ertl
section 2, types I (curved) and II (curved) (shaders/curved_mirror/).

No cube map (the paper finds it too distorted for toon style): the reflection is rendered
like a planar mirror's, from the main camera mirrored in one plane, with a much wider field
of view (`fov_deg`). The plane is the side of the object's bounding box that faces the viewer:
the principal-axis choice of shear-warp [LL94], i.e. of the six faces of the object's
(oriented) box the one whose outward normal is most aligned with the direction from the box
centre to the eye. It switches as the camera moves. Each vertex is projected onto that plane
and looked up in the reflection with the virtual camera's matrix. The curvature highlight is
an N x 1 ramp looked up with N.V + `highlight_offset`: a band at small N.V marks the
silhouette region (the paper's "simple trick"). `reflectivity` < 1 mixes in the surface
colour (type II curved keeps the highlight).
"""
from __future__ import annotations

from .. import reflect, textures
from ..emit import pack
from ._objects import OUTLINE_WIDTH, REFLECTION_SCALE, reflector_bindings
from ..technique import Draw, Param, Technique

DEFAULT_FOV_DEG = 120.0


class CurvedMirror(Technique):
    name = "curved_mirror"
    reflected = False
    summary = "Curved mirror: a wide-angle planar-style reflection on the facing box side, plus an N.V highlight ramp."
    params = (
        Param("color", "rgb", (0.2, 0.2, 0.25), "surface colour (seen where reflectivity < 1)"),
        Param("reflectivity", "float", 1.0, "1: perfect curved mirror (type I); below 1 mixes with the colour (type II)", 0.0, 1.0),
        Param("fov_deg", "float", DEFAULT_FOV_DEG, "vertical field of view of the virtual camera, degrees", 10.0, 170.0),
        Param("highlight_ramp", "texture", doc="a name from [textures]: the N x 1 curvature highlight ramp (red channel), "
                                               "e.g. generate = \"band\""),
        Param("highlight_offset", "float", 0.0, "added to N.V before the ramp lookup: moves the highlight over the object", -1.0, 1.0),
        Param("highlight_color", "rgb", (1.0, 1.0, 1.0), "colour of the curvature highlight"),
        OUTLINE_WIDTH,
        REFLECTION_SCALE,
    )

    def views(self, ctx, obj, p, view):
        plane = reflect.box_side_plane(ctx.scene, obj, ctx.frame, view.eye)
        return [reflect.reflection_view(ctx, name=f"reflect.{obj.name}", camera=obj.name,
                                        texture=f"reflection.{obj.name}", plane=plane, by=obj.name,
                                        clear=[*ctx.scene.background, 1.0], scale=p["reflection_scale"],
                                        fov_y_deg=p["fov_deg"])]

    def draw(self, ctx, obj, p, view):
        variant = f"outline-{'on' if view.has_target('ids') else 'off'}"
        rview = ctx.views[f"reflect.{obj.name}"]

        def build(ec, fi):
            st = ec.manifest.stage(self.name, variant, "curved_mirror.frag")
            pl = ec.pipeline(self.name, variant, "surface", view.formats(), view.mirrored)
            ramp = ec.static_texture(f"tex.{p['highlight_ramp']}",
                                     lambda: textures.load(ctx.scene.textures[p["highlight_ramp"]]))
            block = pack(st, 1, 1, {"reflect_view_proj": rview.view_proj, "plane": rview.clip_plane,
                                    "highlight": [*p["highlight_color"], p["highlight_offset"]],
                                    "surface": [p["reflectivity"], 0.0, 0.0, 0.0]})
            return ec.mesh_draw(obj, pl, reflector_bindings(ec, view, obj, st, p["color"], p["outline_width"],
                                                            (f"curved.{obj.name}", block), rview.color,
                                                            (ramp, "nearest_clamp")))
        return Draw(obj, self.name, variant, build, reads=(rview.color,))


TECHNIQUE = CurvedMirror()
