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

Example (Microsoft's normal-map listing (a), ps_2_0, as tests/test_cost.py builds it)::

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

from smcheck.ir import nodes as ir
from smcheck.ir.ops import OPS, TEXTURE_OPS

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


# ---------------------------------------------------------------- liveness
@dataclass
class _Numbering:
    defs: dict = field(default_factory=dict)  # Value -> (write position, Inst)
    uses: dict = field(default_factory=dict)  # Value -> [(position, components)]
    local_access: dict = field(default_factory=dict)  # Local -> [(position, is_store)]
    alias: dict = field(default_factory=dict)  # load result Value -> Local
    loops_at: dict = field(default_factory=dict)  # position -> open loop ids (absent: none open)
    loops: list = field(default_factory=list)  # loop id -> [start, end]
    coordinates: set = field(default_factory=set)  # Values read as a texture fetch's coordinate
    position: int = 0


def live_ranges(program: ir.Program, texture_write_full: bool = False) -> list[LiveRange]:
    numbering = _Numbering()
    _number_block(program.body, numbering, ())
    ranges = [_value_range(v, numbering, texture_write_full) for v in numbering.defs]
    ranges = [r for r in ranges if r is not None]
    if texture_write_full:  # the same profiles (ps_2_x) allow no swizzle on a texld coordinate
        coordinates = numbering.coordinates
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
    # The hot loop of every register count (schedule counts each trial order): _read inlined.
    position = n.position
    alias, uses, local_access = n.alias, n.uses, n.local_access
    for src in inst.args:
        ref = src.ref
        if not isinstance(ref, ir.Value):
            continue
        local = alias.get(ref)
        if local is not None:  # reading a load result reads the local's register
            local_access[local].append((position, False))
        else:
            swizzle = src.swizzle
            comps = swizzle if swizzle is not None else (_IDENTITY.get(ref.width) or tuple(range(ref.width)))
            reads = uses.get(ref)
            if reads is None:
                uses[ref] = [(position, comps)]
            else:
                reads.append((position, comps))
    op = inst.op
    local = inst.attrs.get("local") if op in ("load", "store") else None
    if isinstance(local, ir.Local):
        is_store = op == "store"
        local_access.setdefault(local, []).append((position + 1 if is_store else position, is_store))
        if inst.result is not None and not is_store:
            alias[inst.result] = local
    elif inst.result is not None:
        n.defs[inst.result] = (position + 1, inst)
    if op in TEXTURE_OPS and inst.args and isinstance(inst.args[0].ref, ir.Value):
        n.coordinates.add(inst.args[0].ref)
    if open_loops:
        n.loops_at[position] = open_loops
        n.loops_at[position + 1] = open_loops
    n.position = position + 2


_IDENTITY = {w: tuple(range(w)) for w in range(1, 17)}


def _read(src: ir.Src, n: _Numbering, open_loops: tuple[int, ...]) -> None:
    if not isinstance(src.ref, ir.Value):
        return
    if open_loops:
        n.loops_at[n.position] = open_loops
    local = n.alias.get(src.ref)
    if local is not None:  # reading a load result reads the local's register
        n.local_access[local].append((n.position, False))
    else:
        n.uses.setdefault(src.ref, []).append((n.position, src.components))


def _value_range(value: ir.Value, n: _Numbering, texture_write_full: bool) -> LiveRange | None:
    start, inst = n.defs[value]
    if not OPS[inst.op].needs_temp:  # inputs and uniforms stay in t#/v# and c#
        return None
    uses = n.uses.get(value)
    if not uses:
        width, end = value.width, start + 1
    else:
        loops_at = n.loops_at
        end = max(_extend_over_loops(start, p, n) if p in loops_at else p for p, _ in uses)
        if len(uses) == 1:
            width = max(1, len(set(uses[0][1])))
        else:
            width = max(1, len({c for _, comps in uses for c in comps}))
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


class StraightLineTemps:
    """``allocate(...).registers`` for many orderings of one block of plain instructions.

    Without control flow a live range is fixed by *which* instructions define and read a value;
    only their positions change with the order.  So the order-free part of :func:`live_ranges`
    (who reads what, widths, full texture writes, anchoring) is worked out once, and each
    ordering only places it (texture-first scheduling tries one ordering per hoisted fetch)::

        temps = StraightLineTemps(block.items, texture_write_full=True)
        temps.registers(reordered_items) == allocate(Program(Block(reordered_items)), True).registers

    Every ordering must contain the same instructions, each after the producers of its operands.
    """

    def __init__(self, items: list[ir.Inst], texture_write_full: bool = False) -> None:
        alias: dict[ir.Value, ir.Local] = {}
        defined: list[ir.Inst] = []
        readers: dict[ir.Value, list[ir.Inst]] = {}
        reads: dict[ir.Value, set] = {}
        coordinates = set()
        # local -> [(inst, position offset)]: a store writes at 2i + 1, a load and a read at 2i
        self._locals: dict[ir.Local, list[tuple[ir.Inst, int]]] = {}
        for inst in items:
            for src in inst.args:
                ref = src.ref
                if not isinstance(ref, ir.Value):
                    continue
                if ref in alias:  # reading a load result reads the local's register
                    self._locals[alias[ref]].append((inst, 0))
                else:
                    readers.setdefault(ref, []).append(inst)
                    reads.setdefault(ref, set()).update(src.components)
            local = inst.attrs.get("local") if inst.op in ("load", "store") else None
            if isinstance(local, ir.Local):
                is_store = inst.op == "store"
                self._locals.setdefault(local, []).append((inst, 1 if is_store else 0))
                if inst.result is not None and not is_store:
                    alias[inst.result] = local
            elif inst.result is not None and OPS[inst.op].needs_temp:
                defined.append(inst)
            if texture_write_full and inst.op in TEXTURE_OPS and inst.args and isinstance(inst.args[0].ref, ir.Value):
                coordinates.add(inst.args[0].ref)
        # id(defining inst) -> (Value, its readers, width, spill, anchored), as _value_range has them
        self._values: dict[int, tuple] = {}
        for inst in defined:
            value = inst.result
            width = max(1, len(reads[value])) if value in readers else value.width
            written = 4 if (texture_write_full and inst.op in TEXTURE_OPS) else width
            self._values[id(inst)] = (value, tuple(readers.get(value, ())), width, max(0, written - width),
                                      value in coordinates)

    def registers(self, order: list[ir.Inst]) -> int:
        position = {id(inst): 2 * i for i, inst in enumerate(order)}
        values = self._values
        ranges = []
        for inst in order:  # values in definition order, then locals in first-access order
            known = values.get(id(inst))
            if known is None:
                continue
            value, readers, width, spill, anchored = known
            start = position[id(inst)] + 1
            end = max([position[id(r)] for r in readers]) if readers else start + 1
            ranges.append(LiveRange(value, start, end, width, spill, anchored))
        spans = []
        for local, accesses in self._locals.items():
            places = [position[id(inst)] + offset for inst, offset in accesses]
            spans.append((min(places), max(places), local))
        for start, end, local in sorted(spans, key=lambda span: span[0]):
            end = max(end, start + 1)
            for index in range(local.array or 1):
                for chunk in range(0, local.width, 4):  # a mat3 local is three registers
                    owner = (local, index, chunk) if (local.array or local.width > 4) else local
                    ranges.append(LiveRange(owner, start, end, min(4, local.width - chunk)))
        return pack(ranges).registers


# ---------------------------------------------------------------- packing
def pack(ranges: list[LiveRange]) -> Allocation:
    """Best-fit placement of live ranges into vec4 registers, by component."""
    free_at: list[list[int]] = []  # register -> component -> position it becomes free
    placement = {}
    for rng in sorted(ranges, key=lambda r: (r.start, -(r.width + r.spill))):
        start, width = rng.start, rng.width
        need = min(4, width + rng.spill)
        reg = _best_register(free_at, start, need, rng.anchored)
        if reg is None:
            free_at.append([0, 0, 0, 0])
            reg = len(free_at) - 1
        free = free_at[reg]
        comps = list(range(need)) if rng.anchored else [c for c in range(4) if free[c] <= start][:need]
        for i, comp in enumerate(comps):
            free[comp] = rng.end if i < width else start + 1
        placement[rng.owner] = (reg, tuple(comps[:width]))
    return Allocation(len(free_at), placement, ranges)


def _best_register(free_at: list[list[int]], start: int, need: int, anchored: bool = False) -> int | None:
    """The register with the fewest free components that still has ``need`` (the first such)."""
    best, best_free = None, 5
    for reg, (a, b, c, d) in enumerate(free_at):
        free = (a <= start) + (b <= start) + (c <= start) + (d <= start)
        if free < need or free >= best_free:
            continue
        if anchored and (a > start or (need > 1 and b > start) or (need > 2 and c > start) or (need > 3 and d > start)):
            continue
        best, best_free = reg, free
        if free == need:  # no register can fit tighter
            break
    return best
