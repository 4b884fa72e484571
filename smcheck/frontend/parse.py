"""Stage 2: GLSL text (after preprocessing) -> untyped :class:`glsl_ast.TranslationUnit`.

The grammar lives in ``glsl.lark`` (lark, LALR(1)).  This module does three things around it:

1. **Lexing** with lark's lexer, then re-labelling every ``NAME`` that names a struct declared
   earlier as ``TYPE_NAME`` (the classic C "typedef-name" feedback, here without scopes), so
   ``Light l;`` is a declaration and ``Light(...)`` a constructor.  Bad characters become
   diagnostics and are skipped.
2. **Parsing with recovery**: tokens are fed one by one to lark's interactive LALR parser.  At
   every statement / declaration boundary the parser stack is checkpointed; after a syntax error
   the tokens up to the next ``;`` or closing ``}`` at that nesting depth are skipped and parsing
   resumes from the checkpoint, so one run reports every broken statement.
3. **Building the AST** with lark's non-recursive ``Transformer``, so a long flat chain
   (``1.0 + 1.0 + ...``, ``a.b.c``, ``else if``) costs no Python recursion; only real nesting
   counts against :data:`MAX_NESTING`.  Problems the builder finds (bad literals, misplaced
   qualifiers, version-gated syntax) are collected and reported afterwards, never raised.

    >>> from smcheck.frontend.preprocess import PreprocessedSource
    >>> from smcheck.diagnostics import DiagnosticSink
    >>> from smcheck.frontend import glsl_ast
    >>> unit = parse(PreprocessedSource("float k = 2.0 * x;", "a.frag"), DiagnosticSink())
    >>> print(glsl_ast.dump(unit.decls[0]))
    VarDecl
      qualifiers: Qualifiers
      type: TypeSpec name='float'
      declarators:
        Declarator name='k'
          init: Binary op='*'
            left: FloatLit value=2.0 text='2.0'
            right: Name name='x'
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Iterable

from lark import Lark, Token, Tree, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedToken, VisitError
from lark.visitors import Transformer_NonRecursive

from smcheck.frontend import glsl_ast as A
from smcheck.diagnostics import Diagnostic, DiagnosticSink, SmcheckError, Span
from smcheck.frontend.preprocess import PreprocessedSource

GRAMMAR_PATH = Path(__file__).with_name("glsl.lark")
MAX_ERRORS = 25  # syntax + lexical errors per file before giving up
# Levels of real nesting (a parenthesised operand, a unary operand, a block or statement inside
# another) that the later stages recurse through, a few Python frames per level: 128 keeps well
# inside Python's default limit of 1000 frames.  Chain links (below) do not count.
MAX_NESTING = 128
# tree rule -> the child position that continues a chain of the same rule: the left operand of
# ``a + b + c``, the base of ``a.b.c`` / ``a[i][j]``, the ``else`` branch of ``else if``.
_CHAIN_LINK = {"binary": 0, "sequence": 0, "field": 0, "index": 0, "if_statement": 2}

_TOKEN_WORDS = {
    "NAME": "identifier",
    "TYPE_NAME": "type name",
    "INTCONSTANT": "integer constant",
    "FLOATCONSTANT": "floating-point constant",
    "$END": "end of file",
}


@functools.lru_cache(maxsize=None)
def glsl_parser() -> Lark:
    """The LALR parser, built once per process (and cached on disk by lark between processes)."""
    return Lark(
        GRAMMAR_PATH.read_text(encoding="utf-8"),
        parser="lalr",
        lexer="basic",
        propagate_positions=True,
        maybe_placeholders=True,
        cache=True,
    )


def parse(pre: PreprocessedSource, sink: DiagnosticSink) -> A.TranslationUnit | None:
    """Parse ``pre.text``; syntax errors go to ``sink`` and make the result None.

    Problems found while building the AST (e.g. an ``f`` suffix at ``#version 110``) are reported
    too but still return the unit, so the type checker can report further errors.
    """
    try:
        return _parse(pre, sink)
    except SmcheckError:
        raise
    except Exception as exc:  # a bug in smcheck, not in the shader: still no raw traceback
        raise SmcheckError.at(Span(pre.filename, 1, 1), f"internal error in the parser: {exc!r}", "E-internal") from exc


def _parse(pre: PreprocessedSource, sink: DiagnosticSink) -> A.TranslationUnit | None:
    parser = glsl_parser()
    reporter = _Reporter(pre, sink)
    tokens = _tokenize(parser, pre.text, reporter)
    tree = _RecoveringParser(parser, tokens, reporter).run()
    if tree is None or reporter.count:
        return None
    builder = _AstBuilder(pre)
    too_deep = _first_too_deep(tree)
    if too_deep is not None:
        sink.error(builder._span(too_deep.meta), f"the shader is nested too deeply to parse (more than {MAX_NESTING} "
                   "levels of nested expressions or statements)", "E-nesting")
        return None
    decls = _transform(builder, tree)
    sink.extend(builder.diagnostics)
    return A.TranslationUnit(
        pre.span(1, 1),
        tuple(decls),
        version=pre.version,
        es=pre.es,
        extensions=tuple((name, behaviour) for name, behaviour, *_ in pre.extensions),
    )


def _first_too_deep(tree: Tree) -> Tree | None:
    """The first subtree nested more than MAX_NESTING levels deep, or None.

    Walked with an explicit stack.  A child that continues its parent's chain (``_CHAIN_LINK``)
    sits at its parent's level, so ``1.0 + 1.0 + ... + 1.0`` is flat however long it is, while
    ``-(-(-(...)))`` is as deep as it is written.
    """
    stack = [(tree, 0)]
    while stack:
        node, depth = stack.pop()
        if depth > MAX_NESTING:
            return node
        link = _CHAIN_LINK.get(node.data)
        for position, child in enumerate(node.children):
            if isinstance(child, Tree):
                continues_chain = position == link and child.data == node.data
                stack.append((child, depth if continues_chain else depth + 1))
    return None


def _transform(builder: "_AstBuilder", tree: Tree) -> list:
    try:
        return builder.transform(tree)
    except VisitError as exc:  # lark wraps whatever a callback raised; unwrap our own bugs
        raise exc.orig_exc from exc


# ---------------------------------------------------------------- diagnostics for lex/parse errors
class _Reporter:
    """Sends lexical and syntax errors to the sink, counting them against MAX_ERRORS."""

    def __init__(self, pre: PreprocessedSource, sink: DiagnosticSink):
        self.pre = pre
        self.sink = sink
        self.count = 0

    @property
    def exhausted(self) -> bool:
        return self.count >= MAX_ERRORS

    def error(self, span: Span, message: str, code: str = "E-syntax") -> None:
        self.count += 1
        self.sink.error(span, message, code=code)
        if self.exhausted:
            self.sink.note(span, f"too many errors ({MAX_ERRORS}); stopping here", code=code)

    def at_token(self, tok: Token) -> Span:
        if tok.end_line is None:
            return self.pre.span(tok.line, tok.column)
        return self.pre.span(tok.line, tok.column, tok.end_line, tok.end_column)

    def after_token(self, tok: Token | None) -> Span:
        if tok is None:
            return self.pre.span(1, 1)
        return self.pre.span(tok.end_line, tok.end_column)


# ---------------------------------------------------------------- lexing
def _tokenize(parser: Lark, text: str, reporter: _Reporter) -> list[Token]:
    """All tokens of ``text``; each stray character is reported once and lexed as a space."""
    tokens: list[Token] = []
    resume_at = 0
    while True:
        try:
            for tok in parser.lex(text):
                if tok.start_pos >= resume_at:
                    tokens.append(tok)
            return _mark_type_names(tokens)
        except UnexpectedCharacters as exc:
            bad = text[exc.pos_in_stream]
            reporter.error(reporter.pre.span(exc.line, exc.column), f"unexpected character {bad!r}", "E-char")
            if reporter.exhausted:
                return _mark_type_names(tokens)
            text = text[: exc.pos_in_stream] + " " + text[exc.pos_in_stream + 1 :]
            resume_at = exc.pos_in_stream + 1


def _mark_type_names(tokens: list[Token]) -> list[Token]:
    """Re-label uses of struct names as TYPE_NAME.

    A name becomes a type name right after ``struct NAME``; field selections (``x.Light``) and the
    declaring occurrence stay NAME.  Struct names are not scoped: GLSL forbids redeclaring a name
    in the same scope, and shadowing a struct name in an inner scope is vanishingly rare in
    shader code (documented in docs/grammar.md).
    """
    struct_names: set[str] = set()
    previous = None
    out = []
    for tok in tokens:
        if tok.type == "NAME":
            if previous == "STRUCT":
                struct_names.add(tok.value)
            elif previous != "DOT" and tok.value in struct_names:
                tok = Token.new_borrow_pos("TYPE_NAME", tok.value, tok)
        previous = tok.type
        out.append(tok)
    return out


# ---------------------------------------------------------------- parsing with recovery
@dataclass
class _Checkpoint:
    states: list
    values: list


class _RecoveringParser:
    """Feeds tokens to lark's interactive parser and resynchronises after syntax errors.

    Checkpoints are taken after ``;``, ``{`` and ``}`` (outside parentheses) whenever the parser
    state can be followed by ``}`` or end of file, i.e. between statements, struct members or
    top-level declarations.  There is one checkpoint per brace depth.  After an error at depth d
    the parser goes back to the deepest checkpoint at depth <= d and skips tokens to the end of the
    broken statement (a ``;`` or a closing ``}`` at that depth).  Further errors are only reported
    once a token has been accepted again, so one mistake gives one message.
    """

    def __init__(self, parser: Lark, tokens: list[Token], reporter: _Reporter):
        self.tokens = tokens
        self.reporter = reporter
        self.interactive = parser.parse_interactive()
        self.state = self.interactive.parser_state
        self.checkpoints: dict[int, _Checkpoint] = {0: self._checkpoint()}
        self.depth = 0
        self.for_parens: list[bool] = []  # open '(' outside braces; True for a `for (` header
        self.accepted_since_error = True
        self.last_error_index = -1

    def run(self) -> Tree | None:
        i = 0
        while i < len(self.tokens):
            tok = self.tokens[i]
            try:
                self.state.feed_token(tok)
            except UnexpectedToken as err:
                if self.accepted_since_error:
                    self._report(err, self.tokens[i - 1] if i else None)
                if self.reporter.exhausted:
                    return None
                i = self._recover(i)
                continue
            self.accepted_since_error = True
            self._track(tok, self.tokens[i - 1] if i else None)
            i += 1
        return self._finish()

    def _track(self, tok: Token, previous: Token | None) -> None:
        kind = tok.type
        if kind == "LPAR":
            self.for_parens.append(previous is not None and previous.type == "FOR")
        elif kind == "RPAR" and self.for_parens:
            self.for_parens.pop()
        elif kind == "LBRACE":
            self.depth += 1
        elif kind == "RBRACE":
            self.depth = max(0, self.depth - 1)
            self._drop_checkpoints_above(self.depth)
        if kind in ("SEMICOLON", "LBRACE", "RBRACE") and not self.for_parens and self._at_boundary():
            self.checkpoints[self.depth] = self._checkpoint()

    def _at_boundary(self) -> bool:
        choices = self.interactive.choices()
        return "RBRACE" in choices or "$END" in choices

    def _recover(self, i: int) -> int:
        level = max(k for k in self.checkpoints if k <= self.depth)
        open_for_parens = len(self.for_parens) - self.for_parens.index(True) if any(self.for_parens) else 0
        resume = _skip_broken_statement(self.tokens, i, self.depth, level, open_for_parens)
        if resume == i and i == self.last_error_index:
            resume = i + 1  # the checkpoint rejected this token too: drop it
        self.last_error_index = i
        self.accepted_since_error = False
        self._restore(self.checkpoints[level])
        self._drop_checkpoints_above(level)
        self.depth, self.for_parens = level, []
        return resume

    def _finish(self) -> Tree | None:
        last = self.tokens[-1] if self.tokens else None
        eof = Token.new_borrow_pos("$END", "", last) if last is not None else Token("$END", "", 0, 1, 1)
        try:
            return self.state.feed_token(eof, True)
        except UnexpectedToken as err:
            if self.accepted_since_error:
                self._report(err, last)
        self._restore(self.checkpoints[0])
        try:
            return self.state.feed_token(eof, True)
        except UnexpectedToken:
            return None

    def _report(self, err: UnexpectedToken, previous: Token | None) -> None:
        # The error state of an LALR table is shared by many contexts, so its ``expected`` set is
        # too wide; trying each terminal on a copy gives the tokens that really fit here.
        expected = self.interactive.accepts()
        span, message = _describe_syntax_error(err.token, expected, previous, self.state.value_stack, self.reporter)
        self.reporter.error(span, message)

    # Lark's LALR tree builder appends to the child list of an inlined helper tree (``_rule``,
    # ``x*``) when it reduces a left-recursive list, so a checkpoint must own those lists.
    def _checkpoint(self) -> _Checkpoint:
        return _Checkpoint(list(self.state.state_stack), [_unshare(v) for v in self.state.value_stack])

    def _restore(self, checkpoint: _Checkpoint) -> None:
        self.state.state_stack = list(checkpoint.states)
        self.state.value_stack = [_unshare(v) for v in checkpoint.values]

    def _drop_checkpoints_above(self, depth: int) -> None:
        for level in [k for k in self.checkpoints if k > depth]:
            del self.checkpoints[level]


def _unshare(value: Any) -> Any:
    if isinstance(value, Tree) and str(value.data).startswith("_"):
        return Tree(value.data, list(value.children), value.meta)
    return value


def _skip_broken_statement(tokens: list[Token], i: int, depth: int, level: int, open_for_parens: int) -> int:
    """Index to resume at: after the ``;`` ending the broken statement at ``level``, after a
    ``}`` closing a block the statement opened, or at a ``}`` closing the checkpoint's block.

    Inside a ``for (...)`` header (``open_for_parens`` > 0) the header's own ``;`` do not end the
    statement: the rest of the header and the loop body are skipped as well.
    """
    parens = open_for_parens
    j = i
    while j < len(tokens):
        kind = tokens[j].type
        if parens:
            parens += {"LPAR": 1, "RPAR": -1}.get(kind, 0)
            if kind not in ("LBRACE", "RBRACE"):
                j += 1
                continue
        if kind == "LBRACE":
            depth += 1
        elif kind == "RBRACE":
            if depth == level:
                if level > 0:
                    return j
            else:
                depth -= 1
                if depth == level:
                    return j + 1
        elif kind == "SEMICOLON" and depth == level:
            return j + 1
        j += 1
    return j


def _describe_syntax_error(
    tok: Token, expected: set[str], previous: Token | None, value_stack: list, reporter: _Reporter
) -> tuple[Span, str]:
    """A span and a human message for a parse error (instead of lark's expected-token dump)."""
    at_start = bool({"IF", "$END"} & expected)  # between statements / declarations
    if tok.type == "$END":
        where = reporter.after_token(previous)
        if "IF" in expected:  # inside a block, between statements
            return where, "expected '}' at end of file"
        for closer in ("SEMICOLON", "RPAR", "RSQB", "RBRACE"):
            if closer in expected:
                return where, f"expected {_describe_terminal(closer)} at end of file"
        return where, "unexpected end of file"
    if "SEMICOLON" in expected and previous is not None and previous.type == "RBRACE" and len(expected) <= 3:
        return reporter.after_token(previous), "expected ';' after struct definition"
    if "NAME" in expected and "INTCONSTANT" not in expected and not at_start:  # not an expression
        return reporter.at_token(tok), f"expected identifier before {_describe_token(tok)}"
    if "SEMICOLON" in expected and not at_start:
        return reporter.after_token(previous), f"expected ';' after {_construct_before(value_stack)}"
    for closer in ("RPAR", "RSQB", "COLON", "RBRACE"):
        if closer in expected and not at_start:
            return reporter.at_token(tok), f"expected {_describe_terminal(closer)} before {_describe_token(tok)}"
    if len(expected) <= 3:
        wanted = " or ".join(sorted(_describe_terminal(t) for t in expected))
        return reporter.at_token(tok), f"expected {wanted} before {_describe_token(tok)}"
    return reporter.at_token(tok), f"unexpected {_describe_token(tok)}"


_STATEMENT_KEYWORDS = {"RETURN": "return statement", "BREAK": "'break'", "CONTINUE": "'continue'", "DISCARD": "'discard'"}


def _construct_before(value_stack: list) -> str:
    """What the missing ';' should end: 'declaration', 'expression', 'return statement', ..."""
    for value in reversed(value_stack):
        kind = value.type if isinstance(value, Token) else str(value.data) if isinstance(value, Tree) else ""
        if kind in ("fully_specified_type", "declarator", "type_specifier", "struct_member"):
            return "declaration"
        if kind in _STATEMENT_KEYWORDS:
            return _STATEMENT_KEYWORDS[kind]
        if kind in ("SEMICOLON", "LBRACE", "RBRACE", "RPAR", "DO", "ELSE") or kind.startswith("_") or kind.endswith("statement"):
            break
    return "expression"


def _describe_terminal(name: str) -> str:
    if name in _TOKEN_WORDS:
        return _TOKEN_WORDS[name]
    try:
        pattern = glsl_parser().get_terminal(name).pattern
    except KeyError:
        return name.lower()
    return f"'{pattern.value}'"


def _describe_token(tok: Token) -> str:
    if tok.type in ("NAME", "TYPE_NAME", "INTCONSTANT", "FLOATCONSTANT"):
        return f"{_TOKEN_WORDS[tok.type]} '{tok.value}'"
    return f"'{tok.value}'"


# ---------------------------------------------------------------- tree -> AST
@dataclass(frozen=True)
class _Qualifier:
    kind: str  # 'storage' | 'precision' | 'interpolation' | 'invariant' | 'centroid' | 'layout'
    value: Any
    span: Span


@dataclass(frozen=True)
class _FullType:
    """``fully_specified_type``: the qualifiers as written plus the type."""

    qualifiers: tuple[_Qualifier, ...]
    type: A.TypeSpec
    span: Span


@dataclass(frozen=True)
class _ArraySpec:
    size: A.Expr | None
    span: Span


def _op_text(self, meta, children):
    return str(children[0])


def _op_token(self, meta, children):
    # The Token itself (a str subclass) so ``binary`` / ``assign`` can record where it stood.
    return children[0]


@v_args(meta=True)
class _AstBuilder(Transformer_NonRecursive):
    """Bottom-up lark tree -> glsl_ast conversion.  Diagnostics are collected in ``diagnostics``.

    The non-recursive transformer calls the same callbacks in the same (post-)order as lark's
    ``Transformer``, from an explicit stack, so tree depth costs no Python recursion.

    Example: ``uniform highp vec3 a;`` arrives as
    ``var_declaration(fully_specified_type(type_qualifier(...), type_specifier(basic_type)), declarator)``
    and leaves as ``VarDecl(Qualifiers(storage='uniform', precision='highp'),
    TypeSpec('vec3', precision='highp'), (Declarator('a'),))``.
    """

    def __init__(self, pre: PreprocessedSource):
        super().__init__()
        self.pre = pre
        self.diagnostics: list[Diagnostic] = []
        self._loose_case_labels: list[A.CaseLabel] = []

    # -- helpers
    def _span(self, meta) -> Span:
        if getattr(meta, "empty", True):
            return Span(self.pre.filename, 1, 1)
        return self.pre.span(meta.line, meta.column, meta.end_line, meta.end_column)

    def _tspan(self, tok: Token) -> Span:
        return self.pre.span(tok.line, tok.column, tok.end_line, tok.end_column)

    def _error(self, span: Span, message: str, code: str) -> None:
        self.diagnostics.append(Diagnostic("error", span, message, code))

    def _warning(self, span: Span, message: str, code: str) -> None:
        self.diagnostics.append(Diagnostic("warning", span, message, code))

    def _version_allows(self, desktop: int, es: int) -> bool:
        return self.pre.version >= (es if self.pre.es else desktop)

    def _language(self) -> str:
        return f"GLSL ES {self.pre.version / 100:.2f}" if self.pre.es else f"GLSL {self.pre.version / 100:.2f}"

    # -- top level
    def start(self, meta, children):
        for label in self._loose_case_labels:
            self._error(label.span, "'case' or 'default' label outside a switch statement", "E-syntax")
        return [d for d in children if d is not None]

    def empty_declaration(self, meta, children):
        return None

    def prototype(self, meta, children):
        return replace(children[0], span=self._span(meta))

    def function_definition(self, meta, children):
        proto, body = children
        return replace(proto, body=body, span=self._span(meta))

    def function_prototype(self, meta, children):
        full, name, *params = children
        self._only_precision(full, "a function return type")
        params = [p for p in params if p is not None]
        if len(params) == 1 and params[0].name is None and params[0].type.name == "void" and params[0].array_size is None:
            params = []  # f(void)
        return A.FunctionDecl(self._span(meta), full.type, str(name), tuple(params), None, name_span=self._tspan(name))

    def parameter(self, meta, children):
        full, name, array = children
        direction, const, precision = "in", False, None
        for q in full.qualifiers:
            if q.kind == "storage" and q.value in ("in", "out", "inout"):
                direction = q.value
            elif q.kind == "storage" and q.value == "const":
                const = True
            elif q.kind == "precision":
                precision = q.value
            else:
                self._error(q.span, f"qualifier '{_qualifier_text(q)}' is not allowed on a function parameter", "E-qualifier")
        self._check_duplicates(full.qualifiers, allow_pairs=frozenset({("const", "in")}))
        return A.Param(
            self._span(meta),
            full.type,
            str(name) if name is not None else None,
            direction=direction,
            const=const,
            precision=precision,
            array_size=array.size if array is not None else None,
            array_span=array.span if array is not None else None,
        )

    # -- declarations
    def var_declaration(self, meta, children):
        full, *declarators = children
        declarators = [d for d in declarators if d is not None]
        span = self._span(meta)
        if declarators:
            return A.VarDecl(span, self._qualifiers(full), full.type, tuple(declarators))
        if full.type.struct is not None and full.type.struct.name is not None:
            if full.qualifiers:
                self._warning(full.span, "qualifiers on a struct definition without declarators are ignored", "W-qualifier")
            return replace(full.type.struct, span=span)
        self._warning(span, "declaration does not declare anything", "W-empty-decl")
        return None

    def declarator(self, meta, children):
        name, array, init = children
        return A.Declarator(
            self._span(meta),
            str(name),
            array_size=array.size if array is not None else None,
            unsized_array=array is not None and array.size is None,
            array_span=array.span if array is not None else None,
            init=init,
        )

    def precision_declaration(self, meta, children):
        precision, type_spec = children
        return A.PrecisionDecl(self._span(meta), precision.value, type_spec)

    def qualifier_declaration(self, meta, children):
        quals, *names = children
        qualifiers = self._qualifiers(_FullType(tuple(quals), A.TypeSpec(self._span(meta), ""), self._span(meta)))
        return A.QualifierDecl(self._span(meta), qualifiers, tuple(str(n) for n in names))

    def interface_block(self, meta, children):
        """A uniform block.  ``in`` / ``out`` blocks are unsupported: one error here; the node lets
        the checker declare their names (error-typed), so their uses add no 'undeclared identifier'
        errors."""
        quals, block_name, *members, instance, array = children
        full = _FullType(tuple(quals), A.TypeSpec(self._span(meta), str(block_name)), self._span(meta))
        qualifiers = self._qualifiers(full)
        storage = qualifiers.storage or "uniform"
        span = self._span(meta)
        if storage != "uniform":
            self._error(span, f"interface blocks ('{storage} Name {{ ... }};') are not supported by smcheck",
                        "E-unsupported")
        for member in members:
            self._check_block_member(member, storage)
        return A.InterfaceBlock(span, qualifiers, str(block_name), tuple(members),
                                str(instance) if instance is not None else None,
                                array_size=array.size if array is not None else None,
                                array_span=array.span if array is not None else None)

    def block_member(self, meta, children):
        full, *declarators = children
        return A.VarDecl(self._span(meta), self._qualifiers(full), full.type, tuple(declarators))

    def _check_block_member(self, member: A.VarDecl, storage: str) -> None:
        """A member may repeat the block's own storage qualifier (luma.gl writes ``uniform float
        time;`` inside its uniform blocks) and have a layout; nothing else but a precision."""
        quals = member.qualifiers
        if quals.storage is not None and quals.storage != storage:
            self._error(quals.span, f"qualifier '{quals.storage}' is not allowed on a member of "
                                    f"a '{storage}' block", "E-qualifier")
        if quals.interpolation or quals.centroid or quals.invariant:
            self._error(quals.span, "interpolation, 'centroid' and 'invariant' are not allowed on a "
                                    "uniform block member", "E-qualifier")

    def struct_specifier(self, meta, children):
        name, *members = children
        span = self._span(meta)
        if not members:
            self._error(span, "a struct must have at least one member", "E-syntax")
        return A.StructDecl(span, str(name) if name is not None else None, tuple(members))

    def struct_member(self, meta, children):
        full, *declarators = children
        self._only_precision(full, "a struct member")
        return A.VarDecl(self._span(meta), self._qualifiers(full), full.type, tuple(declarators))

    def member_declarator(self, meta, children):
        name, array = children
        return A.Declarator(
            self._span(meta),
            str(name),
            array_size=array.size if array is not None else None,
            unsized_array=array is not None and array.size is None,
            array_span=array.span if array is not None else None,
        )

    # -- types and qualifiers
    def fully_specified_type(self, meta, children):
        quals = tuple(children[0]) if len(children) == 2 else ()
        type_spec = children[-1]
        precision = next((q.value for q in quals if q.kind == "precision"), None)
        if precision is not None:
            type_spec = replace(type_spec, precision=precision)
        return _FullType(quals, type_spec, self._span(meta))

    def type_qualifier(self, meta, children):
        return list(children)

    def storage_qualifier(self, meta, children):
        return _Qualifier("storage", str(children[0]), self._span(meta))

    def precision_qualifier(self, meta, children):
        return _Qualifier("precision", str(children[0]), self._span(meta))

    def interpolation_qualifier(self, meta, children):
        return _Qualifier("interpolation", str(children[0]), self._span(meta))

    def invariant_qualifier(self, meta, children):
        return _Qualifier("invariant", True, self._span(meta))

    def centroid_qualifier(self, meta, children):
        return _Qualifier("centroid", True, self._span(meta))

    def layout_qualifier(self, meta, children):
        return _Qualifier("layout", tuple(children), self._span(meta))

    def layout_id(self, meta, children):
        name, value = children
        return A.Layout(self._span(meta), str(name), self._int_value(value) if value is not None else None)

    def type_specifier(self, meta, children):
        base, array = children
        span = self._span(meta)
        if isinstance(base, A.StructDecl):
            spec = A.TypeSpec(span, base.name or "<anonymous>", struct=base)
        else:
            spec = A.TypeSpec(span, str(base))
        if array is None:
            return spec
        if not self._version_allows(120, 300):
            self._error(array.span, f"array types written on the type ('{spec.name}[...]') require GLSL 1.20 or GLSL ES 3.00 (this is {self._language()})", "E-version")
        return replace(spec, array_size=array.size, unsized_array=array.size is None, array_span=array.span)

    def array_spec(self, meta, children):
        return _ArraySpec(children[0], self._span(meta))

    basic_type = _op_text

    def _qualifiers(self, full: _FullType) -> A.Qualifiers:
        """Fold the written qualifier list into one :class:`Qualifiers`, reporting duplicates."""
        self._check_duplicates(full.qualifiers)
        found: dict[str, Any] = {}
        layouts: list[A.Layout] = []
        for q in full.qualifiers:
            if q.kind == "layout":
                layouts.extend(q.value)
            else:
                found.setdefault(q.kind, q.value)
        span = full.qualifiers[0].span.merge(full.qualifiers[-1].span) if full.qualifiers else full.type.span
        return A.Qualifiers(
            span,
            storage=found.get("storage"),
            precision=found.get("precision"),
            interpolation=found.get("interpolation"),
            centroid=bool(found.get("centroid")),
            invariant=bool(found.get("invariant")),
            layout=tuple(layouts),
        )

    def _check_duplicates(self, quals: Iterable[_Qualifier], allow_pairs: frozenset[tuple[str, str]] = frozenset()) -> None:
        seen: dict[str, _Qualifier] = {}
        for q in quals:
            if q.kind == "layout":
                continue
            first = seen.get(q.kind)
            if first is None:
                seen[q.kind] = q
            elif (first.value, q.value) not in allow_pairs:
                what = "qualifier" if first.value == q.value else f"{q.kind} qualifiers"
                self._error(q.span, f"conflicting {what}: '{_qualifier_text(first)}' and '{_qualifier_text(q)}'", "E-qualifier")

    def _only_precision(self, full: _FullType, where: str) -> None:
        for q in full.qualifiers:
            if q.kind != "precision":
                self._error(q.span, f"qualifier '{_qualifier_text(q)}' is not allowed on {where}", "E-qualifier")

    # -- statements
    def compound_statement(self, meta, children):
        return A.Block(self._span(meta), tuple(children))

    def declaration_statement(self, meta, children):
        decl = children[0]
        span = self._span(meta)
        if isinstance(decl, A.VarDecl) and decl.qualifiers.storage not in (None, "const"):
            self._error(decl.qualifiers.span, f"'{decl.qualifiers.storage}' variables must be declared at global scope", "E-qualifier")
        elif isinstance(decl, A.QualifierDecl):
            self._error(span, "qualifier-only declarations are only allowed at global scope", "E-qualifier")
        elif isinstance(decl, A.InterfaceBlock) and (decl.qualifiers.storage or "uniform") == "uniform":
            self._error(span, "uniform blocks must be declared at global scope", "E-qualifier")
            decl = None
        if decl is None:
            return A.ExprStmt(span, None)
        return A.DeclStmt(span, decl)

    def expression_statement(self, meta, children):
        return A.ExprStmt(self._span(meta), children[0])

    def if_statement(self, meta, children):
        cond, then, otherwise = children
        return A.If(self._span(meta), cond, then, otherwise)

    def while_statement(self, meta, children):
        return A.While(self._span(meta), *children)

    def do_while_statement(self, meta, children):
        return A.DoWhile(self._span(meta), *children)

    def for_statement(self, meta, children):
        init, cond, step, body = children
        if isinstance(init, A.ExprStmt) and init.expr is None:
            init = None
        return A.For(self._span(meta), init, cond, step, body)

    def break_statement(self, meta, children):
        return A.Break(self._span(meta))

    def continue_statement(self, meta, children):
        return A.Continue(self._span(meta))

    def discard_statement(self, meta, children):
        return A.Discard(self._span(meta))

    def return_statement(self, meta, children):
        return A.Return(self._span(meta), children[0])

    # Labels are built before their switch (bottom-up), so they wait in ``_loose_case_labels``;
    # the switch claims the ones inside it, and a label nested deeper than its body is an error.
    def switch_statement(self, meta, children):
        selector, block = children
        span = self._span(meta)
        if not self._version_allows(130, 300):
            self._error(span, f"'switch' statements require GLSL 1.30 or GLSL ES 3.00 (this is {self._language()})",
                        "E-version")
        direct = {id(s) for s in block.stmts if isinstance(s, A.CaseLabel)}
        mine = [c for c in self._loose_case_labels if _inside(c.span, span)]
        for label in mine:
            if id(label) not in direct:
                self._error(label.span, "'case' and 'default' labels must be directly inside the switch body, "
                                        "not nested in another statement", "E-syntax")
        self._loose_case_labels = [c for c in self._loose_case_labels if not _inside(c.span, span)]
        return A.Switch(span, selector, block.stmts)

    def case_label(self, meta, children):
        label = A.CaseLabel(self._span(meta), children[0] if children else None)
        self._loose_case_labels.append(label)
        return label

    # -- expressions
    def sequence(self, meta, children):
        left, right = children
        items = left.items if isinstance(left, A.Sequence) else (left,)
        return A.Sequence(self._span(meta), items + (right,))

    def assign(self, meta, children):
        target, op, value = children
        return A.Assign(self._span(meta), str(op), target, value, op_span=self._tspan(op))

    def ternary(self, meta, children):
        return A.Ternary(self._span(meta), *children)

    def binary(self, meta, children):
        left, op, right = children
        return A.Binary(self._span(meta), str(op), left, right, op_span=self._tspan(op))

    def prefix(self, meta, children):
        op, operand = children
        return A.Unary(self._span(meta), str(op), operand)

    def unary(self, meta, children):
        op, operand = children
        return A.Unary(self._span(meta), str(op), operand)

    def postfix(self, meta, children):
        operand, op = children
        return A.Postfix(self._span(meta), str(op), operand)

    def index(self, meta, children):
        return A.Index(self._span(meta), *children)

    def field(self, meta, children):
        base, name = children
        return A.Field(self._span(meta), base, str(name), name_span=self._tspan(name))

    def method(self, meta, children):
        """``a.length()``: a Field whose name ends in ``()``; the checker folds it to the array size."""
        base, name = children
        return A.Field(self._span(meta), base, f"{name}()", name_span=self._tspan(name))

    def call(self, meta, children):
        callee, *args = children
        args = tuple(a for a in args if a is not None)
        span = self._span(meta)
        if isinstance(callee, A.TypeSpec):
            if callee.struct is not None:
                self._error(callee.span, "a struct definition cannot be used as a constructor", "E-syntax")
            return A.Call(span, callee.name, args, constructor=callee)
        return A.Call(span, str(callee), args)

    def function_name(self, meta, children):
        return children[0]

    def name(self, meta, children):
        return A.Name(self._span(meta), str(children[0]))

    def int_literal(self, meta, children):
        return A.IntLit(self._span(meta), self._int_value(children[0]), unsigned=str(children[0])[-1] in "uU")

    def float_literal(self, meta, children):
        tok = children[0]
        text = str(tok)
        if text[-1] in "fF" and not self._version_allows(120, 300):
            self._error(self._tspan(tok), f"the 'f' suffix on floating-point constants requires GLSL 1.20 or GLSL ES 3.00 (this is {self._language()})", "E-version")
        return A.FloatLit(self._span(meta), float(text.rstrip("fF")), text)

    def true_literal(self, meta, children):
        return A.BoolLit(self._span(meta), True)

    def false_literal(self, meta, children):
        return A.BoolLit(self._span(meta), False)

    assign_op = equality_op = relational_op = shift_op = additive_op = multiplicative_op = unary_op = _op_token

    def _int_value(self, tok: Token) -> int:
        text = str(tok)
        span = self._tspan(tok)
        if text[-1] in "uU":
            text = text[:-1]
            if not self._version_allows(130, 300):
                self._error(span, f"unsigned integer constants ('u' suffix) require GLSL 1.30 or GLSL ES 3.00 (this is {self._language()})", "E-version")
        if text[:2] in ("0x", "0X"):
            value = int(text[2:], 16)
        elif len(text) > 1 and text[0] == "0":
            if any(c in "89" for c in text):
                self._error(span, f"invalid digit in octal constant '{tok}'", "E-literal")
                return 0
            value = int(text, 8)
        else:
            value = int(text)
        if value >= 2**32:
            self._error(span, f"integer constant '{tok}' is too large (more than 32 bits)", "E-literal")
        return value


def _inside(inner: Span, outer: Span) -> bool:
    return (outer.line, outer.column) <= (inner.line, inner.column) and inner.end() <= outer.end()


def _qualifier_text(q: _Qualifier) -> str:
    if q.kind in ("invariant", "centroid"):
        return q.kind
    if q.kind == "layout":
        return "layout"
    return str(q.value)
