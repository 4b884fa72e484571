"""Shared helpers for the passes: walking blocks, rewriting sources, cloning, constant reading.

Substituting a Value by a Src *composes* swizzles and modifiers, so a use ``-%2.yx`` of
``%2 = mov %1.zw`` becomes ``-%1.wz``:

    >>> from smcheck.ir.nodes import Value, Src
    >>> a = Value(4); use = Src(Value(2), (1, 0), neg=True)
    >>> compose(use, Src(a, (2, 3))).swizzle
    (3, 2)
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Iterator

from smcheck.ir import nodes as ir
from smcheck.diagnostics import DiagnosticSink
from smcheck.ir.nodes import Block, Const, If, Inst, Loop, Src, Value, blocks, child_blocks  # noqa: F401 - re-exported


@dataclass
class PassContext:
    """What a pass may know about the target: the profile and the scene's known uniforms."""

    profile: str = "ps_2_0"
    flow_control: bool = False  # ps_3_0 keeps If / Loop; ps_2_x profiles get everything flattened
    abs_modifier: bool = False  # the free _abs source modifier exists (ps_3_0)
    constants: dict = field(default_factory=dict)
    sink: DiagnosticSink = field(default_factory=DiagnosticSink)
    vectorise: bool = False  # pack narrow instructions into vec4 ones (the profile's rule; ps_3_0)
    precision: str | None = None  # the arithmetic the program will run at (None: not known, fold in float64)


# ---------------------------------------------------------------- walking
def all_srcs(program: ir.Program) -> Iterator[Src]:
    for item in ir.walk(program.body):
        if isinstance(item, Inst):
            yield from item.args
        elif isinstance(item, If):
            yield item.cond


def use_counts(program: ir.Program) -> dict[Value, int]:
    counts: dict[Value, int] = {}
    get = counts.get
    for item in ir.walk(program.body):  # all_srcs, unrolled: every pass calls this
        if isinstance(item, Inst):
            for src in item.args:
                ref = src.ref
                if isinstance(ref, Value):
                    counts[ref] = get(ref, 0) + 1
        elif isinstance(item, If) and isinstance(item.cond.ref, Value):
            counts[item.cond.ref] = get(item.cond.ref, 0) + 1
    return counts


def definitions(program: ir.Program) -> dict[Value, Inst]:
    return {item.result: item for item in ir.walk(program.body)
            if isinstance(item, Inst) and item.result is not None}


def rewrite_srcs(program: ir.Program, fn: Callable[[Src], Src]) -> bool:
    """Replace every source (and If condition) by ``fn(src)``; True if anything changed."""
    changed = False
    for item in ir.walk(program.body):
        if isinstance(item, Inst):
            args = item.args
            new = tuple(map(fn, args))
            for n, o in zip(new, args):
                if n is not o:
                    item.args = new
                    changed = True
                    break
        elif isinstance(item, If):
            new_cond = fn(item.cond)
            if new_cond is not item.cond:
                item.cond = new_cond
                changed = True
    return changed


def substitute(program: ir.Program, mapping: dict[Value, Src]) -> bool:
    """Replace uses of the mapped Values by their Srcs (composing swizzles and modifiers)."""
    if not mapping:
        return False

    def resolve(src: Src) -> Src:
        seen = 0
        while isinstance(src.ref, Value) and src.ref in mapping and seen < 64:
            src = compose(src, mapping[src.ref])
            seen += 1
        return src

    return rewrite_srcs(program, resolve)


# ---------------------------------------------------------------- sources
def compose(use: Src, replacement: Src) -> Src:
    """The Src equal to ``use`` once the Value it reads is known to equal ``replacement``."""
    inner = replacement.components
    if len(inner) == 1:
        swizzle = tuple(inner[0] for _ in use.components)
    else:
        swizzle = tuple(inner[i] for i in use.components)
    if use.abs:
        neg, absolute = use.neg, True
    else:
        neg, absolute = use.neg != replacement.neg, replacement.abs
    if isinstance(replacement.ref, Const):
        vals = [replacement.ref.values[i] for i in swizzle]
        vals = [abs(v) if absolute else v for v in vals]
        return const_src([-v if neg else v for v in vals], scene=replacement.ref.scene)
    return make_src(replacement.ref, swizzle, neg, absolute)


def make_src(ref, swizzle: tuple[int, ...], neg: bool = False, absolute: bool = False) -> Src:
    """A Src with an identity swizzle normalised to None."""
    sw = None if tuple(swizzle) == tuple(range(ref.width)) else tuple(swizzle)
    return Src(ref, sw, neg, absolute)


def const_src(values, *, scene: bool = False) -> Src:
    """A literal Src (``scene``: computed from values a scene fixed, see ``nodes.Const``)."""
    return Src(Const(tuple(float(v) for v in values), scene))


def const_values(src: Src) -> tuple[float, ...] | None:
    """The values a constant Src reads (swizzle and modifiers applied), else None."""
    ref = src.ref
    if not isinstance(ref, Const):
        return None
    values, swizzle = ref.values, src.swizzle
    vals = values if swizzle is None else [values[i] for i in swizzle]
    if src.abs:
        vals = [abs(v) for v in vals]
    if src.neg:
        vals = [-v for v in vals]
    return tuple(vals)


def is_const(src: Src, value: float | None = None) -> bool:
    vals = const_values(src)
    return vals is not None and (value is None or all(v == value for v in vals))


def widen(src: Src, width: int) -> Src:
    """``src`` replicated to ``width`` components when it is a scalar (D3D replicate swizzle)."""
    if src.width == width or src.width != 1:
        return src
    return _read_components(src, (src.components[0],) * width)


def component(src: Src, i: int) -> Src:
    """The ``i``-th component of ``src`` as a scalar Src."""
    inner = src.components
    return _read_components(src, (inner[0] if len(inner) == 1 else inner[i],))


def _read_components(src: Src, swizzle: tuple[int, ...]) -> Src:
    """``compose(Src(<any>, ...), src)`` for a plain (unmodified) use reading ``swizzle`` of ``src``'s
    value, without building the placeholder use (hot: mem2reg splits every store into components)."""
    ref = src.ref
    if isinstance(ref, Const):
        vals = [ref.values[i] for i in swizzle]
        if src.abs:
            vals = [abs(v) for v in vals]
        return const_src([-v if src.neg else v for v in vals], scene=ref.scene)
    return make_src(ref, swizzle, src.neg, src.abs)


def src_key(src: Src) -> tuple:
    ref = src.ref
    if isinstance(ref, Const):
        return ("c", const_values(src))
    return ("v", ref.id, src.components, src.neg, src.abs)


def same_src(a: Src, b: Src) -> bool:
    return src_key(a) == src_key(b)


def negate(src: Src) -> Src:
    if isinstance(src.ref, Const):
        return const_src((-v for v in const_values(src)), scene=src.ref.scene)
    return replace(src, neg=not src.neg)


# ---------------------------------------------------------------- cloning
def clone_block(block: Block, values: dict[Value, Value]) -> Block:
    """A deep copy of ``block`` with fresh result Values (``values`` maps old -> new, and grows)."""

    def src(s: Src) -> Src:
        if isinstance(s.ref, Value) and s.ref in values:
            return replace(s, ref=values[s.ref])
        return s

    out = Block()
    for item in block.items:
        if isinstance(item, Inst):
            result = None
            if item.result is not None:
                result = Value(item.result.width, item.result.name)
                values[item.result] = result
            out.items.append(
                Inst(item.op, tuple(src(a) for a in item.args), result, item.sat, item.partial,
                     dict(item.attrs), item.span)
            )
        elif isinstance(item, If):
            out.items.append(If(src(item.cond), clone_block(item.then, values),
                                clone_block(item.otherwise, values), item.span))
        elif isinstance(item, Loop):
            out.items.append(Loop(clone_block(item.body, values), clone_block(item.continuing, values),
                                  item.trip_count, item.max_trips, item.span))
        else:
            out.items.append(type(item)(item.span))
    return out


def contains(block: Block, kinds: tuple[type, ...], *, into_loops: bool = True) -> bool:
    """Whether ``block`` holds an item of ``kinds`` (optionally not looking inside nested loops)."""
    for item in block.items:
        if isinstance(item, kinds):
            return True
        if isinstance(item, If) and (contains(item.then, kinds, into_loops=into_loops)
                                     or contains(item.otherwise, kinds, into_loops=into_loops)):
            return True
        if isinstance(item, Loop) and into_loops and (contains(item.body, kinds)
                                                      or contains(item.continuing, kinds)):
            return True
    return False


def new_inst(op: str, args, width: int | None, *, span=None, sat=False, name: str = "", **attrs) -> Inst:
    result = Value(width, name) if width is not None else None
    return Inst(op, tuple(args), result, sat=sat, attrs=attrs, span=span)
