"""Helpers shared by the techniques that draw scene objects (not a technique: no TECHNIQUE).

`object_block` packs the ObjectUniforms block of include/object_pars.glsl into buffer
`object.<name>`, the same in every pass of a frame. The object id written to the outline
G-buffer is the object's index + 1 (0 is the background).
"""
from __future__ import annotations

from .. import xform
from ..emit import pack


def object_block(ec, obj, stage_entry: dict, color, outline_width: int = 0) -> str:
    model = ec.scene.model(obj, ec.fi)
    data = pack(stage_entry, 1, 0, {"model": model, "normal_matrix": xform.normal_matrix(model),
                                    "color": [*color, 1.0], "outline": [obj.index + 1, outline_width, 0, 0]})
    return ec.frame_buffer(f"object.{obj.name}", data)
