"""fxc's small rewrites that no other pass makes, each measured against its listings.

* **mix with a literal end** (:func:`mix_with_literal`): fxc writes ``mix(a, b, t)`` as
  ``a + t * (b - a)`` when ``a`` or ``b`` is a literal, so the difference of two literals folds
  and one ``mad`` is left; ``lrp`` stays only between two values::

      %2:3 = lrp %1.x, (0.9, 0.5, 0.4), (0.1, 0.2, 0.3)   ->   %2:3 = mad %1.x, (0.8, 0.3, 0.1), (0.1, 0.2, 0.3)
      %4:1 = lrp %1.y, 0.25, %3                           ->   %5:1 = add 0.25, -%3 ; %4:1 = mad %1.y, %5, %3

* **scalar ops on the components read** (:func:`narrow_scalar_ops`): ``rcp``, ``rsq``, ``exp``,
  ``log`` and ``pow`` are paid per component, and fxc computes only the components that are
  read::

      %3:3 = rcp %1 ; %5:1 = add %3.x, %4    ->   %3:1 = rcp %1.x ; %5:1 = add %3, %4

* **scalar ops shared by component** (:func:`share_scalar_components`): a scalar op of the same
  source components as an earlier one (``1.0 / resolution.x`` in one inlined function,
  ``1.0 / resolution`` in another) reads the earlier result; where only some components are
  new, the earlier instruction computes them too::

      %3:1 = rcp %2.x ; ... ; %6:2 = rcp %2   ->   %3:2 = rcp %2 ; ... (uses of %6 read %3)

* **literal multiples combined** (:func:`combine_literal_multiples`): sums of literal multiples
  of the same values are one multiple each, so an unrolled ``offset += step`` read as ``uv +
  offset`` is one ``mad`` per copy (fxc: ``mad r2.xy, r0.wzyx, c3.x, r1``, k a literal), and
  ``(uv - 3 step) + 3 step`` is ``uv``::

      %3 = add %2, %2 ; %4 = add %3, %2 ; %5 = add %1, %4   ->   %5 = mad %2, 3.0, %1

* **floor of a whole number** (:func:`drop_whole_fractions`): ``frc`` of a value that is
  always a whole number is 0, so ``floor(float(i))`` of a loop counter (a local every store of
  which writes a whole number) costs nothing, as in fxc's ``rep`` loops::

      %7:1 = load local=$i ; %8:1 = frc %7   ->   (uses of %8 read 0.0)

Literals computed from a value the scene fixed count as values, not literals, so a specialised
program gets the form its generic program has.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Const, If, Inst, Local, Loop, Src, Value
from smcheck.ir.ops import OPS
from smcheck.ir.passes import dce
from smcheck.ir.passes.util import (
    PassContext,
    blocks,
    const_src,
    const_values,
    definitions,
    make_src,
    negate,
    new_inst,
    same_src,
    src_key,
    substitute,
    widen,
)

NAME = "peephole"


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = mix_with_literal(program)
    changed |= drop_whole_fractions(program)
    changed |= share_scalar_components(program)
    if combine_literal_multiples(program):
        dce.run(program, ctx)  # the chains no longer read go before madfuse counts readers
        changed = True
    return narrow_scalar_ops(program) or changed


# ---------------------------------------------------------------- mix with a literal end
def _program_literal(src: Src) -> bool:
    return isinstance(src.ref, Const) and not src.ref.scene


def mix_with_literal(program: ir.Program) -> bool:
    """``lrp t, b, a`` (``mix(a, b, t)``) with a literal ``a`` or ``b`` -> ``mad t, (b - a), a``
    (the difference an ``add``, which the next cleanup folds when both are literals).

    Measured (d3dcompiler_47): ``mix(vec3(0.1, 0.2, 0.3), vec3(0.9, 0.5, 0.4), t)`` is ``mov`` +
    ``mad`` with the folded (0.8, 0.3, 0.1); ``mix(2.0, 5.0, t)`` is ``mad t, 3, 2``;
    ``mix(colA, vec3(..), t)`` and ``mix(vec3(..), texel, t)`` are ``add`` + ``mad``; between a
    uniform and a texel, or two uniforms, fxc keeps ``lrp``, and on a 0 / 1 weight it selects
    (``selects`` has made those ``cmp`` already).

    Only a weight that varies per pixel: one computed from uniforms alone is a literal in a
    specialised program, where it may be exactly 1, and ``a + 1 * (b - a)`` is not always ``b``
    once rounded, so the lrp stays and the two programs compute the same.
    """
    defs = definitions(program)
    memo: dict[Value, bool] = {}
    changed = False
    for block in blocks(program.body):
        items: list = []
        for item in block.items:
            if (isinstance(item, Inst) and item.op == "lrp" and any(map(_program_literal, item.args[1:]))
                    and not _uniform_only(item.args[0], defs, memo)):
                t, b, a = item.args
                width = item.result.width
                difference = new_inst("add", (widen(b, width), widen(negate(a), width)), width, span=item.span)
                difference.partial = item.partial
                item.op, item.args = "mad", (widen(t, width), Src(difference.result), widen(a, width))
                items += [difference, item]
                changed = True
                continue
            items.append(item)
        block.items = items
    return changed


def _uniform_only(src: Src, defs: dict, memo: dict[Value, bool]) -> bool:
    """``src`` is computed from uniforms and literals alone (a scene may fix it)."""
    if not isinstance(src.ref, Value):
        return True
    if src.ref not in memo:
        memo[src.ref] = False  # a loop's load is not uniform-only
        inst = defs.get(src.ref)
        memo[src.ref] = inst is not None and (inst.op == "uniform" or OPS[inst.op].foldable and all(
            _uniform_only(a, defs, memo) for a in inst.args))
    return memo[src.ref]


# ---------------------------------------------------------------- scalar ops: components read
def _scalar(inst: Inst) -> bool:
    return inst.result is not None and OPS[inst.op].encoding == "scalar"


def components_read(program: ir.Program) -> dict[Value, set[int]]:
    """Value -> the components of it that any source (or If condition) reads."""
    read: dict[Value, set[int]] = {}
    for item in ir.walk(program.body):
        srcs = item.args if isinstance(item, Inst) else (item.cond,) if isinstance(item, If) else ()
        for src in srcs:
            if isinstance(src.ref, Value):
                read.setdefault(src.ref, set()).update(src.components)
    return read


def narrow_scalar_ops(program: ir.Program) -> bool:
    """A scalar op whose result is read in fewer components than it has computes only those.

    Measured: ``vec3 t = 1.0 / resolution;`` read only as ``t.x`` is one ``rcp r0.w, c0.x``, and
    ``exp2(uv.xyx)`` read as ``.y`` one ``exp`` (smcheck charged 3 and 2 slots)."""
    read = components_read(program)
    mapping: dict[Value, Src] = {}
    for inst in ir.instructions(program.body):
        if not _scalar(inst) or inst.result.width == 1:
            continue
        kept = sorted(read.get(inst.result, set()))
        if not kept or len(kept) == inst.result.width:
            continue
        width = inst.result.width
        inst.args = tuple(_pick(widen(a, width), kept) for a in inst.args)
        old, inst.result = inst.result, Value(len(kept), inst.result.name)
        position = {c: i for i, c in enumerate(kept)}
        mapping[old] = Src(inst.result, tuple(position.get(c, 0) for c in range(width)))
    return substitute(program, mapping)


def _pick(src: Src, components: list[int]) -> Src:
    """``src`` reading only the given components of what it reads."""
    inner = src.components
    if isinstance(src.ref, Const):
        return const_src([const_values(src)[c] for c in components], scene=src.ref.scene)
    return make_src(src.ref, tuple(inner[c] for c in components), src.neg, src.abs)


# ---------------------------------------------------------------- scalar ops: shared components
def share_scalar_components(program: ir.Program) -> bool:
    """A one-source scalar op reading components of a Value that an earlier instruction of the
    same op (and modifiers) already reads reuses that instruction's result; the earlier one
    takes on the components that are new when the two overlap and fit in 4.

    Measured: ``1.0 / resolution.x`` and ``1.0 / resolution`` in two inlined functions are two
    ``rcp`` in fxc's listing (``rcp r0.y, c0.y`` ; ``rcp r0.x, c0.x``), not three."""
    mapping: dict[Value, Src] = {}
    _share_in(program.body, {}, mapping)
    return substitute(program, mapping)


def _share_key(inst: Inst) -> tuple | None:
    if not _scalar(inst) or len(inst.args) != 1 or not isinstance(inst.args[0].ref, Value):
        return None
    src = inst.args[0]
    return (inst.op, src.ref.id, src.neg, src.abs, inst.sat, inst.partial)


def _share_in(block: Block, table: dict, mapping: dict[Value, Src]) -> None:
    """``table``: key -> the earlier instructions visible here (this block and the enclosing ones)."""
    for item in block.items:
        if isinstance(item, Inst):
            key = _share_key(item)
            if key is None:
                continue
            for earlier in table.get(key, []):
                if _fold_into(earlier, item, mapping):
                    break
            else:
                table.setdefault(key, []).append(item)
        elif isinstance(item, If):
            _share_in(item.then, {k: list(v) for k, v in table.items()}, mapping)
            _share_in(item.otherwise, {k: list(v) for k, v in table.items()}, mapping)
        elif isinstance(item, Loop):
            _share_in(item.body, {k: list(v) for k, v in table.items()}, mapping)
            _share_in(item.continuing, {k: list(v) for k, v in table.items()}, mapping)


def _fold_into(earlier: Inst, later: Inst, mapping: dict[Value, Src]) -> bool:
    """Make ``later``'s result a read of ``earlier``'s (widened if it must be); False if they share nothing."""
    have = list(earlier.args[0].components)
    want = later.args[0].components
    new = [c for c in dict.fromkeys(want) if c not in have]
    if len(new) == len(set(want)) or len(have) + len(new) > 4:
        return False  # nothing in common, or no room
    if new:
        old = earlier.result
        src = earlier.args[0]
        earlier.args = (make_src(src.ref, tuple(have + new), src.neg, src.abs),)
        earlier.result = Value(len(have) + len(new), old.name)
        mapping[old] = Src(earlier.result, tuple(range(old.width)))
        have = have + new
    mapping[later.result] = Src(earlier.result, tuple(have.index(c) for c in want))
    return True


# ---------------------------------------------------------------- floor of a whole number
def drop_whole_fractions(program: ir.Program) -> bool:
    """``frc`` of a value that is always a whole number -> 0.0.

    Whole numbers: literals, floor (``x - frc x``) and ceil (``x + frc -x``), sums, differences,
    products, mins, maxes and selects of whole numbers, and loads of a local that every store
    writes a whole number to (a loop counter: ``i = 0`` and ``i = i + 1``; a local never
    stored reads 0).  Measured: in fxc's ps_3_0 ``rep`` loop ``floor(float(i))`` is ``i``
    itself, while ``floor(float(i) * 0.5)`` keeps its ``frc``."""
    defs = definitions(program)
    fractional = _fractional_locals(program, defs)
    mapping: dict[Value, Src] = {}
    for inst in ir.instructions(program.body):
        if inst.op == "frc" and not isinstance(inst.args[0].ref, Const) and _whole(inst.args[0], defs, fractional):
            mapping[inst.result] = const_src([0.0] * inst.result.width)
    return substitute(program, mapping)


def _fractional_locals(program: ir.Program, defs: dict) -> set[Local]:
    """The locals some store of which may write a fraction: none at first (a counter's
    ``i = i + 1`` is whole if ``i`` is), then every one whose store is not whole, until none is
    added."""
    stores = [i for i in ir.instructions(program.body) if i.op == "store"]
    fractional: set[Local] = set()
    added = True
    while added:
        added = False
        for store in stores:
            local = store.attrs["local"]
            if local not in fractional and not _whole(store.args[0], defs, fractional):
                fractional.add(local)
                added = True
    return fractional


def _whole(src: Src, defs: dict, fractional: set[Local], depth: int = 0) -> bool:
    vals = const_values(src)
    if vals is not None:
        return all(abs(v) < 2.0**24 and v == int(v) for v in vals)  # finite: frc(inf) is nan
    inst = defs.get(src.ref) if isinstance(src.ref, Value) and depth < 16 else None
    if inst is None or inst.sat:
        return False
    if inst.op == "load":
        return inst.attrs["local"] not in fractional
    if inst.op == "cmp":
        return all(_whole(a, defs, fractional, depth + 1) for a in inst.args[1:])
    if inst.op == "add" and _floor_or_ceil(inst, defs):
        return True
    if inst.op in ("add", "mul", "mad", "min", "max", "mov", "vec"):
        return all(_whole(a, defs, fractional, depth + 1) for a in inst.args)
    return False


def _floor_or_ceil(add: Inst, defs: dict) -> bool:
    """``x - frc x`` (floor) or ``x + frc -x`` (ceil)."""
    for x, f in ((add.args[0], add.args[1]), (add.args[1], add.args[0])):
        frc = defs.get(f.ref) if isinstance(f.ref, Value) and not f.abs else None
        if frc is None or frc.op != "frc" or x.abs or f.swizzle is not None:
            continue
        inner = frc.args[0]
        if same_src(inner, x if f.neg else negate(x)):
            return True
    return False


# ---------------------------------------------------------------- literal multiples
_LINEAR_TERMS = 3  # a form with more terms is left as it is (each term costs an instruction)


def combine_literal_multiples(program: ir.Program) -> bool:
    """An ``add`` / ``mad`` that sums literal multiples of one value twice (``s + s``, ``(uv - 3 s)
    + s``), and whose value is ``a + k b`` (or ``k b``, or ``a``) of values ``a``, ``b`` with a
    literal ``k`` once they are combined, becomes that one ``mad`` / ``mul`` (or a read of ``a``).

    Measured (d3dcompiler_47): babylon's glowBlurPostProcess (``texelOffset += texelStep`` over 7
    unrolled taps from ``start = vUV - 3.0 * texelStep``) is one ``mad`` per tap and the middle tap
    reads ``t0`` itself; three's outline blur (``vUv +/- uvOffset``, ``uvOffset += delta``) is one
    ``mad`` per sample with k = 0.25 .. 1 (``delta`` = ``.../4.0``).  Each rewrite replaces one
    instruction by at most one; the chains it no longer reads die.
    """
    defs = definitions(program)
    forms: dict[Value, dict | None] = {}
    mapping: dict[Value, Src] = {}
    changed = False
    for inst in ir.instructions(program.body):
        if inst.op not in ("add", "mul", "mad") or inst.sat or inst.result is None or inst.partial:
            continue
        parts = _parts(inst, defs, forms)
        form = _sum(*parts) if parts is not None else None
        if form is None or len(form) == sum(len(p) for p in parts):
            continue  # nothing to combine: the instruction stays as written
        rebuilt = _from_form(form)
        if rebuilt is None:
            continue
        if isinstance(rebuilt, Src):
            mapping[inst.result] = rebuilt
        elif (rebuilt[0], [src_key(a) for a in rebuilt[1]]) != (inst.op, [src_key(a) for a in inst.args]):
            inst.op, inst.args = rebuilt
        else:
            continue
        forms.clear()
        defs = definitions(program)
        changed = True
    return substitute(program, mapping) or changed


def _literal_factor(src: Src) -> float | None:
    """A literal that multiplies every component alike and sums exactly with others like it (a
    multiple of 1/4096: ``x * (1/0.3)`` stays a term, so ``x - 0.3 * floor(x / 0.3)`` is not
    turned into a rounded ``0.3 * frc(x / 0.3)``)."""
    values = const_values(src) if _program_literal(src) else None
    if not values or len(set(values)) != 1:
        return None
    factor = values[0]
    return factor if (factor * 4096.0).is_integer() and abs(factor) < 65536.0 else None


def _linear_form(src: Src, defs: dict, forms: dict) -> dict | None:
    """``src`` as {term key: (term Src, literal factor)}; a term is a Src that is not itself a
    literal multiple (an input, a texel, a product of two values, ...)."""
    if isinstance(src.ref, Const) or src.abs or src.swizzle not in (None, tuple(range(src.ref.width))):
        return None if isinstance(src.ref, Const) else _term(src)
    inst = defs.get(src.ref)
    if src.ref not in forms:
        forms[src.ref] = _inst_form(inst, defs, forms) if inst is not None else None
    inner = forms[src.ref]
    if inner is None:
        return _term(src)
    sign = -1.0 if src.neg else 1.0
    return {k: (t, sign * f) for k, (t, f) in inner.items()}


def _term(src: Src) -> dict:
    plain = Src(src.ref, src.swizzle, False, src.abs)
    return {src_key(plain): (plain, -1.0 if src.neg else 1.0)}


def _inst_form(inst: Inst, defs: dict, forms: dict) -> dict | None:
    parts = _parts(inst, defs, forms)
    return None if parts is None else _sum(*parts)


def _parts(inst: Inst, defs: dict, forms: dict) -> list | None:
    """The forms an ``add`` / ``mul`` / ``mad`` sums (a ``mul``: one), else None."""
    if inst.sat or inst.partial or inst.op not in ("add", "mul", "mad"):
        return None
    width = inst.result.width
    if any(a.width != width and not isinstance(a.ref, Const) for a in inst.args):
        return None  # a scalar value spread over the components: not a term of this width
    if inst.op == "add":
        return [_linear_form(a, defs, forms) for a in inst.args]
    scaled = _scaled(inst.args[0], inst.args[1], defs, forms)
    if inst.op == "mul" or scaled is None:
        return [scaled]
    return [scaled, _linear_form(inst.args[2], defs, forms)]


def _scaled(a: Src, b: Src, defs: dict, forms: dict) -> dict | None:
    for value, factor in ((a, _literal_factor(b)), (b, _literal_factor(a))):
        form = _linear_form(value, defs, forms) if factor is not None else None
        if form is not None:
            return {k: (t, f * factor) for k, (t, f) in form.items()}
    return None


def _sum(*parts: dict | None) -> dict | None:
    if any(p is None for p in parts):
        return None
    total: dict = {}
    for part in parts:
        for key, (term, factor) in part.items():
            total[key] = (term, total.get(key, (term, 0.0))[1] + factor)
    total = {k: v for k, v in total.items() if v[1] != 0.0}
    return total if 0 < len(total) <= _LINEAR_TERMS else None


def _from_form(form: dict):
    """The Src or ``(op, args)`` computing ``form`` in one instruction, else None."""
    terms = sorted(form.values(), key=lambda tf: abs(tf[1]) != 1.0)
    signed = [t if f > 0 else negate(t) for t, f in terms]
    if len(terms) == 1:
        term, factor = terms[0]
        return signed[0] if abs(factor) == 1.0 else ("mul", (term, const_src([factor])))
    if len(terms) != 2 or abs(terms[0][1]) != 1.0:
        return None
    term1, f1 = terms[1]
    if abs(f1) == 1.0:
        return ("add", (signed[0], signed[1]))
    return ("mad", (term1, const_src([f1]), signed[0]))
