"""Calls: constructors, and every GLSL built-in function's expansion into D3D9 ops.

This is the one place where a built-in becomes instructions, the way fxc expands it
(docs/ir.md has the table): ``normalize(vec3)`` is ``nrm``, ``sqrt`` is ``rsq`` + ``rcp``,
``sin`` / ``cos`` are the ``mad`` / ``frc`` / ``mad`` range reduction + ``sincos``, ``texture*``
the ``texld`` family, and so on.  Each expansion is a function of the lowering, the call and its
lowered arguments, found by name in ``_BUILTINS``.  Constructors gather components (a swizzle when
they share a source, else a ``vec``) and convert them (to int: truncation, to bool: ``sne 0``).
User functions are inlined (``inlining``).
"""

from __future__ import annotations

import math
from typing import Callable

from smcheck.frontend import glsl_ast as A
from smcheck.frontend.types import Type
from smcheck.ir import nodes as ir
from smcheck.ir.lower.builder import (
    Builder,
    Mat,
    RValue,
    SamplerRef,
    _comp,
    _prefix,
    _w,
)
from smcheck.ir.nodes import Const, Src, Value
from smcheck.ir.passes.util import compose, const_src, const_values, make_src, negate

LOG2_E = 1.4426950408889634
LN_2 = 0.6931471805599453
# fxc's expansions: pi and its multiples exact (fp32 rounds them to the listings' 0.159154937,
# 6.28318548, 3.14159274, 1.57079637), the polynomial coefficients as the listings print them
INV_TWO_PI = 0.5 / math.pi
TWO_PI = 2.0 * math.pi
HALF_PI = 0.5 * math.pi
ATAN_POLY = (0.0208350997, -0.0851330012, 0.180141002, -0.330299497, 0.999866009)  # in t^2, highest first
ACOS_POLY = (-0.0187292993, 0.0742610022, -0.212114394, 1.57072878)  # in |x|, highest first
COS_POLY = (-2.52398507e-07, 2.47609005e-05, -0.00138883968, 0.0416666418, -0.5, 1.0)  # in y^2


class CallLowering(Builder):
    """Calls: constructors, user functions (to ``inlining``) and built-ins (to ``_BUILTINS``)."""

    # -------------------------------------------------------------- constructors
    def gather(self, pieces: list[Src]) -> Src:
        """One vector from scalar pieces: a swizzle when they share a source, else a ``vec``."""
        groups: list[list[Src]] = []
        for p in pieces:
            if groups and _joinable(groups[-1][0], p):
                groups[-1].append(p)
            else:
                groups.append([p])
        srcs = [_join(g) for g in groups]
        if len(srcs) == 1:
            return srcs[0]
        return self.emit("vec", srcs, len(pieces))

    def components(self, value: RValue) -> list[Src]:
        if isinstance(value, Mat):
            return [c for col in value.cols for c in self.components(col)]
        return [_comp(value, i) for i in range(value.width)]

    def construct(self, ty: Type, args: list[RValue], arg_types: list[Type], node: A.Call) -> RValue:
        if ty.is_array:
            return list(args)
        if ty.kind == "struct":
            return {name: v for (name, _), v in zip(ty.struct.fields, args)}
        if ty.is_matrix:
            return self.construct_matrix(ty, args)
        pieces: list[Src] = []
        for arg, aty in zip(args, arg_types):
            pieces += self.convert_pieces(self.components(arg), aty.kind, ty.kind)
        if len(args) == 1 and len(pieces) == 1:
            pieces = pieces * ty.rows
        return self.gather(pieces[: ty.rows])

    def convert_pieces(self, pieces: list[Src], source: str, target: str) -> list[Src]:
        if source == target or target == "float" or target == "int" and source == "bool":
            return pieces
        if target == "int":
            return self.components(self.truncate(self.gather(pieces)))
        if target == "bool":
            return self.components(self.emit("sne", (self.gather(pieces), const_src([0.0])), len(pieces)))
        return pieces

    def construct_matrix(self, ty: Type, args: list[RValue]) -> Mat:
        rows, cols = ty.rows, ty.cols
        if len(args) == 1 and isinstance(args[0], Src) and args[0].width == 1:
            s = args[0]
            zero = const_src([0.0])
            return Mat([self.gather([s if r == c else zero for r in range(rows)]) for c in range(cols)])
        if len(args) == 1 and isinstance(args[0], Mat):
            src = args[0]
            out = []
            for c in range(cols):
                col = [(_comp(src.cols[c], r) if c < len(src.cols) and r < src.cols[c].width
                        else const_src([1.0 if r == c else 0.0])) for r in range(rows)]
                out.append(self.gather(col))
            return Mat(out)
        pieces = [p for a in args for p in self.components(a)]
        return Mat([self.gather(pieces[c * rows:(c + 1) * rows]) for c in range(cols)])

    # -------------------------------------------------------------- calls
    def call(self, e: A.Call) -> RValue:
        ref = e.ref
        if ref is None:
            raise self.fail(f"unresolved call to '{e.callee}'", e)
        if ref.kind == "constructor" or e.constructor is not None:
            args = [self.rvalue(a) for a in e.args]
            return self.construct(ref.result, args, [a.ty for a in e.args], e)
        if ref.kind == "user":
            return self.call_user(e)
        expand = _BUILTINS.get(ref.name)
        if expand is None:
            raise self.fail(f"built-in '{ref.name}' has no D3D9 pixel-shader mapping in smcheck", e)
        args = [self.rvalue(a) for a in e.args]
        self.span = e.span
        return expand(self, e, args)


def _joinable(first: Src, p: Src) -> bool:
    if isinstance(first.ref, Const) and isinstance(p.ref, Const):
        return True
    return first.ref is p.ref and first.neg == p.neg and first.abs == p.abs


def _join(group: list[Src]) -> Src:
    if isinstance(group[0].ref, Const):
        return const_src(const_values(p)[0] for p in group)
    first = group[0]
    return make_src(first.ref, tuple(p.components[0] for p in group), first.neg, first.abs)


# ---------------------------------------------------------------- built-in functions
# Each expands a GLSL built-in into the D3D9 instructions fxc uses for it (docs/references.md section 4).
def _range_reduce(L: Builder, x: Src, phase: float = 0.5) -> Src:
    """fxc's reduction of an angle to [-pi, pi]: mad, frc, mad (``phase`` 0.25 shifts by pi/2)."""
    t = L.emit("mad", (x, const_src([INV_TWO_PI]), const_src([phase])), x.width)
    f = L.emit("frc", (t,), x.width)
    return L.emit("mad", (f, const_src([TWO_PI]), const_src([-math.pi])), x.width)


def _sincos(L: Builder, x: Src, component: int) -> Src:
    """A scalar's cos (``component`` 0) or sin (1): one ``sincos`` of the reduced angle (sin and
    cos of one x share it through CSE).  A vector's is fxc's polynomial (``_cos_poly``): sincos
    is scalar only, and the listings of sin / cos of a vec2, vec3 and vec4 are nine instructions
    whatever the width."""
    if x.width > 1:
        return _cos_poly(L, _range_reduce(L, x, 0.25 if component == 1 else 0.5))
    return _comp(L.emit("sincos", (_range_reduce(L, x),), 2), component)


def _cos_poly(L: Builder, y: Src) -> Src:
    """cos y on [-pi, pi], fxc's even polynomial up to y^10 (max error 9.4e-5): mul, five mad."""
    y2 = L.emit("mul", (y, y), y.width)
    p = L.emit("mad", (y2, const_src([COS_POLY[0]]), const_src([COS_POLY[1]])), y.width)
    for c in COS_POLY[2:]:
        p = L.emit("mad", (y2, p, const_src([c])), y.width)
    return p


def _tan(L: Builder, x: Src) -> Src:
    """sin / cos from one sincos (scalar); for a vector the sin and cos phases of fxc's polynomial,
    side by side in one register when they fit (``mad x.xyxy, 1/2pi, (.25, .25, .5, .5)``)."""
    if x.width == 1:
        sc = L.emit("sincos", (_range_reduce(L, x),), 2)
        return L.emit("mul", (L.emit("rcp", (_comp(sc, 0),), 1), _comp(sc, 1)), 1)
    if x.width == 2:
        both = compose(Src(Value(2), (0, 1, 0, 1)), x)
        t = L.emit("mad", (both, const_src([INV_TWO_PI]), const_src([0.25, 0.25, 0.5, 0.5])), 4)
        f = L.emit("frc", (t,), 4)
        p = _cos_poly(L, L.emit("mad", (f, const_src([TWO_PI]), const_src([-math.pi])), 4))
        sine, cosine = (compose(Src(Value(4), comps), p) for comps in ((0, 1), (2, 3)))
    else:
        sine, cosine = _sincos(L, x, 1), _sincos(L, x, 0)
    return L.emit("mul", (sine, L.emit("rcp", (cosine,), x.width)), x.width)


def _normalize(L: Builder, x: Src) -> Src:
    if x.width == 3:
        return L.emit("nrm", (x,), 3)
    if x.width == 1:  # sign(x), as x * rsq(x*x)
        return L.emit("mul", (x, L.emit("rsq", (L.emit("mul", (x, x), 1),), 1)), 1)
    return L.emit("mul", (x, L.emit("rsq", (L.dot(x, x),), 1)), x.width)


def _length(L: Builder, x: Src) -> Src:
    if x.width == 1:
        return L.emit("abs", (x,), 1)
    return L.emit("rcp", (L.emit("rsq", (L.dot(x, x),), 1),), 1)


def _sqrt(L: Builder, x: Src) -> Src:
    return L.emit("rcp", (L.emit("rsq", (x,), x.width),), x.width)


def _clamp(L: Builder, x: Src, lo: Src, hi: Src) -> Src:
    if const_values(lo) and set(const_values(lo)) == {0.0} and const_values(hi) and set(const_values(hi)) == {1.0}:
        return L.emit("mov", (x,), x.width, sat=True)
    width = _w(x, lo, hi)
    return L.emit("min", (L.emit("max", (x, lo), width), hi), width)


def _step(L: Builder, edge: Src, x: Src) -> Src:
    return L.emit("sge", (x, edge), _w(edge, x))


def _smoothstep(L: Builder, e0: Src, e1: Src, x: Src) -> Src:
    width = _w(e0, e1, x)
    scale = L.emit("rcp", (L.emit("add", (e1, negate(e0)), _w(e0, e1)),), _w(e0, e1))
    t = L.emit("mul", (L.emit("add", (x, negate(e0)), _w(x, e0)), scale), width, sat=True)
    poly = L.emit("mad", (t, const_src([-2.0]), const_src([3.0])), width)
    return L.emit("mul", (L.emit("mul", (t, t), width), poly), width)


def _mod(L: Builder, x: Src, y: Src) -> Src:
    """x - y * floor(x/y), as fxc writes it: the quotient, frc, add, then one mad."""
    width = _w(x, y)
    floor = L.floor(L.divide(x, y))
    return L.emit("mad", (y, negate(floor), x), width)


def _sign(L: Builder, x: Src) -> Src:
    """(x > 0) + (x < 0 ? -1 : -0): two cmp and an add (fxc's ``def c0, 0, 1, -0, -1``)."""
    positive = L.emit("cmp", (negate(x), const_src([0.0]), const_src([1.0])), x.width)
    negative = L.emit("cmp", (x, const_src([-0.0]), const_src([-1.0])), x.width)
    return L.emit("add", (negative, positive), x.width)


def _trunc(L: Builder, x: Src) -> Src:
    """floor(x) + (x < 0 and x has a fraction): frc, cmp, add, cmp, add."""
    f = L.emit("frc", (x,), x.width)
    up = L.emit("cmp", (negate(f), const_src([0.0]), const_src([1.0])), x.width)
    floor = L.emit("add", (negate(f), x), x.width)
    up = L.emit("cmp", (x, const_src([0.0]), up), x.width)
    return L.emit("add", (up, floor), x.width)


def _sinh_cosh_tanh(kind: str) -> Callable:
    """exp of x log2 e and of its negation, then (e - e')/2, (e + e')/2 or (e - e')/(e + e')."""

    def expand(L: Builder, e: A.Call, a: list) -> Src:
        x = a[0]
        t = L.emit("mul", (x, const_src([LOG2_E])), x.width)
        up, down = L.emit("exp", (t,), x.width), L.emit("exp", (negate(t),), x.width)
        if kind == "sinh":
            return L.emit("mul", (L.emit("add", (up, negate(down)), x.width), const_src([0.5])), x.width)
        if kind == "cosh":
            return L.emit("mul", (L.emit("add", (down, up), x.width), const_src([0.5])), x.width)
        total = L.emit("add", (down, up), x.width)
        difference = L.emit("add", (negate(down), up), x.width)
        return L.emit("mul", (L.emit("rcp", (total,), x.width), difference), x.width)

    return expand


def _reflect(L: Builder, i: Src, n: Src) -> Src:
    d = L.dot(n, i)
    twice = L.emit("add", (d, d), 1)
    return L.emit("mad", (n, negate(twice), i), _w(i, n))


def _refract(L: Builder, i: Src, n: Src, eta: Src) -> Src:
    """fxc's refract: k = 1 - eta^2 (1 - d^2) with d = dot(n, i); where k < 0 a select zeroes k and
    eta, so the result is 0.  A literal eta with eta^2 <= 1 makes k >= 1 - eta^2 >= 0, and fxc
    leaves the select out (``refract(I, N, 0.66)``: 8 instructions against 12)."""
    width = _w(i, n)
    d = L.dot(n, i)
    k = L.emit("mad", (negate(d), d, const_src([1.0])), 1)
    k = L.emit("mad", (L.emit("mul", (eta, eta), 1), negate(k), const_src([1.0])), 1)
    eta_values = const_values(eta)
    if eta_values is None or eta_values[0] ** 2 > 1.0:
        real = L.emit("cmp", (k, const_src([1.0]), const_src([0.0])), 1)
        k = L.emit("mul", (real, k), 1)
        eta = L.emit("mul", (real, eta), 1)
    coef = L.emit("mad", (eta, d, _sqrt(L, k)), 1)
    return L.emit("mad", (eta, i, negate(L.emit("mul", (coef, n), width))), width)


def _faceforward(L: Builder, n: Src, i: Src, nref: Src) -> Src:
    """n + (dot(i, nref) >= 0 ? -2n : 0): dp, mul, cmp, add."""
    d = L.dot(i, nref)
    flipped = L.emit("cmp", (d, L.emit("mul", (n, const_src([-2.0])), n.width), const_src([0.0])), n.width)
    return L.emit("add", (flipped, n), n.width)


def _atan_core(L: Builder, t: Src) -> tuple[Src, Src]:
    """``(p, p * t)``: atan t = p t for t in [0, 1], fxc's odd polynomial (max error 1.2e-5 rad)."""
    t2 = L.emit("mul", (t, t), t.width)
    p = L.emit("mad", (t2, const_src([ATAN_POLY[0]]), const_src([ATAN_POLY[1]])), t.width)
    for c in ATAN_POLY[2:]:
        p = L.emit("mad", (t2, p, const_src([c])), t.width)
    return p, L.emit("mul", (p, t), t.width)


def _atan(L: Builder, y: Src) -> Src:
    """atan y: t = min(|y|, 1) / max(|y|, 1), atan t, pi/2 - it where |y| > 1, the sign of y.
    A scalar's 1 / max(|y|, 1) is ``cmp(|y| - 1, rcp |y|, 1)``, a vector's ``rcp max(|y|, 1)``
    (fxc's listings for atan of a float and of a vec2 / vec3)."""
    w = y.width
    a = L.emit("abs", (y,), w)
    if w == 1:
        inverse = L.emit("cmp", (L.emit("add", (a, const_src([-1.0])), w), L.emit("rcp", (a,), w),
                                 const_src([1.0])), w)
    else:
        inverse = L.emit("rcp", (L.emit("max", (a, const_src([1.0])), w),), w)
    t = L.emit("mul", (inverse, L.emit("mov", (a,), w, sat=True)), w)
    p, angle = _atan_core(L, t)
    outside = L.emit("mad", (angle, const_src([-2.0]), const_src([HALF_PI])), w)
    outside = L.emit("cmp", (L.emit("add", (negate(a), const_src([1.0])), w), const_src([0.0]), outside), w)
    angle = L.emit("mad", (t, p, outside), w)
    twice = L.emit("add", (angle, angle), w)
    flip = L.emit("cmp", (L.emit("min", (y, const_src([1.0])), w), const_src([0.0]), negate(twice)), w)
    return L.emit("add", (flip, angle), w)


def _atan2(L: Builder, y: Src, x: Src) -> Src:
    """atan(y, x) as fxc's atan2: atan of min/max of |x|, |y|, pi/2 - it where |x| < |y|, -pi
    where x < 0, negated where exactly one of x, y is negative (``min(x, y) < 0 <= max(x, y)``)."""
    w = _w(y, x)
    ax, ay = L.emit("abs", (x,), x.width), L.emit("abs", (y,), y.width)
    inverse = L.emit("rcp", (L.emit("max", (ay, ax), w),), w)
    small = L.emit("min", (ax, ay), w)
    steep = L.emit("cmp", (L.emit("add", (ax, negate(ay)), w), const_src([0.0]), const_src([1.0])), w)
    t = L.emit("mul", (inverse, small), w)
    _, angle = _atan_core(L, t)
    angle = L.emit("mad", (L.emit("mad", (angle, const_src([-2.0]), const_src([HALF_PI])), w), steep, angle), w)
    angle = L.emit("add", (L.emit("cmp", (x, const_src([-0.0]), const_src([-math.pi])), x.width), angle), w)
    twice = L.emit("add", (angle, angle), w)
    mixed = L.emit("cmp", (L.emit("max", (y, x), w), const_src([1.0]), const_src([0.0])), w)
    mixed = L.emit("cmp", (L.emit("min", (x, y), w), const_src([0.0]), mixed), w)
    return L.emit("mad", (mixed, negate(twice), angle), w)


def _acos(L: Builder, x: Src) -> Src:
    """fxc's acos: sqrt(1 - |x|) times a cubic in |x| (max error 6.8e-5 rad), pi - it where x < 0."""
    a = L.emit("abs", (x,), x.width)
    p = L.emit("mad", (a, const_src([ACOS_POLY[0]]), const_src([ACOS_POLY[1]])), x.width)
    for c in ACOS_POLY[2:]:
        p = L.emit("mad", (p, a, const_src([c])), x.width)
    root = _sqrt(L, L.emit("add", (negate(a), const_src([1.0])), x.width))
    angle = L.emit("mul", (root, p), x.width)
    negative = L.emit("cmp", (x, const_src([0.0]), const_src([1.0])), x.width)
    mirrored = L.emit("mad", (angle, const_src([-2.0]), const_src([math.pi])), x.width)
    return L.emit("mad", (mirrored, negative, angle), x.width)


def _asin(L: Builder, x: Src) -> Src:
    """asin x = pi/2 - acos x."""
    return L.emit("add", (negate(_acos(L, x)), const_src([HALF_PI])), x.width)


def _texture(kind: str) -> Callable:
    def expand(L: Builder, e: A.Call, a: list) -> Src:
        sampler: SamplerRef = a[0]
        L.program.samplers.setdefault(sampler.name, ir.SamplerInfo(sampler.name, sampler.dim))
        coord = a[1]
        attrs = {"sampler": sampler.name, "dim": sampler.dim}
        need = {"2d": 2, "cube": 3, "3d": 3}[sampler.dim]
        if kind == "proj":
            coord4 = coord if coord.width == 4 else compose(Src(Value(3), (0, 1, 2, 2)), coord)
            if len(a) > 2:
                raise L.fail("texture projection with a bias is not supported", e)
            return L.emit("texldp", (coord4,), 4, **attrs)
        if kind == "projlod":
            divided = L.emit("mul", (_prefix(coord, need), L.emit("rcp", (_comp(coord, coord.width - 1),), 1)), need)
            return L.emit("texldl", (divided, a[2]), 4, **attrs)
        coord = _prefix(coord, need)
        if kind == "lod":
            return L.emit("texldl", (coord, a[2]), 4, **attrs)
        if kind == "grad":
            return L.emit("texldd", (coord, _prefix(a[2], need), _prefix(a[3], need)), 4, **attrs)
        if len(a) > 2:
            return L.emit("texldb", (coord, a[2]), 4, **attrs)
        return L.emit("texld", (coord,), 4, **attrs)

    return expand


def _fwidth(L: Builder, x: Src) -> Src:
    dx = L.emit("abs", (L.emit("dsx", (x,), x.width),), x.width)
    dy = L.emit("abs", (L.emit("dsy", (x,), x.width),), x.width)
    return L.emit("add", (dx, dy), x.width)


def _compare(op: str, swap: bool = False) -> Callable:
    def expand(L: Builder, e: A.Call, a: list) -> Src:
        x, y = (a[1], a[0]) if swap else (a[0], a[1])
        return L.emit(op, (x, y), _w(x, y))

    return expand


def _all(L: Builder, e: A.Call, a: list) -> Src:
    b = a[0]
    result = _comp(b, 0)
    for k in range(1, b.width):
        result = L.emit("mul", (result, _comp(b, k)), 1)
    return result


def _transpose(L: Builder, e: A.Call, a: list) -> Mat:
    m: Mat = a[0]
    return Mat([L.gather([_comp(col, r) for col in m.cols]) for r in range(m.cols[0].width)])


def _matrix_comp_mult(L: Builder, e: A.Call, a: list) -> Mat:
    return Mat([L.emit("mul", (x, y), x.width) for x, y in zip(a[0].cols, a[1].cols)])


def _unary(op: str) -> Callable:
    return lambda L, e, a: L.emit(op, (a[0],), a[0].width)


def _binary(op: str) -> Callable:
    return lambda L, e, a: L.emit(op, (a[0], a[1]), _w(a[0], a[1]))


def _scaled(op: str, pre: float | None, post: float | None) -> Callable:
    """exp(x) = exp2(x * log2 e); log(x) = log2(x) * ln 2."""

    def expand(L: Builder, e: A.Call, a: list) -> Src:
        x = a[0]
        if pre is not None:
            x = L.emit("mul", (x, const_src([pre])), x.width)
        y = L.emit(op, (x,), x.width)
        return L.emit("mul", (y, const_src([post])), y.width) if post is not None else y

    return expand


def _mix(L: Builder, e: A.Call, a: list) -> Src:
    x, y, t = a
    if e.args[2].ty is not None and e.args[2].ty.kind == "bool":
        return L.select(t, y, x) if t.width == 1 else L.emit("cmp", (negate(t), x, y), _w(x, y, t))
    return L.emit("lrp", (t, y, x), _w(x, y, t))


_BUILTINS: dict[str, Callable[[Builder, A.Call, list], RValue]] = {
    "radians": lambda L, e, a: L.emit("mul", (a[0], const_src([math.pi / 180])), a[0].width),
    "degrees": lambda L, e, a: L.emit("mul", (a[0], const_src([180 / math.pi])), a[0].width),
    "sin": lambda L, e, a: _sincos(L, a[0], 1),
    "cos": lambda L, e, a: _sincos(L, a[0], 0),
    "tan": lambda L, e, a: _tan(L, a[0]),
    "asin": lambda L, e, a: _asin(L, a[0]),
    "acos": lambda L, e, a: _acos(L, a[0]),
    "atan": lambda L, e, a: _atan2(L, a[0], a[1]) if len(a) > 1 else _atan(L, a[0]),
    "sinh": _sinh_cosh_tanh("sinh"),
    "cosh": _sinh_cosh_tanh("cosh"),
    "tanh": _sinh_cosh_tanh("tanh"),
    "pow": _binary("pow"),
    "exp": _scaled("exp", LOG2_E, None),
    "log": _scaled("log", None, LN_2),
    "exp2": _unary("exp"),
    "log2": _unary("log"),
    "sqrt": lambda L, e, a: _sqrt(L, a[0]),
    "inversesqrt": _unary("rsq"),
    "abs": _unary("abs"),
    "sign": lambda L, e, a: _sign(L, a[0]),
    "floor": lambda L, e, a: L.floor(a[0]),
    "ceil": lambda L, e, a: L.emit("add", (a[0], L.emit("frc", (negate(a[0]),), a[0].width)), a[0].width),
    "trunc": lambda L, e, a: _trunc(L, a[0]),
    "round": lambda L, e, a: L.floor(L.emit("add", (a[0], const_src([0.5])), a[0].width)),
    "fract": _unary("frc"),
    "mod": lambda L, e, a: _mod(L, a[0], a[1]),
    "min": _binary("min"),
    "max": _binary("max"),
    "clamp": lambda L, e, a: _clamp(L, *a),
    "mix": _mix,
    "step": lambda L, e, a: _step(L, a[0], a[1]),
    "smoothstep": lambda L, e, a: _smoothstep(L, *a),
    "length": lambda L, e, a: _length(L, a[0]),
    "distance": lambda L, e, a: _length(L, L.emit("add", (a[0], negate(a[1])), _w(a[0], a[1]))),
    "dot": lambda L, e, a: L.dot(a[0], a[1]),
    "cross": lambda L, e, a: L.emit("crs", (a[0], a[1]), 3),
    "normalize": lambda L, e, a: _normalize(L, a[0]),
    "faceforward": lambda L, e, a: _faceforward(L, *a),
    "reflect": lambda L, e, a: _reflect(L, a[0], a[1]),
    "refract": lambda L, e, a: _refract(L, *a),
    "lessThan": _compare("slt"),
    "lessThanEqual": _compare("sge", swap=True),
    "greaterThan": _compare("slt", swap=True),
    "greaterThanEqual": _compare("sge"),
    "equal": _compare("seq"),
    "notEqual": _compare("sne"),
    "any": lambda L, e, a: L.any_of(a[0]),
    "all": _all,
    "not": lambda L, e, a: L.emit("add", (negate(a[0]), const_src([1.0])), a[0].width),
    "matrixCompMult": _matrix_comp_mult,
    "transpose": _transpose,
    "dFdx": _unary("dsx"),
    "dFdy": _unary("dsy"),
    "fwidth": lambda L, e, a: _fwidth(L, a[0]),
}
for _name in ("texture2D", "textureCube", "texture3D", "texture"):
    _BUILTINS[_name] = _texture("plain")
for _name in ("texture2DProj", "texture3DProj", "textureProj"):
    _BUILTINS[_name] = _texture("proj")
for _name in ("texture2DLod", "textureCubeLod", "texture3DLod", "textureLod", "texture2DLodEXT", "textureCubeLodEXT"):
    _BUILTINS[_name] = _texture("lod")
for _name in ("texture2DProjLod", "texture3DProjLod", "textureProjLod", "texture2DProjLodEXT"):
    _BUILTINS[_name] = _texture("projlod")
for _name in ("texture2DGradARB", "texture2DGradEXT", "textureCubeGradARB", "textureCubeGradEXT", "textureGrad"):
    _BUILTINS[_name] = _texture("grad")


# ---------------------------------------------------------------- modf, isnan, isinf: fxc's forms
def _modf(L: Builder, e: A.Call, a: list) -> Src:
    """``modf(x, out i)``: ``i`` = trunc(x) (the whole part keeps x's sign), the result x - i."""
    whole = L.truncate(a[0])
    L.store_tree(L.lvalue(e.args[1]), whole, e.args[1].ty)
    return L.emit("add", (a[0], negate(whole)), a[0].width)


def _isnan(L: Builder, e: A.Call, a: list) -> Src:
    """fxc assumes finite values and folds ``isnan`` to false (its listing keeps no test)."""
    return const_src([0.0] * a[0].width)


def _per_component(L: Builder, x: Src, make: Callable[[Src], Src]) -> Src:
    """Apply a scalar-input expansion (rcp) to each component and gather the results."""
    return L.gather([make(_comp(x, i)) for i in range(x.width)])


def _isinf(L: Builder, e: A.Call, a: list) -> Src:
    """fxc's test per component: 1/x² is 0 only for an infinite x, ``cmp -(rcp x)², 1, 0``."""
    def one(x: Src) -> Src:
        r = L.emit("rcp", (x,), 1)
        squared = L.emit("mul", (r, r), 1)
        return L.emit("cmp", (negate(squared), const_src([1.0]), const_src([0.0])), 1)
    return _per_component(L, a[0], one)


_BUILTINS.update(modf=_modf, isnan=_isnan, isinf=_isinf)
