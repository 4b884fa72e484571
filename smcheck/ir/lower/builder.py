"""The lowering's state and building blocks: value and place trees, emission, spans, locals.

A GLSL value lowers to a *value tree*: a :class:`~smcheck.ir.nodes.Src` for a scalar or vector,
a :class:`Mat` (one Src per column) for a matrix, a list for an array, a dict for a struct and a
:class:`SamplerRef` for a sampler.  A variable is a *place tree* of the same shape over
:class:`~smcheck.ir.nodes.Local` slots (:class:`Place`, :class:`MatPlace`, :class:`ArrPlace`).
:class:`Builder` holds the program being built, the block instructions go to (``emit``), the
span they carry, the prologue (varyings, uniforms and const initialisers, computed once at the
top), the storage of every symbol and the stack of functions being inlined; ``run`` is the driver.
The construct mixins (``storage``, ``statements``, ``loops``, ``inlining``, ``expressions``,
``calls``, ``constants``) add the rest.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, Callable, Union

from smcheck.diagnostics import SmcheckError, Span
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.types import Type
from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Inst, Local, Src, Value
from smcheck.ir.passes.util import compose, const_src, make_src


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
    wrapper: bool  # has a return before its end: the result lives in ``ret``, ``flag`` says returned
    ret: Any = None  # place tree of the return value (wrapper functions)
    tail_value: Any = None
    flag: Local | None = None  # 1.0 once a return ran (wrapper functions)
    base_depth: int = 0  # the loop depth the body starts at: deeper returns also leave their loop
    returns: int = 0  # the returns lowered so far (a loop after which it grew may have returned)


_DIMS = {"sampler2D": "2d", "samplerCube": "cube", "sampler3D": "3d"}


# ---------------------------------------------------------------- the state
class Builder:
    """One lowering of a translation unit: the program being built and where code goes."""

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
        self.constants_only = False  # a scratch lowering of a constant expression (constants.evaluate)

    # -------------------------------------------------------------- driver
    def run(self) -> ir.Program:
        main = None
        for decl in self.unit.decls:
            if isinstance(decl, A.FunctionDecl) and decl.body is not None and decl.name == "main":
                main = decl
        if main is None:
            raise SmcheckError.at(Span(self.program.file, 1, 1), "no 'main' function", code="E-main")
        for decl in self.unit.decls:
            if isinstance(decl, (A.VarDecl, A.InterfaceBlock)):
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

    def nested(self, build: Callable[[], None]) -> Block:
        saved, self.block = self.block, Block()
        try:
            build()
            return self.block
        finally:
            self.block = saved

    def prologue_store(self, local: Local, value: float) -> None:
        self.prologue.append(Inst("store", (const_src([value]),), None, attrs={"local": local}, span=self.span))

    def cached(self, key: tuple, make: Callable[[], RValue]) -> RValue:
        if key not in self.read_cache:
            saved, self.block = self.block, Block()
            self.read_cache[key] = make()
            self.prologue += self.block.items
            self.block = saved
        return self.read_cache[key]

    def scalar(self, value: RValue) -> Src:
        if not isinstance(value, Src):
            raise self.fail("expected a scalar")
        return value if value.width == 1 else make_src(value.ref, value.components[:1], value.neg, value.abs)

    if TYPE_CHECKING:  # provided by the construct mixins; declared here for type checkers
        def global_decl(self, decl: A.VarDecl | A.InterfaceBlock) -> None: ...
        def emit_outputs(self, span: Span | None) -> None: ...
        def new_storage(self, name: str, ty: Type, span: Span | None = None) -> Any: ...
        def symbol_storage(self, sym: A.Symbol, node: A.Node) -> Any: ...
        def read_place(self, place: Any) -> RValue: ...
        def store_tree(self, place: Any, value: RValue, ty: Type | None) -> None: ...
        def element_place(self, arr: ArrPlace, index: Src) -> Any: ...
        def scaled_index(self, index: Src, scale: int, offset: int) -> Src: ...
        def lvalue(self, expr: A.Expr) -> Any: ...
        def input_value(self, sym: A.Symbol) -> Src: ...
        def uniform_value(self, name: str, ty: Type, register: int = 0) -> RValue: ...
        def uniform_tree(self, name: str, ty: Type, register: int, index: Src | None) -> RValue: ...
        def stmt(self, s: A.Stmt) -> None: ...
        def loop(self, loop: ir.Loop, body: Callable, continuing: Callable) -> None: ...
        def for_stmt(self, s: A.For) -> None: ...
        def while_stmt(self, cond: A.Expr, body: A.Stmt, node: A.Stmt, post_test: bool) -> None: ...
        def inline_body(self, decl: A.FunctionDecl, args: list, span: Span) -> RValue | None: ...
        def call_user(self, call: A.Call) -> RValue | None: ...
        def rvalue(self, e: A.Expr) -> RValue: ...
        def condition(self, e: A.Expr, negated: bool) -> Src: ...
        def arith(self, op: str, a: RValue, b: RValue, aty: Type, bty: Type, rty: Type, node: A.Node) -> RValue: ...
        def divide(self, a: Src, b: Src, integer: bool = False) -> Src: ...
        def truncate(self, x: Src) -> Src: ...
        def floor(self, x: Src) -> Src: ...
        def dot(self, a: Src, b: Src) -> Src: ...
        def select(self, cond: Src, when_true: Src, when_false: Src) -> Src: ...
        def select_tree(self, cond: Src, a: RValue, b: RValue) -> RValue: ...
        def any_of(self, bools: Src) -> Src: ...
        def gather(self, pieces: list[Src]) -> Src: ...
        def components(self, value: RValue) -> list[Src]: ...
        def call(self, e: A.Call) -> RValue: ...
        def constant_value(self, sym: A.Symbol) -> RValue: ...
        def constant_scalar(self, e: A.Expr | None) -> float | None: ...


# ---------------------------------------------------------------- small helpers
def _key(sym: A.Symbol):
    """The storage key of a symbol: built-ins by name (each use has a Symbol of its own)."""
    return ("builtin", sym.name) if sym.kind == "builtin" else sym


def _comp(src: Src, i: int) -> Src:
    if src.width == 1:
        return src
    return compose(Src(Value(src.width), (i,)), src)


def _widen(src: Src, width: int) -> Src:
    if src.width == width or src.width != 1:
        return src
    return compose(Src(Value(1), (0,) * width), src)


def _w(*srcs: Src) -> int:
    return max(s.width for s in srcs)


def _prefix(src: Src, width: int) -> Src:
    if src.width == width:
        return src
    return compose(Src(Value(src.width), tuple(range(width))), src)


# AST walks for the analyses (loops, switch, early returns): every child node, every node below.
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
