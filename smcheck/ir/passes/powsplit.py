"""``pow`` the way fxc writes it: short forms for literal exponents and bases, else log / mul / exp.

A literal exponent that fxc knows a short form for becomes that form: 0.5 ``rsq`` + ``rcp``,
-0.5 ``rsq``, -1 ``rcp``, 2, 3, 4, 5, 6, 8 a chain of ``mul`` (x2 = x*x, x4 = x2*x2, ...),
-2, -3, -4 the chain and an ``rcp``: each at most three slots, the cost of the ``pow`` macro.
Measured with d3dcompiler_47 for the exponents 0 to 10, 12, 16, 32, -1 to -6, -8, and 0.25,
0.75, 1.5, 2.5, -0.25: the others stay a ``pow`` (7 would need four muls, -5 three and an
``rcp``); 1 and 2 are the folder's identities, and 0 (fxc: the literal 1) is left alone.  A
literal base b becomes ``exp`` of ``x * log2(b)`` (``exp x`` for b = 2)::

    %2:1 = pow %1, 5.0             ->   %3:1 = mul %1, %1
                                        %4:1 = mul %3, %3
                                        %2:1 = mul %4, %1
    %5:1 = pow 2.0, %1             ->   %5:1 = exp %1

Any other vector ``pow`` becomes ``log``, one ``mul``, ``exp``: ``pow`` costs 3 slots per
component (the scalar macro: log, mul, exp), and for a vector fxc shares the multiply, so a vec3
``pow`` is 3 + 1 + 3 = 7 slots, not 9 (v120_long_alu_chain's gamma)::

    %2:3 = pow %1, 0.4545          ->   %3:3 = log %1
                                        %4:3 = mul %3, 0.4545
                                        %2:3 = exp %4

Same meaning, up to the sign of a negative base (``pow`` is ``|a|^b``, a mul chain keeps the
sign; GLSL leaves pow of a negative base undefined, and fxc writes the chain all the same).
A scalar ``pow`` with neither a literal exponent nor a literal base stays.  A literal computed
from a value the scene fixed does not count: the generic program has a ``pow`` there, and the
folder leaves the pows this pass shortens to it (:func:`has_short_form`), so that the specialised
program computes them as the generic one does.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Inst, Src
from smcheck.ir.passes.util import (
    PassContext,
    blocks,
    const_src,
    const_values,
    new_inst,
    widen,
)

NAME = "powsplit"

# exponent -> fxc's steps: "mul A B" multiplies two earlier results (0 = the base), "rcp" / "rsq"
# take the last result (the base when there is none).  Measured with d3dcompiler_47, ps_2_0.
SHORT_FORMS: dict[float, tuple[str, ...]] = {
    0.5: ("rsq", "rcp"),
    -0.5: ("rsq",),
    -1.0: ("rcp",),
    2.0: ("mul 0 0",),  # the folder's identity already; here for a pow it did not see
    3.0: ("mul 0 0", "mul 1 0"),
    4.0: ("mul 0 0", "mul 1 1"),
    5.0: ("mul 0 0", "mul 1 1", "mul 2 0"),
    6.0: ("mul 0 0", "mul 1 1", "mul 2 1"),
    8.0: ("mul 0 0", "mul 1 1", "mul 2 2"),
    -2.0: ("mul 0 0", "rcp"),
    -3.0: ("mul 0 0", "mul 1 0", "rcp"),
    -4.0: ("mul 0 0", "mul 1 1", "rcp"),
}


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = False
    for block in blocks(program.body):
        items: list = []
        for item in block.items:
            if isinstance(item, Inst) and item.op == "pow":
                rewritten = _rewrite(item)
                if rewritten is not None:
                    items += rewritten
                    changed = True
                    continue
            items.append(item)
        block.items = items
    return changed


def has_short_form(inst: Inst) -> bool:
    """Whether this pass writes ``inst`` (a ``pow``) in a short form: its exponent or its base is
    a literal of the program, so the generic program has that form too."""
    if inst.op != "pow":
        return False
    base, exponent = inst.args
    return _short_form(exponent) is not None or _literal_base(base) is not None


def _rewrite(pow_inst: Inst) -> list[Inst] | None:
    base, exponent = pow_inst.args
    steps = _short_form(exponent)
    if steps is not None:
        return _chain(pow_inst, steps)
    if _literal_base(base) is not None:
        return _exp_of_scaled(pow_inst)
    if pow_inst.result.width > 1:
        return _split(pow_inst)
    return None


def _program_literal(src: Src) -> float | None:
    """The value of a replicated literal written in the program (not computed from the scene)."""
    vals = const_values(src)
    if vals is None or src.ref.scene or len(set(vals)) != 1:
        return None
    return vals[0]


def _short_form(exponent: Src) -> tuple[str, ...] | None:
    value = _program_literal(exponent)
    return None if value is None else SHORT_FORMS.get(value)


def _literal_base(base: Src) -> float | None:
    value = _program_literal(base)
    return value if value is not None and value > 0.0 else None


def _chain(pow_inst: Inst, steps: tuple[str, ...]) -> list[Inst]:
    """fxc's short form of ``pow`` by a literal: the last step takes the pow's place."""
    width = pow_inst.result.width
    results = [widen(pow_inst.args[0], width)]
    out: list[Inst] = []
    for step in steps:
        op, *operands = step.split()
        args = tuple(results[int(k)] for k in operands) if operands else (results[-1],)
        inst = new_inst(op, args, width, span=pow_inst.span)
        inst.partial = pow_inst.partial
        out.append(inst)
        results.append(Src(inst.result))
    last = out[-1]
    pow_inst.op, pow_inst.args = last.op, last.args
    return out[:-1] + [pow_inst]


def _exp_of_scaled(pow_inst: Inst) -> list[Inst]:
    """``pow(b, x)`` = ``exp(x * log2 b)``; the next cleanup folds ``log b`` (at the program's
    precision, as it folds a ``log2`` the shader writes)."""
    base, exponent = pow_inst.args
    width, value = pow_inst.result.width, _literal_base(base)
    if value == 2.0:
        pow_inst.op, pow_inst.args = "exp", (widen(exponent, width),)
        return [pow_inst]
    log2_base = new_inst("log", (const_src([value]),), 1, span=pow_inst.span)
    scaled = new_inst("mul", (widen(exponent, width), widen(Src(log2_base.result), width)), width,
                      span=pow_inst.span)
    scaled.partial = pow_inst.partial
    pow_inst.op, pow_inst.args = "exp", (Src(scaled.result),)
    return [log2_base, scaled, pow_inst]


def _split(pow_inst: Inst) -> list[Inst]:
    base, exponent = pow_inst.args
    width = pow_inst.result.width
    log = new_inst("log", (widen(base, width),), width, span=pow_inst.span)
    scaled = new_inst("mul", (Src(log.result), widen(exponent, width)), width, span=pow_inst.span)
    pow_inst.op, pow_inst.args = "exp", (Src(scaled.result),)
    return [log, scaled, pow_inst]
