"""Full loop unrolling for the profiles without flow control (ps_2_0, ps_2_a, ps_2_b).

In ps_3_0 only short loops (at most ``PS30_UNROLL_TRIPS`` iterations) that index a local array
with the counter are unrolled.  Temps ``r#`` have no relative addressing in D3D9; fxc unrolls the
2-trip Gaussian kernel of ``v120_const_arrays_kernel`` but keeps the 7-trip loop of
``v330_pom_soft_shadow`` as ``rep`` and reads its array through a compare/select chain (which
the cost model charges).

A loop with a known trip count (or a known bound, ``max_trips``) is replaced by that many copies of
its body and continuing block, each with fresh Values.  A loop whose count cannot be known is a
located error, worded as Microsoft's compiler words it (X3511).

``break`` and ``continue`` become predication: a local ``active`` (cleared by break) and ``go``
(this iteration still running) guard every statement with an effect (stores, texkill, nested
Ifs), so the following if-conversion turns them into selects.  Pure instructions stay unguarded:
the profile computes them anyway, and their Values stay visible to the rest of the body::

    loop max=2 {                          store $active, 1.0
      if %c { break }            ->       %a = load $active ; store $go, %a
      %x = add ...                        %g = load $go ; if %g { if %c { store $active, 0.0 ; store $go, 0.0 } }
      store $h, %x                        %x = add ...
    }                                     %g2 = load $go ; if %g2 { store $h, %x }
                                          ... (second copy)
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError
from smcheck.ir.nodes import Block, Break, Continue, If, Inst, Local, Loop, Return, Src
from smcheck.ir.ops import OPS
from smcheck.ir.passes.util import PassContext, child_blocks, clone_block, const_src, const_values, contains

NAME = "unroll"
PS30_UNROLL_TRIPS = 3  # measured: 2 trips unrolled by fxc, 4, 7 and 11 kept as rep
MAX_UNROLL = 1024  # iterations; beyond this fxc gives up as well
X3511 = "unable to unroll loop, loop does not appear to terminate in a timely manner"


def run(program: ir.Program, ctx: PassContext) -> bool:
    wanted = indexes_local_array if ctx.flow_control else (lambda loop: True)
    return _unroll_block(program.body, program, wanted)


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
    if not contains(loop.body, (Break, Continue, Return)):
        items: list = []
        for _ in range(count):
            items += clone_block(loop.body, {}).items + clone_block(loop.continuing, {}).items
        return items
    return _unroll_masked(loop, count, program)


def _unroll_masked(loop: Loop, count: int, program: ir.Program) -> list:
    active = Local("active", 1)
    go = Local("go", 1)
    program.locals += [active, go]
    flags = _Flags(active, go, loop.span)
    items: list = [flags.store(active, 1.0)]
    for _ in range(count):
        a = flags.load(active)
        items += [a, Inst("store", (Src(a.result),), attrs={"local": go}, span=loop.span)]
        items += flags.guard_each(clone_block(loop.body, {}).items)
        if loop.continuing.items:
            a2 = flags.load(active)
            items += [a2, If(Src(a2.result), clone_block(loop.continuing, {}), span=loop.span)]
    return items


class _Flags:
    def __init__(self, active: Local, go: Local, span):
        self.active, self.go, self.span = active, go, span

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
