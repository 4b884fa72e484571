"""The checker's state and what every construct shares: scopes, diagnostics, version rules.

:class:`CheckerBase` holds the state of one walk over a translation unit (the scope stack, the
precision defaults in force, the function being checked, the call graph, the outputs seen) and
drives it (:meth:`CheckerBase.run`).  The construct mixins (``declarations``, ``functions``,
``statements``, ``expressions``, ``calls``) add the rules; the package ``__init__`` composes them.
Also here: the helpers on :class:`~smcheck.frontend.types.Type` and on left-deep chains that
several constructs use, and the records of user overloads.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from smcheck.diagnostics import DiagnosticSink, Span
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.builtins import (
    BUILTIN_FUNCTIONS,
    ES_DEFAULT_PRECISION,
    BuiltinVariable,
    builtin_variables,
    unavailable_reason,
)
from smcheck.frontend.glsl_ast import FunctionRef, Symbol
from smcheck.frontend.types import Type

ERROR = Type("error")  # the type of an expression already reported as wrong

# Operator classes, shared by typing (expressions) and folding (constants).
_LOGICAL_OPS = {"&&", "||", "^^"}
_RELATIONAL_OPS = {"<", ">", "<=", ">="}
_EQUALITY_OPS = {"==", "!="}
_INTEGER_OPS = {"%", "<<", ">>", "&", "|", "^"}  # GLSL 1.30+
# Expressions that continue a left-deep chain; see ``ExpressionChecker.expr``.
_CHAIN_LINKS = (A.Binary, A.Field, A.Index)


# ---------------------------------------------------------------- type helpers
def is_error(t: Type | None) -> bool:
    return t is None or t.kind == "error"


def _contains_error(types) -> bool:
    return any(is_error(t) for t in types)


def _same_shape(a: Type, b: Type) -> bool:
    return a.rows == b.rows and a.cols == b.cols and a.array is None and b.array is None


def _int_to_float(t: Type) -> Type:
    return t.with_kind("float") if t.kind == "int" else t


def _contains_sampler(t: Type) -> bool:
    if t.is_sampler:
        return True
    return t.struct is not None and any(_contains_sampler(ft) for _, ft in t.struct.fields)


def _precision_key(t: Type) -> str | None:
    """Which default-precision slot a type draws on: 'float', 'int', a sampler name, or None."""
    if t.kind in ("float", "int") or t.is_sampler:
        return t.kind
    if t.kind == "uint":
        return "int"
    return None


def _signature(name: str, types) -> str:
    return f"{name}({', '.join(map(str, types))})"


@dataclass
class _Overload:
    """One user function signature (prototype and/or definition)."""

    ref: FunctionRef
    directions: tuple[str, ...]
    defined: bool = False
    first_call: Span | None = None


@dataclass
class _FunctionSet:
    name: str
    overloads: list[_Overload] = field(default_factory=list)

    def find(self, params: tuple[Type, ...]) -> _Overload | None:
        return next((o for o in self.overloads if o.ref.params == params), None)


@dataclass(frozen=True)
class _Candidate:
    params: tuple[Type, ...]
    directions: tuple[str, ...]
    result: Type
    target: Any  # BuiltinFunction | _Overload


def _chain_base(e: A.Expr) -> A.Expr:
    """The operand a chain link continues: the left operand of ``a + b``, the base of ``a.b`` and ``a[i]``."""
    return e.left if isinstance(e, A.Binary) else e.base


# ---------------------------------------------------------------- the state
class CheckerBase:
    """One walk over a translation unit: its state, diagnostics, scopes and the driver."""

    def __init__(self, unit: A.TranslationUnit, sink: DiagnosticSink):
        self.unit = unit
        self.sink = sink
        self.version = unit.version
        self.es = unit.es
        self.extensions = {name for name, behaviour in unit.extensions if behaviour != "disable"}
        # int -> float implicit conversion: desktop GLSL 1.20 and later only.
        self.implicit = not self.es and self.version >= 120
        self.builtin_vars: dict[str, BuiltinVariable] = builtin_variables(self.version, self.es)
        self.builtin_symbols: dict[str, Symbol] = {}
        self.scopes: list[dict[str, Any]] = [{}]
        self.precisions: list[dict[str, str]] = [dict(ES_DEFAULT_PRECISION) if self.es else {}]
        self.return_type: Type | None = None
        self.loop_depth = 0
        self.switch_depth = 0  # switches enclosing the statement being checked ('break' may leave them)
        self.const_params: set[int] = set()  # id() of Symbols of 'const in' parameters
        self.anonymous_structs = 0
        self.free_locations: list[int] = []
        self.user_outputs: list[Symbol] = []
        self.written_builtins: dict[str, Span] = {}
        self.current_function: FunctionRef | None = None
        self.calls: dict[int, list[tuple[FunctionRef, Span]]] = {}  # id(caller ref) -> callees
        self.refs: dict[int, FunctionRef] = {}

    # -- diagnostics ----------------------------------------------------
    def error(self, span: Span | None, message: str, code: str = "E-type") -> None:
        self.sink.error(span, message, code)

    # -- driver ---------------------------------------------------------
    def run(self) -> A.TranslationUnit:
        self._plan_output_locations()
        decls = tuple(self._external(d) for d in self.unit.decls)
        self._check_main()
        self._check_undefined_calls()
        self._check_recursion()
        self._check_output_mix()
        return replace(self.unit, decls=decls)

    def _external(self, decl):
        if isinstance(decl, A.FunctionDecl):
            return self._function(decl)
        if isinstance(decl, A.VarDecl):
            return self._var_decl(decl, is_global=True)
        if isinstance(decl, A.StructDecl):
            return self._struct_decl(decl)[1]
        if isinstance(decl, A.PrecisionDecl):
            return self._precision_decl(decl)
        if isinstance(decl, A.QualifierDecl):
            return self._qualifier_decl(decl)
        if isinstance(decl, A.InterfaceBlock):
            return self._interface_block(decl)
        self.error(decl.span, f"unsupported declaration {type(decl).__name__}")
        return decl

    # -- scopes ---------------------------------------------------------
    def push_scope(self) -> None:
        self.scopes.append({})
        self.precisions.append(dict(self.precisions[-1]))

    def pop_scope(self) -> None:
        self.scopes.pop()
        self.precisions.pop()

    def lookup(self, name: str):
        """Innermost user entry, then a built-in variable, then the built-in functions."""
        for scope in reversed(self.scopes):
            if name in scope:
                return scope[name]
        if name in self.builtin_vars:
            return self._builtin_symbol(name)
        return BUILTIN_FUNCTIONS.get(name)

    def declare(self, name: str, entry: Any, span: Span) -> bool:
        scope = self.scopes[-1]
        if name.startswith("gl_"):
            self.error(span, f"'{name}': identifiers starting with 'gl_' are reserved", "E-redefinition")
            return False
        if name in scope:
            self.error(span, f"'{name}': redefinition", "E-redefinition")
            return False
        scope[name] = entry
        return True

    def _builtin_symbol(self, name: str) -> Symbol:
        if name not in self.builtin_symbols:
            var = self.builtin_vars[name]
            self.builtin_symbols[name] = Symbol(
                name, "builtin", var.type, None, var.es_precision if self.es else None,
                const_value=var.value, direction="out" if var.writable else "in")
        return self.builtin_symbols[name]

    def _builtin_available(self, name: str) -> bool:
        return unavailable_reason(self.builtin_vars[name].availability, self.version, self.es,
                                  self.extensions) is None

    def _require_desktop(self, version: int, span: Span, what: str, es_ok: bool = False) -> bool:
        """Error unless desktop GLSL >= ``version`` (or ES when ``es_ok``)."""
        if self.es and not es_ok:
            self.error(span, f"{what}: not available in GLSL ES 1.00", "E-version")
            return False
        if not self.es and self.version < version:
            self.error(span, f"{what} requires GLSL {version // 100}.{version % 100:02d} "
                             f"(#version {version})", "E-version")
            return False
        return True

    if TYPE_CHECKING:  # provided by the construct mixins; declared here for type checkers
        def expr(self, e: A.Expr) -> A.Expr: ...
        def stmt(self, s: A.Stmt) -> A.Stmt: ...
        def condition(self, cond: A.Expr, what: str) -> A.Expr: ...
        def convertible(self, src: Type, dst: Type) -> bool: ...
        def promote(self, lt: Type, rt: Type) -> tuple[Type, Type]: ...
        def require_lvalue(self, target: A.Expr, what: str) -> None: ...
        def resolve_type(self, spec: A.TypeSpec) -> tuple[Type, A.TypeSpec]: ...
        def array_size(self, expr: A.Expr, bracket: Span | None) -> tuple[int | None, A.Expr]: ...
        def _typed_opt(self, expr: A.Expr | None) -> A.Expr | None: ...
        def _require_precision(self, name: str, ty: Type, explicit: str | None, span: Span) -> str | None: ...
        def _check_precision_allowed(self, span: Span) -> None: ...
        def _var_decl(self, decl: A.VarDecl, is_global: bool) -> A.VarDecl: ...
        def _struct_decl(self, decl: A.StructDecl) -> tuple[Type, A.StructDecl]: ...
        def _precision_decl(self, decl: A.PrecisionDecl) -> A.PrecisionDecl: ...
        def _qualifier_decl(self, decl: A.QualifierDecl) -> A.QualifierDecl: ...
        def _interface_block(self, block: A.InterfaceBlock) -> A.InterfaceBlock: ...
        def _plan_output_locations(self) -> None: ...
        def _check_output_mix(self) -> None: ...
        def _function(self, fn: A.FunctionDecl) -> A.FunctionDecl: ...
        def _check_main(self) -> None: ...
        def _check_undefined_calls(self) -> None: ...
        def _check_recursion(self) -> None: ...
