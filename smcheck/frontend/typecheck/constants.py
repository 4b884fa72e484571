"""Constant expressions (GLSL 1.10 section 4.3.3): which expressions are constant, and their values.

:func:`is_constant` says whether a typed expression is a constant expression; :func:`fold`
computes its value for the rules that need one (array sizes, constant indices, case labels, the
value of a ``const``).  Free functions on the typed tree: they need no checker state.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

from smcheck.frontend import glsl_ast as A
from smcheck.frontend.builtins import BUILTIN_FUNCTIONS
from smcheck.frontend.typecheck.checker import (
    _CHAIN_LINKS,
    _EQUALITY_OPS,
    _LOGICAL_OPS,
    _RELATIONAL_OPS,
    _chain_base,
    is_error,
)
from smcheck.frontend.types import Type
from smcheck.ir.foldxp import round_float32

# The texture functions the constant folder must never treat as constant expressions.
_NON_CONSTANT_BUILTINS = {n for n in BUILTIN_FUNCTIONS if n.startswith(("texture", "texel", "dFd", "fwidth", "noise"))}


def is_constant(e: A.Expr) -> bool:
    """Whether a *typed* expression is a GLSL constant expression (section 4.3.3)."""
    while isinstance(e, _CHAIN_LINKS):  # left-deep chains in a loop, like ``_Checker.expr``
        operand = e.right if isinstance(e, A.Binary) else e.index if isinstance(e, A.Index) else None
        if operand is not None and not is_constant(operand):
            return False
        e = _chain_base(e)
    if isinstance(e, (A.IntLit, A.FloatLit, A.BoolLit)):
        return True
    if isinstance(e, A.Name):
        return e.ref is not None and (e.ref.kind == "const" or (e.ref.kind == "builtin" and e.ref.const_value is not None))
    if isinstance(e, A.Unary):
        return e.op not in ("++", "--") and is_constant(e.operand)
    if isinstance(e, A.Ternary):
        return is_constant(e.cond) and is_constant(e.then) and is_constant(e.otherwise)
    if isinstance(e, A.Call):
        if e.ref is None or e.ref.kind == "user" or e.callee in _NON_CONSTANT_BUILTINS:
            return False
        return all(is_constant(a) for a in e.args)
    return False


def fold(e: A.Expr | None) -> Any:
    """The value of a typed constant expression, or None when it is not constant (or not foldable).

    Scalars fold to Python bool/int/float (floats rounded to float32); vectors and matrices to a
    flat column-major tuple; arrays and structs to a tuple of element / field values.

    >>> from smcheck.frontend.types import INT
    >>> fold(A.Binary(A.SPAN, "*", A.IntLit(A.SPAN, 4, ty=INT), A.IntLit(A.SPAN, 2, ty=INT), ty=INT))
    8
    """
    if e is None or is_error(e.ty) or not is_constant(e):
        return None
    try:
        return _fold(e)
    except (ArithmeticError, ValueError, TypeError, IndexError):
        return None


def _pack(values: list, ty: Type) -> Any:
    if ty.is_array or ty.kind == "struct":
        return tuple(values)
    cast = {"float": lambda v: round_float32(float(v)), "int": int, "bool": bool}[ty.kind]
    values = [cast(v) for v in values]
    return values[0] if ty.is_scalar else tuple(values)


def _coerce(value: Any, ty: Type) -> Any:
    """A folded value converted to the declared type (``const float x = 1;`` holds 1.0)."""
    if value is None or ty.is_array or ty.kind == "struct":
        return value
    return _pack(_flat(value), ty)


def _flat(value: Any) -> list:
    return list(value) if isinstance(value, tuple) else [value]


def _fold(e: A.Expr) -> Any:
    """Left-deep chains fold from the innermost link outwards in a loop (no recursion per link)."""
    links = []
    while isinstance(e, _CHAIN_LINKS):
        links.append(e)
        e = _chain_base(e)
    value = _fold_leaf(e)
    for link in reversed(links):
        value = _fold_link(link, value)
    return value


def _fold_link(e: A.Expr, inner: Any) -> Any:
    if isinstance(e, A.Binary):
        return _fold_binary(e.op, inner, e.left.ty, _fold(e.right), e.right.ty, e.ty)
    if isinstance(e, A.Field):
        return _fold_field(e, inner)
    index = _fold(e.index)
    if inner is None or index is None:
        return None
    if e.base.ty.is_matrix:
        rows = e.base.ty.rows
        return _pack(_flat(inner)[index * rows:(index + 1) * rows], e.ty)
    return _flat(inner)[index]


def _fold_leaf(e: A.Expr) -> Any:
    if isinstance(e, (A.IntLit, A.BoolLit)):
        return e.value
    if isinstance(e, A.FloatLit):
        return round_float32(e.value)
    if isinstance(e, A.Name):
        return e.ref.const_value
    if isinstance(e, A.Unary):
        return _fold_unary(e.op, _fold(e.operand), e.ty)
    if isinstance(e, A.Ternary):
        cond = _fold(e.cond)
        return None if cond is None else _fold(e.then if cond else e.otherwise)
    if isinstance(e, A.Call):
        args = [_fold(a) for a in e.args]
        if any(a is None for a in args):
            return None
        if e.ref.kind == "constructor":
            return _fold_constructor(e.ty, args, [a.ty for a in e.args])
        return _fold_builtin(e.callee, args, [a.ty for a in e.args], e.ty)
    return None


def _fold_field(e: A.Field, base: Any) -> Any:
    if base is None:
        return None
    if e.swizzle is not None:
        comps = _flat(base)
        return _pack([comps[i] for i in e.swizzle], e.ty)
    names = [n for n, _ in e.base.ty.struct.fields]
    return base[names.index(e.name)]


def _fold_unary(op: str, value: Any, ty: Type) -> Any:
    if value is None:
        return None
    fn = {"-": lambda v: -v, "+": lambda v: v, "!": lambda v: not v, "~": lambda v: ~v}[op]
    return _pack([fn(v) for v in _flat(value)], ty)


_SCALAR_OPS: dict[str, Callable[[Any, Any], Any]] = {
    "+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b,
    "%": lambda a, b: a % b, "<<": lambda a, b: a << b, ">>": lambda a, b: a >> b,
    "&": lambda a, b: a & b, "|": lambda a, b: a | b, "^": lambda a, b: a ^ b,
}


def _divide(a, b):
    if isinstance(a, int) and isinstance(b, int):
        return int(a / b)  # GLSL integer division truncates toward zero
    return a / b


def _fold_binary(op: str, lv: Any, lt: Type, rv: Any, rt: Type, ty: Type) -> Any:
    if lv is None or rv is None:
        return None
    if op in _LOGICAL_OPS:
        return {"&&": lv and rv, "||": lv or rv, "^^": lv != rv}[op]
    lc, rc = _flat(lv), _flat(rv)
    if lt.kind != rt.kind:  # implicit int -> float
        lc, rc = [float(v) for v in lc], [float(v) for v in rc]
    if op in _EQUALITY_OPS:
        return (lc == rc) == (op == "==")
    if op in _RELATIONAL_OPS:
        a, b = lc[0], rc[0]
        return {"<": a < b, ">": a > b, "<=": a <= b, ">=": a >= b}[op]
    if op == "*" and not lt.is_scalar and not rt.is_scalar and (lt.is_matrix or rt.is_matrix):
        return _pack(_matmul(lc, lt, rc, rt), ty)
    n = max(len(lc), len(rc))
    lc = lc * n if len(lc) == 1 else lc
    rc = rc * n if len(rc) == 1 else rc
    fn = _divide if op == "/" else _SCALAR_OPS[op]
    return _pack([fn(a, b) for a, b in zip(lc, rc)], ty)


def _matmul(lc: list, lt: Type, rc: list, rt: Type) -> list:
    """Column-major product; a vector on the left is a row vector, on the right a column."""
    l_rows, l_cols = (1, lt.rows) if lt.is_vector else (lt.rows, lt.cols)
    r_rows, r_cols = (rt.rows, 1) if rt.is_vector else (rt.rows, rt.cols)
    out = []
    for c in range(r_cols):
        for r in range(l_rows):
            out.append(sum(lc[k * l_rows + r] * rc[c * r_rows + k] for k in range(l_cols)))
    return out


def _fold_constructor(ty: Type, args: list, arg_types: list[Type]) -> Any:
    if ty.is_array or ty.kind == "struct":
        return tuple(args)
    if ty.is_matrix:
        return _pack(_matrix_components(ty, args, arg_types), ty)
    comps = [c for a in args for c in _flat(a)]
    if len(comps) == 1:
        comps = comps * ty.components
    return _pack(comps[:ty.components], ty)


def _matrix_components(ty: Type, args: list, arg_types: list[Type]) -> list:
    if len(args) == 1 and arg_types[0].is_scalar:  # diagonal
        return [args[0] if r == c else 0.0 for c in range(ty.cols) for r in range(ty.rows)]
    if len(args) == 1 and arg_types[0].is_matrix:  # resize: identity outside the source
        src, st = _flat(args[0]), arg_types[0]
        return [src[c * st.rows + r] if r < st.rows and c < st.cols else float(r == c)
                for c in range(ty.cols) for r in range(ty.rows)]
    return [c for a in args for c in _flat(a)][:ty.components]


def _smoothstep(e0, e1, x):
    t = min(max((x - e0) / (e1 - e0), 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


_FOLD_COMPONENTWISE: dict[str, Callable[..., Any]] = {
    "radians": math.radians, "degrees": math.degrees, "sin": math.sin, "cos": math.cos, "tan": math.tan,
    "asin": math.asin, "acos": math.acos, "exp": math.exp, "log": math.log, "exp2": lambda x: 2.0 ** x,
    "log2": math.log2, "sqrt": math.sqrt, "inversesqrt": lambda x: 1.0 / math.sqrt(x), "abs": abs,
    "sign": lambda x: (x > 0) - (x < 0), "floor": math.floor, "ceil": math.ceil,
    "fract": lambda x: x - math.floor(x), "trunc": math.trunc, "pow": math.pow,
    "mod": lambda x, y: x - y * math.floor(x / y), "min": min, "max": max,
    "clamp": lambda x, lo, hi: min(max(x, lo), hi), "mix": lambda x, y, a: x * (1.0 - a) + y * a,
    "step": lambda edge, x: 0.0 if x < edge else 1.0, "smoothstep": _smoothstep,
}


def _fold_builtin(name: str, args: list, arg_types: list[Type], ty: Type) -> Any:
    if name == "atan" and len(args) == 2:
        return _fold_builtin_map(math.atan2, args, ty)
    if name == "atan":
        return _fold_builtin_map(math.atan, args, ty)
    if name in _FOLD_COMPONENTWISE:
        return _fold_builtin_map(_FOLD_COMPONENTWISE[name], args, ty)
    if name == "dot":
        return round_float32(sum(a * b for a, b in zip(_flat(args[0]), _flat(args[1]))))
    if name == "length":
        return round_float32(math.sqrt(sum(a * a for a in _flat(args[0]))))
    return None  # not folded; still a constant expression, just without a known value


def _fold_builtin_map(fn: Callable[..., Any], args: list, ty: Type) -> Any:
    n = ty.components
    columns = [_flat(a) * n if len(_flat(a)) == 1 else _flat(a) for a in args]
    return _pack([fn(*parts) for parts in zip(*columns)], ty)
