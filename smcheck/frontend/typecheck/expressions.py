"""Expressions: names, operators, assignments, ``?:``, fields and swizzles, indexing, l-values.

``expr`` types a left-deep chain (``a + b + c``, ``s.a.b``, ``m[i][j]``) from its innermost link
outwards in a loop, so only real nesting costs recursion depth.  Operator typing follows GLSL:
component-wise arithmetic with scalar broadcast, the linear-algebra ``*``, relational operators on
scalars, ``==`` on equal types, the implicit int -> float conversion where the version allows it.
An operand already typed :data:`~smcheck.frontend.typecheck.checker.ERROR` makes the result
``ERROR`` without a message.  Calls and constructors are in ``calls``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from smcheck.diagnostics import Span
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.builtins import unavailable_reason
from smcheck.frontend.glsl_ast import Symbol
from smcheck.frontend.typecheck.checker import (
    _CHAIN_LINKS,
    _EQUALITY_OPS,
    _INTEGER_OPS,
    _LOGICAL_OPS,
    _RELATIONAL_OPS,
    ERROR,
    CheckerBase,
    _chain_base,
    _contains_sampler,
    _int_to_float,
    _same_shape,
    is_error,
)
from smcheck.frontend.typecheck.constants import fold, is_constant
from smcheck.frontend.types import BOOL, FLOAT, INT, UINT, VOID, Type

_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
_INTEGER_KINDS = ("int", "uint")
_VARIABLE_HINTS = {"gl_FragColor": "declare 'out vec4 fragColor;'", "gl_FragData": "declare 'out vec4' outputs",
                   "gl_FragDepth": "use gl_FragDepthEXT with GL_EXT_frag_depth"}


class ExpressionChecker(CheckerBase):
    """Every expression kind but calls, one ``_expr_<Node>`` / ``_link_<Node>`` method each."""

    def expr(self, e: A.Expr) -> A.Expr:
        """``e`` typed.  A left-deep chain (``a + b + c``, ``s.a.b``, ``m[i][j]``) is typed from its
        innermost link outwards in a loop, so only real nesting costs recursion depth."""
        links = []
        while isinstance(e, _CHAIN_LINKS):
            links.append(e)
            e = _chain_base(e)
        method: Callable = getattr(self, f"_expr_{type(e).__name__}")
        typed = method(e)
        for link in reversed(links):
            typed = getattr(self, f"_link_{type(link).__name__}")(link, typed)
        return typed

    def _expr_IntLit(self, e: A.IntLit) -> A.Expr:
        return replace(e, ty=UINT if e.unsigned else INT)

    def _expr_FloatLit(self, e: A.FloatLit) -> A.Expr:
        return replace(e, ty=FLOAT)

    def _expr_BoolLit(self, e: A.BoolLit) -> A.Expr:
        return replace(e, ty=BOOL)

    def _expr_Name(self, e: A.Name) -> A.Expr:
        entry = self.lookup(e.name)
        if isinstance(entry, Symbol):
            if entry.kind == "builtin":
                self._check_builtin_variable(e.name, e.span)
            return replace(e, ty=entry.type, ref=entry)
        if entry is None:
            self.error(e.span, f"'{e.name}': undeclared identifier", "E-undeclared")
        elif isinstance(entry, Type):
            self.error(e.span, f"'{e.name}': is a type name, not a variable")
        else:
            self.error(e.span, f"'{e.name}': is a function, not a variable")
        return replace(e, ty=ERROR)


    def _check_builtin_variable(self, name: str, span: Span) -> None:
        reason = unavailable_reason(self.builtin_vars[name].availability, self.version, self.es, self.extensions)
        if reason is not None:
            hint = f" ({_VARIABLE_HINTS[name]})" if name in _VARIABLE_HINTS else ""
            self.error(span, f"'{name}' {reason}{hint}", "E-version")

    def _expr_Unary(self, e: A.Unary) -> A.Expr:
        operand = self.expr(e.operand)
        t = operand.ty
        if is_error(t):
            return replace(e, operand=operand, ty=ERROR)
        if e.op in ("++", "--"):
            return replace(e, operand=operand, ty=self._increment(e.op, operand))
        ok = {"-": t.is_numeric, "+": t.is_numeric, "!": t == BOOL,
              "~": t.kind in _INTEGER_KINDS and (t.is_scalar or t.is_vector)}.get(e.op, False)
        if e.op == "~" and ok and not self._require_desktop(130, e.span, "operator '~'"):
            return replace(e, operand=operand, ty=ERROR)
        if not ok:
            self.error(e.span, f"no operation '{e.op}' for an operand of type '{t}'")
            return replace(e, operand=operand, ty=ERROR)
        return replace(e, operand=operand, ty=t)

    def _expr_Postfix(self, e: A.Postfix) -> A.Expr:
        operand = self.expr(e.operand)
        if is_error(operand.ty):
            return replace(e, operand=operand, ty=ERROR)
        return replace(e, operand=operand, ty=self._increment(e.op, operand))

    def _increment(self, op: str, operand: A.Expr) -> Type:
        if not operand.ty.is_numeric:
            self.error(operand.span, f"no operation '{op}' for an operand of type '{operand.ty}'")
            return ERROR
        self.require_lvalue(operand, f"'{op}'")
        return operand.ty

    def _link_Binary(self, e: A.Binary, left: A.Expr) -> A.Expr:
        right = self.expr(e.right)
        if is_error(left.ty) or is_error(right.ty):
            return replace(e, left=left, right=right, ty=ERROR)
        at_op = e.op_span or e.span
        if e.op in _INTEGER_OPS and not self._require_desktop(130, at_op, f"operator '{e.op}'"):
            return replace(e, left=left, right=right, ty=ERROR)
        ty = self.binary_type(e.op, left.ty, right.ty)
        if ty is None:
            self.error(at_op, self._operand_message(e.op, left.ty, right.ty))
            ty = ERROR
        return replace(e, left=left, right=right, ty=ty)

    def _operand_message(self, op: str, lt: Type, rt: Type) -> str:
        message = (f"wrong operand types: no operation '{op}' exists that takes a left-hand operand of type "
                   f"'{lt}' and a right operand of type '{rt}'")
        if {lt.kind, rt.kind} == {"int", "float"} and not self.implicit:
            message += " (implicit int-to-float conversion needs desktop GLSL 1.20 or later)"
        return message

    def promote(self, lt: Type, rt: Type) -> tuple[Type, Type]:
        """Apply the implicit int -> float conversion to the int side, where the version allows it."""
        if self.implicit and {lt.kind, rt.kind} == {"int", "float"}:
            return _int_to_float(lt), _int_to_float(rt)
        return lt, rt

    def binary_type(self, op: str, lt: Type, rt: Type) -> Type | None:
        """Result type of ``lt op rt``, or None when no such operation exists."""
        if op in _LOGICAL_OPS:
            return BOOL if lt == BOOL and rt == BOOL else None
        lt, rt = self.promote(lt, rt)
        if op in _RELATIONAL_OPS:
            return BOOL if lt == rt and lt.is_scalar and lt.is_numeric else None
        if op in _EQUALITY_OPS:
            comparable = lt == rt and not _contains_sampler(lt) and (not lt.is_array or not self.es)
            return BOOL if comparable else None
        if op in ("<<", ">>"):  # int and uint mix freely; the result has the left operand's type
            integers = lt.kind in _INTEGER_KINDS and rt.kind in _INTEGER_KINDS
            return lt if integers and (rt.is_scalar or rt.rows == lt.rows) and not lt.is_array else None
        if lt.kind != rt.kind or not lt.is_numeric or not rt.is_numeric:
            return None
        if op in _INTEGER_OPS:
            return _componentwise(lt, rt) if lt.kind in _INTEGER_KINDS else None
        if op == "*" and not lt.is_scalar and not rt.is_scalar and (lt.is_matrix or rt.is_matrix):
            return _linear_algebra(lt, rt)
        return _componentwise(lt, rt)

    def convertible(self, src: Type, dst: Type) -> bool:
        if src == dst:
            return True
        return self.implicit and src.kind == "int" and dst.kind == "float" and _same_shape(src, dst)

    def _expr_Assign(self, e: A.Assign) -> A.Expr:
        target, value = self.expr(e.target), self.expr(e.value)
        if is_error(target.ty) or is_error(value.ty):
            return replace(e, target=target, value=value, ty=ERROR)
        self.require_lvalue(target, "assignment")
        at_op = e.op_span or e.span
        if e.op == "=":
            if not self.convertible(value.ty, target.ty):
                self.error(at_op, f"cannot convert from '{value.ty}' to '{target.ty}' in assignment")
        else:
            op = e.op[:-1]
            if op in _INTEGER_OPS and not self._require_desktop(130, at_op, f"operator '{e.op}'"):
                return replace(e, target=target, value=value, ty=ERROR)
            result = self.binary_type(op, target.ty, value.ty)
            if result != target.ty:
                self.error(at_op, self._operand_message(e.op, target.ty, value.ty))
        if target.ty.is_array:
            self._require_desktop(120, at_op, "assigning whole arrays")
        return replace(e, target=target, value=value, ty=target.ty)

    def _expr_Ternary(self, e: A.Ternary) -> A.Expr:
        cond = self.condition(e.cond, "?:")
        then, otherwise = self.expr(e.then), self.expr(e.otherwise)
        if is_error(cond.ty) or is_error(then.ty) or is_error(otherwise.ty):
            return replace(e, cond=cond, then=then, otherwise=otherwise, ty=ERROR)
        lt, rt = self.promote(then.ty, otherwise.ty)
        if lt != rt:
            self.error(e.span, f"'?:' branches have different types '{then.ty}' and '{otherwise.ty}'")
            return replace(e, cond=cond, then=then, otherwise=otherwise, ty=ERROR)
        return replace(e, cond=cond, then=then, otherwise=otherwise, ty=lt)

    def _expr_Sequence(self, e: A.Sequence) -> A.Expr:
        items = tuple(self.expr(x) for x in e.items)
        return replace(e, items=items, ty=items[-1].ty if items else VOID)

    def _link_Field(self, e: A.Field, base: A.Expr) -> A.Expr:
        t = base.ty
        if is_error(t):
            return replace(e, base=base, ty=ERROR)
        if e.name.endswith("()"):
            return self._method(e, base)
        if t.kind == "struct" and not t.is_array:
            field_type = t.struct.field(e.name)
            if field_type is None:
                self.error(e.name_span or e.span, f"'{e.name}': no such field in struct '{t.struct.name}'", "E-field")
                return replace(e, base=base, ty=ERROR)
            return replace(e, base=base, ty=field_type)
        if t.is_vector:
            indices, problem = parse_swizzle(e.name, t.rows)
            if problem is not None:
                self.error(e.name_span or e.span, problem, "E-swizzle")
                return replace(e, base=base, ty=ERROR)
            ty = Type(t.kind) if len(indices) == 1 else Type(t.kind, len(indices))
            return replace(e, base=base, ty=ty, swizzle=indices)
        self.error(e.name_span or e.span, f"'.{e.name}': cannot select a field or swizzle of '{t}'", "E-field")
        return replace(e, base=base, ty=ERROR)

    def _method(self, e: A.Field, base: A.Expr) -> A.Expr:
        """``array.length()`` (GLSL 1.20): the array's size, a constant int."""
        at = e.name_span or e.span
        if e.name != "length()" or not base.ty.is_array:
            self.error(at, f"'.{e.name}': only arrays have a method, length()", "E-field")
            return replace(e, base=base, ty=ERROR)
        if not self._require_desktop(120, at, "array .length()"):
            return replace(e, base=base, ty=ERROR)
        return A.IntLit(e.span, base.ty.array, ty=INT)

    def _link_Index(self, e: A.Index, base: A.Expr) -> A.Expr:
        index = self.expr(e.index)
        t = base.ty
        if is_error(t) or is_error(index.ty):
            return replace(e, base=base, index=index, ty=ERROR)
        if index.ty != INT:
            self.error(index.span, f"index must be a scalar int, not '{index.ty}'")
            return replace(e, base=base, index=index, ty=ERROR)
        if t.is_array:
            ty, length = t.element(), t.array
        elif t.is_matrix:
            ty, length = t.column(), t.cols
        elif t.is_vector:
            ty, length = Type(t.kind), t.rows
        else:
            self.error(e.span, f"'{t}' cannot be indexed")
            return replace(e, base=base, index=index, ty=ERROR)
        value = fold(index) if is_constant(index) else None
        if isinstance(value, int) and not 0 <= value < length:
            self.error(index.span, f"index {value} is out of range for '{t}'")
        return replace(e, base=base, index=index, ty=ty)

    # -- l-values -------------------------------------------------------
    def require_lvalue(self, target: A.Expr, what: str) -> None:
        problem = self.lvalue_problem(target)
        if problem is not None:
            message = problem if what == "assignment" else f"{what}: {problem}"
            on_member = "swizzle" in problem and isinstance(target, A.Field)
            span = (target.name_span or target.span) if on_member else target.span
            self.error(span, message, "E-lvalue")

    def lvalue_problem(self, e: A.Expr) -> str | None:
        """Why ``e`` cannot be assigned to, or None; records writes to built-in outputs."""
        while not is_error(e.ty):
            if isinstance(e, A.Name):
                return self._symbol_lvalue_problem(e.ref, e.span)
            if isinstance(e, A.Field):
                if e.swizzle is not None and len(set(e.swizzle)) != len(e.swizzle):
                    twice = next(ch for ch in e.name if e.name.count(ch) > 1)
                    return f"cannot assign to swizzle '.{e.name}' with repeated components (duplicate '{twice}')"
                e = e.base
            elif isinstance(e, A.Index):
                e = e.base
            else:
                return "assignment target is not an l-value"
        return None

    def _symbol_lvalue_problem(self, sym: Symbol | None, span: Span) -> str | None:
        if sym is None:
            return None
        if sym.kind == "builtin":
            if sym.direction != "out":
                what = "built-in constant" if sym.const_value is not None else "built-in input"
                return f"cannot assign to {what} '{sym.name}' (read-only)"
            self.written_builtins.setdefault(sym.name, span)
            return None
        if id(sym) in self.const_params:
            return f"cannot assign to const parameter '{sym.name}'"
        label = {"uniform": "uniform", "input": "input", "const": "const variable"}.get(sym.kind)
        return f"cannot assign to {label} '{sym.name}' (read-only)" if label else None


# ---------------------------------------------------------------- swizzles
def parse_swizzle(name: str, size: int) -> tuple[tuple[int, ...], str | None]:
    """Component indices of ``.name`` on a vector of ``size``, or a message saying what is wrong.

    >>> parse_swizzle("zyx", 3)
    ((2, 1, 0), None)
    >>> parse_swizzle("xyzq", 4)[1]
    "swizzle '.xyzq' mixes component sets"
    """
    if len(name) > 4:
        return (), f"swizzle '.{name}' has more than 4 components"
    sets = [s for s in _SWIZZLE_SETS if name[0] in s]
    if not sets or any(ch not in "".join(_SWIZZLE_SETS) for ch in name):
        return (), f"invalid swizzle '.{name}'"
    chosen = sets[0]
    if any(ch not in chosen for ch in name):
        return (), f"swizzle '.{name}' mixes component sets"
    indices = tuple(chosen.index(ch) for ch in name)
    beyond = next((name[i] for i, n in enumerate(indices) if n >= size), None)
    if beyond is not None:
        return (), f"swizzle '.{name}' selects component '{beyond}' beyond a {size}-component vector"
    return indices, None


# ---------------------------------------------------------------- operator typing
def _componentwise(lt: Type, rt: Type) -> Type | None:
    if lt == rt:
        return lt
    if lt.is_scalar:
        return rt
    if rt.is_scalar:
        return lt
    return None


def _linear_algebra(lt: Type, rt: Type) -> Type | None:
    """``*`` with a matrix on at least one side (neither side scalar): the linear-algebra product."""
    if lt.is_matrix and rt.is_matrix:
        return Type("float", lt.rows, rt.cols) if lt.cols == rt.rows else None
    if lt.is_matrix and rt.is_vector:
        return Type("float", lt.rows) if lt.cols == rt.rows else None
    if lt.is_vector and rt.is_matrix:
        return Type("float", rt.cols) if lt.rows == rt.rows else None
    return None
