"""Constant folding and algebraic simplification, using the op table's own ``evaluate``.

Instructions whose sources are all constants are evaluated with :mod:`smcheck.ir.foldxp` (the same
definition the interpreter runs, so folding can never disagree with execution).  Identities with
one constant operand are simplified, ``cmp`` / ``lrp`` with a known selector (a constant, or one ``ranges`` proves >= 0) pick a side, a
``uniform`` or ``load`` with a constant index gets that index as an attribute, and an ``If`` on a
constant condition is replaced by the branch it takes::

    %1:1 = rcp 8.0                 ->   (gone)
    %2:2 = mul %0, %1              ->   %2:2 = mul %0, 0.125
    %3:2 = add %2, 0.0             ->   (uses of %3 read %2)
    if 1.0 { X } else { Y }        ->   X
"""

from __future__ import annotations

from dataclasses import replace

from smcheck.ir import foldxp
from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Const, If, Inst, Loop, Src, Value
from smcheck.ir.ops import OPS
from smcheck.ir.passes.ranges import nonnegative
from smcheck.ir.passes.util import (PassContext, compose, const_src, const_values, definitions, is_const, negate,
                   same_src, substitute, use_counts, widen)

NAME = "fold"


def run(program: ir.Program, ctx: PassContext) -> bool:
    mapping: dict[Value, Src] = {}
    defs = definitions(program)
    changed = _fold_block(program.body, mapping, defs)
    changed |= substitute(program, mapping)
    changed |= _fold_ifs(program.body)
    return changed


def _fold_block(block: Block, mapping: dict[Value, Src], defs: dict[Value, Inst]) -> bool:
    changed = False
    for item in block.items:
        if isinstance(item, Inst):
            if item.result is not None and item.result not in mapping:
                changed |= _fold_inst(item, mapping, defs)
        elif isinstance(item, If):
            changed |= _fold_block(item.then, mapping, defs) | _fold_block(item.otherwise, mapping, defs)
        elif isinstance(item, Loop):
            changed |= _fold_block(item.body, mapping, defs) | _fold_block(item.continuing, mapping, defs)
    return changed


def _resolve(src: Src, mapping: dict[Value, Src]) -> Src:
    while isinstance(src.ref, Value) and src.ref in mapping:
        src = compose(src, mapping[src.ref])
    return src


def _fold_inst(inst: Inst, mapping: dict[Value, Src], defs: dict[Value, Inst]) -> bool:
    args = tuple(_resolve(a, mapping) for a in inst.args)
    if args != inst.args:
        inst.args = args
    op = OPS[inst.op]
    if op.foldable and args and all(isinstance(a.ref, Const) for a in args):
        mapping[inst.result] = evaluate_const(inst.op, args, inst.sat, inst.result.width)
        return True
    if inst.op == "uniform" and len(args) == 1 and isinstance(args[0].ref, Const):
        inst.attrs["register"] = inst.attrs.get("register", 0) + int(const_values(args[0])[0])
        inst.args = ()
        return True
    simpler = _simplify(inst, defs)
    if simpler is None:
        return False
    if isinstance(simpler, Inst):  # rewritten in place
        return True
    simpler = widen(simpler, inst.result.width)
    if inst.sat:
        vals = const_values(simpler)
        if vals is None:
            inst.op, inst.args, inst.attrs = "mov", (simpler,), {}
            return True
        simpler = const_src(_saturate(v) for v in vals)
    mapping[inst.result] = simpler
    return True


def evaluate_const(op: str, args: tuple[Src, ...], sat: bool, width: int) -> Src:
    """Evaluate ``op`` on constant sources with the pure-Python namespace."""
    arrays = [foldxp.array([[v] for v in const_values(a)]) for a in args]
    rows = foldxp.tolist(OPS[op].evaluate(foldxp, *arrays))
    vals = [row[0] for row in rows]
    if len(vals) == 1 and width > 1:
        vals = vals * width
    if sat:
        vals = [_saturate(v) for v in vals]
    return const_src(vals)


def _saturate(v: float) -> float:
    return 0.0 if v != v else min(max(v, 0.0), 1.0)  # D3D _sat maps NaN to 0


def _simplify(inst: Inst, defs: dict[Value, Inst]) -> Src | Inst | None:
    """An equivalent Src for ``inst``'s result, or the inst rewritten in place, or None."""
    a = inst.args
    op = inst.op
    if op == "mov" and not inst.sat:
        return a[0]
    if op == "mul":
        for x, y in ((a[0], a[1]), (a[1], a[0])):
            if is_const(y, 1.0):
                return x
            if is_const(y, -1.0):
                return negate(x)
            if is_const(y, 0.0):
                return const_src([0.0])
    if op == "add":
        for x, y in ((a[0], a[1]), (a[1], a[0])):
            if is_const(y, 0.0):
                return x
    if op in ("add", "mul"):
        merged = _reassociate(inst, defs)
        if merged is not None:
            return merged
    if op == "mad":
        for x, y in ((a[0], a[1]), (a[1], a[0])):
            if is_const(y, 0.0):
                return a[2]
            if is_const(y, 1.0):
                return _rewrite(inst, "add", (x, a[2]))
            if is_const(y, -1.0):
                return _rewrite(inst, "add", (negate(x), a[2]))
        if is_const(a[2], 0.0):
            return _rewrite(inst, "mul", (a[0], a[1]))
    if op in ("min", "max") and same_src(a[0], a[1]):
        return a[0]
    if op == "max":  # max(x, c <= 0) of an x known >= 0
        for x, c in ((a[0], a[1]), (a[1], a[0])):
            vals = const_values(c)
            if vals is not None and all(v <= 0 for v in vals) and nonnegative(x, defs):
                return x
    if op == "cmp":
        return _simplify_cmp(inst, defs)
    if op == "lrp":
        if is_const(a[0], 1.0) or same_src(a[1], a[2]):
            return a[1]
        if is_const(a[0], 0.0):
            return a[2]
    if op == "pow":
        return _simplify_pow(inst)
    if op == "vec" and len(a) == 1:
        return a[0]
    if op == "frc" and _integral(a[0], defs):
        return const_src([0.0])
    return None


def _integral(src: Src, defs: dict[Value, Inst], depth: int = 0) -> bool:
    """True when every component ``src`` reads is a whole number: a literal, ``floor`` (``x -
    frc x``), ``ceil`` (``x + frc -x``) or a select between whole numbers (the int() truncation).
    So ``int(floor(x))`` costs nothing after the floor, as in fxc's ps30/steep_parallax."""
    vals = const_values(src)
    if vals is not None:
        return all(v == int(v) for v in vals if v == v and abs(v) != float("inf"))
    inst = defs.get(src.ref) if isinstance(src.ref, Value) and depth < 8 else None
    if inst is None or inst.sat:
        return False
    if inst.op == "cmp":
        return _integral(inst.args[1], defs, depth + 1) and _integral(inst.args[2], defs, depth + 1)
    if inst.op != "add":
        return False
    for x, f in ((inst.args[0], inst.args[1]), (inst.args[1], inst.args[0])):
        frc = defs.get(f.ref) if isinstance(f.ref, Value) and not f.abs else None
        if frc is None or frc.op != "frc" or f.swizzle is not None or x.abs:
            continue
        inner = frc.args[0]
        if f.neg and same_src(inner, x):
            return True  # x - frc(x)
        if not f.neg and same_src(inner, negate(x)):
            return True  # x + frc(-x)
    return False


def _reassociate(inst: Inst, defs: dict[Value, Inst]) -> Inst | None:
    """(x + c1) + c2 -> x + (c1 + c2) and (x * c1) * c2 -> x * (c1 * c2)."""
    for pos in (0, 1):
        use, outer_const = inst.args[pos], inst.args[1 - pos]
        inner = defs.get(use.ref) if isinstance(use.ref, Value) else None
        if (inner is None or inner.op != inst.op or inner.sat or const_values(outer_const) is None
                or use.abs or use.neg and inst.op == "add"):
            continue
        for ipos in (0, 1):
            inner_const = inner.args[ipos]
            if const_values(inner_const) is None:
                continue
            width = inst.result.width
            x = compose(use, widen(inner.args[1 - ipos], inner.result.width))
            c = compose(use, widen(inner_const, inner.result.width))
            folded = evaluate_const(inst.op, (widen(c, width), widen(outer_const, width)), False, width)
            return _rewrite(inst, inst.op, (x, folded))
    return None


def _rewrite(inst: Inst, op: str, args: tuple[Src, ...]) -> Inst:
    inst.op, inst.args = op, args
    return inst


def _simplify_cmp(inst: Inst, defs: dict[Value, Inst]) -> Src | Inst | None:
    p, x, y = inst.args
    vals = const_values(p)
    if vals is not None:
        if all(v >= 0 for v in vals):
            return x
        if all(not v >= 0 for v in vals):
            return y
    if same_src(x, y):
        return x
    if nonnegative(p, defs):  # int(x) of an x >= 0 is floor(x): the ceil side goes
        return x
    # cmp(p, cmp(p, A, B), C) -> cmp(p, A, C) and cmp(p, A, cmp(p, B, C)) -> cmp(p, A, C):
    # nested selects on one predicate, as if-conversion of an if/else leaves them.
    for pos in (1, 2):
        inner_src = inst.args[pos]
        inner = defs.get(inner_src.ref) if isinstance(inner_src.ref, Value) else None
        if (inner is None or inner.op != "cmp" or inner.sat or inner_src.swizzle is not None
                or inner_src.neg or inner_src.abs or inner.result.width != inst.result.width):
            continue
        if same_src(widen(inner.args[0], inst.result.width), widen(p, inst.result.width)):
            new = list(inst.args)
            new[pos] = inner.args[pos]
            inst.args = tuple(new)
            return inst
    return None


def _simplify_pow(inst: Inst) -> Src | Inst | None:
    """pow(x, 1) = |x|; pow(x, 2) = x*x (fxc does the same for small integral exponents)."""
    base, exponent = inst.args
    vals = const_values(exponent)
    if vals is None or len(set(vals)) != 1:
        return None
    if vals[0] == 1.0:
        return _rewrite(inst, "abs", (base,))
    if vals[0] == 2.0:
        return _rewrite(inst, "mul", (base, base))
    return None


def _fold_ifs(block: Block) -> bool:
    """Splice in the taken branch of every If on a constant condition."""
    changed = False
    items: list = []
    for item in block.items:
        if isinstance(item, If):
            changed |= _fold_ifs(item.then) | _fold_ifs(item.otherwise)
            vals = const_values(item.cond)
            if vals is not None:
                items += (item.then if vals[0] != 0.0 else item.otherwise).items
                changed = True
                continue
        elif isinstance(item, Loop):
            changed |= _fold_ifs(item.body) | _fold_ifs(item.continuing)
        items.append(item)
    block.items = items
    return changed
