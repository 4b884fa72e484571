"""Storage: where each variable lives, and reading and writing it.

Uniforms, samplers, varyings and outputs go into the program's tables; every other variable (and
every ``out`` too) gets a place tree of :class:`~smcheck.ir.nodes.Local` slots, written with
``store`` and read with ``load``: a matrix is an array of column slots, a struct one slot tree per
field.  An array no profile's registers can hold is refused before its elements are lowered
(E-array-size).  Varyings and uniform registers are read once, at the top of the program; a uniform
array of structs is one register table (``lights c0 48``), so a run-time index can address it.
Outputs are written once, at the end, for the targets the shader writes.  Also the l-values: the
place an assignment target names.
"""

from __future__ import annotations

import functools

from smcheck.diagnostics import SmcheckError, Span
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
    _key,
)
from smcheck.ir.lower.constants import NotConstant
from smcheck.ir.nodes import Inst, Src, Value
from smcheck.ir.passes.util import compose, const_src, const_values, make_src


def _needs_storage(sym: A.Symbol) -> bool:
    """A ``const`` is read through its value (``constants``), except that an array also gets a
    slot: a loop may index it with its counter before unrolling (stored once; unused slots are
    removed)."""
    return sym.type.is_array


class StorageLowering(Builder):
    """Declarations' storage, the program's interface tables, loads and stores, l-values."""

    # -------------------------------------------------------------- declarations and storage
    def global_decl(self, decl: A.VarDecl | A.InterfaceBlock) -> None:
        for d in decl.declarators:
            sym = d.ref
            if sym is None:
                continue
            if sym.kind == "uniform":
                self.declare_uniform(sym.name, sym.type)
            elif sym.kind == "input":
                for name, width in _input_registers(sym.name, sym.type, d):
                    self.program.inputs[name] = ir.InputInfo(name, width, partial=sym.precision in ("lowp", "mediump"))
            elif sym.kind == "output":
                self.declare_output(sym, f"color{sym.location or 0}")
            elif sym.kind in ("global", "local") or sym.kind == "const" and _needs_storage(sym):
                self.storage[sym] = self.new_storage(sym.name, sym.type, d.span)
                if d.init is not None:
                    self.span = d.span
                    self.store_tree(self.storage[sym], self.rvalue(d.init), sym.type)

    def declare_uniform(self, name: str, ty: Type) -> None:
        if ty.is_sampler and ty.is_array:
            for i in range(ty.array):  # one register per element, as fxc's s0..s(N-1)
                self.program.samplers[f"{name}[{i}]"] = ir.SamplerInfo(f"{name}[{i}]", _DIMS[ty.kind])
        elif ty.is_sampler:
            self.program.samplers[name] = ir.SamplerInfo(name, _DIMS[ty.kind])
        elif ty.is_array and ty.element().kind == "struct":
            # one register file, element after element, each leaf in registers of its own (as
            # fxc lays out "lights c0 48"), so a run-time index can address it
            self.program.uniforms[name] = ir.UniformInfo(name, 4, _registers(ty), ty.array)
        elif ty.kind == "struct":
            for fname, fty in ty.struct.fields:
                self.declare_uniform(f"{name}.{fname}", fty)
        else:
            element = ty.element()
            self.program.uniforms[name] = ir.UniformInfo(name, element.rows, element.cols * (ty.array or 1), ty.array)

    def declare_output(self, sym: A.Symbol, target: str) -> None:
        key = _key(sym)
        if key in self.outputs:
            return
        place = self.new_storage(sym.name, sym.type)
        self.storage[key] = place
        self.outputs[key] = (place, target)

    def new_storage(self, name: str, ty: Type, span: Span | None = None):
        if ty.is_array:
            _check_array_size(name, ty, span or self.span)
        if ty.kind == "struct":
            return {fname: self.new_storage(f"{name}.{fname}", fty) for fname, fty in ty.struct.fields}
        if ty.is_array:
            element = ty.element()
            if element.kind == "struct":
                return [self.new_storage(f"{name}[{i}]", element) for i in range(ty.array)]
            return ArrPlace(self.new_local(name, element.rows, ty.array * element.cols), ty.array, element,
                            element.cols)
        if ty.is_matrix:
            return MatPlace(self.new_local(name, ty.rows, ty.cols), 0, ty.cols)
        if ty.is_sampler:
            return None
        return Place(self.new_local(name, ty.rows))

    def symbol_storage(self, sym: A.Symbol, node: A.Node):
        if self.constants_only:
            raise NotConstant(sym.name)
        key = _key(sym)
        if key in self.storage:
            return self.storage[key]
        if sym.kind == "builtin" and sym.name in ("gl_FragColor", "gl_FragData", "gl_FragDepth", "gl_FragDepthEXT"):
            target = "depth" if sym.name.startswith("gl_FragDepth") else "color0"
            self.declare_output(sym, target)
            return self.storage[key]
        if sym.kind in ("local", "global", "param"):
            self.storage[key] = self.new_storage(sym.name, sym.type)
            return self.storage[key]
        raise self.fail(f"'{sym.name}' cannot be assigned here", node)

    def emit_outputs(self, span: Span | None) -> None:
        self.span = span
        for key, (place, target) in self.outputs.items():
            if key not in self.written_outputs:
                continue
            if isinstance(place, ArrPlace):  # gl_FragData
                for i in range(place.length):
                    if (key, i) in self.written_outputs or (key, "all") in self.written_outputs:
                        self.emit_output(f"color{i}", self.read_place(Place(place.local, const_src([i]))))
            else:
                self.emit_output(target, self.read_place(place))

    def emit_output(self, target: str, value: Src) -> None:
        self.program.outputs[target] = value.width
        self.emit("output", (value,), None, target=target)

    # -------------------------------------------------------------- reading and writing places
    def read_place(self, place) -> RValue:
        if isinstance(place, Place):
            args = (place.index,) if place.index is not None else ()
            value = self.emit("load", args, place.local.width, local=place.local, label=place.local.name)
            return make_src(value.ref, place.mask) if place.mask is not None else value
        if isinstance(place, MatPlace):
            return Mat([self.read_place(Place(place.local, const_src([place.base + c]))) for c in range(place.cols)])
        if isinstance(place, ArrPlace):
            return [self.read_place(self.element_place(place, const_src([i]))) for i in range(place.length)]
        if isinstance(place, list):
            return [self.read_place(p) for p in place]
        if isinstance(place, dict):
            return {k: self.read_place(p) for k, p in place.items()}
        if isinstance(place, SamplerRef):
            return place
        raise self.fail("cannot read this variable")

    def element_place(self, arr: ArrPlace, index: Src):
        slot = self.scaled_index(index, arr.stride, 0)
        if arr.element.is_matrix:
            vals = const_values(slot)
            if vals is None:
                raise self.fail("dynamic indexing of a matrix array is not supported")
            return MatPlace(arr.local, int(vals[0]), arr.stride)
        return Place(arr.local, slot)

    def scaled_index(self, index: Src, scale: int, offset: int) -> Src:
        vals = const_values(index)
        if vals is not None:
            return const_src([vals[0] * scale + offset])
        if scale == 1 and offset == 0:
            return index
        if offset == 0:
            return self.emit("mul", (index, const_src([scale])), 1)
        return self.emit("mad", (index, const_src([scale]), const_src([offset])), 1)

    def store_place(self, place, value: RValue, ty: Type | None = None) -> None:
        self.store_tree(place, value, ty)

    def store_tree(self, place, value: RValue, ty: Type | None) -> None:
        if isinstance(place, Place):
            args = (value,) + ((place.index,) if place.index is not None else ())
            attrs = {"local": place.local}
            if place.mask is not None and place.mask != tuple(range(place.local.width)):
                attrs["mask"] = place.mask
            if value.width != place.width:
                value = compose(Src(Value(place.width), (0,) * place.width), value) if value.width == 1 else value
                args = (value,) + args[1:]
            self.block.items.append(Inst("store", args, None, attrs=attrs, span=self.span))
        elif isinstance(place, MatPlace):
            for c, col in enumerate(value.cols):
                self.store_tree(Place(place.local, const_src([place.base + c])), col, None)
        elif isinstance(place, ArrPlace):
            for i, v in enumerate(value):
                self.store_tree(self.element_place(place, const_src([i])), v, None)
        elif isinstance(place, list):
            for p, v in zip(place, value):
                self.store_tree(p, v, None)
        elif isinstance(place, dict):
            for k, p in place.items():
                self.store_tree(p, value[k], None)

    # -------------------------------------------------------------- lvalues
    def lvalue(self, expr: A.Expr):
        if isinstance(expr, A.Name):
            place = self.symbol_storage(expr.ref, expr)
            key = _key(expr.ref)
            if key in self.outputs:
                self.written_outputs.add(key)
                self.written_outputs.add((key, "all"))
            return place
        if isinstance(expr, A.Field):
            base = self.lvalue(expr.base)
            if expr.swizzle is not None:
                comps = base.mask if base.mask is not None else tuple(range(base.local.width))
                return Place(base.local, base.index, tuple(comps[i] for i in expr.swizzle))
            return base[expr.name]
        if isinstance(expr, A.Index):
            if isinstance(expr.base, A.Name) and _key(expr.base.ref) in self.outputs:
                key = _key(expr.base.ref)
                const = self.constant_scalar(expr.index)
                self.written_outputs.add(key)
                self.written_outputs.add((key, int(const)) if const is not None else (key, "all"))
                base = self.storage.get(key) or self.symbol_storage(expr.base.ref, expr.base)
            else:
                base = self.lvalue(expr.base)
            index = self.rvalue(expr.index)
            if isinstance(base, ArrPlace):
                return self.element_place(base, index)
            if isinstance(base, MatPlace):
                return Place(base.local, self.scaled_index(index, 1, base.base))
            if isinstance(base, list):
                return base[self.const_index(index, expr)]
            if isinstance(base, Place):
                i = self.const_index(index, expr)
                comps = base.mask if base.mask is not None else tuple(range(base.local.width))
                return Place(base.local, base.index, (comps[i],))
        raise self.fail("expression is not assignable", expr)

    def const_index(self, index: Src, node: A.Node) -> int:
        vals = const_values(index)
        if vals is None:
            raise self.fail("dynamic indexing here is not supported (use a constant index)", node)
        return int(vals[0])

    def input_value(self, sym: A.Symbol) -> Src:
        builtin = {"gl_FragCoord": "frag_coord", "gl_FrontFacing": "front_facing", "gl_PointCoord": "point_coord"}
        if sym.name in builtin:
            self.program.inputs.setdefault(sym.name, ir.InputInfo(sym.name, sym.type.rows, builtin[sym.name]))
        if sym.type.kind == "struct" or sym.type.is_array and sym.type.element().is_matrix:
            raise self.fail(f"varying '{sym.name}' of type {sym.type} is not supported")
        if sym.type.is_array or sym.type.is_matrix:  # one interpolator per element or column
            parts = [self.input_register(name, width) for name, width in _input_registers(sym.name, sym.type, None)]
            return parts if sym.type.is_array else Mat(parts)
        return self.input_register(sym.name, sym.type.rows)

    def input_register(self, name: str, width: int) -> Src:
        return self.cached(("input", name), lambda: self.emit("input", (), width, name=name))

    def uniform_value(self, name: str, ty: Type, register: int = 0) -> RValue:
        if ty.is_array and ty.element().kind == "struct":
            return self.uniform_tree(name, ty, 0, None)
        if ty.kind == "struct":
            return {f: self.uniform_value(f"{name}.{f}", fty) for f, fty in ty.struct.fields}
        if ty.is_array:
            element = ty.element()
            return [self.uniform_value(name, element, i * element.cols) for i in range(ty.array)]
        if ty.is_matrix:
            return Mat([self.uniform_register(name, register + c, ty.rows) for c in range(ty.cols)])
        return self.uniform_register(name, register, ty.rows)

    def uniform_tree(self, name: str, ty: Type, register: int, index: Src | None) -> RValue:
        """The value tree of a piece of a struct-array uniform starting at ``register``, plus the
        run-time register offset ``index`` when there is one."""
        if ty.is_array:
            element = ty.element()
            step = _registers(element)
            return [self.uniform_tree(name, element, register + i * step, index) for i in range(ty.array)]
        if ty.kind == "struct":
            tree, offset = {}, register
            for fname, fty in ty.struct.fields:
                tree[fname] = self.uniform_tree(name, fty, offset, index)
                offset += _registers(fty)
            return tree

        def column(r: int) -> Src:  # registers are read whole (the table's width), then narrowed
            width = self.program.uniforms[name].width
            if index is None:
                whole = self.uniform_register(name, r, width)
            else:
                whole = self.emit("uniform", (index,), width, name=name, register=r)
            return whole if ty.rows == width else make_src(whole.ref, tuple(range(ty.rows)))

        if ty.is_matrix:
            return Mat([column(register + c) for c in range(ty.cols)])
        return column(register)

    def uniform_register(self, name: str, register: int, width: int) -> Src:
        return self.cached(("uniform", name, register),
                           lambda: self.emit("uniform", (), width, name=name, register=register))


@functools.lru_cache(maxsize=None)
def _most_registers() -> tuple[int, int]:
    """(temps, float constants) of the roomiest profile."""
    from smcheck.d3d9.profiles import all_profiles

    limits = [p.limits for p in all_profiles().values()]
    return max(l.temps or 0 for l in limits), max(l.float_constants or 0 for l in limits)


def _check_array_size(name: str, ty: Type, span: Span | None) -> None:
    """Refuse a local array no profile's registers can hold, before lowering touches its elements.

    Every element of a variable array takes a register of its own (a temp, or a ``def`` constant
    for a const table), and the lowering handles arrays element by element, so
    ``float a[100000000]`` would otherwise take minutes to come out as a budget failure.
    """
    temps, constants = _most_registers()
    needed = _registers(ty)
    if needed > temps + constants:
        raise SmcheckError.at(span, f"array '{name}' needs {needed} registers; no pixel-shader profile has more than "
                                    f"{temps + constants} ({temps} temps + {constants} float constants)",
                              code="E-array-size")


def _registers(ty: Type) -> int:
    """The vec4 constant registers a uniform of ``ty`` takes (a struct: each leaf its own)."""
    if ty.is_array:
        return ty.array * _registers(ty.element())
    if ty.kind == "struct":
        return sum(_registers(fty) for _, fty in ty.struct.fields)
    return ty.cols if ty.is_matrix else 1


def _input_registers(name: str, ty: Type, node) -> list[tuple[str, int]]:
    """The interpolators a varying takes, (name, width) each: an array one per element (``v[0]``,
    ``v[1]`` …) and a matrix one per column (``m[0]`` …), as fxc gives them TEXCOORDn each."""
    if ty.is_array and (ty.element().is_scalar or ty.element().is_vector):
        return [(f"{name}[{i}]", ty.rows) for i in range(ty.array)]
    if ty.is_matrix:
        return [(f"{name}[{c}]", ty.rows) for c in range(ty.cols)]
    if not (ty.is_scalar or ty.is_vector):
        raise SmcheckError.at(node.span if node is not None else None, f"varyings of type {ty} are not supported",
                              code="E-unsupported")
    return [(name, ty.rows)]
