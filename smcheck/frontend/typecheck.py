"""Stage 3: the GLSL type checker.

``check(unit, sink)`` returns a *new* :class:`~smcheck.frontend.glsl_ast.TranslationUnit` in which every
expression has ``ty``, every :class:`Name` / :class:`Declarator` / :class:`Param` has its
:class:`Symbol`, every :class:`Call` / :class:`FunctionDecl` its :class:`FunctionRef`, and every
swizzle :class:`Field` its component indices:

    before:  Binary op='*'  (Name 'n')  (FloatLit 2.0)            # ty / ref all None
    after:   Binary op='*' ty=vec3  (Name 'n' ty=vec3 ref=local:n)  (FloatLit 2.0 ty=float)

Every rule violation becomes a located error in the sink and the checker keeps going: a bad
expression gets :data:`ERROR` as its type, and anything built on an :data:`ERROR` operand stays
silent, so one mistake yields one message.  Version rules follow ``unit.version`` / ``unit.es``
(``#version 330`` is treated as the core profile) and the ``#extension`` directives in force.

Built-in variables resolve to ``Symbol(kind='builtin')`` with ``direction`` 'out' for writable
outputs (gl_FragColor, gl_FragData, gl_FragDepth) and 'in' otherwise; built-in constants carry
``const_value``.  A user function's :class:`FunctionRef` is shared by its prototype, definition
and every call; its ``decl`` is filled in once, right after the definition has been typed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Callable

from smcheck.frontend import glsl_ast as A
from smcheck.frontend.builtins import (
    BUILTIN_FUNCTIONS,
    ES_DEFAULT_PRECISION,
    BuiltinFunction,
    BuiltinVariable,
    builtin_variables,
    unavailable_reason,
)
from smcheck.diagnostics import Diagnostic, DiagnosticSink, SmcheckError, Span
from smcheck.ir.foldxp import round_float32
from smcheck.frontend.glsl_ast import FunctionRef, Symbol
from smcheck.frontend.types import BOOL, FLOAT, INT, VOID, StructType, Type, type_named

ERROR = Type("error")  # the type of an expression already reported as wrong

_SWIZZLE_SETS = ("xyzw", "rgba", "stpq")
_LOGICAL_OPS = {"&&", "||", "^^"}
_RELATIONAL_OPS = {"<", ">", "<=", ">="}
_EQUALITY_OPS = {"==", "!="}
_ARITHMETIC_OPS = {"+", "-", "*", "/"}
_INTEGER_OPS = {"%", "<<", ">>", "&", "|", "^"}  # GLSL 1.30+
_UNSUPPORTED_TYPES = {"uint", "uvec2", "uvec3", "uvec4", "sampler1D", "sampler1DShadow", "sampler2DShadow"}
# Expressions that continue a left-deep chain; see ``_Checker.expr``.
_CHAIN_LINKS = (A.Binary, A.Field, A.Index)
# The symbol kind an unsupported interface block's names get, by the block's storage qualifier.
_BLOCK_SYMBOL_KIND = {"uniform": "uniform", "in": "input", "varying": "input", "out": "output"}
_KNOWN_LAYOUTS = {"location", "index", "origin_upper_left", "pixel_center_integer"}
# The texture functions the constant folder must never treat as constant expressions.
_NON_CONSTANT_BUILTINS = {n for n in BUILTIN_FUNCTIONS if n.startswith(("texture", "texel", "dFd", "fwidth", "noise"))}
_MODERN_NAME = {"texture2D": "texture", "textureCube": "texture", "texture3D": "texture",
                "texture2DProj": "textureProj", "texture3DProj": "textureProj",
                "texture2DLod": "textureLod", "textureCubeLod": "textureLod", "texture3DLod": "textureLod",
                "texture2DProjLod": "textureProjLod", "texture3DProjLod": "textureProjLod"}
_VARIABLE_HINTS = {"gl_FragColor": "declare 'out vec4 fragColor;'", "gl_FragData": "declare 'out vec4' outputs",
                   "gl_FragDepth": "use gl_FragDepthEXT with GL_EXT_frag_depth"}


def check(unit: A.TranslationUnit, sink: DiagnosticSink) -> A.TranslationUnit:
    """Type-check ``unit``; errors go to ``sink``.  Only :class:`SmcheckError` escapes."""
    try:
        return _Checker(unit, sink).run()
    except SmcheckError:
        raise
    except Exception as exc:  # a checker bug must still surface as a diagnostic, not a traceback
        raise SmcheckError(Diagnostic("error", unit.span, f"internal error in the type checker: {exc!r}",
                                      "E-internal")) from exc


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


# ---------------------------------------------------------------- the checker
class _Checker:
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

    def _check_output_mix(self) -> None:
        written = {name: span for name, span in self.written_builtins.items()
                   if self._builtin_available(name)}  # a removed one was already reported
        if "gl_FragColor" in written and "gl_FragData" in written:
            self.error(written["gl_FragData"], "cannot write both 'gl_FragColor' and 'gl_FragData'", "E-output")
        for name in ("gl_FragColor", "gl_FragData"):
            if name in written and self.user_outputs:
                self.error(written[name], f"cannot use '{name}' together with user-declared 'out' variables",
                           "E-output")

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

    # -- types ----------------------------------------------------------
    def resolve_type(self, spec: A.TypeSpec) -> tuple[Type, A.TypeSpec]:
        """The :class:`Type` a :class:`TypeSpec` names, and the spec with its expressions typed."""
        if spec.precision is not None:
            self._check_precision_allowed(spec.span)
        if spec.struct is not None:
            ty, typed_struct = self._struct_decl(spec.struct)
            spec = replace(spec, struct=typed_struct)
        else:
            ty = self._named_type(spec.name, spec.span)
        if spec.array_size is not None or spec.unsized_array:
            self._require_desktop(120, spec.span, "array types written on the type ('float[3] x')")
        if spec.array_size is not None:
            size, typed_size = self.array_size(spec.array_size, spec.array_span)
            spec = replace(spec, array_size=typed_size)
            if size is not None and not is_error(ty):
                ty = replace(ty, array=size)
        return ty, spec

    def _named_type(self, name: str, span: Span) -> Type:
        builtin = type_named(name)
        if builtin is not None:
            if builtin.is_matrix and builtin.rows != builtin.cols:
                self._require_desktop(120, span, f"non-square matrix type '{name}'")
            if builtin.kind == "sampler3D" and self.es and "GL_OES_texture_3D" not in self.extensions:
                self.error(span, "'sampler3D' requires #extension GL_OES_texture_3D : enable", "E-version")
            return builtin
        entry = self.lookup(name)
        if isinstance(entry, Type):
            return entry
        if name in _UNSUPPORTED_TYPES:
            self.error(span, f"type '{name}' is not supported by smcheck", "E-unsupported")
        else:
            self.error(span, f"'{name}': unknown type name", "E-undeclared")
        return ERROR

    def _struct_decl(self, decl: A.StructDecl) -> tuple[Type, A.StructDecl]:
        fields: list[tuple[str, Type]] = []
        typed_fields = []
        for member in decl.fields:
            if member.qualifiers.storage is not None:
                self.error(member.span, f"'{member.qualifiers.storage}' is not allowed on struct fields")
            base, spec = self.resolve_type(member.type)
            precision = member.qualifiers.precision or member.type.precision
            typed_decls = []
            for d in member.declarators:
                ty = self._declarator_type(base, d)
                if d.init is not None:
                    self.error(d.span, f"'{d.name}': struct fields cannot have initialisers")
                if any(n == d.name for n, _ in fields):
                    self.error(d.span, f"'{d.name}': duplicate field name in struct", "E-redefinition")
                self._require_precision(d.name, ty, precision, member.type.span)
                fields.append((d.name, ty))
                typed_decls.append(replace(d, array_size=self._typed_opt(d.array_size), init=None))
            typed_fields.append(replace(member, type=spec, declarators=tuple(typed_decls)))
        if decl.name is None:
            self.anonymous_structs += 1
            name = f"<anonymous struct {self.anonymous_structs}>"
        else:
            name = decl.name
        ty = Type("struct", struct=StructType(name, tuple(fields)))
        if decl.name is not None:
            self.declare(decl.name, ty, decl.span)
        return ty, replace(decl, fields=tuple(typed_fields))

    def array_size(self, expr: A.Expr, bracket: Span | None) -> tuple[int | None, A.Expr]:
        """The folded size inside ``[...]``; problems are reported at the ``[`` (``bracket``)."""
        typed = self.expr(expr)
        if is_error(typed.ty):
            return None, typed
        where = bracket or typed.span
        value = fold(typed) if typed.ty == INT else None
        if not isinstance(value, int) or isinstance(value, bool):
            self.error(where, "array size must be a constant integer expression", "E-const")
            return None, typed
        if value <= 0:
            self.error(where, f"array size must be greater than zero (got {value})", "E-const")
            return None, typed
        return value, typed

    def _declarator_type(self, base: Type, d) -> Type:
        if d.array_size is None or is_error(base):
            return base
        if base.is_array:
            self.error(d.span, f"'{d.name}': arrays of arrays are not allowed")
            return ERROR
        size, _ = self.array_size(d.array_size, d.array_span)
        return ERROR if size is None else replace(base, array=size)

    def _typed_opt(self, expr: A.Expr | None) -> A.Expr | None:
        # array sizes are re-typed quietly: the first pass already reported their problems
        if expr is None:
            return None
        mark = len(self.sink.items)
        typed = self.expr(expr)
        del self.sink.items[mark:]
        return typed

    # -- precision ------------------------------------------------------
    def _check_precision_allowed(self, span: Span) -> None:
        if not self.es and self.version < 130:
            self.error(span, "precision qualifiers require GLSL 1.30 or GLSL ES", "E-version")

    def effective_precision(self, ty: Type, explicit: str | None) -> str | None:
        if explicit is not None:
            return explicit
        key = _precision_key(ty)
        return self.precisions[-1].get(key) if key else None

    def _require_precision(self, name: str, ty: Type, explicit: str | None, span: Span) -> str | None:
        precision = self.effective_precision(ty, explicit)
        if self.es and precision is None and ty.kind == "float":
            self.error(span, f"'{name}': no precision for 'float': GLSL ES fragment shaders have no default "
                             "float precision (add 'precision mediump float;' or a precision qualifier)",
                       "E-precision")
        return precision

    def _precision_decl(self, decl: A.PrecisionDecl) -> A.PrecisionDecl:
        self._check_precision_allowed(decl.span)
        ty = type_named(decl.type.name)
        key = _precision_key(ty) if ty is not None and (ty.is_scalar or ty.is_sampler) else None
        if key is None:
            self.error(decl.span, f"precision statements apply only to float, int and sampler types, "
                                  f"not '{decl.type.name}'", "E-precision")
        else:
            # tolerate a parser that hands over its qualifier token instead of the bare word
            self.precisions[-1][key] = getattr(decl.precision, "value", decl.precision)
        return decl

    def _qualifier_decl(self, decl: A.QualifierDecl) -> A.QualifierDecl:
        if decl.qualifiers.invariant:
            self._require_desktop(120, decl.span, "'invariant'", es_ok=True)
        for name in decl.names:
            if not isinstance(self.lookup(name), Symbol):
                self.error(decl.span, f"'{name}': undeclared identifier", "E-undeclared")
        return decl

    def _interface_block(self, block: A.InterfaceBlock) -> A.InterfaceBlock:
        """The parser already reported the block as unsupported; its names get the error type, so
        ``b.v`` (or ``v`` for a block without an instance name) adds no further message."""
        kind = _BLOCK_SYMBOL_KIND.get(block.qualifiers.storage or "uniform", "global")
        if block.instance is not None:
            names = [(block.instance, block.span)]
        else:
            names = [(d.name, d.span) for member in block.members for d in member.declarators]
        for name, span in names:
            self.declare(name, Symbol(name, kind, ERROR, span), span)
        return block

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

    # -- variable declarations -------------------------------------------
    def _plan_output_locations(self) -> None:
        """Outputs without ``layout(location=)`` take the lowest locations no explicit one uses."""
        taken: set[int] = set()
        for d in self.unit.decls:
            if isinstance(d, A.VarDecl) and d.qualifiers.storage == "out":
                for lay in d.qualifiers.layout:
                    if lay.name == "location" and lay.value is not None:
                        taken.add(lay.value)
        self.free_locations = [n for n in range(64) if n not in taken]

    def _storage_kind(self, quals: A.Qualifiers, is_global: bool, span: Span) -> str:
        storage = quals.storage
        if storage is None:
            return "global" if is_global else "local"
        if storage == "const":
            return "const"
        if not is_global:
            self.error(span, f"'{storage}' cannot be used on local variables")
            return "local"
        if storage == "attribute":
            self.error(span, "'attribute' is not allowed in a fragment shader (use 'varying')", "E-version")
            return "input"
        if storage == "inout":
            self.error(span, "'inout' is only allowed on function parameters")
            return "global"
        if storage == "varying":
            if not self.es and self.version >= 330:
                self.error(span, "'varying' is not allowed in GLSL 3.30 core (use 'in')", "E-version")
            return "input"
        if storage in ("in", "out"):
            if self.es or self.version < 130:
                hint = "use 'varying'" if storage == "in" else "use gl_FragColor"
                self.error(span, f"'{storage}' global variables require GLSL 1.30 ({hint})", "E-version")
            return "input" if storage == "in" else "output"
        return "uniform"

    def _check_qualifiers(self, quals: A.Qualifiers, kind: str, span: Span) -> None:
        if quals.interpolation is not None:
            self._require_desktop(130, span, f"'{quals.interpolation}'")
            if kind != "input":
                self.error(span, f"'{quals.interpolation}' is only allowed on inputs")
        if quals.centroid:
            self._require_desktop(120, span, "'centroid'")
        if quals.invariant:
            self._require_desktop(120, span, "'invariant'", es_ok=True)
        for lay in quals.layout:
            if lay.name not in _KNOWN_LAYOUTS:
                self.error(lay.span, f"unknown layout qualifier '{lay.name}'")
            elif lay.name in ("location", "index"):
                if kind != "output":
                    self.error(lay.span, f"layout({lay.name}=) is only allowed on fragment shader outputs")
                elif (self.es or self.version < 330) and "GL_ARB_explicit_attrib_location" not in self.extensions:
                    self.error(lay.span, f"layout({lay.name}=) requires GLSL 3.30 or "
                                         "#extension GL_ARB_explicit_attrib_location : enable", "E-version")
                if lay.value is None:
                    self.error(lay.span, f"layout({lay.name}) needs a value")

    def _var_decl(self, decl: A.VarDecl, is_global: bool) -> A.VarDecl:
        quals = decl.qualifiers
        kind = self._storage_kind(quals, is_global, decl.span)
        self._check_qualifiers(quals, kind, decl.span)
        if quals.precision is not None and decl.type.precision is None:  # else resolve_type reports it
            self._check_precision_allowed(quals.span)
        base, spec = self.resolve_type(decl.type)
        explicit_precision = quals.precision or decl.type.precision
        declarators = tuple(self._declarator(d, decl, base, kind, explicit_precision, is_global)
                            for d in decl.declarators)
        return replace(decl, type=spec, declarators=declarators)

    def _declarator(self, d: A.Declarator, decl: A.VarDecl, base: Type, kind: str,
                    explicit_precision: str | None, is_global: bool) -> A.Declarator:
        ty = self._declarator_type(base, d)
        init = self.expr(d.init) if d.init is not None else None
        if d.unsized_array:
            ty = self._unsized_array_type(d, base, init)
        if init is not None and not is_error(ty) and not is_error(init.ty):
            self._check_initialiser(d, kind, ty, init, is_global)
        if kind == "const" and init is None:
            self.error(d.span, f"'{d.name}': const variable needs an initialiser", "E-const")
        if not is_error(ty) and _contains_sampler(ty) and kind != "uniform":
            self.error(d.span, f"'{d.name}': samplers must be declared 'uniform'")
        if ty.kind == "void":
            self.error(d.span, f"'{d.name}': variables cannot have type 'void'")
            ty = ERROR
        precision = self._require_precision(d.name, ty, explicit_precision, decl.type.span)
        const_value = _coerce(fold(init), ty) if kind == "const" and not is_error(ty) else None
        location = self._output_location(decl, ty) if kind == "output" else None
        symbol = Symbol(d.name, kind, ty, d.span, precision, const_value, location)
        if kind == "output":
            self.user_outputs.append(symbol)
        self.declare(d.name, symbol, d.span)
        typed_size = self._typed_opt(d.array_size)
        return replace(d, array_size=typed_size, init=init, ref=symbol)

    def _unsized_array_type(self, d: A.Declarator, base: Type, init: A.Expr | None) -> Type:
        if init is not None and not is_error(init.ty) and init.ty.is_array:
            return init.ty
        if init is None or not is_error(init.ty):
            self.error(d.span, f"'{d.name}': unsized array needs an array initialiser")
        return ERROR

    def _check_initialiser(self, d: A.Declarator, kind: str, ty: Type, init: A.Expr, is_global: bool) -> None:
        if kind == "input":
            self.error(init.span, f"'{d.name}': cannot initialise an input")
            return
        if kind == "output":
            self.error(init.span, f"'{d.name}': cannot initialise an output")
            return
        if kind == "uniform":
            self._require_desktop(120, init.span, "uniform initialisers")
        if not self.convertible(init.ty, ty):
            self.error(init.span, f"cannot convert from '{init.ty}' to '{ty}' in the initialiser of '{d.name}'")
            return
        if kind == "const" and not is_constant(init):
            self.error(init.span, f"'{d.name}': const initialiser is not a constant expression", "E-const")
        elif is_global and kind in ("global", "uniform") and not is_constant(init):
            self.error(init.span, f"initialiser of global '{d.name}' must be a constant expression", "E-const")

    def _output_location(self, decl: A.VarDecl, ty: Type) -> int | None:
        explicit = next((lay.value for lay in decl.qualifiers.layout if lay.name == "location"), None)
        if explicit is not None:
            return explicit
        width = ty.array or 1
        for start in self.free_locations:
            block = list(range(start, start + width))
            if all(n in self.free_locations for n in block):
                self.free_locations = [n for n in self.free_locations if n not in block]
                return start
        return None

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

    # -- statements -----------------------------------------------------
    def stmt(self, s: A.Stmt) -> A.Stmt:
        method: Callable = getattr(self, f"_stmt_{type(s).__name__}")
        return method(s)

    def _stmt_Block(self, s: A.Block) -> A.Block:
        self.push_scope()
        stmts = tuple(self.stmt(x) for x in s.stmts)
        self.pop_scope()
        return replace(s, stmts=stmts)

    def _stmt_DeclStmt(self, s: A.DeclStmt) -> A.DeclStmt:
        d = s.decl
        if isinstance(d, A.VarDecl):
            return replace(s, decl=self._var_decl(d, is_global=False))
        if isinstance(d, A.StructDecl):
            return replace(s, decl=self._struct_decl(d)[1])
        if isinstance(d, A.InterfaceBlock):
            return replace(s, decl=self._interface_block(d))
        return replace(s, decl=self._precision_decl(d))

    def _stmt_ExprStmt(self, s: A.ExprStmt) -> A.ExprStmt:
        return s if s.expr is None else replace(s, expr=self.expr(s.expr))

    def _stmt_If(self, s: A.If) -> A.If:
        """An ``if / else if / ... / else`` chain is checked link by link in a loop, so its length
        costs no recursion.  An ``else if`` needs no scope of its own: an ``if`` declares nothing."""
        links: list[tuple[A.If, A.Expr, A.Stmt]] = []
        while True:
            links.append((s, self.condition(s.cond, "if"), self._nested(s.then)))
            if not isinstance(s.otherwise, A.If):
                break
            s = s.otherwise
        typed = self._nested(s.otherwise) if s.otherwise is not None else None
        for link, cond, then in reversed(links):
            typed = replace(link, cond=cond, then=then, otherwise=typed)
        return typed

    def _nested(self, s: A.Stmt) -> A.Stmt:
        """A sub-statement that is not a block still gets its own scope (``if (c) float x;``)."""
        if isinstance(s, A.Block):
            return self.stmt(s)
        self.push_scope()
        out = self.stmt(s)
        self.pop_scope()
        return out

    def _loop_body(self, s: A.Stmt) -> A.Stmt:
        self.loop_depth += 1
        body = self._nested(s)
        self.loop_depth -= 1
        return body

    def _stmt_For(self, s: A.For) -> A.For:
        self.push_scope()
        init = self.stmt(s.init) if s.init is not None else None
        cond = self.condition(s.cond, "for") if s.cond is not None else None
        step = self.expr(s.step) if s.step is not None else None
        body = self._loop_body(s.body)
        self.pop_scope()
        return replace(s, init=init, cond=cond, step=step, body=body)

    def _stmt_While(self, s: A.While) -> A.While:
        cond = self.condition(s.cond, "while")
        return replace(s, cond=cond, body=self._loop_body(s.body))

    def _stmt_DoWhile(self, s: A.DoWhile) -> A.DoWhile:
        body = self._loop_body(s.body)
        return replace(s, body=body, cond=self.condition(s.cond, "do-while"))

    def _stmt_Break(self, s: A.Break) -> A.Break:
        if self.loop_depth == 0 and self.switch_depth == 0:
            self.error(s.span, "'break' outside a loop or switch")
        return s

    def _stmt_Switch(self, s: A.Switch) -> A.Switch:
        """The selector is a scalar int; labels are distinct constant ints; one default at most;
        no statement comes before the first label.  The body is one scope."""
        selector = self.expr(s.selector)
        if not is_error(selector.ty) and selector.ty != INT:
            self.error(selector.span, f"switch selector must be a scalar integer, not '{selector.ty}'")
        if s.body and not isinstance(s.body[0], A.CaseLabel):
            self.error(s.body[0].span, "statement before the first 'case' or 'default' label of a switch",
                       "E-syntax")
        self.push_scope()
        self.switch_depth += 1
        seen: dict[Any, Span] = {}
        body = []
        for stmt in s.body:
            body.append(self._case_label(stmt, seen) if isinstance(stmt, A.CaseLabel) else self.stmt(stmt))
        self.switch_depth -= 1
        self.pop_scope()
        return replace(s, selector=selector, body=tuple(body))

    def _case_label(self, label: A.CaseLabel, seen: dict) -> A.CaseLabel:
        """``seen`` maps each label value checked so far (None for default) to its span."""
        if label.value is None:
            if None in seen:
                self.error(label.span, "more than one 'default' label in a switch", "E-switch")
            seen.setdefault(None, label.span)
            return label
        value = self.expr(label.value)
        if is_error(value.ty):
            return replace(label, value=value)
        if value.ty != INT:
            self.error(value.span, f"case label must be a scalar integer, not '{value.ty}'", "E-switch")
        elif not is_constant(value) or fold(value) is None:
            self.error(value.span, "case label must be a constant integer expression", "E-switch")
        else:
            number = fold(value)
            if number in seen:
                first = seen[number]
                self.error(value.span, f"duplicate case label '{number}' (first used at line {first.line})",
                           "E-switch")
            seen.setdefault(number, label.span)
        return replace(label, value=value)

    def _stmt_CaseLabel(self, s: A.CaseLabel) -> A.CaseLabel:
        self.error(s.span, "'case' or 'default' label outside a switch statement", "E-syntax")
        return s

    def _stmt_Continue(self, s: A.Continue) -> A.Continue:
        if self.loop_depth == 0:
            self.error(s.span, "'continue' outside a loop")
        return s

    def _stmt_Discard(self, s: A.Discard) -> A.Discard:
        return s  # smcheck only checks fragment shaders, where discard is always allowed

    def _stmt_Return(self, s: A.Return) -> A.Return:
        value = self.expr(s.value) if s.value is not None else None
        expected = self.return_type
        if expected is None or is_error(expected):
            return replace(s, value=value)
        if value is None:
            if expected != VOID:
                self.error(s.span, f"'return' without a value in a function returning '{expected}'", "E-return")
        elif expected == VOID:
            self.error(s.span, "'return' with a value in a function returning 'void'", "E-return")
        elif not is_error(value.ty) and not self.convertible(value.ty, expected):
            self.error(value.span, f"cannot convert return value from '{value.ty}' to '{expected}'", "E-return")
        return replace(s, value=value)

    def condition(self, cond: A.Expr, what: str) -> A.Expr:
        typed = self.expr(cond)
        if not is_error(typed.ty) and typed.ty != BOOL:
            self.error(typed.span, f"'{what}' condition must be a scalar bool, not '{typed.ty}'")
        return typed

    # -- expressions ----------------------------------------------------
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
        return replace(e, ty=INT)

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

    def _builtin_available(self, name: str) -> bool:
        return unavailable_reason(self.builtin_vars[name].availability, self.version, self.es,
                                  self.extensions) is None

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
              "~": t.kind == "int" and (t.is_scalar or t.is_vector)}.get(e.op, False)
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
        if lt.kind != rt.kind or not lt.is_numeric or not rt.is_numeric:
            return None
        if op in _INTEGER_OPS:
            return _componentwise(lt, rt) if lt.kind == "int" else None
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

    # -- calls and constructors -----------------------------------------
    def _expr_Call(self, e: A.Call) -> A.Expr:
        args = tuple(self.expr(a) for a in e.args)
        if e.constructor is not None:
            return self._constructor_call(e, args, e.constructor)
        entry = self.lookup(e.callee)
        if isinstance(entry, Type) or (entry is None and type_named(e.callee) is not None):
            return self._constructor_call(e, args, A.TypeSpec(e.span, e.callee))
        if entry is None:
            self.error(e.span, f"'{e.callee}': undefined function (not declared before this call)", "E-undeclared")
            return replace(e, args=args, ty=ERROR)
        if isinstance(entry, Symbol):
            where = f" (hidden by the variable declared at {entry.span})" if entry.span else ""
            self.error(e.span, f"'{e.callee}' is not a function{where}", "E-undeclared")
            return replace(e, args=args, ty=ERROR)
        if _contains_error(a.ty for a in args):
            return replace(e, args=args, ty=ERROR)
        if isinstance(entry, _FunctionSet):
            return self._user_call(e, args, entry)
        return self._builtin_call(e, args, entry)

    def resolve(self, candidates: list[_Candidate], arg_types: tuple[Type, ...]) -> tuple[_Candidate | None, bool]:
        """Exact match first, then a unique match through implicit conversions.  (chosen, ambiguous)."""
        exact = [c for c in candidates if c.params == arg_types]
        if exact:
            return exact[0], False
        if not self.implicit:
            return None, False
        viable = [c for c in candidates if len(c.params) == len(arg_types)
                  and all(self.convertible(a, p) for a, p in zip(arg_types, c.params))]
        if len(viable) == 1:
            return viable[0], False
        return None, len(viable) > 1

    def _report_no_match(self, e: A.Call, arg_types: tuple[Type, ...], ambiguous: bool) -> None:
        sig = _signature(e.callee, arg_types)
        if ambiguous:
            self.error(e.span, f"ambiguous call to overloaded function '{sig}'", "E-overload")
        else:
            self.error(e.span, f"no matching overload for '{sig}'", "E-overload")

    def _builtin_call(self, e: A.Call, args: tuple[A.Expr, ...], overloads: tuple[BuiltinFunction, ...]) -> A.Expr:
        arg_types = tuple(a.ty for a in args)
        every = [_Candidate(f.params, f.directions, f.result, f) for f in overloads]
        available = [c for c in every if self._builtin_reason(c.target) is None]
        chosen, ambiguous = self.resolve(available, arg_types)
        if chosen is None and not ambiguous:
            fallback, _ = self.resolve(every, arg_types)
            if fallback is not None:
                reason = self._builtin_reason(fallback.target)
                hint = ""
                if "removed" in reason and e.callee in _MODERN_NAME:
                    hint = f" (use '{_MODERN_NAME[e.callee]}')"
                self.error(e.span, f"'{e.callee}' {reason}{hint}", "E-version")
                chosen = fallback
        if chosen is None:
            self._report_no_match(e, arg_types, ambiguous)
            return replace(e, args=args, ty=ERROR)
        self._check_out_arguments(e, args, chosen.directions)
        ref = FunctionRef("builtin", e.callee, chosen.result, chosen.params)
        return replace(e, args=args, ty=chosen.result, ref=ref)

    def _builtin_reason(self, fn: BuiltinFunction) -> str | None:
        return unavailable_reason(fn.availability, self.version, self.es, self.extensions)

    def _user_call(self, e: A.Call, args: tuple[A.Expr, ...], functions: _FunctionSet) -> A.Expr:
        arg_types = tuple(a.ty for a in args)
        candidates = [_Candidate(o.ref.params, o.directions, o.ref.result, o) for o in functions.overloads]
        chosen, ambiguous = self.resolve(candidates, arg_types)
        if chosen is None:
            self._report_no_match(e, arg_types, ambiguous)
            return replace(e, args=args, ty=ERROR)
        overload: _Overload = chosen.target
        if overload.first_call is None:
            overload.first_call = e.span
        if self.current_function is not None:
            caller = self.current_function
            self.refs[id(caller)] = caller
            self.calls.setdefault(id(caller), []).append((overload.ref, e.span))
        self._check_out_arguments(e, args, chosen.directions)
        return replace(e, args=args, ty=chosen.result, ref=overload.ref)

    def _check_out_arguments(self, e: A.Call, args: tuple[A.Expr, ...], directions: tuple[str, ...]) -> None:
        for i, (arg, direction) in enumerate(zip(args, directions), start=1):
            if direction in ("out", "inout"):
                self.require_lvalue(arg, f"argument {i} of '{e.callee}' ('{direction}' parameter)")

    def _constructor_call(self, e: A.Call, args: tuple[A.Expr, ...], spec: A.TypeSpec) -> A.Expr:
        element, typed_spec = self.resolve_type(replace(spec, array_size=None, unsized_array=False))
        is_array = spec.array_size is not None or spec.unsized_array
        bad = is_error(element) or _contains_error(a.ty for a in args)
        if is_array:
            typed_size = self._typed_opt(spec.array_size)
            typed_spec = replace(typed_spec, array_size=typed_size, unsized_array=spec.unsized_array)
        if bad:
            return replace(e, args=args, constructor=typed_spec, ty=ERROR)
        if is_array:
            ty = self._array_constructor(e, args, element, spec)
        elif element.kind == "struct":
            ty = self._struct_constructor(e, args, element)
        elif element.is_scalar or element.is_vector or element.is_matrix:
            ty = self._component_constructor(e, args, element)
        else:
            self.error(e.span, f"cannot construct a value of type '{element}'", "E-constructor")
            ty = ERROR
        if is_error(ty):
            return replace(e, args=args, constructor=typed_spec, ty=ERROR)
        params = tuple(a.ty for a in args)
        ref = FunctionRef("constructor", str(ty), ty, params)
        return replace(e, args=args, constructor=typed_spec, ty=ty, ref=ref)

    def _component_constructor(self, e: A.Call, args: tuple[A.Expr, ...], ty: Type) -> Type:
        name = str(ty)
        if not args:
            self.error(e.span, f"constructor '{name}' needs at least one argument", "E-constructor")
            return ERROR
        for a in args:
            if not (a.ty.is_scalar or a.ty.is_vector or a.ty.is_matrix):
                self.error(a.span, f"cannot construct '{name}' from a value of type '{a.ty}'", "E-constructor")
                return ERROR
        if len(args) == 1 and args[0].ty.is_scalar:
            return ty
        if ty.is_matrix and any(a.ty.is_matrix for a in args):
            if len(args) > 1:
                self.error(e.span, f"a matrix argument to constructor '{name}' must be its only argument",
                           "E-constructor")
                return ERROR
            ok = self._require_desktop(120, e.span, "constructing a matrix from a matrix")
            return ty if ok else ERROR
        needed = ty.components
        for a in args:
            if needed <= 0:
                self.error(e.span, f"too many arguments to constructor '{name}'", "E-constructor")
                return ERROR
            needed -= a.ty.components
        if ty.is_scalar or needed <= 0:
            return ty
        given = ty.components - needed
        self.error(e.span, f"not enough data for constructor '{name}': {given} of {ty.components} components",
                   "E-constructor")
        return ERROR

    def _struct_constructor(self, e: A.Call, args: tuple[A.Expr, ...], ty: Type) -> Type:
        fields = ty.struct.fields
        if len(args) != len(fields):
            self.error(e.span, f"constructor '{ty.struct.name}' expects {len(fields)} arguments, got {len(args)}",
                       "E-constructor")
            return ERROR
        for i, (a, (fname, ftype)) in enumerate(zip(args, fields), start=1):
            if not self.convertible(a.ty, ftype):
                self.error(a.span, f"argument {i} of constructor '{ty.struct.name}': cannot convert from "
                                   f"'{a.ty}' to '{ftype}' (field '{fname}')", "E-constructor")
                return ERROR
        return ty

    def _array_constructor(self, e: A.Call, args: tuple[A.Expr, ...], element: Type, spec: A.TypeSpec) -> Type:
        if not self._require_desktop(120, e.span, "array constructors"):
            return ERROR
        size = len(args)
        if spec.array_size is not None:
            declared, _ = self.array_size(spec.array_size, spec.array_span)
            if declared is None:
                return ERROR
            if declared != size:
                self.error(e.span, f"array constructor '{element}[{declared}]' given {size} arguments",
                           "E-constructor")
                return ERROR
        for i, a in enumerate(args, start=1):
            if not self.convertible(a.ty, element):
                self.error(a.span, f"array constructor argument {i}: cannot convert from '{a.ty}' to '{element}'",
                           "E-constructor")
                return ERROR
        return replace(element, array=size)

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


# ---------------------------------------------------------------- constant expressions
def is_constant(e: A.Expr) -> bool:
    """Whether a *typed* expression is a GLSL constant expression (section 4.3.3)."""
    while isinstance(e, _CHAIN_LINKS):  # left-deep chains in a loop, like ``_Checker.expr``
        operand = e.right if isinstance(e, A.Binary) else e.index if isinstance(e, A.Index) else None
        if operand is not None and not is_constant(operand):
            return False
        e = _chain_base(e)
    if isinstance(e, (A.IntLit, A.FloatLit, A.BoolLit)):
        return True
    if isinstance(e, A.Name):
        return e.ref is not None and (e.ref.kind == "const" or (e.ref.kind == "builtin" and e.ref.const_value is not None))
    if isinstance(e, A.Unary):
        return e.op not in ("++", "--") and is_constant(e.operand)
    if isinstance(e, A.Ternary):
        return is_constant(e.cond) and is_constant(e.then) and is_constant(e.otherwise)
    if isinstance(e, A.Call):
        if e.ref is None or e.ref.kind == "user" or e.callee in _NON_CONSTANT_BUILTINS:
            return False
        return all(is_constant(a) for a in e.args)
    return False


def fold(e: A.Expr | None) -> Any:
    """The value of a typed constant expression, or None when it is not constant (or not foldable).

    Scalars fold to Python bool/int/float (floats rounded to float32); vectors and matrices to a
    flat column-major tuple; arrays and structs to a tuple of element / field values.

    >>> fold(A.Binary(A.SPAN, "*", A.IntLit(A.SPAN, 4, ty=INT), A.IntLit(A.SPAN, 2, ty=INT), ty=INT))
    8
    """
    if e is None or is_error(e.ty) or not is_constant(e):
        return None
    try:
        return _fold(e)
    except (ArithmeticError, ValueError, TypeError, IndexError):
        return None


def _pack(values: list, ty: Type) -> Any:
    if ty.is_array or ty.kind == "struct":
        return tuple(values)
    cast = {"float": lambda v: round_float32(float(v)), "int": int, "bool": bool}[ty.kind]
    values = [cast(v) for v in values]
    return values[0] if ty.is_scalar else tuple(values)


def _coerce(value: Any, ty: Type) -> Any:
    """A folded value converted to the declared type (``const float x = 1;`` holds 1.0)."""
    if value is None or ty.is_array or ty.kind == "struct":
        return value
    return _pack(_flat(value), ty)


def _flat(value: Any) -> list:
    return list(value) if isinstance(value, tuple) else [value]


def _fold(e: A.Expr) -> Any:
    """Left-deep chains fold from the innermost link outwards in a loop (no recursion per link)."""
    links = []
    while isinstance(e, _CHAIN_LINKS):
        links.append(e)
        e = _chain_base(e)
    value = _fold_leaf(e)
    for link in reversed(links):
        value = _fold_link(link, value)
    return value


def _chain_base(e: A.Expr) -> A.Expr:
    """The operand a chain link continues: the left operand of ``a + b``, the base of ``a.b`` and ``a[i]``."""
    return e.left if isinstance(e, A.Binary) else e.base


def _fold_link(e: A.Expr, inner: Any) -> Any:
    if isinstance(e, A.Binary):
        return _fold_binary(e.op, inner, e.left.ty, _fold(e.right), e.right.ty, e.ty)
    if isinstance(e, A.Field):
        return _fold_field(e, inner)
    index = _fold(e.index)
    if inner is None or index is None:
        return None
    if e.base.ty.is_matrix:
        rows = e.base.ty.rows
        return _pack(_flat(inner)[index * rows:(index + 1) * rows], e.ty)
    return _flat(inner)[index]


def _fold_leaf(e: A.Expr) -> Any:
    if isinstance(e, (A.IntLit, A.BoolLit)):
        return e.value
    if isinstance(e, A.FloatLit):
        return round_float32(e.value)
    if isinstance(e, A.Name):
        return e.ref.const_value
    if isinstance(e, A.Unary):
        return _fold_unary(e.op, _fold(e.operand), e.ty)
    if isinstance(e, A.Ternary):
        cond = _fold(e.cond)
        return None if cond is None else _fold(e.then if cond else e.otherwise)
    if isinstance(e, A.Call):
        args = [_fold(a) for a in e.args]
        if any(a is None for a in args):
            return None
        if e.ref.kind == "constructor":
            return _fold_constructor(e.ty, args, [a.ty for a in e.args])
        return _fold_builtin(e.callee, args, [a.ty for a in e.args], e.ty)
    return None


def _fold_field(e: A.Field, base: Any) -> Any:
    if base is None:
        return None
    if e.swizzle is not None:
        comps = _flat(base)
        return _pack([comps[i] for i in e.swizzle], e.ty)
    names = [n for n, _ in e.base.ty.struct.fields]
    return base[names.index(e.name)]


def _fold_unary(op: str, value: Any, ty: Type) -> Any:
    if value is None:
        return None
    fn = {"-": lambda v: -v, "+": lambda v: v, "!": lambda v: not v, "~": lambda v: ~v}[op]
    return _pack([fn(v) for v in _flat(value)], ty)


_SCALAR_OPS: dict[str, Callable[[Any, Any], Any]] = {
    "+": lambda a, b: a + b, "-": lambda a, b: a - b, "*": lambda a, b: a * b,
    "%": lambda a, b: a % b, "<<": lambda a, b: a << b, ">>": lambda a, b: a >> b,
    "&": lambda a, b: a & b, "|": lambda a, b: a | b, "^": lambda a, b: a ^ b,
}


def _divide(a, b):
    if isinstance(a, int) and isinstance(b, int):
        return int(a / b)  # GLSL integer division truncates toward zero
    return a / b


def _fold_binary(op: str, lv: Any, lt: Type, rv: Any, rt: Type, ty: Type) -> Any:
    if lv is None or rv is None:
        return None
    if op in _LOGICAL_OPS:
        return {"&&": lv and rv, "||": lv or rv, "^^": lv != rv}[op]
    lc, rc = _flat(lv), _flat(rv)
    if lt.kind != rt.kind:  # implicit int -> float
        lc, rc = [float(v) for v in lc], [float(v) for v in rc]
    if op in _EQUALITY_OPS:
        return (lc == rc) == (op == "==")
    if op in _RELATIONAL_OPS:
        a, b = lc[0], rc[0]
        return {"<": a < b, ">": a > b, "<=": a <= b, ">=": a >= b}[op]
    if op == "*" and not lt.is_scalar and not rt.is_scalar and (lt.is_matrix or rt.is_matrix):
        return _pack(_matmul(lc, lt, rc, rt), ty)
    n = max(len(lc), len(rc))
    lc = lc * n if len(lc) == 1 else lc
    rc = rc * n if len(rc) == 1 else rc
    fn = _divide if op == "/" else _SCALAR_OPS[op]
    return _pack([fn(a, b) for a, b in zip(lc, rc)], ty)


def _matmul(lc: list, lt: Type, rc: list, rt: Type) -> list:
    """Column-major product; a vector on the left is a row vector, on the right a column."""
    l_rows, l_cols = (1, lt.rows) if lt.is_vector else (lt.rows, lt.cols)
    r_rows, r_cols = (rt.rows, 1) if rt.is_vector else (rt.rows, rt.cols)
    out = []
    for c in range(r_cols):
        for r in range(l_rows):
            out.append(sum(lc[k * l_rows + r] * rc[c * r_rows + k] for k in range(l_cols)))
    return out


def _fold_constructor(ty: Type, args: list, arg_types: list[Type]) -> Any:
    if ty.is_array or ty.kind == "struct":
        return tuple(args)
    if ty.is_matrix:
        return _pack(_matrix_components(ty, args, arg_types), ty)
    comps = [c for a in args for c in _flat(a)]
    if len(comps) == 1:
        comps = comps * ty.components
    return _pack(comps[:ty.components], ty)


def _matrix_components(ty: Type, args: list, arg_types: list[Type]) -> list:
    if len(args) == 1 and arg_types[0].is_scalar:  # diagonal
        return [args[0] if r == c else 0.0 for c in range(ty.cols) for r in range(ty.rows)]
    if len(args) == 1 and arg_types[0].is_matrix:  # resize: identity outside the source
        src, st = _flat(args[0]), arg_types[0]
        return [src[c * st.rows + r] if r < st.rows and c < st.cols else float(r == c)
                for c in range(ty.cols) for r in range(ty.rows)]
    return [c for a in args for c in _flat(a)][:ty.components]


def _smoothstep(e0, e1, x):
    t = min(max((x - e0) / (e1 - e0), 0.0), 1.0)
    return t * t * (3.0 - 2.0 * t)


_FOLD_COMPONENTWISE: dict[str, Callable[..., Any]] = {
    "radians": math.radians, "degrees": math.degrees, "sin": math.sin, "cos": math.cos, "tan": math.tan,
    "asin": math.asin, "acos": math.acos, "exp": math.exp, "log": math.log, "exp2": lambda x: 2.0 ** x,
    "log2": math.log2, "sqrt": math.sqrt, "inversesqrt": lambda x: 1.0 / math.sqrt(x), "abs": abs,
    "sign": lambda x: (x > 0) - (x < 0), "floor": math.floor, "ceil": math.ceil,
    "fract": lambda x: x - math.floor(x), "trunc": math.trunc, "pow": math.pow,
    "mod": lambda x, y: x - y * math.floor(x / y), "min": min, "max": max,
    "clamp": lambda x, lo, hi: min(max(x, lo), hi), "mix": lambda x, y, a: x * (1.0 - a) + y * a,
    "step": lambda edge, x: 0.0 if x < edge else 1.0, "smoothstep": _smoothstep,
}


def _fold_builtin(name: str, args: list, arg_types: list[Type], ty: Type) -> Any:
    if name == "atan" and len(args) == 2:
        return _fold_builtin_map(math.atan2, args, ty)
    if name == "atan":
        return _fold_builtin_map(math.atan, args, ty)
    if name in _FOLD_COMPONENTWISE:
        return _fold_builtin_map(_FOLD_COMPONENTWISE[name], args, ty)
    if name == "dot":
        return round_float32(sum(a * b for a, b in zip(_flat(args[0]), _flat(args[1]))))
    if name == "length":
        return round_float32(math.sqrt(sum(a * a for a in _flat(args[0]))))
    return None  # not folded; still a constant expression, just without a known value


def _fold_builtin_map(fn: Callable[..., Any], args: list, ty: Type) -> Any:
    n = ty.components
    columns = [_flat(a) * n if len(_flat(a)) == 1 else _flat(a) for a in args]
    return _pack([fn(*parts) for parts in zip(*columns)], ty)
