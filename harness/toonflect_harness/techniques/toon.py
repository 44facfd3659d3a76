"""toon: Lake et al. hard shading [LMHB00] (shaders/toon/): colour x light x ramp(max(N.L, 0)).

Draws one object per draw in any view. With a view that has the outline G-buffer target
(`ids`), it uses the `outline-on` variant, which also writes (object id, width) there.
"""
from __future__ import annotations

from ._objects import OUTLINE_WIDTH, object_block
from ..technique import Draw, Param, Technique



class Toon(Technique):
    name = "toon"
    summary = "Hard shading with an N x 1 ramp (Lake et al. 2000)."
    params = (
        Param("color", "rgb", (0.8, 0.8, 0.8), "material colour"),
        Param("ramp", "ramp", doc="a name from [ramps]: the N x 1 shading ramp, looked up with max(N.L, 0)"),
        OUTLINE_WIDTH,
    )

    def draw(self, ctx, obj, p, view):
        variant = f"outline-{'on' if view.has_target('ids') else 'off'}"

        def build(ec, fi):
            st = ec.manifest.stage(self.name, variant, "toon.frag")
            ramp = ec.static_texture(f"ramp.{p['ramp']}", ctx.scene.ramps[p["ramp"]].rgba8)
            pl = ec.pipeline(self.name, variant, "shade", view.formats(), view.mirrored)
            return ec.mesh_draw(obj, pl, [
                {"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": ec.camera_block(view)},
                {"set": 1, "binding": 0, "kind": "uniform_buffer",
                 "resource": object_block(ec, obj, st, p["color"], p["outline_width"])},
                {"set": 1, "binding": 1, "kind": "texture", "resource": ramp},
                {"set": 1, "binding": 2, "kind": "sampler", "resource": "nearest_clamp"}])
        return Draw(obj, self.name, variant, build)


TECHNIQUE = Toon()
