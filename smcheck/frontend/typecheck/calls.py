"""Calls: built-in functions, user functions, overload resolution, constructors.

Resolution takes an exact match first, then a unique match through the implicit int -> float
conversion where the version has it; more than one is an ambiguity.  A built-in that exists but
not in this version is still matched (against every overload), so the message says *why* it
cannot be used.  ``out`` / ``inout`` arguments must be l-values, and a user call is recorded in
the call graph for the recursion check.  Constructors: scalar, vector and matrix (from components,
a diagonal, or a matrix), struct (one argument per field) and array (``float[3](...)``, 1.20+).
"""

from __future__ import annotations

from dataclasses import replace

from smcheck.frontend import glsl_ast as A
from smcheck.frontend.builtins import BuiltinFunction, unavailable_reason
from smcheck.frontend.glsl_ast import FunctionRef, Symbol
from smcheck.frontend.typecheck.checker import (
    ERROR,
    CheckerBase,
    _Candidate,
    _contains_error,
    _FunctionSet,
    _Overload,
    _signature,
    is_error,
)
from smcheck.frontend.types import Type, type_named

_MODERN_NAME = {"texture2D": "texture", "textureCube": "texture", "texture3D": "texture",
                "texture2DProj": "textureProj", "texture3DProj": "textureProj",
                "texture2DLod": "textureLod", "textureCubeLod": "textureLod", "texture3DLod": "textureLod",
                "texture2DProjLod": "textureProjLod", "texture3DProjLod": "textureProjLod"}


class CallChecker(CheckerBase):
    """Calls of built-in and user functions, and constructors."""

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
