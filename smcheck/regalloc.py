"""Temp-register allocation on the IR: how many vec4 ``r#`` registers a compiler would need.

Two steps, the way a D3D9 back end does it:

1. **Liveness over the structured IR.**  The program is numbered in order; each instruction reads
   at ``2i`` and writes at ``2i + 1``, so a value whose last read is instruction ``i`` can share
   its register with the value instruction ``i`` defines.  A value defined before a loop and read
   inside it is live in the whole loop (the next iteration reads it again).  A :class:`ir.Local`
   is live from its first to its last access, and over a whole loop too unless it is private to
   one iteration (first touched in the loop by a store, never touched outside it).
2. **Packing by component.**  Live ranges are placed, earliest first, into the fullest register
   that still has enough free components (best fit), opening a new register when none has.
   Only the components a value's readers actually use are kept; profiles whose texture results
   must be written whole (``texture_write_full``, ps_2_x) take all four at the fetch.

Inputs (``t#``/``v#``), uniforms and literals (``c#``) are not temps.  A ``load`` result is the
local's own register, so its reads extend the local's range instead of needing a register.

Example (listing (a) of reference-compiler.md, ps_2_0)::

    %1 = texld normalMap, %uv     r0  (full write, .xyz read)
    %2 = texld colorMap, %uv      r1  (read at the end)
    %3 = mad %1.xyz, 2.0, -1.0    r0.xyz  (%1 is dead after this)
    %4 = nrm %3                   r0.xyz
    %5 = nrm %L                   r2.xyz  (%4 and %2 still live)
    ...                           -> 3 registers, as fxc's r0-r2
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Union

from . import ir

TEXTURE_OPS = frozenset({"texld", "texldb", "texldp", "texldl", "texldd"})
NOT_TEMPS = frozenset({"input", "uniform"})  # t#/v# and c# registers

Slot = Union[ir.Value, ir.Local, tuple]  # (Local, element, first component) for arrays / wide locals


@dataclass
class LiveRange:
    owner: Slot
    start: int
    end: int
    width: int  # components live from start to end
    spill: int = 0  # further components written at start but dead right after (full texld writes)
    anchored: bool = False  # must sit in .x, .xy, ...: a ps_2_x texld reads its coordinate unswizzled


@dataclass
class Allocation:
    registers: int
    placement: dict = field(default_factory=dict)  # owner -> (register index, component indices)
    ranges: list[LiveRange] = field(default_factory=list)


def allocate(program: ir.Program, texture_write_full: bool = False) -> Allocation:
    """Count the vec4 temp registers ``program`` needs (see the module docstring)."""
    ranges = live_ranges(program, texture_write_full)
    return pack(ranges)


def _texture_coordinates(program: ir.Program) -> set[ir.Value]:
    """Values read as the coordinate of a texture fetch (ps_2_x: ``texld r1, r0`` takes no swizzle)."""
    return {inst.args[0].ref for inst in ir.instructions(program.body)
            if inst.op in TEXTURE_OPS and inst.args and isinstance(inst.args[0].ref, ir.Value)}


# ---------------------------------------------------------------- liveness
@dataclass
class _Numbering:
    defs: dict = field(default_factory=dict)  # Value -> (write position, Inst)
    uses: dict = field(default_factory=dict)  # Value -> [(position, components)]
    local_access: dict = field(default_factory=dict)  # Local -> [(position, is_store)]
    alias: dict = field(default_factory=dict)  # load result Value -> Local
    loops_at: dict = field(default_factory=dict)  # position -> tuple of open loop ids
    loops: list = field(default_factory=list)  # loop id -> [start, end]
    position: int = 0


def live_ranges(program: ir.Program, texture_write_full: bool = False) -> list[LiveRange]:
    numbering = _Numbering()
    _number_block(program.body, numbering, ())
    ranges = [_value_range(v, numbering, texture_write_full) for v in numbering.defs]
    ranges = [r for r in ranges if r is not None]
    if texture_write_full:  # the same profiles (ps_2_x) allow no swizzle on a texld coordinate
        coordinates = _texture_coordinates(program)
        for rng in ranges:
            rng.anchored = rng.owner in coordinates
    for local in numbering.local_access:
        ranges.extend(_local_ranges(local, numbering))
    return ranges


def _number_block(block: ir.Block, n: _Numbering, open_loops: tuple[int, ...]) -> None:
    for item in block.items:
        if isinstance(item, ir.Inst):
            _number_inst(item, n, open_loops)
        elif isinstance(item, ir.If):
            _read(item.cond, n, open_loops)
            n.position += 2
            _number_block(item.then, n, open_loops)
            _number_block(item.otherwise, n, open_loops)
        elif isinstance(item, ir.Loop):
            loop_id = len(n.loops)
            n.loops.append([n.position, n.position])
            inner = open_loops + (loop_id,)
            n.position += 2
            _number_block(item.body, n, inner)
            _number_block(item.continuing, n, inner)
            n.loops[loop_id][1] = n.position
            n.position += 2


def _number_inst(inst: ir.Inst, n: _Numbering, open_loops: tuple[int, ...]) -> None:
    for src in inst.args:
        _read(src, n, open_loops)
    local = inst.attrs.get("local")
    if isinstance(local, ir.Local) and inst.op in ("load", "store"):
        is_store = inst.op == "store"
        n.local_access.setdefault(local, []).append((n.position + (1 if is_store else 0), is_store))
        if inst.result is not None and not is_store:
            n.alias[inst.result] = local
    elif inst.result is not None:
        n.defs[inst.result] = (n.position + 1, inst)
    n.loops_at[n.position] = open_loops
    n.loops_at[n.position + 1] = open_loops
    n.position += 2


def _read(src: ir.Src, n: _Numbering, open_loops: tuple[int, ...]) -> None:
    if not isinstance(src.ref, ir.Value):
        return
    n.loops_at[n.position] = open_loops
    local = n.alias.get(src.ref)
    if local is not None:  # reading a load result reads the local's register
        n.local_access[local].append((n.position, False))
    else:
        n.uses.setdefault(src.ref, []).append((n.position, src.components))


def _value_range(value: ir.Value, n: _Numbering, texture_write_full: bool) -> LiveRange | None:
    start, inst = n.defs[value]
    if inst.op in NOT_TEMPS:
        return None
    uses = n.uses.get(value, [])
    end = max((_extend_over_loops(start, p, n) for p, _ in uses), default=start + 1)
    read = {c for _, comps in uses for c in comps}
    width = max(1, len(read)) if uses else value.width
    written = 4 if (texture_write_full and inst.op in TEXTURE_OPS) else width
    return LiveRange(value, start, end, width, max(0, written - width))


def _extend_over_loops(def_pos: int, use_pos: int, n: _Numbering) -> int:
    """A read inside a loop the definition is outside of keeps the value alive to the loop end."""
    outer = set(n.loops_at.get(def_pos, ()))
    ends = [n.loops[lp][1] for lp in n.loops_at.get(use_pos, ()) if lp not in outer]
    return max([use_pos, *ends])


def _local_ranges(local: ir.Local, n: _Numbering) -> Iterable[LiveRange]:
    accesses = sorted(n.local_access[local])
    start, end = accesses[0][0], accesses[-1][0]
    for loop_id in {lp for p, _ in accesses for lp in n.loops_at.get(p, ())}:
        if not _private_to_iteration(accesses, n.loops[loop_id]):
            start, end = min(start, n.loops[loop_id][0]), max(end, n.loops[loop_id][1])
    end = max(end, start + 1)
    for index in range(local.array or 1):
        for chunk in range(0, local.width, 4):  # a mat3 local is three registers
            owner = (local, index, chunk) if (local.array or local.width > 4) else local
            yield LiveRange(owner, start, end, min(4, local.width - chunk))


def _private_to_iteration(accesses: list[tuple[int, bool]], loop: list[int]) -> bool:
    inside = [a for a in accesses if loop[0] <= a[0] <= loop[1]]
    return len(inside) == len(accesses) and inside[0][1]


# ---------------------------------------------------------------- packing
def pack(ranges: list[LiveRange]) -> Allocation:
    """Best-fit placement of live ranges into vec4 registers, by component."""
    free_at: list[list[int]] = []  # register -> component -> position it becomes free
    placement = {}
    for rng in sorted(ranges, key=lambda r: (r.start, -(r.width + r.spill))):
        need = min(4, rng.width + rng.spill)
        reg = _best_register(free_at, rng.start, need, rng.anchored)
        if reg is None:
            free_at.append([0, 0, 0, 0])
            reg = len(free_at) - 1
        comps = [c for c in range(4) if free_at[reg][c] <= rng.start][:need]
        if rng.anchored:
            comps = list(range(need))
        for i, comp in enumerate(comps):
            free_at[reg][comp] = rng.end if i < rng.width else rng.start + 1
        placement[rng.owner] = (reg, tuple(comps[: rng.width]))
    return Allocation(len(free_at), placement, ranges)


def _best_register(free_at: list[list[int]], start: int, need: int, anchored: bool = False) -> int | None:
    best, best_free = None, 5
    for reg, comps in enumerate(free_at):
        free = sum(1 for t in comps if t <= start)
        if anchored and any(t > start for t in comps[:need]):
            continue
        if need <= free < best_free:
            best, best_free = reg, free
    return best
