"""Copy propagation: uses of a plain ``mov`` or of a ``vec`` read the original sources.

Swizzles and negate / abs compose into the using Src, so no instruction is left for a pure swizzle
or a negation, as in D3D9 assembly where both are free source modifiers.  A use of a ``vec`` whose
components all come from one source reads that source directly::

    %2:3 = mov -%1.zyx             ->   (gone)
    %3:3 = add %2, %0              ->   %3:3 = add -%1.zyx, %0
    %5:4 = vec %4.xy, %4.zw        ->   (uses of %5 read %4)
    %6:1 = mul %5.z, 2.0           ->   %6:1 = mul %4.z, 2.0

A ``mov_sat`` is not a copy and stays; the _abs modifier is only introduced where the profile has it.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Const, Inst, Src, Value
from smcheck.ir.passes.util import PassContext, compose, const_src, definitions, make_src, rewrite_srcs

NAME = "copyprop"

Piece = tuple  # (ref, component, neg, abs): one scalar component of a source


def run(program: ir.Program, ctx: PassContext) -> bool:
    defs = definitions(program)
    changed = _flatten_vecs(program, defs)

    def propagate(src: Src) -> Src:
        for _ in range(64):
            new = _forward(src, defs, ctx)
            if new is None:
                return src
            src = new
        return src

    return rewrite_srcs(program, propagate) or changed


def _forward(src: Src, defs: dict[Value, Inst], ctx: PassContext) -> Src | None:
    if not isinstance(src.ref, Value):
        return None
    inst = defs.get(src.ref)
    if inst is None or inst.sat:
        return None
    if inst.op == "mov":
        new = compose(src, inst.args[0])
    elif inst.op == "vec":
        new = _from_pieces([_pieces_of(inst)[i] for i in src.components], src)
        if new is None:
            return None
    else:
        return None
    if new.abs and not src.abs and not ctx.abs_modifier:
        return None
    return new


def _pieces_of(inst: Inst) -> list[Piece]:
    pieces: list[Piece] = []
    for arg in inst.args:
        for c in arg.components:
            pieces.append((arg.ref, c, arg.neg, arg.abs))
    return pieces


def _from_pieces(pieces: list[Piece], use: Src) -> Src | None:
    """One Src reading ``pieces`` (with ``use``'s modifiers on top), if they share a source."""
    refs = {(id(p[0]) if isinstance(p[0], Value) else "const", p[2], p[3]) for p in pieces}
    if len(refs) != 1:
        if all(isinstance(p[0], Const) for p in pieces):
            vals = [_const_piece(p) for p in pieces]
            return compose(use_identity(use, len(vals)), const_src(vals))
        return None
    ref, _, neg, absolute = pieces[0]
    if isinstance(ref, Const):
        vals = [_const_piece(p) for p in pieces]
        return compose(use_identity(use, len(vals)), const_src(vals))
    inner = make_src(ref, tuple(p[1] for p in pieces), neg, absolute)
    return compose(use_identity(use, len(pieces)), inner)


def use_identity(use: Src, width: int) -> Src:
    """``use``'s modifiers over an identity read of a ``width``-wide value."""
    return Src(Value(width), None, use.neg, use.abs)


def _const_piece(p: Piece) -> float:
    v = p[0].values[p[1]]
    v = abs(v) if p[3] else v
    return -v if p[2] else v


def _flatten_vecs(program: ir.Program, defs: dict[Value, Inst]) -> bool:
    """Merge runs of pieces from one source inside a ``vec`` and inline nested ``vec`` sources."""
    changed = False
    for inst in ir.instructions(program.body):
        if inst.op != "vec":
            continue
        pieces: list[Piece] = []
        for arg in inst.args:
            inner = defs.get(arg.ref) if isinstance(arg.ref, Value) else None
            if inner is not None and inner.op == "vec" and not inner.sat and not arg.abs:
                sub = _pieces_of(inner)
                pieces += [(r, c, n != arg.neg, a) for (r, c, n, a) in (sub[i] for i in arg.components)]
            else:
                pieces += [(arg.ref, c, arg.neg, arg.abs) for c in arg.components]
        args = tuple(_group(pieces))
        if args != inst.args:
            inst.args = args
            changed = True
    return changed


def _group(pieces: list[Piece]) -> list[Src]:
    groups: list[list[Piece]] = []
    for p in pieces:
        last = groups[-1][0] if groups else None
        if last is not None and last[0] is p[0] and last[2:] == p[2:]:
            groups[-1].append(p)
        elif last is not None and isinstance(last[0], Const) and isinstance(p[0], Const):
            groups[-1].append(p)
        else:
            groups.append([p])
    out = []
    for g in groups:
        if isinstance(g[0][0], Const):
            out.append(const_src(_const_piece(p) for p in g))
        else:
            out.append(make_src(g[0][0], tuple(p[1] for p in g), g[0][2], g[0][3]))
    return out
