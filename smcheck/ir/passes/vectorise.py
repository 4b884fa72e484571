"""Vectorising: independent narrow instructions of one op become one wider instruction.

fxc packs work that a shader writes per scalar or per vec2 into vec4 instructions when the
results fit 4 components and every operand can be read through a swizzle: es100_toon's three
threshold subtractions are one ``add r0.xyz, r0.x, c1.yzww``, and the blur kernel's two tap
offsets one ``mad r2, r1, c2.xxyy, v0.xyxy``::

    %6:2 = mad %5, (1.38, 1.38), %1          ->   %6:4 = mad %5.xyxy, (1.38, 1.38, 3.23, 3.23), %1.xyxy
    %13:2 = mad %5, (3.23, 3.23), %1              (readers of the old %13 read %6.zw)

Two instructions pack when they have the same op, one that ``OpDef.packable`` says packs (the
componentwise ALU ops), and the same ``_sat``, and at every operand position
either both read literals (the packed literal concatenates them) or both read the same Value with
the same modifiers (the packed swizzle concatenates theirs).  They must sit in the same block, and
the packed instruction takes the second one's place when nothing between them reads the first, or
else the first one's place when nothing between them computes a source of the second.  Per-component ops (``rcp``, ``exp``, ...) are paid per component anyway and stay.

ps_3_0 only: ps_2_0 reads sources only through .xyzw, .yzxw, .zxyw, .wzyx or a replicate swizzle
(docs/references.md section 1), and its fxc listings of the same shaders keep the scalar instructions.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, If, Inst, Src, Value
from smcheck.ir.ops import OPS
from smcheck.ir.passes.util import PassContext, blocks, compose, const_src, const_values, new_inst, substitute, widen

NAME = "vectorise"
WINDOW = 48  # how far ahead a partner is looked for


def run(program: ir.Program, ctx: PassContext) -> bool:
    if not ctx.vectorise:
        return False
    mapping: dict[Value, Src] = {}
    for block in blocks(program.body):
        _pack_block(block, mapping)
    return substitute(program, mapping) or bool(mapping)  # a mapping is a packing made


def _pack_block(block: Block, mapping: dict[Value, Src]) -> None:
    items = block.items
    stands_for: dict[Value, set[Value]] = {}  # packed result -> the results it replaced
    i = 0
    while i < len(items):
        first = items[i]
        if _candidate(first):
            _read_packed(first, mapping)
            olds = stands_for.get(first.result, {first.result})
            for j in range(i + 1, min(len(items), i + 1 + WINDOW)):
                second = items[j]
                if not _candidate(second) or second.op != first.op:
                    continue
                _read_packed(second, mapping)
                if _reads([second], olds | {first.result}):
                    continue  # depends on the first
                between = items[i + 1:j]
                late = not _reads(between, olds | {first.result})  # the first can wait for the second
                early = not late and not _defines(between, {a.ref for a in second.args})  # or the reverse
                packed = _pack(first, second) if late or early else None
                if packed is not None:
                    wa = first.result.width
                    for old in olds:
                        mapping[old] = _shift(mapping.get(old, Src(first.result)), packed.result, 0)
                    if first.result not in olds:  # an earlier packing's result, read by _read_packed
                        mapping[first.result] = Src(packed.result, tuple(range(wa)))
                    mapping[second.result] = Src(packed.result, tuple(range(wa, packed.result.width)))
                    stands_for[packed.result] = olds | stands_for.get(second.result, {second.result})
                    if late:
                        items[j] = packed
                        del items[i]
                        i -= 1
                    else:
                        items[i] = packed
                        del items[j]
                        i -= 1  # the packed instruction may take a third partner
                    break
        i += 1


def _read_packed(inst: Inst, mapping: dict[Value, Src]) -> None:
    """``inst`` reads the packed results instead of the values they replaced, so that two
    instructions reading two packed neighbours (the four scalar smoothsteps' ``mul_sat`` after
    their ``add`` was packed) read one Value and can pack in turn.  Selects do not chain: fxc
    leaves the flag selects of an if-converted early return scalar (return_in_counted_march in
    tests/test_msvc_behaviours.py: 27 slots, 18 if they chained)."""
    if inst.op == "cmp":
        return
    args = tuple(_resolve(a, mapping) for a in inst.args)
    if args != inst.args:
        inst.args = args


def _resolve(src: Src, mapping: dict[Value, Src]) -> Src:
    while isinstance(src.ref, Value) and src.ref in mapping:
        src = compose(src, mapping[src.ref])
    return src


def _shift(src: Src, packed: Value, offset: int) -> Src:
    """``src`` (a read of an earlier packed result, or of the first itself) re-pointed at ``packed``."""
    return Src(packed, tuple(c + offset for c in src.components))


def _candidate(item) -> bool:
    return isinstance(item, Inst) and OPS[item.op].packable and item.result is not None and item.result.width < 4


def _pack(a: Inst, b) -> Inst | None:
    if not _candidate(b) or b.op != a.op or b.sat != a.sat or b.partial != a.partial or b.attrs or a.attrs:
        return None
    wa, wb = a.result.width, b.result.width
    if wa + wb > 4:
        return None
    args = []
    for x, y in zip(a.args, b.args):
        merged = _merge(widen(x, wa), widen(y, wb))
        if merged is None:
            return None
        args.append(merged)
    packed = new_inst(a.op, args, wa + wb, span=b.span, sat=a.sat)
    packed.partial = a.partial
    return packed


def _merge(x: Src, y: Src) -> Src | None:
    """One Src reading ``x``'s components, then ``y``'s."""
    xv, yv = const_values(x), const_values(y)
    if xv is not None and yv is not None:
        return const_src(list(xv) + list(yv))
    if xv is not None or yv is not None or x.ref is not y.ref or x.neg != y.neg or x.abs != y.abs:
        return None
    return Src(x.ref, x.components + y.components, x.neg, x.abs)


def _defines(items: list, values: set) -> bool:
    """Whether anything in ``items`` (nested blocks included) computes one of ``values``."""
    return any(isinstance(inner, Inst) and inner.result in values
               for item in items for inner in ir.walk(Block([item])))


def _reads(items: list, values: set[Value]) -> bool:
    """Whether anything in ``items`` (nested blocks included) reads one of ``values``."""
    for item in items:
        for inner in ir.walk(Block([item])):
            if isinstance(inner, Inst) and any(a.ref in values for a in inner.args):
                return True
            if isinstance(inner, If) and inner.cond.ref in values:
                return True
    return False
