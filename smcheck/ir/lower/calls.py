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
TWO_PI = 2.0 * math.pi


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
def _per_component(L: Builder, x: Src, make: Callable[[Src], Src]) -> Src:
    """Apply a scalar-input op (sincos) to each component and gather the results."""
    return L.gather([make(_comp(x, i)) for i in range(x.width)])


def _range_reduce(L: Builder, x: Src) -> Src:
    """fxc's reduction of an angle to [-pi, pi]: mad, frc, mad."""
    t = L.emit("mad", (x, const_src([1.0 / TWO_PI]), const_src([0.5])), x.width)
    f = L.emit("frc", (t,), x.width)
    return L.emit("mad", (f, const_src([TWO_PI]), const_src([-math.pi])), x.width)


def _sincos(L: Builder, x: Src, component: int) -> Src:
    reduced = _range_reduce(L, x)
    return _per_component(L, reduced, lambda c: _comp(L.emit("sincos", (c,), 2), component))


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
    """x - y*floor(x/y) = y * frc(x/y)."""
    width = _w(x, y)
    return L.emit("mul", (L.emit("frc", (L.divide(x, y),), width), y), width)


def _sign(L: Builder, x: Src) -> Src:
    positive = L.emit("cmp", (negate(x), const_src([0.0]), const_src([1.0])), x.width)
    return L.emit("cmp", (x, positive, const_src([-1.0])), x.width)


def _reflect(L: Builder, i: Src, n: Src) -> Src:
    d = L.dot(n, i)
    twice = L.emit("add", (d, d), 1)
    return L.emit("mad", (n, negate(twice), i), _w(i, n))


def _refract(L: Builder, i: Src, n: Src, eta: Src) -> Src:
    width = _w(i, n)
    d = L.dot(n, i)
    one_minus_d2 = L.emit("mad", (negate(d), d, const_src([1.0])), 1)
    eta2 = L.emit("mul", (eta, eta), 1)
    k = L.emit("mad", (negate(eta2), one_minus_d2, const_src([1.0])), 1)
    root = _sqrt(L, k)
    coef = L.emit("mad", (eta, d, root), 1)
    scaled = L.emit("mul", (eta, i), width)
    r = L.emit("mad", (negate(coef), n, scaled), width)
    return L.emit("cmp", (k, r, const_src([0.0])), width)


def _faceforward(L: Builder, n: Src, i: Src, nref: Src) -> Src:
    d = L.dot(nref, i)
    return L.emit("cmp", (d, negate(n), n), n.width)


def _atan_poly(L: Builder, x: Src) -> Src:
    """atan on [-1, 1]: x * (pi/4 + 0.273 * (1 - |x|)) (max error ~0.004 rad)."""
    ax = L.emit("abs", (x,), x.width)
    inner = L.emit("mad", (negate(ax), const_src([0.273]), const_src([math.pi / 4 + 0.273])), x.width)
    return L.emit("mul", (x, inner), x.width)


def _atan(L: Builder, y: Src, x: Src | None = None) -> Src:
    if x is None:
        x = const_src([1.0])
    width = _w(y, x)
    ay, ax = L.emit("abs", (y,), y.width), L.emit("abs", (x,), x.width)
    big, small = L.emit("max", (ax, ay), width), L.emit("min", (ax, ay), width)
    ratio = L.emit("mul", (small, L.emit("rcp", (big,), width)), width)
    angle = _atan_poly(L, ratio)
    swapped = L.emit("add", (ax, negate(ay)), width)  # |x| < |y|: angle = pi/2 - angle
    angle = L.emit("cmp", (swapped, angle, L.emit("add", (negate(angle), const_src([math.pi / 2])), width)), width)
    angle = L.emit("cmp", (x, angle, L.emit("add", (negate(angle), const_src([math.pi])), width)), width)
    return L.emit("cmp", (y, angle, negate(angle)), width)


def _asin(L: Builder, x: Src) -> Src:
    """asin x = atan2(x, sqrt(1 - x^2))."""
    c = _sqrt(L, L.emit("mad", (negate(x), x, const_src([1.0])), x.width))
    return _atan(L, x, c)


def _acos(L: Builder, x: Src) -> Src:
    return L.emit("add", (negate(_asin(L, x)), const_src([math.pi / 2])), x.width)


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
    "tan": lambda L, e, a: L.divide(_sincos(L, a[0], 1), _sincos(L, a[0], 0)),
    "asin": lambda L, e, a: _asin(L, a[0]),
    "acos": lambda L, e, a: _acos(L, a[0]),
    "atan": lambda L, e, a: _atan(L, a[0], a[1] if len(a) > 1 else None),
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
    "trunc": lambda L, e, a: L.truncate(a[0]),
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


def _isinf(L: Builder, e: A.Call, a: list) -> Src:
    """fxc's test per component: 1/x² is 0 only for an infinite x, ``cmp -(rcp x)², 1, 0``."""
    def one(x: Src) -> Src:
        r = L.emit("rcp", (x,), 1)
        squared = L.emit("mul", (r, r), 1)
        return L.emit("cmp", (negate(squared), const_src([1.0]), const_src([0.0])), 1)
    return _per_component(L, a[0], one)


_BUILTINS.update(modf=_modf, isnan=_isnan, isinf=_isinf)
