"""Pixel-by-pixel comparison of two images from the interpreter or the GPU.

Both inputs follow the ``.npy`` convention: float32 RGBA ``(height, width, 4)``, row 0 at the top,
NaN where the quad does not cover.  Only pixels covered in *both* images are compared; a pixel
covered in one and not the other counts as a coverage mismatch.

    >>> import numpy as np
    >>> a = np.zeros((2, 2, 4), np.float32); b = a.copy(); b[0, 0, 0] = 0.5
    >>> r = compare_images(a, b)
    >>> (r.pixels, r.max_abs, round(r.frac_over_1_255, 2))
    (4, 0.5, 0.25)
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

ONE_LSB = 1.0 / 255.0


@dataclass
class Comparison:
    pixels: int  # covered in both
    max_abs: float
    rmse: float
    psnr_db: float  # inf when identical
    frac_over_1_255: float  # share of compared pixels with some channel off by more than 1/255
    coverage_mismatch: int = 0  # covered in one image only
    worst: list[dict] = field(default_factory=list)  # [{"row", "col", "abs", "a", "b"}], worst first

    def to_json(self) -> dict:
        out = asdict(self)
        if math.isinf(out["psnr_db"]):
            out["psnr_db"] = None  # JSON has no infinity; null = identical images (or max_abs is null)
        for key in ("max_abs", "rmse"):
            if math.isinf(out[key]):
                out[key] = None  # an infinite difference (an image holds inf)
        return out


def compare_images(a: np.ndarray, b: np.ndarray, *, channels: int = 4, worst: int = 5) -> Comparison:
    """Compare two (H, W, C) float images over the pixels both cover."""
    if a.shape[:2] != b.shape[:2]:
        raise ValueError(f"image sizes differ: {a.shape[1]}x{a.shape[0]} vs {b.shape[1]}x{b.shape[0]}")
    a = _as_hwc(a)[..., :channels].astype(np.float64)
    b = _as_hwc(b)[..., :channels].astype(np.float64)
    covered_a = ~np.isnan(a).any(axis=-1)
    covered_b = ~np.isnan(b).any(axis=-1)
    both = covered_a & covered_b
    mismatch = int((covered_a ^ covered_b).sum())
    n = int(both.sum())
    if n == 0:
        return Comparison(0, 0.0, 0.0, math.inf, 0.0, mismatch)
    with np.errstate(invalid="ignore", over="ignore"):
        diff = np.where(a[both] == b[both], 0.0, np.abs(a[both] - b[both]))  # (n, C); equal infinities differ by 0
        mse = float(np.mean(diff**2))
    per_pixel = diff.max(axis=-1)
    rmse = math.sqrt(mse)
    psnr = math.inf if mse == 0 else -math.inf if math.isinf(mse) else 10.0 * math.log10(1.0 / mse)
    return Comparison(
        pixels=n,
        max_abs=float(per_pixel.max()),
        rmse=rmse,
        psnr_db=psnr,
        frac_over_1_255=float((per_pixel > ONE_LSB * 1.0001).mean()),
        coverage_mismatch=mismatch,
        worst=_worst_pixels(a, b, both, per_pixel, worst),
    )


def _as_hwc(img: np.ndarray) -> np.ndarray:
    return img[..., None] if img.ndim == 2 else img


def _worst_pixels(a, b, both, per_pixel, count: int) -> list[dict]:
    rows, cols = np.nonzero(both)
    order = np.argsort(-per_pixel, kind="stable")[:count]
    return [
        {
            "row": int(rows[i]),
            "col": int(cols[i]),
            "abs": float(per_pixel[i]),
            "a": [float(v) for v in a[rows[i], cols[i]]],
            "b": [float(v) for v in b[rows[i], cols[i]]],
        }
        for i in order
        if per_pixel[i] > 0
    ]


def difference_image(a: np.ndarray, b: np.ndarray, *, gain: float = 16.0) -> np.ndarray:
    """An RGB8 picture of |a - b| (amplified by ``gain``); magenta where coverage differs."""
    a, b = _as_hwc(a), _as_hwc(b)
    ch = min(a.shape[-1], b.shape[-1], 3)
    covered_a = ~np.isnan(a).any(axis=-1)
    covered_b = ~np.isnan(b).any(axis=-1)
    diff = np.abs(np.nan_to_num(a[..., :ch]) - np.nan_to_num(b[..., :ch])) * gain
    rgb = np.zeros(a.shape[:2] + (3,), np.float64)
    rgb[..., :ch] = diff
    if ch == 1:
        rgb[...] = diff
    rgb[covered_a ^ covered_b] = (1.0, 0.0, 1.0)
    return to_unorm8(rgb)


def to_unorm8(values: np.ndarray) -> np.ndarray:
    """Floats in [0, 1] as bytes, rounded to nearest; out of range clamps, NaN becomes 0.

        >>> to_unorm8(np.array([-1.0, 0.5, 1.0, np.nan])).tolist()
        [0, 128, 255, 0]
    """
    return (np.clip(np.nan_to_num(values), 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)


def save_png(path: str | Path, image: np.ndarray) -> None:
    """Save float RGBA (NaN = uncovered, shown transparent) or uint8 RGB(A) as PNG via Pillow."""
    from PIL import Image

    if image.dtype != np.uint8:
        img = _as_hwc(image)
        covered = ~np.isnan(img).any(axis=-1)
        rgba = np.zeros(img.shape[:2] + (4,), np.uint8)
        ch = min(img.shape[-1], 3)
        rgba[..., :ch] = to_unorm8(img[..., :ch])
        if ch == 1:
            rgba[..., 1] = rgba[..., 2] = rgba[..., 0]
        rgba[..., 3] = np.where(covered, 255, 0)
        image = rgba
    Image.fromarray(image).save(str(path), format="PNG")  # the name may be a temporary one
