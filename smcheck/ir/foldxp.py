"""A tiny pure-Python array namespace, so constant folding never imports numpy.

``ops.OPS[name].evaluate(xp, *srcs)`` is written against an array namespace.  The interpreter
passes ``numpy``; the constant folder passes this module.  Only what the op table uses is here:
arrays are 2-D ``(width, lanes)`` lists of Python floats with numpy-style broadcasting of
size-1 dimensions, IEEE results for division by zero (``1/0 = inf``) instead of exceptions.

    >>> a = array([[1.0], [2.0], [3.0]])
    >>> tolist(sum(a * a, axis=0, keepdims=True))
    [[14.0]]
    >>> tolist(where(a >= 2.0, a, 0.0))
    [[0.0], [2.0], [3.0]]
"""

from __future__ import annotations

import builtins
import math
import struct
from typing import Callable, Iterable, Sequence

inf = math.inf
nan = math.nan


def round_float32(value: float) -> float:
    """``value`` rounded to the nearest float32, as a Python float (beyond FLT_MAX: +-inf).

        >>> round_float32(0.1), round_float32(-1e39)
        (0.10000000149011612, -inf)
    """
    try:
        return struct.unpack("f", struct.pack("f", value))[0]
    except OverflowError:
        return math.copysign(math.inf, value)


class Array:
    """A ``(width, lanes)`` block of floats (or bools, for comparison results)."""

    __slots__ = ("rows",)

    def __init__(self, rows: Sequence[Sequence[float]]):
        self.rows = [list(r) for r in rows]

    @property
    def shape(self) -> tuple[int, int]:
        return (len(self.rows), len(self.rows[0]) if self.rows else 0)

    def __getitem__(self, key):
        if isinstance(key, slice):
            return Array(self.rows[key])
        if isinstance(key, int):
            return Array([self.rows[key]])
        raise TypeError(f"foldxp.Array index {key!r} not supported")

    def __repr__(self) -> str:
        return f"foldxp.Array({self.rows!r})"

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
        return _binary(self, o, lambda a, b: a >= b)

    def __gt__(self, o):
        return _binary(self, o, lambda a, b: a > b)

    def __le__(self, o):
        return _binary(self, o, lambda a, b: a <= b)

    def __lt__(self, o):
        return _binary(self, o, lambda a, b: a < b)

    def __eq__(self, o):  # type: ignore[override]
        return _binary(self, o, lambda a, b: a == b)

    def __ne__(self, o):  # type: ignore[override]
        return _binary(self, o, lambda a, b: a != b)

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
    return Array([[float(x) if not isinstance(x, bool) else x]])


def _broadcast_shape(a: Array, b: Array) -> tuple[int, int]:
    (ar, al), (br, bl) = a.shape, b.shape
    if ar != br and 1 not in (ar, br) or al != bl and 1 not in (al, bl):
        raise ValueError(f"foldxp: shapes {a.shape} and {b.shape} do not broadcast")
    return max(ar, br), max(al, bl)


def _get(a: Array, r: int, c: int):
    row = a.rows[r if len(a.rows) > 1 else 0]
    return row[c if len(row) > 1 else 0]


def _binary(a, b, fn: Callable) -> Array:
    a, b = _as_array(a), _as_array(b)
    rows, lanes = _broadcast_shape(a, b)
    return Array([[fn(_get(a, r, c), _get(b, r, c)) for c in range(lanes)] for r in range(rows)])


def _unary(a, fn: Callable) -> Array:
    a = _as_array(a)
    return Array([[fn(v) for v in row] for row in a.rows])


# ---------------------------------------------------------------- namespace functions
def array(rows: Iterable[Iterable[float]]) -> Array:
    return Array([[float(v) for v in row] for row in rows])


def tolist(a) -> list[list[float]]:
    return [list(r) for r in _as_array(a).rows]


def where(cond, a, b) -> Array:
    cond, a, b = _as_array(cond), _as_array(a), _as_array(b)
    rows, lanes = _broadcast_shape(_broadcast_full(cond, a), b)
    return Array(
        [[_get(a, r, c) if _get(cond, r, c) else _get(b, r, c) for c in range(lanes)] for r in range(rows)]
    )


def _broadcast_full(a: Array, b: Array) -> Array:
    rows, lanes = _broadcast_shape(a, b)
    return broadcast_to(a, (rows, lanes))


def broadcast_to(a, shape: tuple[int, int]) -> Array:
    a = _as_array(a)
    rows, lanes = shape
    return Array([[_get(a, r, c) for c in range(lanes)] for r in range(rows)])


def sum(a, axis: int = 0, keepdims: bool = True) -> Array:  # noqa: A001 - numpy's name
    if axis != 0 or not keepdims:
        raise ValueError("foldxp.sum supports axis=0, keepdims=True only")
    a = _as_array(a)
    lanes = a.shape[1]
    return Array([[builtins.sum(row[c] for row in a.rows) for c in range(lanes)]])


def concatenate(parts: Sequence, axis: int = 0) -> Array:
    if axis != 0:
        raise ValueError("foldxp.concatenate supports axis=0 only")
    rows: list[list[float]] = []
    for p in parts:
        rows += _as_array(p).rows
    return Array(rows)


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
    return _unary(a, lambda v: float(math.floor(v)) if math.isfinite(v) else v)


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
    return _binary(a, b, lambda x, y: nan if math.isnan(x) or math.isnan(y) else min(x, y))


def maximum(a, b) -> Array:
    return _binary(a, b, lambda x, y: nan if math.isnan(x) or math.isnan(y) else max(x, y))


def cos(a) -> Array:
    return _unary(a, _safe(math.cos))


def sin(a) -> Array:
    return _unary(a, _safe(math.sin))
