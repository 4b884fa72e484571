"""Constants in the lowering: what a ``const`` reads, and the values of constant expressions.

A float ``const`` has one meaning, the run-time one.  The type checker folds only int and bool
values (what typing needs); a name of any other ``const`` reads its initialiser, lowered once at
the top of the program like any other expression (:meth:`ConstantLowering.constant_value`), so the
pass pipeline's constant folder computes it with the same expansion of every built-in, through
the same op meanings, at the same precision as run-time code.  ``const float a = atan(0.5)``
and a run-time ``atan(x)`` with x = 0.5 are the same instructions on the same number.

Where a value is needed before the passes run (a loop bound for the trip count, a ``switch``
label, a ``gl_FragData`` index; a float part of an int constant expression in the type checker,
``int(2.5 * PI)``), :func:`evaluate` computes it the same way: it lowers the expression in a
scratch lowering that accepts only constants (:class:`NotConstant` otherwise) and runs the IR
constant folder on it, at the precision asked for::

    int(2.5 * PI)  ->  mul 2.5, 3.14159; frc, add, cmp (the truncation)  ->  fold at fp32  ->  7.0
"""

from __future__ import annotations

from typing import Any, Callable, Iterator

from smcheck.diagnostics import SmcheckError
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.types import Type
from smcheck.ir.foldxp import round_float32
from smcheck.ir.lower.builder import Builder, Mat, RValue
from smcheck.ir.nodes import Inst, Src
from smcheck.ir.passes import fold
from smcheck.ir.passes.util import PassContext, const_src, const_values

#: How the result of a scratch evaluation is rounded: a literal the folder never touched is
#: converted to the compute type as the interpreter converts it.
_ROUNDING: dict[str, Callable[[float], float]] = {"fp32": round_float32, "fp64": float}
_MAX_FOLD_ROUNDS = 8  # fold resolves a chain in one run; more rounds only guard against a surprise
#: The value of a constant scalar expression, or None (``ConstantLowering.constant_scalar``).
ConstantScalar = Callable[[A.Expr | None], float | None]


class NotConstant(Exception):
    """A constants-only lowering met something that is not a constant (a variable, a user call)."""


class ConstantLowering(Builder):
    """What a ``const`` reads, and constant values the lowering itself needs."""

    def constant_value(self, sym: A.Symbol) -> RValue:
        """The value of a ``const`` without a folded value: its initialiser, lowered once into the
        prologue (the passes fold it at the program's precision)."""
        initialiser = sym.initialiser
        if initialiser is None:
            raise self.fail(f"const '{sym.name}' has no initialiser", code="E-const")
        return self.cached(("const", sym), lambda: self.rvalue(initialiser))

    def constant_scalar(self, e: A.Expr | None) -> float | None:
        """The value of a constant scalar expression, or None: for the loop analysis (whose trip
        count simulation runs in float64, so the bounds are computed in float64 too), ``switch``
        labels and output indices."""
        if e is None:
            return None
        if isinstance(e, (A.IntLit, A.FloatLit, A.BoolLit)):
            return float(e.value)
        if isinstance(e, A.Name) and e.ref is not None and isinstance(e.ref.const_value, (int, float)):
            return float(e.ref.const_value)
        value = evaluate(type(self), e, "fp64")
        return value if isinstance(value, float) else None


def evaluate(lowering: type[Builder], expr: A.Expr, precision: str) -> Any:
    """The value of ``expr`` as the IR computes it at ``precision`` ('fp32' or 'fp64'), or None
    when it is not a constant (or does not fold to one).

    ``lowering`` is the lowering class to run in constants-only mode.  A scalar gives a float, a
    vector or matrix a flat column-major tuple, an array or struct a tuple of its elements' or
    fields' values.
    """
    rounding = _ROUNDING[precision]
    scratch = lowering(A.TranslationUnit(A.SPAN, ()), "<constant>")
    scratch.constants_only = True
    try:
        value = scratch.rvalue(expr)
    except (NotConstant, SmcheckError, RecursionError):
        return None
    stores: list[Inst] = []
    if not _store_leaves(scratch, value, stores):
        return None
    program = scratch.program
    program.body.items = scratch.prologue + program.body.items
    ctx = PassContext(precision=precision)
    for _ in range(_MAX_FOLD_ROUNDS):
        if not fold.run(program, ctx):
            break
    leaves: list[tuple[float, ...]] = []
    for inst in stores:
        vals = const_values(inst.args[0])
        if vals is None:
            return None
        leaves.append(tuple(rounding(v) for v in vals))
    return _python_value(value, iter(leaves))


def _store_leaves(scratch: Builder, value: RValue, stores: list[Inst]) -> bool:
    """Store every vector of ``value`` into a slot of its own, so folding rewrites what it reads;
    False for a sampler (not a value)."""
    if isinstance(value, Src):
        local = scratch.new_local("constant", value.width)
        inst = Inst("store", (value,), None, attrs={"local": local})
        scratch.block.items.append(inst)
        stores.append(inst)
        return True
    if isinstance(value, Mat):
        return all(_store_leaves(scratch, col, stores) for col in value.cols)
    if isinstance(value, (list, dict)):
        items = value if isinstance(value, list) else list(value.values())
        return all(_store_leaves(scratch, v, stores) for v in items)
    return False  # SamplerRef


def _python_value(value: RValue, leaves: Iterator[tuple[float, ...]]) -> Any:
    """``value``'s shape with the folded numbers of ``leaves`` (in store order)."""
    if isinstance(value, Src):
        vals = next(leaves)
        return vals[0] if len(vals) == 1 else vals
    if isinstance(value, Mat):
        return tuple(v for _ in value.cols for v in next(leaves))
    items = value if isinstance(value, list) else list(value.values()) if isinstance(value, dict) else []
    return tuple(_python_value(v, leaves) for v in items)


def _const_tree(value: Any, ty: Type) -> RValue:
    """The value tree of a ``Symbol.const_value`` (an int or bool const, a built-in constant)."""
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

