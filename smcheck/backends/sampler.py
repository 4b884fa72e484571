"""The texture unit: GL-spec sampling of 2D, cube and 3D textures over many lanes at once.

A :class:`Texture` owns its mip levels as float32 tables built once; every sampling call works
on whole lane arrays (coordinates shaped ``(components, lanes)``) with vectorised gathers and
returns ``(4, lanes)`` RGBA.  The rules follow the OpenGL 4.5 core specification, section 8.14:

* texel centres: ``u = s * width``; NEAREST takes texel ``floor(u)``, LINEAR blends texels
  ``floor(u - 0.5)`` and ``+1`` with weight ``frac(u - 0.5)``;
* wrap modes applied to integer texel indices (Table 8.20): ``repeat`` (``i mod size``),
  ``clamp`` (CLAMP_TO_EDGE) and ``mirror`` (MIRRORED_REPEAT); cube faces always clamp to edge
  (seamless filtering is off, GL's default);
* filters: ``nearest`` = NEAREST/NEAREST and ``linear`` = LINEAR/LINEAR, both on the base level
  only (GL ignores mip levels for a non-mipmap MIN_FILTER); ``trilinear`` = MIN_FILTER
  LINEAR_MIPMAP_LINEAR with MAG_FILTER LINEAR;
* implicit LOD (eq. 8.6-8.9): ``rho = max(|d(u,v,w)/dx|, |d(u,v,w)/dy|)`` in base-level texels,
  ``lambda = log2(rho) + bias``, clamped to ``[0, levels - 1]``; ``lambda <= 0`` is
  magnification, which for trilinear is the same LINEAR fetch of level 0;
* cube maps: face chosen by the major axis per Table 8.19 (ties go to x, then y), derivatives
  of the face coordinates by the quotient rule;
* RGBA8 texels read as ``byte * float32(1/255)``, the way llvmpipe converts unorm8 (it differs
  from ``byte / 255`` by one ulp for 126 of the 256 bytes); fewer than 4 channels expand as GL's
  R, RG, RGB formats do (missing colour = 0, missing alpha = 1);
* ``lod_model='llvmpipe'`` replaces ``log2(rho)`` by llvmpipe's ``0.5 * fast_log2(rho²)``, where
  ``fast_log2(2^e · m) = e + m - 1`` for m in [1, 2): a piecewise-linear log2 that is up to 0.043
  below the exact LOD (measured: it matches llvmpipe's implicit LOD to 1e-5; docs/equivalence.md).

Speed: bilinear fetches in 2D and cube textures read one row of a *footprint table* that holds
each texel's wrapped 2x2 neighbourhood (16 floats, one cache line), so a bilinear sample is one
gather instead of four (the speed baseline measured 1.7-1.9x on textureLod).

    >>> import numpy as np
    >>> tex = Texture([np.full((2, 2, 4), 255, np.uint8)], filter="linear")
    >>> tex.sample(np.array([[0.3], [0.7]], np.float32), lod=np.zeros(1, np.float32))[:, 0]
    array([1., 1., 1., 1.], dtype=float32)
"""

from __future__ import annotations

from typing import Sequence

import numpy as np

from smcheck.diagnostics import SmcheckError

DIMS = ("2d", "cube", "3d")
FILTERS = ("nearest", "linear", "trilinear")
WRAPS = ("repeat", "clamp", "mirror")
FOOTPRINT_BUDGET_BYTES = 256 * 2**20  # above this, bilinear falls back to four gathers

_F32 = np.float32
UNORM8_SCALE = _F32(1.0 / 255.0)  # float32(1/255): byte * this is how llvmpipe reads unorm8
LOD_MODELS = ("exact", "llvmpipe")


# ---------------------------------------------------------------- wrap modes (float texel indices)
def _wrap_repeat(i, size):
    return i - np.floor(i / size) * size


def _wrap_clamp(i, size):
    return np.clip(i, 0, size - 1)


def _wrap_mirror(i, size):
    """(size-1) - mirror((i mod 2 size) - size), mirror(a) = a >= 0 ? a : -(1 + a)."""
    m = i - np.floor(i / (2 * size)) * (2 * size)
    return (size - 0.5) - np.abs(m - size + 0.5)


_WRAP = {"repeat": _wrap_repeat, "clamp": _wrap_clamp, "mirror": _wrap_mirror}


def _footprint_extent(wrap: str, size: int) -> int:
    """How many distinct lower-texel indices a bilinear footprint can start at."""
    return {"repeat": size, "clamp": size + 1, "mirror": 2 * size}[wrap]


def _footprint_start(wrap: str, i, size):
    """Row of the footprint table for lower texel index ``i`` (a float array)."""
    if wrap == "repeat":
        return _wrap_repeat(i, size)
    if wrap == "clamp":
        return np.clip(i, -1, size - 1) + 1
    return i - np.floor(i / (2 * size)) * (2 * size)


def _footprint_texels(wrap: str, size: int) -> tuple[np.ndarray, np.ndarray]:
    """For every footprint row: the wrapped indices of its lower and upper texel."""
    k = np.arange(_footprint_extent(wrap, size), dtype=np.float64)
    lower = k - 1 if wrap == "clamp" else k
    wrap_fn = _WRAP[wrap]
    return (wrap_fn(lower, size).astype(np.int64), wrap_fn(lower + 1, size).astype(np.int64))


# ---------------------------------------------------------------- texel data
def _texels_as_rgba32f(level: np.ndarray, where: str) -> np.ndarray:
    arr = np.asarray(level)
    if arr.dtype == np.uint8:
        data = arr.astype(_F32) * UNORM8_SCALE  # llvmpipe's conversion, not byte / 255
    elif np.issubdtype(arr.dtype, np.floating):
        data = arr.astype(_F32)
    else:
        raise SmcheckError.at(None, f"{where}: texel type {arr.dtype} is not uint8 or float")
    channels = data.shape[-1]
    if not 1 <= channels <= 4:
        raise SmcheckError.at(None, f"{where}: {channels} channels; expected 1 to 4")
    if channels < 4:  # GL: R -> (r, 0, 0, 1), RG -> (r, g, 0, 1), RGB -> (r, g, b, 1)
        pad = np.zeros(data.shape[:-1] + (4 - channels,), _F32)
        pad[..., -1] = 1.0
        data = np.concatenate([data, pad], axis=-1)
    return np.ascontiguousarray(data)


class Texture:
    """One sampler's texture: its levels, filter and wrap mode, and the tables built from them.

    ``levels[k]`` is mip level k: ``(H, W, C)`` for '2d', ``(6, H, W, C)`` for 'cube' (faces in
    GL order +X, -X, +Y, -Y, +Z, -Z) and ``(D, H, W, C)`` for '3d'; C is 1..4, dtype uint8 or
    float.  Only the first level is used unless ``filter='trilinear'``.
    """

    def __init__(self, levels: Sequence[np.ndarray], dim: str = "2d",
                 filter: str = "trilinear", wrap: str = "repeat", lod_model: str = "exact"):
        for name, value, allowed in (("dim", dim, DIMS), ("filter", filter, FILTERS),
                                     ("wrap", wrap, WRAPS), ("lod_model", lod_model, LOD_MODELS)):
            if value not in allowed:
                raise SmcheckError.at(None, f"texture {name} {value!r} is not one of {allowed}")
        if len(levels) == 0:
            raise SmcheckError.at(None, "a texture needs at least one level")
        self.dim, self.filter, self.lod_model = dim, filter, lod_model
        self.wrap = "clamp" if dim == "cube" else wrap
        self.mipmapped = filter == "trilinear"
        used = list(levels) if self.mipmapped else [levels[0]]
        data = [self._check_level(lv, k) for k, lv in enumerate(used)]
        self.max_level = len(data) - 1
        # per level: depth (layers for cube), height, width; layer = 6 faces for a cube
        shapes = np.array([d.shape[:3] for d in data], np.int64)
        self.depth_i, self.height_i, self.width_i = shapes[:, 0], shapes[:, 1], shapes[:, 2]
        self.depth_f, self.height_f, self.width_f = (a.astype(_F32) for a in shapes.T)
        sizes = shapes.prod(axis=1)
        self.offset = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
        self.table = np.concatenate([d.reshape(-1, 4) for d in data])  # (texels, 4)
        self.footprint = self._build_footprints(data) if dim != "3d" else None
        self._footprint_rows = None
        self._plan_cache = None
        # repeat over power-of-two sizes wraps with an integer mask (same texels as the floor
        # formula, fewer operations)
        self.repeat_pow2 = self.wrap == "repeat" and all(
            int(s) & (int(s) - 1) == 0 for s in np.concatenate([self.width_i, self.height_i]))

    # ------------------------------------------------------------ construction
    def _check_level(self, level: np.ndarray, k: int) -> np.ndarray:
        where = f"{self.dim} texture level {k}"
        arr = np.asarray(level)
        if arr.ndim == (2 if self.dim == "2d" else 3):
            arr = arr[..., None]  # single channel without a channel axis
        want = 3 if self.dim == "2d" else 4
        if arr.ndim != want:
            raise SmcheckError.at(None, f"{where}: shape {arr.shape} has {arr.ndim} axes, "
                                  f"expected {want}")
        data = _texels_as_rgba32f(arr, where)
        if self.dim == "2d":
            data = data[None]
        if self.dim == "cube" and (data.shape[0] != 6 or data.shape[1] != data.shape[2]):
            raise SmcheckError.at(None, f"{where}: a cube level is (6, N, N, C), got {arr.shape}")
        if min(data.shape[:3]) < 1:
            raise SmcheckError.at(None, f"{where}: empty level {arr.shape}")
        return data

    def _build_footprints(self, data: list[np.ndarray]):
        extents = [(_footprint_extent(self.wrap, d.shape[1]), _footprint_extent(self.wrap, d.shape[2]))
                   for d in data]
        total = sum(d.shape[0] * ey * ex * 64 for d, (ey, ex) in zip(data, extents))
        if total > FOOTPRINT_BUDGET_BYTES:
            return None
        tables = []
        for d, (ey, ex) in zip(data, extents):
            y0, y1 = _footprint_texels(self.wrap, d.shape[1])
            x0, x1 = _footprint_texels(self.wrap, d.shape[2])
            corners = [d[:, ya][:, :, xa] for ya in (y0, y1) for xa in (x0, x1)]  # 00 10 01 11
            tables.append(np.concatenate(corners, axis=-1).reshape(-1, 16))
        self.fp_extent_x = np.array([e[1] for e in extents], np.int64)
        self.fp_layer = np.array([e[0] * e[1] for e in extents], np.int64)
        self.fp_offset = np.concatenate(
            [[0], np.cumsum([t.shape[0] for t in tables])[:-1]]).astype(np.int64)
        return np.ascontiguousarray(np.concatenate(tables))

    @property
    def footprint_rows(self) -> np.ndarray:
        """The footprint table channel-major, ``(16, rows)``, built on the first bilinear fetch:
        one gather along it yields the lerps' contiguous rows (the numba backend reads the
        row-major ``footprint``)."""
        if self._footprint_rows is None:
            self._footprint_rows = np.ascontiguousarray(self.footprint.T)
        return self._footprint_rows

    # ------------------------------------------------------------ public sampling API
    def sample(self, coords: np.ndarray, *, lod=None, ddx=None, ddy=None, bias=None) -> np.ndarray:
        """RGBA at ``coords`` (``(2 or 3, lanes)``: s,t / direction / s,t,r) as ``(4, lanes)``.

        The level of detail is ``lod`` (explicit, texldl / textureLod) or computed from the
        coordinate derivatives ``ddx``, ``ddy`` (same shape as ``coords``; texld / texldd);
        ``bias`` (texldb) is added in either case.  Non-mipmapped textures ignore all three.
        """
        coords = np.asarray(coords)
        dt = coords.dtype if coords.dtype in (np.float32, np.float64) else np.dtype(_F32)
        n = coords.shape[1]
        coords = np.broadcast_to(coords.astype(dt, copy=False), (coords.shape[0], n))
        ncomp = 2 if self.dim == "2d" else 3
        if coords.shape[0] < ncomp:
            raise SmcheckError.at(None, f"{self.dim} texture needs {ncomp} coordinates, "
                                  f"got {coords.shape[0]}")
        face = None
        if self.dim == "cube":
            face, st, dst = _cube_face(coords[:3], ddx, ddy)
            coords = st
            ddx, ddy = dst
        lam = None
        if self.mipmapped:
            lam = self._lambda(coords[:ncomp], ddx, ddy, lod, bias, n, dt)
        return np.ascontiguousarray(self._filtered(coords, face, lam))

    def lod(self, ddx: np.ndarray, ddy: np.ndarray) -> np.ndarray:
        """lambda_base = log2(rho) for coordinate derivatives of a 2D / 3D texture (GL eq. 8.7)."""
        ncomp = 2 if self.dim == "2d" else 3
        scale = (self.width_f[0], self.height_f[0], self.depth_f[0])[:ncomp]
        ddx = np.asarray(ddx)
        ddy = np.asarray(ddy)

        def squared_length(d):
            return sum((d[k] * scale[k]) ** 2 for k in range(ncomp))

        rho2 = np.maximum(squared_length(ddx), squared_length(ddy))
        if self.lod_model == "llvmpipe":
            return 0.5 * fast_log2(rho2)
        with np.errstate(divide="ignore"):
            return np.log2(np.sqrt(rho2))

    # ------------------------------------------------------------ internals
    def _lambda(self, coords, ddx, ddy, lod, bias, n, dt):
        if lod is not None:
            lam = np.broadcast_to(np.asarray(lod, dt), (n,))
        elif ddx is not None and ddy is not None:
            if self.dim == "cube":  # face coordinates span [0, 1] over the face's width
                scale = self.width_f[0]
                rho = np.maximum(np.hypot(ddx[0], ddx[1]), np.hypot(ddy[0], ddy[1])) * scale
                with np.errstate(divide="ignore"):
                    lam = np.log2(rho)
            else:
                lam = self.lod(ddx, ddy)
        else:
            lam = np.zeros(n, dt)
        if bias is not None:
            lam = lam + np.asarray(bias, dt)
        return np.broadcast_to(lam, (n,)).astype(dt, copy=False)

    def _filtered(self, coords, face, lam) -> np.ndarray:
        """(4, lanes): the filter applied at one or two mip levels."""
        if lam is None:
            return self._at_level(coords, face, self._levels(np.int64(0), coords.dtype))
        plan = self._mip_plan(lam)
        a = self._at_level(coords, face, plan.lower)
        if plan.upper is None:
            return a
        b = self._at_level(coords, face, plan.upper)
        b -= a  # a + frac * (b - a), in place
        b *= plan.frac
        b += a
        return b

    def _mip_plan(self, lam) -> "_MipPlan":
        """The per-lane mip bookkeeping for ``lam``, reused while the same LODs come back (a
        loop's textureLod asks for the same levels every iteration; comparing costs one pass)."""
        cached = self._plan_cache
        if cached is not None and _same_bits(cached.lam, lam):
            return cached
        d = np.fmin(np.fmax(lam, 0), self.max_level)  # fmax/fmin also map nan to a bound
        lower = np.floor(d)
        lv0 = lower.astype(np.int64)
        upper = None
        if self.max_level > 0:
            upper = self._levels(np.minimum(lv0 + 1, self.max_level), lam.dtype)
        plan = _MipPlan(lam.copy(), d - lower, self._levels(lv0, lam.dtype), upper)
        self._plan_cache = plan
        return plan

    def _levels(self, level, dt) -> "_Levels":
        """Per-lane sizes and table offsets of mip ``level`` (an int64 array or scalar)."""
        take = np.take
        fp = self.footprint is not None
        return _Levels(
            level=level, w=take(self.width_f, level).astype(dt, copy=False),
            h=take(self.height_f, level).astype(dt, copy=False), d=take(self.depth_f, level).astype(dt, copy=False),
            wi=take(self.width_i, level), hi=take(self.height_i, level), off=take(self.offset, level),
            fp_x=take(self.fp_extent_x, level) if fp else None,
            fp_off=take(self.fp_offset, level) if fp else None,
            fp_layer=take(self.fp_layer, level) if fp else None,
            mask_x=take(self.width_i - 1, level) if self.repeat_pow2 else None,
            mask_y=take(self.height_i - 1, level) if self.repeat_pow2 else None)

    def _at_level(self, coords, face, lv: "_Levels") -> np.ndarray:
        """(4, lanes) at one mip level (per lane); the gather paths compute (lanes, 4)."""
        nearest = self.filter == "nearest"
        if self.dim == "3d":
            return (self._nearest3d(coords, lv) if nearest else self._linear3d(coords, lv)).T
        if nearest:
            return self._nearest2d(coords, face, lv).T
        if self.footprint is not None:
            return self._linear2d_footprint(coords, face, lv)
        return self._linear2d_gather(coords, face, lv).T

    def _nearest2d(self, coords, face, lv):
        wrap = _WRAP[self.wrap]
        ix = wrap(np.floor(_finite_texel(coords[0] * lv.w, 0)), lv.w)
        iy = wrap(np.floor(_finite_texel(coords[1] * lv.h, 0)), lv.h)
        row = iy.astype(np.int64) * lv.wi + ix.astype(np.int64) + lv.off
        if face is not None:
            row += face * (lv.wi * lv.hi)
        return np.take(self.table, row, axis=0, mode="clip")

    def _linear2d_footprint(self, coords, face, lv):
        half = coords.dtype.type(0.5)
        x = _finite_texel(coords[0] * lv.w - half, -half)
        y = _finite_texel(coords[1] * lv.h - half, -half)
        x0 = np.floor(x)
        y0 = np.floor(y)
        ax = x - x0
        ay = y - y0
        if lv.mask_x is not None:  # repeat, power-of-two sizes: the wrap is an integer mask
            row = (y0.astype(np.int64) & lv.mask_y) * lv.fp_x
            row += x0.astype(np.int64) & lv.mask_x
        else:
            fx = _footprint_start(self.wrap, x0, lv.w)
            fy = _footprint_start(self.wrap, y0, lv.h)
            row = fy.astype(np.int64) * lv.fp_x + fx.astype(np.int64)
        row += lv.fp_off
        if face is not None:
            row += face * lv.fp_layer
        # one gather of 16 channel rows (t00 t10 t01 t11, rgba each) from the channel-major
        # copy of the table: contiguous rows for the lerps, without a transposing copy
        t = np.take(self.footprint_rows, row, axis=1, mode="clip")
        if t.dtype != x.dtype:  # fp64 runs blend in float64, like the coordinates
            t = t.astype(x.dtype)
        top, bottom = t[4:8], t[12:16]
        top -= t[0:4]  # t00 + ax * (t10 - t00), in place
        top *= ax
        top += t[0:4]
        bottom -= t[8:12]
        bottom *= ax
        bottom += t[8:12]
        bottom -= top  # top + ay * (bottom - top)
        bottom *= ay
        bottom += top
        return bottom

    def _linear2d_gather(self, coords, face, lv):
        dt = coords.dtype
        half = dt.type(0.5)
        w, h, wi, off = lv.w, lv.h, lv.wi, lv.off
        wrap = _WRAP[self.wrap]
        x = _finite_texel(coords[0] * w - half, -half)
        y = _finite_texel(coords[1] * h - half, -half)
        x0 = np.floor(x)
        y0 = np.floor(y)
        ax = (x - x0)[:, None]
        ay = (y - y0)[:, None]
        cols = [wrap(x0, w).astype(np.int64), wrap(x0 + 1, w).astype(np.int64)]
        base = off + (0 if face is None else face * (wi * lv.hi))
        rows = [wrap(y0, h).astype(np.int64) * wi + base, wrap(y0 + 1, h).astype(np.int64) * wi + base]
        t00, t10, t01, t11 = (np.take(self.table, r + c, axis=0, mode="clip")
                              for r in rows for c in cols)
        top = t00 + ax * (t10 - t00)
        bottom = t01 + ax * (t11 - t01)
        return top + ay * (bottom - top)

    def _nearest3d(self, coords, lv):
        wrap = _WRAP[self.wrap]
        ix, iy, iz = (wrap(np.floor(_finite_texel(coords[k] * s, 0)), s).astype(np.int64)
                      for k, s in enumerate((lv.w, lv.h, lv.d)))
        return np.take(self.table, (iz * lv.hi + iy) * lv.wi + ix + lv.off, axis=0, mode="clip")

    def _linear3d(self, coords, lv):
        half = coords.dtype.type(0.5)
        wi, hi, off = lv.wi, lv.hi, lv.off
        wrap = _WRAP[self.wrap]
        idx, weights = [], []
        for k, size in enumerate((lv.w, lv.h, lv.d)):
            p = _finite_texel(coords[k] * size - half, -half)
            p0 = np.floor(p)
            weights.append((p - p0)[:, None])
            idx.append((wrap(p0, size).astype(np.int64), wrap(p0 + 1, size).astype(np.int64)))
        (x0, x1), (y0, y1), (z0, z1) = idx
        ax, ay, az = weights

        def plane(z):
            rows = [(z * hi + y) * wi + off for y in (y0, y1)]
            t00, t10, t01, t11 = (np.take(self.table, r + x, axis=0, mode="clip")
                                  for r in rows for x in (x0, x1))
            top = t00 + ax * (t10 - t00)
            bottom = t01 + ax * (t11 - t01)
            return top + ay * (bottom - top)

        near, far = plane(z0), plane(z1)
        return near + az * (far - near)


class _Levels:
    """One mip level per lane: sizes (float for scaling, int for indexing) and table offsets."""

    __slots__ = ("level", "w", "h", "d", "wi", "hi", "off", "fp_x", "fp_off", "fp_layer",
                 "mask_x", "mask_y")

    def __init__(self, **fields):
        for name, value in fields.items():
            setattr(self, name, value)


class _MipPlan:
    """What trilinear filtering derives from λ alone: both levels and their blend weight."""

    __slots__ = ("lam", "frac", "lower", "upper")

    def __init__(self, lam, frac, lower: _Levels, upper: "_Levels | None"):
        self.lam, self.frac, self.lower, self.upper = lam, frac, lower, upper


def _same_bits(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two float arrays hold the same bit patterns (nan and -0.0 included)."""
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    bits = np.uint32 if a.dtype == np.float32 else np.uint64
    return bool(np.array_equal(a.view(bits), b.view(bits)))


# Texel-space coordinates are clamped to this magnitude when not finite: float32 has no
# fraction left there, so the fetch is a single texel (weight 0), like hardware's fixed point.
NONFINITE_TEXEL_LIMIT = float(2**24)


def _finite_texel(x: np.ndarray, nan_value) -> np.ndarray:
    """``x`` with nan replaced by ``nan_value`` (where coordinate 0 lands) and ±inf clamped to
    ±2^24, so a non-finite coordinate reads a defined texel instead of filtering to nan.
    Finite values are untouched; the check is one summing pass."""
    if np.isfinite(x.sum()):
        return x
    return np.nan_to_num(x, nan=nan_value, posinf=NONFINITE_TEXEL_LIMIT, neginf=-NONFINITE_TEXEL_LIMIT)


def fast_log2(x):
    """llvmpipe's piecewise-linear log2: ``e + m - 1`` for ``x = 2^e · m``, m in [1, 2).

        >>> fast_log2(np.array([1.0, 1.5, 2.0, 8.0], np.float32)).tolist()
        [0.0, 0.5, 1.0, 3.0]
    """
    x = np.asarray(x)
    mantissa, exponent = np.frexp(x)  # x = mantissa * 2**exponent, mantissa in [0.5, 1)
    result = (exponent - 1) + (2 * mantissa - 1)
    result = np.where(x > 0, result, -np.inf)
    return result.astype(x.dtype if x.dtype in (np.float32, np.float64) else _F32, copy=False)


def _cube_face(direction, ddx, ddy):
    """GL Table 8.19: face index, face (s, t) in [0, 1] and their derivatives (or None)."""
    rx, ry, rz = direction
    ax, ay, az = np.abs(rx), np.abs(ry), np.abs(rz)
    xmaj = (ax >= ay) & (ax >= az)
    ymaj = ~xmaj & (ay >= az)
    px, py, pz = rx >= 0, ry >= 0, rz >= 0

    def select(vx, vy, vz):
        """sc, tc and signed major-axis value of a vector under each lane's face choice."""
        sc = np.where(xmaj, np.where(px, -vz, vz), np.where(ymaj, vx, np.where(pz, vx, -vx)))
        tc = np.where(xmaj, -vy, np.where(ymaj, np.where(py, vz, -vz), -vy))
        ma = np.where(xmaj, np.where(px, vx, -vx),
                      np.where(ymaj, np.where(py, vy, -vy), np.where(pz, vz, -vz)))
        return sc, tc, ma

    face = np.where(xmaj, np.where(px, 0, 1),
                    np.where(ymaj, np.where(py, 2, 3), np.where(pz, 4, 5))).astype(np.int64)
    sc, tc, ma = select(rx, ry, rz)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1 / ma
        st = np.stack([0.5 * (sc * inv + 1), 0.5 * (tc * inv + 1)])
        derivs = [None, None]
        for k, d in enumerate((ddx, ddy)):
            if d is None:
                continue
            dsc, dtc, dma = select(*np.broadcast_to(np.asarray(d, st.dtype), direction.shape))
            # d(sc / ma) = (dsc * ma - sc * dma) / ma^2, times 0.5 for the [0, 1] face range
            derivs[k] = np.stack([0.5 * (dsc - sc * inv * dma) * inv,
                                  0.5 * (dtc - tc * inv * dma) * inv])
    return face, st.astype(direction.dtype, copy=False), tuple(derivs)
