"""Constant folding and algebraic simplification, using the op table's own ``evaluate``.

An instruction whose sources are all constants is evaluated with :mod:`smcheck.ir.foldxp` through
``OPS[op].evaluate``, the definition the interpreter runs, *at the precision the program will run
at* (``PassContext.precision``), exactly as ``backends.interp`` computes it: literals converted to
the compute type (float32, float64 for fp64), float32 arithmetic step by step, transcendentals in
float64 rounded once, ``_sat``, then the mode's rounding of the result (fp24, fp16; fp16 for
``_pp``).  Identities with one constant operand are simplified, ``cmp`` / ``lrp`` with a known
selector (a constant, or one ``ranges`` proves >= 0) pick a side, a ``uniform`` or ``load`` with a
constant index gets that index as an attribute, and an ``If`` on a constant condition is replaced
by the branch it takes::

    %1:1 = rcp 8.0                 ->   (gone)
    %2:2 = mul %0, %1              ->   %2:2 = mul %0, 0.125
    %3:2 = add %2, 0.0             ->   (uses of %3 read %2)
    if 1.0 { X } else { Y }        ->   X

A specialised program (``passes/specialise.py``) must draw what the generic one draws, so a
constant computed from a value the scene fixed is marked (``Const.scene``) and folded the way the
generic program computes it at run time: an identity fires on a scene value only where another
source is still unknown (deleting what the scene switches off), reassociation takes literals only,
and products that madfuse fuses, vector pows and compares are folded in the form madfuse, powsplit
and selects give them (the "values the scene fixed" section below).  docs/ir.md ("Folding and
precision") says what stays different: the identities keep their real-number meaning for NaN
(``x * 0 = 0``), and at fp64 a transcendental is left to the interpreter, because numpy's float64
versions are not Python's libm (they differ in the last bit on a few percent of arguments).
"""

from __future__ import annotations

import math
from dataclasses import replace

from smcheck.ir import foldxp
from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Const, If, Inst, Loop, Src, Value
from smcheck.ir.ops import OPS, OpDef
from smcheck.ir.passes import powsplit
from smcheck.ir.passes.ranges import nonnegative
from smcheck.ir.ops import COMPARE_OPS
from smcheck.ir.passes.util import (PassContext, blocks, compose, const_src, const_values, definitions, is_const,
                                    negate, same_src, substitute, widen)

NAME = "fold"


def run(program: ir.Program, ctx: PassContext) -> bool:
    mapping: dict[Value, Src] = {}
    folder = _Folder(program, ctx)
    changed = folder.block(program.body, mapping)
    changed |= substitute(program, mapping)
    changed |= _fold_ifs(program.body)
    return changed


class _Folder:
    """One fold run: the program's definitions and the precision its constants are computed at."""

    def __init__(self, program: ir.Program, ctx: PassContext):
        self.defs = definitions(program)
        self.body = program.body
        self.uniforms = program.uniforms
        self._readers: tuple | None = None  # made on first use: only values the scene fixed need them
        self.precision = ctx.precision or "fp64"
        self.arithmetic = foldxp.arithmetic(self.precision)
        self.flow_control, self.abs_modifier = ctx.flow_control, ctx.abs_modifier
        self._uniform_only: dict[Value, bool] = {}
        self.scene_identities = True
        self.deferred: dict[Value, Inst] = {}  # products of scene values left for madfuse

    def trigger(self, src: Src, value: float) -> bool:
        """``src`` is the literal ``value`` that an identity rewrites on (not an exact one:
        ``x * 0 = 0`` is -0 or NaN for some x, ``x + 0 = x`` is +0 for x = -0)."""
        return is_const(src, value) and (self.scene_identities or not src.ref.scene)

    def block(self, block: Block, mapping: dict[Value, Src]) -> bool:
        changed = False
        for item in block.items:
            if isinstance(item, Inst):
                if item.result is not None and item.result not in mapping:
                    changed |= self.inst(item, mapping)
            elif isinstance(item, If):
                changed |= self.block(item.then, mapping) | self.block(item.otherwise, mapping)
            elif isinstance(item, Loop):
                changed |= self.block(item.body, mapping) | self.block(item.continuing, mapping)
        return changed

    def inst(self, inst: Inst, mapping: dict[Value, Src]) -> bool:
        args = tuple(_resolve(a, mapping) for a in inst.args)
        if args != inst.args:
            inst.args = args
        if inst.op == "uniform" and len(args) == 1 and isinstance(args[0].ref, Const):
            register = inst.attrs.get("register", 0) + int(const_values(args[0])[0])
            info = self.uniforms.get(inst.attrs.get("name"))
            if info is None or 0 <= register < info.registers:  # past the end: stays a clamped read
                inst.attrs["register"] = register
                inst.args = ()
                return True
            return False
        # An identity on a literal rewrites the instruction in the generic program too, so it
        # must here, whatever the other sources are; one on a value the scene fixed only where
        # a source varies per pixel (that is what deletes the features a scene switches off).
        constant = all(isinstance(a.ref, Const) for a in args)
        # only a source that varies per pixel stays unknown; one computed from uniforms and literals
        # (a product left for madfuse, an instruction not folded yet) becomes a literal too
        self.scene_identities = any(isinstance(a.ref, Value) and not self.uniform_only(a) for a in args)
        simpler = _simplify(inst, self)
        if simpler is None:
            if any(isinstance(a.ref, Const) and a.ref.scene or a.ref in self.deferred for a in args):
                generic = _generic_form(inst, args, constant, self)
                if generic is not None:
                    if generic is not _DEFER:
                        mapping[inst.result] = generic
                    return generic is not _DEFER
            if not (constant and args and self.evaluates(OPS[inst.op])):
                return False
            mapping[inst.result] = evaluate_const(inst.op, args, inst.sat, inst.result.width,
                                                  precision=self.precision, partial=inst.partial)
            return True
        if isinstance(simpler, Inst):  # rewritten in place
            return True
        simpler = widen(simpler, inst.result.width)
        if const_values(simpler) is not None:  # a literal comes out as the instruction would write it
            simpler = evaluate_const("mov", (simpler,), inst.sat, inst.result.width, precision=self.precision,
                                     partial=inst.partial)
        elif inst.sat:
            inst.op, inst.args, inst.attrs = "mov", (simpler,), {}
            return True
        mapping[inst.result] = simpler
        return True

    @property
    def readers(self) -> dict:
        """Value -> [(reader, its block)] of the program (``_readers``)."""
        if self._readers is None:
            self._readers = _readers(self.body)
        return self._readers[0]

    @property
    def home(self) -> dict:
        """id(Inst) -> the block that holds it."""
        if self._readers is None:
            self._readers = _readers(self.body)
        return self._readers[1]

    def evaluates(self, op: OpDef) -> bool:
        """Folding computes ``op`` bit for bit as the interpreter does (see the module docstring)."""
        return op.foldable and not (op.transcendental and self.arithmetic.dtype == foldxp.FLOAT64)

    def uniform_only(self, src: Src) -> bool:
        """``src`` is computed from uniforms and literals alone: a value a scene may fix, so that
        specialisation folds it to a literal."""
        if not isinstance(src.ref, Value):
            return True
        known = self._uniform_only.get(src.ref)
        if known is None:
            inst = self.defs.get(src.ref)
            self._uniform_only[src.ref] = False  # a cycle (a loop) is not uniform-only
            known = inst is not None and (inst.op == "uniform" or OPS[inst.op].foldable and all(
                self.uniform_only(a) for a in inst.args))
            self._uniform_only[src.ref] = known
        return known


def _readers(body: Block) -> tuple[dict[Value, list[tuple[Inst | If, Block]]], dict[int, Block]]:
    """(Value -> the instructions and If conditions that read it, with their block;
    id(Inst) -> its block)."""
    readers: dict[Value, list[tuple[Inst | If, Block]]] = {}
    home: dict[int, Block] = {}
    for block in blocks(body):
        for item in block.items:
            home[id(item)] = block
            srcs = item.args if isinstance(item, Inst) else (item.cond,) if isinstance(item, If) else ()
            for src in srcs:
                if isinstance(src.ref, Value):
                    readers.setdefault(src.ref, []).append((item, block))
    return readers, home


def _resolve(src: Src, mapping: dict[Value, Src]) -> Src:
    while isinstance(src.ref, Value) and src.ref in mapping:
        src = compose(src, mapping[src.ref])
    return src


def evaluate_const(op: str, args: tuple[Src, ...], sat: bool, width: int, *, precision: str = "fp64",
                   partial: bool = False) -> Src:
    """``op`` on constant sources, computed as the interpreter computes it at ``precision``.

    The interpreter's steps, in pure Python (``interp._Compiler.reader`` / ``alu`` /
    ``finisher``): the literals converted to the mode's compute type, transcendentals widened to
    float64, ``evaluate``, the result converted back and brought to ``width``, ``_sat``, and the
    mode's rounding of a full (or ``partial``: ``_pp``) result.

        >>> from smcheck.ir.nodes import const
        >>> evaluate_const("add", (const(0.1), const(0.2)), False, 1, precision="fp32").ref.values
        (0.30000001192092896,)
        >>> evaluate_const("add", (const(0.1), const(0.2)), False, 1, precision="fp16").ref.values
        (0.300048828125,)
    """
    mode = foldxp.arithmetic(precision)
    operand_dtype = foldxp.FLOAT64 if OPS[op].transcendental else mode.dtype
    arrays = [foldxp.astype(foldxp.array([[v] for v in const_values(a)], mode.dtype), operand_dtype) for a in args]
    vals = [row[0] for row in foldxp.astype(OPS[op].evaluate(foldxp, *arrays), mode.dtype).rows]
    vals = vals * width if len(vals) == 1 else vals[:width]
    if sat:
        vals = [_saturate(v) for v in vals]
    rounder = mode.partial if partial else mode.full
    if rounder is not None:
        vals = [rounder(v) for v in vals]
    scene = any(a.ref.scene for a in args)  # computed from a value the scene fixed
    return Src(Const(tuple(vals), scene))  # not const_src: a -0 result stays -0, as in the interpreter


def _saturate(v: float) -> float:
    """D3D's _sat as the interpreter's ``fmin(fmax(x, 0), 1)`` computes it: NaN and -0 give +0."""
    return (v if v < 1.0 else 1.0) if v > 0.0 else 0.0


def _simplify(inst: Inst, folder: _Folder) -> Src | Inst | None:
    """An equivalent Src for ``inst``'s result, or the inst rewritten in place, or None.

    A literal that an identity returns, or leaves in a rewritten instruction, counts as computed
    from the scene (``Const.scene``) when the identity fired on a value the scene fixed: the
    generic program computes it at run time (``_via``)."""
    defs = folder.defs
    a = inst.args
    op = inst.op
    if op == "mov" and not inst.sat:
        return a[0]
    if op == "mul":
        for x, y in ((a[0], a[1]), (a[1], a[0])):
            if is_const(y, 1.0):
                return _via(x, y)
            if is_const(y, -1.0):
                return _via(negate(x), y)
            if folder.trigger(y, 0.0):
                return const_src([0.0], scene=y.ref.scene)
    if op == "add":
        for x, y in ((a[0], a[1]), (a[1], a[0])):
            if folder.trigger(y, 0.0):
                return _via(x, y)
    if op in ("add", "mul"):
        merged = _reassociate(inst, folder)
        if merged is not None:
            return merged
    if op == "mad":
        for x, y in ((a[0], a[1]), (a[1], a[0])):
            if folder.trigger(y, 0.0):
                return _via(a[2], y)
            if is_const(y, 1.0):
                return _rewrite(inst, "add", (x, a[2]), y)
            if is_const(y, -1.0):
                return _rewrite(inst, "add", (negate(x), a[2]), y)
        if folder.trigger(a[2], 0.0):
            return _rewrite(inst, "mul", (a[0], a[1]), a[2])
    if op in ("min", "max") and _same_value(a[0], a[1]):
        return a[0]
    if op == "max":  # max(x, c <= 0) of an x known >= 0
        for x, c in ((a[0], a[1]), (a[1], a[0])):
            vals = const_values(c)
            if (vals is not None and all(v <= 0 for v in vals) and (folder.scene_identities or not c.ref.scene)
                    and nonnegative(x, defs)):
                return _via(x, c)
    if op == "cmp":
        return _simplify_cmp(inst, defs)
    if op == "lrp":
        if folder.trigger(a[0], 1.0):
            return _via(a[1], a[0])
        if folder.trigger(a[0], 0.0):
            return _via(a[2], a[0])
    if op == "pow":
        return _simplify_pow(inst)
    if op == "vec" and len(a) == 1:
        return a[0]
    if op == "frc" and _integral(a[0], defs):
        return const_src([0.0], scene=isinstance(a[0].ref, Const) and a[0].ref.scene)
    return None


def _via(src: Src, trigger: Src) -> Src:
    """``src``, the result of an identity on the literal ``trigger``: a literal is computed from
    the scene when the trigger is (the generic program gets it at run time)."""
    if isinstance(src.ref, Const) and isinstance(trigger.ref, Const) and trigger.ref.scene and not src.ref.scene:
        return replace(src, ref=Const(src.ref.values, True))
    return src


_chosen_by = _via  # cmp with a literal selector picks a side


def _same_value(a: Src, b: Src) -> bool:
    """Both read the same Value the same way (equal literals are not enough: max(-0, 0) is 0)."""
    return isinstance(a.ref, Value) and same_src(a, b)


def _integral(src: Src, defs: dict[Value, Inst], depth: int = 0) -> bool:
    """True when every component ``src`` reads is a whole number: a literal, ``floor`` (``x -
    frc x``), ``ceil`` (``x + frc -x``) or a select between whole numbers (the int() truncation).
    So ``int(floor(x))`` costs nothing after the floor, as in fxc's ps30/steep_parallax."""
    vals = const_values(src)
    if vals is not None:
        return all(math.isfinite(v) and v == int(v) for v in vals)  # frc(inf) is nan, not 0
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


def _reassociate(inst: Inst, folder: _Folder) -> Inst | None:
    """(x + c1) + c2 -> x + (c1 + c2) and (x * c1) * c2 -> x * (c1 * c2), for literals c1, c2 and an
    x that varies per pixel.  The rounding differs, so the generic and the specialised program
    must make the same choice: an x or a c that a scene could fix stays as written."""
    defs = folder.defs
    for pos in (0, 1):
        use, outer_const = inst.args[pos], inst.args[1 - pos]
        inner = defs.get(use.ref) if isinstance(use.ref, Value) else None
        if (inner is None or inner.op != inst.op or inner.sat or const_values(outer_const) is None
                or use.abs or use.neg and inst.op == "add"):
            continue
        for ipos in (0, 1):
            inner_const = inner.args[ipos]
            if (const_values(inner_const) is None or inner_const.ref.scene or outer_const.ref.scene
                    or folder.uniform_only(inner.args[1 - ipos])):
                continue
            width = inst.result.width
            x = compose(use, widen(inner.args[1 - ipos], inner.result.width))
            c = compose(use, widen(inner_const, inner.result.width))
            folded = evaluate_const(inst.op, (widen(c, width), widen(outer_const, width)), False, width,
                                    precision=folder.precision)
            return _rewrite(inst, inst.op, (x, folded))
    return None


def _rewrite(inst: Inst, op: str, args: tuple[Src, ...], trigger: Src | None = None) -> Inst:
    """``inst`` becomes ``op args``; ``trigger`` is the literal the rewrite fired on (``_via``)."""
    inst.op, inst.args = op, tuple(_via(a, trigger) for a in args) if trigger is not None else args
    return inst


def _simplify_cmp(inst: Inst, defs: dict[Value, Inst]) -> Src | Inst | None:
    p, x, y = inst.args
    vals = const_values(p)
    if vals is not None:
        if all(v >= 0 for v in vals):
            return _chosen_by(x, p)
        if all(not v >= 0 for v in vals):
            return _chosen_by(y, p)
    if _same_value(x, y):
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
        return _rewrite(inst, "abs", (base,), exponent)
    if vals[0] == 2.0:
        return _rewrite(inst, "mul", (base, base), exponent)
    return None


# ---------------------------------------------------------------- values the scene fixed
# The generic program computes them at run time with the code the later passes write for D3D9:
# madfuse puts a product into the mad that adds it (rounded once, not twice), powsplit makes a
# vector pow log / mul / exp, selects makes a compare the sign of a difference.  The specialised
# program must compute the same, so these are folded in those forms.
_DEFER = object()  # "leave this instruction for a later pass"


def _generic_form(inst: Inst, args: tuple[Src, ...], constant: bool, folder: _Folder) -> Src | object | None:
    """``inst``, which reads a value the scene fixed, computed as the generic program will (or
    _DEFER); None when the instruction is none of those.  ``constant``: every source is one."""
    if inst.op == "add":
        return _fused_add(inst, args, folder)
    if not constant:
        return None
    if powsplit.has_short_form(inst):
        return _DEFER  # powsplit writes it as the generic program has it; cleanup folds that
    if inst.op == "mul" and _madfuse_takes(inst, folder):
        folder.deferred[inst.result] = inst
        return _DEFER
    if inst.op == "pow" and inst.result.width > 1 and folder.evaluates(OPS["exp"]):
        return _split_pow(inst, args, folder)
    if inst.op in COMPARE_OPS and not (folder.flow_control and _read_only_by_ifs(inst, folder)):
        return _compare_by_difference(inst, args, folder)
    return None


def _madfuse_takes(mul: Inst, folder: _Folder) -> bool:
    """madfuse will put this product into each ``add`` that reads it, and the mad rounds it
    differently from a mul (at fp24 / fp16, or under ``_pp``)."""
    rounder = folder.arithmetic.partial if mul.partial else folder.arithmetic.full
    if rounder is None or mul.sat:
        return False
    readers = folder.readers.get(mul.result, [])
    home = folder.home.get(id(mul))
    return bool(readers) and all(
        isinstance(r, Inst) and r.op == "add" and b is home and sum(a.ref is mul.result for a in r.args) == 1
        and not any(a.ref is mul.result and a.abs for a in r.args) for r, b in readers)


def _fused_add(add: Inst, args: tuple[Src, ...], folder: _Folder) -> Src | None:
    """``add`` of a deferred product and a literal, as the ``mad`` madfuse makes of them."""
    for pos in (0, 1):
        use, other = args[pos], args[1 - pos]
        mul = folder.deferred.get(use.ref) if isinstance(use.ref, Value) else None
        if mul is None:
            continue
        if isinstance(other.ref, Value) and other.ref in folder.deferred:
            other = evaluate_const("mul", folder.deferred[other.ref].args, False, other.ref.width,
                                   precision=folder.precision, partial=folder.deferred[other.ref].partial)
            other = compose(args[1 - pos], other)
        if not isinstance(other.ref, Const):
            return None  # madfuse makes it a mad of the literals and the unknown
        width = mul.result.width
        a = compose(use, widen(mul.args[0], width))  # as madfuse._fuse_add builds the mad
        b = compose(Src(use.ref, use.swizzle), widen(mul.args[1], width))
        return evaluate_const("mad", (a, b, other), add.sat, add.result.width, precision=folder.precision,
                              partial=add.partial)
    return None


def _split_pow(inst: Inst, args: tuple[Src, ...], folder: _Folder) -> Src:
    """A vector pow as powsplit writes it: log, mul, exp, each rounded."""
    base, exponent = args
    width, precision = inst.result.width, folder.precision
    log = evaluate_const("log", (widen(base, width),), False, width, precision=precision)
    scaled = evaluate_const("mul", (log, widen(exponent, width)), False, width, precision=precision)
    return evaluate_const("exp", (scaled,), inst.sat, width, precision=precision, partial=inst.partial)


def _read_only_by_ifs(inst: Inst, folder: _Folder) -> bool:
    readers = folder.readers.get(inst.result, [])
    return bool(readers) and all(isinstance(r, If) for r, _ in readers)


def _compare_by_difference(inst: Inst, args: tuple[Src, ...], folder: _Folder) -> Src:
    """A compare as selects writes it: the sign of ``a - b`` (of ``-(a-b)^2`` or ``-|a-b|`` for
    == and !=) picks 1 or 0, each step rounded."""
    a, b = args
    width, precision = inst.result.width, folder.precision
    if is_const(b, 0.0) and not b.ref.scene:
        d = a
    elif is_const(a, 0.0) and not a.ref.scene:
        d = negate(b)
    else:
        d = evaluate_const("add", (widen(a, width), widen(negate(b), width)), False, width, precision=precision)
    if inst.op in ("seq", "sne"):
        if folder.abs_modifier:
            d = Src(d.ref, d.swizzle, neg=True, abs=True)
        else:
            d = negate(evaluate_const("mul", (d, d), False, d.width, precision=precision))
    ge, lt = (const_src([0.0]), const_src([1.0])) if inst.op in ("slt", "sne") else (const_src([1.0]), const_src([0.0]))
    return evaluate_const("cmp", (widen(d, width), ge, lt), inst.sat, width, precision=precision,
                          partial=inst.partial)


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
