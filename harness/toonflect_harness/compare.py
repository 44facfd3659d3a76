"""Image comparison: NVIDIA FLIP (mean and a high percentile), the maximum absolute
difference, and the fraction of pixels whose difference exceeds a small threshold.

Thresholds are data (`tests/golden/thresholds.toml`): a `[default.reference]` and
`[default.golden]` table, overridden per scene and runtime under
`[scene."<scene>".runtime."<runtime>".reference|golden]`. A comparison passes when every
metric is within its threshold. Images are read and written with OpenImageIO.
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
    error_map: np.ndarray | None = None       # H x W x 3 float, magma-coloured FLIP map

    def metrics(self) -> dict:
        return {m: getattr(self, m) for m in METRICS}

    def failures(self, limits: dict) -> list[str]:
        return [f"{m} {getattr(self, m):.6g} > {limits[m]:.6g}" for m in METRICS if getattr(self, m) > limits[m]]


def compare(ref: np.ndarray, test: np.ndarray, pixel_threshold: int = 2, want_map: bool = False) -> Comparison:
    if ref.shape != test.shape:
        raise ValueError(f"image sizes differ: {ref.shape} vs {test.shape}")
    d = np.abs(ref.astype(np.int16) - test.astype(np.int16))[..., :3]
    max_abs = int(d.max()) if d.size else 0
    frac = float((d.max(axis=-1) > pixel_threshold).mean())
    if max_abs == 0:      # FLIP of identical images is 0; skip its cost
        return Comparison(0, 0.0, 0.0, 0.0, np.zeros(ref.shape[:2] + (3,), np.float32) if want_map else None)
    import flip_evaluator as flip
    r = ref[..., :3].astype(np.float32) / 255.0
    t = test[..., :3].astype(np.float32) / 255.0
    emap, mean, _ = flip.evaluate(r, t, "LDR", applyMagma=False)
    emap = np.asarray(emap).reshape(ref.shape[:2])
    cmap = None
    if want_map:
        cmap, _, _ = flip.evaluate(r, t, "LDR", applyMagma=True, computeMeanError=False)
        cmap = np.asarray(cmap, dtype=np.float32)
    return Comparison(max_abs, frac, float(mean), float(np.percentile(emap, 99)), cmap)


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
    out = dict(th["default"][kind])
    out.update(th.get("scene", {}).get(scene, {}).get("runtime", {}).get(runtime, {}).get(kind, {}))
    missing = [m for m in METRICS + ("pixel_threshold",) if m not in out]
    if missing:
        raise ValueError(f"thresholds: [default.{kind}] lacks {', '.join(missing)}")
    return out
