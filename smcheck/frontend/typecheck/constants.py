"""Constant expressions (GLSL 1.10 section 4.3.3): which expressions are constant, and their values.

:func:`is_constant` says whether a typed expression is a constant expression; :func:`fold`
computes its value for the rules that need one: array sizes, constant indices, case labels and
the value of an int or bool ``const``.  Free functions on the typed tree: they need no checker
state.

Ints and bools are folded here, exactly.  Floats are not computed here at all: GLSL's float
constant expressions mean what the same expression means at run time.  A float ``const`` gets no
value (the lowering computes it from its initialiser, and the passes fold it at the program's
precision), and where typing needs a float's value, inside an int or bool expression
(``int(2.5 * PI)``, ``x < 1.0``), the float part is lowered to IR and folded by the IR constant
folder at float32 (:func:`smcheck.ir.lower.evaluate_constant`), the same built-in expansions and
op meanings the program runs:

    >>> from smcheck.frontend.load import compile_source
    >>> unit = compile_source("const float PI = 3.14159; float a[int(2.5 * PI)];"
    ...                       "void main() {}", "a.frag").unit
    >>> unit.decls[1].declarators[0].ref.type.array, unit.decls[0].declarators[0].ref.const_value
    (7, None)
"""

from __future__ import annotations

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
from smcheck.ir.lower import evaluate_constant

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

    Ints and bools fold exactly, to Python int/bool; a float part is computed by the IR (see the
    module docstring), giving a float.  Vectors and matrices give a flat column-major tuple,
    arrays and structs a tuple of element / field values.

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


def holds_floats(ty: Type) -> bool:
    """Whether a value of ``ty`` has a float in it (a float scalar, vector, matrix, an array of
    them, a struct with such a field): the type checker gives such a ``const`` no value."""
    if ty.kind == "struct" and ty.struct is not None:
        return any(holds_floats(fty) for _, fty in ty.struct.fields)
    return ty.kind == "float"


def _pack(values: list, ty: Type) -> Any:
    if ty.is_array or ty.kind == "struct":
        return tuple(values)
    cast = {"float": float, "int": int, "uint": int, "bool": bool}[ty.kind]
    values = [cast(v) for v in values]
    return values[0] if ty.is_scalar else tuple(values)


def _coerce(value: Any, ty: Type) -> Any:
    """A folded value converted to the declared type (an int computed by the IR holds 3.0)."""
    if value is None or ty.is_array or ty.kind == "struct":
        return value
    return _pack(_flat(value), ty)


def _flat(value: Any) -> list:
    return list(value) if isinstance(value, tuple) else [value]


def _fold(e: A.Expr) -> Any:
    """Left-deep chains fold from the innermost link outwards in a loop (no recursion per link);
    a float part of the chain is one leaf, computed by the IR."""
    links = []
    while isinstance(e, _CHAIN_LINKS) and not holds_floats(e.ty):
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
    return _coerce(_flat(inner)[index], e.ty)


def _fold_leaf(e: A.Expr) -> Any:
    if holds_floats(e.ty):
        return evaluate_constant(e, "fp32")
    if isinstance(e, (A.IntLit, A.BoolLit)):
        return e.value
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
            return _fold_constructor(e.ty, args)
        return _fold_builtin(e.callee, args, e.ty)
    return None


def _fold_field(e: A.Field, base: Any) -> Any:
    if base is None:
        return None
    if e.swizzle is not None:
        comps = _flat(base)
        return _pack([comps[i] for i in e.swizzle], e.ty)
    names = [n for n, _ in e.base.ty.struct.fields]
    return _coerce(base[names.index(e.name)], e.ty)


def _fold_unary(op: str, value: Any, ty: Type) -> Any:
    if value is None:
        return None
    fn = {"-": lambda v: -v, "+": lambda v: v, "!": lambda v: not v, "~": lambda v: ~v}[op]
    return _pack([fn(v) for v in _flat(value)], ty)


_INTEGER_ARITHMETIC: dict[str, Callable[[int, int], int]] = {
    "+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b,
    "/": lambda a, b: int(a / b),  # GLSL integer division truncates toward zero
    "%": lambda a, b: a % b, "<<": lambda a, b: a << b, ">>": lambda a, b: a >> b,
    "&": lambda a, b: a & b, "|": lambda a, b: a | b, "^": lambda a, b: a ^ b,
}


def _fold_binary(op: str, lv: Any, lt: Type, rv: Any, rt: Type, ty: Type) -> Any:
    """An int or bool result; the operands of a comparison may be floats the IR computed."""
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
    n = max(len(lc), len(rc))
    lc = lc * n if len(lc) == 1 else lc
    rc = rc * n if len(rc) == 1 else rc
    return _pack([_INTEGER_ARITHMETIC[op](a, b) for a, b in zip(lc, rc)], ty)


def _fold_constructor(ty: Type, args: list) -> Any:
    """An int or bool scalar, vector, array or struct (a float argument converts as GLSL says)."""
    if ty.is_array or ty.kind == "struct":
        return tuple(args)
    comps = [c for a in args for c in _flat(a)]
    if len(comps) == 1:
        comps = comps * ty.components
    return _pack(comps[:ty.components], ty)


_INTEGER_BUILTINS: dict[str, Callable[..., int]] = {
    "abs": abs, "sign": lambda x: (x > 0) - (x < 0), "min": min, "max": max,
    "clamp": lambda x, lo, hi: min(max(x, lo), hi),
}


def _fold_builtin(name: str, args: list, ty: Type) -> Any:
    """The int built-ins (GLSL 1.30: abs, sign, min, max, clamp) on int arguments."""
    if ty.kind != "int" or name not in _INTEGER_BUILTINS:
        return None  # not folded; still a constant expression, just without a known value
    n = ty.components
    columns = [_flat(a) * n if len(_flat(a)) == 1 else _flat(a) for a in args]
    return _pack([_INTEGER_BUILTINS[name](*parts) for parts in zip(*columns)], ty)
