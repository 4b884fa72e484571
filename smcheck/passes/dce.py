"""Dead-code elimination: pure instructions nobody reads, stores to locals nobody loads,
code after a Break / Continue / Return in the same block, and Ifs left with empty branches::

    %2:1 = dp3 %1, %1              ->   (gone: %2 is never read)
    store local=$t.4, %3           ->   (gone: $t is never loaded)
    if %5 { }                      ->   (gone)
"""

from __future__ import annotations

from .. import ir
from ..ir import Block, Break, Continue, If, Inst, Loop, Return
from ..ops import OPS
from .util import PassContext, use_counts

NAME = "dce"


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = False
    while True:
        loaded = {inst.attrs["local"] for inst in ir.instructions(program.body) if inst.op == "load"}
        counts = use_counts(program)
        if not _sweep(program.body, counts, loaded):
            break
        changed = True
    used_locals = {inst.attrs["local"] for inst in ir.instructions(program.body) if "local" in inst.attrs}
    if len(used_locals) != len(program.locals):
        program.locals = [l for l in program.locals if l in used_locals]
        changed = True
    return changed


def _sweep(block: Block, counts: dict, loaded: set) -> bool:
    changed = False
    items: list = []
    for item in block.items:
        if isinstance(item, Inst):
            if _dead(item, counts, loaded):
                changed = True
                continue
        elif isinstance(item, If):
            changed |= _sweep(item.then, counts, loaded) | _sweep(item.otherwise, counts, loaded)
            if not item.then.items and not item.otherwise.items:
                changed = True
                continue
        elif isinstance(item, Loop):
            changed |= _sweep(item.body, counts, loaded) | _sweep(item.continuing, counts, loaded)
        items.append(item)
        if isinstance(item, (Break, Continue, Return)):
            break
    if len(items) != len(block.items):
        changed = True
    block.items = items
    return changed


def _dead(inst: Inst, counts: dict, loaded: set) -> bool:
    if inst.op == "store":
        return inst.attrs["local"] not in loaded
    return OPS[inst.op].pure and inst.result is not None and counts.get(inst.result, 0) == 0
