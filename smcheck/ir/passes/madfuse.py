"""Multiply-add fusion: a ``mul`` read only by ``add``s in the same block becomes one ``mad`` each::

    %3:3 = mul %1, %2              ->   (gone)
    %4:3 = add %3, %0              ->   %4:3 = mad %1, %2, %0

``(x + c1) * c2`` stays an ``add`` and a ``mul``: fxc never rewrites it as ``mad x, c2, c1*c2``
(smoothstep's ``add`` + ``mul_sat`` in every listing of tests/golden/refcompile), and the counts
follow fxc.  :func:`fuse_scaled_offset` keeps that rewrite for callers that want it.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Inst, Src, Value
from smcheck.ir.passes.fold import evaluate_const
from smcheck.ir.passes.util import PassContext, blocks, compose, const_values, use_counts, widen

NAME = "madfuse"


def run(program: ir.Program, ctx: PassContext) -> bool:
    counts = use_counts(program)
    changed = False
    for block in blocks(program.body):
        local_defs = {i.result: i for i in block.items if isinstance(i, Inst) and i.result is not None}
        for inst in block.items:
            if isinstance(inst, Inst) and inst.op == "add":
                changed |= _fuse_add(inst, local_defs, counts)
        changed |= _fuse_shared_muls(block, counts)
    return changed


def _fuse_shared_muls(block: ir.Block, counts) -> bool:
    """A ``mul`` whose every reader is an ``add`` of this block goes into each of them, as fxc
    does (v120_long_alu_chain: ``0.3 * x`` feeds two adds; the listing has two ``mad``)::

        %3 = mul %1, 0.3 ; %4 = add %3, 0.05 ; %5 = add %3, 0.5
        ->  %4 = mad %1, 0.3, 0.05 ; %5 = mad %1, 0.3, 0.5
    """
    insts = [i for i in block.items if isinstance(i, Inst)]
    readers: dict[Value, list[Inst]] = {}
    for inst in insts:
        for a in inst.args:
            if isinstance(a.ref, Value):
                readers.setdefault(a.ref, []).append(inst)
    changed = False
    for mul in insts:
        if mul.op != "mul" or mul.sat or mul.result is None or counts.get(mul.result, 0) < 2:
            continue
        users = readers.get(mul.result, [])
        if len(users) != counts[mul.result] or len(set(map(id, users))) != len(users) \
                or any(u.op != "add" or any(a.ref is mul.result and a.abs for a in u.args) for u in users):
            continue  # read outside this block, twice by one add, or by something else
        for add in users:
            single = {mul.result: mul}
            counts[mul.result] = 1
            _fuse_add(add, single, counts)
        counts[mul.result] = 0
        changed = True
    return changed


def _single_use_def(src, local_defs, counts, op: str) -> Inst | None:
    if not isinstance(src.ref, Value) or src.abs:
        return None
    inst = local_defs.get(src.ref)
    if inst is None or inst.op != op or inst.sat or counts.get(inst.result, 0) != 1:
        return None
    return inst


def _fuse_add(add: Inst, local_defs, counts) -> bool:
    for pos in (0, 1):
        use, other = add.args[pos], add.args[1 - pos]
        mul = _single_use_def(use, local_defs, counts, "mul")
        if mul is None:
            continue
        width = mul.result.width
        a = compose(use, widen(mul.args[0], width))  # carries the use's negation
        b = compose(Src(use.ref, use.swizzle), widen(mul.args[1], width))
        add.op, add.args = "mad", (a, b, other)
        counts[mul.result] = 0
        return True
    return False


def fuse_scaled_offset(mul: Inst, local_defs, counts) -> bool:
    """``mul (add x, c1), c2`` -> ``mad x, c2, c1*c2`` (not run by the pipeline, see above)."""
    for pos in (0, 1):
        use, scale = mul.args[pos], mul.args[1 - pos]
        add = _single_use_def(use, local_defs, counts, "add")
        if add is None or use.neg or const_values(scale) is None:
            continue
        consts = [i for i in (0, 1) if const_values(add.args[i]) is not None]
        if not consts:
            continue
        width = mul.result.width
        x = compose(use, widen(add.args[1 - consts[0]], add.result.width))
        offset = compose(use, widen(add.args[consts[0]], add.result.width))
        product = evaluate_const("mul", (widen(offset, width), widen(scale, width)), False, width)
        mul.op, mul.args = "mad", (x, scale, product)
        counts[add.result] = 0
        return True
    return False
