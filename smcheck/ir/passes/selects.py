"""Compare lowering: the compare helpers become ps instructions, the way fxc writes them.

ps_2_0 has no set-on-compare, so a select on a compare reads the difference directly, and a
compare used as a number becomes ``add`` + ``cmp``::

    %3:1 = sge %1, %2              ->   %7:1 = add %1, -%2
    %4:3 = cmp -%3, %a, %b         ->   %4:3 = cmp %7, %b, %a
    %5:1 = slt %1, 0.5             ->   %8:1 = add %1, -0.5 ; %5:1 = cmp %8, 0.0, 1.0

``seq`` / ``sne`` test ``-|a-b| >= 0`` (ps_2_x: ``-(a-b)^2``, as they lack the _abs modifier).
In ps_3_0 a compare whose only readers are If conditions stays: it becomes ``if_comp`` / ``break_comp``.
"""

from __future__ import annotations

from dataclasses import replace

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, If, Inst, Src, Value
from smcheck.ir.ops import COMPARE_OPS
from smcheck.ir.passes.ranges import nonnegative
from smcheck.ir.passes.util import (PassContext, const_src, const_values, definitions, is_const, negate, new_inst, substitute,
                   use_counts, widen)

NAME = "selects"


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = _boolean_peepholes(program)
    defs = definitions(program)
    for block in _blocks(program.body):  # first every select reads its compare's difference...
        items: list = []
        for item in block.items:
            if isinstance(item, Inst) and item.op == "cmp":
                before = item.args
                fused = _fuse_select(item, defs, ctx)
                changed |= len(fused) > 1 or fused[0] is not item or item.args is not before
                items += fused
                continue
            items.append(item)
        block.items = items
    counts = use_counts(program)
    if_only = _compares_read_only_by_ifs(program, ctx)
    for block in _blocks(program.body):  # ...then the compares still read become add + cmp
        items = []
        for item in block.items:
            if (isinstance(item, Inst) and item.op in COMPARE_OPS and item.result not in if_only
                    and counts.get(item.result, 0) > 0):
                items += _expand_compare(item, ctx, defs)
                changed = True
                continue
            items.append(item)
        block.items = items
    changed |= _select_peepholes(program)
    return _fold_into_literal_selects(program, ctx.precision or "fp64") or changed


def _fold_into_literal_selects(program: ir.Program, precision: str) -> bool:
    """Arithmetic with literals on a tree of selects between literals is done on the literals::

        %2 = cmp %p, 0.15, 0.4 ; %3 = cmp %q, %2, 0.7   ->   %2 = cmp %p, 1.1, 2.1
        %4 = mad %3, 4.0, 0.5                            ->   %3 = cmp %q, %2, 3.3

    (es100_toon's ``floor(level * 4.0 + 0.5)`` after an else-if chain: fxc's listing selects
    1.1 / 2.1 / 3.3 / 4.5.)  Every select of the tree must be read only by the tree.  The literals
    are computed as the instruction would compute them at ``precision`` (``fold.evaluate_const``).
    """
    from smcheck.ir.passes.fold import evaluate_const

    counts = use_counts(program)
    defs = definitions(program)
    mapping: dict[Value, Src] = {}
    for inst in ir.instructions(program.body):
        if inst.op not in ("add", "mul", "mad") or inst.result is None or inst.result.width != 1:
            continue
        trees = [i for i, a in enumerate(inst.args) if const_values(a) is None]
        if len(trees) != 1:
            continue
        pos = trees[0]
        tree = inst.args[pos]
        if isinstance(tree.ref, Value) and tree.ref in mapping and tree.swizzle is None and not tree.neg \
                and not tree.abs:  # (x * 4) + 0.5: the mul already went into the tree
            tree = mapping[tree.ref]
            inst.args = inst.args[:pos] + (tree,) + inst.args[pos + 1:]
        if not _literal_tree(tree, defs, counts):
            continue
        counts[tree.ref] = counts.get(tree.ref, 0) - 1 + counts.get(inst.result, 0)

        def apply(value: Src, inst=inst, pos=pos) -> Src:
            args = list(inst.args)
            args[pos] = value
            return evaluate_const(inst.op, tuple(args), inst.sat, 1, precision=precision, partial=inst.partial)

        mapping[inst.result] = _map_leaves(inst.args[pos], defs, apply)
    return substitute(program, mapping)


def _literal_tree(src: Src, defs: dict, counts: dict, depth: int = 0) -> bool:
    """A literal, or a once-read scalar select (no modifiers) of literal trees."""
    if const_values(src) is not None:
        return src.width == 1
    inst = defs.get(src.ref) if isinstance(src.ref, Value) else None
    if (inst is None or inst.op != "cmp" or inst.sat or src.neg or src.abs or inst.result.width != 1
            or counts.get(inst.result, 0) != 1 or depth > 16):
        return False
    return all(_literal_tree(a, defs, counts, depth + 1) for a in inst.args[1:])


def _map_leaves(src: Src, defs: dict, fn) -> Src:
    if const_values(src) is not None:
        return fn(src)
    inst = defs[src.ref]
    inst.args = (inst.args[0], _map_leaves(inst.args[1], defs, fn), _map_leaves(inst.args[2], defs, fn))
    return src


def _select_peepholes(program: ir.Program) -> bool:
    """Arithmetic on a select between literals folds into the select, as fxc does::

        %2 = cmp %1, 1.0, 0.0 ; %3 = add 1.0, -%2    ->   %3 = cmp %1, 0.0, 1.0
        %2 = cmp %1, 0.0, 1.0 ; %4 = mul %x, %2      ->   %4 = cmp %1, 0.0, %x
        %2 = cmp %1, 1.0, 0.0 ; %4:3 = mul %2, %t.xyz  ->   %4:3 = cmp %1.xxx, %t.xyz, 0.0

    (steep parallax's ``searching *= 1.0 - step(height, surface)``: fxc's listing has one ``cmp``
    per step; glowBlurPostProcess's ``choice * base + (1.0 - choice) * texel`` with ``choice =
    step(...)``: ``cmp r1.yzw, r1.x, c4.x, r2.wzyx`` for the second product.)  Each rewrite
    replaces one instruction by one, and the select dies when it was its last reader.  A
    product an ``add`` reads keeps its ``mul`` while the select has other readers: madfuse makes
    the pair one ``mad`` (fxc's ``mad r0.xyz, r0, r1.x, r1.wzyx``), where a select would need
    its own ``add``.
    """
    counts = use_counts(program)
    defs = definitions(program)
    add_read = {src.ref for inst in ir.instructions(program.body) if inst.op == "add" for src in inst.args}
    changed = False
    for inst in ir.instructions(program.body):
        if inst.op not in ("add", "mul") or inst.sat or inst.result is None:
            continue
        for pos in (0, 1):
            sel_src, other = inst.args[pos], inst.args[1 - pos]
            sel = defs.get(sel_src.ref) if isinstance(sel_src.ref, Value) else None
            if (sel is None or sel.op != "cmp" or sel.sat or sel_src.abs or counts.get(sel.result, 0) < 1
                    or sel.result.width != 1 or len(set(sel_src.components)) != 1):
                continue
            arms = [const_values(a) for a in sel.args[1:]]
            if any(v is None or len(set(v)) != 1 for v in arms):
                continue
            a, b = (v[0] for v in arms)
            width = inst.result.width
            if inst.op == "add" and sel_src.neg and const_values(other) is not None and len(set(const_values(other))) == 1:
                k = const_values(other)[0]
                inst.op, inst.args = "cmp", (widen(sel.args[0], width), const_src([k - a]), const_src([k - b]))
            elif (inst.op == "mul" and not sel_src.neg and {a, b} <= {0.0, 1.0}
                  and (counts[sel.result] == 1 or inst.result not in add_read)):
                kept, zero = widen(other, width), const_src([0.0])
                inst.op, inst.args = "cmp", (widen(sel.args[0], width), kept if a == 1.0 else zero, kept if b == 1.0 else zero)
            else:
                continue
            counts[sel.result] -= 1
            changed = True
            break
    return changed


def _boolean_peepholes(program: ir.Program) -> bool:
    """With a weight known to be 0 or 1, ``lrp`` is a select and ``max(0, b)`` is ``b``.

    fxc proves the same of its flags (steep parallax's ``found``): a select costs one slot, lrp two.
    """
    defs = definitions(program)
    memo: dict = {}
    mapping: dict[Value, Src] = {}
    changed = False
    for inst in ir.instructions(program.body):
        if inst.op == "lrp" and _is_boolean(inst.args[0], defs, memo):
            t, y, x = inst.args
            width = inst.result.width
            inst.op, inst.args = "cmp", (widen(negate(t), width), widen(x, width), widen(y, width))
            changed = True
        elif inst.op == "max" and not inst.sat:
            for pos in (0, 1):
                if is_const(inst.args[pos], 0.0) and _is_boolean(inst.args[1 - pos], defs, memo):
                    mapping[inst.result] = widen(inst.args[1 - pos], inst.result.width)
                    break
    return substitute(program, mapping) or changed


def _is_boolean(src: Src, defs: dict, memo: dict, depth: int = 0) -> bool:
    """Whether every component ``src`` reads is 0.0 or 1.0 (``neg`` allowed only on constants)."""
    vals = const_values(src)
    if vals is not None:
        return all(v in (0.0, 1.0) for v in vals)
    if src.neg or depth > 32:
        return False
    inst = defs.get(src.ref)
    if inst is None:
        return False
    if inst in memo:
        return memo[inst]
    memo[inst] = False  # cycles cannot happen in SSA, but keep the recursion finite
    a = inst.args
    if inst.op in COMPARE_OPS:
        result = True
    elif inst.op == "cmp":
        result = _is_boolean(a[1], defs, memo, depth + 1) and _is_boolean(a[2], defs, memo, depth + 1)
    elif inst.op in ("max", "min", "mul"):
        result = all(_is_boolean(x, defs, memo, depth + 1) for x in a)
    elif inst.op == "add":  # 1 - b
        result = any(is_const(a[i], 1.0) and a[1 - i].neg and _is_boolean(replace(a[1 - i], neg=False), defs, memo,
                                                                              depth + 1) for i in (0, 1))
    elif inst.op == "mov" and not inst.sat or inst.op == "vec":
        result = all(_is_boolean(x, defs, memo, depth + 1) for x in a)
    else:
        result = False
    memo[inst] = result
    return result


def _blocks(block: Block):
    from smcheck.ir.passes.util import blocks

    return list(blocks(block))


def _compares_read_only_by_ifs(program: ir.Program, ctx: PassContext) -> set:
    if not ctx.flow_control:
        return set()
    read_by_inst = {a.ref for i in ir.instructions(program.body) for a in i.args}
    read_by_if = {item.cond.ref for item in ir.walk(program.body) if isinstance(item, If)}
    return read_by_if - read_by_inst


def _difference(compare: Inst, ctx: PassContext, defs: dict, *, equality: bool) -> tuple[list[Inst], Src]:
    """Instructions computing the value whose sign decides ``compare``, and that value."""
    a, b = compare.args
    out: list[Inst] = []
    if is_const(b, 0.0):
        d = a
    elif is_const(a, 0.0):
        d = negate(b)
    else:
        width = max(a.width, b.width)
        sub = new_inst("add", (widen(a, width), widen(negate(b), width)), width, span=compare.span)
        out.append(sub)
        d = Src(sub.result)
    if not equality:
        return out, d
    if not out and nonnegative(d, defs):  # x == 0 with x >= 0 is -x >= 0: no square (fxc)
        return out, negate(d)
    if ctx.abs_modifier:
        return out, replace(d, abs=True, neg=True)
    square = new_inst("mul", (d, d), d.width, span=compare.span)
    out.append(square)
    return out, Src(square.result, neg=True)


def _decide(op: str, when_true: Src, when_false: Src) -> tuple[Src, Src]:
    """(value if the difference test >= 0, value otherwise) for compare ``op``."""
    return (when_false, when_true) if op in ("slt", "sne") else (when_true, when_false)


def _fuse_select(item: Inst, defs: dict[Value, Inst], ctx: PassContext) -> list[Inst]:
    pred, x, y = item.args
    compare = defs.get(pred.ref) if isinstance(pred.ref, Value) else None
    if compare is None or compare.op not in COMPARE_OPS or not pred.neg or pred.abs:
        return [item]
    if pred.swizzle is not None and compare.result.width > 1 and len(set(pred.components)) != 1:
        return [item]
    if compare.result.width > 1 and pred.swizzle is not None:
        return [item]
    # cmp(-s, x, y) = s ? y : x
    pre, d = _difference(compare, ctx, defs, equality=compare.op in ("seq", "sne"))
    ge, lt = _decide(compare.op, y, x)
    width = item.result.width
    item.args = (widen(d, width), widen(ge, width), widen(lt, width))
    return pre + [item]


def _expand_compare(item: Inst, ctx: PassContext, defs: dict) -> list[Inst]:
    pre, d = _difference(item, ctx, defs, equality=item.op in ("seq", "sne"))
    ge, lt = _decide(item.op, const_src([1.0]), const_src([0.0]))
    width = item.result.width
    item.op = "cmp"
    item.args = (widen(d, width), widen(ge, width), widen(lt, width))
    return pre + [item]
