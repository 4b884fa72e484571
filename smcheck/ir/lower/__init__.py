"""Stage 4: the typed AST becomes the IR (``lower_program(unit, filename) -> ir.Program``).

Decisions (docs/ir.md has the full list):

* Every variable is a :class:`~smcheck.ir.nodes.Local` read with ``load`` and written with ``store``;
  matrices are arrays of column slots, structs one slot tree per field.  Load/store forwarding
  turns this into SSA code later.  Varyings and uniforms are read once, at the top of the program.
* Outputs (``gl_FragColor``, ``gl_FragData[n]``, ``gl_FragDepth``, ``out`` variables) are locals
  too; the ``output`` instructions come once, at the end, for the outputs the shader writes.
* User functions are inlined at each call (D3D9 pixel shaders have no practical calls).  After an
  ``if`` that returns, the rest of the block goes into the arm that does not (one select chain,
  as fxc compiles guard clauses); a ``return`` in a loop sets a "returned" flag and breaks, and
  code after a statement that may have returned is guarded by the flag.  ``main`` too.
* GLSL built-ins expand to D3D9 instructions the way fxc expands them (docs/references.md section 4):
  ``normalize(vec3)`` is ``nrm``, ``a/b`` is ``rcp`` + ``mul``, ``sqrt`` is ``rsq`` + ``rcp``,
  ``sin``/``cos`` are the ``mad``/``frc``/``mad`` range reduction + ``sincos``, and so on.
* ints and bools are floats: bools 0.0 / 1.0, int division truncates.
* ``for (int i = C0; i < C1; i += C2)`` without writes to ``i`` in its body gets ``trip_count``
  (``max_trips`` only when the body can ``break``, or the condition is ``i < C1 && ...``);
  ``while`` / ``do`` loops get neither (the ``loopcount`` pass counts them when it can).
* ``c ? a : b`` is a select, unless an arm contains a loop (a call to a march): then an If.
* A float ``const`` is its initialiser, lowered like any other expression (once, at the top), so
  the passes fold it with the run-time meaning at the program's precision; only int and bool
  ``const`` values come folded from the type checker.

    >>> from smcheck.frontend.load import compile_source
    >>> fe = compile_source("void main() { gl_FragColor = vec4(0.5); }", "a.frag")
    >>> print(ir.format_program(lower_program(fe.unit, "a.frag"), stable=True))
    store local=$gl_FragColor.1, (0.5, 0.5, 0.5, 0.5)
    %2:4 = load local=$gl_FragColor.1
    output target=color0, %2

The lowering is one class, :class:`_Lowerer`, composed of one mixin per kind of construct:

================  ===============================================================================
``builder``       state, value and place trees, emission, spans, locals, the driver
``storage``       declarations' storage, uniforms, varyings, outputs, loads / stores, l-values
``statements``    blocks, local declarations, ``if``, ``switch``, jumps, ``return``, ``discard``
``loops``         ``for`` / ``while`` / ``do`` and their trip counts
``inlining``      user functions, inlined at each call
``expressions``   names, indexing, operators, comparisons, assignments, selects
``calls``         constructors and the expansion of every GLSL built-in into D3D9 ops
``constants``     what a ``const`` reads; constant values computed by lowering and folding
================  ===============================================================================

Mixins rather than free functions taking the builder (mypyc's irbuild style): lowering is one
recursive walk whose constructs call each other constantly (a statement lowers expressions, a
call inlines statements), so methods keep those calls as plain ``self.rvalue(e)`` and no module
imports another to recurse into it.  The methods one mixin calls on another are declared in
:class:`~.builder.Builder`; the built-in expansions stay free functions in a table, as before.
"""

from __future__ import annotations

from typing import Any

from smcheck.frontend import glsl_ast as A
from smcheck.ir import nodes as ir
from smcheck.ir.lower.calls import CallLowering
from smcheck.ir.lower.constants import ConstantLowering, evaluate
from smcheck.ir.lower.expressions import ExpressionLowering
from smcheck.ir.lower.inlining import InliningLowering
from smcheck.ir.lower.loops import LoopLowering
from smcheck.ir.lower.statements import StatementLowering
from smcheck.ir.lower.storage import StorageLowering

__all__ = ["evaluate_constant", "lower_program"]


class _Lowerer(StorageLowering, StatementLowering, LoopLowering, InliningLowering, ExpressionLowering,
               CallLowering, ConstantLowering):
    """The whole lowering: every construct's rules over one :class:`~.builder.Builder` state."""


def lower_program(unit: A.TranslationUnit, filename: str = "<none>") -> ir.Program:
    """Lower a typed translation unit; user errors raise :class:`SmcheckError` (located)."""
    return _Lowerer(unit, filename).run()


def evaluate_constant(expr: A.Expr, precision: str = "fp32") -> Any:
    """The value of a typed constant expression as a program computes it: lowered, then folded by
    the IR constant folder at ``precision`` ('fp32' or 'fp64'); None when it is not constant.

    A scalar gives a float, a vector or matrix a flat column-major tuple, an array or struct a
    tuple of its elements' or fields' values (the type checker's use: the float parts of an int
    constant expression, ``int(2.5 * PI)``).
    """
    return evaluate(_Lowerer, expr, precision)
