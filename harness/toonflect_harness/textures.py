"""Scene textures: generated (by name, with parameters) or read from an image file.

Generators
- `streaks` (params: size = 64, count = 5, seed = 1, widths = [1, 2, 3, 5, 8]): the binary
  streak highlight of a planar perfect mirror (Diepstraten & Ertl, type I): `count` parallel
  diagonal streaks of different thickness, white on black, tileable (the offset that moves
  them wraps with repeat addressing).
- `band` (params: size = 64, start = 0.0, end = 0.25, soft = 0): an N x 1 highlight ramp for
  the curvature highlight of a curved mirror (Diepstraten & Ertl, type I curved), looked up
  with t = N.V + offset: white where the texel centre (i + 0.5) / size lies in
  [start, end], black elsewhere, alpha 255. A band at small t marks the silhouette region.
  `soft` (texels, >= 0) fades the band's edges linearly over that many texels outside it
  (0: binary).
- `displacement` (params: size = 64, seed = 1, octaves = 3): the 2D displacement texture of
  cartoon water (type III): smooth noise, tileable (a sum of random sine waves with integer
  frequencies, so it wraps exactly), R and G the displacement in x and y as 0..255
  (128 = none, 0 = -1, 255 = +1), B 0, A 255. Octave k (k = 0 .. octaves - 1) has
  frequencies up to 2^k and amplitude 2^-k; each channel is scaled so its largest
  magnitude is 1.
Images are read with OpenImageIO and converted to rgba8, rows top to bottom; each side at most
`MAX_SIZE`. Every error is a SceneError naming the scene file and `textures.<name>`.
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


def band(size: int = 64, start: float = 0.0, end: float = 0.25, soft: float = 0) -> np.ndarray:
    if not (2 <= size <= 4096):
        raise ValueError(f"band: need 2 <= size <= 4096, got size={size}")
    if not (0.0 <= start <= end <= 1.0):
        raise ValueError(f"band: need 0 <= start <= end <= 1, got start={start}, end={end}")
    if not (0 <= soft <= size):
        raise ValueError(f"band: need 0 <= soft <= size, got soft={soft}")
    t = (np.arange(size) + 0.5) / size          # texel centres, as the lookup sees them
    inside = (t >= start) & (t <= end)
    value = inside.astype(np.float64)
    if soft > 0:
        dist = np.maximum(start - t, t - end) * size  # texels outside the band (> 0 outside)
        value = np.where(inside, 1.0, np.clip(1.0 - dist / soft, 0.0, 1.0))
    img = np.zeros((1, size, 4), dtype=np.uint8)
    img[0, :, :3] = np.round(value * 255.0).astype(np.uint8)[:, None]
    img[..., 3] = 255
    return img


def displacement(size: int = 64, seed: int = 1, octaves: int = 3) -> np.ndarray:
    if not (8 <= size <= 1024):
        raise ValueError(f"displacement: need 8 <= size <= 1024, got size={size}")
    if not (1 <= octaves <= 6) or 2 ** (octaves - 1) > size // 4:
        raise ValueError(f"displacement: need 1 <= octaves <= 6 and 2^(octaves-1) <= size/4, got octaves={octaves}, size={size}")
    rng = np.random.default_rng(seed)
    y, x = np.mgrid[0:size, 0:size] / size      # texel corners in [0, 1): period 1 on both axes
    img = np.zeros((size, size, 4), dtype=np.uint8)
    for ch in range(2):
        field = np.zeros((size, size))
        for k in range(octaves):
            top = 2 ** k
            for _ in range(3):                  # three waves per octave
                fx, fy = rng.integers(-top, top + 1, size=2)
                if fx == 0 and fy == 0:
                    fx = top
                phase = rng.uniform(0.0, 2.0 * np.pi)
                field += 2.0 ** -k * np.sin(2.0 * np.pi * (fx * x + fy * y) + phase)
        peak = np.abs(field).max()
        if peak > 0:
            field /= peak
        img[..., ch] = np.clip(np.round(127.5 + 127.5 * field), 0, 255).astype(np.uint8)
    img[..., 3] = 255
    return img


GENERATORS = {"streaks": streaks, "band": band, "displacement": displacement}


MAX_SIZE = 16384         # largest image side every runtime takes (the scene schema's largest frame)


def load(tex: Texture) -> np.ndarray:
    """The texture's H x W x 4 uint8 pixels. Raises SceneError naming the scene file (``tex.where``)
    and the texture's field."""
    at = f"{tex.where}: textures.{tex.name}" if tex.where else f"textures.{tex.name}"
    if tex.generate is not None:
        gen = GENERATORS.get(tex.generate)
        if gen is None:
            raise SceneError(f"{at}.generate: unknown generator '{tex.generate}' (known: {', '.join(GENERATORS)})")
        try:
            return gen(**tex.params)
        except (TypeError, ValueError, ZeroDivisionError, OverflowError, IndexError) as e:
            raise SceneError(f"{at}.params: {e}") from None
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(str(tex.image))
    if buf.has_error:
        raise SceneError(f"{at}.image: {tex.image}: cannot read image: {buf.geterror()}")
    spec = buf.spec()
    if not (1 <= spec.width <= MAX_SIZE and 1 <= spec.height <= MAX_SIZE):
        raise SceneError(f"{at}.image: {tex.image}: {spec.width} x {spec.height} pixels; each side must be 1 .. {MAX_SIZE}")
    px = buf.get_pixels(oiio.UINT8)
    if px is None or px.ndim != 3 or buf.has_error:
        raise SceneError(f"{at}.image: {tex.image}: cannot read image pixels: {buf.geterror()}")
    h, w, c = px.shape
    out = np.full((h, w, 4), 255, dtype=np.uint8)
    if c == 1:
        out[..., :3] = px[..., :1]
    else:
        out[..., :min(c, 4)] = px[..., :min(c, 4)]
    return out
