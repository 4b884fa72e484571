"""Declarations: type specifiers, structs, array sizes, precision, qualifiers, variables, blocks.

``resolve_type`` turns a :class:`~smcheck.frontend.glsl_ast.TypeSpec` into a
:class:`~smcheck.frontend.types.Type` (struct declarations and array sizes included); a variable
declaration gets its storage kind from its qualifiers and the version rules, each declarator its
:class:`~smcheck.frontend.glsl_ast.Symbol` (a ``const`` with its initialiser, and the folded
value of an int or bool one; an ``out`` with its location), and its initialiser is checked.
Also the ``precision`` statement, the default precisions it sets, the ES rule that a float needs
one, and the output mix checked at the end.
"""

from __future__ import annotations

from dataclasses import replace

from smcheck.diagnostics import Span
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.glsl_ast import Symbol
from smcheck.frontend.typecheck.checker import (
    ERROR,
    CheckerBase,
    _contains_sampler,
    _precision_key,
    is_error,
)
from smcheck.frontend.typecheck.constants import (
    _coerce,
    fold,
    holds_floats,
    is_constant,
)
from smcheck.frontend.types import INT, StructType, Type, type_named

_UNSUPPORTED_TYPES = {"sampler1D", "sampler1DShadow", "sampler2DShadow"}
# The symbol kind an unsupported interface block's names get, by the block's storage qualifier.
_BLOCK_SYMBOL_KIND = {"uniform": "uniform", "in": "input", "varying": "input", "out": "output"}
_KNOWN_LAYOUTS = {"location", "index", "origin_upper_left", "pixel_center_integer"}
_BLOCK_LAYOUTS = {"std140", "shared", "packed", "row_major", "column_major", "binding", "offset", "align"}


class DeclarationChecker(CheckerBase):
    """Type specifiers, structs, array sizes, precision, qualifiers, variables, blocks."""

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
            if builtin.kind == "uint":
                self._require_desktop(130, span, f"type '{name}'")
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
        """A uniform block is a uniform struct named by its instance (``b.v``; an instance array is an
        array of structs), or, without an instance name, one uniform per member (``v``): D3D9 has no
        buffers, and fxc gives the members constant registers as it does plain uniforms."""
        if (block.qualifiers.storage or "uniform") != "uniform":
            return self._unsupported_block(block)
        self._require_desktop(140, block.span, "uniform blocks")
        self._check_block_layouts(block)
        fields = tuple(replace(m, qualifiers=replace(m.qualifiers, storage=None, layout=())) for m in block.members)
        struct_ty, typed = self._struct_decl(A.StructDecl(block.span, None, fields))
        struct_ty = Type("struct", struct=StructType(block.block_name, struct_ty.struct.fields))
        for name, ty in struct_ty.struct.fields:
            if _contains_sampler(ty):
                self.error(block.span, f"'{name}': a sampler cannot be a member of a uniform block")
        if block.instance is None:
            declarators = tuple(self._block_member_uniform(member, d, struct_ty.struct)
                                for member in typed.fields for d in member.declarators)
        else:
            declarators = (self._block_instance(block, struct_ty),)
        return replace(block, members=typed.fields, declarators=declarators)

    def _block_instance(self, block: A.InterfaceBlock, struct_ty: Type) -> A.Declarator:
        ty, typed_size = struct_ty, None
        if block.array_size is not None:
            size, typed_size = self.array_size(block.array_size, block.array_span)
            ty = replace(struct_ty, array=size) if size is not None else ERROR
        symbol = Symbol(block.instance, "uniform", ty, block.span)
        self.declare(block.instance, symbol, block.span)
        return A.Declarator(block.span, block.instance, array_size=typed_size, ref=symbol)

    def _block_member_uniform(self, member: A.VarDecl, d: A.Declarator, struct: StructType) -> A.Declarator:
        ty = struct.field(d.name) or ERROR
        precision = self.effective_precision(ty, member.qualifiers.precision or member.type.precision)
        symbol = Symbol(d.name, "uniform", ty, d.span, precision)
        self.declare(d.name, symbol, d.span)
        return replace(d, ref=symbol)

    def _check_block_layouts(self, block: A.InterfaceBlock) -> None:
        """Packing and matrix-order layouts change nothing in D3D9 constant registers: accepted."""
        layouts = [*block.qualifiers.layout, *(lay for m in block.members for lay in m.qualifiers.layout)]
        for lay in layouts:
            if lay.name not in _BLOCK_LAYOUTS:
                self.error(lay.span, f"unknown layout qualifier '{lay.name}' on a uniform block")

    def _unsupported_block(self, block: A.InterfaceBlock) -> A.InterfaceBlock:
        """The parser already reported an ``in`` / ``out`` block as unsupported; its names get the
        error type, so ``b.v`` (or ``v`` for a block without an instance name) adds no further message."""
        kind = _BLOCK_SYMBOL_KIND.get(block.qualifiers.storage or "uniform", "global")
        if block.instance is not None:
            names = [(block.instance, block.span)]
        else:
            names = [(d.name, d.span) for member in block.members for d in member.declarators]
        for name, span in names:
            self.declare(name, Symbol(name, kind, ERROR, span), span)
        return block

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
        # Only what typing needs is folded: an int or bool const.  A float one means what the
        # same expression means at run time, so the lowering computes it from the initialiser.
        folds = kind == "const" and not is_error(ty) and not holds_floats(ty)
        const_value = _coerce(fold(init), ty) if folds else None
        location = self._output_location(decl, ty) if kind == "output" else None
        symbol = Symbol(d.name, kind, ty, d.span, precision, const_value, location,
                        initialiser=init if kind == "const" else None)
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
        elif is_global and (kind == "uniform" or kind == "global" and self.es) and not is_constant(init):
            # desktop GLSL lets a global start from uniforms (three's Frei-Chen: 1.0 / aspect), as glslang does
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

    def _check_output_mix(self) -> None:
        written = {name: span for name, span in self.written_builtins.items()
                   if self._builtin_available(name)}  # a removed one was already reported
        if "gl_FragColor" in written and "gl_FragData" in written:
            self.error(written["gl_FragData"], "cannot write both 'gl_FragColor' and 'gl_FragData'", "E-output")
        for name in ("gl_FragColor", "gl_FragData"):
            if name in written and self.user_outputs:
                self.error(written[name], f"cannot use '{name}' together with user-declared 'out' variables",
                           "E-output")
