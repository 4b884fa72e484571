"""Constant values in the lowering: folded ``const`` values as value trees, constant scalars.

``_const_tree`` turns a ``Symbol.const_value`` into the value tree a name reads; ``_ast_const``
gives the value of a constant scalar expression that the loop analysis and ``switch`` labels need.
"""

from __future__ import annotations

import math
from typing import Any

from smcheck.frontend import glsl_ast as A
from smcheck.frontend.types import Type
from smcheck.ir.lower.builder import Mat, RValue
from smcheck.ir.passes.util import const_src


def _const_tree(value: Any, ty: Type) -> RValue:
    if ty.is_array:
        return [_const_tree(v, ty.element()) for v in value]
    if ty.kind == "struct":
        if isinstance(value, dict):
            return {name: _const_tree(value[name], fty) for name, fty in ty.struct.fields}
        return {name: _const_tree(v, fty) for (name, fty), v in zip(ty.struct.fields, value)}
    flat = list(value) if isinstance(value, (tuple, list)) else [value]
    flat = [float(v) for v in flat]
    if ty.is_matrix:
        return Mat([const_src(flat[c * ty.rows:(c + 1) * ty.rows]) for c in range(ty.cols)])
    return const_src(flat)


# ---------------------------------------------------------------- loop analysis
def _ast_const(e: A.Expr | None) -> float | None:
    """The value of a constant scalar expression, or None."""
    if isinstance(e, (A.IntLit, A.FloatLit)):
        return float(e.value)
    if isinstance(e, A.BoolLit):
        return 1.0 if e.value else 0.0
    if isinstance(e, A.Name) and e.ref is not None and isinstance(e.ref.const_value, (int, float)):
        return float(e.ref.const_value)
    if isinstance(e, A.Unary) and e.op in "+-":
        v = _ast_const(e.operand)
        return None if v is None else (-v if e.op == "-" else v)
    if isinstance(e, A.Call) and e.ref is not None and e.ref.kind == "constructor" and len(e.args) == 1:
        v = _ast_const(e.args[0])
        return None if v is None else (float(math.trunc(v)) if e.ref.result.kind == "int" else v)
    if isinstance(e, A.Binary) and e.op in "+-*/":
        a, b = _ast_const(e.left), _ast_const(e.right)
        if a is None or b is None or e.op == "/" and b == 0:
            return None
        r = {"+": a + b, "-": a - b, "*": a * b, "/": a / b if e.op == "/" else 0}[e.op]
        return float(math.trunc(r)) if e.op == "/" and e.ty is not None and e.ty.kind == "int" else r
    return None
