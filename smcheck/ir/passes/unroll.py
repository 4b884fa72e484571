"""Full loop unrolling: every loop in the profiles without flow control (ps_2_0, ps_2_a, ps_2_b).

In ps_3_0 the loops fxc unrolls (:func:`~smcheck.ir.passes.flowrules.unrolls`: a loop that runs
once, an arithmetic loop, a loop that takes a gradient and can leave early, where fxc must
unroll, X3553), and short loops (at most ``PS30_UNROLL_TRIPS`` iterations) that index a local
array with the counter.  Temps ``r#`` have no relative addressing in D3D9; fxc unrolls the 2-trip
Gaussian kernel of ``v120_const_arrays_kernel`` but keeps the 7-trip loop of
``v330_pom_soft_shadow`` as ``rep`` and reads its array through a compare/select chain (which
the cost model charges).  A loop fxc must unroll but cannot count is refused as fxc refuses it.

A loop with a known trip count (or a known bound, ``max_trips``) is replaced by that many copies of
its body and continuing block, each with fresh Values.  A loop whose count cannot be known, or
whose copies (nested loops' included) would exceed ``MAX_UNROLLED_SIZE`` items, is a located error,
worded as Microsoft's compiler words it (X3511).

``break`` and ``continue`` become predication: a local ``active`` (cleared by break) and ``go``
(this iteration still running) guard every statement with an effect (stores, texkill, nested
Ifs), so the following if-conversion turns them into selects.  Pure instructions stay unguarded:
the profile computes them anyway, and their Values stay visible to the rest of the body.  The
continuing block runs unguarded when the locals it writes are read nowhere after the loop (the
``for`` counter): after a break no guarded work reads them, so each copy keeps its counter a
constant, as fxc's unrolled copies do (a ``return`` in a counted march must not make the
coordinates of the later copies depend on earlier fetches)::

    loop max=2 {                          store $active, 1.0
      if %c { break }            ->       %a = load $active ; store $go, %a
      %x = add ...                        %g = load $go ; if %g { if %c { store $active, 0.0 ; store $go, 0.0 } }
      store $h, %x                        %x = add ...
    }                                     %g2 = load $go ; if %g2 { store $h, %x }
                                          ... (second copy)
"""

from __future__ import annotations

from smcheck.diagnostics import SmcheckError
from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Break, Continue, If, Inst, Local, Loop, Return, Src
from smcheck.ir.ops import OPS
from smcheck.ir.passes import flowrules
from smcheck.ir.passes.util import (
    PassContext,
    child_blocks,
    clone_block,
    const_src,
    const_values,
    contains,
)

NAME = "unroll"
PS30_UNROLL_TRIPS = 3  # measured: 2 trips unrolled by fxc, 4, 7 and 11 kept as rep
MAX_UNROLL = 1024  # iterations; beyond this fxc gives up as well
#: IR items one unrolled loop may become, nested loops' copies included: 32 times the largest
#: profile's 512 instruction slots.  Per-loop trip limits alone let ``for (i < 64) for (j < 64)``
#: grow to 4096 copies, which the later passes take minutes over; fxc gives up on those too.
MAX_UNROLLED_SIZE = 16384
X3511 = "unable to unroll loop, loop does not appear to terminate in a timely manner"


def run(program: ir.Program, ctx: PassContext) -> bool:
    wanted = fxc_unrolls if ctx.flow_control else (lambda loop: True)
    return _unroll_block(program.body, program, wanted)


def fxc_unrolls(loop: Loop) -> bool:
    """The ps_3_0 choice: fxc's (``flowrules``), or a short loop that indexes a local array."""
    if flowrules.trip_bound(loop) is None and flowrules.must_unroll(loop):
        raise SmcheckError.at(loop.span, f"{X3511} (gradient instructions in a loop that can break must be "
                              "unrolled, X3553)", code="X3511")
    return flowrules.unrolls(loop) or indexes_local_array(loop)


def indexes_local_array(loop: Loop) -> bool:
    """True if ``loop`` is short and loads or stores a local at a non-constant index."""
    trips = loop.trip_count if loop.trip_count is not None else loop.max_trips
    if trips is None or trips > PS30_UNROLL_TRIPS:
        return False
    for item in ir.walk(loop.body):
        if isinstance(item, Inst) and item.op in ("load", "store") and isinstance(item.attrs.get("local"), Local):
            index = item.args[-1] if (item.op == "load" and item.args) or len(item.args) > 1 else None
            if index is not None and const_values(index) is None:
                return True
    return False


def _unroll_block(block: Block, program: ir.Program, wanted) -> bool:
    changed = False
    items: list = []
    for item in block.items:
        for child in child_blocks(item):  # innermost loops first
            changed |= _unroll_block(child, program, wanted)
        if isinstance(item, Loop) and wanted(item):
            items += unroll(item, program)
            changed = True
            continue
        items.append(item)
    block.items = items
    return changed


def unroll(loop: Loop, program: ir.Program) -> list:
    count = loop.trip_count if loop.trip_count is not None else loop.max_trips
    if count is None:
        raise SmcheckError.at(loop.span, X3511, code="X3511")
    if count > MAX_UNROLL:
        raise SmcheckError.at(loop.span, f"{X3511} ({count} iterations)", code="X3511")
    size = count * (_size(loop.body) + _size(loop.continuing))
    if size > MAX_UNROLLED_SIZE:
        raise SmcheckError.at(loop.span, f"{X3511} ({count} iterations of a body that unrolls to {size} "
                              f"instructions in all, more than {MAX_UNROLLED_SIZE})", code="X3511")
    if not contains(loop.body, (Break, Continue, Return)) and not contains(loop.continuing, (Break,), into_loops=False):
        items: list = []
        for _ in range(count):
            items += clone_block(loop.body, {}).items + clone_block(loop.continuing, {}).items
        return items
    return _unroll_masked(loop, count, program)


def _size(block: Block) -> int:
    """The IR items in ``block``, nested blocks included (inner loops are already unrolled)."""
    return sum(1 for _ in ir.walk(block))


def _unroll_masked(loop: Loop, count: int, program: ir.Program) -> list:
    active = Local("active", 1)
    go = Local("go", 1)
    program.locals += [active, go]
    flags = _Flags(active, go, loop, continues=contains(loop.body, (Continue,)))
    items: list = [flags.store(active, 1.0)]
    free_step = _private_step(loop, program)
    for _ in range(count):
        a = flags.load(active)
        items += [a, Inst("store", (Src(a.result),), attrs={"local": go}, span=loop.span)]
        items += flags.guard_each(clone_block(loop.body, {}).items)
        if free_step:
            items += clone_block(loop.continuing, {}).items
        elif loop.continuing.items:
            a2 = flags.load(active)
            step = flags.mask(clone_block(loop.continuing, {}).items)  # a do-while's test breaks here
            items += [a2, If(Src(a2.result), Block(step), span=loop.span)]
    return items


def _plain_break(node: If) -> bool:
    return len(node.then.items) == 1 and isinstance(node.then.items[0], Break) and not node.otherwise.items


def _private_step(loop: Loop, program: ir.Program) -> bool:
    """The continuing block has no effect but stores to locals nobody reads after the loop."""
    inside = {id(i) for b in (loop.body, loop.continuing) for i in ir.instructions(b)}
    steps = list(ir.walk(loop.continuing))
    if not all(isinstance(i, Inst) and (OPS[i.op].pure or i.op == "store") for i in steps):
        return False
    written = {i.attrs["local"] for i in steps if i.op == "store"}
    return not any(i.op == "load" and i.attrs.get("local") in written and id(i) not in inside
                   for i in ir.instructions(program.body))


class _Flags:
    def __init__(self, active: Local, go: Local, loop: Loop, continues: bool):
        self.active, self.go, self.span, self.loop = active, go, loop.span, loop
        self.continues = continues  # without a continue, go and active are equal all through a trip

    def own_condition(self, node: If) -> bool:
        """``node`` is the loop's own condition, ``if (!cond) break`` (its Break carries the loop
        statement's span), in a loop without ``continue``: it needs no guard, because clearing
        flags that are clear already changes nothing.  fxc's unrolled code pays one select for a
        ``for`` / ``while`` condition (v330 ``i < 16 && lit > 0.0``: one ``cmp`` a trip) but two
        for an ``if (c) break;`` in the body (the break's select, then the trip's), as the
        guarded form here does."""
        return (_plain_break(node) and not self.continues and node.then.items[0].span is not None
                and node.then.items[0].span == self.loop.span)

    def load(self, local: Local) -> Inst:
        return Inst("load", (), ir.Value(1, local.name), attrs={"local": local}, span=self.span)

    def store(self, local: Local, value: float) -> Inst:
        return Inst("store", (const_src([value]),), attrs={"local": local}, span=self.span)

    def guard_each(self, items: list) -> list:
        """Top-level body items: pure instructions stay (their Values must stay visible to the
        rest of the body); everything with an effect runs under ``if go``."""
        out: list = []
        for item in items:
            if isinstance(item, Inst) and OPS[item.op].pure:
                out.append(item)
                continue
            if isinstance(item, If) and self.own_condition(item):
                out += self.mask([item])  # clearing flags that are clear already changes nothing
                continue
            g = self.load(self.go)
            out += [g, If(Src(g.result), Block(self.mask([item])), span=self.span)]
            if isinstance(item, (Break, Continue, Return)):
                break
        return out

    def mask(self, items: list) -> list:
        out: list = []
        for index, item in enumerate(items):
            if isinstance(item, (Break, Return)):
                return out + [self.store(self.active, 0.0), self.store(self.go, 0.0)]
            if isinstance(item, Continue):
                return out + [self.store(self.go, 0.0)]
            if isinstance(item, If):
                leaves = contains(item.then, (Break, Continue, Return)) or contains(
                    item.otherwise, (Break, Continue, Return))
                out.append(If(item.cond, Block(self.mask(item.then.items)),
                              Block(self.mask(item.otherwise.items)), item.span))
                rest = items[index + 1:]
                if leaves and rest:
                    g = self.load(self.go)
                    return out + [g, If(Src(g.result), Block(self.mask(rest)), span=self.span)]
                continue
            out.append(item)
        return out
