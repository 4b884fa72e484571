"""Dead-code elimination: pure instructions nobody reads, stores to locals nobody loads,
code after a Break / Continue / Return in the same block, Ifs left with empty branches, and
loops whose work nobody reads (no output, texkill or return inside, and no local they store is
loaded outside them; the D3D9 loop limits guarantee that a loop ends)::

    %2:1 = dp3 %1, %1              ->   (gone: %2 is never read)
    store local=$t.4, %3           ->   (gone: $t is never loaded)
    if %5 { }                      ->   (gone)
    loop { ... store $vis ... }    ->   (gone: $vis is loaded only inside the loop)
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Break, Continue, If, Inst, Loop, Return
from smcheck.ir.ops import OPS
from smcheck.ir.passes.util import PassContext, use_counts

NAME = "dce"


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = False
    while True:
        loaded: dict = {}  # Local -> how many loads read it
        for inst in ir.instructions(program.body):
            if inst.op == "load":
                loaded[inst.attrs["local"]] = loaded.get(inst.attrs["local"], 0) + 1
        counts = use_counts(program)
        if not _sweep(program.body, counts, loaded):
            break
        changed = True
    used_locals = {inst.attrs["local"] for inst in ir.instructions(program.body) if "local" in inst.attrs}
    if len(used_locals) != len(program.locals):
        program.locals = [l for l in program.locals if l in used_locals]
        changed = True
    return changed


def _sweep(block: Block, counts: dict, loaded: dict) -> bool:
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
            if _unread_loop(item, counts, loaded):
                changed = True
                continue
        items.append(item)
        if isinstance(item, (Break, Continue, Return)):
            break
    if len(items) != len(block.items):
        changed = True
    block.items = items
    return changed


def _has_effect(inst: Inst) -> bool:
    """Visible outside the loop other than through a local (stores are judged by their loads)."""
    return inst.op not in ("store", "load") and not OPS[inst.op].pure


def _unread_loop(loop: Loop, counts: dict, loaded: dict) -> bool:
    """No effect inside, and nothing it computes (values or stored locals) is read after it."""
    inner = [item for b in (loop.body, loop.continuing) for item in ir.walk(b)]
    insts = [i for i in inner if isinstance(i, Inst)]
    if any(isinstance(i, Return) for i in inner) or any(_has_effect(i) for i in insts):
        return False
    stored = {i.attrs["local"] for i in insts if i.op == "store"}
    loads_inside = sum(1 for i in insts if i.op == "load" and i.attrs["local"] in stored)
    if loads_inside != sum(loaded.get(local, 0) for local in stored):
        return False  # a stored local is read after the loop (or before it, by an outer loop)
    uses_inside: dict = {}
    for i in insts:
        for a in i.args:
            uses_inside[a.ref] = uses_inside.get(a.ref, 0) + 1
    for item in inner:
        if isinstance(item, If):
            uses_inside[item.cond.ref] = uses_inside.get(item.cond.ref, 0) + 1
    return all(counts.get(i.result, 0) <= uses_inside.get(i.result, 0) for i in insts if i.result is not None)


def _dead(inst: Inst, counts: dict, loaded: dict) -> bool:
    if inst.op == "store":
        return inst.attrs["local"] not in loaded
    return OPS[inst.op].pure and inst.result is not None and counts.get(inst.result, 0) == 0
