"""The one IR: vector instructions in structured blocks.

Everything after the type checker works on this: passes rewrite it, the cost model counts it, the
interpreter executes it and the emitters print it.  So the program that is counted is the program
that runs.

Data model
----------
* A :class:`Value` is an SSA result of 1..4 float components.  D3D9 pixel shaders have only float
  registers, so ints and bools are floats too (bool = 0.0 / 1.0, int = an integral float).
* An operand is a :class:`Src`: a Value or a :class:`Const` read through an optional swizzle and the
  negate / abs source modifiers, as in D3D9 assembly.
* An :class:`Inst` applies an op from ``ops.OPS`` (the single definition of what each op means and
  costs) to its sources and defines at most one Value.  ``sat`` is the ``_sat`` result modifier,
  ``partial`` the ``_pp`` hint (mediump / lowp).
* Mutable variables that live across control flow are :class:`Local` slots, accessed with the
  ``load`` / ``store`` ops.  Straight-line code after unrolling and if-conversion has no locals
  left, only SSA values.
* Control flow is structured: :class:`If`, :class:`Loop` (with ``Break`` / ``Continue``),
  :class:`Return`, and the ``discard`` op.

A tiny program, as ``format_program`` prints it::

    %1:2 = input name=texCoord
    %2:4 = texld dim=2d, sampler=normalMap, %1
    %3:3 = mad %2.xyz, 2.0, -1.0
    output target=color0, %3

``format_program(p, stable=True)`` numbers Values and Locals by first appearance, for golden files.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from typing import Any, Iterator, Union

from smcheck.diagnostics import Span

_ids = itertools.count(1)


@dataclass(eq=False)
class Value:
    width: int
    name: str = ""  # source variable it came from, for printing and diagnostics
    id: int = field(default_factory=lambda: next(_ids))

    def __repr__(self) -> str:
        return f"%{self.id}"


@dataclass(frozen=True)
class Const:
    values: tuple[float, ...]
    # computed from a value the scene fixed (specialisation), not written in the program; equal
    # values are equal Consts either way, but folding only simplifies on a literal of the program
    scene: bool = field(default=False, compare=False)

    @property
    def width(self) -> int:
        return len(self.values)


@dataclass(frozen=True)
class Src:
    ref: Union[Value, Const]
    swizzle: tuple[int, ...] | None = None  # component indices read; None = identity
    neg: bool = False
    abs: bool = False

    @property
    def width(self) -> int:
        return len(self.swizzle) if self.swizzle is not None else self.ref.width

    @property
    def components(self) -> tuple[int, ...]:
        swizzle = self.swizzle
        if swizzle is not None:
            return swizzle
        width = self.ref.width
        return _IDENTITY[width] if width < len(_IDENTITY) else tuple(range(width))


_IDENTITY = tuple(tuple(range(w)) for w in range(17))  # identity reads, shared (hot in every pass)


def const(*values: float) -> Src:
    return Src(Const(tuple(float(v) for v in values)))


@dataclass(eq=False)
class Local:
    """A mutable variable slot of ``width`` components (``array`` elements if an array)."""

    name: str
    width: int
    array: int | None = None
    id: int = field(default_factory=lambda: next(_ids))

    def __repr__(self) -> str:
        return f"${self.name}.{self.id}"


@dataclass(eq=False)
class Inst:
    op: str
    args: tuple[Src, ...] = ()
    result: Value | None = None
    sat: bool = False
    partial: bool = False
    attrs: dict[str, Any] = field(default_factory=dict)
    span: Span | None = None


@dataclass(eq=False)
class Block:
    items: list["Item"] = field(default_factory=list)

    def __iter__(self) -> Iterator["Item"]:
        return iter(self.items)


@dataclass(eq=False)
class If:
    """Runs ``then`` for lanes where ``cond`` (a scalar) is non-zero, ``otherwise`` for the rest."""

    cond: Src
    then: Block
    otherwise: Block = field(default_factory=Block)
    span: Span | None = None


@dataclass(eq=False)
class Loop:
    """Repeats ``body`` then ``continuing`` until every lane has left through a :class:`Break`.

    ``Continue`` jumps to ``continuing`` (a for-loop's step).  ``trip_count`` is set when the
    lowering proved the loop runs exactly that many times (``for (int i = 0; i < 8; i++)`` with
    no break); ``max_trips`` is the largest known bound, if any.
    """

    body: Block
    continuing: Block = field(default_factory=Block)
    trip_count: int | None = None
    max_trips: int | None = None
    span: Span | None = None


@dataclass(eq=False)
class Break:
    span: Span | None = None


@dataclass(eq=False)
class Continue:
    span: Span | None = None


@dataclass(eq=False)
class Return:
    """Ends the shader for the current lanes (outputs written so far stand)."""

    span: Span | None = None


Item = Union[Inst, If, Loop, Break, Continue, Return]


@dataclass
class InputInfo:
    """A varying.  ``builtin`` is 'frag_coord' / 'front_facing' for gl_FragCoord / gl_FrontFacing."""

    name: str
    width: int
    builtin: str | None = None
    partial: bool = False


@dataclass
class UniformInfo:
    """A uniform occupying ``registers`` vec4 constant registers (mat3 = 3, vec4[8] = 8)."""

    name: str
    width: int
    registers: int = 1
    array: int | None = None


@dataclass
class SamplerInfo:
    name: str
    dim: str  # '2d' | 'cube' | '3d'


@dataclass
class Program:
    body: Block
    inputs: dict[str, InputInfo] = field(default_factory=dict)
    uniforms: dict[str, UniformInfo] = field(default_factory=dict)
    samplers: dict[str, SamplerInfo] = field(default_factory=dict)
    outputs: dict[str, int] = field(default_factory=dict)  # 'color0'..'color3', 'depth' -> width
    locals: list[Local] = field(default_factory=list)
    file: str = "<none>"
    profile: str | None = None


# ---------------------------------------------------------------- walking
def walk(block: Block) -> Iterator[Item]:
    """Every item of ``block`` and its nested blocks, in program order.

    An explicit stack instead of nested generators: an item at nesting depth d would otherwise
    pass through d generators.  A nested block's ``items`` are read when the walk reaches it, as
    the recursive definition would (callers may replace them while walking).
    """
    stack: list = [iter(block.items)]
    while stack:
        top = stack.pop()
        if isinstance(top, If):  # the then-branch is done: the else-branch next
            stack.append(iter(top.otherwise.items))
            continue
        if isinstance(top, Loop):
            stack.append(iter(top.continuing.items))
            continue
        for item in top:
            yield item
            if isinstance(item, If):
                stack += (top, item, iter(item.then.items))
                break
            if isinstance(item, Loop):
                stack += (top, item, iter(item.body.items))
                break


def instructions(block: Block) -> Iterator[Inst]:
    for item in walk(block):
        if isinstance(item, Inst):
            yield item


def child_blocks(item: Item) -> tuple[Block, ...]:
    """The blocks nested directly in ``item``: an If's then / otherwise, a Loop's body / continuing."""
    if isinstance(item, If):
        return (item.then, item.otherwise)
    if isinstance(item, Loop):
        return (item.body, item.continuing)
    return ()


def blocks(block: Block) -> Iterator[Block]:
    """``block`` and every block nested in it, outer before inner, in program order."""
    yield block
    for item in block.items:
        for child in child_blocks(item):
            yield from blocks(child)


# ---------------------------------------------------------------- printing
_XYZW = "xyzw"


def format_src(src: Src, ids: dict | None = None) -> str:
    if isinstance(src.ref, Const):
        vals = src.ref.values
        if src.swizzle is not None:
            vals = tuple(vals[i] for i in src.swizzle)
        text = _fmt_const(vals)
    else:
        text = _name(src.ref, ids)
        if src.swizzle is not None:
            text += "." + "".join(_XYZW[i] for i in src.swizzle)
    if src.abs:
        text = f"|{text}|"
    if src.neg:
        text = "-" + text
    return text


def _fmt_const(vals: tuple[float, ...]) -> str:
    parts = [repr(float(v)) if not math.isfinite(v) or v != int(v) or abs(v) >= 1e16 else f"{v:.1f}"
             for v in vals]  # folding can make inf and nan: printed 'inf', '-inf', 'nan'
    return parts[0] if len(parts) == 1 else "(" + ", ".join(parts) + ")"


def _name(obj: Any, ids: dict | None) -> str:
    """``%id`` / ``$name.id``; with ``ids``, numbers handed out in order of first appearance."""
    if ids is None:
        return repr(obj)
    if id(obj) not in ids:
        ids["next"] = ids.get("next", 0) + 1
        ids[id(obj)] = ids["next"]
        ids[("keep", id(obj))] = obj  # keep the object alive so its id() stays unique
    n = ids[id(obj)]
    return f"${obj.name}.{n}" if isinstance(obj, Local) else f"%{n}"


def _fmt_attr(value: Any, ids: dict | None = None) -> str:
    if isinstance(value, tuple) and all(isinstance(v, int) for v in value):
        return "." + "".join(_XYZW[i] for i in value)
    return str(value) if not isinstance(value, Local) else _name(value, ids)


def format_inst(inst: Inst, ids: dict | None = None) -> str:
    op = inst.op + ("_sat" if inst.sat else "") + ("_pp" if inst.partial else "")
    parts = [f"{k}={_fmt_attr(v, ids)}" for k, v in sorted(inst.attrs.items())]
    parts += [format_src(a, ids) for a in inst.args]
    lhs = f"{_name(inst.result, ids)}:{inst.result.width} = " if inst.result is not None else ""
    return f"{lhs}{op} {', '.join(parts)}".rstrip()


def format_block(block: Block, indent: int = 0, ids: dict | None = None) -> list[str]:
    pad = "  " * indent
    lines: list[str] = []
    for item in block.items:
        if isinstance(item, Inst):
            lines.append(pad + format_inst(item, ids))
        elif isinstance(item, If):
            lines.append(f"{pad}if {format_src(item.cond, ids)} {{")
            lines += format_block(item.then, indent + 1, ids)
            if item.otherwise.items:
                lines.append(pad + "} else {")
                lines += format_block(item.otherwise, indent + 1, ids)
            lines.append(pad + "}")
        elif isinstance(item, Loop):
            bounds = []
            if item.trip_count is not None:
                bounds.append(f"trips={item.trip_count}")
            if item.max_trips is not None:
                bounds.append(f"max={item.max_trips}")
            lines.append(f"{pad}loop {' '.join(bounds)}{' ' if bounds else ''}{{")
            lines += format_block(item.body, indent + 1, ids)
            if item.continuing.items:
                lines.append(pad + "} continuing {")
                lines += format_block(item.continuing, indent + 1, ids)
            lines.append(pad + "}")
        else:
            lines.append(pad + type(item).__name__.lower())
    return lines


def format_program(program: Program, *, stable: bool = False) -> str:
    return "\n".join(format_block(program.body, ids={} if stable else None))
