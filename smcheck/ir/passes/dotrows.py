"""Matrix times vector over gathered columns -> one dot product per row.

``transpose(M) * v`` (or any matrix whose columns are each gathered component by component from
the same registers) lowers to a ``mul``/``mad`` chain over ``vec`` columns, and every such ``vec``
of uniform pieces costs copies.  Its rows are whole registers, though, so fxc writes one dot
product per row and reads the registers directly (listing v110_matrix_ops: ``mul``/``mad`` over
``c0..c2`` for the transposed colour matrix, no copies).  A literal matrix is kept by rows as
well: fxc's ``swirl * color.rg`` is two ``dp2add`` with the rows as ``def`` constants::

    %c0:3 = vec %a.x, %b.x, %c.x
    %c1:3 = vec %a.y, %b.y, %c.y
    %c2:3 = vec %a.z, %b.z, %c.z        %r0:1 = dp3 %a, %v
    %m:3 = mul %c0, %v.x           ->   %r1:1 = dp3 %b, %v
    %n:3 = mad %c1, %v.y, %m            %r2:1 = dp3 %c, %v
    %r:3 = mad %c2, %v.z, %n            %r:3 = vec %r0, %r1, %r2

Component j of the result is ``sum_k row_j[k] * v[k]``, the same sum in the same terms.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Inst, Src, Value
from smcheck.ir.passes.util import PassContext, blocks, const_src, const_values, make_src, use_counts

NAME = "dotrows"
DOT_FOR_WIDTH = {2: "dp2add", 3: "dp3", 4: "dp4"}


def run(program: ir.Program, ctx: PassContext) -> bool:
    counts = use_counts(program)
    changed = False
    for block in blocks(program.body):
        defs = {i.result: i for i in block.items if isinstance(i, Inst) and i.result is not None}
        for index in range(len(block.items) - 1, -1, -1):
            item = block.items[index]
            if isinstance(item, Inst) and item.op in ("mad", "mul") and not item.sat:
                dots = _row_dots(item, defs, counts)
                if dots is not None:
                    block.items[index:index] = dots
                    item.op, item.args = "vec", tuple(Src(d.result) for d in dots)
                    changed = True
    return changed


def _row_dots(last: Inst, defs: dict[Value, Inst], counts: dict[Value, int]) -> list[Inst] | None:
    terms = _chain(last, defs, counts)
    if terms is None or len(terms) not in DOT_FOR_WIDTH:
        return None
    n = len(terms)
    vector = _same_vector([scalar for _, scalar in terms])
    if vector is None:
        return None
    rows = _constant_rows([col for col, _ in terms], last.result.width)
    if rows is None:
        columns = [defs.get(col.ref) if isinstance(col.ref, Value) and col.swizzle is None and not col.neg
                   else None for col, _ in terms]
        if any(c is None or c.op != "vec" or len(c.args) != len(columns[0].args) for c in columns):
            return None
        rows = [_row(j, columns) for j in range(len(columns[0].args))]
    if any(r is None for r in rows) or last.result.width != len(rows):
        return None
    op = DOT_FOR_WIDTH[n]
    extra = (const_src([0.0]),) if op == "dp2add" else ()
    return [Inst(op, (row, vector) + extra, Value(1), attrs={}, span=last.span) for row in rows]


def _chain(last: Inst, defs, counts) -> list[tuple[Src, Src]] | None:
    """[(column, scalar)] of ``mul c0, s0; mad c1, s1, acc; ...`` ending at ``last``, first first."""
    terms = []
    inst = last
    while inst.op == "mad":
        acc = inst.args[2]
        prev = defs.get(acc.ref) if isinstance(acc.ref, Value) else None
        if prev is None or prev.op not in ("mul", "mad") or prev.sat or counts.get(prev.result) != 1 \
                or acc.swizzle is not None or acc.neg or acc.abs:
            return None
        terms.append(_split(inst.args[0], inst.args[1]))
        inst = prev
    terms.append(_split(inst.args[0], inst.args[1]))
    terms.reverse()
    return None if any(t is None for t in terms) else terms


def _split(a: Src, b: Src) -> tuple[Src, Src] | None:
    """(column, replicated scalar) in either order."""
    for col, scalar in ((a, b), (b, a)):
        if isinstance(scalar.ref, Value) and len(set(scalar.components)) == 1 and not scalar.abs:
            return col, scalar
    return None


def _same_vector(scalars: list[Src]) -> Src | None:
    """``v.x, v.y, v.z`` (one Value, no modifiers) -> ``v.xyz``."""
    first = scalars[0]
    if any(s.ref is not first.ref or s.neg or s.abs for s in scalars):
        return None
    return make_src(first.ref, tuple(s.components[0] for s in scalars))


def _constant_rows(columns: list[Src], width: int) -> list[Src] | None:
    """The rows of a literal matrix (fxc keeps a constant matrix by rows too: ``dp2add`` per row)."""
    values = [const_values(c) for c in columns]
    if any(v is None for v in values):
        return None
    values = [v * width if len(v) == 1 else v for v in values]
    if any(len(v) != width for v in values):
        return None
    return [const_src([v[j] for v in values]) for j in range(width)]


def _row(j: int, columns: list[Inst]) -> Src | None:
    """Row ``j``: the j-th pieces of all columns, when they are components of one Value."""
    pieces = [c.args[j] for c in columns]
    base = pieces[0].ref
    if not isinstance(base, Value) or any(p.width != 1 or p.ref is not base or p.neg or p.abs for p in pieces):
        return None
    return make_src(base, tuple(p.components[0] for p in pieces))
