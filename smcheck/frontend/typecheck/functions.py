"""Function definitions and prototypes: signatures, parameters, overload sets, whole-program rules.

A user function's overloads live in one :class:`_FunctionSet` in the global scope; a prototype and
its definition share one :class:`~smcheck.frontend.glsl_ast.FunctionRef`.  After the walk, the
driver checks that ``void main()`` exists, that every called prototype was defined and that no
function calls itself, directly or through others.  A non-void function must return on every path
(:func:`_always_returns`; ``discard`` counts as an exit, and so does ``for(;;)`` without ``break``).
"""

from __future__ import annotations

from dataclasses import replace

from smcheck.diagnostics import Span
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.builtins import BUILTIN_FUNCTIONS
from smcheck.frontend.glsl_ast import FunctionRef, Symbol
from smcheck.frontend.typecheck.checker import (
    ERROR,
    CheckerBase,
    _contains_error,
    _contains_sampler,
    _FunctionSet,
    _Overload,
    _signature,
    is_error,
)
from smcheck.frontend.types import VOID, Type


class FunctionChecker(CheckerBase):
    """Function definitions, prototypes and parameters; the whole-program function rules."""

    # -- functions ------------------------------------------------------
    def _function(self, fn: A.FunctionDecl) -> A.FunctionDecl:
        result, return_spec = self.resolve_type(fn.return_type)
        name_span = fn.name_span or fn.span
        if not is_error(result) and result.kind != "void":
            self._require_precision(fn.name, result, fn.return_type.precision, fn.return_type.span)
        params = [p for p in fn.params if not (p.name is None and p.type.name == "void" and len(fn.params) == 1)]
        param_info = [self._param_type(p) for p in params]
        param_types = tuple(t for t, _ in param_info)
        directions = tuple(p.direction for p in params)
        overload = self._declare_function(fn, result, param_types, directions, name_span)
        self.push_scope()
        typed_params = tuple(self._param(p, t, spec) for p, (t, spec) in zip(params, param_info))
        body = None
        if fn.body is not None:
            self.return_type = result
            self.current_function = overload.ref if overload is not None else None
            body = replace(fn.body, stmts=tuple(self.stmt(s) for s in fn.body.stmts))
            if not is_error(result) and result != VOID and not _always_returns(body):
                self.error(name_span, f"'{fn.name}': not all paths return a value", "E-return")
            self.return_type = None
            self.current_function = None
        self.pop_scope()
        ref = overload.ref if overload is not None else FunctionRef("user", fn.name, result, param_types)
        typed = replace(fn, return_type=return_spec, params=typed_params, body=body, ref=ref)
        if fn.body is not None and overload is not None:
            object.__setattr__(ref, "decl", typed)  # the one late write: see the module docstring
        return typed

    def _param_type(self, p: A.Param) -> tuple[Type, A.TypeSpec]:
        ty, spec = self.resolve_type(p.type)
        if p.precision is not None and p.type.precision is None:  # else resolve_type reports it
            self._check_precision_allowed(p.span)
        if p.array_size is not None and not is_error(ty):
            size, _ = self.array_size(p.array_size, p.array_span)
            ty = ERROR if size is None else replace(ty, array=size)
        if ty.kind == "void":
            self.error(p.span, "function parameters cannot have type 'void'")
            ty = ERROR
        return ty, spec

    def _param(self, p: A.Param, ty: Type, spec: A.TypeSpec) -> A.Param:
        if p.const and p.direction != "in":
            self.error(p.span, f"'const' cannot be combined with '{p.direction}'")
        if _contains_sampler(ty) and p.direction != "in":
            self.error(p.span, "samplers can only be 'in' parameters")
        precision = self._require_precision(p.name or "parameter", ty, p.precision or p.type.precision, p.type.span)
        symbol = Symbol(p.name or "", "param", ty, p.span, precision, direction=p.direction)
        if p.const:
            self.const_params.add(id(symbol))
        if p.name is not None:
            self.declare(p.name, symbol, p.span)
        return replace(p, type=spec, array_size=self._typed_opt(p.array_size), ref=symbol)

    def _declare_function(self, fn: A.FunctionDecl, result: Type, params: tuple[Type, ...],
                          directions: tuple[str, ...], span: Span) -> _Overload | None:
        if fn.name == "main" and (result != VOID or params):
            self.error(span, "'main' must be declared 'void main()'", "E-main")
        if self.es and fn.name in BUILTIN_FUNCTIONS:
            self.error(span, f"'{fn.name}': built-in functions cannot be redefined or overloaded in GLSL ES",
                       "E-redefinition")
        if _contains_error(params) or is_error(result):
            return None
        entry = self.scopes[0].get(fn.name)
        if entry is None:
            entry = _FunctionSet(fn.name)
            if not self.declare(fn.name, entry, span):
                return None
        elif not isinstance(entry, _FunctionSet):
            self.error(span, f"'{fn.name}': redefinition (already declared as a variable or type)",
                       "E-redefinition")
            return None
        overload = entry.find(params)
        if overload is None:
            overload = _Overload(FunctionRef("user", fn.name, result, params), directions)
            entry.overloads.append(overload)
        else:
            if overload.ref.result != result:
                self.error(span, f"'{_signature(fn.name, params)}': return type differs from an earlier "
                                 "declaration", "E-redefinition")
            if overload.directions != directions:
                self.error(span, f"'{_signature(fn.name, params)}': parameter qualifiers differ from an "
                                 "earlier declaration", "E-redefinition")
            if fn.body is not None and overload.defined:
                self.error(span, f"'{_signature(fn.name, params)}': function redefinition", "E-redefinition")
        if fn.body is not None:
            overload.defined = True
        return overload

    def _check_main(self) -> None:
        entry = self.scopes[0].get("main")
        mains = entry.overloads if isinstance(entry, _FunctionSet) else []
        if not any(o.defined and not o.ref.params and o.ref.result == VOID for o in mains):
            self.error(self.unit.span, "missing 'void main()': a fragment shader needs an entry point", "E-main")

    def _check_undefined_calls(self) -> None:
        for entry in self.scopes[0].values():
            if isinstance(entry, _FunctionSet):
                for o in entry.overloads:
                    if not o.defined and o.first_call is not None:
                        self.error(o.first_call, f"'{_signature(o.ref.name, o.ref.params)}': function is called "
                                                 "but never defined", "E-undefined")

    def _check_recursion(self) -> None:
        """GLSL forbids recursion, direct or through other functions (it has no call stack)."""
        state: dict[int, str] = {}  # 'active' while on the DFS path, then 'done'
        reported: set[int] = set()

        def visit(ref: FunctionRef) -> None:
            state[id(ref)] = "active"
            for callee, span in self.calls.get(id(ref), []):
                if state.get(id(callee)) == "active" and id(callee) not in reported:
                    reported.add(id(callee))
                    self.error(span, f"'{callee.name}': recursion is not allowed in GLSL", "E-recursion")
                elif id(callee) not in state:
                    visit(callee)
            state[id(ref)] = "done"

        for ref in self.refs.values():
            if id(ref) not in state:
                visit(ref)


# ---------------------------------------------------------------- control flow
def _always_returns(s: A.Stmt | None) -> bool:
    """True when every path through ``s`` ends in ``return`` (or ``discard``)."""
    if s is None:
        return False
    if isinstance(s, (A.Return, A.Discard)):
        return True
    if isinstance(s, A.Block):
        return any(_always_returns(x) for x in s.stmts)
    while isinstance(s, A.If):  # an else-if chain, link by link
        if not _always_returns(s.then):
            return False
        s = s.otherwise
        if not isinstance(s, A.If):
            return _always_returns(s)
    if isinstance(s, A.DoWhile):
        return _always_returns(s.body)
    if isinstance(s, (A.For, A.While)):
        forever = s.cond is None or (isinstance(s.cond, A.BoolLit) and s.cond.value)
        return forever and not _has_break(s.body)
    if isinstance(s, A.Switch):
        # Every entry point (default included, so no value skips the body) runs to a return
        # before it could reach the end of the body or a break.
        labels = [i for i, x in enumerate(s.body) if isinstance(x, A.CaseLabel)]
        has_default = any(s.body[i].value is None for i in labels)
        return has_default and all(_returns_before_break(s.body[i + 1:]) for i in labels)
    return False


def _returns_before_break(stmts: tuple[A.Stmt, ...]) -> bool:
    for x in stmts:
        if _always_returns(x):
            return True
        if _has_break(x):
            return False
    return False


def _has_break(s: A.Stmt | None) -> bool:
    while isinstance(s, A.If):  # an else-if chain, link by link
        if _has_break(s.then):
            return True
        s = s.otherwise
    if isinstance(s, A.Break):
        return True
    if isinstance(s, A.Block):
        return any(_has_break(x) for x in s.stmts)
    return False  # a break inside a nested loop leaves only that loop
