"""Expressions: names, indexing, operators, comparisons, assignments, ``?:``, selects.

A name reads its storage (or the prologue's copy of a varying or uniform register, or a
``const``'s value: ``constants``); a constant index picks a component, column or element, a
run-time one becomes a relative ``load`` / ``uniform`` or a chain of selects.  Arithmetic is
component-wise ``add`` / ``mul``; ``a/b`` is ``rcp`` + ``mul`` (a multiply by the reciprocal when
``b`` is a constant); int division truncates; matrix products are ``mul`` + ``mad`` chains over
columns or one dot per column.  Comparisons are ``slt`` / ``sge`` / ``seq`` / ``sne`` (0.0 / 1.0),
``&&`` and ``||`` are ``mul`` and ``max``, ``!`` is ``1 - b``, and ``c ? a : b`` is a ``cmp``
select, unless an arm contains a loop: then an If, so only the chosen arm runs.
"""

from __future__ import annotations

import math
from typing import Callable

from smcheck.frontend import glsl_ast as A
from smcheck.frontend.types import Type
from smcheck.ir import nodes as ir
from smcheck.ir.lower.builder import (
    _DIMS,
    ArrPlace,
    Builder,
    Mat,
    MatPlace,
    Place,
    RValue,
    SamplerRef,
    _comp,
    _key,
    _nodes,
    _widen,
)
from smcheck.ir.lower.constants import NotConstant, _const_tree
from smcheck.ir.lower.storage import _registers
from smcheck.ir.nodes import Src, Value
from smcheck.ir.passes.util import compose, const_src, const_values, negate

_FLIP = {"<": ">", ">": "<", "<=": ">=", ">=": "<="}
_NEGATED = {"<": ">=", ">=": "<", ">": "<=", "<=": ">", "==": "!=", "!=": "=="}


class ExpressionLowering(Builder):
    """Expressions other than calls, and the arithmetic helpers the built-ins share."""

    def rvalue(self, e: A.Expr) -> RValue:
        saved_span = self.span
        self.span = e.span
        if e.ty is not None and e.ty.kind == "uint":
            raise self.fail("unsigned integers ('uint') are not supported by smcheck: D3D9 has no unsigned "
                            "integer registers (fxc refuses most uses, X3548)", e)
        try:
            return self._rvalue(e)
        finally:
            self.span = saved_span

    def _rvalue(self, e: A.Expr) -> RValue:
        if isinstance(e, (A.IntLit, A.FloatLit, A.BoolLit)):
            return const_src([float(e.value)])
        if isinstance(e, A.Name):
            return self.name_value(e)
        if isinstance(e, A.Field):
            base = self.rvalue(e.base)
            if e.swizzle is not None:
                return compose(Src(Value(base.width), tuple(e.swizzle)), base)
            return base[e.name]
        if isinstance(e, A.Index):
            return self.index_value(e)
        if isinstance(e, A.Unary):
            return self.unary(e)
        if isinstance(e, A.Postfix):
            return self.increment(e.operand, e.op, postfix=True)
        if isinstance(e, A.Binary):
            return self.binary(e)
        if isinstance(e, A.Assign):
            return self.assign(e)
        if isinstance(e, A.Ternary):
            if _contains_loop(e.then) or _contains_loop(e.otherwise):
                return self.branching_ternary(e)
            cond = self.scalar(self.rvalue(e.cond))
            return self.select_tree(cond, self.rvalue(e.then), self.rvalue(e.otherwise))
        if isinstance(e, A.Sequence):
            value = None
            for item in e.items:
                value = self.rvalue(item)
            return value
        if isinstance(e, A.Call):
            return self.call(e)
        raise self.fail(f"unsupported expression {type(e).__name__}", e)

    def branching_ternary(self, e: A.Ternary) -> RValue:
        """``c ? f() : 0.0`` with a loop in an arm: an If, so only the chosen arm runs (GLSL
        evaluates one operand, and a march behind a select would run for every pixel)."""
        cond = self.scalar(self.rvalue(e.cond))
        place = self.new_storage("ternary", e.ty)
        then = self.nested(lambda: self.store_tree(place, self.rvalue(e.then), e.ty))
        otherwise = self.nested(lambda: self.store_tree(place, self.rvalue(e.otherwise), e.ty))
        self.span = e.span
        self.block.items.append(ir.If(cond, then, otherwise, e.span))
        return self.read_place(place)

    def name_value(self, e: A.Name) -> RValue:
        sym = e.ref
        if sym.const_value is not None:
            return _const_tree(sym.const_value, sym.type)
        if sym.kind == "const":
            return self.constant_value(sym)
        if self.constants_only:
            raise NotConstant(sym.name)
        if sym.kind == "uniform":
            if sym.type.is_sampler:
                return SamplerRef(sym.name, _DIMS[sym.type.kind])
            return self.uniform_value(sym.name, sym.type)
        if sym.kind == "input" or sym.kind == "builtin" and sym.name in ("gl_FragCoord", "gl_FrontFacing", "gl_PointCoord"):
            return self.input_value(sym)
        key = _key(sym)
        place = self.storage.get(key)
        if place is None:
            place = self.symbol_storage(sym, e)
        if isinstance(place, SamplerRef):
            return place
        return self.read_place(place)

    def index_value(self, e: A.Index) -> RValue:
        index = self.rvalue(e.index)
        if self.constants_only and const_values(index) is None:
            index = self.computed_constant_index(e.index)
        dynamic = const_values(index) is None
        base_ty = e.base.ty
        if base_ty.is_sampler:
            return self.sampler_element(e, index)
        uniform = _uniform_path(e.base) if dynamic else None
        if uniform is not None and base_ty.is_array:
            element = base_ty.element()
            if element.kind == "struct":
                return self.uniform_tree(uniform, element, 0, self.scaled_index(index, _registers(element), 0))
            reg = self.scaled_index(index, element.cols, 0)
            cols = [self.emit("uniform", (reg if c == 0 else self.scaled_index(reg, 1, c),), element.rows,
                              name=uniform, register=0) for c in range(element.cols)]
            return Mat(cols) if element.is_matrix else cols[0]
        if uniform is not None and base_ty.is_matrix:
            # m[k] of a uniform matrix: its column registers at a run-time offset
            return self.emit("uniform", (index,), base_ty.rows, name=uniform, register=0)
        if dynamic and isinstance(e.base, A.Name) and not base_ty.is_vector:
            place = self.storage.get(_key(e.base.ref)) or self.symbol_storage(e.base.ref, e.base)
            if isinstance(place, ArrPlace):
                return self.read_place(self.element_place(place, index))
            if isinstance(place, MatPlace):
                return self.read_place(Place(place.local, self.scaled_index(index, 1, place.base)))
        base = self.rvalue(e.base)
        if dynamic:
            if isinstance(base, Src):
                return self.dynamic_component(base, index)
            if isinstance(base, Mat):
                return self.dynamic_column(base, index)
            raise self.fail("dynamic indexing of this expression is not supported", e)
        i = int(const_values(index)[0])
        if isinstance(base, Mat):
            return base.cols[i]
        if isinstance(base, list):
            return base[i]
        return compose(Src(Value(base.width), (i,)), base)

    def sampler_element(self, e: A.Index, index: Src) -> SamplerRef:
        """``ts[1]`` of ``uniform sampler2D ts[N]``: the sampler named ``ts[1]``, a register of its own
        (fxc gives the array N consecutive s# and needs a literal index, X3512)."""
        array = self.rvalue(e.base)
        values = const_values(index)
        if values is None:
            raise self.fail("a sampler array must be indexed by a constant expression: D3D9 has no "
                            "indexed sampler registers", e.index)
        return SamplerRef(f"{array.name}[{int(values[0])}]", array.dim)

    def computed_constant_index(self, index: A.Expr) -> Src:
        """A constant expression's index computed by instructions (``W[N - 1]``): its value, so a
        constant expression never needs a run-time index."""
        value = self.constant_scalar(index)
        if value is None:
            raise NotConstant("index")
        return const_src([value])

    def dynamic_column(self, m: Mat, index: Src) -> Src:
        """``m[i]`` of a computed matrix with ``i`` unknown: selects over the columns."""
        result = m.cols[0]
        for k in range(1, len(m.cols)):
            hit = self.emit("sge", (index, const_src([k - 0.5])), 1)
            result = self.select(hit, m.cols[k], result)
        return result

    def dynamic_component(self, vector: Src, index: Src) -> Src:
        """``v[i]`` with ``i`` unknown: a chain of selects (compare the index with each position)."""
        result = compose(Src(Value(vector.width), (0,)), vector)
        for k in range(1, vector.width):
            hit = self.emit("sge", (index, const_src([k - 0.5])), 1)
            result = self.select(hit, compose(Src(Value(vector.width), (k,)), vector), result)
        return result

    # -------------------------------------------------------------- operators
    def unary(self, e: A.Unary) -> RValue:
        if e.op in ("++", "--"):
            return self.increment(e.operand, e.op, postfix=False)
        value = self.rvalue(e.operand)
        if e.op == "+":
            return value
        if e.op == "-":
            return self.map_tree(value, negate)
        if e.op == "!":
            return self.emit("add", (negate(value), const_src([1.0])), value.width)
        raise self.fail(f"operator '{e.op}' is not supported (no integer bit operations in D3D9)", e)

    def increment(self, target: A.Expr, op: str, postfix: bool) -> RValue:
        place = self.lvalue(target)
        old = self.read_place(place)
        delta = const_src([1.0 if op == "++" else -1.0])
        new = self.map_tree(old, lambda s: self.emit("add", (s, delta), s.width))
        self.store_tree(place, new, target.ty)
        return old if postfix else new

    def map_tree(self, value: RValue, fn: Callable[[Src], Src]) -> RValue:
        if isinstance(value, Src):
            return fn(value)
        if isinstance(value, Mat):
            return Mat([fn(c) for c in value.cols])
        if isinstance(value, list):
            return [self.map_tree(v, fn) for v in value]
        if isinstance(value, dict):
            return {k: self.map_tree(v, fn) for k, v in value.items()}
        return value

    def assign(self, e: A.Assign) -> RValue:
        if e.op == "=":
            value = self.rvalue(e.value)
        else:
            current = self.rvalue(e.target)
            value = self.arith(e.op[:-1], current, self.rvalue(e.value), e.target.ty, e.value.ty, e.ty, e)
        self.span = e.span
        self.store_tree(self.lvalue(e.target), value, e.ty)
        return value

    def binary(self, e: A.Binary) -> RValue:
        if e.op in ("<", ">", "<=", ">=", "==", "!=", "&&", "||", "^^"):
            return self.condition(e, negated=False)
        left, right = self.rvalue(e.left), self.rvalue(e.right)
        return self.arith(e.op, left, right, e.left.ty, e.right.ty, e.ty, e)

    def condition(self, e: A.Expr, negated: bool) -> Src:
        """A bool (0.0 / 1.0) for ``e``, or for ``!e`` when ``negated``, comparing directly."""
        if isinstance(e, A.Unary) and e.op == "!":
            return self.condition(e.operand, not negated)
        if not isinstance(e, A.Binary) or e.op not in _NEGATED and e.op not in ("&&", "||", "^^"):
            value = self.scalar(self.rvalue(e))
            return self.emit("add", (negate(value), const_src([1.0])), 1) if negated else value
        if e.op in ("&&", "||"):
            # De Morgan keeps the negation on the compares: !(a && b) = !a || !b
            a, b = self.condition(e.left, negated), self.condition(e.right, negated)
            conj = (e.op == "&&") != negated
            return self.emit("mul" if conj else "max", (a, b), 1)
        if e.op == "^^":
            a, b = self.rvalue(e.left), self.rvalue(e.right)
            return self.emit("seq" if negated else "sne", (a, b), 1)
        op = _NEGATED[e.op] if negated else e.op
        a, b = self.rvalue(e.left), self.rvalue(e.right)
        if op in ("==", "!="):
            if isinstance(a, Src) and a.width > 1:
                differs = self.any_of(self.emit("sne", (a, b), a.width))
                return differs if op == "!=" else self.emit("add", (negate(differs), const_src([1.0])), 1)
            return self.emit("seq" if op == "==" else "sne", (a, b), 1)
        if op in (">", "<="):
            a, b, op = b, a, _FLIP[op]
        return self.emit("slt" if op == "<" else "sge", (a, b), 1)

    def any_of(self, bools: Src) -> Src:
        result = compose(Src(Value(bools.width), (0,)), bools)
        for k in range(1, bools.width):
            result = self.emit("max", (result, compose(Src(Value(bools.width), (k,)), bools)), 1)
        return result

    def arith(self, op: str, a: RValue, b: RValue, aty: Type, bty: Type, rty: Type, node: A.Node) -> RValue:
        if isinstance(a, Mat) or isinstance(b, Mat):
            return self.matrix_arith(op, a, b, aty, bty, node)
        if op == "+":
            return self.emit("add", (a, b), max(a.width, b.width))
        if op == "-":
            return self.emit("add", (a, negate(b)), max(a.width, b.width))
        if op == "*":
            return self.emit("mul", (a, b), max(a.width, b.width))
        if op == "/":
            return self.divide(a, b, integer=rty.kind == "int")
        if op == "%" and rty.kind == "int":
            q = self.divide(a, b, integer=True)
            return self.emit("mad", (negate(q), b, a), max(a.width, b.width))
        raise self.fail(f"operator '{op}' is not supported (no integer bit operations in D3D9)", node)

    def divide(self, a: Src, b: Src, integer: bool = False) -> Src:
        width = max(a.width, b.width)
        bv = const_values(b)
        if bv is not None and all(v != 0 for v in bv):
            q = self.emit("mul", (a, const_src([1.0 / v for v in bv])), width)
        else:
            q = self.emit("mul", (a, self.emit("rcp", (b,), b.width)), width)
        return self.truncate(q) if integer else q

    def truncate(self, x: Src) -> Src:
        """int(x): round towards zero = floor for x >= 0, ceil for x < 0."""
        if const_values(x) is not None:
            return const_src([float(math.trunc(v)) for v in const_values(x)])
        floor = self.floor(x)
        ceil = self.emit("add", (x, self.emit("frc", (negate(x),), x.width)), x.width)
        return self.emit("cmp", (x, floor, ceil), x.width)

    def floor(self, x: Src) -> Src:
        return self.emit("add", (x, negate(self.emit("frc", (x,), x.width))), x.width)

    def matrix_arith(self, op: str, a: RValue, b: RValue, aty: Type, bty: Type, node: A.Node) -> RValue:
        if op == "*" and isinstance(a, Mat) and isinstance(b, Mat):
            return Mat([self.mat_vec(a, col) for col in b.cols])
        if op == "*" and isinstance(a, Mat) and isinstance(b, Src) and bty.is_vector:
            return self.mat_vec(a, b)
        if op == "*" and isinstance(b, Mat) and isinstance(a, Src) and aty.is_vector:
            return self.vec_mat(a, b)
        ops = {"+": "add", "-": "add", "*": "mul", "/": "div"}
        cols_a = a.cols if isinstance(a, Mat) else None
        cols_b = b.cols if isinstance(b, Mat) else None
        n = len(cols_a or cols_b)
        out = []
        for c in range(n):
            x = cols_a[c] if cols_a else a
            y = cols_b[c] if cols_b else b
            if op == "/":
                out.append(self.divide(x, y))
            else:
                y = negate(y) if op == "-" else y
                out.append(self.emit(ops[op], (x, y), max(x.width, y.width)))
        return Mat(out)

    def mat_vec(self, m: Mat, v: Src) -> Src:
        """m * v = sum_j column_j * v[j]: one mul and a mad per further column."""
        rows = m.cols[0].width
        acc = self.emit("mul", (m.cols[0], _comp(v, 0)), rows)
        for j in range(1, len(m.cols)):
            acc = self.emit("mad", (m.cols[j], _comp(v, j), acc), rows)
        return acc

    def vec_mat(self, v: Src, m: Mat) -> Src:
        """v * m: one dot product per column."""
        return self.gather([self.dot(v, col) for col in m.cols])

    def dot(self, a: Src, b: Src) -> Src:
        width = max(a.width, b.width)
        a, b = _widen(a, width), _widen(b, width)
        if width == 1:
            return self.emit("mul", (a, b), 1)
        if width == 2:
            return self.emit("dp2add", (a, b, const_src([0.0])), 1)
        return self.emit("dp3" if width == 3 else "dp4", (a, b), 1)

    def select(self, cond: Src, when_true: Src, when_false: Src) -> Src:
        width = max(when_true.width, when_false.width)
        return self.emit("cmp", (negate(cond), _widen(when_false, width), _widen(when_true, width)), width)

    def select_tree(self, cond: Src, a: RValue, b: RValue) -> RValue:
        if isinstance(a, Src):
            return self.select(cond, a, b)
        if isinstance(a, Mat):
            return Mat([self.select(cond, x, y) for x, y in zip(a.cols, b.cols)])
        if isinstance(a, list):
            return [self.select_tree(cond, x, y) for x, y in zip(a, b)]
        if isinstance(a, dict):
            return {k: self.select_tree(cond, a[k], b[k]) for k in a}
        raise self.fail("cannot select between these values")


def _uniform_path(e: A.Expr) -> str | None:
    """The register table a uniform (or a field of a uniform struct, ``lighting.lights``) is
    declared as; None for anything else."""
    if isinstance(e, A.Name):
        return e.ref.name if e.ref is not None and e.ref.kind == "uniform" else None
    if isinstance(e, A.Field) and e.swizzle is None:
        base = _uniform_path(e.base)
        return f"{base}.{e.name}" if base is not None and "[" not in base else None
    return None


def _contains_loop(node: A.Node, seen: set | None = None) -> bool:
    """A loop in ``node`` or in a user function it calls (transitively)."""
    seen = set() if seen is None else seen
    for n in _nodes(node):
        if isinstance(n, (A.For, A.While, A.DoWhile)):
            return True
        if isinstance(n, A.Call) and n.ref is not None and n.ref.kind == "user" and n.ref.decl is not None \
                and id(n.ref.decl) not in seen:
            seen.add(id(n.ref.decl))
            if n.ref.decl.body is not None and _contains_loop(n.ref.decl.body, seen):
                return True
    return False
