"""Helpers shared by the techniques that draw scene objects (not a technique: no TECHNIQUE).

`OUTLINE_WIDTH` and `REFLECTION_SCALE` are the params several techniques declare alike.
`surface_frame` is the streak frame of a planar surface. `object_block` packs the ObjectUniforms block of include/object_pars.glsl into buffer
`object.<name>`, the same in every pass of a frame. The object id written to the outline
G-buffer is the object's index + 1 (0 is the background).
"""
from __future__ import annotations

import numpy as np

from .. import xform
from ..emit import pack
from ..technique import Param

# Declared by every technique whose objects take part in outlining (the outline technique
# reads `outline_width`); 32 is the widest search radius variant of shaders/outline/.
OUTLINE_WIDTH = Param("outline_width", "int", 0, "outline width in pixels (0: none)", 0, 32)
# Declared by every reflector: the size of its reflection texture.
REFLECTION_SCALE = Param("reflection_scale", "float", 1.0, "resolution of the reflection texture, relative to the frame",
                         0.05, 1.0)


def object_block(ec, obj, stage_entry: dict, color, outline_width: int = 0) -> str:
    model = ec.scene.model(obj, ec.fi)
    data = pack(stage_entry, 1, 0, {"model": model, "normal_matrix": xform.normal_matrix(model),
                                    "color": [*color, 1.0], "outline": [obj.index + 1, outline_width, 0, 0]})
    return ec.frame_buffer(f"object.{obj.name}", data)


def reflector_bindings(ec, view, obj, stage_entry: dict, color, outline_width: int, block: tuple[str, bytes],
                       reflection: str, extra: tuple[str, str | None] | None = None,
                       reflection_sampler: str | None = "nearest_clamp") -> list[dict]:
    """The bindings every reflecting surface shares: frame (set 0), object block (set 1,
    binding 0), its own block `block` = (buffer name, bytes) at binding 1, the reflection
    texture with a sampler at 2 and 3, and optionally (texture, sampler) at 4, 5. A sampler of
    None is left out (a texture read with texelFetch only)."""
    binds = [{"set": 0, "binding": 0, "kind": "uniform_buffer", "resource": ec.camera_block(view)},
             {"set": 1, "binding": 0, "kind": "uniform_buffer",
              "resource": object_block(ec, obj, stage_entry, color, outline_width)},
             {"set": 1, "binding": 1, "kind": "uniform_buffer", "resource": ec.frame_buffer(*block)},
             {"set": 1, "binding": 2, "kind": "texture", "resource": reflection}]
    if reflection_sampler is not None:
        binds.append({"set": 1, "binding": 3, "kind": "sampler", "resource": reflection_sampler})
    if extra is not None:
        binds.append({"set": 1, "binding": 4, "kind": "texture", "resource": extra[0]})
        if extra[1] is not None:
            binds.append({"set": 1, "binding": 5, "kind": "sampler", "resource": extra[1]})
    return binds


def surface_frame(scene, obj, frame: int):
    """(centre P, unit u, width, unit v, height) of a surface's bounding box in world space, u and v
    along the mesh's x and z: where the moving streak highlight of a planar surface (mirror,
    glass) is attached (include/mirror_streak.glsl)."""
    model = scene.model(obj, frame)
    mesh = scene.mesh(obj)
    ex = mesh.extent
    u = model[:3, :3] @ np.array([1.0, 0.0, 0.0])
    v = model[:3, :3] @ np.array([0.0, 0.0, 1.0])
    width, height = float(np.linalg.norm(u)) * ex[0], float(np.linalg.norm(v)) * ex[2]
    center = (model @ np.array([*mesh.center, 1.0]))[:3]
    return center, u / np.linalg.norm(u), width, v / np.linalg.norm(v), height
