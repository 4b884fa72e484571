"""The cost model: count an IR program against a D3D9 pixel-shader profile.

:func:`count` returns :class:`Counts`: instruction slots (arithmetic / texture / total, from the
per-op costs in ``data/costs.toml``), temp registers (``regalloc``), float-constant registers,
inputs, samplers, the dependent-read order of every texture read with the chain of reads behind
it, flow-control nesting, the worst-case executed instruction count and a per-source-line
attribution of the slots.  :func:`fits` compares counts with the profile's limits.

What a compiler does that the IR does not show, and the counter therefore adds (docs/cost-model.md):

* scalar ops (``OpDef.per_component``) are paid once per component they compute;
* ``If`` / ``Loop`` / ``Break`` are charged as if/else/endif, loop/endloop, break or break_comp;
  a compare that only feeds a branch folds into if_comp / break_comp where the profile allows;
* a source the back end must ``mov`` (an output, store or ``vec`` of an input, uniform, literal
  or local; a ``vec`` piece another instruction still reads; a ``lrp`` into an output register;
  a texldb / texldl bias moved into .w) costs one ``copy``;
* without the ``_abs`` source modifier (ps_2_x) every distinct ``|x|`` costs one ``abs``.

    >>> from smcheck.ir import nodes as ir
    >>> uv = ir.Value(2, "uv")
    >>> texel = ir.Value(4)
    >>> body = ir.Block([ir.Inst("input", (), uv, attrs={"name": "uv"}),
    ...                  ir.Inst("texld", (ir.Src(uv),), texel, attrs={"sampler": "s", "dim": "2d"}),
    ...                  ir.Inst("output", (ir.Src(texel),), attrs={"target": "color0"})])
    >>> c = count(ir.Program(body), "ps_2_0")
    >>> (c.arithmetic, c.texture, c.total, c.dependent_order)
    (1, 1, 2, 0)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable

from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError, Span
from smcheck.d3d9.profiles import Cost, Profile, get_profile
from smcheck.ir.ops import COMPARE_OPS, OPS, TEXTURE_OPS
from smcheck.d3d9.regalloc import allocate

# the ops D3D's dependent-read rule applies to: texture fetches and texkill
TEXTURE_READS = frozenset(name for name, op in OPS.items() if op.budget == "tex")
LOOP_ORDER_PASSES = 256  # dependent-order fixpoint bound for loops that are not unrolled


@dataclass(frozen=True)
class DependentRead:
    """One texture read (or texkill) and the chain of reads that makes it ``order``-th order."""

    order: int
    op: str
    sampler: str | None
    span: Span | None
    chain: tuple[Span | None, ...]  # spans of the reads leading here, first read first, this one last


@dataclass(frozen=True)
class FeatureUse:
    """A construct that needs a profile capability (gradients, texldl, flow control, loops)."""

    feature: str
    span: Span | None


@dataclass
class Counts:
    profile: str
    arithmetic: int = 0
    texture: int = 0
    temps: int = 0
    float_constants: int = 0
    inputs: int = 0
    samplers: int = 0
    dependent_order: int = 0
    executed_max: int | None = 0
    flow_nesting: int = 0
    loop_nesting: int = 0
    uniform_registers: int = 0
    literal_registers: int = 0
    dependent_reads: list[DependentRead] = field(default_factory=list)
    features: list[FeatureUse] = field(default_factory=list)
    line_slots: dict[tuple[str, int], int] = field(default_factory=dict)
    vec_copies: dict[int, int] = field(default_factory=dict)  # id(vec Inst) -> movs charged (emit_asm)

    @property
    def total(self) -> int:
        return self.arithmetic + self.texture

    def costliest_lines(self, n: int = 5) -> list[tuple[str, int, int]]:
        """``(file, line, slots)`` of the ``n`` lines that cost most; ties go to the earlier line."""
        ranked = sorted(self.line_slots.items(), key=lambda kv: (-kv[1], kv[0]))
        return [(f, line, slots) for (f, line), slots in ranked[:n] if slots > 0]

    def worst_read(self) -> DependentRead | None:
        return max(self.dependent_reads, key=lambda r: r.order, default=None)


@dataclass(frozen=True)
class Violation:
    key: str  # a Counts / Limits name: 'arithmetic', 'temps', 'gradients', ...
    used: int | None
    limit: int | None
    message: str
    span: Span | None = None


# ---------------------------------------------------------------- entry points
def count(program: ir.Program, profile: Profile | str) -> Counts:
    """Count ``program`` against ``profile`` (a :class:`Profile` or a profile name)."""
    if isinstance(profile, str):
        profile = get_profile(profile)
    producers = producer_map(program.body)
    slots = _SlotCounter(program, profile, producers)
    static = slots.block(program.body, depth=0, loop_depth=0, top=True)
    counts = Counts(profile.name, arithmetic=static.alu, texture=static.tex)
    counts.line_slots = slots.line_slots
    counts.vec_copies = slots.vec_copies
    counts.features = slots.features
    counts.flow_nesting, counts.loop_nesting = slots.max_depth, slots.max_loop_depth
    counts.executed_max = slots.executed(program.body)
    counts.temps = allocate(program, profile.limits.texture_write_full).registers
    _count_registers(program, profile, counts, slots.used_ops)
    counts.dependent_reads = dependent_reads(program, profile, producers)
    counts.dependent_order = max((r.order for r in counts.dependent_reads), default=0)
    return counts


def fits(counts: Counts, profile: Profile | str) -> list[Violation]:
    """The limits of ``profile`` that ``counts`` exceeds (empty: the shader fits)."""
    if isinstance(profile, str):
        profile = get_profile(profile)
    lim = profile.limits
    out: list[Violation] = []
    numeric = [
        ("arithmetic", counts.arithmetic, lim.arithmetic_slots, "arithmetic instruction slots"),
        ("texture", counts.texture, lim.texture_slots, "texture instruction slots"),
        ("total", counts.total, lim.total_slots, "instruction slots in total"),
        ("temps", counts.temps, lim.temps, "temp registers"),
        ("float_constants", counts.float_constants, lim.float_constants, "float constant registers"),
        ("inputs", counts.inputs, lim.inputs, "input registers"),
        ("samplers", counts.samplers, lim.samplers, "samplers"),
        ("executed_max", counts.executed_max, lim.executed_max, "executed instructions (worst case)"),
    ]
    for key, used, limit, what in numeric:
        if limit is not None and used is not None and used > limit:
            out.append(Violation(key, used, limit, f"too many {what}: {used} > {limit} ({profile.name})"))
    out += _order_violations(counts, profile)
    out += _feature_violations(counts, profile)
    return out


# ---------------------------------------------------------------- slots
@dataclass
class _Slots:
    alu: int = 0
    tex: int = 0

    def add(self, cost: Cost, times: int = 1) -> None:
        self.alu += cost.alu * times
        self.tex += cost.tex * times

    @property
    def total(self) -> int:
        return self.alu + self.tex


class _SlotCounter:
    """Walks the structured IR once for static slots; ``executed`` re-walks for the worst case."""

    def __init__(self, program: ir.Program, profile: Profile, producers: dict[ir.Value, ir.Inst]):
        self.profile = profile
        self.producers = producers
        self.branch_only = _branch_only_compares(program.body) if profile.rules.compare_folds_into_branch else set()
        has_loops = profile.limits.loops
        self.hardware_counted = hardware_counter_items(program.body, producers) if has_loops else set()
        self.float_counted = float_counter_loops(program.body, producers) if has_loops else {}
        self.split_breaks = {b for breaks in self.float_counted.values() for b in breaks}
        self.reads = _read_counts(program.body)
        self.output_free = profile.cost("output").slots == 0
        self.to_output = {i.args[0].ref for i in ir.instructions(program.body) if i.op == "output" and i.args}
        self.abs_paid: set[int] = set()
        self.indexes_paid: set[int] = set()
        self.select_chains: dict[tuple[int, int], int] = {}  # (id(index), length) -> components selected
        self.const_tables = _constant_tables(program.body)
        self.program_uniforms = program.uniforms
        self.used_ops: set[str] = set()
        self.line_slots: dict[tuple[str, int], int] = {}
        self.features: list[FeatureUse] = []
        self.max_depth = self.max_loop_depth = 0
        self.inst_slots: dict[int, int] = {}  # id(Inst) -> slots, reused by ``executed``
        self.vec_copies: dict[int, int] = {}  # id(vec Inst) -> gathering movs charged
        self.item_overhead: dict[int, tuple[int, int]] = {}  # id(If/Loop) -> (static, per pass)

    # -- static count
    def block(self, block: ir.Block, depth: int, loop_depth: int, top: bool = False) -> _Slots:
        slots = _Slots()
        for item in block.items:
            if id(item) in self.hardware_counted:
                self.inst_slots[id(item)] = 0  # done by rep / loop aL, not by instructions
                self.item_overhead[id(item)] = (0, 0)
                continue
            if isinstance(item, ir.Inst):
                slots_inst = self.inst(item)
            elif isinstance(item, ir.If):
                slots_inst = self.if_(item, depth, loop_depth)
            elif isinstance(item, ir.Loop):
                slots_inst = self.loop(item, depth, loop_depth)
            else:
                slots_inst = self.jump(item, top)
            slots.alu += slots_inst.alu
            slots.tex += slots_inst.tex
        return slots

    def inst(self, inst: ir.Inst) -> _Slots:
        self.used_ops.add(inst.op)
        slots = _Slots()
        if inst.result is not None and id(inst.result) in self.branch_only:
            pass  # folded into the if_comp / break_comp that reads it
        else:
            slots.add(self.profile.cost(inst.op), self._multiplicity(inst))
        slots.add(self.profile.cost("copy"), self._copies(inst) + self._constant_port_copies(inst))
        slots.add(self.profile.cost("abs"), self._abs_instructions(inst.args))
        slots.add(self.profile.cost("cmp"), self._dynamic_index_selects(inst))
        feature = OPS[inst.op].feature
        if feature is not None:
            self.features.append(FeatureUse(feature, inst.span))
        self._charge(inst.span, slots)
        self.inst_slots[id(inst)] = slots.total
        return slots

    def if_(self, node: ir.If, depth: int, loop_depth: int) -> _Slots:
        slots = _Slots()
        slots.add(self.profile.cost("abs"), self._abs_instructions((node.cond,)))
        if id(node) in self.split_breaks:  # if_comp + break + endif beside a float counter's break_ge
            for name in ("if", "break", "endif"):
                slots.add(self.profile.cost(name))
            self.features.append(FeatureUse("flow_control", node.span))
            self._charge(node.span, slots)
            self.item_overhead[id(node)] = (slots.total, slots.total)
            return slots
        if _is_conditional_break(node):
            slots.add(self.profile.cost("break_comp"))
            self.features.append(FeatureUse("flow_control", node.span))
            self._charge(node.span, slots)
            self.item_overhead[id(node)] = (slots.total, slots.total)
            return slots
        self.features.append(FeatureUse("flow_control", node.span))
        self.max_depth = max(self.max_depth, depth + 1)
        slots.add(self.profile.cost("if"))
        slots.add(self.profile.cost("endif"))
        if node.otherwise.items:
            slots.add(self.profile.cost("else"))
        self._charge(node.span, slots)
        self.item_overhead[id(node)] = (slots.total, slots.total)
        inner_then = self.block(node.then, depth + 1, loop_depth)
        inner_else = self.block(node.otherwise, depth + 1, loop_depth)
        return _Slots(slots.alu + inner_then.alu + inner_else.alu, slots.tex + inner_then.tex + inner_else.tex)

    def loop(self, node: ir.Loop, depth: int, loop_depth: int) -> _Slots:
        self.features.append(FeatureUse("loops", node.span))
        self.max_depth = max(self.max_depth, depth + 1)
        self.max_loop_depth = max(self.max_loop_depth, loop_depth + 1)
        head, tail = self.profile.cost("loop"), self.profile.cost("endloop")
        entry, per_trip = _carried_copies(node, self.producers) if self.profile.limits.loops else (0, 0)
        if id(node) in self.float_counted:
            per_trip += 1  # the bound is moved into a temp for break_ge on every trip
        copy = self.profile.cost("copy")
        slots = _Slots()
        slots.add(head)
        slots.add(tail)
        slots.add(copy, entry + per_trip)
        self._charge(node.span, slots)
        self.item_overhead[id(node)] = (head.slots + entry * copy.slots, tail.slots + per_trip * copy.slots)
        body = self.block(node.body, depth + 1, loop_depth + 1)
        cont = self.block(node.continuing, depth + 1, loop_depth + 1)
        return _Slots(slots.alu + body.alu + cont.alu, slots.tex + body.tex + cont.tex)

    def jump(self, item: ir.Item, top: bool) -> _Slots:
        slots = _Slots()
        if isinstance(item, ir.Return) and top:
            pass  # falling off the end of main costs nothing
        else:
            name = {ir.Break: "break", ir.Continue: "continue", ir.Return: "return"}[type(item)]
            slots.add(self.profile.cost(name))
            self.features.append(FeatureUse("flow_control", item.span))
        self._charge(item.span, slots)
        self.inst_slots[id(item)] = slots.total
        return slots

    # -- worst-case executed count (after ``block`` filled the per-item tables)
    def executed(self, block: ir.Block) -> int | None:
        total = 0
        for item in block.items:
            if isinstance(item, ir.If):
                static, _ = self.item_overhead[id(item)]
                arms = [self.executed(item.then), self.executed(item.otherwise)]
                if None in arms:
                    return None
                total += static + max(arms)
            elif isinstance(item, ir.Loop):
                trips = _trip_bound(item, self.profile)
                head, tail = self.item_overhead[id(item)]
                body, cont = self.executed(item.body), self.executed(item.continuing)
                if trips is None or body is None or cont is None:
                    return None
                total += head + trips * (body + cont + tail)
            else:
                total += self.inst_slots.get(id(item), 0)
        return total

    # -- helpers
    def _multiplicity(self, inst: ir.Inst) -> int:
        if not OPS[inst.op].per_component:
            return 1
        return max([1, *(len(set(a.components)) for a in inst.args)])

    def _copies(self, inst: ir.Inst) -> int:
        """The movs the back end adds to bring sources where the instruction needs them."""
        if OPS[inst.op].lod_in_w and len(inst.args) > 1:
            return 1
        if inst.op == "store" and inst.attrs.get("local") in self.const_tables:
            return 0  # the table lives in def registers that its select chain reads
        if inst.op in ("output", "store") and self.profile.cost(inst.op).slots == 0 and inst.args:
            if not self._computed(inst.args[0]):
                return 1
            return 1 if inst.op == "output" and self._lrp_result(inst.args[0].ref) else 0
        if inst.op == "vec":
            self.vec_copies[id(inst)] = copies = self._vec_copies(inst)
            return copies
        return 0

    def _vec_copies(self, inst: ir.Inst) -> int:
        """The movs that gather a ``vec``'s pieces into one register.

        A piece computed by an instruction whose result only this vec reads is written in place,
        through a write mask (``dp2add r0.x`` / ``dp2add r0.y``).  Any other piece is moved in:
        one ``mov`` per distinct input, uniform, load or still-needed result (``mov r2.w, r0.w``
        of a texel whose .xyz a lrp reads, es100_fog), and one for all the literals, which share a
        ``def`` register.  Where the vec goes straight to an output register (ps_3_0, no ``mov
        oC#``), each piece is written there: a ``lrp`` piece costs one more (see ``_lrp_result``).
        """
        groups = set()
        in_place = []
        shared = []
        for src in inst.args:
            if isinstance(src.ref, ir.Const):
                groups.add("const")
            elif not self._computed(src):
                groups.add(id(src.ref))
            elif self._read_only_by(src.ref, inst):
                in_place.append(src.ref)
            else:
                shared.append(src.ref)
        for value in dict.fromkeys(shared):
            if not self._overwritten_by(value, inst, in_place):
                groups.add(id(value))
        into_output = self.output_free and inst.result in self.to_output and self.reads.get(inst.result) == 1
        lrps = {id(v) for v in in_place if self._lrp_result(v)} if into_output else set()
        return len(groups) + len(lrps)

    def _overwritten_by(self, value: ir.Value, vec: ir.Inst, in_place: list[ir.Value]) -> bool:
        """True when one other piece's instruction is ``value``'s only other reader, so it can
        write its result over it and leave the vec's components of it where they are: ``mul
        r1.xyz, r0, r1`` keeps the texel's .w in r1 (ps20/normal_map).  Two readers would clobber
        each other's source (v110_matrix_ops: ``dp2add r0.x`` / ``dp2add r0.y`` of r1.xy, then
        ``mov r0.z, r1.z``), and a ``lrp`` does not overwrite a source (es100_fog: ``lrp r2.xyz,
        r1.x, r0, c1`` then ``mov r2.w, r0.w``)."""
        readers = [p for p in (self.producers[v] for v in in_place) if any(a.ref is value for a in p.args)]
        if len(readers) != 1 or readers[0].op == "lrp":
            return False
        reads = sum(1 for a in readers[0].args if a.ref is value) + sum(1 for a in vec.args if a.ref is value)
        return self.reads.get(value, 0) == reads

    def _read_only_by(self, value: ir.Value, inst: ir.Inst) -> bool:
        return self.reads.get(value, 0) == sum(1 for a in inst.args if a.ref is value)

    def _lrp_result(self, value) -> bool:
        """fxc writes no ``lrp`` to an output register: ``lrp`` into oC# becomes ``add`` + ``mad``
        (es100_fog and v110_cube_reflection, ps_3_0), one slot more than the lrp."""
        producer = self.producers.get(value)
        return producer is not None and producer.op == "lrp"

    def _dynamic_index_selects(self, inst: ir.Inst) -> int:
        """Slots of an array element read at an index known only at run time (a loop counter).

        Neither temps nor (through the GLSL-to-HLSL path) these arrays are addressed relatively:
        fxc compares the index with every position and selects (``v120_uniform_loop``,
        ``v330_pom_soft_shadow``): one ``add`` per 4 positions and a ``mov`` per distinct index,
        then one ``cmp`` per element.  Arrays of one length read at the same index share that
        chain while their elements fit one register: ``cmp r3.yz, -r5_abs.x, c12, c12.xzww``
        selects SHADOW_FRACTIONS[k] and SHADOW_WEIGHTS[k] at once (v330_pom_soft_shadow).
        """
        if inst.op == "load" and len(inst.args) == 1 and isinstance(inst.attrs.get("local"), ir.Local):
            length = inst.attrs["local"].array or 1
        elif inst.op == "uniform" and inst.args:
            info = self.program_uniforms.get(inst.attrs.get("name"))
            length = (info.array or info.registers) if info is not None else 1
        else:
            return 0
        index = inst.args[0]
        if isinstance(index.ref, ir.Const) or length <= 1:
            return 0
        chain = (id(index.ref), length)
        width = inst.result.width if inst.result is not None else 4
        selected = self.select_chains.get(chain)
        if selected is not None and selected + width <= 4:
            self.select_chains[chain] = selected + width
            return 0
        self.select_chains[chain] = width
        selects = length
        if id(index.ref) not in self.indexes_paid:
            self.indexes_paid.add(id(index.ref))
            selects += math.ceil(length / 4) + 1
        return selects

    def _constant_port_copies(self, inst: ir.Inst) -> int:
        """One ``mov`` when an arithmetic instruction reads two or more different c# registers.

        fxc moves one of them into a temp first (``mov r1.xyz, c2`` before ``mad r1.xyz, r1,
        r0.w, c1.x`` in every such listing of tests/golden/refcompile, ps_2_0 and ps_3_0 alike).
        The literals of one instruction share a ``def`` register, so they count as one.
        """
        if OPS[inst.op].budget != "alu":  # plumbing and texture reads read no c# of their own
            return 0
        registers = set()
        for src in inst.args:
            if isinstance(src.ref, ir.Const):
                registers.add("literal")
                continue
            producer = self.producers.get(src.ref)
            if producer is not None and producer.op == "uniform":
                registers.add((producer.attrs.get("name"), producer.attrs.get("register"), id(producer)))
        return 1 if len(registers) >= 2 else 0

    def _computed(self, src: ir.Src) -> bool:
        """True if an instruction of its own wrote this value, so it can target any register."""
        if isinstance(src.ref, ir.Const):
            return False
        producer = self.producers.get(src.ref)
        return producer is not None and OPS[producer.op].computed

    def _abs_instructions(self, srcs: Iterable[ir.Src]) -> int:
        if self.profile.rules.abs_modifier:
            return 0
        fresh = {id(s.ref) for s in srcs if s.abs and isinstance(s.ref, ir.Value)} - self.abs_paid
        self.abs_paid |= fresh
        return len(fresh)

    def _charge(self, span: Span | None, slots: _Slots) -> None:
        if span is not None and slots.total:
            key = (span.file, span.line)
            self.line_slots[key] = self.line_slots.get(key, 0) + slots.total


def hardware_counter_items(body: ir.Block, producers: dict[ir.Value, ir.Inst] | None = None) -> set[int]:
    """ids of the counter bookkeeping that ``rep i#`` / ``loop aL, i#`` does in hardware.

    A ps_3_0 ``for (int i = 0; i < N; ++i)`` with N a literal or a uniform starts with
    ``load $i; sge %i, N; if %c { break }`` and steps ``load $i; add %i, 1; store $i`` in its
    continuing block.  fxc compiles it to ``rep i0`` with the count in an integer register (every
    such loop in tests/golden/refcompile), so the exit test costs nothing.  The step is free too
    unless the body reads ``i`` itself (then fxc keeps a float copy and adds to it).  A bound
    computed at run time has no integer register: see :func:`float_counter_loops`.
    ``producers`` (:func:`producer_map` of ``body``) is built when not given.
    """
    producers = producer_map(body) if producers is None else producers
    free: set[int] = set()
    for block in ir.blocks(body):
        for n, item in enumerate(block.items):
            if isinstance(item, ir.Loop):
                counted = _counter_items(item, producers)
                free |= counted
                if counted and id(item.continuing.items[0]) in counted:  # i unread: its init goes too
                    free |= _counter_init(block.items[:n], item.continuing.items[0].attrs.get("local"))
    return free


def float_counter_loops(body: ir.Block, producers: dict[ir.Value, ir.Inst] | None = None) -> dict[int, set[int]]:
    """id(Loop) -> ids of its other conditional breaks, for counters whose bound is computed.

    ``for (int i = 0; i < n; ++i)`` with ``n = int(mix(...))`` has no integer register to count
    in: fxc writes ``rep 255`` and keeps ``i`` as a float (its init ``mov``, then on every trip a
    ``mov`` of the bound, ``break_ge`` and the ``add``), and every other exit of that loop becomes
    ``if_ge`` / ``break`` / ``endif`` instead of ``break_comp`` (v130_pom_grad,
    v130_steep_textureLod).  The IR's own counter code already costs what fxc pays, except the
    bound's ``mov`` (charged by the loop) and the split breaks (charged by their If).
    """
    producers = producer_map(body) if producers is None else producers
    loops: dict[int, set[int]] = {}
    for item in ir.walk(body):
        if not (isinstance(item, ir.Loop) and _counter_pattern(item)) or _counter_items(item, producers):
            continue
        if _counter_step(item.continuing, item.body.items[0].attrs.get("local")) is None:
            continue
        exit_if = item.body.items[2]
        loops[id(item)] = {id(i) for i in ir.walk(item.body)
                           if isinstance(i, ir.If) and i is not exit_if and _is_conditional_break(i)}
    return loops


def _carried_copies(loop: ir.Loop, producers: dict[ir.Value, ir.Inst]) -> tuple[int, int]:
    """``(before the loop, per trip)`` movs fxc adds for values carried from trip to trip.

    fxc's loops come from SSA (spirv-cross), so a carried value is a phi, and fxc resolves the
    phis with movs (listings of ps30/pom, ps30/steep_parallax, v130_pom_grad):

    * a carried local whose new value is a texture fetch: one ``mov`` on entry (``mov r4.x,
      r3.x``), and one per trip unless the loop tests the fetch's ``.x`` in place (``mov r2.z,
      r4.w``); when the local holds the whole texel, the texel needs one more ``mov`` on entry;
    * a carried local whose old value is copied into another local in the same trip
      (``previous = current``): the new value is computed elsewhere and moved back once per trip.
    """
    entry = per_trip = 0
    stores = [i for b in (loop.body, loop.continuing) for i in ir.instructions(b) if i.op == "store"]
    for local, old_values, last_store in _carried_locals(loop):
        producer = producers.get(last_store.args[0].ref)
        if producer is not None and producer.op in TEXTURE_OPS:
            entry += 2 if local.width > 1 else 1
            tested = last_store.args[0].components[0] if local.width == 1 else None
            per_trip += 0 if tested == 0 else 1  # a fetched .x stays where texld put it
        if any(i.attrs.get("local") is not local and id(i.args[0].ref) in old_values for i in stores):
            per_trip += 1
    return entry, per_trip


def _carried_locals(loop: ir.Loop):
    """``(local, ids of its loads before it is written, its last store)`` for each local that a
    trip reads before writing it."""
    insts = [i for b in (loop.body, loop.continuing) for i in ir.instructions(b)
             if i.op in ("load", "store") and isinstance(i.attrs.get("local"), ir.Local)]
    last_store = {id(i.attrs["local"]): i for i in insts if i.op == "store"}
    old_values: dict[int, set[int]] = {}
    written: set[int] = set()
    for inst in insts:
        key = id(inst.attrs["local"])
        if inst.op == "store":
            written.add(key)
        elif key in last_store and key not in written:
            old_values.setdefault(key, set()).add(id(inst.result))
    for key, loads in old_values.items():
        yield last_store[key].attrs["local"], loads, last_store[key]


def producer_map(body: ir.Block) -> dict[ir.Value, ir.Inst]:
    """Value -> the instruction that defines it, for every result in ``body``."""
    return {i.result: i for i in ir.instructions(body) if i.result is not None}


def _counter_init(before: list, counter) -> set[int]:
    for item in reversed(before):
        if isinstance(item, ir.Inst) and item.op == "store" and item.attrs.get("local") is counter:
            return {id(item)} if isinstance(item.args[0].ref, ir.Const) else set()
    return set()


def _counter_pattern(loop: ir.Loop) -> bool:
    """The loop starts with ``load $i; <compare> %i, bound; if %c { break }``."""
    items = loop.body.items
    if len(items) < 3 or not isinstance(items[2], ir.If) or not _is_conditional_break(items[2]):
        return False
    load, compare, exit_if = items[:3]
    return (isinstance(load, ir.Inst) and load.op == "load" and not load.args
            and isinstance(compare, ir.Inst) and compare.op in COMPARE_OPS
            and exit_if.cond.ref is compare.result and compare.args[0].ref is load.result)


def _counter_items(loop: ir.Loop, producers: dict[ir.Value, ir.Inst]) -> set[int]:
    if not _counter_pattern(loop):
        return set()
    load, compare, exit_if = loop.body.items[:3]
    if not _register_bound(compare.args[1], producers):
        return set()
    counter = load.attrs.get("local")
    step = _counter_step(loop.continuing, counter)
    if step is None:
        return set()
    free = {id(load), id(compare), id(exit_if)}
    body_reads = [i for i in ir.walk(loop.body) if isinstance(i, ir.Inst) and i is not load and i is not compare
                  and (i.op in ("load", "store") and i.attrs.get("local") is counter
                       or any(a.ref is load.result for a in i.args))]  # mem2reg reuses the test's load
    if not body_reads:
        free |= {id(i) for i in step}
    return free


def _register_bound(src: ir.Src, producers: dict[ir.Value, ir.Inst]) -> bool:
    """A literal or a uniform: a count fxc can put in an integer register for ``rep i#``."""
    if isinstance(src.ref, ir.Const):
        return True
    producer = producers.get(src.ref)
    return producer is not None and producer.op == "uniform"


def _counter_step(continuing: ir.Block, counter) -> list[ir.Inst] | None:
    items = continuing.items
    if len(items) != 3 or not all(isinstance(i, ir.Inst) for i in items):
        return None
    load, add, store = items
    if (load.op == "load" and load.attrs.get("local") is counter and add.op == "add"
            and store.op == "store" and store.attrs.get("local") is counter and store.args[0].ref is add.result):
        return list(items)
    return None


def _is_conditional_break(node: ir.If) -> bool:
    return len(node.then.items) == 1 and isinstance(node.then.items[0], ir.Break) and not node.otherwise.items


def _constant_tables(body: ir.Block) -> set[ir.Local]:
    """Local arrays written only with literals at literal indices (``const float W[7] = ...``).

    fxc keeps such a table in ``def`` registers, and the select chain that reads it at a run-time
    index takes the elements from there: its stores are no instructions.
    """
    literal: dict[ir.Local, bool] = {}
    for inst in ir.instructions(body):
        local = inst.attrs.get("local")
        if inst.op == "store" and isinstance(local, ir.Local) and local.array:
            literal[local] = literal.get(local, True) and all(isinstance(a.ref, ir.Const) for a in inst.args)
    return {local for local, only_literals in literal.items() if only_literals}


def _read_counts(body: ir.Block) -> dict[ir.Value, int]:
    """Value -> how many sources (instruction operands and If conditions) read it."""
    reads: dict[ir.Value, int] = {}
    for src in _all_sources(body):
        if isinstance(src.ref, ir.Value):
            reads[src.ref] = reads.get(src.ref, 0) + 1
    return reads


def _branch_only_compares(body: ir.Block) -> set[int]:
    """ids of compare results whose only readers are If conditions."""
    compares = {id(i.result) for i in ir.instructions(body) if i.op in COMPARE_OPS and i.result is not None}
    read_elsewhere = {id(a.ref) for i in ir.instructions(body) for a in i.args}
    as_condition = {id(item.cond.ref) for item in ir.walk(body) if isinstance(item, ir.If)}
    return (compares & as_condition) - read_elsewhere


def _trip_bound(loop: ir.Loop, profile: Profile) -> int | None:
    if loop.trip_count is not None:
        return loop.trip_count
    if loop.max_trips is not None:
        return loop.max_trips
    return profile.limits.loop_iterations_max if profile.limits.loops else None


# ---------------------------------------------------------------- registers
def _count_registers(program: ir.Program, profile: Profile, counts: Counts, used_ops: set[str]) -> None:
    insts = list(ir.instructions(program.body))
    uniforms = {i.attrs.get("name") for i in insts if i.op == "uniform"}
    counts.uniform_registers = sum(
        program.uniforms[name].registers if name in program.uniforms else 1 for name in uniforms
    )
    literals = {v for src in _all_sources(program.body) if isinstance(src.ref, ir.Const) for v in _read_values(src)}
    counts.literal_registers = math.ceil(len(literals) / 4)
    extra = sum(profile.cost(op).constants for op in used_ops)
    counts.float_constants = counts.uniform_registers + counts.literal_registers + extra
    counts.inputs = _input_registers(insts, program, profile)
    counts.samplers = len({i.attrs.get("sampler") for i in insts if i.op in TEXTURE_OPS})


def _all_sources(body: ir.Block) -> Iterable[ir.Src]:
    for item in ir.walk(body):
        if isinstance(item, ir.Inst):
            yield from item.args
        elif isinstance(item, ir.If):
            yield item.cond


def _read_values(src: ir.Src) -> Iterable[float]:
    values = src.ref.values
    return (values[c] for c in src.components) if src.swizzle is not None else values


def _input_registers(insts: list[ir.Inst], program: ir.Program, profile: Profile) -> int:
    """Distinct varyings read; gl_FragCoord / gl_FrontFacing need their own varying before ps_3_0."""
    names = {i.attrs.get("name") for i in insts if i.op == "input"}
    total = 0
    for name in names:
        info = program.inputs.get(name)
        if info is not None and info.builtin is not None and profile.limits.position_inputs:
            continue  # vPos / vFace are registers of their own
        total += 1
    return total


# ---------------------------------------------------------------- dependent reads
_NO_READ = (-1, ())  # (order of the deepest read flowing in, chain of spans)


def dependent_reads(program: ir.Program, profile: Profile,
                    producers: dict[ir.Value, ir.Inst] | None = None) -> list[DependentRead]:
    """The D3D order of every texture read, in program order.

    A read is 0th order when its coordinate is a raw, unmodified interpolant (a ``t#``);
    otherwise it is ``1 + max(0, order of the reads its sources depend on)``.  Dependences flow
    through values and locals; a loop's body is re-run until the orders it produces settle.
    """
    walker = _OrderWalker(program, producer_map(program.body) if producers is None else producers)
    walker.block(program.body)
    return [walker.reads[k] for k in sorted(walker.reads, key=walker.position.get)]


class _OrderWalker:
    def __init__(self, program: ir.Program, producers: dict[ir.Value, ir.Inst]):
        self.program = program
        self.producers = producers
        self.position = {id(i): n for n, i in enumerate(ir.instructions(program.body))}
        self.value_dep: dict[int, tuple[int, tuple]] = {}
        self.local_dep: dict[int, tuple[int, tuple]] = {}
        self.reads: dict[int, DependentRead] = {}

    def block(self, block: ir.Block) -> None:
        for item in block.items:
            if isinstance(item, ir.Inst):
                self.inst(item)
            elif isinstance(item, ir.If):
                self.block(item.then)
                self.block(item.otherwise)
            elif isinstance(item, ir.Loop):
                self.loop(item)

    def loop(self, node: ir.Loop) -> None:
        # one walk per trip, as the unrolled copies or the rep would run: a 6-step binary search
        # adds 6 orders, not the fixpoint bound
        bound = node.trip_count if node.trip_count is not None else node.max_trips
        for _ in range(min(bound or LOOP_ORDER_PASSES, LOOP_ORDER_PASSES)):
            before = dict(self.local_dep)
            self.block(node.body)
            self.block(node.continuing)
            if self.local_dep == before:
                return

    def inst(self, inst: ir.Inst) -> None:
        dep = max((self.src_dep(a) for a in inst.args), key=lambda d: d[0], default=_NO_READ)
        local = inst.attrs.get("local")
        if inst.op == "store" and isinstance(local, ir.Local):
            old = self.local_dep.get(id(local), _NO_READ)
            self.local_dep[id(local)] = max(old, dep, key=lambda d: d[0])
            return
        if inst.op == "load" and isinstance(local, ir.Local):
            dep = max(dep, self.local_dep.get(id(local), _NO_READ), key=lambda d: d[0])
        if inst.op in TEXTURE_READS:
            dep = self.read(inst, dep)
        if inst.result is not None:
            self.value_dep[id(inst.result)] = dep

    def read(self, inst: ir.Inst, dep: tuple[int, tuple]) -> tuple[int, tuple]:
        order = 0 if self.raw_interpolant(inst) else 1 + max(0, dep[0])
        chain = (dep[1] if order > 0 else ()) + (inst.span,)
        old = self.reads.get(id(inst))
        if old is None or order > old.order:
            self.reads[id(inst)] = DependentRead(order, inst.op, inst.attrs.get("sampler"), inst.span, chain)
        return (order, chain)

    def src_dep(self, src: ir.Src) -> tuple[int, tuple]:
        if isinstance(src.ref, ir.Const):
            return _NO_READ
        return self.value_dep.get(id(src.ref), _NO_READ)

    def raw_interpolant(self, inst: ir.Inst) -> bool:
        """D3D's 0th order: the coordinate is a t# register as interpolated (no math, no swizzle)."""
        if not inst.args or (OPS[inst.op].lod_in_w and len(inst.args) > 1):
            return False
        coord = inst.args[0]
        producer = self.producers.get(coord.ref) if isinstance(coord.ref, ir.Value) else None
        if producer is None or producer.op != "input" or coord.neg or coord.abs:
            return False
        info = self.program.inputs.get(producer.attrs.get("name"))
        if info is not None and info.builtin is not None:
            return False  # gl_FragCoord / gl_FrontFacing need math before they are coordinates
        return coord.swizzle is None or tuple(coord.swizzle) == tuple(range(len(coord.swizzle)))


# ---------------------------------------------------------------- violations
def _order_violations(counts: Counts, profile: Profile) -> list[Violation]:
    limit = profile.limits.dependent_read_order
    if limit is None:
        return []
    worst = counts.worst_read()
    if worst is None or worst.order <= limit:
        return []
    return [Violation(
        "dependent_order", worst.order, limit,
        f"texture read is {_ordinal(worst.order)}-order dependent; {profile.name} allows at most {_ordinal(limit)} order",
        worst.span,
    )]


_FEATURE_TEXT = {
    "gradients": ("gradients", "gradient instructions (dFdx/dFdy/textureGrad) are"),
    "texldl": ("texldl", "explicit-LOD texture reads (texldl) are"),
    "flow_control": ("dynamic_flow_control", "dynamic flow control (if/break that cannot be flattened) is"),
    "loops": ("loops", "loops that cannot be unrolled are"),
}


def _feature_violations(counts: Counts, profile: Profile) -> list[Violation]:
    out: list[Violation] = []
    seen: set[str] = set()
    for use in counts.features:
        flag, text = _FEATURE_TEXT[use.feature]
        if use.feature in seen or getattr(profile.limits, flag):
            continue
        seen.add(use.feature)
        out.append(Violation(use.feature, None, None, f"{text} not available in {profile.name}", use.span))
    lim = profile.limits
    if (lim.dynamic_flow_control or lim.loops) and counts.flow_nesting > lim.flow_nesting:
        out.append(Violation("flow_nesting", counts.flow_nesting, lim.flow_nesting,
                             f"flow control nested {counts.flow_nesting} deep > {lim.flow_nesting} ({profile.name})"))
    if lim.loops and counts.loop_nesting > lim.loop_nesting:
        out.append(Violation("loop_nesting", counts.loop_nesting, lim.loop_nesting,
                             f"loops nested {counts.loop_nesting} deep > {lim.loop_nesting} ({profile.name})"))
    return out


def _ordinal(n: int) -> str:
    suffix = "th" if 10 <= n % 100 <= 20 else {1: "st", 2: "nd", 3: "rd"}.get(n % 10, "th")
    return f"{n}{suffix}"


def count_or_error(program: ir.Program, profile: Profile | str) -> Counts:
    """:func:`count`, turning an op the profile has no cost for into a diagnostic."""
    try:
        return count(program, profile)
    except KeyError as exc:
        raise SmcheckError.at(None, f"the cost model has no cost for IR op {exc.args[0]!r}", code="E-internal") from None
