"""Direct3D 9 pixel-shader assembly from the IR, so Microsoft's validator can check what smcheck counts.

:func:`emit_asm` prints a ps_2_0 / ps_2_x (ps_2_a, ps_2_b) / ps_3_0 listing of exactly the program
the cost model counts: version line, constant table comments, ``def``/``defi``, ``dcl`` of inputs and
samplers, the instructions, and a trailing comment with smcheck's own count::

    %1:2 = input texCoord                    ps_2_0
    %2:4 = texld normalMap, %1          ->   dcl t0.xy
    output color0, %2                        dcl_2d s0
                                             texld r0, t0, s0
                                             mov oC0, r0
                                             // smcheck: 2 slots (1 texture, 1 arithmetic)

Registers come from ``regalloc``: its live ranges, packed with its best-fit rule, plus the layout
facts the cost model leaves out (a texel sits at its own components, ``nrm``/``crs``/``sincos``
write fixed components, ps_2_x ``texld`` writes the whole register).  Where the profile's operand
rules need more than the IR says (a swizzle ps_2_0 cannot express, a second ``c#`` or ``t#`` in one
instruction, ``texld`` from a swizzled register, ``mov oC0`` from a swizzled source), the emitter
adds ``mov``s and counts them as *legalisation* in a second trailing comment, so a listing's
Microsoft count minus that number is what smcheck counts.  docs/emit-asm.md lists every rule.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Iterable

from smcheck.ir import nodes as ir
from smcheck.d3d9.cost import count, hardware_counter_items
from smcheck.diagnostics import SmcheckError, Span
from smcheck.ir.nodes import Const, Inst, Src, Value
from smcheck.ir.ops import COMPARE_OPS, OPS, TEXTURE_OPS
from smcheck.d3d9.profiles import Profile, get_profile
from smcheck.d3d9.regalloc import LiveRange, live_ranges
from smcheck.d3d9.scene_budget import sampled_names

XYZW = "xyzw"
# ps_2_0 / ps_2_b source swizzles (M-swz): four fixed patterns and the four replicates
SM2_SWIZZLES = ((0, 1, 2, 3), (1, 2, 0, 3), (2, 0, 1, 3), (3, 2, 1, 0),
                (0, 0, 0, 0), (1, 1, 1, 1), (2, 2, 2, 2), (3, 3, 3, 3))
SINCOS_CONSTS = ((-1.5500992e-06, -2.1701389e-05, 0.0026041667, 0.00026041668),
                 (-0.020833334, -0.125, 1.0, 0.5))  # D3DSINCOSCONST1 / 2 (SM2 sincos only)

SAMPLER_DCL = {"2d": "dcl_2d", "cube": "dcl_cube", "3d": "dcl_volume"}
OUTPUT_REG = {"color0": "oC0", "color1": "oC1", "color2": "oC2", "color3": "oC3", "depth": "oDepth"}
REP_MAX = 255


def emit_asm(program: ir.Program, profile: str | Profile) -> str:
    """The assembly listing of ``program`` for ``profile`` (see the module docstring)."""
    return _Emitter(program, profile).run()


# ---------------------------------------------------------------- operands
@dataclass(frozen=True)
class Operand:
    """A register read: value component k comes from register component ``comps[k]``."""

    reg: str
    comps: tuple[int, ...]
    neg: bool = False
    abs: bool = False

    @property
    def file(self) -> str:  # 'r', 't', 'v', 'c', 'vPos', 'vFace'
        return self.reg if self.reg in ("vPos", "vFace") else self.reg.rstrip("0123456789")

    def at(self, k: int) -> int:
        return self.comps[k] if len(self.comps) > 1 else self.comps[0]


@dataclass
class Line:
    text: str
    depth: int = 0
    legal: str | None = None  # why a legalisation mov was added (not charged by the cost model)


# ---------------------------------------------------------------- numbering (mirrors regalloc)
@dataclass
class _Facts:
    position: dict = field(default_factory=dict)  # id(Inst/If/Loop) -> read position 2i
    producer: dict = field(default_factory=dict)  # Value -> Inst
    uses: dict = field(default_factory=dict)  # Value -> [(position, Src, reader)]
    block_of: dict = field(default_factory=dict)  # id(Inst) -> id(Block)
    local_access: dict = field(default_factory=dict)  # Local -> [(position, is_store)]
    alias: dict = field(default_factory=dict)  # load result -> (Local, element)


def _number(program: ir.Program) -> _Facts:
    facts = _Facts()
    pos = 0

    def read(src: Src, reader) -> None:
        if isinstance(src.ref, Value):
            if src.ref in facts.alias:
                local = facts.alias[src.ref][0]
                facts.local_access.setdefault(local, []).append((pos, False))
            facts.uses.setdefault(src.ref, []).append((pos, src, reader))

    def block(blk: ir.Block) -> None:
        nonlocal pos
        for item in blk.items:
            facts.position[id(item)] = pos
            if isinstance(item, Inst):
                facts.block_of[id(item)] = id(blk)
                for src in item.args:
                    read(src, item)
                local = item.attrs.get("local")
                if item.op in ("load", "store") and isinstance(local, ir.Local):
                    facts.local_access.setdefault(local, []).append((pos + (item.op == "store"), item.op == "store"))
                    if item.op == "load" and item.result is not None:
                        facts.alias[item.result] = (local, _const_index(item))
                if item.result is not None:
                    facts.producer[item.result] = item
                pos += 2
            elif isinstance(item, ir.If):
                read(item.cond, item)
                pos += 2
                block(item.then)
                block(item.otherwise)
            elif isinstance(item, ir.Loop):
                pos += 2
                block(item.body)
                block(item.continuing)
                pos += 2

    block(program.body)
    return facts


def _const_index(inst: Inst) -> int:
    """The constant array element a load/store addresses (0 for scalars and vectors)."""
    index_args = inst.args[1:] if inst.op == "store" else inst.args
    if not index_args:
        return 0
    ref = index_args[0].ref
    if isinstance(ref, Const):
        return int(ref.values[index_args[0].components[0]])
    raise SmcheckError.at(inst.span, "a dynamically indexed local array has no D3D9 pixel-shader form (temps "
                                     "cannot be indexed)", code="E-emit-asm")


def _read_comps(value: Value, facts: _Facts) -> tuple[int, ...]:
    comps = {c for _, src, _ in facts.uses.get(value, []) for c in src.components}
    return tuple(sorted(comps)) if comps else tuple(range(value.width))


# ---------------------------------------------------------------- register layout
class _Layout:
    """Where every temp lives: Value -> (register, component per value component); Local -> comps."""

    def __init__(self, program: ir.Program, profile: Profile, facts: _Facts):
        self.program, self.profile, self.facts = program, profile, facts
        self.full = profile.limits.texture_write_full
        self.value_at: dict[Value, tuple[int, dict[int, int]]] = {}
        self.local_at: dict = {}  # Local or (Local, element, chunk) -> (register, comps)
        self.direct_output: dict[Value, str] = {}  # ps_3_0: the producer writes oC#/oDepth itself
        self.coalesced: dict[Value, tuple] = {}  # Value -> (local owner, {value comp: local comp})
        self.vec_member: dict[Value, tuple] = {}  # Value -> (vec result, {value comp: vec comp})
        self.occupied: list[list[list[tuple[float, float]]]] = []  # reg -> comp -> [(start, end)]
        self.registers = 0
        self._plan()

    # -- planning
    def _plan(self) -> None:
        ranges = {r.owner: r for r in live_ranges(self.program, self.full)}
        if self.profile.cost("output").slots == 0:  # any instruction may write oC# (as cost.py charges)
            self._direct_outputs(ranges)
        self._coalesce_stores(ranges)
        self._coalesce_vecs(ranges)
        for rng in sorted(ranges.values(), key=lambda r: (r.start, -(r.width + r.spill))):
            self._place(rng)
        self.registers = len(self.occupied)

    def _direct_outputs(self, ranges: dict) -> None:
        for inst in ir.instructions(self.program.body):
            if inst.op != "output" or not isinstance(inst.args[0].ref, Value):
                continue
            src, value = inst.args[0], inst.args[0].ref
            producer = self.facts.producer.get(value)
            single = len(self.facts.uses.get(value, [])) == 1
            identity = src.swizzle is None and not src.neg and not src.abs
            writable = producer is not None and OPS[producer.op].writes_in_place
            width_ok = inst.attrs.get("target") != "depth" and value.width == 4
            if single and identity and writable and width_ok and value in ranges and inst.attrs["target"] in OUTPUT_REG:
                self.direct_output[value] = OUTPUT_REG[inst.attrs["target"]]
                del ranges[value]

    def _coalesce_stores(self, ranges: dict) -> None:
        """A computed value stored to a local is written straight into the local's register."""
        for inst in ir.instructions(self.program.body):
            if inst.op != "store" or not isinstance(inst.args[0].ref, Value):
                continue
            local, src, value = inst.attrs["local"], inst.args[0], inst.args[0].ref
            if local.array or local.width > 4 or value not in ranges or value in self.coalesced:
                continue
            producer = self.facts.producer.get(value)
            if producer is None or not OPS[producer.op].writes_in_place:
                continue
            if src.neg or src.abs or self.facts.block_of.get(id(producer)) != self.facts.block_of.get(id(inst)):
                continue
            mask = inst.attrs.get("mask") or tuple(range(local.width))
            mapping = {}
            for k, comp in enumerate(src.components):
                if mapping.get(comp, mask[k]) != mask[k]:
                    break
                mapping[comp] = mask[k]
            else:
                if not set(_read_comps(value, self.facts)) <= set(mapping):
                    continue
                if OPS[producer.op].fixed_layout and any(c != m for c, m in mapping.items()):
                    continue
                if self.full and producer.op in TEXTURE_OPS:
                    continue
                if self._store_is_safe(value, local, inst, ranges[value]):
                    self.coalesced[value] = (local, mapping)
                    rng = ranges.pop(value)
                    own = ranges[local]
                    own.start, own.end = min(own.start, rng.start), max(own.end, rng.end)

    def _coalesce_vecs(self, ranges: dict) -> None:
        """A computed value only a ``vec`` reads is written straight into the vec's components."""
        for inst in ir.instructions(self.program.body):
            if inst.op != "vec" or inst.result not in ranges:
                continue
            position = 0
            for src in inst.args:
                first, position = position, position + src.width
                value = src.ref
                if not isinstance(value, Value) or value not in ranges or value in self.coalesced:
                    continue
                producer = self.facts.producer.get(value)
                uses = self.facts.uses.get(value, [])
                if producer is None or not OPS[producer.op].writes_in_place or OPS[producer.op].fixed_layout:
                    continue
                if src.neg or src.abs or len(uses) != 1 or len(set(src.components)) != src.width:
                    continue
                mapping = {c: first + k for k, c in enumerate(src.components)}
                self.vec_member[value] = (inst.result, mapping)
                rng = ranges.pop(value)
                ranges[inst.result].start = min(ranges[inst.result].start, rng.start)

    def _store_is_safe(self, value: Value, local: ir.Local, store: Inst, rng: LiveRange) -> bool:
        define, at = rng.start, self.facts.position[id(store)] + 1
        for pos, is_store in self.facts.local_access.get(local, []):
            if define < pos < at:
                return False  # the local is read or written while the value already sits in it
            if is_store and at < pos <= rng.end:
                return False  # overwritten while the value is still read
        return True

    def _place(self, rng: LiveRange) -> None:
        owner = rng.owner
        if isinstance(owner, Value):
            producer = self.facts.producer[owner]
            read = _read_comps(owner, self.facts)
            fixed = OPS[producer.op].fixed_layout
            clobber = set(range(4)) if (self.full and producer.op in TEXTURE_OPS) else set()
            if producer.op == "sincos" and self.profile.shader_model == 2:
                clobber = {0, 1, 2}  # the SM2 macro overwrites .z and the unwritten of .x/.y
            if producer.op == "nrm":
                clobber = {0, 1, 2}  # nrm's write mask must be .xyz
            need = tuple(read) if fixed else len(read)
            reg, comps = self._find(rng.start, need, clobber, avoid=self._source_registers(producer))
            self._occupy(reg, comps, rng.start, rng.end)
            for c in clobber - set(comps):
                self._occupy(reg, (c,), rng.start, rng.start + 1)
            self.value_at[owner] = (reg, dict(zip(read, comps)))
        else:
            reg, comps = self._find(rng.start, rng.width, set())
            self._occupy(reg, comps, rng.start, rng.end)
            self.local_at[owner] = (reg, comps)

    def _source_registers(self, producer: Inst) -> set[int]:
        """Registers ``producer``'s result must not share (``OpDef.dst_not_src``: nrm, crs, sincos
        sources; pow's 2nd; lrp's 1st / 3rd)."""
        srcs = [producer.args[i] for i in OPS[producer.op].dst_not_src]
        regs = set()
        for src in srcs:
            if isinstance(src.ref, Value) and src.ref in self.value_at:
                regs.add(self.value_at[src.ref][0])
            elif isinstance(src.ref, Value) and src.ref in self.facts.alias:
                local, element = self.facts.alias[src.ref]
                placed = self.local_at.get((local, element, 0) if local.array else local)
                if placed:
                    regs.add(placed[0])
        return regs

    def _find(self, start: float, need, clobber: set, end: float | None = None,
              avoid: set[int] = frozenset()) -> tuple[int, tuple[int, ...]]:
        """Best fit (fewest free components) as regalloc packs; ``need`` is a count or exact comps."""
        best, best_free = None, 5
        for reg in range(len(self.occupied)):
            if reg in avoid:
                continue
            free = [c for c in range(4) if self._free(reg, c, start, end)]
            wanted = set(need) if isinstance(need, tuple) else set()
            if not (wanted | clobber) <= set(free) or (isinstance(need, int) and len(free) < need):
                continue
            if len(free) < best_free:
                best, best_free = reg, len(free)
        if best is None:
            self.occupied.append([[], [], [], []])
            best = len(self.occupied) - 1
        free = [c for c in range(4) if self._free(best, c, start, end)]
        comps = tuple(need) if isinstance(need, tuple) else tuple(free[:need])
        return best, comps

    def _free(self, reg: int, comp: int, start: float, end: float | None) -> bool:
        for s, e in self.occupied[reg][comp]:
            if end is None and e > start:  # a live range: free once the old one's last read passed
                return False
            if end is not None and s <= end + 1 and e >= start:  # a scratch: nothing live across it,
                return False  # nor the result the instruction is about to write
        return True

    def _occupy(self, reg: int, comps: Iterable[int], start: float, end: float) -> None:
        for c in comps:
            self.occupied[reg][c].append((start, end))

    def scratch(self, position: int, comps: tuple[int, ...], avoid: set[int] = frozenset()) -> int:
        """A register whose ``comps`` are free around the instruction read at ``position``."""
        for reg in range(len(self.occupied)):
            if reg not in avoid and all(self._free(reg, c, position - 0.5, position) for c in comps):
                break
        else:
            self.occupied.append([[], [], [], []])
            reg = len(self.occupied) - 1
        self._occupy(reg, comps, position - 0.5, position)
        return reg


# ---------------------------------------------------------------- constants
class _Constants:
    """c# registers: uniforms first (Program.uniforms order, read ones only), then ``def`` literals."""

    def __init__(self, program: ir.Program, groups: list[set[float]], sincos: bool):
        read = {i.attrs.get("name") for i in ir.instructions(program.body) if i.op == "uniform"}
        self.uniform_base: dict[str, int] = {}
        nxt = 0
        for name, info in program.uniforms.items():
            if name in read:
                self.uniform_base[name] = nxt
                nxt += info.registers
        self.first_def = nxt
        self.defs: list[list[float]] = []
        self.where: dict[float, tuple[int, int]] = {}
        for group in sorted(groups, key=len, reverse=True):
            self._pack(group)
        self.sincos_regs: tuple[int, int] | None = None
        if sincos:
            base = self.first_def + len(self.defs)
            self.defs += [list(SINCOS_CONSTS[0]), list(SINCOS_CONSTS[1])]
            self.sincos_regs = (base, base + 1)

    def _pack(self, group: set[float]) -> None:
        missing = [v for v in sorted(group) if _key(v) not in self.where]
        if not missing:
            return
        homes = {self.where[_key(v)][0] for v in group if _key(v) in self.where}
        candidates = list(homes) if len(homes) == 1 else []
        candidates += [r for r in range(len(self.defs)) if r not in candidates]
        for reg in candidates:
            if len(self.defs[reg]) + len(missing) <= 4:
                break
        else:
            self.defs.append([])
            reg = len(self.defs) - 1
        for v in missing:
            if len(self.defs[reg]) == 4:  # the group does not fit one register: the port rule adds a mov
                self.defs.append([])
                reg = len(self.defs) - 1
            self.where[_key(v)] = (reg, len(self.defs[reg]))
            self.defs[reg].append(v)

    def literal(self, values: tuple[float, ...], neg: bool) -> list[Operand]:
        """Operands reading ``values``; more than one when they sit in different registers."""
        by_reg: dict[int, list[int]] = {}
        for v in values:
            if _key(v) not in self.where:  # a constant only an expansion needs
                self._pack({_key(v)})
        comps: list[tuple[int, int]] = [self.where[_key(v)] for v in values]
        regs = {r for r, _ in comps}
        if len(regs) == 1:
            reg = regs.pop()
            return [Operand(f"c{self.first_def + reg}", tuple(c for _, c in comps), neg)]
        for r, c in comps:
            by_reg.setdefault(r, []).append(c)
        return [Operand(f"c{self.first_def + r}", tuple(c for rr, c in comps if rr == r), neg) for r in by_reg]

    def def_lines(self) -> list[str]:
        lines = []
        for i, values in enumerate(self.defs):
            padded = values + [0.0] * (4 - len(values))
            lines.append(f"def c{self.first_def + i}, " + ", ".join(_num(v) for v in padded))
        return lines


def _key(v: float) -> float:
    return float(v) + 0.0  # -0.0 and 0.0 share a slot


def _num(v: float) -> str:
    if v == int(v) and abs(v) < 1e16:
        return str(int(v))
    text = repr(float(v))
    return text


# ---------------------------------------------------------------- the emitter
class _Emitter:
    def __init__(self, program: ir.Program, profile: str | Profile):
        self.prof = get_profile(profile)
        self.program, self.profile = program, self.prof.name
        self.sm3 = self.prof.shader_model == 3  # SM3 register files and operand rules
        self.facts = _number(program)
        self.layout = _Layout(program, self.prof, self.facts)
        self.branch_only = _branch_only_compares(program.body) if self.prof.rules.compare_folds_into_branch else set()
        # the loop counter's load / compare / exit / step that ``rep i#`` does in hardware (cost.py)
        self.hardware_counted = hardware_counter_items(program.body) if self.prof.limits.loops else set()
        self.consts = _Constants(program, self._literal_groups(),
                                 sincos=not self.sm3 and any(i.op == "sincos" for i in ir.instructions(program.body)))
        self.inputs = self._input_registers()
        self.samplers = self._sampler_registers()
        self.lines: list[Line] = []
        self.depth = 0
        self.loops = 0
        self.abs_done: set = set()
        self.inputs_moved: set[str] = set()  # t# / v# the input-port rule copied (cost.py charges each once)
        self.position = 0
        self.rep_counts: list[int] = []
        self.saved: list[str] = []  # charged copies the listing did not need (1 slot each)
        self.counts = count(program, self.prof)  # what smcheck charges; the listing adds the rest

    # -- tables
    def _literal_groups(self) -> list[set[float]]:
        groups = []
        for item in ir.walk(self.program.body):
            srcs = item.args if isinstance(item, Inst) else ((item.cond,) if isinstance(item, ir.If) else ())
            values = {_key(v) for s in srcs if isinstance(s.ref, Const) for v in _values(s)}
            if isinstance(item, Inst) and item.op in COMPARE_OPS and id(item.result) not in self.branch_only:
                values |= {0.0, 1.0}
            if isinstance(item, Inst) and item.op == "input" and self.sm3 and \
                    self.program.inputs[item.attrs["name"]].builtin == "front_facing":
                values |= {0.0, 1.0}
            if values:
                groups.append(values)
        return groups

    def _input_registers(self) -> dict[str, str]:
        read = {i.attrs.get("name") for i in ir.instructions(self.program.body) if i.op == "input"}
        regs, n = {}, 0
        for name, info in self.program.inputs.items():
            if name not in read:
                continue
            if self.sm3 and info.builtin == "frag_coord":
                regs[name] = "vPos"
            elif self.sm3 and info.builtin == "front_facing":
                regs[name] = "vFace"
            else:
                regs[name] = f"{'v' if self.sm3 else 't'}{n}"
                n += 1
        return regs

    def _sampler_registers(self) -> dict[str, int]:
        read = sampled_names(self.program)
        return {name: n for n, name in enumerate(s for s in self.program.samplers if s in read)}

    # -- driver
    def run(self) -> str:
        self.block(self.program.body)
        head = [self.prof.assembly_version]
        head += [f"// {name} c{base}" + (f"-c{base + self.program.uniforms[name].registers - 1}"
                                         if self.program.uniforms[name].registers > 1 else "")
                 for name, base in self.consts.uniform_base.items()]
        head += [f"// {name} s{n}" for name, n in self.samplers.items()]
        head += self.consts.def_lines()
        if self.loops:
            head += [f"defi i{n}, {count_}, 0, 0, 0" for n, count_ in enumerate(self.rep_counts)]
        head += self._dcl_lines()
        body = ["  " * ln.depth + ln.text for ln in self.lines]
        c = self.counts
        tail = [f"// smcheck: {c.total} slots ({c.texture} texture, {c.arithmetic} arithmetic)"]
        legal = [ln for ln in self.lines if ln.legal]
        if legal or self.saved:
            reasons = ", ".join([f"{n} {why}" for why, n in _tally([ln.legal for ln in legal])] +
                                [f"-{n} {why}" for why, n in _tally(self.saved)])
            slots = sum(self.slots_of(ln.text) for ln in legal) - len(self.saved) * self.prof.cost("copy").slots
            tail.append(f"// emit_asm: {slots} legalisation slots not in that count ({reasons})")
        return "\n".join(head + body + tail) + "\n"

    _rep_counts: list[int]

    def _dcl_lines(self) -> list[str]:
        lines = []
        for name, reg in self.inputs.items():
            width = self.program.inputs[name].width
            if reg == "vFace":
                lines.append("dcl vFace")
            elif reg == "vPos":
                lines.append("dcl vPos.xy")
            elif self.sm3:
                index = reg[1:]
                lines.append(f"dcl_texcoord{index if index != '0' else ''} {reg}.{XYZW[:width]}")
            else:
                lines.append(f"dcl {reg}.{XYZW[:width]}")
        for name, n in self.samplers.items():
            lines.append(f"{SAMPLER_DCL[self.program.samplers[name].dim]} s{n}")
        return lines

    def slots_of(self, text: str) -> int:
        opcode = text.split()[0].split("_")[0]
        return self.prof.cost(opcode).slots

    def out(self, text: str, legal: str | None = None) -> None:
        self.lines.append(Line(text, self.depth, legal))

    # -- structure
    def block(self, block: ir.Block) -> None:
        for item in block.items:
            self.position = self.facts.position[id(item)]
            if id(item) in self.hardware_counted:
                continue
            if isinstance(item, Inst):
                self.inst(item)
            elif isinstance(item, ir.If):
                self.if_(item)
            elif isinstance(item, ir.Loop):
                self.loop(item)
            elif isinstance(item, ir.Break):
                self.out("break")
            elif isinstance(item, ir.Return):
                if self.depth:
                    raise self.fail(item.span, "a return inside flow control has no ps_3_0 form here")
            else:
                raise self.fail(item.span, "continue has no D3D9 instruction; the passes must remove it")

    def if_(self, node: ir.If) -> None:
        is_break = len(node.then.items) == 1 and isinstance(node.then.items[0], ir.Break) and not node.otherwise.items
        head = self.condition(node.cond, "break" if is_break else "if")
        self.out(head)
        if is_break:
            return
        self.depth += 1
        self.block(node.then)
        if node.otherwise.items:
            self.depth -= 1
            self.out("else")
            self.depth += 1
            self.block(node.otherwise)
        self.depth -= 1
        self.out("endif")

    def condition(self, cond: Src, keyword: str) -> str:
        """``if_lt a, b`` for a compare only branches read, else ``if_ne x, -x`` (x != 0)."""
        ref = cond.ref
        if isinstance(ref, Value) and id(ref) in self.branch_only:
            compare = self.facts.producer[ref]
            a, b = (self.scalar_operand(s) for s in compare.args)
            return f"{keyword}_{OPS[compare.op].compare} {self.fmt(a, (0,))}, {self.fmt(b, (0,))}"
        x = self.scalar_operand(Src(ref, cond.swizzle))
        return f"{keyword}_ne {self.fmt(x, (0,))}, {self.fmt(_negated(x), (0,))}"

    def loop(self, node: ir.Loop) -> None:
        if not hasattr(self, "_rep_counts"):
            self.rep_counts = []
        trips = node.trip_count if node.trip_count is not None else node.max_trips
        trips = REP_MAX if trips is None else min(trips, REP_MAX)
        if trips in self.rep_counts:
            index = self.rep_counts.index(trips)
        else:
            index = len(self.rep_counts)
            self.rep_counts.append(trips)
        self.loops += 1
        self.out(f"rep i{index}")
        self.depth += 1
        self.block(node.body)
        self.block(node.continuing)
        self.depth -= 1
        self.out("endrep")

    def fail(self, span: Span | None, message: str) -> SmcheckError:
        return SmcheckError.at(span, f"cannot emit {self.profile} assembly: {message}", code="E-emit-asm")

    # -- operands
    def operand(self, src: Src) -> list[Operand]:
        """Where ``src`` is read from; a literal split over two def registers gives two operands."""
        if isinstance(src.ref, Const):
            return self.consts.literal(tuple(_values(src)), src.neg)
        value = src.ref
        if value in self.facts.alias:
            local, element = self.facts.alias[value]
            reg, comps = self.layout.local_at[(local, element, 0) if local.array else local]
            base = Operand(f"r{reg}", comps)
        elif value in self.layout.coalesced:
            local, mapping = self.layout.coalesced[value]
            reg, comps = self.layout.local_at[local]
            base = Operand(f"r{reg}", tuple(comps[mapping[c]] if c in mapping else 0 for c in range(value.width)))
        elif value in self.layout.vec_member:
            whole, mapping = self.layout.vec_member[value]
            reg, at = self.layout.value_at[whole]
            base = Operand(f"r{reg}", tuple(at.get(mapping.get(c, -1), 0) for c in range(value.width)))
        else:
            base = self.value_operand(value)
        comps = tuple(base.at(c) for c in src.components)
        return [Operand(base.reg, comps, src.neg, src.abs)]

    def value_operand(self, value: Value) -> Operand:
        producer = self.facts.producer[value]
        if producer.op == "input":
            reg = self.inputs[producer.attrs["name"]]
            if reg == "vFace":
                return self.front_facing()
            return Operand(reg, tuple(range(value.width)))
        if producer.op == "uniform":
            if len(producer.args) > 0:
                raise self.fail(producer.span, "a dynamically indexed uniform array needs relative addressing")
            base = self.consts.uniform_base[producer.attrs["name"]] + int(producer.attrs.get("register", 0))
            return Operand(f"c{base}", tuple(range(value.width)))
        if value not in self.layout.value_at:
            raise self.fail(producer.span, f"value {value!r} of `{producer.op}` has no register")
        reg, mapping = self.layout.value_at[value]
        return Operand(f"r{reg}", tuple(mapping.get(c, 0) for c in range(value.width)))

    def front_facing(self) -> Operand:
        """gl_FrontFacing is 1/0, vFace a sign: ``cmp`` it into a temp at each read."""
        one, zero = (self.consts.literal((v,), False)[0] for v in (1.0, 0.0))
        reg = self.layout.scratch(self.position, (0,))
        self.out(f"cmp r{reg}.x, vFace, {self.fmt(one, (0,))}, {self.fmt(zero, (0,))}", legal="vFace select")
        return Operand(f"r{reg}", (0,))

    def scalar_operand(self, src: Src) -> Operand:
        ops = self.operand(src)
        return self.fix_abs(ops[0]) if len(ops) == 1 else self.gather(ops, src, (0,))

    def fix_abs(self, op: Operand) -> Operand:
        """ps_2_x has no _abs source modifier: one ``abs`` (charged once per value by the cost model)."""
        if not op.abs or self.prof.rules.abs_modifier:
            return op
        comps = tuple(sorted(set(op.comps)))
        reg = self.layout.scratch(self.position, comps)
        key = (op.reg, comps)
        legal = "abs again" if key in self.abs_done else None
        self.abs_done.add(key)
        self.componentwise("abs", (Operand(op.reg, comps),), f"r{reg}", comps, legal=legal)
        return Operand(f"r{reg}", op.comps, op.neg)

    def gather(self, ops: list[Operand], src: Src, layout: tuple[int, ...]) -> Operand:
        """A literal spread over two def registers: copy it into one temp."""
        reg = self.layout.scratch(self.position, layout)
        values = list(_values(src))
        for op in ops:
            wanted = tuple(layout[k] for k, v in enumerate(values)
                           if self.consts.where[_key(v)][0] + self.consts.first_def == int(op.reg[1:]))
            self.componentwise("mov", (Operand(op.reg, op.comps),), f"r{reg}", wanted, legal="literal gather")
        return Operand(f"r{reg}", layout, src.neg)

    def source(self, src: Src, layout: tuple[int, ...]) -> Operand:
        ops = self.operand(src)
        if len(ops) > 1:
            return self.gather(ops, src, layout)
        return self.fix_abs(ops[0])

    # -- formatting
    def fmt(self, op: Operand, positions: tuple[int, ...], swizzle: tuple[int, ...] | None = None) -> str:
        """``op`` read into destination components ``positions`` (value component k -> positions[k])."""
        text = op.reg
        if op.abs:
            text += "_abs"
        if op.reg != "vFace":
            if swizzle is None:
                swizzle = self.swizzle_for(op, positions)
            text += _swizzle_text(swizzle)
        return ("-" if op.neg else "") + text

    def swizzle_for(self, op: Operand, positions: tuple[int, ...]) -> tuple[int, ...]:
        want = {p: op.at(k) for k, p in enumerate(positions)}
        return _complete_swizzle(want, self.arbitrary) or tuple(want.get(i, want[min(want)]) for i in range(4))

    @property
    def arbitrary(self) -> bool:
        return self.prof.limits.arbitrary_swizzle

    def legal_swizzle(self, op: Operand, positions: tuple[int, ...]) -> bool:
        want = {p: op.at(k) for k, p in enumerate(positions)}
        return _complete_swizzle(want, self.arbitrary) is not None

    # -- destinations
    def destination(self, inst: Inst) -> tuple[str, tuple[int, ...]]:
        """(register, component per value component) of ``inst``'s result."""
        value = inst.result
        if value in self.layout.direct_output:
            return self.layout.direct_output[value], tuple(range(value.width))
        if value in self.layout.coalesced:
            local, mapping = self.layout.coalesced[value]
            reg, comps = self.layout.local_at[local]
            return f"r{reg}", tuple(comps[mapping[c]] if c in mapping else -1 for c in range(value.width))
        if value in self.layout.vec_member:
            whole, mapping = self.layout.vec_member[value]
            reg, at = self.layout.value_at[whole]
            return f"r{reg}", tuple(at.get(mapping[c], -1) if c in mapping else -1 for c in range(value.width))
        reg, mapping = self.layout.value_at[value]
        return f"r{reg}", tuple(mapping.get(c, -1) for c in range(value.width))

    # -- instructions
    def inst(self, inst: Inst) -> None:
        op = inst.op
        encoding = OPS[op].encoding
        if encoding == "register":  # the value already sits in its register
            return
        if inst.result is not None and id(inst.result) in self.branch_only:
            return  # folded into if_comp / break_comp
        if encoding in ("store", "output", "kill"):
            return {"store": self.store, "output": self.output, "kill": self.texkill}[encoding](inst)
        if not _read_comps(inst.result, self.facts) and inst.result not in self.layout.direct_output:
            return
        reg, dst = self.destination(inst)
        live = [(k, d) for k, d in enumerate(dst) if d >= 0]
        if not live:
            return
        if encoding == "componentwise":
            srcs = tuple(self.source(a, dst) for a in inst.args)
            self.componentwise(op, srcs, reg, dst, inst=inst)
            return
        encoder = {"compare": self.compare, "scalar": self.scalar, "dot": self.dot, "fixed3": self.fixed3,
                   "sincos": self.sincos, "texture": self.texture, "vec": self.vec}.get(encoding)
        if encoder is None:
            raise self.fail(inst.span, f"no instruction for IR op `{op}` (encoding {encoding})")
        encoder(inst, reg, dst)

    def mods(self, inst: Inst | None) -> str:
        if inst is None:
            return ""
        return ("_sat" if inst.sat else "") + ("_pp" if inst.partial else "")

    def componentwise(self, op: str, srcs: tuple[Operand, ...], reg: str, dst: tuple[int, ...],
                      inst: Inst | None = None, legal: str | None = None) -> None:
        """``op reg.mask, srcs`` split into groups of components that legal swizzles can feed."""
        live = [(k, d) for k, d in enumerate(dst) if d >= 0]
        srcs = tuple(self.ports(srcs, dst))
        if op == "lrp":  # the validator refuses dst == src0 / src2
            srcs = tuple(self.materialize(s, dst, "lrp operand") if s.reg == reg and i != 1 else s
                         for i, s in enumerate(srcs))
        groups = _hazard_free_groups(self.swizzle_groups(srcs, live), srcs, reg)
        if groups is None:  # the split instructions would overwrite each other's sources: copy them first
            srcs = tuple(self.materialize(s, dst, "swizzle cycle") if s.reg == reg else s for s in srcs)
            groups = self.swizzle_groups(srcs, live)
        if op == "mov" and not self.mods(inst) and all(
                srcs[0].reg == reg and srcs[0].at(k) == d and not srcs[0].neg and not srcs[0].abs for k, d in live):
            return  # already in place
        for n, group in enumerate(groups):
            mask = "".join(XYZW[d] for _, d in sorted(group, key=lambda kd: kd[1]))
            parts = []
            for s in srcs:
                sub = Operand(s.reg, tuple(s.at(k) for k, _ in group), s.neg, s.abs)
                parts.append(self.fmt(sub, tuple(d for _, d in group)))
            self.out(f"{op}{self.mods(inst)} {reg}{_mask_text(mask)}, {', '.join(parts)}",
                     legal=legal or ("swizzle split" if n else None))

    def swizzle_groups(self, srcs: tuple[Operand, ...], live: list[tuple[int, int]]) -> list[list[tuple[int, int]]]:
        if self.arbitrary or all(self.legal_swizzle(Operand(s.reg, tuple(s.at(k) for k, _ in live)),
                                                    tuple(d for _, d in live)) for s in srcs):
            return [live]
        for size in range(2, len(live) + 1):
            for partition in _partitions(live, size):
                if all(self.group_ok(srcs, g) for g in partition):
                    return partition
        return [[kd] for kd in live]

    def group_ok(self, srcs, group) -> bool:
        return all(self.legal_swizzle(Operand(s.reg, tuple(s.at(k) for k, _ in group)), tuple(d for _, d in group))
                   for s in srcs)

    def ports(self, srcs: Iterable[Operand], layout: tuple[int, ...]) -> list[Operand]:
        """At most one distinct c# (read at most twice) and one distinct t#/v# per instruction."""
        out, seen_c, seen_in, c_reads = [], None, None, 0
        self.port_paid = False
        for s in srcs:
            if s.file == "c":
                c_reads += 1
                if (seen_c is not None and s.reg != seen_c) or c_reads > 2:
                    # cost.py charges one copy per instruction that reads a uniform beside another c#;
                    # literals split over two def registers, or a second copy, are legalisation
                    charged = not self.port_paid and not (self.is_def(s.reg) and self.is_def(seen_c or s.reg))
                    s = self.materialize(s, layout, None if charged else "constant port")
                    self.port_paid |= charged
                else:
                    seen_c = s.reg
            elif s.file in ("t", "v"):
                if seen_in is not None and s.reg != seen_in:
                    why = "input port" if s.reg in self.inputs_moved else None  # a copy not reused
                    self.inputs_moved.add(s.reg)
                    s = self.materialize(s, layout, why)
                else:
                    seen_in = s.reg
            out.append(s)
        return out

    def is_def(self, reg: str) -> bool:
        return int(reg[1:]) >= self.consts.first_def

    def materialize(self, op: Operand, targets: tuple[int, ...], why: str | None) -> Operand:
        """Copy ``op`` into a scratch temp: value component k to component ``targets[k]`` (-1: unused)."""
        if len(op.comps) == 1 or len(targets) != len(op.comps):
            targets = (next((t for t in targets if t >= 0), 0),) if len(op.comps) == 1 else tuple(range(len(op.comps)))
        live = tuple(sorted({t for t in targets if t >= 0}))
        reg = self.layout.scratch(self.position, live)
        self.componentwise("mov", (Operand(op.reg, op.comps, abs=op.abs),), f"r{reg}", targets, legal=why)
        return Operand(f"r{reg}", tuple(t if t >= 0 else live[0] for t in targets), op.neg)

    def compare(self, inst: Inst, reg: str, dst: tuple[int, ...]) -> None:
        """slt/sge: add + cmp; seq/sne: add, (ps_2_x: mul t,t,t), cmp on -|t| or -t*t."""
        positions = tuple(d for d in dst if d >= 0)
        a, b = (self.source(s, positions) for s in inst.args)
        one, zero = (self.consts.literal((v,), False)[0] for v in (1.0, 0.0))
        self.componentwise("add", (a, _negated(b)), reg, dst)
        t = Operand(reg, dst)
        if inst.op in ("slt", "sge"):
            yes, no = (zero, one) if inst.op == "slt" else (one, zero)
            self.componentwise("cmp", (t, yes, no), reg, dst, inst=inst)
            return
        if self.prof.has_abs_modifier:
            test = Operand(reg, dst, neg=True, abs=True)
        else:
            self.componentwise("mul", (t, t), reg, dst)
            test = Operand(reg, dst, neg=True)
        yes, no = (one, zero) if inst.op == "seq" else (zero, one)
        self.componentwise("cmp", (test, yes, no), reg, dst, inst=inst)

    def scalar(self, inst: Inst, reg: str, dst: tuple[int, ...]) -> None:
        """rcp/rsq/exp/log/pow read one component: one instruction per result component."""
        srcs = [self.source(a, tuple(range(a.width))) for a in inst.args]
        live = [(k, d) for k, d in enumerate(dst) if d >= 0]
        if inst.op == "pow" and srcs[1].reg == reg:
            srcs[1] = self.materialize(srcs[1], tuple(range(len(srcs[1].comps))), "pow dst = src1")
        order = _hazard_free_order(live, srcs, reg)
        for k, d in order:
            parts = [self.fmt(s, (d,), (s.at(k),) * 4) for s in srcs]
            self.out(f"{inst.op}{self.mods(inst)} {reg}.{XYZW[d]}, {', '.join(parts)}")

    def dot(self, inst: Inst, reg: str, dst: tuple[int, ...]) -> None:
        width = OPS[inst.op].src_widths[0]  # the components dp2add / dp3 / dp4 multiply
        srcs = [self.source(a, tuple(range(a.width))) for a in inst.args]
        ident = tuple(range(width))
        srcs[:2] = [s if self.legal_swizzle(s, ident[: len(s.comps)] if len(s.comps) > 1 else (0,))
                    else self.materialize(s, ident, "swizzle") for s in srcs[:2]]
        srcs = self.ports(srcs, ident)
        mask = "".join(XYZW[d] for d in sorted(d for d in dst if d >= 0))
        parts = [self.fmt(s, ident) for s in srcs[:2]]
        if inst.op == "dp2add":
            parts.append(self.fmt(srcs[2], (0,), (srcs[2].at(0),) * 4))
        self.out(f"{inst.op}{self.mods(inst)} {reg}{_mask_text(mask)}, {', '.join(parts)}")

    def fixed3(self, inst: Inst, reg: str, dst: tuple[int, ...]) -> None:
        """nrm / crs: result components at their own positions, dst register != source registers."""
        ident = (0, 1, 2)
        srcs = []
        for a in inst.args:
            s = self.source(a, ident)
            if s.reg == reg or not self.legal_swizzle(s, ident) or (inst.op == "crs" and s.comps[:3] != ident):
                s = self.materialize(s, ident, f"{inst.op} operand")
            srcs.append(s)
        srcs = self.ports(srcs, ident)
        mask = "xyz" if inst.op == "nrm" else "".join(XYZW[d] for d in sorted(d for d in dst if d >= 0))
        self.out(f"{inst.op}{self.mods(inst)} {reg}{_mask_text(mask)}, {', '.join(self.fmt(s, ident) for s in srcs)}")

    def sincos(self, inst: Inst, reg: str, dst: tuple[int, ...]) -> None:
        s = self.source(inst.args[0], (0,))
        if s.reg == reg:  # X5423: dst != src
            s = self.materialize(s, (0,), "sincos operand")
        mask = "".join(XYZW[d] for d in sorted(d for d in dst if d >= 0))
        parts = [self.fmt(s, (0,), (s.at(0),) * 4)]
        if self.consts.sincos_regs:
            parts += [f"c{self.consts.first_def + r}" for r in self.consts.sincos_regs]
        self.out(f"sincos{self.mods(inst)} {reg}{_mask_text(mask)}, {', '.join(parts)}")

    def texture(self, inst: Inst, reg: str, dst: tuple[int, ...]) -> None:
        dim = inst.attrs.get("dim", "2d")
        width = 4 if inst.op == "texldp" else (2 if dim == "2d" else 3)
        coord = self.source(inst.args[0], tuple(range(width)))
        ident = tuple(range(width))
        if inst.op in ("texldb", "texldl") and len(inst.args) > 1:
            coord = self.pack_lod(coord, inst.args[1], width)
        elif not self.sm3 and (coord.file not in ("r", "t") or coord.comps[:width] != ident or coord.neg):
            coord = self.materialize(coord, ident, "texld coordinate")
        elif self.sm3 and (coord.file == "c" or coord.neg or coord.abs):
            coord = self.materialize(coord, ident, "texld coordinate")
        sampler = f"s{self.samplers[inst.attrs['sampler']]}"
        packed = inst.op in ("texldb", "texldl") and len(inst.args) > 1
        coord_text = self.fmt(coord, ident) if self.sm3 and not packed else coord.reg  # LOD rides in .w
        mask = "" if not self.sm3 else _mask_text("".join(XYZW[d] for d in sorted(d for d in dst if d >= 0)))
        parts = [coord_text, sampler]
        if inst.op == "texldd":
            for g in inst.args[1:]:
                gop = self.source(g, ident)
                plain = gop.file == "r" and gop.comps[:width] == ident  # ps_2_x: no swizzle on tex* operands
                if gop.file == "c" or gop.neg or gop.abs or (not self.sm3 and not plain):
                    gop = self.materialize(gop, ident, "gradient operand")
                parts.append(self.fmt(gop, ident) if self.sm3 else gop.reg)
        self.out(f"{inst.op}{'_pp' if inst.partial else ''} {reg}{mask}, {', '.join(parts)}")

    def pack_lod(self, coord: Operand, lod: Src, width: int) -> Operand:
        """texldb / texldl read the bias / LOD from coordinate .w: one mov (the cost model's copy)."""
        ident = tuple(range(width))
        lod_op = self.operand(lod)[0]
        plain = coord.file == "r" and coord.comps[:width] == ident and not coord.neg and not coord.abs
        if plain and (lod_op.reg, lod_op.comps, lod_op.neg, lod_op.abs) == (coord.reg, (3,), False, False):
            self.saved.append("LOD already in .w")  # the copy cost.py charges is not needed
            return Operand(coord.reg, (0, 1, 2, 3))
        if plain:
            reg = int(coord.reg[1:])
            if self.layout._free(reg, 3, self.position - 0.5, self.position):
                self.layout._occupy(reg, (3,), self.position - 0.5, self.position)
                target = coord.reg
            else:
                target = None
        else:
            target = None
        if target is None:
            reg = self.layout.scratch(self.position, (0, 1, 2, 3))
            target = f"r{reg}"
            self.componentwise("mov", (coord,), target, ident, legal="texld coordinate")
        self.componentwise("mov", (self.source(lod, (3,)),), target, (3,))
        return Operand(target, (0, 1, 2, 3))

    def vec(self, inst: Inst, reg: str, dst: tuple[int, ...]) -> None:
        """Concatenation: a mov per source into its components (literals together in one mov)."""
        k = 0
        pieces: list[tuple[Src, tuple[int, ...]]] = []
        for a in inst.args:
            pieces.append((a, tuple(dst[k: k + a.width])))
            k += a.width
        literal_done = False
        charged = self.counts.vec_copies.get(id(inst), 0)  # movs cost.py already counts
        for a, comps in pieces:
            live = tuple(c for c in comps if c >= 0)
            if not live:
                continue
            if isinstance(a.ref, Value) and a.ref in self.layout.vec_member:
                continue  # its producer wrote these components already
            src = Src(a.ref, tuple(c for c, d in zip(a.components, comps) if d >= 0), a.neg, a.abs)
            op = self.source(src, live)
            computed = isinstance(a.ref, Value) and OPS[self.facts.producer[a.ref].op].computed
            is_literal = isinstance(a.ref, Const)
            legal = "vec of a computed value" if computed or (is_literal and literal_done) else None
            literal_done |= is_literal
            if charged > 0:  # the first movs are the ones cost.py charges (one per piece it moves)
                legal, charged = None, charged - 1
            self.componentwise("mov", (op,), reg, live, legal=legal)

    def store(self, inst: Inst) -> None:
        src = inst.args[0]
        local = inst.attrs["local"]
        if isinstance(src.ref, Value) and self.layout.coalesced.get(src.ref, (None,))[0] is local:
            return
        element = _const_index(inst)
        owner = (local, element, 0) if local.array else local
        reg, comps = self.layout.local_at[owner]
        mask = inst.attrs.get("mask") or tuple(range(local.width))
        dst = tuple(comps[m] for m in mask)
        computed = isinstance(src.ref, Value) and self.facts.producer.get(src.ref) is not None and \
            OPS[self.facts.producer[src.ref].op].computed
        self.componentwise("mov", (self.source(src, dst),), f"r{reg}", dst,
                           legal="store of a computed value" if computed else None)

    def output(self, inst: Inst) -> None:
        src = inst.args[0]
        if isinstance(src.ref, Value) and src.ref in self.layout.direct_output:
            return
        target = OUTPUT_REG.get(inst.attrs["target"])
        if target is None:
            raise self.fail(inst.span, f"output {inst.attrs['target']} has no register (D3D9 has oC0-oC3, oDepth)")
        op = self.source(src, tuple(range(src.width)))
        computed = isinstance(src.ref, Value) and OPS[self.facts.producer[src.ref].op].computed
        extra = "output of a value read elsewhere" if self.sm3 and computed else None
        if target == "oDepth":
            self.out(f"mov {target}, {self.fmt(op, (0,), (op.at(0),) * 4)}", legal=extra)
            return
        ident = tuple(range(4))
        if not self.sm3 and (op.comps != ident or op.neg or op.abs):
            op = self.materialize(op, ident, "mov oC# source")
        self.out(f"mov {target}, {self.fmt(op, ident)}", legal=extra)

    def texkill(self, inst: Inst) -> None:
        """texkill tests all four components of a whole r#: replicate a narrower value first."""
        src = inst.args[0]
        op = self.source(src, tuple(range(src.width)))
        if self.sm3 and op.file in ("r", "v") and not op.neg and not op.abs:
            self.out(f"texkill {op.reg}{_mask_text(''.join(XYZW[c] for c in sorted(set(op.comps))))}")
            return
        if op.file != "r" or len(op.comps) != 4 or op.comps != (0, 1, 2, 3) or op.neg or op.abs:
            reg = self.layout.scratch(self.position, (0, 1, 2, 3))
            comps = op.comps if len(op.comps) == 4 else (op.comps[0],) * 4
            mov = Operand(op.reg, comps, op.neg, op.abs)
            self.componentwise("mov", (mov,), f"r{reg}", (0, 1, 2, 3), legal="texkill operand")
            op = Operand(f"r{reg}", (0, 1, 2, 3))
        self.out(f"texkill {op.reg}")


# ---------------------------------------------------------------- helpers
def _values(src: Src) -> Iterable[float]:
    vals = src.ref.values
    return [vals[c] for c in src.components] if src.swizzle is not None else list(vals)


def _negated(op: Operand) -> Operand:
    return Operand(op.reg, op.comps, not op.neg, op.abs)


def _mask_text(mask: str) -> str:
    return "" if mask == "xyzw" else "." + mask


def _swizzle_text(swizzle: tuple[int, ...]) -> str:
    sw = list(swizzle)
    if sw == [0, 1, 2, 3]:
        return ""
    if len(set(sw)) == 1:
        return "." + XYZW[sw[0]]
    while len(sw) > 1 and sw[-1] == sw[-2]:
        sw.pop()
    return "." + "".join(XYZW[c] for c in sw)


def _complete_swizzle(want: dict[int, int], arbitrary: bool) -> tuple[int, ...] | None:
    """A full 4-position swizzle agreeing with ``want`` (position -> component), or None."""
    if len(set(want.values())) == 1:
        return (next(iter(want.values())),) * 4  # a replicate is legal everywhere
    if arbitrary:
        last = want[max(want)]
        return tuple(want.get(i, last if i > max(want) else want[min(want)]) for i in range(4))
    for sw in SM2_SWIZZLES:
        if all(sw[p] == c for p, c in want.items()):
            return sw
    return None


def _partitions(items: list, size: int):
    """Every split of ``items`` into ``size`` non-empty groups (items are at most 4)."""
    if size == 1:
        yield [list(items)]
        return
    if len(items) < size:
        return
    first, rest = items[0], items[1:]
    for part in _partitions(rest, size - 1):
        yield [[first]] + part
    for part in _partitions(rest, size):
        for i in range(len(part)):
            yield part[:i] + [[first] + part[i]] + part[i + 1:]


def _hazard_free_groups(groups, srcs, reg):
    """Order split instructions so none overwrites a component that a later one still reads."""
    if len(groups) == 1:
        return groups
    for order in itertools.permutations(groups):
        written: set[int] = set()
        if all(not _reads_written(g, srcs, reg, written) for g in order):
            return list(order)
    return None


def _reads_written(group, srcs, reg, written: set[int]) -> bool:
    clash = any(s.reg == reg and s.at(k) in written for k, _ in group for s in srcs)
    written.update(d for _, d in group)
    return clash


def _hazard_free_order(live, srcs, reg):
    """An order of per-component instructions where none overwrites a component a later one reads."""
    for order in itertools.permutations(live):
        written: set[int] = set()
        ok = True
        for k, d in order:
            if any(s.reg == reg and s.at(k) in written for s in srcs):
                ok = False
                break
            written.add(d)
        if ok:
            return list(order)
    return list(live)


def _branch_only_compares(body: ir.Block) -> set[int]:
    """ids of compare results read only by If conditions (if_comp / break_comp take the operands)."""
    compares = {id(i.result) for i in ir.instructions(body) if i.op in COMPARE_OPS and i.result is not None}
    read_elsewhere = {id(a.ref) for i in ir.instructions(body) for a in i.args}
    as_condition = {id(item.cond.ref) for item in ir.walk(body) if isinstance(item, ir.If)}
    return (compares & as_condition) - read_elsewhere


def _tally(reasons: list[str]) -> list[tuple[str, int]]:
    counts: dict[str, int] = {}
    for r in reasons:
        counts[r] = counts.get(r, 0) + 1
    return sorted(counts.items())


_FLOW_COSTS = {"rep": "loop", "endrep": "endloop", "else": "else", "endif": "endif", "break": "break"}


def listing_slots(text: str, profile: str) -> tuple[int, int]:
    """(arithmetic, texture) slots of a listing, each instruction priced by data/costs.toml.

    This prices the *listing*, not the IR: Microsoft's count of the same text should be exactly this
    (the per-instruction costs were measured with Microsoft's tools).
    """
    prof = get_profile(profile)
    alu = tex = 0
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith(("ps_", "def", "dcl", "//")):
            continue
        opcode = line.split()[0]
        base = opcode.split("_")[0]
        if base in ("if", "break") and "_" in opcode:
            name = "if" if base == "if" else "break_comp"
        else:
            name = _FLOW_COSTS.get(base, base)
        cost = prof.cost(name)
        alu, tex = alu + cost.alu, tex + cost.tex
    return alu, tex


def legalisation_slots(text: str) -> int:
    """The slots a listing adds beyond smcheck's count (its ``// emit_asm:`` line; 0 if none)."""
    import re

    found = re.search(r"^// emit_asm: (-?\d+) legalisation slots", text, re.M)
    return int(found.group(1)) if found else 0


def listing_temps(text: str) -> int:
    """The number of r# registers a listing uses (highest index + 1)."""
    import re

    found = [int(n) for n in re.findall(r"\br(\d+)\b", text)]
    return max(found) + 1 if found else 0
