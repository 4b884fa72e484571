"""Precision modes: the rounding applied to every instruction result the interpreter computes.

Direct3D 9 promises different register precisions per profile:

========  ==========================  ================================================
name      format                      used for
========  ==========================  ================================================
``fp64``  IEEE binary64, no rounding  a reference run (the float64 "true" value)
``fp32``  IEEE binary32 (s23e8)       ps_3_0 full precision; what llvmpipe computes
``fp24``  s16e7, see below            ps_2_0 / ps_2_x full precision (ATI R3xx)
``fp16``  IEEE binary16 (s10e5)       ``_pp`` partial precision (``Inst.partial``)
========  ==========================  ================================================

fp24 choices (D3D9 leaves them open; docs/interpreter.md has the reasoning):

* 16 stored mantissa bits (17 significant), **round to nearest, ties to even**;
* exponent bias 63: normal magnitudes 2**-62 .. (2 - 2**-16) * 2**63;
* **no denormals**: results below 2**-62 flush to a zero of the same sign;
* a finite result above the largest normal **saturates** to +-max (D3D's "max representable");
  inf and nan produced by an op (``rcp 0`` = inf) stay what they are.

fp16 is numpy's IEEE binary16 conversion (round to nearest even, denormals kept, overflow to
inf), which is what GPUs that honour mediump do.

Every function takes a float32 or float64 numpy array (or scalar) and returns an array of the
same dtype; the work is a handful of vectorised integer operations, no Python loops::

    >>> import numpy as np
    >>> float(round_fp24(np.float32(1 + 2**-17 + 2**-20)))   # above the tie: rounds up
    1.0000152587890625
    >>> float(round_fp24(np.float32(1e-20)))                 # below 2**-62: flushed
    0.0
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np

FP24_MANTISSA_BITS = 16
FP24_MIN_NORMAL = 2.0**-62
FP24_MAX = (2.0 - 2.0**-FP24_MANTISSA_BITS) * 2.0**63

# per float dtype: (unsigned view, stored mantissa bits)
_LAYOUT = {np.dtype(np.float32): (np.uint32, 23), np.dtype(np.float64): (np.uint64, 52)}

Rounder = Callable[[np.ndarray], np.ndarray]


def _as_float_array(x) -> np.ndarray:
    arr = np.asarray(x)
    if arr.dtype not in _LAYOUT:
        arr = arr.astype(np.float32)
    return arr


def round_mantissa(x, kept_bits: int) -> np.ndarray:
    """Round the significand of ``x`` to ``kept_bits`` stored bits, ties to even.

    Works on the IEEE bit pattern: adding ``half - 1 + lsb`` and clearing the dropped bits is
    round-to-nearest-even, and a carry out of the mantissa correctly bumps the exponent.
    nan stays nan (a payload in the dropped bits must not turn it into inf).
    """
    arr = _as_float_array(x)
    uint, mantissa_bits = _LAYOUT[arr.dtype]
    drop = mantissa_bits - kept_bits
    if drop <= 0:
        return arr.copy()
    bits = np.asarray(arr, order="C").view(uint)  # keeps 0-d arrays 0-d
    one = uint(1)
    lsb = (bits >> uint(drop)) & one
    rounded = (bits + uint((1 << (drop - 1)) - 1) + lsb) & ~uint((1 << drop) - 1)
    out = rounded.view(arr.dtype)
    return np.where(np.isnan(arr), arr, out)


def round_fp24(x) -> np.ndarray:
    """Round to s16e7: 17 significant bits, no denormals, finite overflow saturates."""
    arr = _as_float_array(x)
    out = round_mantissa(arr, FP24_MANTISSA_BITS)
    mag = np.abs(out)
    dt = arr.dtype.type
    out = np.where(mag < dt(FP24_MIN_NORMAL), np.copysign(dt(0), arr), out)
    overflow = (mag > dt(FP24_MAX)) & np.isfinite(arr)
    return np.where(overflow, np.copysign(dt(FP24_MAX), arr), out).astype(arr.dtype, copy=False)


def round_fp16(x) -> np.ndarray:
    """Round to IEEE binary16 (numpy's conversion: nearest even, denormals, overflow to inf)."""
    arr = _as_float_array(x)
    with np.errstate(over="ignore"):  # overflow to inf is the IEEE answer
        return arr.astype(np.float16).astype(arr.dtype)


def round_fp32(x) -> np.ndarray:
    """Round to IEEE binary32 (identity on float32 arrays)."""
    arr = _as_float_array(x)
    if arr.dtype == np.float32:
        return arr
    with np.errstate(over="ignore"):  # beyond float32 range is inf, as a float32 register
        return arr.astype(np.float32).astype(arr.dtype)


def round_fp64(x) -> np.ndarray:
    """The reference mode: no rounding at all."""
    return _as_float_array(x)


ROUNDERS: dict[str, Rounder] = {
    "fp64": round_fp64,
    "fp32": round_fp32,
    "fp24": round_fp24,
    "fp16": round_fp16,
}


@dataclass(frozen=True)
class PrecisionMode:
    """How one interpreter run computes and rounds.

    ``dtype`` is the array type every op computes in; ``full`` rounds the result of an ordinary
    instruction and ``partial`` the result of a ``_pp`` one.  ``None`` means "no rounding needed"
    (the dtype already is the format), so the interpreter skips the call entirely.
    """

    name: str
    dtype: type
    full: Rounder | None
    partial: Rounder | None


def precision_mode(name: str, honour_partial: bool = True) -> PrecisionMode:
    """The mode called ``name`` ('fp64' | 'fp32' | 'fp24' | 'fp16').

    ``honour_partial=False`` ignores ``_pp`` hints, as llvmpipe and desktop GL do; fp64 always
    ignores them (it is the reference).

        >>> precision_mode("fp24").full is round_fp24
        True
    """
    if name not in ROUNDERS:
        raise ValueError(f"unknown precision mode {name!r}; choose one of {sorted(ROUNDERS)}")
    if name == "fp64":
        return PrecisionMode(name, np.float64, None, None)
    full = None if name == "fp32" else ROUNDERS[name]
    partial = round_fp16 if honour_partial else full
    return PrecisionMode(name, np.float32, full, partial)


def ulp(x, name: str) -> np.ndarray:
    """The spacing of the format ``name`` at ``|x|`` (for error bounds in tests and reports)."""
    kept = {"fp64": 52, "fp32": 23, "fp24": FP24_MANTISSA_BITS, "fp16": 10}[name]
    min_exp = {"fp64": -1022, "fp32": -126, "fp24": -62, "fp16": -14}[name]
    arr = np.abs(np.asarray(x, dtype=np.float64))
    _, exp = np.frexp(arr)  # arr = m * 2**exp with m in [0.5, 1)
    exp = np.maximum(exp - 1, min_exp)
    return np.ldexp(1.0, exp - kept)
