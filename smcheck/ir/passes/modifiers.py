"""Result and source modifiers: clamps become ``_sat``, ``abs`` becomes the free ``_abs`` (ps_3_0).

``min(max(x, 0), 1)`` and ``max(min(x, 1), 0)`` are ``mov_sat x``; a ``mov_sat`` of a value read
once, produced in the same block by an op that may saturate, moves the ``_sat`` onto that op::

    %2:1 = dp3 %1, %0              ->   %2:1 = dp3_sat %1, %0
    %3:1 = max %2, 0.0             ->   (gone)
    %4:1 = min %3, 1.0             ->   (uses of %4 read %2)

Where the profile has the _abs source modifier, ``%5 = abs %x`` is dropped and its readers read
``|%x|``.  (Negation needs no pass: the lowering writes it as a source modifier already.)
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Inst, Src, Value
from smcheck.ir.ops import OPS
from smcheck.ir.passes import dce
from smcheck.ir.passes.util import PassContext, blocks, definitions, is_const, substitute, use_counts

NAME = "modifiers"


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = _clamps_to_sat(program)
    if changed:
        dce.run(program, ctx)  # the max / min left behind would still count as readers
    changed |= _sat_into_producer(program)
    if ctx.abs_modifier:
        changed |= _abs_to_modifier(program)
    return changed


def _clamps_to_sat(program: ir.Program) -> bool:
    defs = definitions(program)
    changed = False
    for outer in ir.instructions(program.body):
        pair = {"min": ("max", 1.0, 0.0), "max": ("min", 0.0, 1.0)}.get(outer.op)
        if pair is None or outer.sat:
            continue
        inner_op, outer_bound, inner_bound = pair
        for pos in (0, 1):
            use, bound = outer.args[pos], outer.args[1 - pos]
            inner = defs.get(use.ref) if isinstance(use.ref, Value) else None
            if (inner is None or inner.op != inner_op or not is_const(bound, outer_bound)
                    or use.swizzle is not None or use.neg or use.abs or inner.sat):
                continue
            for ipos in (0, 1):
                if is_const(inner.args[1 - ipos], inner_bound):
                    outer.op, outer.args, outer.sat = "mov", (inner.args[ipos],), True
                    changed = True
                    break
            if outer.op == "mov":
                break
    return changed


def _sat_into_producer(program: ir.Program) -> bool:
    counts = use_counts(program)
    mapping: dict[Value, Src] = {}
    for block in blocks(program.body):
        local_defs = {i.result: i for i in block.items if isinstance(i, Inst) and i.result is not None}
        for inst in block.items:
            if not (isinstance(inst, Inst) and inst.op == "mov" and inst.sat):
                continue
            src = inst.args[0]
            producer = local_defs.get(src.ref) if isinstance(src.ref, Value) else None
            if (producer is None or src.swizzle is not None or src.neg or src.abs
                    or not OPS[producer.op].can_saturate or OPS[producer.op].budget != "alu"):
                continue
            if producer.sat:
                mapping[inst.result] = src
            elif counts.get(producer.result, 0) == 1:
                producer.sat = True
                mapping[inst.result] = src
    return substitute(program, mapping)


def _abs_to_modifier(program: ir.Program) -> bool:
    mapping = {
        inst.result: Src(inst.args[0].ref, inst.args[0].swizzle, False, True)  # |-x| = |x|
        for inst in ir.instructions(program.body)
        if inst.op == "abs" and not inst.sat and not isinstance(inst.args[0].ref, ir.Const)
    }
    return substitute(program, mapping)
