"""Stage 4: the typed AST becomes the IR (``lower_program(unit, filename) -> ir.Program``).

Decisions (docs/ir.md has the full list):

* Every variable is a :class:`~smcheck.ir.nodes.Local` read with ``load`` and written with ``store``;
  matrices are arrays of column slots, structs one slot tree per field.  Load/store forwarding
  turns this into SSA code later.  Varyings and uniforms are read once, at the top of the program.
* Outputs (``gl_FragColor``, ``gl_FragData[n]``, ``gl_FragDepth``, ``out`` variables) are locals
  too; the ``output`` instructions come once, at the end, for the outputs the shader writes.
* User functions are inlined at each call (D3D9 pixel shaders have no practical calls).  A
  ``return`` that is not the function's last statement turns the body into a loop run once, left
  by ``break``; so is ``main`` with an early return.
* GLSL built-ins expand to D3D9 instructions the way fxc expands them (d3d9-profiles.md §3):
  ``normalize(vec3)`` is ``nrm``, ``a/b`` is ``rcp`` + ``mul``, ``sqrt`` is ``rsq`` + ``rcp``,
  ``sin``/``cos`` are the ``mad``/``frc``/``mad`` range reduction + ``sincos``, and so on.
* ints and bools are floats: bools 0.0 / 1.0, int division truncates.
* ``for (int i = C0; i < C1; i += C2)`` without writes to ``i`` in its body gets ``trip_count``
  (``max_trips`` only when the body can ``break``, or the condition is ``i < C1 && ...``);
  ``while`` / ``do`` loops get neither.
* ``c ? a : b`` is a select, unless an arm contains a loop (a call to a march): then an If.

    >>> from smcheck.frontend.load import compile_source
    >>> fe = compile_source("void main() { gl_FragColor = vec4(0.5); }", "a.frag")
    >>> print(ir.format_program(lower_program(fe.unit, "a.frag"), stable=True))
    store local=$gl_FragColor.1, (0.5, 0.5, 0.5, 0.5)
    %2:4 = load local=$gl_FragColor.1
    output target=color0, %2
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Union

from smcheck.frontend import glsl_ast as A
from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError, Span
from smcheck.ir.nodes import Block, Const, Inst, Local, Src, Value
from smcheck.ir.passes.util import compose, const_src, const_values, make_src, negate
from smcheck.frontend.types import BOOL, FLOAT, Type

LOG2_E = 1.4426950408889634
LN_2 = 0.6931471805599453
TWO_PI = 2.0 * math.pi


# ---------------------------------------------------------------- value and place trees
@dataclass
class Mat:
    """A matrix value: one Src per column."""

    cols: list[Src]


@dataclass(frozen=True)
class SamplerRef:
    name: str
    dim: str


RValue = Union[Src, Mat, list, dict, SamplerRef]


@dataclass
class Place:
    """A vector or scalar slot: ``local`` (element ``index`` when an array), components ``mask``."""

    local: Local
    index: Src | None = None
    mask: tuple[int, ...] | None = None

    @property
    def width(self) -> int:
        return len(self.mask) if self.mask is not None else self.local.width


@dataclass
class MatPlace:
    local: Local
    base: int  # first column slot
    cols: int


@dataclass
class ArrPlace:
    """An array of scalars, vectors or matrices in one Local (``stride`` slots per element)."""

    local: Local
    length: int
    element: Type
    stride: int


@dataclass
class Frame:
    """One function being inlined."""

    name: str
    wrapper: bool  # body runs inside a loop-once, left by break on return
    ret: Any = None  # place tree of the return value (wrapper functions)
    tail_value: Any = None
    flag: Local | None = None  # set by a return inside an inner loop
    base_depth: int = 0


_DIMS = {"sampler2D": "2d", "samplerCube": "cube", "sampler3D": "3d"}
_FLIP = {"<": ">", ">": "<", "<=": ">=", ">=": "<="}
_NEGATED = {"<": ">=", ">=": "<", ">": "<=", "<=": ">", "==": "!=", "!=": "=="}


def _needs_storage(sym: A.Symbol) -> bool:
    """A ``const`` is folded into its readers, except an array: a loop may index it with its
    counter before unrolling, so it also gets a slot (stored once; unused slots are removed)."""
    return sym.const_value is None or sym.type.is_array


def lower_program(unit: A.TranslationUnit, filename: str = "<none>") -> ir.Program:
    """Lower a typed translation unit; user errors raise :class:`SmcheckError` (located)."""
    return _Lowerer(unit, filename).run()


class _Lowerer:
    def __init__(self, unit: A.TranslationUnit, filename: str):
        self.unit = unit
        self.program = ir.Program(Block(), file=filename)
        self.prologue: list[Inst] = []
        self.block = self.program.body
        self.storage: dict[Any, Any] = {}
        self.read_cache: dict[tuple, RValue] = {}
        self.outputs: dict[str, tuple[Any, str]] = {}  # symbol key -> (place tree, target kind)
        self.written_outputs: set[str] = set()
        self.frames: list[Frame] = []
        self.loop_depth = 0
        self.span: Span | None = None
        self.functions: dict[str, A.FunctionDecl] = {}

    # -------------------------------------------------------------- driver
    def run(self) -> ir.Program:
        main = None
        for decl in self.unit.decls:
            if isinstance(decl, A.FunctionDecl) and decl.body is not None and decl.name == "main":
                main = decl
        if main is None:
            raise SmcheckError.at(Span(self.program.file, 1, 1), "no 'main' function", code="E-main")
        for decl in self.unit.decls:
            if isinstance(decl, A.VarDecl):
                self.global_decl(decl)
        self.span = main.span
        self.inline_body(main, [], main.span)
        self.emit_outputs(main.span)
        self.program.body.items = self.prologue + self.program.body.items
        return self.program

    # -------------------------------------------------------------- emission
    def emit(self, op: str, args, width: int | None, *, sat: bool = False, label: str = "", **attrs) -> Src | None:
        result = Value(width, label) if width is not None else None
        self.block.items.append(Inst(op, tuple(args), result, sat=sat, attrs=attrs, span=self.span))
        return Src(result) if result is not None else None

    def fail(self, message: str, node: A.Node | None = None, code: str = "E-unsupported") -> SmcheckError:
        return SmcheckError.at(node.span if node is not None else self.span, message, code=code)

    def new_local(self, name: str, width: int, array: int | None = None) -> Local:
        local = Local(name, width, array)
        self.program.locals.append(local)
        return local

    # -------------------------------------------------------------- declarations and storage
    def global_decl(self, decl: A.VarDecl) -> None:
        for d in decl.declarators:
            sym = d.ref
            if sym is None:
                continue
            if sym.kind == "uniform":
                self.declare_uniform(sym.name, sym.type)
            elif sym.kind == "input":
                self.program.inputs[sym.name] = ir.InputInfo(sym.name, _width(sym.type, d),
                                                             partial=sym.precision in ("lowp", "mediump"))
            elif sym.kind == "output":
                self.declare_output(sym, f"color{sym.location or 0}")
            elif sym.kind in ("global", "local") or sym.kind == "const" and _needs_storage(sym):
                self.storage[sym] = self.new_storage(sym.name, sym.type, d.span)
                if d.init is not None:
                    self.span = d.span
                    self.store_tree(self.storage[sym], self.rvalue(d.init), sym.type)

    def declare_uniform(self, name: str, ty: Type) -> None:
        if ty.is_sampler:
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
                const = _ast_const(expr.index)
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

    # -------------------------------------------------------------- statements
    def stmt(self, s: A.Stmt) -> None:
        self.span = s.span
        if isinstance(s, A.Block):
            for inner in s.stmts:
                self.stmt(inner)
        elif isinstance(s, A.DeclStmt):
            if isinstance(s.decl, A.VarDecl):
                self.local_decl(s.decl)
        elif isinstance(s, A.ExprStmt):
            if s.expr is not None:
                self.rvalue(s.expr)
        elif isinstance(s, A.If):
            self.if_stmt(s)
        elif isinstance(s, A.For):
            self.for_stmt(s)
        elif isinstance(s, A.While):
            self.while_stmt(s.cond, s.body, s, post_test=False)
        elif isinstance(s, A.DoWhile):
            self.while_stmt(s.cond, s.body, s, post_test=True)
        elif isinstance(s, A.Break):
            self.block.items.append(ir.Break(s.span))
        elif isinstance(s, A.Continue):
            self.block.items.append(ir.Continue(s.span))
        elif isinstance(s, A.Discard):
            self.emit("texkill", (const_src([-1.0]),), None)
        elif isinstance(s, A.Return):
            self.return_stmt(s)
        elif isinstance(s, A.Switch):
            self.switch_stmt(s)
        else:
            raise self.fail(f"unsupported statement {type(s).__name__}", s)

    def local_decl(self, decl: A.VarDecl) -> None:
        for d in decl.declarators:
            sym = d.ref
            if sym is None or sym.kind == "const" and not _needs_storage(sym):
                continue
            place = self.new_storage(sym.name, sym.type, d.span)
            self.storage[_key(sym)] = place
            if d.init is not None:
                self.span = d.span
                self.store_tree(place, self.rvalue(d.init), sym.type)

    def nested(self, build: Callable[[], None]) -> Block:
        saved, self.block = self.block, Block()
        try:
            build()
            return self.block
        finally:
            self.block = saved

    def if_stmt(self, s: A.If) -> None:
        cond = self.scalar(self.rvalue(s.cond))
        then = self.nested(lambda: self.stmt(s.then))
        otherwise = self.nested(lambda: self.stmt(s.otherwise)) if s.otherwise is not None else Block()
        self.span = s.span
        self.block.items.append(ir.If(cond, then, otherwise, s.span))

    def exit_unless(self, cond: A.Expr, node: A.Node) -> None:
        """``if (!cond) break;`` with the compare inverted rather than negated."""
        self.span = cond.span
        leave = self.scalar(self.condition(cond, negated=True))
        self.block.items.append(ir.If(leave, Block([ir.Break(node.span)]), Block(), node.span))

    def for_stmt(self, s: A.For) -> None:
        if s.init is not None:
            self.stmt(s.init)
        trips = _trip_count(s)
        bounded_by = _bounding_conjunct(s) if trips is None else None
        if bounded_by is not None:  # for (...; i < C && cond; ...): at most C trips
            trips = _trip_count(s, bounded_by)
        leaves = _can_leave(s.body) or bounded_by is not None
        loop = ir.Loop(Block(), Block(), None if trips is None or leaves else trips, trips, s.span)

        def body():
            if s.cond is not None:
                self.exit_unless(s.cond, s)
            self.stmt(s.body)

        self.loop(loop, body, lambda: self.rvalue(s.step) if s.step is not None else None)

    def while_stmt(self, cond: A.Expr, body: A.Stmt, node: A.Stmt, post_test: bool) -> None:
        loop = ir.Loop(Block(), Block(), None, None, node.span)
        if post_test:
            self.loop(loop, lambda: self.stmt(body), lambda: self.exit_unless(cond, node))
        else:
            self.loop(loop, lambda: (self.exit_unless(cond, node), self.stmt(body)), lambda: None)

    def loop(self, loop: ir.Loop, body: Callable, continuing: Callable) -> None:
        self.loop_depth += 1
        try:
            loop.body = self.nested(body)
            loop.continuing = self.nested(continuing)
        finally:
            self.loop_depth -= 1
        self.span = loop.span
        self.block.items.append(loop)
        frame = self.frames[-1] if self.frames else None
        if frame is not None and frame.flag is not None and self.loop_depth >= frame.base_depth:
            flag = self.emit("load", (), 1, local=frame.flag)
            self.block.items.append(ir.If(flag, Block([ir.Break(loop.span)]), Block(), loop.span))

    def switch_stmt(self, s: A.Switch) -> None:
        """A switch becomes an if-chain on the selector, as fxc compiles it.

        When every case ends in its one ``break`` (no fallthrough, no other way out)::

            switch (b) { case 0: x = .2; break; case 1: case 2: x = .5; break; default: x = 1.; }
            ->  if (b == 0) {x = .2} else if (b == 1 || b == 2) {x = .5} else {x = 1.}

        Otherwise the body runs inside a loop-once that ``break`` leaves, and a case runs when its
        label matches or the case before it fell through (a flag local).
        """
        selector = self.scalar(self.rvalue(s.selector))
        cases = _switch_cases(s)
        if _breaks_only_at_case_ends(cases):
            self.switch_chain(selector, cases, s)
        else:
            self.switch_fallthrough(selector, cases, s)

    def case_matches(self, selector: Src, case: "_Case", every_value: list[float]) -> Src:
        """1.0 when ``selector`` is one of the case's labels (default: none of the switch's)."""
        values = every_value if case.is_default else case.values
        hit = None
        for v in values:
            eq = self.emit("seq", (selector, const_src([v])), 1)
            hit = eq if hit is None else self.emit("max", (hit, eq), 1)
        if hit is None:  # default of a switch with no case labels
            return const_src([1.0])
        return self.emit("add", (negate(hit), const_src([1.0])), 1) if case.is_default else hit

    def switch_chain(self, selector: Src, cases: list["_Case"], s: A.Switch) -> None:
        default = next((c for c in cases if c.is_default), None)
        chain = [c for c in cases if not c.is_default]
        otherwise = self.nested(lambda: self.case_body(default)) if default is not None else Block()
        every_value = [v for c in cases for v in c.values]
        for case in reversed(chain):  # built inside out: the first case is the outermost If
            then = self.nested(lambda: self.case_body(case))
            items = self.nested(lambda: self.block.items.append(
                ir.If(self.case_matches(selector, case, every_value), then, otherwise, case.span)))
            otherwise = items
        self.span = s.span
        self.block.items.extend(otherwise.items)

    def case_body(self, case: "_Case") -> None:
        for stmt in case.stmts:
            if not isinstance(stmt, A.Break):
                self.stmt(stmt)

    def switch_fallthrough(self, selector: Src, cases: list["_Case"], s: A.Switch) -> None:
        for stmt in _nodes(s):
            if isinstance(stmt, A.Continue) and _binds_to_switch(s, stmt):
                raise self.fail("'continue' inside a switch whose cases fall through is not supported by "
                                "smcheck (only switches whose every case ends in 'break')", stmt)
        fell = self.new_local("switch.fell", 1)
        every_value = [v for c in cases for v in c.values]
        self.block.items.append(Inst("store", (const_src([0.0]),), None, attrs={"local": fell}, span=s.span))

        def body():
            for i, case in enumerate(cases):
                self.span = case.span
                run = self.case_matches(selector, case, every_value)
                if i > 0:
                    run = self.emit("max", (run, self.emit("load", (), 1, local=fell)), 1)
                then = self.nested(lambda: (
                    self.block.items.append(Inst("store", (const_src([1.0]),), None, attrs={"local": fell},
                                                 span=case.span)),
                    [self.stmt(x) for x in case.stmts]))
                self.block.items.append(ir.If(run, then, Block(), case.span))
            self.block.items.append(ir.Break(s.span))

        self.loop(ir.Loop(Block(), Block(), None, 1, s.span), body, lambda: None)

    def return_stmt(self, s: A.Return) -> None:
        frame = self.frames[-1]
        value = self.rvalue(s.value) if s.value is not None else None
        if not frame.wrapper:
            frame.tail_value = value
            return
        if value is not None:
            self.store_tree(frame.ret, value, None)
        if self.loop_depth > frame.base_depth:
            if frame.flag is None:
                frame.flag = self.new_local(f"{frame.name}.returned", 1)
                self.prologue_store(frame.flag, 0.0)
            self.block.items.append(Inst("store", (const_src([1.0]),), None, attrs={"local": frame.flag},
                                         span=s.span))
        self.block.items.append(ir.Break(s.span))

    def prologue_store(self, local: Local, value: float) -> None:
        self.prologue.append(Inst("store", (const_src([value]),), None, attrs={"local": local}, span=self.span))

    # -------------------------------------------------------------- functions
    def inline_body(self, decl: A.FunctionDecl, args: list, span: Span) -> RValue | None:
        if len(self.frames) > 32:
            raise self.fail(f"recursion in '{decl.name}'", decl, code="E-recursion")
        wrapper = _has_early_return(decl.body)
        frame = Frame(decl.name, wrapper)
        ret_ty = decl.ref.result if decl.ref is not None else None
        if wrapper and ret_ty is not None and ret_ty.kind != "void":
            frame.ret = self.new_storage(f"{decl.name}.result", ret_ty)
        saved = {}
        for param, arg in zip(decl.params, args):
            if param.ref is None:
                continue
            key = _key(param.ref)
            saved[key] = self.storage.get(key)
            if isinstance(arg, SamplerRef):
                self.storage[key] = arg
                continue
            place = self.new_storage(param.name or "arg", param.ref.type)
            self.storage[key] = place
            if param.direction in ("in", "inout") and arg is not None:
                self.store_tree(place, arg, param.ref.type)
        self.frames.append(frame)
        try:
            if wrapper:
                loop = ir.Loop(Block(), Block(), None, 1, span)
                self.loop_depth += 1
                frame.base_depth = self.loop_depth
                try:
                    loop.body = self.nested(lambda: (self.stmt(decl.body), self.block.items.append(ir.Break(span))))
                finally:
                    self.loop_depth -= 1
                self.block.items.append(loop)
                result = self.read_place(frame.ret) if frame.ret is not None else None
            else:
                self.stmt(decl.body)
                result = frame.tail_value
        finally:
            self.frames.pop()
        outs = {p.ref: self.storage[_key(p.ref)] for p in decl.params if p.ref is not None}
        for key, value in saved.items():
            if value is None:
                self.storage.pop(key, None)
            else:
                self.storage[key] = value
        self._last_params = outs
        return result

    def call_user(self, call: A.Call) -> RValue | None:
        decl = call.ref.decl
        if decl is None or decl.body is None:
            raise self.fail(f"function '{call.callee}' has no definition", call, code="E-undefined")
        args: list = []
        for param, arg in zip(decl.params, call.args):
            args.append(self.rvalue(arg) if param.direction != "out" else None)
        result = self.inline_body(decl, args, call.span)
        self.span = call.span
        params = self._last_params
        for param, arg in zip(decl.params, call.args):
            if param.direction in ("out", "inout") and param.ref is not None:
                self.store_tree(self.lvalue(arg), self.read_place(params[param.ref]), param.ref.type)
        return result

    # -------------------------------------------------------------- expressions
    def scalar(self, value: RValue) -> Src:
        if not isinstance(value, Src):
            raise self.fail("expected a scalar")
        return value if value.width == 1 else make_src(value.ref, value.components[:1], value.neg, value.abs)

    def rvalue(self, e: A.Expr) -> RValue:
        saved_span = self.span
        self.span = e.span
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

    def cached(self, key: tuple, make: Callable[[], RValue]) -> RValue:
        if key not in self.read_cache:
            saved, self.block = self.block, Block()
            self.read_cache[key] = make()
            self.prologue += self.block.items
            self.block = saved
        return self.read_cache[key]

    def input_value(self, sym: A.Symbol) -> Src:
        builtin = {"gl_FragCoord": "frag_coord", "gl_FrontFacing": "front_facing", "gl_PointCoord": "point_coord"}
        if sym.name in builtin:
            self.program.inputs.setdefault(sym.name, ir.InputInfo(sym.name, sym.type.rows, builtin[sym.name]))
        if sym.type.is_array or sym.type.is_matrix or sym.type.kind == "struct":
            raise self.fail(f"varying '{sym.name}' of type {sym.type} is not supported")
        return self.cached(("input", sym.name), lambda: self.emit("input", (), sym.type.rows, name=sym.name))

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

    def index_value(self, e: A.Index) -> RValue:
        index = self.rvalue(e.index)
        dynamic = const_values(index) is None
        base_ty = e.base.ty
        if dynamic and isinstance(e.base, A.Name) and e.base.ref.kind == "uniform" and base_ty.is_array:
            element = base_ty.element()
            if element.kind == "struct":
                return self.uniform_tree(e.base.ref.name, element, 0,
                                         self.scaled_index(index, _registers(element), 0))
            reg = self.scaled_index(index, element.cols, 0)
            cols = [self.emit("uniform", (reg if c == 0 else self.scaled_index(reg, 1, c),), element.rows,
                              name=e.base.ref.name, register=0) for c in range(element.cols)]
            return Mat(cols) if element.is_matrix else cols[0]
        if dynamic and isinstance(e.base, A.Name) and e.base.ref.kind == "uniform" and base_ty.is_matrix:
            # m[k] of a uniform matrix: its column registers at a run-time offset
            return self.emit("uniform", (index,), base_ty.rows, name=e.base.ref.name, register=0)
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

    # -------------------------------------------------------------- constructors
    def gather(self, pieces: list[Src]) -> Src:
        """One vector from scalar pieces: a swizzle when they share a source, else a ``vec``."""
        groups: list[list[Src]] = []
        for p in pieces:
            if groups and _joinable(groups[-1][0], p):
                groups[-1].append(p)
            else:
                groups.append([p])
        srcs = [_join(g) for g in groups]
        if len(srcs) == 1:
            return srcs[0]
        return self.emit("vec", srcs, len(pieces))

    def components(self, value: RValue) -> list[Src]:
        if isinstance(value, Mat):
            return [c for col in value.cols for c in self.components(col)]
        return [_comp(value, i) for i in range(value.width)]

    def construct(self, ty: Type, args: list[RValue], arg_types: list[Type], node: A.Call) -> RValue:
        if ty.is_array:
            return list(args)
        if ty.kind == "struct":
            return {name: v for (name, _), v in zip(ty.struct.fields, args)}
        if ty.is_matrix:
            return self.construct_matrix(ty, args)
        pieces: list[Src] = []
        for arg, aty in zip(args, arg_types):
            pieces += self.convert_pieces(self.components(arg), aty.kind, ty.kind)
        if len(args) == 1 and len(pieces) == 1:
            pieces = pieces * ty.rows
        return self.gather(pieces[: ty.rows])

    def convert_pieces(self, pieces: list[Src], source: str, target: str) -> list[Src]:
        if source == target or target == "float" or target == "int" and source == "bool":
            return pieces
        if target == "int":
            return self.components(self.truncate(self.gather(pieces)))
        if target == "bool":
            return self.components(self.emit("sne", (self.gather(pieces), const_src([0.0])), len(pieces)))
        return pieces

    def construct_matrix(self, ty: Type, args: list[RValue]) -> Mat:
        rows, cols = ty.rows, ty.cols
        if len(args) == 1 and isinstance(args[0], Src) and args[0].width == 1:
            s = args[0]
            zero = const_src([0.0])
            return Mat([self.gather([s if r == c else zero for r in range(rows)]) for c in range(cols)])
        if len(args) == 1 and isinstance(args[0], Mat):
            src = args[0]
            out = []
            for c in range(cols):
                col = [(_comp(src.cols[c], r) if c < len(src.cols) and r < src.cols[c].width
                        else const_src([1.0 if r == c else 0.0])) for r in range(rows)]
                out.append(self.gather(col))
            return Mat(out)
        pieces = [p for a in args for p in self.components(a)]
        return Mat([self.gather(pieces[c * rows:(c + 1) * rows]) for c in range(cols)])

    # -------------------------------------------------------------- calls
    def call(self, e: A.Call) -> RValue:
        ref = e.ref
        if ref is None:
            raise self.fail(f"unresolved call to '{e.callee}'", e)
        if ref.kind == "constructor" or e.constructor is not None:
            args = [self.rvalue(a) for a in e.args]
            return self.construct(ref.result, args, [a.ty for a in e.args], e)
        if ref.kind == "user":
            return self.call_user(e)
        expand = _BUILTINS.get(ref.name)
        if expand is None:
            raise self.fail(f"built-in '{ref.name}' has no D3D9 pixel-shader mapping in smcheck", e)
        args = [self.rvalue(a) for a in e.args]
        self.span = e.span
        return expand(self, e, args)


def _key(sym: A.Symbol):
    return ("builtin", sym.name) if sym.kind == "builtin" else sym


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


def _width(ty: Type, node) -> int:
    if not (ty.is_scalar or ty.is_vector):
        raise SmcheckError.at(node.span, f"varyings of type {ty} are not supported", code="E-unsupported")
    return ty.rows


def _comp(src: Src, i: int) -> Src:
    if src.width == 1:
        return src
    return compose(Src(Value(src.width), (i,)), src)


def _widen(src: Src, width: int) -> Src:
    if src.width == width or src.width != 1:
        return src
    return compose(Src(Value(1), (0,) * width), src)


def _joinable(first: Src, p: Src) -> bool:
    if isinstance(first.ref, Const) and isinstance(p.ref, Const):
        return True
    return first.ref is p.ref and first.neg == p.neg and first.abs == p.abs


def _join(group: list[Src]) -> Src:
    if isinstance(group[0].ref, Const):
        return const_src(const_values(p)[0] for p in group)
    first = group[0]
    return make_src(first.ref, tuple(p.components[0] for p in group), first.neg, first.abs)


def _const_tree(value: Any, ty: Type) -> RValue:
    if ty.is_array:
        return [_const_tree(v, ty.element()) for v in value]
    if ty.kind == "struct":
        if isinstance(value, dict):
            return {name: _const_tree(value[name], fty) for name, fty in ty.struct.fields}
        return {name: _const_tree(v, fty) for (name, fty), v in zip(ty.struct.fields, value)}
    flat = list(value) if isinstance(value, (tuple, list)) else [value]
    flat = [float(v) for v in flat]
    if ty.is_matrix:
        return Mat([const_src(flat[c * ty.rows:(c + 1) * ty.rows]) for c in range(ty.cols)])
    return const_src(flat)


# ---------------------------------------------------------------- loop analysis
def _ast_const(e: A.Expr | None) -> float | None:
    """The value of a constant scalar expression, or None."""
    if isinstance(e, (A.IntLit, A.FloatLit)):
        return float(e.value)
    if isinstance(e, A.BoolLit):
        return 1.0 if e.value else 0.0
    if isinstance(e, A.Name) and e.ref is not None and isinstance(e.ref.const_value, (int, float)):
        return float(e.ref.const_value)
    if isinstance(e, A.Unary) and e.op in "+-":
        v = _ast_const(e.operand)
        return None if v is None else (-v if e.op == "-" else v)
    if isinstance(e, A.Call) and e.ref is not None and e.ref.kind == "constructor" and len(e.args) == 1:
        v = _ast_const(e.args[0])
        return None if v is None else (float(math.trunc(v)) if e.ref.result.kind == "int" else v)
    if isinstance(e, A.Binary) and e.op in "+-*/":
        a, b = _ast_const(e.left), _ast_const(e.right)
        if a is None or b is None or e.op == "/" and b == 0:
            return None
        r = {"+": a + b, "-": a - b, "*": a * b, "/": a / b if e.op == "/" else 0}[e.op]
        return float(math.trunc(r)) if e.op == "/" and e.ty is not None and e.ty.kind == "int" else r
    return None


MAX_COUNTED_TRIPS = 1 << 16


def _bounding_conjunct(s: A.For) -> A.Expr | None:
    """The conjunct of ``i < C && ...`` (either side, any depth) that alone bounds the loop."""
    pending = [s.cond]
    while pending:
        cond = pending.pop(0)
        if isinstance(cond, A.Binary) and cond.op == "&&":
            pending += [cond.left, cond.right]
        elif cond is not s.cond and _trip_count(s, cond) is not None:
            return cond
    return None


def _trip_count(s: A.For, cond: A.Expr | None = None) -> int | None:
    """Iterations of ``for (i = C0; i <op> C1; i += C2)`` when ``i`` is not written in the body
    (``cond``, if given, stands for the loop's condition)."""
    counter, start = _loop_init(s.init)
    cond = s.cond if cond is None else cond
    if counter is None or start is None or not isinstance(cond, A.Binary):
        return None
    if isinstance(cond.left, A.Name) and cond.left.ref is counter:
        op, bound = cond.op, _ast_const(cond.right)
    elif isinstance(cond.right, A.Name) and cond.right.ref is counter:
        op, bound = _FLIP.get(cond.op, cond.op), _ast_const(cond.left)
    else:
        return None
    step = _loop_step(s.step, counter)
    if bound is None or step is None or step == 0 or _writes(s.body, counter):
        return None
    test = {"<": lambda v: v < bound, "<=": lambda v: v <= bound, ">": lambda v: v > bound,
            ">=": lambda v: v >= bound, "!=": lambda v: v != bound}.get(op)
    if test is None:
        return None
    count, v = 0, start
    while test(v):
        count += 1
        v += step
        if count > MAX_COUNTED_TRIPS:
            return None
    return count


def _loop_init(init: A.Stmt | None) -> tuple[A.Symbol | None, float | None]:
    if isinstance(init, A.DeclStmt) and isinstance(init.decl, A.VarDecl) and len(init.decl.declarators) == 1:
        d = init.decl.declarators[0]
        return d.ref, _ast_const(d.init)
    if isinstance(init, A.ExprStmt) and isinstance(init.expr, A.Assign) and init.expr.op == "=" \
            and isinstance(init.expr.target, A.Name):
        return init.expr.target.ref, _ast_const(init.expr.value)
    return None, None


def _loop_step(step: A.Expr | None, counter: A.Symbol) -> float | None:
    if isinstance(step, (A.Postfix, A.Unary)) and step.op in ("++", "--") \
            and isinstance(step.operand, A.Name) and step.operand.ref is counter:
        return 1.0 if step.op == "++" else -1.0
    if isinstance(step, A.Assign) and isinstance(step.target, A.Name) and step.target.ref is counter:
        amount = _ast_const(step.value)
        if amount is not None and step.op in ("+=", "-="):
            return amount if step.op == "+=" else -amount
    return None


def _children(node: Any):
    if isinstance(node, A.Node):
        for value in vars(node).values():
            if isinstance(value, A.Node):
                yield value
            elif isinstance(value, tuple):
                yield from (v for v in value if isinstance(v, A.Node))


def _nodes(node: Any):
    yield node
    for child in _children(node):
        yield from _nodes(child)


def _writes(body: A.Stmt, sym: A.Symbol) -> bool:
    for n in _nodes(body):
        target = None
        if isinstance(n, A.Assign):
            target = n.target
        elif isinstance(n, (A.Postfix, A.Unary)) and n.op in ("++", "--"):
            target = n.operand
        elif isinstance(n, A.Call) and n.ref is not None and n.ref.kind == "user" and n.ref.decl is not None:
            for p, a in zip(n.ref.decl.params, n.args):
                if p.direction != "in" and isinstance(a, A.Name) and a.ref is sym:
                    return True
        while isinstance(target, (A.Field, A.Index)):
            target = target.base
        if isinstance(target, A.Name) and target.ref is sym:
            return True
    return False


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


def _can_leave(body: A.Stmt) -> bool:
    """A break / return in the loop itself (not in a nested loop or switch) can end it early."""
    if isinstance(body, (A.Break, A.Return)):
        return True
    if isinstance(body, (A.For, A.While, A.DoWhile, A.Switch)):
        return any(isinstance(n, A.Return) for n in _nodes(body))
    return any(_can_leave(c) for c in _children(body) if isinstance(c, A.Stmt))


@dataclass
class _Case:
    """The statements after one run of adjacent labels of a switch (``case 1: case 2: ...``)."""

    span: Span
    values: list[float]
    is_default: bool
    stmts: list[A.Stmt]


def _switch_cases(s: A.Switch) -> list[_Case]:
    cases: list[_Case] = []
    for stmt in s.body:
        if isinstance(stmt, A.CaseLabel):
            if not cases or cases[-1].stmts:
                cases.append(_Case(stmt.span, [], False, []))
            if stmt.value is None:
                cases[-1].is_default = True
            else:
                cases[-1].values.append(_ast_const(stmt.value))
        elif cases:
            cases[-1].stmts.append(stmt)
    return cases


def _breaks_only_at_case_ends(cases: list[_Case]) -> bool:
    """Every case but the last ends in ``break`` (or another jump) and none breaks anywhere else."""
    for i, case in enumerate(cases):
        ends_in_break = bool(case.stmts) and isinstance(case.stmts[-1], A.Break)
        jumps = bool(case.stmts) and isinstance(case.stmts[-1], (A.Break, A.Return, A.Continue))
        if not jumps and i < len(cases) - 1:
            return False
        inner = case.stmts[:-1] if ends_in_break else case.stmts
        if any(_leaves_switch(x) for x in inner):
            return False
    return True


def _leaves_switch(stmt: A.Stmt) -> bool:
    """A ``break`` in ``stmt`` that would leave the enclosing switch."""
    if isinstance(stmt, A.Break):
        return True
    if isinstance(stmt, (A.For, A.While, A.DoWhile, A.Switch)):
        return False
    return any(_leaves_switch(c) for c in _children(stmt) if isinstance(c, A.Stmt))


def _binds_to_switch(s: A.Switch, target: A.Continue) -> bool:
    """``target`` is a continue in ``s`` that no loop inside ``s`` takes first."""
    def search(node) -> bool:
        if node is target:
            return True
        if isinstance(node, (A.For, A.While, A.DoWhile)):
            return False
        return any(search(c) for c in _children(node))
    return any(search(x) for x in s.body)


def _has_early_return(body: A.Block) -> bool:
    stmts = body.stmts
    for i, s in enumerate(stmts):
        last = i == len(stmts) - 1
        for n in _nodes(s):
            if isinstance(n, A.Return) and not (last and n is s):
                return True
    return False


# ---------------------------------------------------------------- built-in functions
# Each expands a GLSL built-in into the D3D9 instructions fxc uses for it (d3d9-profiles.md §3).
def _w(*srcs: Src) -> int:
    return max(s.width for s in srcs)


def _per_component(L: _Lowerer, x: Src, make: Callable[[Src], Src]) -> Src:
    """Apply a scalar-input op (sincos) to each component and gather the results."""
    return L.gather([make(_comp(x, i)) for i in range(x.width)])


def _range_reduce(L: _Lowerer, x: Src) -> Src:
    """fxc's reduction of an angle to [-pi, pi]: mad, frc, mad."""
    t = L.emit("mad", (x, const_src([1.0 / TWO_PI]), const_src([0.5])), x.width)
    f = L.emit("frc", (t,), x.width)
    return L.emit("mad", (f, const_src([TWO_PI]), const_src([-math.pi])), x.width)


def _sincos(L: _Lowerer, x: Src, component: int) -> Src:
    reduced = _range_reduce(L, x)
    return _per_component(L, reduced, lambda c: _comp(L.emit("sincos", (c,), 2), component))


def _normalize(L: _Lowerer, x: Src) -> Src:
    if x.width == 3:
        return L.emit("nrm", (x,), 3)
    if x.width == 1:  # sign(x), as x * rsq(x*x)
        return L.emit("mul", (x, L.emit("rsq", (L.emit("mul", (x, x), 1),), 1)), 1)
    return L.emit("mul", (x, L.emit("rsq", (L.dot(x, x),), 1)), x.width)


def _length(L: _Lowerer, x: Src) -> Src:
    if x.width == 1:
        return L.emit("abs", (x,), 1)
    return L.emit("rcp", (L.emit("rsq", (L.dot(x, x),), 1),), 1)


def _sqrt(L: _Lowerer, x: Src) -> Src:
    return L.emit("rcp", (L.emit("rsq", (x,), x.width),), x.width)


def _clamp(L: _Lowerer, x: Src, lo: Src, hi: Src) -> Src:
    if const_values(lo) and set(const_values(lo)) == {0.0} and const_values(hi) and set(const_values(hi)) == {1.0}:
        return L.emit("mov", (x,), x.width, sat=True)
    width = _w(x, lo, hi)
    return L.emit("min", (L.emit("max", (x, lo), width), hi), width)


def _step(L: _Lowerer, edge: Src, x: Src) -> Src:
    return L.emit("sge", (x, edge), _w(edge, x))


def _smoothstep(L: _Lowerer, e0: Src, e1: Src, x: Src) -> Src:
    width = _w(e0, e1, x)
    scale = L.emit("rcp", (L.emit("add", (e1, negate(e0)), _w(e0, e1)),), _w(e0, e1))
    t = L.emit("mul", (L.emit("add", (x, negate(e0)), _w(x, e0)), scale), width, sat=True)
    poly = L.emit("mad", (t, const_src([-2.0]), const_src([3.0])), width)
    return L.emit("mul", (L.emit("mul", (t, t), width), poly), width)


def _mod(L: _Lowerer, x: Src, y: Src) -> Src:
    """x - y*floor(x/y) = y * frc(x/y)."""
    width = _w(x, y)
    return L.emit("mul", (L.emit("frc", (L.divide(x, y),), width), y), width)


def _sign(L: _Lowerer, x: Src) -> Src:
    positive = L.emit("cmp", (negate(x), const_src([0.0]), const_src([1.0])), x.width)
    return L.emit("cmp", (x, positive, const_src([-1.0])), x.width)


def _reflect(L: _Lowerer, i: Src, n: Src) -> Src:
    d = L.dot(n, i)
    twice = L.emit("add", (d, d), 1)
    return L.emit("mad", (n, negate(twice), i), _w(i, n))


def _refract(L: _Lowerer, i: Src, n: Src, eta: Src) -> Src:
    width = _w(i, n)
    d = L.dot(n, i)
    one_minus_d2 = L.emit("mad", (negate(d), d, const_src([1.0])), 1)
    eta2 = L.emit("mul", (eta, eta), 1)
    k = L.emit("mad", (negate(eta2), one_minus_d2, const_src([1.0])), 1)
    root = _sqrt(L, k)
    coef = L.emit("mad", (eta, d, root), 1)
    scaled = L.emit("mul", (eta, i), width)
    r = L.emit("mad", (negate(coef), n, scaled), width)
    return L.emit("cmp", (k, r, const_src([0.0])), width)


def _faceforward(L: _Lowerer, n: Src, i: Src, nref: Src) -> Src:
    d = L.dot(nref, i)
    return L.emit("cmp", (d, negate(n), n), n.width)


def _atan_poly(L: _Lowerer, x: Src) -> Src:
    """atan on [-1, 1]: x * (pi/4 + 0.273 * (1 - |x|)) (max error ~0.004 rad)."""
    ax = L.emit("abs", (x,), x.width)
    inner = L.emit("mad", (negate(ax), const_src([0.273]), const_src([math.pi / 4 + 0.273])), x.width)
    return L.emit("mul", (x, inner), x.width)


def _atan(L: _Lowerer, y: Src, x: Src | None = None) -> Src:
    if x is None:
        x = const_src([1.0])
    width = _w(y, x)
    ay, ax = L.emit("abs", (y,), y.width), L.emit("abs", (x,), x.width)
    big, small = L.emit("max", (ax, ay), width), L.emit("min", (ax, ay), width)
    ratio = L.emit("mul", (small, L.emit("rcp", (big,), width)), width)
    angle = _atan_poly(L, ratio)
    swapped = L.emit("add", (ax, negate(ay)), width)  # |x| < |y|: angle = pi/2 - angle
    angle = L.emit("cmp", (swapped, angle, L.emit("add", (negate(angle), const_src([math.pi / 2])), width)), width)
    angle = L.emit("cmp", (x, angle, L.emit("add", (negate(angle), const_src([math.pi])), width)), width)
    return L.emit("cmp", (y, angle, negate(angle)), width)


def _asin(L: _Lowerer, x: Src) -> Src:
    """asin x = atan2(x, sqrt(1 - x^2))."""
    c = _sqrt(L, L.emit("mad", (negate(x), x, const_src([1.0])), x.width))
    return _atan(L, x, c)


def _acos(L: _Lowerer, x: Src) -> Src:
    return L.emit("add", (negate(_asin(L, x)), const_src([math.pi / 2])), x.width)


def _texture(kind: str) -> Callable:
    def expand(L: _Lowerer, e: A.Call, a: list) -> Src:
        sampler: SamplerRef = a[0]
        L.program.samplers.setdefault(sampler.name, ir.SamplerInfo(sampler.name, sampler.dim))
        coord = a[1]
        attrs = {"sampler": sampler.name, "dim": sampler.dim}
        need = {"2d": 2, "cube": 3, "3d": 3}[sampler.dim]
        if kind == "proj":
            coord4 = coord if coord.width == 4 else compose(Src(Value(3), (0, 1, 2, 2)), coord)
            if len(a) > 2:
                raise L.fail("texture projection with a bias is not supported", e)
            return L.emit("texldp", (coord4,), 4, **attrs)
        if kind == "projlod":
            divided = L.emit("mul", (_prefix(coord, need), L.emit("rcp", (_comp(coord, coord.width - 1),), 1)), need)
            return L.emit("texldl", (divided, a[2]), 4, **attrs)
        coord = _prefix(coord, need)
        if kind == "lod":
            return L.emit("texldl", (coord, a[2]), 4, **attrs)
        if kind == "grad":
            return L.emit("texldd", (coord, _prefix(a[2], need), _prefix(a[3], need)), 4, **attrs)
        if len(a) > 2:
            return L.emit("texldb", (coord, a[2]), 4, **attrs)
        return L.emit("texld", (coord,), 4, **attrs)

    return expand


def _prefix(src: Src, width: int) -> Src:
    if src.width == width:
        return src
    return compose(Src(Value(src.width), tuple(range(width))), src)


def _fwidth(L: _Lowerer, x: Src) -> Src:
    dx = L.emit("abs", (L.emit("dsx", (x,), x.width),), x.width)
    dy = L.emit("abs", (L.emit("dsy", (x,), x.width),), x.width)
    return L.emit("add", (dx, dy), x.width)


def _compare(op: str, swap: bool = False) -> Callable:
    def expand(L: _Lowerer, e: A.Call, a: list) -> Src:
        x, y = (a[1], a[0]) if swap else (a[0], a[1])
        return L.emit(op, (x, y), _w(x, y))

    return expand


def _all(L: _Lowerer, e: A.Call, a: list) -> Src:
    b = a[0]
    result = _comp(b, 0)
    for k in range(1, b.width):
        result = L.emit("mul", (result, _comp(b, k)), 1)
    return result


def _transpose(L: _Lowerer, e: A.Call, a: list) -> Mat:
    m: Mat = a[0]
    return Mat([L.gather([_comp(col, r) for col in m.cols]) for r in range(m.cols[0].width)])


def _matrix_comp_mult(L: _Lowerer, e: A.Call, a: list) -> Mat:
    return Mat([L.emit("mul", (x, y), x.width) for x, y in zip(a[0].cols, a[1].cols)])


def _unary(op: str) -> Callable:
    return lambda L, e, a: L.emit(op, (a[0],), a[0].width)


def _binary(op: str) -> Callable:
    return lambda L, e, a: L.emit(op, (a[0], a[1]), _w(a[0], a[1]))


def _scaled(op: str, pre: float | None, post: float | None) -> Callable:
    """exp(x) = exp2(x * log2 e); log(x) = log2(x) * ln 2."""

    def expand(L: _Lowerer, e: A.Call, a: list) -> Src:
        x = a[0]
        if pre is not None:
            x = L.emit("mul", (x, const_src([pre])), x.width)
        y = L.emit(op, (x,), x.width)
        return L.emit("mul", (y, const_src([post])), y.width) if post is not None else y

    return expand


def _mix(L: _Lowerer, e: A.Call, a: list) -> Src:
    x, y, t = a
    if e.args[2].ty is not None and e.args[2].ty.kind == "bool":
        return L.select(t, y, x) if t.width == 1 else L.emit("cmp", (negate(t), x, y), _w(x, y, t))
    return L.emit("lrp", (t, y, x), _w(x, y, t))


_BUILTINS: dict[str, Callable[[_Lowerer, A.Call, list], RValue]] = {
    "radians": lambda L, e, a: L.emit("mul", (a[0], const_src([math.pi / 180])), a[0].width),
    "degrees": lambda L, e, a: L.emit("mul", (a[0], const_src([180 / math.pi])), a[0].width),
    "sin": lambda L, e, a: _sincos(L, a[0], 1),
    "cos": lambda L, e, a: _sincos(L, a[0], 0),
    "tan": lambda L, e, a: L.divide(_sincos(L, a[0], 1), _sincos(L, a[0], 0)),
    "asin": lambda L, e, a: _asin(L, a[0]),
    "acos": lambda L, e, a: _acos(L, a[0]),
    "atan": lambda L, e, a: _atan(L, a[0], a[1] if len(a) > 1 else None),
    "pow": _binary("pow"),
    "exp": _scaled("exp", LOG2_E, None),
    "log": _scaled("log", None, LN_2),
    "exp2": _unary("exp"),
    "log2": _unary("log"),
    "sqrt": lambda L, e, a: _sqrt(L, a[0]),
    "inversesqrt": _unary("rsq"),
    "abs": _unary("abs"),
    "sign": lambda L, e, a: _sign(L, a[0]),
    "floor": lambda L, e, a: L.floor(a[0]),
    "ceil": lambda L, e, a: L.emit("add", (a[0], L.emit("frc", (negate(a[0]),), a[0].width)), a[0].width),
    "trunc": lambda L, e, a: L.truncate(a[0]),
    "round": lambda L, e, a: L.floor(L.emit("add", (a[0], const_src([0.5])), a[0].width)),
    "fract": _unary("frc"),
    "mod": lambda L, e, a: _mod(L, a[0], a[1]),
    "min": _binary("min"),
    "max": _binary("max"),
    "clamp": lambda L, e, a: _clamp(L, *a),
    "mix": _mix,
    "step": lambda L, e, a: _step(L, a[0], a[1]),
    "smoothstep": lambda L, e, a: _smoothstep(L, *a),
    "length": lambda L, e, a: _length(L, a[0]),
    "distance": lambda L, e, a: _length(L, L.emit("add", (a[0], negate(a[1])), _w(a[0], a[1]))),
    "dot": lambda L, e, a: L.dot(a[0], a[1]),
    "cross": lambda L, e, a: L.emit("crs", (a[0], a[1]), 3),
    "normalize": lambda L, e, a: _normalize(L, a[0]),
    "faceforward": lambda L, e, a: _faceforward(L, *a),
    "reflect": lambda L, e, a: _reflect(L, a[0], a[1]),
    "refract": lambda L, e, a: _refract(L, *a),
    "lessThan": _compare("slt"),
    "lessThanEqual": _compare("sge", swap=True),
    "greaterThan": _compare("slt", swap=True),
    "greaterThanEqual": _compare("sge"),
    "equal": _compare("seq"),
    "notEqual": _compare("sne"),
    "any": lambda L, e, a: L.any_of(a[0]),
    "all": _all,
    "not": lambda L, e, a: L.emit("add", (negate(a[0]), const_src([1.0])), a[0].width),
    "matrixCompMult": _matrix_comp_mult,
    "transpose": _transpose,
    "dFdx": _unary("dsx"),
    "dFdy": _unary("dsy"),
    "fwidth": lambda L, e, a: _fwidth(L, a[0]),
}
for _name in ("texture2D", "textureCube", "texture3D", "texture"):
    _BUILTINS[_name] = _texture("plain")
for _name in ("texture2DProj", "texture3DProj", "textureProj"):
    _BUILTINS[_name] = _texture("proj")
for _name in ("texture2DLod", "textureCubeLod", "texture3DLod", "textureLod", "texture2DLodEXT", "textureCubeLodEXT"):
    _BUILTINS[_name] = _texture("lod")
for _name in ("texture2DProjLod", "texture3DProjLod", "textureProjLod", "texture2DProjLodEXT"):
    _BUILTINS[_name] = _texture("projlod")
for _name in ("texture2DGradARB", "texture2DGradEXT", "textureCubeGradARB", "textureCubeGradEXT", "textureGrad"):
    _BUILTINS[_name] = _texture("grad")
