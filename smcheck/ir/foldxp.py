"""A tiny pure-Python array namespace that computes like numpy, so folding never imports numpy.

``ops.OPS[name].evaluate(xp, *srcs)`` is written against an array namespace.  The interpreter
passes ``numpy``; the constant folder passes this module, and the two must agree bit for bit.
Arrays are 2-D ``(width, lanes)`` lists of Python floats with numpy-style broadcasting of size-1
dimensions and a dtype, ``float32`` or ``float64``: every elementary operation on a float32 array
is rounded to float32 as numpy's float32 arithmetic is (a Python scalar operand does not widen
it, as in numpy), IEEE results for division by zero (``1/0 = inf``) instead of exceptions.
Computing in float64 and rounding once is exactly float32 arithmetic for ``+ - * /`` and
``sqrt`` (53 >= 2*24 + 2 bits); ``exp2``/``log2``/``power``/``cos``/``sin`` are Python's libm
in float64, rounded to the dtype.

    >>> a = array([[1.0], [2.0], [3.0]])
    >>> tolist(sum(a * a, axis=0, keepdims=True))
    [[14.0]]
    >>> tolist(where(a >= 2.0, a, 0.0))
    [[0.0], [2.0], [3.0]]
    >>> tolist(array([[0.1]], FLOAT32) * 3.0)    # float32 arithmetic, like numpy's
    [[0.30000001192092896]]

The second half is the interpreter's *precision modes* (``smcheck.backends.precision``) in pure
Python: :func:`arithmetic` says how a mode computes (float32 or float64) and how it rounds each
instruction's result (fp24: s16e7, 16 stored mantissa bits, nearest even, exponent bias 63, no
denormals, finite overflow saturates; fp16: IEEE binary16)::

    >>> round_fp24(1 + 2**-17 + 2**-20), round_fp24(1e-20), round_fp16(0.1)
    (1.0000152587890625, 0.0, 0.0999755859375)
"""

from __future__ import annotations

import builtins
import math
import struct
from dataclasses import dataclass
from typing import Callable, Iterable, Sequence

inf = math.inf
nan = math.nan
FLOAT32, FLOAT64 = "float32", "float64"
_BOOL = "bool"


def round_float32(value: float) -> float:
    """``value`` rounded to the nearest float32, as a Python float (beyond FLT_MAX: +-inf).

        >>> round_float32(0.1), round_float32(-1e39)
        (0.10000000149011612, -inf)
    """
    try:
        return struct.unpack("f", struct.pack("f", value))[0]
    except OverflowError:
        return math.copysign(math.inf, value)


_ROUND_TO = {FLOAT32: round_float32, FLOAT64: None, _BOOL: None}


class Array:
    """A ``(width, lanes)`` block of floats (or bools, for comparison results) of one dtype."""

    __slots__ = ("rows", "dtype")

    def __init__(self, rows: Sequence[Sequence[float]], dtype: str = FLOAT64):
        self.rows = [list(r) for r in rows]
        self.dtype = dtype

    @property
    def shape(self) -> tuple[int, int]:
        return (len(self.rows), len(self.rows[0]) if self.rows else 0)

    def __getitem__(self, key):
        if isinstance(key, slice):
            return Array(self.rows[key], self.dtype)
        if isinstance(key, int):
            return Array([self.rows[key]], self.dtype)
        raise TypeError(f"foldxp.Array index {key!r} not supported")

    def __repr__(self) -> str:
        return f"foldxp.Array({self.rows!r}, {self.dtype!r})"

    # arithmetic -----------------------------------------------------------------
    def __add__(self, o):
        return _binary(self, o, lambda a, b: a + b)

    __radd__ = __add__

    def __sub__(self, o):
        return _binary(self, o, lambda a, b: a - b)

    def __rsub__(self, o):
        return _binary(o, self, lambda a, b: a - b)

    def __mul__(self, o):
        return _binary(self, o, _mul)

    __rmul__ = __mul__

    def __truediv__(self, o):
        return _binary(self, o, _div)

    def __rtruediv__(self, o):
        return _binary(o, self, _div)

    def __neg__(self):
        return _unary(self, lambda a: -a)

    # comparisons (results are bool arrays, as in numpy) -------------------------
    def __ge__(self, o):
        return _compare(self, o, lambda a, b: a >= b)

    def __gt__(self, o):
        return _compare(self, o, lambda a, b: a > b)

    def __le__(self, o):
        return _compare(self, o, lambda a, b: a <= b)

    def __lt__(self, o):
        return _compare(self, o, lambda a, b: a < b)

    def __eq__(self, o):  # type: ignore[override]
        return _compare(self, o, lambda a, b: a == b)

    def __ne__(self, o):  # type: ignore[override]
        return _compare(self, o, lambda a, b: a != b)

    __hash__ = None  # type: ignore[assignment]


def _mul(a: float, b: float) -> float:
    return a * b  # inf * 0 = nan in Python too


def _div(a: float, b: float) -> float:
    if b != 0.0:
        return a / b
    if a == 0.0 or math.isnan(a):
        return nan
    return math.copysign(inf, a) * math.copysign(1.0, b)


def _as_array(x) -> Array:
    if isinstance(x, Array):
        return x
    return Array([[float(x) if not isinstance(x, bool) else x]], None)  # type: ignore[arg-type]


def _result_dtype(*arrays: Array) -> str:
    """numpy's promotion for what the op table mixes: float64 wins over float32, a Python
    scalar (dtype None) adopts the array's dtype, two scalars give float64."""
    dtypes = {a.dtype for a in arrays} - {None, _BOOL}
    return FLOAT64 if FLOAT64 in dtypes or not dtypes else FLOAT32


def _broadcast_shape(a: Array, b: Array) -> tuple[int, int]:
    (ar, al), (br, bl) = a.shape, b.shape
    if ar != br and 1 not in (ar, br) or al != bl and 1 not in (al, bl):
        raise ValueError(f"foldxp: shapes {a.shape} and {b.shape} do not broadcast")
    return max(ar, br), max(al, bl)


def _get(a: Array, r: int, c: int):
    row = a.rows[r if len(a.rows) > 1 else 0]
    return row[c if len(row) > 1 else 0]


def _pairwise(a: Array, b: Array, fn: Callable) -> list[list]:
    rows, lanes = _broadcast_shape(a, b)
    return [[fn(_get(a, r, c), _get(b, r, c)) for c in range(lanes)] for r in range(rows)]


def _rounded(rows: list[list[float]], dtype: str) -> Array:
    rnd = _ROUND_TO[dtype]
    return Array(rows if rnd is None else [[rnd(v) for v in row] for row in rows], dtype)


def _binary(a, b, fn: Callable) -> Array:
    a, b = _as_array(a), _as_array(b)
    return _rounded(_pairwise(a, b, fn), _result_dtype(a, b))


def _compare(a, b, fn: Callable) -> Array:
    return Array(_pairwise(_as_array(a), _as_array(b), fn), _BOOL)


def _unary(a, fn: Callable) -> Array:
    a = _as_array(a)
    dtype = _result_dtype(a)
    return _rounded([[fn(v) for v in row] for row in a.rows], dtype)


# ---------------------------------------------------------------- namespace functions
def array(rows: Iterable[Iterable[float]], dtype: str = FLOAT64) -> Array:
    """An array of ``dtype``: the values are rounded to it, as ``numpy.array(rows, dtype)``."""
    return _rounded([[float(v) for v in row] for row in rows], dtype)


def astype(a, dtype: str) -> Array:
    """``a`` converted to ``dtype`` (float64 -> float32 rounds)."""
    return _rounded([list(r) for r in _as_array(a).rows], dtype)


def tolist(a) -> list[list[float]]:
    return [list(r) for r in _as_array(a).rows]


def where(cond, a, b) -> Array:
    cond, a, b = _as_array(cond), _as_array(a), _as_array(b)
    rows, lanes = _broadcast_shape(_broadcast_full(cond, a), b)
    return _rounded(
        [[_get(a, r, c) if _get(cond, r, c) else _get(b, r, c) for c in range(lanes)] for r in range(rows)],
        _result_dtype(a, b),
    )


def _broadcast_full(a: Array, b: Array) -> Array:
    rows, lanes = _broadcast_shape(a, b)
    return broadcast_to(a, (rows, lanes))


def broadcast_to(a, shape: tuple[int, int]) -> Array:
    a = _as_array(a)
    rows, lanes = shape
    return Array([[_get(a, r, c) for c in range(lanes)] for r in range(rows)], a.dtype)


def sum(a, axis: int = 0, keepdims: bool = True) -> Array:  # noqa: A001 - numpy's name
    """Rows added one after the other, starting from +0, each step rounded: numpy's order along
    axis 0 (so a sum of -0 terms is +0)."""
    if axis != 0 or not keepdims:
        raise ValueError("foldxp.sum supports axis=0, keepdims=True only")
    a = _as_array(a)
    total = Array([[0.0] * a.shape[1]], a.dtype)
    for r in range(a.shape[0]):
        total = total + a[r]
    return total


def concatenate(parts: Sequence, axis: int = 0) -> Array:
    if axis != 0:
        raise ValueError("foldxp.concatenate supports axis=0 only")
    arrays = [_as_array(p) for p in parts]
    rows: list[list[float]] = []
    for p in arrays:
        rows += p.rows
    return _rounded(rows, _result_dtype(*arrays))


def _safe(fn: Callable[[float], float]) -> Callable[[float], float]:
    def wrapped(v: float) -> float:
        try:
            return fn(v)
        except (ValueError, OverflowError):
            return nan

    return wrapped


def abs(a) -> Array:  # noqa: A001
    return _unary(a, builtins.abs)


def floor(a) -> Array:
    return _unary(a, lambda v: float(math.floor(v)) if math.isfinite(v) and v != 0.0 else v)  # floor(-0) = -0


def sqrt(a) -> Array:
    return _unary(a, lambda v: math.sqrt(v) if v >= 0 else nan)


def _exp2(v: float) -> float:
    try:
        return 2.0**v
    except OverflowError:
        return inf


def exp2(a) -> Array:
    return _unary(a, _exp2)


def log2(a) -> Array:
    return _unary(a, lambda v: -inf if v == 0 else (math.log2(v) if v > 0 else nan))


def _pow(a: float, b: float) -> float:
    if a == 0.0 and b < 0:
        return inf
    try:
        r = a**b
    except OverflowError:
        return inf
    except ZeroDivisionError:
        return inf
    return r if isinstance(r, float) else nan


def power(a, b) -> Array:
    return _binary(a, b, _pow)


def minimum(a, b) -> Array:
    """numpy's: NaN if either is NaN, and of two equal values (+0 and -0) the second."""
    return _binary(a, b, lambda x, y: x if x < y or x != x else y)


def maximum(a, b) -> Array:
    return _binary(a, b, lambda x, y: x if x > y or x != x else y)


def cos(a) -> Array:
    return _unary(a, _safe(math.cos))


def sin(a) -> Array:
    return _unary(a, _safe(math.sin))


# ---------------------------------------------------------------- precision modes
FP24_MANTISSA_BITS = 16
FP24_MIN_NORMAL = 2.0**-62
FP24_MAX = (2.0 - 2.0**-FP24_MANTISSA_BITS) * 2.0**63
_F32_DROPPED = 23 - FP24_MANTISSA_BITS  # float32 mantissa bits fp24 does not keep


def round_fp24(value: float) -> float:
    """A float32 value rounded to s16e7 exactly as ``precision.round_fp24`` does: round the
    float32 bit pattern to 16 mantissa bits (ties to even, a carry bumps the exponent), flush
    below 2**-62 to a zero of the same sign, saturate a finite overflow to +-max."""
    value = round_float32(value)
    if math.isnan(value):
        return value
    bits = struct.unpack("<I", struct.pack("<f", value))[0]
    lsb = (bits >> _F32_DROPPED) & 1
    bits = (bits + (1 << (_F32_DROPPED - 1)) - 1 + lsb) & ~((1 << _F32_DROPPED) - 1) & 0xFFFFFFFF
    out = struct.unpack("<f", struct.pack("<I", bits))[0]
    if builtins.abs(out) < FP24_MIN_NORMAL:
        return math.copysign(0.0, value)
    if builtins.abs(out) > FP24_MAX and math.isfinite(value):
        return math.copysign(FP24_MAX, value)
    return out


def round_fp16(value: float) -> float:
    """A float32 value rounded to IEEE binary16 (nearest even, denormals kept, overflow to
    inf), as numpy's float32 -> float16 conversion."""
    value = round_float32(value)
    try:
        return struct.unpack("<e", struct.pack("<e", value))[0]
    except OverflowError:
        return math.copysign(inf, value)


@dataclass(frozen=True)
class Arithmetic:
    """How the interpreter computes at one precision mode (``precision.precision_mode``):
    ``dtype`` is the array type every op computes in (constants are converted to it), ``full``
    rounds an ordinary instruction's result and ``partial`` a ``_pp`` one (None: nothing to do)."""

    name: str
    dtype: str
    full: Callable[[float], float] | None
    partial: Callable[[float], float] | None


def arithmetic(name: str, honour_partial: bool = True) -> Arithmetic:
    """The precision mode ``name`` ('fp64' | 'fp32' | 'fp24' | 'fp16'), like ``precision_mode``.

        >>> arithmetic("fp24").full is round_fp24, arithmetic("fp32").partial is round_fp16
        (True, True)
    """
    if name == "fp64":
        return Arithmetic(name, FLOAT64, None, None)
    full = {"fp32": None, "fp24": round_fp24, "fp16": round_fp16}.get(name, _unknown)
    if full is _unknown:
        raise ValueError(f"unknown precision mode {name!r}; choose one of fp16, fp24, fp32, fp64")
    return Arithmetic(name, FLOAT32, full, round_fp16 if honour_partial else full)


def _unknown(value: float) -> float:  # a sentinel, never called
    raise AssertionError
