"""Procedural textures, PNG loading and mip chains: the texel bytes both renderers sample.

Every texture is RGBA8, stored as a uint8 array ``(height, width, 4)`` whose **row 0 is v = 0**
(the first row OpenGL receives), so ``texel[row, col]`` covers
``u in [col, col+1)/width, v in [row, row+1)/height``.  Generators are deterministic (fixed seeds,
no global random state) and tileable, so ``repeat`` wrapping has no seams.

Height-field generators (``bricks``, ``bumps``, ``raised_text``, ``flat``) put the height
in alpha (1 = top) and the surface normal in rgb (``n * 0.5 + 0.5``).  The normal follows the
scene's bump convention: the relief is ``bump_scale`` uv units deep (the parallax shaders'
``bumpScale``), so for a height field h(u, v) the tangent-space normal is
``normalize(-bump_scale * dh/du, -bump_scale * dh/dv, 1)`` with u along the tangent (+x) and v along
the bitangent (+y).  ``fur`` holds strand heights in alpha and a strand tint in rgb; colour maps
(``checker``, ``albedo_*``) have alpha 255.

Mip chains are built here, not by the driver: level k+1 texel = ``(a + b + c + d + 2) >> 2`` of the
2×2 block below it (a box filter rounded half up), down to 1×1, so the GPU gets exactly the bytes
the CPU interpreter samples.  :class:`MipChain` builds levels only when asked.

    >>> chain = MipChain(np.full((4, 4, 4), 7, np.uint8))
    >>> chain.count, chain.level(2).shape
    (3, (1, 1, 4))
"""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Callable

import numpy as np

from smcheck.scene.images import ImageError, read_rgba8  # noqa: F401  (ImageError is part of this API)

Height = np.ndarray  # float64 (size, size) in [0, 1]


# ---------------------------------------------------------------- mip chains
def downsample(level: np.ndarray) -> np.ndarray:
    """One 2×2 box-filter step on uint8 RGBA, rounded half up; a 1-texel axis is kept as is.

        >>> downsample(np.array([[[1], [2]], [[3], [5]]], np.uint8))[..., 0]
        array([[3]], dtype=uint8)
    """
    acc = level.astype(np.uint16)
    weight = 1
    if acc.shape[0] > 1:
        acc = acc[0::2] + acc[1::2]
        weight *= 2
    if acc.shape[1] > 1:
        acc = acc[:, 0::2] + acc[:, 1::2]
        weight *= 2
    return ((acc + weight // 2) // weight).astype(np.uint8)


class MipChain:
    """The mip levels of one RGBA8 image, level 0 first, each built on first use."""

    def __init__(self, base: np.ndarray):
        if base.dtype != np.uint8 or base.ndim != 3 or base.shape[2] != 4:
            raise ValueError(f"expected uint8 (H, W, 4), got {base.dtype} {base.shape}")
        self._levels: list[np.ndarray] = [np.ascontiguousarray(base)]
        self.count = int(max(base.shape[0], base.shape[1])).bit_length()

    @property
    def base(self) -> np.ndarray:
        return self._levels[0]

    def level(self, index: int) -> np.ndarray:
        if not 0 <= index < self.count:
            raise IndexError(f"mip level {index} out of range 0..{self.count - 1}")
        while len(self._levels) <= index:
            self._levels.append(downsample(self._levels[-1]))
        return self._levels[index]

    def levels(self, count: int | None = None) -> list[np.ndarray]:
        """Levels ``0 .. count-1`` (all of them by default)."""
        n = self.count if count is None else min(count, self.count)
        return [self.level(i) for i in range(n)]

    @property
    def built(self) -> int:
        """How many levels exist so far (the lazy chain's progress)."""
        return len(self._levels)


# ---------------------------------------------------------------- helpers
def _grid(size: int) -> tuple[np.ndarray, np.ndarray]:
    """Texel-centre coordinates in [0, 1): u along columns, v along rows."""
    c = (np.arange(size) + 0.5) / size
    return np.meshgrid(c, c, indexing="xy")


def _smoothstep(t: np.ndarray) -> np.ndarray:
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def periodic_noise(size: int, seed: int, wavelength: float) -> np.ndarray:
    """Smooth, tileable noise in about [-1, 1]: white noise low-passed in the Fourier domain."""
    rng = np.random.default_rng(seed)
    white = rng.standard_normal((size, size))
    f = np.fft.fftfreq(size)
    radius2 = f[:, None] ** 2 + f[None, :] ** 2
    smooth = np.fft.ifft2(np.fft.fft2(white) * np.exp(-radius2 * (np.pi * wavelength) ** 2)).real
    return smooth / (np.abs(smooth).max() + 1e-12)


def _brick_layout(size: int, rows: int = 8, cols: int = 4, mortar: float = 0.02):
    """Per texel: distance to the nearest mortar line (uv units), brick id; running bond."""
    u, v = _grid(size)
    row = np.floor(v * rows)
    shifted = (u + 0.5 * (row % 2) / cols) % 1.0
    col = np.floor(shifted * cols)
    fx, fy = shifted * cols % 1.0, v * rows % 1.0
    edge = np.minimum(np.minimum(fx, 1 - fx) / cols, np.minimum(fy, 1 - fy) / rows)
    brick_id = (row * 7 + col * 3) % 11
    return edge - mortar / 2, brick_id


def height_to_rgba(height: Height, bump_scale: float) -> np.ndarray:
    """Pack a height field as RGBA8: rgb = normal (scene bump convention), a = height."""
    size_v, size_u = height.shape
    dh_du = (np.roll(height, -1, axis=1) - np.roll(height, 1, axis=1)) * (size_u / 2.0)
    dh_dv = (np.roll(height, -1, axis=0) - np.roll(height, 1, axis=0)) * (size_v / 2.0)
    normal = np.stack([-bump_scale * dh_du, -bump_scale * dh_dv, np.ones_like(height)], axis=-1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    rgba = np.empty(height.shape + (4,), np.uint8)
    rgba[..., :3] = np.round((normal * 0.5 + 0.5) * 255.0)
    rgba[..., 3] = np.round(np.clip(height, 0.0, 1.0) * 255.0)
    return rgba


def colour_to_rgba(rgb: np.ndarray) -> np.ndarray:
    rgba = np.full(rgb.shape[:2] + (4,), 255, np.uint8)
    rgba[..., :3] = np.round(np.clip(rgb, 0.0, 1.0) * 255.0)
    return rgba


# ---------------------------------------------------------------- height fields
def bricks_height(size: int, seed: int, text: str | None = None) -> Height:
    """Mortar low (0.1), bevelled brick tops high (about 0.9), per-brick tilt and some noise."""
    edge, brick_id = _brick_layout(size)
    bevel = _smoothstep(edge / 0.012)
    tilt = 0.05 * np.sin(brick_id * 2.3 + seed)
    rough = 0.04 * periodic_noise(size, seed, wavelength=6.0 / 256 * size)
    return np.clip(0.1 + bevel * (0.78 + tilt + rough), 0.0, 1.0)


def bumps_height(size: int, seed: int, text: str | None = None) -> Height:
    """Rounded bumps of several sizes: smooth noise, remapped to [0, 1]."""
    n = periodic_noise(size, seed, wavelength=size / 10.0) + 0.5 * periodic_noise(size, seed + 1, size / 25.0)
    return (n - n.min()) / (n.max() - n.min())


def raised_text_height(size: int, seed: int, text: str | None = None) -> Height:
    """Thin (about 2-texel), sharp, full-height strokes on a flat floor: letters and lines.

    Binary-search relief mapping with too few linear steps jumps over such features.
    """
    from PIL import Image, ImageDraw, ImageFont

    image = Image.new("L", (size, size), 0)
    draw = ImageDraw.Draw(image)
    stroke = max(1, size // 128)
    try:
        font = ImageFont.load_default(size=max(8, size // 5))
    except TypeError:  # Pillow < 10.1 has only the fixed bitmap font
        font = ImageFont.load_default()
    draw.text((size * 0.08, size * 0.1), text or "SM3", fill=255, font=font, stroke_width=0)
    for k in range(4):  # a few thin lines, horizontal and diagonal
        y = int(size * (0.6 + 0.09 * k))
        draw.line([(size * 0.05, y), (size * 0.95, y - k * size * 0.05)], fill=255, width=stroke)
    # PIL's row 0 is the top of the picture; v runs upwards, so flip to read upright on the quad
    strokes = np.flipud(np.asarray(image, np.float64) / 255.0)
    return 0.05 + 0.9 * strokes


def fur_rgba(size: int, seed: int, text: str | None = None) -> np.ndarray:
    """Strands: about 25% of texels carry a one-texel spike of random height in alpha (the rest
    are skin, 0); rgb is the strand tint (light tips over a darker, patchy base), not a normal."""
    rng = np.random.default_rng(seed)
    strands = rng.random((size, size)) < 0.25
    height = np.where(strands, 0.5 + 0.5 * rng.random((size, size)), 0.0)
    patches = 0.5 + 0.5 * periodic_noise(size, seed + 3, wavelength=size / 8.0)
    tint = np.array([0.62, 0.45, 0.26]) + patches[..., None] * np.array([0.3, 0.25, 0.16])
    rgba = colour_to_rgba(tint)
    rgba[..., 3] = np.round(height * 255.0)
    return rgba


def flat_height(size: int, seed: int, text: str | None = None) -> Height:
    """A flat surface at height 1 (normal straight up): parallax shaders must show no offset."""
    return np.ones((size, size))


# ---------------------------------------------------------------- colour maps
def checker_rgb(size: int, seed: int, text: str | None = None) -> np.ndarray:
    """8×8 black/white squares: makes uv offsets and filtering easy to see."""
    u, v = _grid(size)
    cell = (np.floor(u * 8) + np.floor(v * 8)) % 2
    return np.repeat(cell[..., None], 3, axis=2) * 0.9 + 0.05


def albedo_bricks_rgb(size: int, seed: int, text: str | None = None) -> np.ndarray:
    """Brick reds varying per brick over grey mortar (same layout as ``bricks``)."""
    edge, brick_id = _brick_layout(size)
    brick = _smoothstep(edge / 0.012)[..., None]
    shade = 0.06 * np.cos(brick_id * 1.9 + seed)[..., None]
    red = np.array([0.58, 0.24, 0.16]) + shade
    grain = 0.05 * periodic_noise(size, seed + 7, wavelength=size / 64.0)[..., None]
    return brick * red + (1 - brick) * np.array([0.62, 0.6, 0.56]) + grain


def albedo_wood_rgb(size: int, seed: int, text: str | None = None) -> np.ndarray:
    """Concentric growth rings distorted by noise, in browns."""
    u, v = _grid(size)
    warp = 0.08 * periodic_noise(size, seed, wavelength=size / 6.0)
    rings = 0.5 + 0.5 * np.sin(2 * np.pi * (6 * np.hypot(u - 0.5, (v - 0.5) * 0.25) + 6 * warp))
    light, dark = np.array([0.72, 0.5, 0.3]), np.array([0.45, 0.27, 0.13])
    return dark + rings[..., None] ** 2 * (light - dark)


def albedo_fur_rgb(size: int, seed: int, text: str | None = None) -> np.ndarray:
    """Tawny fur colour with soft patches."""
    patches = 0.5 + 0.5 * periodic_noise(size, seed, wavelength=size / 8.0)
    return np.array([0.55, 0.38, 0.2]) + patches[..., None] * np.array([0.25, 0.2, 0.12])


HEIGHT_GENERATORS: dict[str, Callable[..., Height]] = {
    "bricks": bricks_height,
    "bumps": bumps_height,
    "raised_text": raised_text_height,
    "flat": flat_height,
}
COLOUR_GENERATORS: dict[str, Callable[..., np.ndarray]] = {
    "checker": checker_rgb,
    "albedo_bricks": albedo_bricks_rgb,
    "albedo_wood": albedo_wood_rgb,
    "albedo_fur": albedo_fur_rgb,
}
RGBA_GENERATORS: dict[str, Callable[..., np.ndarray]] = {"fur": fur_rgba}
GENERATOR_NAMES = tuple(HEIGHT_GENERATORS) + tuple(RGBA_GENERATORS) + tuple(COLOUR_GENERATORS)


@lru_cache(maxsize=32)
def generate(name: str, size: int, seed: int = 1, bump_scale: float = 0.05, text: str | None = None) -> np.ndarray:
    """RGBA8 ``(size, size, 4)`` from a named generator (cached; treat the result as read-only)."""
    if name in HEIGHT_GENERATORS:
        rgba = height_to_rgba(HEIGHT_GENERATORS[name](size, seed, text), bump_scale)
    elif name in RGBA_GENERATORS:
        rgba = RGBA_GENERATORS[name](size, seed, text)
    elif name in COLOUR_GENERATORS:
        rgba = colour_to_rgba(COLOUR_GENERATORS[name](size, seed, text))
    else:
        raise KeyError(f"unknown texture generator {name!r}")
    rgba.flags.writeable = False
    return rgba


# ---------------------------------------------------------------- images
def load_image(path: str | Path) -> np.ndarray:
    """A PNG (or any Pillow format) as RGBA8, flipped so its top row is v = 1 (upright on the quad)."""
    return np.ascontiguousarray(np.flipud(read_rgba8(path)))


# ---------------------------------------------------------------- scene textures
_CHAINS: dict[tuple, MipChain] = {}


def chain_key(spec) -> tuple:
    """What identifies a texture's texels: the generator and its parameters, or the image file
    with its modification time (so an edited PNG counts as a new texture)."""
    if spec.path is not None:
        path = Path(spec.path)
        return ("file", str(path), path.stat().st_mtime_ns)
    return ("gen", spec.generator, spec.size, spec.seed, spec.bump_scale, spec.text)


def texture_chain(spec) -> MipChain:
    """The (lazy) mip chain of a scene's ``[textures.NAME]`` table (a scene.TextureSpec), cached
    by :func:`chain_key`; scenes that share a texture share its chain and its built levels."""
    key = chain_key(spec)
    if key not in _CHAINS:
        base = load_image(spec.path) if spec.path is not None else generate(spec.generator, spec.size, spec.seed, spec.bump_scale, spec.text)
        _CHAINS[key] = MipChain(base)
    return _CHAINS[key]


def clear_caches() -> None:
    """Forget every generated texture, mip chain and sampler table (benchmarks measure cold
    builds with it)."""
    _CHAINS.clear()
    _SAMPLER_TEXTURES.clear()
    generate.cache_clear()


# ---------------------------------------------------------------- the interpreter's textures
# sampler.Texture per (chain key, filter, wrap, LOD model): its float32 tables and footprint rows
# cost about as much to build as a cheap shader's whole run, so runs of the same texture share
# them.  Each entry holds the most levels asked for so far (more levels than a fetch reaches
# give the same samples).  A few entries only: a 256² footprint table is about 5 MiB.
_SAMPLER_TEXTURES: dict[tuple, object] = {}
SAMPLER_CACHE_SIZE = 8


def sampler_texture(spec, levels: int | None = None, lod_model: str = "exact"):
    """The interpreter's ``sampler.Texture`` for a scene texture, with at least ``levels`` mip
    levels (all by default; non-trilinear filters read level 0 only), cached."""
    from smcheck.backends.sampler import Texture

    chain = texture_chain(spec)
    wanted = chain.count if spec.needs_mipmaps and levels is None else (max(1, min(levels, chain.count)) if spec.needs_mipmaps else 1)
    key = (chain_key(spec), spec.filter, spec.wrap, lod_model)
    cached = _SAMPLER_TEXTURES.pop(key, None)
    if cached is None or cached.max_level + 1 < wanted:
        cached = Texture(chain.levels(wanted), "2d", spec.filter, spec.wrap, lod_model=lod_model)
    _SAMPLER_TEXTURES[key] = cached  # most recently used last
    while len(_SAMPLER_TEXTURES) > SAMPLER_CACHE_SIZE:
        _SAMPLER_TEXTURES.pop(next(iter(_SAMPLER_TEXTURES)))
    return cached


# ---------------------------------------------------------------- sampling only what is reached
class LazyLevelTexture:
    """The interpreter's texture for a trilinear scene texture, built on its first fetch with
    only the mip levels that fetch reaches (other filters read level 0 alone anyway).

    ``sample`` finds the deepest level its lanes' LOD selects (the sampler's rule: λ clamped to
    the chain, plus the next level that trilinear blends in).  The first fetch builds that many
    levels; a later fetch that reaches further builds the whole chain, so a texture is built at
    most twice.  Fetches within the levels built see exactly what the full texture gives: the
    sampler only clamps λ to its top level, and λ never reaches it.  Any other attribute (the
    numba backend's tables, ``width_i``, …) builds the whole chain first, so readers of the
    sampler's internals stay exact.

        >>> from types import SimpleNamespace
        >>> spec = SimpleNamespace(path=None, generator="checker", size=8, seed=1, bump_scale=0.05,
        ...                        text=None, filter="trilinear", wrap="repeat", needs_mipmaps=True)
        >>> tex = LazyLevelTexture(spec)
        >>> tex.levels_built
        0
        >>> _ = tex.sample(np.zeros((2, 4), np.float32), lod=np.full(4, 1.0, np.float32))
        >>> tex.levels_built, tex.chain.count    # λ = 1 blends levels 1 and 2; 3 of 4 built
        (3, 4)
    """

    # Margin on λ before rounding to a level, so float32 / float64 differences between this
    # check and the sampler's own λ can never select a level that is not built.
    LEVEL_MARGIN = 1e-3

    def __init__(self, spec, lod_model: str = "exact", levels: int | None = None):
        self.spec, self.lod_model = spec, lod_model
        self.chain = texture_chain(spec)
        self.dim, self.filter, self.wrap = "2d", spec.filter, spec.wrap
        self.mipmapped = spec.needs_mipmaps
        base = self.chain.base
        self._scale = np.array([base.shape[1], base.shape[0]], np.float64)  # width, height in texels
        self._texture = None
        self.levels_built = 0
        self.builds = 0
        if levels is not None:
            self._build(levels)

    def _build(self, levels: int) -> None:
        self._texture = sampler_texture(self.spec, levels, self.lod_model)
        self.levels_built = self._texture.max_level + 1
        self.builds += 1

    @property
    def complete(self) -> bool:
        return self._texture is not None and (not self.mipmapped or self.levels_built == self.chain.count)

    def levels_reached(self, coords, *, lod=None, ddx=None, ddy=None, bias=None) -> int:
        """How many levels (from 0) a fetch with these arguments may read."""
        if not self.mipmapped:
            return 1
        if lod is not None:
            lam = np.asarray(lod, np.float64)
        elif ddx is not None and ddy is not None:
            lam = self._implicit_lod(np.asarray(ddx, np.float64), np.asarray(ddy, np.float64))
        else:
            lam = np.zeros(1)
        if bias is not None:
            lam = lam + np.asarray(bias, np.float64)
        top = self.chain.count - 1
        deepest = float(np.max(np.fmin(np.fmax(lam, 0.0), top), initial=0.0))
        return int(np.floor(deepest + self.LEVEL_MARGIN)) + 2

    def _implicit_lod(self, ddx, ddy):
        """log2 ρ (GL eq. 8.7) in float64; llvmpipe's fast log2 lies below it, so it bounds both."""
        rho2 = np.maximum(((ddx[:2].T * self._scale) ** 2).sum(axis=-1), ((ddy[:2].T * self._scale) ** 2).sum(axis=-1))
        with np.errstate(divide="ignore", invalid="ignore"):
            return 0.5 * np.log2(rho2)

    def sample(self, coords, *, lod=None, ddx=None, ddy=None, bias=None):
        if not self.complete:
            reached = self.levels_reached(coords, lod=lod, ddx=ddx, ddy=ddy, bias=bias)
            if self._texture is None:
                self._build(reached)
            elif reached > self.levels_built:
                self._build(self.chain.count)
        return self._texture.sample(coords, lod=lod, ddx=ddx, ddy=ddy, bias=bias)

    def __getattr__(self, name: str):
        if name.startswith("__") or name in ("_texture", "spec", "chain"):  # copy probes; half-built object
            raise AttributeError(name)
        if not self.complete:
            self._build(self.chain.count)
        return getattr(self._texture, name)
