"""Image comparison: NVIDIA FLIP (mean and a high percentile), the maximum absolute
difference, and the fraction of pixels whose difference exceeds a small threshold.

Thresholds are data (`tests/golden/thresholds.toml`): a `[default.reference]` and
`[default.golden]` table, overridden per scene and runtime under
`[scene."<scene>".runtime."<runtime>".reference|golden]`. A comparison passes when every
metric is within its threshold. Images are read and written with OpenImageIO.

Memory: `compare` streams the images in strips of `STRIP` rows (each with `HALO` rows of
context above and below, more than FLIP's widest filter at its default 67 pixels per degree,
so every strip's FLIP values equal the whole image's; tests/test_scale.py checks it). What
it holds besides the two uint8 images is one float32 FLIP value per pixel (for the 99th
percentile) and, with `want_map`, the uint8 colour map: about 4 + 3 bytes a pixel, instead
of float copies of both images and FLIP's working buffers for the whole frame.
"""
from __future__ import annotations

import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

METRICS = ("max_abs", "frac_over", "flip_mean", "flip_p99")


@dataclass
class Comparison:
    max_abs: int
    frac_over: float
    flip_mean: float
    flip_p99: float
    error_map: np.ndarray | None = None       # H x W x 3 uint8, magma-coloured FLIP map

    def metrics(self) -> dict:
        return {m: getattr(self, m) for m in METRICS}

    def failures(self, limits: dict) -> list[str]:
        return [f"{m} {getattr(self, m):.6g} > {limits[m]:.6g}" for m in METRICS if getattr(self, m) > limits[m]]


STRIP = 256               # rows per strip
HALO = 32                 # rows of context each side of a strip (FLIP's filters reach 16 at most)


def _strips(h: int):
    for y0 in range(0, h, STRIP):
        y1 = min(h, y0 + STRIP)
        yield y0, y1, max(0, y0 - HALO), min(h, y1 + HALO)


def compare(ref: np.ndarray, test: np.ndarray, pixel_threshold: int = 2, want_map: bool = False) -> Comparison:
    """Metrics of `test` against `ref` (H x W x 3 or 4 uint8; alpha ignored), strip by strip.
    `want_map`: also the magma-coloured FLIP map, H x W x 3 uint8 (zeros for identical images)."""
    if ref.shape != test.shape:
        raise ValueError(f"image sizes differ: {ref.shape} vs {test.shape}")
    h, w = ref.shape[:2]
    max_abs, over = 0, 0
    for y0, y1, _, _ in _strips(h):
        d = np.abs(ref[y0:y1, :, :3].astype(np.int16) - test[y0:y1, :, :3].astype(np.int16)).max(axis=-1)
        if d.size:
            max_abs = max(max_abs, int(d.max()))
            over += int((d > pixel_threshold).sum())
    frac = over / (h * w) if h * w else 0.0
    cmap = np.zeros((h, w, 3), np.uint8) if want_map else None
    if max_abs == 0:      # FLIP of identical images is 0; skip its cost
        return Comparison(0, 0.0, 0.0, 0.0, cmap)
    import flip_evaluator as flip
    emap = np.empty((h, w), np.float32)
    for y0, y1, a, b in _strips(h):
        r = ref[a:b, :, :3].astype(np.float32) / 255.0
        t = test[a:b, :, :3].astype(np.float32) / 255.0
        e, _, _ = flip.evaluate(r, t, "LDR", applyMagma=False, computeMeanError=False)
        emap[y0:y1] = np.asarray(e).reshape(b - a, w)[y0 - a:y1 - a]
        if want_map:
            c, _, _ = flip.evaluate(r, t, "LDR", applyMagma=True, computeMeanError=False)
            c = np.asarray(c, dtype=np.float32).reshape(b - a, w, 3)[y0 - a:y1 - a]
            cmap[y0:y1] = np.clip(c * 255.0 + 0.5, 0, 255).astype(np.uint8)
    mean = float(emap.mean(dtype=np.float64))
    return Comparison(max_abs, frac, mean, float(np.percentile(emap, 99)), cmap)


def read_png(path: Path) -> np.ndarray:
    import OpenImageIO as oiio
    buf = oiio.ImageBuf(str(path))
    px = buf.get_pixels(oiio.UINT8)
    if buf.has_error or px is None:
        raise OSError(f"{path}: cannot read image: {buf.geterror()}")
    if px.shape[2] == 3:
        px = np.concatenate([px, np.full(px.shape[:2] + (1,), 255, np.uint8)], axis=2)
    return np.ascontiguousarray(px)


def write_png(path: Path, img: np.ndarray) -> None:
    """Atomic PNG write through OpenImageIO: a temporary file beside `path` with a name no
    other writer uses (pid and random bits), created with mode 0666 less the umask (as any new
    file; mkstemp's 0600 is not), renamed over `path` when complete."""
    import os
    import secrets
    import OpenImageIO as oiio
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if img.dtype != np.uint8:
        img = np.clip(img * 255.0 + 0.5, 0, 255).astype(np.uint8)
    h, w, c = img.shape
    tmp = str(path.parent / f".{path.stem}.{os.getpid()}.{secrets.token_hex(4)}.png")
    os.close(os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666))
    try:
        out = oiio.ImageOutput.create(tmp)
        if out is None:
            raise OSError(f"{path}: OpenImageIO cannot write PNG: {oiio.geterror()}")
        spec = oiio.ImageSpec(w, h, c, oiio.UINT8)
        spec.attribute("png:compressionLevel", 6)
        spec.attribute("DateTime", "")
        if not out.open(tmp, spec) or not out.write_image(np.ascontiguousarray(img)):
            raise OSError(f"{path}: cannot write PNG: {out.geterror()}")
        out.close()
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def load_thresholds(path: Path) -> dict:
    with open(path, "rb") as f:
        return tomllib.load(f)


def limits_for(th: dict, scene: str, runtime: str, kind: str) -> dict:
    """[default.<kind>], then [runtime.<runtime>.<kind>], then [scene.<scene>.runtime.<runtime>.<kind>]."""
    out = dict(th["default"][kind])
    out.update(th.get("runtime", {}).get(runtime, {}).get(kind, {}))
    out.update(th.get("scene", {}).get(scene, {}).get("runtime", {}).get(runtime, {}).get(kind, {}))
    missing = [m for m in METRICS + ("pixel_threshold",) if m not in out]
    if missing:
        raise ValueError(f"thresholds: [default.{kind}] lacks {', '.join(missing)}")
    return out
