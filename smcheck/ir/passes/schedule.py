"""Texture-first scheduling for ps_2_x: texture fetches move up, with the code their coordinates need.

ps_2_x code is one straight block after unrolling and if-conversion.  fxc schedules that block the
way SM2 hardware runs it, in texture phases: every fetch is issued as soon as its coordinate can be
computed, so the fetches of an unrolled march sit together at the top and their results are all
live at once (ps20/steep_parallax_fallback: nine ``texld`` in a row, 11 temps).  That decides the
12-temp limit, so the IR is put in the same order before registers are counted::

    %c1 = add %uv, -%d          %c1 = add %uv, -%d
    %t1 = texld %c1             %t1 = texld %c1
    %h1 = cmp %t1.w, 0, 1   ->  %c2 = add %c1, -%d
    %c2 = add %c1, -%d          %t2 = texld %c2
    %t2 = texld %c2             %h1 = cmp %t1.w, 0, 1
    %h2 = cmp %t2.w, 0, %h1     %h2 = cmp %t2.w, 0, %h1

fxc does not hoist past the register file: in the fallback it keeps the last two march fetches
in place, at 11 temps.  So fetches are taken in program order while the block still fits in
``limit - 1`` temps (``HOIST_RESERVE``); the first that does not fit, and every later one, stays where
it was.  Only pure instructions move, and only after their operands, so the block computes the
same values.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Inst, Value
from smcheck.ir.ops import OPS, TEXTURE_OPS
from smcheck.ir.passes.util import PassContext

NAME = "schedule"
HOIST_RESERVE = 1  # fxc stops hoisting one register short of the profile's temp limit (measured)


def run(program: ir.Program, ctx: PassContext) -> bool:
    if ctx.flow_control:
        return False
    block = program.body
    if not all(isinstance(item, Inst) for item in block.items):
        return False
    from smcheck.d3d9.regalloc import StraightLineTemps

    limit = _temp_limit(ctx.profile) - HOIST_RESERVE
    items = outputs_early(block.items)
    temps = StraightLineTemps(items, texture_write_full=True)  # allocate()'s count, per trial order
    order = texture_first_order(items, lambda items: temps.registers(outputs_early(items)) <= limit)
    order = outputs_early(order)
    if order == block.items:
        return False
    block.items = order
    return True


def texture_first_order(items: list[Inst], fits) -> list[Inst]:
    """``items`` reordered: the hoisted fetches' operand code, then those fetches, then the rest.

    Fetches are hoisted in program order while ``fits(candidate_items)`` accepts the result;
    the first one that does not fit ends the hoisting.  Within each group the original order is
    kept, so every instruction still follows the producers of its operands.
    """
    producers = {inst.result: inst for inst in items if inst.result is not None}
    position = {id(inst): i for i, inst in enumerate(items)}
    fetches: list[Inst] = []
    operands: dict[int, Inst] = {}
    best = items
    for inst in items:
        if inst.op not in TEXTURE_OPS:
            continue
        closure = _operand_closure(inst, producers)
        if closure is None:
            continue
        trial_operands = {**operands, **{id(i): i for i in closure if i is not inst}}
        candidate = _arrange(items, position, list(trial_operands.values()), fetches + [inst])
        if not fits(candidate):
            break
        fetches.append(inst)
        operands, best = trial_operands, candidate
    return best


def _arrange(items: list[Inst], position: dict[int, int], operands: list[Inst], fetches: list[Inst]) -> list[Inst]:
    """The moved instructions phase by phase, then the rest.

    A fetch's phase is its dependent-read order (0 for one whose coordinate needs no texel).
    The code a fetch needs runs in the latest phase that is still early enough for its readers,
    so a 0th-order fetch goes first and a 1st-order coordinate is computed after it, as fxc
    orders ps20/parallax_offset_limit.
    """
    moved = sorted({id(i): i for i in operands + fetches}.values(), key=lambda i: position[id(i)])
    by_result = {id(i.result): i for i in moved if i.result is not None}
    phase: dict[int, int] = {}
    for inst in moved:  # fetches: as early as their texel operands allow
        producers = [by_result[id(a.ref)] for a in inst.args if id(a.ref) in by_result]
        phase[id(inst)] = max((phase[id(p)] + (p.op in TEXTURE_OPS) for p in producers), default=0)
    readers: dict[int, list[Inst]] = {}
    for inst in moved:
        for a in inst.args:
            if id(a.ref) in by_result:
                readers.setdefault(id(by_result[id(a.ref)]), []).append(inst)
    for inst in reversed(moved):  # everything else: as late as its readers allow
        if inst.op not in TEXTURE_OPS and readers.get(id(inst)):
            phase[id(inst)] = min(phase[id(r)] for r in readers[id(inst)])
    head = sorted(moved, key=lambda i: (phase[id(i)], i.op in TEXTURE_OPS, position[id(i)]))
    moved_ids = {id(m) for m in moved}
    return head + [i for i in items if id(i) not in moved_ids]


def outputs_early(items: list[Inst]) -> list[Inst]:
    """Each ``output`` of an instruction's result moved up to just after that instruction.

    fxc writes ``mov oC0, r0`` as soon as ``r0`` is final, which frees the register (listing
    v330_mrt_deferred: the colour texel goes out before the normal is computed).
    """
    producers = {id(inst.result): inst for inst in items if inst.result is not None}
    early: dict[int, list[Inst]] = {}
    rest = []
    for inst in items:
        source = producers.get(id(inst.args[0].ref)) if inst.op == "output" else None
        if source is not None and OPS[source.op].budget in ("alu", "tex"):
            early.setdefault(id(source), []).append(inst)
        else:
            rest.append(inst)
    out = []
    for inst in rest:
        out.append(inst)
        out.extend(early.get(id(inst), ()))
    return out


def _operand_closure(inst: Inst, producers: dict[Value, Inst]) -> list[Inst] | None:
    """``inst`` and every instruction its sources depend on; None if any of them may not move."""
    seen: dict[int, Inst] = {}
    stack = [inst]
    while stack:
        cur = stack.pop()
        if id(cur) in seen:
            continue
        if not OPS[cur.op].pure or cur.op == "load":  # loads are ordered by the stores they follow
            return None
        seen[id(cur)] = cur
        stack.extend(producers[a.ref] for a in cur.args if isinstance(a.ref, Value) and a.ref in producers)
    return list(seen.values())


def _temp_limit(profile: str) -> int:
    from smcheck.d3d9.profiles import get_profile

    return get_profile(profile).limits.temps
