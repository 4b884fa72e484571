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
    _refuse_missing_registers(program, profile)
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
    _count_registers(program, profile, counts, slots)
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
        self.inputs_copied: set[str] = set()  # varyings moved into a temp by the input-port rule
        self.indexes_paid: set[int] = set()
        self.index_positions: list[int] = []  # array lengths a run-time index is compared with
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
        slots.add(self.profile.cost("copy"), self._copies(inst) + self._constant_port_copies(inst)
                  + self._input_port_copies(inst))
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
            self.index_positions.append(length)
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

    def _input_port_copies(self, inst: ir.Inst) -> int:
        """The ``mov``s that let an arithmetic instruction read at most one t# / v# register.

        fxc never lets one instruction read two different varyings: ``distance(a, b)`` of two
        is ``mov r0.xyz, t0`` then ``add r0.xyz, r0, -t1``, and so are ``reflect``, ``refract``,
        ``faceforward`` and ``mod`` of two, in ps_2_0 and ps_3_0 alike (no instruction of the
        listings in tests/golden/refcompile reads two).  A varying copied once is read from its
        copy afterwards (``reflect``: ``dp3 r0.w, r0, t1`` then ``mad r0.xyz, t1, -r0.w, r0``).
        """
        if OPS[inst.op].budget != "alu":
            return 0
        names = []
        for src in inst.args:
            producer = self.producers.get(src.ref) if isinstance(src.ref, ir.Value) else None
            if producer is not None and producer.op == "input":
                names.append(producer.attrs.get("name"))
        direct = [n for n in dict.fromkeys(names) if n not in self.inputs_copied]
        self.inputs_copied.update(direct[1:])  # the first one read stays in its register
        return max(0, len(direct) - 1)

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
def _count_registers(program: ir.Program, profile: Profile, counts: Counts, slots: _SlotCounter) -> None:
    insts = list(ir.instructions(program.body))
    counts.uniform_registers = uniform_registers(program, _loop_count_uniforms(insts, slots.hardware_counted))
    groups = literal_groups(program.body) + _index_position_groups(slots.index_positions)
    counts.literal_registers = len(pack_literals(groups, profile.limits.arbitrary_swizzle))
    extra = sum(profile.cost(op).constants for op in slots.used_ops)
    counts.float_constants = counts.uniform_registers + counts.literal_registers + extra
    counts.inputs = _input_registers(insts, program, profile)
    counts.samplers = len({i.attrs.get("sampler") for i in insts if i.op in TEXTURE_OPS})


def _loop_count_uniforms(insts: list[ir.Inst], hardware_counted: set[int]) -> set[str]:
    """Uniforms read only as the count of a ``rep i#``: an integer register, no c# (``lightCount
    i0`` in v330_forward_lights' listing)."""
    readers: dict[int, list[ir.Inst]] = {}
    for inst in insts:
        for src in inst.args:
            readers.setdefault(id(src.ref), []).append(inst)
    only_counts: dict[str, bool] = {}
    for inst in insts:
        if inst.op == "uniform" and inst.result is not None:
            uses = readers.get(id(inst.result), [])
            name = inst.attrs.get("name")
            counted = bool(uses) and all(id(use) in hardware_counted for use in uses)
            only_counts[name] = only_counts.get(name, True) and counted
    return {name for name, counted in only_counts.items() if counted}


def _index_position_groups(lengths: list[int]) -> list[list[tuple[float, ...]]]:
    """The literals of the select chains of ``_dynamic_index_selects``: the index minus 0, 1, 2, 3
    (then 4-7, ...) in one ``add`` per four positions (``def c6, -0, -1, -2, -3`` / ``def c7, -4, -5,
    -6, 1`` for the 7-element tables of v330_pom_soft_shadow)."""
    return [[tuple(-float(k) for k in range(start, min(start + 4, length)))]
            for length in lengths for start in range(0, length, 4)]


def uniform_registers(program: ir.Program, integer: set[str] = frozenset()) -> int:
    """The c# registers fxc allocates for the uniforms the program reads (``integer``: those that
    live in i# registers instead).

    Every uniform takes whole registers (a float one, a struct member one each: ``lights c0 48``
    for 16 structs of vec3, float, vec3).  An array read only at constant indices is allocated up
    to its last element read (``uniform vec4 a[8]`` read as a[2] and a[5]: ``a c0 6``); read at a
    run-time index it takes all its registers.  A matrix is stored by rows, and only the rows up to
    the last component read are allocated: ``(uvTransform * vec4(uv, 0, 1)).xy`` of a mat4 is
    ``uvTransform c3 2`` (v110_matrix_ops), a column ``m[1]`` of a mat4 reads all four rows.
    """
    read = _components_read(program.body)
    extent: dict[str, int] = {}
    for inst in ir.instructions(program.body):
        name = inst.attrs.get("name") if inst.op == "uniform" else None
        if name is None or name in integer:
            continue
        extent[name] = max(extent.get(name, 0), _registers_read(inst, program.uniforms.get(name), read))
    return sum(extent.values())


def _registers_read(inst: ir.Inst, info: ir.UniformInfo | None, read: dict[int, set[int]]) -> int:
    """How many registers of its uniform a ``uniform`` read needs allocated (from the first)."""
    if info is None:
        return 1
    if info.array:
        if inst.args:  # a run-time index: the whole array
            return info.registers
        stride = max(1, info.registers // info.array)
        return (int(inst.attrs.get("register", 0)) // stride + 1) * stride
    if info.registers > 1 and info.width == info.registers:  # a square matrix: rows read
        return max(read.get(id(inst.result), {info.width - 1})) + 1
    return info.registers


def _components_read(body: ir.Block) -> dict[int, set[int]]:
    """id(Value) -> the components that reach a use: a componentwise op passes on only the
    components its own readers use (``add %3, %6`` read as ``.xy`` reads ``%3.xy``)."""
    insts = list(ir.instructions(body))
    read: dict[int, set[int]] = {}
    conditions = [item.cond for item in ir.walk(body) if isinstance(item, ir.If)]
    for src in conditions:
        if isinstance(src.ref, ir.Value):
            read.setdefault(id(src.ref), set()).update(src.components)
    for _ in range(4):  # loops carry uses backwards: a few sweeps settle them
        before = {k: set(v) for k, v in read.items()}
        for inst in reversed(insts):
            used = read.get(id(inst.result)) if inst.result is not None else None
            passes_on = OPS[inst.op].encoding == "componentwise" and used is not None
            for src in inst.args:
                if not isinstance(src.ref, ir.Value):
                    continue
                comps = src.components
                wanted = {comps[c] for c in used if c < len(comps)} if passes_on and src.width > 1 else set(comps)
                read.setdefault(id(src.ref), set()).update(wanted)
        if read == before:
            break
    return read


#: ps_2_0 / ps_2_b source swizzles (M-swz) a vector literal can be read through
_FIXED_SWIZZLES = ((0, 1, 2, 3), (1, 2, 0, 3), (2, 0, 1, 3), (3, 2, 1, 0))


def literal_groups(body: ir.Block) -> list[list[tuple[float, ...]]]:
    """The literal operands of each instruction (and If condition), as the value tuples it reads.

    One instruction reads one c# register (a second one costs a ``mov``, see
    ``_constant_port_copies``), so the literals of an instruction are packed together.
    """
    groups = []
    for item in ir.walk(body):
        srcs = item.args if isinstance(item, ir.Inst) else ((item.cond,) if isinstance(item, ir.If) else ())
        operands = [tuple(_read_values(s)) for s in srcs if isinstance(s.ref, ir.Const)]
        if operands:
            groups.append(operands)
    return groups


def pack_literals(groups: list[list[tuple[float, ...]]], arbitrary_swizzle: bool) -> list[list[float | None]]:
    """fxc's ``def`` registers for the literal operands ``groups`` (one list per instruction).

    As its listings show: the operands of one instruction share a register; a register holds
    four values and serves every later instruction whose values it has (``def c0, -1, 1,
    0.0208350997, -0.0851330012`` serves six instructions of atan), else the instruction's new
    values go into the first register with room for all of them; an operand may read its values
    negated (``-c0.y`` for -0.5 beside 0.5), but 0 and -0 are different values (``def c0, 0, 1,
    -0, -1`` of sign); without arbitrary swizzles (ps_2_0) a vector literal sits in the order of
    one of the four fixed swizzles, so ``(1.5, 2.5, 3.5, 4.5)`` and ``(2.5, 1.5, 4.5, 3.5)`` take
    a register each, where ps_3_0 reads the second as ``c0.yxwz``.
    """
    registers: list[list[float | None]] = []
    for operands in groups:
        if _place_all([None] * 4, operands, arbitrary_swizzle) is None:  # too many values for one
            for values in operands:  # register: each operand on its own (and a mov, mov r0, c0)
                _pack_group(registers, [values], arbitrary_swizzle)
        else:
            _pack_group(registers, operands, arbitrary_swizzle)
    return registers


def _pack_group(registers: list[list[float | None]], operands: list[tuple[float, ...]], arbitrary: bool) -> None:
    for register in registers:
        placed = _place_all(register, operands, arbitrary)
        if placed is not None:
            register[:] = placed
            return
    registers.append(_place_all([None] * 4, operands, arbitrary))


def _place_all(register: list, operands: list[tuple[float, ...]], arbitrary: bool) -> list | None:
    slots = list(register)
    for values in sorted(operands, key=lambda v: -len(set(v))):
        slots = _place(slots, values, arbitrary)
        if slots is None:
            return None
    return slots


def _place(slots: list, values: tuple[float, ...], arbitrary: bool) -> list | None:
    """``slots`` with ``values`` (else all of them negated) readable through one source swizzle."""
    for wanted in (list(values), [-v for v in values]):
        if len({_bits(v) for v in wanted}) == 1 or arbitrary:
            placed = _place_anywhere(slots, list(dict.fromkeys(wanted)))
        else:
            placed = next((p for p in (_place_at(slots, wanted, sw) for sw in _FIXED_SWIZZLES) if p), None)
        if placed is not None:
            return placed
    return None


def _place_anywhere(slots: list, values: list[float]) -> list | None:
    out = list(slots)
    for v in values:
        if any(s is not None and _bits(s) == _bits(v) for s in out):
            continue
        if None not in out:
            return None
        out[out.index(None)] = v
    return out


def _place_at(slots: list, values: list[float], swizzle: tuple[int, ...]) -> list | None:
    out = list(slots)
    for v, at in zip(values, swizzle):
        if out[at] is None:
            out[at] = v
        elif _bits(out[at]) != _bits(v):
            return None
    return out


def _bits(v: float) -> tuple[float, bool]:
    """A literal's identity: its value and its sign bit (fxc keeps 0 and -0 apart)."""
    return (v, math.copysign(1.0, v) < 0)


def _all_sources(body: ir.Block) -> Iterable[ir.Src]:
    for item in ir.walk(body):
        if isinstance(item, ir.Inst):
            yield from item.args
        elif isinstance(item, ir.If):
            yield item.cond


def _read_values(src: ir.Src) -> Iterable[float]:
    values = src.ref.values
    return (values[c] for c in src.components) if src.swizzle is not None else values


#: built-in inputs that live in a register of their own: (the profile fact, Microsoft's semantic)
POSITION_REGISTERS = {"frag_coord": ("vpos", "VPOS"), "front_facing": ("vface", "VFACE")}


def _input_registers(insts: list[ir.Inst], program: ir.Program, profile: Profile) -> int:
    """Distinct varyings read (t0-t7 / v0-v9); vPos and vFace are registers of their own."""
    names = {i.attrs.get("name") for i in insts if i.op == "input"}
    builtins = {name: program.inputs[name].builtin for name in names if name in program.inputs}
    return sum(1 for name in names if builtins.get(name) not in POSITION_REGISTERS)


def _refuse_missing_registers(program: ir.Program, profile: Profile) -> None:
    """gl_FragCoord / gl_FrontFacing in a profile without vPos / vFace: Microsoft's X4502; and
    gl_FragCoord.z / .w where vPos has only .xy (ps_3_0): X5631.

    fxc refuses the semantic itself (``error X4502: invalid ps_2_0 input semantic 'VPOS'``, and
    'VFACE'; ps_2_a and ps_2_b alike): there is no register to read, and smcheck invents no
    varying for it.  ps_3_0's vPos holds the window position's x and y only (``error X5631: z or
    w components of vPos register are not available in this shader version``).  The error points
    at the first read.
    """
    read = None
    for inst in ir.instructions(program.body):
        info = program.inputs.get(inst.attrs.get("name")) if inst.op == "input" else None
        fact, semantic = POSITION_REGISTERS.get(info.builtin if info is not None else None, (None, None))
        if fact is None:
            continue
        if not getattr(profile.limits, fact):
            variable = {"VPOS": "gl_FragCoord", "VFACE": "gl_FrontFacing"}[semantic]
            raise SmcheckError.at(inst.span, f"invalid {profile.name} input semantic '{semantic}': {variable} needs "
                                  f"the {semantic[0].lower()}{semantic[1:].capitalize()} register, which only "
                                  "ps_3_0 has (X4502)", code="X4502")
        read = _components_read(program.body) if read is None else read
        if semantic == "VPOS" and not profile.limits.vpos_zw and read.get(id(inst.result), set()) & {2, 3}:
            raise SmcheckError.at(inst.span, f"gl_FragCoord.z and .w are not available in {profile.name}: its vPos "
                                  "register holds the window x and y only (X5631)", code="X5631")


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
