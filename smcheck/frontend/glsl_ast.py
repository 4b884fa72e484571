"""The typed AST: small frozen dataclasses, each with the source span it came from.

The parser (``parse.py``) builds these nodes with ``ty`` / ``ref`` left as None.  The type checker
(``typecheck/``) returns a *new* tree (``dataclasses.replace``) in which every :class:`Expr` has
``ty`` set and every name or call has ``ref`` resolved, so later stages never re-derive types.

``ty`` and ``ref`` do not take part in equality and are left out of :func:`dump` unless asked, so
golden AST dumps stay readable.

    >>> e = Binary(SPAN, "+", Name(SPAN, "uv"), FloatLit(SPAN, 0.5, "0.5"))
    >>> print(dump(e))
    Binary op='+'
      left: Name name='uv'
      right: FloatLit value=0.5 text='0.5'
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, is_dataclass
from typing import Any, Union

from smcheck.diagnostics import Span
from smcheck.frontend.types import Type

SPAN = Span("<none>", 1, 1)  # placeholder for nodes built by hand (tests, synthesised code)


def _annotation():
    return field(default=None, compare=False, repr=False)


def _token_span():
    """The span of one token inside a node (an operator, a member name, an array's ``[``).

    Like ``ty``/``ref`` it takes no part in equality and is skipped by :func:`dump`, so it can be
    added after the existing fields without changing positional construction or golden dumps.
    Diagnostics use it to point at the token glslang would name instead of the expression start.
    """
    return field(default=None, compare=False, repr=False)


@dataclass(frozen=True)
class Node:
    span: Span


# ---------------------------------------------------------------- types and qualifiers
@dataclass(frozen=True)
class TypeSpec(Node):
    """A type as written: ``name`` is a built-in type name or a struct name.

    ``struct`` is set when the struct is declared inline (``struct L { vec3 d; } light;``).
    ``array_size`` is for ``float[3]`` written on the type (GLSL 1.20+).
    """

    name: str
    precision: str | None = None  # 'lowp' | 'mediump' | 'highp'
    array_size: "Expr | None" = None
    unsized_array: bool = False  # float[](...) constructor form
    struct: "StructDecl | None" = None
    array_span: Span | None = _token_span()  # the ``[...]`` after the type name


@dataclass(frozen=True)
class Layout(Node):
    name: str
    value: int | None = None


@dataclass(frozen=True)
class Qualifiers(Node):
    """storage: 'const' | 'uniform' | 'varying' | 'attribute' | 'in' | 'out' | 'inout' | None."""

    storage: str | None = None
    precision: str | None = None
    interpolation: str | None = None  # 'flat' | 'smooth' | 'noperspective'
    centroid: bool = False
    invariant: bool = False
    layout: tuple[Layout, ...] = ()


# ---------------------------------------------------------------- expressions
@dataclass(frozen=True)
class Expr(Node):
    pass


@dataclass(frozen=True)
class IntLit(Expr):
    value: int
    unsigned: bool = False  # the 'u' suffix: a uint
    ty: Type | None = _annotation()


@dataclass(frozen=True)
class FloatLit(Expr):
    value: float
    text: str  # as written, for diagnostics and emitters
    ty: Type | None = _annotation()


@dataclass(frozen=True)
class BoolLit(Expr):
    value: bool
    ty: Type | None = _annotation()


@dataclass(frozen=True)
class Name(Expr):
    """A variable reference; the checker sets ``ref`` to the :class:`Symbol` it names."""

    name: str
    ty: Type | None = _annotation()
    ref: "Symbol | None" = _annotation()


@dataclass(frozen=True)
class Unary(Expr):
    """op: '-' | '+' | '!' | '~' | '++' | '--' (prefix)."""

    op: str
    operand: Expr
    ty: Type | None = _annotation()


@dataclass(frozen=True)
class Postfix(Expr):
    """op: '++' | '--'."""

    op: str
    operand: Expr
    ty: Type | None = _annotation()


@dataclass(frozen=True)
class Binary(Expr):
    """op: '*' '/' '%' '+' '-' '<<' '>>' '<' '>' '<=' '>=' '==' '!=' '&' '^' '|' '&&' '^^' '||'."""

    op: str
    left: Expr
    right: Expr
    ty: Type | None = _annotation()
    op_span: Span | None = _token_span()


@dataclass(frozen=True)
class Assign(Expr):
    """op: '=' '+=' '-=' '*=' '/=' '%=' '<<=' '>>=' '&=' '^=' '|='."""

    op: str
    target: Expr
    value: Expr
    ty: Type | None = _annotation()
    op_span: Span | None = _token_span()


@dataclass(frozen=True)
class Ternary(Expr):
    cond: Expr
    then: Expr
    otherwise: Expr
    ty: Type | None = _annotation()


@dataclass(frozen=True)
class Sequence(Expr):
    """The comma operator: evaluates every item, yields the last."""

    items: tuple[Expr, ...]
    ty: Type | None = _annotation()


@dataclass(frozen=True)
class Call(Expr):
    """A function call or a constructor.

    ``callee`` is the name as written (``normalize``, ``vec3``, a struct name, a user function).
    ``constructor`` is set for constructor calls (``vec3(...)``, ``float[3](...)``, ``Light(...)``).
    The checker sets ``ref`` to a :class:`FunctionRef`.
    """

    callee: str
    args: tuple[Expr, ...]
    constructor: TypeSpec | None = None
    ty: Type | None = _annotation()
    ref: "FunctionRef | None" = _annotation()


@dataclass(frozen=True)
class Field(Expr):
    """``base.name``: a swizzle of a vector (checker sets ``swizzle``) or a struct field."""

    base: Expr
    name: str
    ty: Type | None = _annotation()
    swizzle: tuple[int, ...] | None = _annotation()
    name_span: Span | None = _token_span()  # the member name after the dot


@dataclass(frozen=True)
class Index(Expr):
    base: Expr
    index: Expr
    ty: Type | None = _annotation()


# ---------------------------------------------------------------- declarations
@dataclass(frozen=True)
class Declarator(Node):
    name: str
    array_size: Expr | None = None
    unsized_array: bool = False
    init: Expr | None = None
    ref: "Symbol | None" = _annotation()
    array_span: Span | None = _token_span()  # the ``[...]`` after the name


@dataclass(frozen=True)
class VarDecl(Node):
    """``uniform highp vec3 a, b[2] = ...;`` — one qualifier set and type, several declarators."""

    qualifiers: Qualifiers
    type: TypeSpec
    declarators: tuple[Declarator, ...]


@dataclass(frozen=True)
class StructDecl(Node):
    name: str | None
    fields: tuple[VarDecl, ...]


@dataclass(frozen=True)
class PrecisionDecl(Node):
    """``precision mediump float;``"""

    precision: str
    type: TypeSpec


@dataclass(frozen=True)
class QualifierDecl(Node):
    """``invariant gl_FragColor;`` and similar qualifier-only redeclarations."""

    qualifiers: Qualifiers
    names: tuple[str, ...]


@dataclass(frozen=True)
class InterfaceBlock(Node):
    """``uniform B { vec4 v; } b;``.  The checker declares ``instance`` as a uniform of a struct
    type with the members as fields (``b.v``), or, for a block without an instance name, each member
    as a uniform of its own (``v``), and lists them, typed, in ``declarators``.  ``in`` / ``out``
    blocks are not supported: the parser reports them once and their names get the error type, so
    later uses stay silent."""

    qualifiers: Qualifiers
    block_name: str
    members: tuple[VarDecl, ...]
    instance: str | None = None
    array_size: Expr | None = None  # "} b[2];"
    array_span: Span | None = _token_span()
    # after type checking: what the block declares (an annotation like ``ref``)
    declarators: tuple[Declarator, ...] = field(default=(), compare=False, repr=False)


@dataclass(frozen=True)
class Param(Node):
    """direction: 'in' | 'out' | 'inout'; name is None in prototypes like ``float f(float);``."""

    type: TypeSpec
    name: str | None
    direction: str = "in"
    const: bool = False
    precision: str | None = None
    array_size: Expr | None = None
    ref: "Symbol | None" = _annotation()
    array_span: Span | None = _token_span()  # the ``[...]`` after the name


@dataclass(frozen=True)
class FunctionDecl(Node):
    """A definition (``body`` set) or a prototype (``body`` None)."""

    return_type: TypeSpec
    name: str
    params: tuple[Param, ...]
    body: "Block | None"
    name_span: Span | None = None
    ref: "FunctionRef | None" = _annotation()


# ---------------------------------------------------------------- statements
@dataclass(frozen=True)
class Stmt(Node):
    pass


@dataclass(frozen=True)
class Block(Stmt):
    stmts: tuple[Stmt, ...]


@dataclass(frozen=True)
class DeclStmt(Stmt):
    decl: Union[VarDecl, StructDecl, PrecisionDecl, InterfaceBlock]


@dataclass(frozen=True)
class ExprStmt(Stmt):
    expr: Expr | None  # None for the empty statement ';'


@dataclass(frozen=True)
class If(Stmt):
    cond: Expr
    then: Stmt
    otherwise: Stmt | None = None


@dataclass(frozen=True)
class For(Stmt):
    """``init`` is a DeclStmt or ExprStmt; ``cond`` may be a declaration in GLSL but we take Expr."""

    init: Stmt | None
    cond: Expr | None
    step: Expr | None
    body: Stmt


@dataclass(frozen=True)
class While(Stmt):
    cond: Expr
    body: Stmt


@dataclass(frozen=True)
class DoWhile(Stmt):
    body: Stmt
    cond: Expr


@dataclass(frozen=True)
class Switch(Stmt):
    """``switch (selector) { case 0: ... break; default: ... }`` (GLSL 1.30 / ES 3.00).

    ``body`` is the statement list as written, with the :class:`CaseLabel` statements among the
    others (execution falls through from one label's statements into the next).
    """

    selector: Expr
    body: tuple[Stmt, ...]


@dataclass(frozen=True)
class CaseLabel(Stmt):
    """``case value:`` or, when ``value`` is None, ``default:``; only directly in a Switch body."""

    value: Expr | None = None


@dataclass(frozen=True)
class Break(Stmt):
    pass


@dataclass(frozen=True)
class Continue(Stmt):
    pass


@dataclass(frozen=True)
class Discard(Stmt):
    pass


@dataclass(frozen=True)
class Return(Stmt):
    value: Expr | None = None


ExternalDecl = Union[VarDecl, StructDecl, PrecisionDecl, QualifierDecl, InterfaceBlock, FunctionDecl]


@dataclass(frozen=True)
class TranslationUnit(Node):
    """A whole shader after preprocessing.  ``version`` / ``es`` come from ``#version``."""

    decls: tuple[ExternalDecl, ...]
    version: int = 110
    es: bool = False
    extensions: tuple[tuple[str, str], ...] = ()  # (name, behaviour) in source order


# ---------------------------------------------------------------- checker annotations
@dataclass(frozen=True, eq=False)
class Symbol:
    """What a name refers to.  Identity matters: two locals called ``h`` are two symbols.

    kind: 'uniform' | 'input' | 'output' | 'local' | 'param' | 'global' | 'const' | 'builtin'.
    ``const_value`` holds the folded value of an int or bool ``const`` (a Python int/bool, or a
    tuple for vectors, arrays and structs) and of a built-in constant; ``initialiser`` is the typed
    initialiser of every ``const``.  A float ``const`` has no ``const_value``: the lowering computes
    it from ``initialiser`` like any other expression, so it means what run-time code means.
    ``location`` is the ``layout(location=N)`` of an ``out``; ``precision`` the effective one.
    """

    name: str
    kind: str
    type: Type
    span: Span | None = None
    precision: str | None = None
    const_value: Any = None
    location: int | None = None
    direction: str | None = None  # for params
    initialiser: Expr | None = None  # of a const


@dataclass(frozen=True, eq=False)
class FunctionRef:
    """The resolved target of a :class:`Call`.

    kind: 'builtin' (``name`` is the GLSL built-in), 'user' (``decl`` is the defining
    :class:`FunctionDecl`), or 'constructor' (``result`` is the constructed type).
    ``params`` are the parameter types of the chosen overload (after implicit conversions).
    """

    kind: str
    name: str
    result: Type
    params: tuple[Type, ...] = ()
    decl: FunctionDecl | None = None


# ---------------------------------------------------------------- printing
def dump(node: Any, *, types: bool = False, spans: bool = False, indent: int = 0) -> str:
    """An indented, stable text form of a tree (used by ``smcheck parse --dump ast`` and goldens).

    Written with an explicit stack, so a long chain (``1.0 + 1.0 + ...``) prints however deep it is.
    """
    out: list[str] = []
    pending: list[Any] = [(node, indent, None)]  # (node, indent, label) or an already formatted line
    while pending:
        item = pending.pop()
        if isinstance(item, str):
            out.append(item)
        else:
            pending.extend(reversed(_dump_one(*item, types, spans, out)))
    return "\n".join(out)


def _dump_one(node: Any, indent: int, label: str | None, types: bool, spans: bool, out: list[str]) -> list:
    """Append ``node``'s own line to ``out``; return its children's work items, in order."""
    pad = "  " * indent
    prefix = f"{label}: " if label else ""
    if not is_dataclass(node) or not isinstance(node, Node):
        out.append(f"{pad}{prefix}{node!r}")
        return []
    attrs: list[str] = []
    children: list[tuple[str, Any]] = []
    for f in fields(node):
        if f.name == "span" or isinstance(getattr(node, f.name), Span):
            continue
        value = getattr(node, f.name)
        if f.name in ("ty", "ref", "swizzle"):
            if types and value is not None:
                attrs.append(f"{f.name}={_annotation_text(value)}")
            continue
        if isinstance(value, Node) or (isinstance(value, tuple) and value and all(isinstance(v, Node) for v in value)):
            children.append((f.name, value))
        elif value is None or value == () or value is False:
            continue
        else:
            attrs.append(f"{f.name}={value!r}")
    if spans:
        attrs.append(f"@{node.span.line}:{node.span.column}")
    head = f"{pad}{prefix}{type(node).__name__}"
    out.append(head + (" " + " ".join(attrs) if attrs else ""))
    single_child_kinds = len(children) == 1
    work: list[Any] = []
    for name, value in children:
        child_label = None if single_child_kinds and not isinstance(value, tuple) and name in _UNLABELLED else name
        if isinstance(value, tuple):
            work.append(f"{pad}  {name}:")
            work.extend((v, indent + 2, None) for v in value)
        else:
            work.append((value, indent + 1, None if name in _UNLABELLED else child_label))
    return work


_UNLABELLED = {"operand", "expr", "decl", "body", "base"}


def _annotation_text(value: Any) -> str:
    if isinstance(value, Type):
        return str(value)
    if isinstance(value, Symbol):
        return f"{value.kind}:{value.name}"
    if isinstance(value, FunctionRef):
        return f"{value.kind}:{value.name}({', '.join(map(str, value.params))})->{value.result}"
    return repr(value)
