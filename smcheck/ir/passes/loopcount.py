"""Counted loops: the trip count of a loop whose exits test an integer counter, in fxc's ``rep`` form.

The lowering counts ``for (int i = C0; i < C1; i += C2)`` from the source.  After inlining and
folding the IR can count more, as fxc does:

* ``int i = 0; while (i < 6) { ...; i++; }`` and ``do { ...; i++; } while (i < 6)`` (fxc: ``rep``
  in ps_3_0, unrolled in ps_2_0, where the lowering's loop without a count was refused, X3511);
* a bound that is a constant argument of an inlined function (``for (...; i < n; ...)``);
* an extra exit on the counter (``for (int i = 0; i < 32; i++) { if (i >= n) break; ... }`` with
  ``n`` = 4: fxc writes ``rep 4`` and drops the test).

A counter is a scalar local stored once in the loop, ``i = i + C`` at the top level of the body or
the continuing block, with an integer literal stored into it just before the loop and an integer
step.  Its exits are the top-level ``if (i <op> C) break`` of the loop.  The pass runs the counter
through the exits (as the folder computes the compares) until one fires, and then writes the loop
in the form the lowering gives a counted ``for`` (the cost model's ``rep`` pattern)::

    store $i, 0.0                              store $i, 0.0
    loop {                                     loop trips=6 max=6 {
      ... body ...                               %l = load $i ; %c = sge %l, 6.0 ; if %c { break }
      %a = add %i, 1.0 ; store $i, %a   ->       ... body ...
    } continuing {                             } continuing {
      %j = load $i ; %c = sge %j, 6.0            %j = load $i ; %a = add %j, 1.0 ; store $i, %a
      if %c { break }                          }
    }

The rewrite keeps the meaning: every exit on the counter is replaced by one test at the head that
fires on the same trip.  It is made only when the firing exit comes before any effect of its trip
(the trip does nothing) or after all of them (the trip is complete); otherwise, and whenever the
body writes the counter elsewhere or a ``continue`` could skip a step in the body, the loop keeps
its code and only gets ``max_trips``.  ``trip_count`` is set when the loop has no other way out.
"""

from __future__ import annotations

from dataclasses import dataclass

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import (
    Block,
    Break,
    Continue,
    If,
    Inst,
    Local,
    Loop,
    Return,
    Src,
    Value,
)
from smcheck.ir.ops import COMPARE_OPS, OPS
from smcheck.ir.passes.fold import evaluate_const
from smcheck.ir.passes.util import PassContext, const_src, const_values

NAME = "loopcount"
MAX_TRIPS = 4096  # a counter that runs longer is not counted (fxc unrolls at most 1024, rep runs 255)


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = False
    for block in list(ir.blocks(program.body)):
        for n, item in enumerate(block.items):
            if isinstance(item, Loop):
                changed |= _count(item, block.items[:n], ctx)
    return changed


@dataclass
class _Exit:
    """A top-level ``if (compare(i, C)) break`` of the loop, ``after_step`` when it reads i + step."""

    node: If
    compare: Inst
    counter_first: bool  # the counter is the compare's first source
    bound: Src
    after_step: bool


@dataclass
class _Counter:
    local: Local
    start: float
    step: float
    store: Inst  # i = i + step
    where: Block  # body or continuing


def _count(loop: Loop, before: list, ctx: PassContext) -> bool:
    for counter in _counters(loop, before):
        exits = _exits(loop, counter)
        if not exits:
            continue
        fired = _first_exit(counter, exits, ctx)
        if fired is None:
            continue
        trip, exit_ = fired
        return _apply(loop, counter, exits, exit_, trip)
    return False


# ---------------------------------------------------------------- finding the counter
def _counters(loop: Loop, before: list):
    stores: dict[Local, list[Inst]] = {}
    for b in (loop.body, loop.continuing):
        for inst in ir.instructions(b):
            local = inst.attrs.get("local")
            if inst.op == "store" and isinstance(local, Local):
                stores.setdefault(local, []).append(inst)
    defs = {i.result: i for b in (loop.body, loop.continuing) for i in b.items
            if isinstance(i, Inst) and i.result is not None}
    for local, found in stores.items():
        if len(found) != 1 or local.width != 1 or local.array is not None:
            continue
        where = next((b for b in (loop.body, loop.continuing) if found[0] in b.items), None)
        step = _step(found[0], local, defs)
        start = _entry_value(before, local)
        if where is not None and step is not None and start is not None:
            yield _Counter(local, start, step, found[0], where)


def _step(store: Inst, local: Local, defs: dict[Value, Inst]) -> float | None:
    """C of ``store $i, (add (load $i), C)`` with C a non-zero integer."""
    add = defs.get(store.args[0].ref) if len(store.args) == 1 else None
    if add is None or add.op != "add" or add.sat or store.args[0].swizzle not in (None, (0,)):
        return None
    for ours, other in ((0, 1), (1, 0)):
        load = defs.get(add.args[ours].ref)
        value = const_values(add.args[other])
        if load is not None and _loads(load, local) and not add.args[ours].neg and value is not None:
            return value[0] if value[0] != 0 and float(value[0]).is_integer() else None
    return None


def _entry_value(before: list, local: Local) -> float | None:
    """The integer literal stored into ``local`` last before the loop, at the loop's level."""
    for item in reversed(before):
        if isinstance(item, Inst):
            if item.op == "store" and item.attrs.get("local") is local:
                value = const_values(item.args[0]) if len(item.args) == 1 else None
                return value[0] if value is not None and float(value[0]).is_integer() else None
        elif any(i.op == "store" and i.attrs.get("local") is local
                 for b in ir.child_blocks(item) for i in ir.instructions(b)):
            return None
    return None


def _loads(inst: Inst, local: Local) -> bool:
    return inst.op == "load" and inst.attrs.get("local") is local and not inst.args


# ---------------------------------------------------------------- its exits
def _exits(loop: Loop, counter: _Counter) -> list[_Exit]:
    sequence = loop.body.items + loop.continuing.items  # body Values are visible in continuing
    position = {id(item): n for n, item in enumerate(sequence)}
    step_at = position[id(counter.store)]
    defs: dict[Value, Inst] = {}
    exits: list[_Exit] = []
    for item in sequence:
        if isinstance(item, Inst) and item.result is not None:
            defs[item.result] = item
        elif isinstance(item, If) and _is_break(item):
            found = _exit(item, counter, defs, lambda inst: position[id(inst)] > step_at)
            if found is not None:
                exits.append(found)
    return exits


def _exit(node: If, counter: _Counter, defs: dict[Value, Inst], after_step) -> _Exit | None:
    compare = defs.get(node.cond.ref)
    if compare is None or compare.op not in COMPARE_OPS or node.cond.swizzle not in (None, (0,)):
        return None
    step_value = counter.store.args[0].ref
    for ours, other in ((0, 1), (1, 0)):
        src = compare.args[ours]
        if const_values(compare.args[other]) is None or src.neg or src.abs or src.swizzle not in (None, (0,)):
            continue
        if src.ref is step_value:
            return _Exit(node, compare, ours == 0, compare.args[other], True)
        producer = defs.get(src.ref)
        if producer is not None and _loads(producer, counter.local):
            return _Exit(node, compare, ours == 0, compare.args[other], after_step(producer))
    return None


def _is_break(node: If) -> bool:
    return len(node.then.items) == 1 and isinstance(node.then.items[0], Break) and not node.otherwise.items


def _first_exit(counter: _Counter, exits: list[_Exit], ctx: PassContext) -> tuple[int, _Exit] | None:
    """(the trip on which an exit first fires, that exit), trying the exits in program order."""
    precision = ctx.precision or "fp64"
    for trip in range(MAX_TRIPS + 1):
        value = counter.start + trip * counter.step
        for exit_ in exits:
            seen = value + counter.step if exit_.after_step else value
            pair = (const_src([seen]), exit_.bound) if exit_.counter_first else (exit_.bound, const_src([seen]))
            if const_values(evaluate_const(exit_.compare.op, pair, False, 1, precision=precision))[0] != 0:
                return trip, exit_
    return None


# ---------------------------------------------------------------- the rewrite
def _apply(loop: Loop, counter: _Counter, exits: list[_Exit], fired: _Exit, trip: int) -> bool:
    sequence = loop.body.items + loop.continuing.items
    position = sequence.index(fired.node)
    ahead = _effects(sequence[:position], counter, exits)
    behind = _effects(sequence[position + 1:], counter, exits)
    exact = not _leaves_otherwise(loop, exits)
    if ahead and behind:  # the firing trip does part of its work: at most that many trips
        return _bound(loop, trip + 1, exact=False)
    trips = trip + 1 if ahead else trip
    if _is_canonical(loop, counter, exits) or not _canonical_possible(loop, counter):
        return _bound(loop, trips, exact)
    for exit_ in exits:
        (loop.body if exit_.node in loop.body.items else loop.continuing).items.remove(exit_.node)
    _move_step(loop, counter)
    loop.body.items[:0] = _head_test(counter, trips, loop.span)
    loop.trip_count = trips if exact else None
    loop.max_trips = trips
    return True


def _bound(loop: Loop, trips: int, exact: bool) -> bool:
    old = (loop.trip_count, loop.max_trips)
    loop.max_trips = trips if loop.max_trips is None else min(loop.max_trips, trips)
    if exact:
        loop.trip_count = loop.max_trips
    return (loop.trip_count, loop.max_trips) != old


def _effects(items: list, counter: _Counter, exits: list[_Exit]) -> bool:
    """Anything in ``items`` but pure instructions, the counter's step and its exits."""
    skip = {id(e.node) for e in exits} | {id(counter.store)}
    return any(id(i) not in skip and not (isinstance(i, Inst) and OPS[i.op].pure) for i in items)


def _leaves_otherwise(loop: Loop, exits: list[_Exit]) -> bool:
    """A break or return of this loop that is not one of the counter's exits."""
    nodes = {id(e.node) for e in exits}

    def search(block: Block) -> bool:
        for item in block.items:
            if isinstance(item, (Break, Return)) or isinstance(item, If) and id(item) not in nodes and (
                    search(item.then) or search(item.otherwise)):
                return True
        return False
    return search(loop.body) or search(loop.continuing)


def _canonical_possible(loop: Loop, counter: _Counter) -> bool:
    """The step can live in the continuing block: it is there, or it ends the body, no ``continue``
    could skip it and the continuing block holds nothing but exits."""
    if counter.where is loop.continuing:
        return True
    body = loop.body.items
    if any(isinstance(i, Continue) for i in ir.walk(loop.body)):
        return False
    after = body[body.index(counter.store) + 1:]
    if any(not isinstance(i, Inst) or not OPS[i.op].pure or _loads(i, counter.local) for i in after):
        return False
    return all(isinstance(i, Inst) and OPS[i.op].pure or isinstance(i, If) and _is_break(i)
               for i in loop.continuing.items)


def _is_canonical(loop: Loop, counter: _Counter, exits: list[_Exit]) -> bool:
    """The lowering's counted-``for`` shape already: one exit, the body's third item, the step in
    the continuing block."""
    return (len(exits) == 1 and counter.where is loop.continuing and len(loop.body.items) >= 3
            and loop.body.items[2] is exits[0].node and not exits[0].after_step)


def _move_step(loop: Loop, counter: _Counter) -> None:
    """The step as the continuing block's ``load``, ``add``, ``store``."""
    if counter.where is loop.body:
        loop.body.items.remove(counter.store)
    else:
        loop.continuing.items.remove(counter.store)
    load = Inst("load", (), Value(1, counter.local.name), attrs={"local": counter.local}, span=counter.store.span)
    add = Inst("add", (Src(load.result), const_src([counter.step])), Value(1), span=counter.store.span)
    store = Inst("store", (Src(add.result),), attrs=dict(counter.store.attrs), span=counter.store.span)
    loop.continuing.items += [load, add, store]


def _head_test(counter: _Counter, trips: int, span) -> list:
    """``if (i reached its value on trip ``trips``) break``, the compare inverted as the lowering
    writes it: ``sge i, end`` counting up, ``slt i, end + |step| / 2`` counting down."""
    end = counter.start + trips * counter.step
    load = Inst("load", (), Value(1, counter.local.name), attrs={"local": counter.local}, span=span)
    if counter.step > 0:
        compare = Inst("sge", (Src(load.result), const_src([end])), Value(1), span=span)
    else:
        compare = Inst("slt", (Src(load.result), const_src([end - counter.step / 2])), Value(1), span=span)
    return [load, compare, If(Src(compare.result), Block([Break(span)]), Block(), span)]
