"""Scene textures: generated (by name, with parameters) or read from an image file.

Generators
- `streaks` (params: size = 64, count = 5, seed = 1, widths = [1, 2, 3, 5, 8]): the binary
  streak highlight of a planar perfect mirror (Diepstraten & Ertl, type I): `count` parallel
  diagonal streaks of different thickness, white on black, tileable (the offset that moves
  them wraps with repeat addressing).
Images are read with OpenImageIO and converted to rgba8, rows top to bottom.
All outputs are H x W x 4 uint8 arrays, deterministic for the same parameters.
"""
from __future__ import annotations

import numpy as np

from .scene import SceneError, Texture


def streaks(size: int = 64, count: int = 5, seed: int = 1, widths=(1, 2, 3, 5, 8)) -> np.ndarray:
    if not (8 <= size <= 1024) or not (1 <= count <= size // 2):
        raise ValueError(f"streaks: need 8 <= size <= 1024 and 1 <= count <= size/2, got size={size}, count={count}")
    rng = np.random.default_rng(seed)
    starts = np.sort(rng.choice(size, size=count, replace=False))
    thick = [int(widths[int(i) % len(widths)]) for i in rng.integers(0, len(widths), size=count)]
    y, x = np.mgrid[0:size, 0:size]
    s = (x + y) % size                          # diagonal coordinate, period `size` on both axes
    on = np.zeros((size, size), dtype=bool)
    for st, t in zip(starts, thick):
        on |= ((s - st) % size) < t
    img = np.zeros((size, size, 4), dtype=np.uint8)
    img[on, :3] = 255
    img[..., 3] = 255
    return img


GENERATORS = {"streaks": streaks}


def load(tex: Texture) -> np.ndarray:
    if tex.generate is not None:
        gen = GENERATORS.get(tex.generate)
        if gen is None:
            raise SceneError(f"textures.{tex.name}.generate: unknown generator '{tex.generate}' (known: {', '.join(GENERATORS)})")
        try:
            return gen(**tex.params)
        except (TypeError, ValueError) as e:
            raise SceneError(f"textures.{tex.name}.params: {e}") from None
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(str(tex.image))
    if buf.has_error:
        raise SceneError(f"{tex.image}: cannot read image: {buf.geterror()}")
    px = buf.get_pixels(oiio.UINT8)
    if px is None or px.ndim != 3:
        raise SceneError(f"{tex.image}: cannot read image pixels")
    h, w, c = px.shape
    out = np.full((h, w, 4), 255, dtype=np.uint8)
    if c == 1:
        out[..., :3] = px[..., :1]
    else:
        out[..., :min(c, 4)] = px[..., :min(c, 4)]
    return out
