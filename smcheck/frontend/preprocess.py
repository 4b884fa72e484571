"""Stage 1: the GLSL preprocessor.

Turns source text into :class:`PreprocessedSource`: directives removed (each directive line becomes
an empty line), macros expanded, conditional blocks resolved, plus a map from every output
position back to the original file, line and column (through ``#line`` and macro expansion), so
every later diagnostic points at what the user wrote.

    >>> from smcheck.diagnostics import DiagnosticSink
    >>> pre = preprocess("#version 120\\n#define K 2.0\\nfloat x = K * y;\\n", "a.frag", {}, DiagnosticSink())
    >>> pre.text.splitlines()
    ['', '', 'float x = 2.0 * y;']
    >>> pre.locate(3, 17)       # 'y' moved two columns right; it still maps to where it was written
    ('a.frag', 3, 15)
    >>> pre.locate(3, 12)       # inside the expansion: the macro use site
    ('a.frag', 3, 11)

Design (see docs/preprocessor.md): output line *i* always comes from physical input line *i*.
Lines without comments, directives or macro names are copied verbatim (the fast path); other
lines are tokenised and re-emitted token by token at their original columns where possible.
Each output line carries a short tuple of column anchors for the places where that was not
possible (after and inside a macro expansion).
"""

from __future__ import annotations

import operator
import re
from dataclasses import dataclass, field
from typing import Callable

from smcheck.diagnostics import DiagnosticSink, Span

SUPPORTED_VERSIONS = (100, 110, 120, 130, 330)
DEFAULT_VERSION = 110
_PROFILES = {100: ("es",), 330: ("core", "compatibility")}  # profile words each version accepts
EXTENSION_BEHAVIOURS = ("require", "enable", "warn", "disable")
#: The extensions smcheck implements, by language (GLSL §3.3: each one an implementation supports
#: is a predefined macro with the value 1, whether or not the shader enables it).
SUPPORTED_EXTENSIONS = {
    "desktop": ("GL_ARB_shader_texture_lod", "GL_ARB_explicit_attrib_location"),
    "es": ("GL_OES_standard_derivatives", "GL_EXT_shader_texture_lod", "GL_OES_texture_3D"),
}


def predefined_macros(version: int, es: bool) -> dict[str, str]:
    """The macros every shader of this language sees before its first line (§3.3).

        >>> predefined_macros(100, True)["GL_OES_standard_derivatives"]
        '1'
    """
    macros = {"__VERSION__": str(version)}
    if es:
        macros["GL_ES"] = "1"
    macros.update((name, "1") for name in SUPPORTED_EXTENSIONS["es" if es else "desktop"])
    return macros


#: the predefined names with ``__``: redefining one stays an error in every version
PREDEFINED_NAMES = frozenset({"__LINE__", "__FILE__", "__VERSION__"})

# An expansion that produces more tokens than this (for one line or directive) is cut off: the only
# way to get there is exponential macro nesting, and we must not hang on it.
EXPANSION_TOKEN_LIMIT = 200_000


# --------------------------------------------------------------------------- output
@dataclass
class PreprocessedSource:
    """The preprocessor's output.

    ``text`` has exactly one output line per input line.  ``locate(line, col)`` maps a 1-based
    position in ``text`` to the original position; a token produced by a macro expansion maps to
    the macro *use* site.  ``sources`` holds the original text by file label (for caret excerpts;
    after ``#line`` a label's text is rearranged so that its reported line numbers index it).
    """

    text: str
    filename: str
    version: int = DEFAULT_VERSION
    es: bool = False
    version_span: Span | None = None
    extensions: list[tuple[str, str, Span]] = field(default_factory=list)  # (name, behaviour, span)
    pragmas: list[tuple[str, Span]] = field(default_factory=list)
    defines: dict[str, str] = field(default_factory=dict)  # object-like macros in force at the end
    sources: dict[str, str] = field(default_factory=dict)
    # line_map[i] = (file label, reported line, anchors) for output line i+1.  Each anchor is
    # (output column, original column, use-site end column): from that output column on, columns
    # map with offset ``original - output`` when the end column is 0 (plain text), or all to the
    # original column when it is not (a macro expansion whose use site ends there).
    line_map: list[tuple[str, int, tuple[tuple[int, int, int], ...]]] = field(default_factory=list)

    def locate(self, line: int, column: int) -> tuple[str, int, int]:
        """Original (file, line, column) of output position (line, column), both 1-based."""
        file, orig_line, anchor = self._anchor(line, column)
        if anchor is None:
            return (file, orig_line, column)
        out_col, src_col, use_end = anchor
        return (file, orig_line, src_col if use_end else src_col + column - out_col)

    def span(self, line: int, column: int, end_line: int | None = None, end_column: int | None = None) -> Span:
        """The original :class:`Span` of an output range (end exclusive).

        An end inside a macro expansion maps to the end of the macro use, so a span that covers an
        expansion covers the whole use site.
        """
        file, l, c = self.locate(line, column)
        if end_line is None or end_column is None:
            return Span(file, l, c)
        ef, el, ec = self._locate_end(end_line, end_column)
        return Span(file, l, c, el, ec) if ef == file else Span(file, l, c)

    def _locate_end(self, line: int, end_column: int) -> tuple[str, int, int]:
        if end_column <= 1:
            return self.locate(line, end_column)
        file, orig_line, anchor = self._anchor(line, end_column - 1)
        if anchor is None:
            return (file, orig_line, end_column)
        out_col, src_col, use_end = anchor
        return (file, orig_line, use_end if use_end else src_col + end_column - out_col)

    def _anchor(self, line: int, column: int) -> tuple[str, int, tuple[int, int, int] | None]:
        if not self.line_map:
            return (self.filename, line, None)
        if line > len(self.line_map):  # e.g. end of input: continue the last line's numbering
            file, last_line, _ = self.line_map[-1]
            return (file, last_line + line - len(self.line_map), None)
        if line < 1:
            return (self.filename, line, None)
        file, orig_line, anchors = self.line_map[line - 1]
        found = None
        for anchor in anchors:
            if anchor[0] > column:
                break
            found = anchor
        return (file, orig_line, found)


# --------------------------------------------------------------------------- tokens
_TOKEN_RE = re.compile(
    r"""(?P<ws>[ \t\f\v]+)
      | (?P<line_comment>//)
      | (?P<block_comment>/\*)
      | (?P<id>[A-Za-z_]\w*)
      | (?P<num>\.?\d(?:[eE][+-]|[\w.])*)
      | (?P<punct><<=|>>=|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||\^\^|\+=|-=|\*=|/=|%=|&=|\|=|\^=|\#\#|[^\s\w])
    """,
    re.X | re.ASCII,
)
_IDENT_RE = re.compile(r"\b[A-Za-z_]\w*", re.ASCII)
_INT_RE = re.compile(r"(0[xX][0-9a-fA-F]+|0[0-7]*|[1-9][0-9]*)[uU]?", re.ASCII)
# First two characters of every multi-character punctuator (and of comments): two punctuation
# tokens from different origins may only touch if their junction is not one of these.
_PUNCT_JOINS = frozenset(
    "<< >> ++ -- <= >= == != && || ^^ += -= *= /= %= &= |= ^= ## // /*".split()
)

_Site = tuple[int, int, int]  # (physical line index, column, end column) of a macro use


class _Tok:
    """One preprocessing token.

    ``line`` is the 0-based physical line (-1 for text that is not in the file, such as ``-D``
    defines), ``col`` the 1-based column, ``space`` whether white space preceded it, ``hide`` the
    macros that must not expand it again, ``site`` the outermost macro use it came from (or None).
    """

    __slots__ = ("text", "kind", "line", "col", "space", "hide", "site")

    def __init__(self, text: str, kind: str, line: int, col: int, space: bool,
                 hide: frozenset = frozenset(), site: _Site | None = None):
        self.text, self.kind, self.line, self.col, self.space = text, kind, line, col, space
        self.hide, self.site = hide, site

    def derived(self, space: bool, hide: frozenset, site: _Site) -> "_Tok":
        return _Tok(self.text, self.kind, self.line, self.col, space, self.hide | hide if self.hide else hide, site)

    def __repr__(self) -> str:  # pragma: no cover - debugging aid
        return f"_Tok({self.text!r}, {self.line}:{self.col})"


def _join_tokens(tokens: list[_Tok]) -> str:
    return "".join((" " if t.space and i else "") + t.text for i, t in enumerate(tokens))


def _would_merge(left_kind: str, left_text: str, right: _Tok) -> bool:
    """Whether two tokens from different origins would lex as one if written adjacently."""
    if left_kind != "punct":
        return right.kind != "punct" or (left_kind == "num" and right.text[0] == ".")
    if right.kind == "punct":
        return left_text[-1] + right.text[0] in _PUNCT_JOINS
    return left_text == "." and right.kind == "num"


@dataclass
class _Macro:
    name: str
    params: tuple[str, ...] | None  # None: object-like
    body: tuple[tuple[_Tok, int], ...]  # (token, parameter index or -1)
    dynamic: bool = False  # __LINE__ / __FILE__: value computed at the use site

    def same_definition(self, other: "_Macro") -> bool:
        def shape(m: _Macro) -> list[tuple[str, bool]]:
            return [(t.text, t.space and i > 0) for i, (t, _) in enumerate(m.body)]

        return self.params == other.params and shape(self) == shape(other)

    def body_text(self) -> str:
        return _join_tokens([t for t, _ in self.body])


class _TokenStream:
    """Tokens to expand, front first; ``refill`` pulls the next source line when allowed."""

    __slots__ = ("stack", "refill")

    def __init__(self, tokens: list[_Tok], refill: Callable[["_TokenStream"], bool] | None = None):
        self.stack = tokens[::-1]
        self.refill = refill

    def pop(self, refill: bool = False) -> _Tok | None:
        while not self.stack:
            if not refill or self.refill is None or not self.refill(self):
                return None
        return self.stack.pop()

    def peek(self, refill: bool = False) -> _Tok | None:
        tok = self.pop(refill)
        if tok is not None:
            self.stack.append(tok)
        return tok

    def push_front(self, tokens: list[_Tok]) -> None:
        self.stack.extend(reversed(tokens))


# --------------------------------------------------------------------------- emitter
class _Emitter:
    """Builds output lines, placing each token at its original column where it fits.

    Plain tokens go to their original column unless an expansion earlier on the line pushed them
    right; macro tokens start at the use site's column and follow each other.  An anchor is
    recorded wherever the column mapping changes.
    """

    def __init__(self, n_lines: int):
        self.lines = [""] * n_lines
        self.anchors: list[tuple[tuple[int, int, int], ...]] = [()] * n_lines
        self._idx = -1
        self._parts: list[str] = []
        self._anchors: list[tuple[int, int, int]] = []
        self._len = 0
        self._last_kind, self._last_text = "", ""  # the last token written
        self._last_macro = False

    def verbatim(self, idx: int, line: str) -> None:
        self.flush()
        self.lines[idx] = line

    def place(self, tok: _Tok) -> None:
        site = tok.site
        line_idx = site[0] if site else tok.line
        if line_idx > self._idx:
            self.flush()
            self._idx = line_idx
        if site is None:
            self._place_plain(tok)
        else:
            self._place_macro(tok, site)

    def _place_plain(self, tok: _Tok) -> None:
        sep = self._len > 0 and (tok.space or (self._last_macro and _would_merge(self._last_kind, self._last_text, tok)))
        out = max(tok.col, self._len + 1 + sep)
        last = self._anchors[-1] if self._anchors else None
        shift_now = 0 if last is None or last[2] else last[0] - last[1]
        if (last is not None and last[2]) or out - tok.col != shift_now:
            self._anchors.append((out, tok.col, 0))
        self._write(out, tok)
        self._last_macro = False

    def _place_macro(self, tok: _Tok, site: _Site) -> None:
        sep = self._len > 0 and (tok.space or _would_merge(self._last_kind, self._last_text, tok))
        last = self._anchors[-1] if self._anchors else None
        if last is not None and last[2] and last[1:] == site[1:]:
            out = self._len + 1 + sep  # continuing the same expansion
        else:
            out = max(site[1], self._len + 1 + sep)
            self._anchors.append((out, site[1], site[2]))
        self._write(out, tok)
        self._last_macro = True

    def _write(self, out_col: int, tok: _Tok) -> None:
        if out_col - 1 > self._len:
            self._parts.append(" " * (out_col - 1 - self._len))
        self._parts.append(tok.text)
        self._len = out_col - 1 + len(tok.text)
        self._last_kind, self._last_text = tok.kind, tok.text

    def flush(self) -> None:
        if self._idx >= 0 and self._parts:
            self.lines[self._idx] = "".join(self._parts)
            self.anchors[self._idx] = tuple(self._anchors)
        self._idx = -1
        self._parts, self._anchors = [], []
        self._len, self._last_kind, self._last_text, self._last_macro = 0, "", "", False


# --------------------------------------------------------------------------- conditionals
@dataclass
class _Conditional:
    parent_active: bool
    active: bool  # this branch is being emitted (implies parent_active)
    taken: bool  # some branch of this #if has been (or must not be) taken
    else_seen: bool
    span: Span | None


class _ExprError(Exception):
    def __init__(self, tok: _Tok | None, message: str):
        super().__init__(message)
        self.tok, self.message = tok, message


_BINARY_PRECEDENCE = {
    "||": 1, "&&": 2, "|": 3, "^": 4, "&": 5, "==": 6, "!=": 6,
    "<": 7, ">": 7, "<=": 7, ">=": 7, "<<": 8, ">>": 8, "+": 9, "-": 9, "*": 10, "/": 10, "%": 10,
}


_BINARY_OPERATORS: dict[str, Callable[[int, int], int]] = {
    "+": operator.add, "-": operator.sub, "*": operator.mul, "<": operator.lt, ">": operator.gt,
    "<=": operator.le, ">=": operator.ge, "==": operator.eq, "!=": operator.ne, "&": operator.and_,
    "^": operator.xor, "|": operator.or_, "&&": lambda a, b: bool(a) and bool(b), "||": lambda a, b: bool(a) or bool(b),
}


def _wrap32(value: int) -> int:
    return ((value + 0x80000000) & 0xFFFFFFFF) - 0x80000000


def _c_div(a: int, b: int) -> int:
    quotient = abs(a) // abs(b)
    return quotient if (a < 0) == (b < 0) else -quotient


# --------------------------------------------------------------------------- the preprocessor
class _Preprocessor:
    """One run over one source: reads physical lines in order, keeps the macro table, the
    conditional stack and the ``#line`` state, and feeds tokens to the :class:`_Emitter`."""

    def __init__(self, text: str, filename: str, defines: dict[str, str], sink: DiagnosticSink):
        # A byte-order mark is invisible in editors, so columns are counted without it.
        self.text = text.removeprefix("\ufeff").replace("\r\n", "\n").replace("\r", "\n")
        self.filename = filename
        self.user_defines = defines
        self.sink = sink
        self.lines = self.text.split("\n")
        self.n = len(self.lines)
        self.i = 0  # next physical line to read
        self.emitter = _Emitter(self.n)
        self.line_info: list[tuple[str, int]] = [(filename, k + 1) for k in range(self.n)]
        self.label = filename
        self.source_string = 0
        self.delta = 1  # reported line = physical index + delta
        self.line_directive_used = False
        self.in_comment = False
        self.comment_start: Span | None = None
        self.macros: dict[str, _Macro] = {
            "__LINE__": _Macro("__LINE__", None, (), dynamic=True),
            "__FILE__": _Macro("__FILE__", None, (), dynamic=True),
        }
        self.conditionals: list[_Conditional] = []
        self.active = True
        self.content_seen = False  # anything but comments / white space / #version so far
        self.version = DEFAULT_VERSION
        self.es = False
        self.version_span: Span | None = None
        self.extensions: list[tuple[str, str, Span]] = []
        self.pragmas: list[tuple[str, Span]] = []
        self.synthetic_context = ""  # message prefix for diagnostics about -D defines
        self.budget = EXPANSION_TOKEN_LIMIT

    # ------------------------------------------------------------------ driver
    def run(self) -> PreprocessedSource:
        while self.i < self.n:
            line = self.lines[self.i]
            if not self.in_comment and self._is_simple(line):
                self._simple_line(line)
            else:
                self._complex_line()
        self.emitter.flush()
        self._finish()
        return self._result()

    @staticmethod
    def _is_simple(line: str) -> bool:
        """No comment, continuation or directive: the line can be handled without tokenising."""
        if "/" in line and ("//" in line or "/*" in line):
            return False
        return not line.endswith("\\") and not line.lstrip().startswith("#")

    def _simple_line(self, line: str) -> None:
        idx = self._take_line()
        if not self.active or not line.strip():
            return
        self._begin_content()
        if self.macros.keys().isdisjoint(_IDENT_RE.findall(line)):
            self.emitter.verbatim(idx, line)
            return
        self._expand_text(self._lex(line, idx, None))

    def _complex_line(self) -> None:
        started_in_comment = self.in_comment
        tokens = self._read_logical_line()
        if not started_in_comment and tokens and tokens[0].text == "#":
            while self.in_comment and self.i < self.n:  # a block comment continues the directive
                tokens += self._read_logical_line()
            self._directive(tokens)
        elif tokens and self.active:
            self._begin_content()
            self._expand_text(tokens)

    def _take_line(self) -> int:
        idx = self.i
        self.line_info[idx] = (self.label, idx + self.delta)
        self.i += 1
        return idx

    def _read_logical_line(self) -> list[_Tok]:
        """Lex the next physical line, joined with its continuation lines (trailing backslash)."""
        first = self._take_line()
        line = self.lines[first]
        if not line.endswith("\\"):
            return self._lex(line, first, None)
        parts, segments, offset = [], [], 0
        while line.endswith("\\") and self.i < self.n:
            parts.append(line[:-1])
            segments.append((offset, self.i - 1))
            offset += len(line) - 1
            line = self.lines[self._take_line()]
        if line.endswith("\\"):  # backslash on the very last line: nothing to continue to
            line = line[:-1]
        parts.append(line)
        segments.append((offset, self.i - 1))
        return self._lex("".join(parts), first, segments)

    def _lex(self, text: str, idx: int, segments: list[tuple[int, int]] | None) -> list[_Tok]:
        """Tokens of one logical line; comments become white space (and may span lines)."""
        tokens: list[_Tok] = []
        pos, end, space = 0, len(text), False
        if self.in_comment:
            close = text.find("*/")
            if close < 0:
                return tokens
            self.in_comment, pos, space = False, close + 2, True
        match = _TOKEN_RE.match
        while pos < end:
            m = match(text, pos)
            if m is None:  # a line break inside a -D value: white space
                space, pos = True, pos + 1
                continue
            kind = m.lastgroup
            if kind == "ws":
                space, pos = True, m.end()
                continue
            if kind == "line_comment":
                break
            line, col = (idx, pos + 1) if segments is None else self._segment_position(segments, pos)
            if kind == "block_comment":
                close = text.find("*/", pos + 2)
                if close < 0:
                    if line < 0:  # a -D value cannot open a comment that runs on into the file
                        break
                    self.in_comment = True
                    label, reported = self.line_info[line]
                    self.comment_start = Span(label, reported, col, reported, col + 2)
                    break
                space, pos = True, close + 2
                continue
            tokens.append(_Tok(m.group(), kind, line, col, space))
            space, pos = False, m.end()
        return tokens

    @staticmethod
    def _segment_position(segments: list[tuple[int, int]], pos: int) -> tuple[int, int]:
        start, line = segments[0]
        for seg_start, seg_line in segments:
            if seg_start > pos:
                break
            start, line = seg_start, seg_line
        return line, pos - start + 1

    def _refill(self, stream: _TokenStream) -> bool:
        """Pull the next text line into ``stream`` (for macro arguments spanning lines)."""
        while self.i < self.n:
            saved = (self.i, self.in_comment, self.comment_start)
            tokens = self._read_logical_line()
            if not saved[1] and tokens and tokens[0].text == "#":
                self.i, self.in_comment, self.comment_start = saved
                return False  # a directive ends the search for arguments
            if tokens:
                stream.push_front(tokens)
                return True
        return False

    def _begin_content(self) -> None:
        """First thing after (a possible) #version: predefined and -D macros take effect."""
        if self.content_seen:
            return
        self.content_seen = True
        for name, value in predefined_macros(self.version, self.es).items():
            self._define_builtin(name, value)
        for name, value in self.user_defines.items():
            self._define_from_command_line(name, value)

    def _define_builtin(self, name: str, value: str) -> None:
        body = tuple((t, -1) for t in self._lex_synthetic(value))
        self.macros[name] = _Macro(name, None, body)

    def _lex_synthetic(self, text: str) -> list[_Tok]:
        saved = self.in_comment
        self.in_comment = False
        tokens = self._lex(text, -1, None)
        self.in_comment = saved
        return tokens

    def _define_from_command_line(self, name: str, value: str) -> None:
        self.synthetic_context = f"-D {name}={value}: "
        tokens = self._lex_synthetic(f"{name} {value}")
        if tokens and tokens[0].kind == "id":
            if tokens[0].text.startswith("GL_"):  # -D may pick an extension path; #define may not
                self.macros.pop(tokens[0].text, None)
            self._define_macro(tokens[0], tokens, command_line=True)
        else:
            self.sink.error(None, f"{self.synthetic_context}expected a macro name", code="E-pp-define")
        self.synthetic_context = ""

    # ------------------------------------------------------------------ diagnostics
    def _span(self, tok: _Tok | None) -> Span | None:
        if tok is None:
            return None
        if tok.site is not None:
            line, col, end = tok.site
        elif tok.line < 0:
            return None
        else:
            line, col, end = tok.line, tok.col, tok.col + len(tok.text)
        label, reported = self.line_info[line]
        return Span(label, reported, col, reported, end)

    def _after(self, tok: _Tok) -> Span | None:
        """The position just after ``tok`` (for 'expected ... at end of directive')."""
        span = self._span(tok)
        if span is None:
            return None
        column = span.end()[1]
        return Span(span.file, span.line, column)

    def _directive_span(self, hash_tok: _Tok, last: _Tok) -> Span:
        start, end = self._span(hash_tok), self._span(last)
        return Span(start.file, start.line, start.column, end.line, end.end()[1])

    def _error(self, where: _Tok | Span | None, message: str, code: str = "E-pp") -> None:
        span = where if isinstance(where, Span) or where is None else self._span(where)
        prefix = self.synthetic_context if span is None else ""
        self.sink.error(span, prefix + message, code=code)

    def _warning(self, where: _Tok, message: str, code: str = "W-pp") -> None:
        self.sink.warning(self._span(where), message, code=code)

    # ------------------------------------------------------------------ macro expansion
    def _expand_text(self, tokens: list[_Tok]) -> None:
        self.budget = EXPANSION_TOKEN_LIMIT
        self._expand(_TokenStream(tokens, self._refill), self.emitter.place)

    def _expand_list(self, tokens: list[_Tok]) -> list[_Tok]:
        out: list[_Tok] = []
        self._expand(_TokenStream(tokens), out.append)
        return out

    def _expand(self, stream: _TokenStream, emit: Callable[[_Tok], None]) -> None:
        macros = self.macros
        while True:
            tok = stream.pop()
            if tok is None:
                return
            if tok.kind == "id":
                macro = macros.get(tok.text)
                if macro is not None and tok.text not in tok.hide and self._expand_use(tok, macro, stream):
                    continue
            emit(tok)

    def _expand_use(self, name: _Tok, macro: _Macro, stream: _TokenStream) -> bool:
        """Replace the use of ``macro`` at ``name`` by its expansion, pushed back onto ``stream``.

        False when ``name`` is not a use after all (a function-like macro without arguments).
        """
        close = None
        args: list[list[_Tok]] = []
        if macro.params is not None:
            following = stream.peek(refill=True)
            if following is None or following.text != "(":
                return False
            stream.pop()
            collected = self._collect_arguments(name, stream)
            if collected is None:
                return True
            args, close = collected
            if not self._check_argument_count(name, macro, args):
                return True
        site = name.site or self._use_site(name, close)
        if macro.dynamic:
            stream.push_front([_Tok(self._dynamic_value(macro.name, site), "num", name.line, name.col,
                                    name.space, name.hide, site)])
            return True
        if self.budget < 0:
            return True  # already reported
        expanded_args = [self._expand_list(arg) for arg in args]
        expansion = self._substitute(macro, expanded_args, name, site)
        self.budget -= len(expansion)
        if self.budget < 0:
            self._error(name, "macro expansion is too large (runaway macro nesting?)", "E-pp-expansion")
            return True
        stream.push_front(expansion)
        return True

    def _collect_arguments(self, name: _Tok, stream: _TokenStream) -> tuple[list[list[_Tok]], _Tok] | None:
        args: list[list[_Tok]] = [[]]
        depth = 0
        while True:
            tok = stream.pop(refill=True)
            if tok is None:
                self._error(name, f"unterminated argument list invoking macro '{name.text}'", "E-pp-macro-args")
                return None
            if tok.text == "(":
                depth += 1
            elif tok.text == ")":
                if depth == 0:
                    return args, tok
                depth -= 1
            elif tok.text == "," and depth == 0:
                args.append([])
                continue
            args[-1].append(tok)

    def _check_argument_count(self, name: _Tok, macro: _Macro, args: list[list[_Tok]]) -> bool:
        assert macro.params is not None
        if not macro.params and args == [[]]:
            args.clear()
            return True
        if len(args) == len(macro.params):
            return True
        self._error(name, f"macro '{macro.name}' expects {len(macro.params)} argument"
                    f"{'' if len(macro.params) == 1 else 's'}, got {len(args)}", "E-pp-macro-args")
        return False

    @staticmethod
    def _use_site(name: _Tok, close: _Tok | None) -> _Site:
        if close is not None and close.line == name.line and close.site is None:
            return (name.line, name.col, close.col + 1)
        return (name.line, name.col, name.col + len(name.text))

    def _dynamic_value(self, name: str, site: _Site) -> str:
        if name == "__LINE__":
            return str(self.line_info[site[0]][1]) if site[0] >= 0 else "0"
        return str(self.source_string)

    @staticmethod
    def _substitute(macro: _Macro, args: list[list[_Tok]], name: _Tok, site: _Site) -> list[_Tok]:
        hide = name.hide | {macro.name}
        out: list[_Tok] = []
        for tok, param in macro.body:
            space = name.space if not out else tok.space
            if param < 0:
                out.append(tok.derived(space, hide, site))
                continue
            for k, arg_tok in enumerate(args[param]):
                out.append(arg_tok.derived(space if k == 0 else arg_tok.space, hide, site))
        return out

    # ------------------------------------------------------------------ directives
    def _directive(self, tokens: list[_Tok]) -> None:
        hash_tok = tokens[0]
        if len(tokens) == 1:
            return  # the null directive
        name_tok, args = tokens[1], tokens[2:]
        name = name_tok.text
        handler = self._CONDITIONAL_DIRECTIVES.get(name)
        if handler is not None:
            self._begin_content()
            handler(self, hash_tok, name_tok, args)
            return
        if not self.active:
            return
        if name == "version":
            self._version(hash_tok, name_tok, args)
            return
        self._begin_content()
        handler = self._DIRECTIVES.get(name)
        if handler is None:
            self._error(name_tok, f"unknown preprocessor directive '#{name}'", "E-pp-directive")
        else:
            handler(self, hash_tok, name_tok, args)

    def _extra_tokens(self, directive: str, extra: list[_Tok]) -> None:
        if extra:
            self._error(extra[0], f"unexpected '{extra[0].text}' after #{directive}", "E-pp-extra")

    def _version(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        if self.version_span is not None:
            self._error(hash_tok, f"duplicate #version (the first is at line {self.version_span.line})", "E-pp-version")
            return
        if self.content_seen:
            self._error(hash_tok, "#version must come before anything else (only comments and white space "
                                  "may precede it)", "E-pp-version")
            return
        self.version_span = self._directive_span(hash_tok, args[-1] if args else name_tok)
        self._set_version(name_tok, args)
        self._begin_content()

    def _set_version(self, name_tok: _Tok, args: list[_Tok]) -> None:
        if not args or args[0].kind != "num" or not args[0].text.isdigit():
            where = args[0] if args else self._after(name_tok)
            self._error(where, "expected a version number after #version", "E-pp-version")
            return
        number_tok, profile = args[0], args[1] if len(args) > 1 else None
        self._extra_tokens("version", args[2:])
        number = int(number_tok.text)
        supported = ", ".join(map(str, SUPPORTED_VERSIONS))
        if number not in SUPPORTED_VERSIONS:
            self._error(number_tok, f"unsupported GLSL version {number} (supported: {supported})", "E-pp-version")
            self.es = profile is not None and profile.text == "es"
            self.version = 100 if self.es else DEFAULT_VERSION
            return
        self.version, self.es = number, number == 100
        if profile is None:
            return
        allowed = _PROFILES.get(number)
        if allowed is None:
            self._error(profile, f"#version {number} takes no profile (profiles start with GLSL 1.50)", "E-pp-version")
        elif profile.text not in allowed:
            self._error(profile, f"profile '{profile.text}' is not valid with #version {number} "
                                 f"(use {' or '.join(repr(p) for p in allowed)})", "E-pp-version")

    def _define(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        if not args:
            self._error(self._after(name_tok), "expected a macro name after #define", "E-pp-define")
            return
        self._define_macro(args[0], args)

    def _define_macro(self, name: _Tok, tokens: list[_Tok], command_line: bool = False) -> None:
        """``tokens`` = name, optional parameter list, body."""
        if not self._check_macro_name(name, "define", command_line):
            return
        body_start, params = 1, None
        if len(tokens) > 1 and tokens[1].text == "(" and not tokens[1].space:
            parsed = self._parse_parameters(name, tokens)
            if parsed is None:
                return
            params, body_start = parsed
        body = []
        for tok in tokens[body_start:]:
            if tok.text in ("#", "##"):
                self._error(tok, f"'{tok.text}' operator is not supported in GLSL macros", "E-pp-define")
                continue
            param = params.index(tok.text) if params and tok.kind == "id" and tok.text in params else -1
            body.append((tok, param))
        macro = _Macro(name.text, params, tuple(body))
        previous = self.macros.get(name.text)
        if previous is not None and not previous.same_definition(macro):
            self._error(name, f"macro '{name.text}' redefined with a different body", "E-pp-redefine")
        self.macros[name.text] = macro

    def _check_macro_name(self, name: _Tok, directive: str, command_line: bool = False) -> bool:
        if name.kind != "id":
            self._error(name, f"expected a macro name after #{directive}, got '{name.text}'", "E-pp-define")
            return False
        if name.text == "defined":
            self._error(name, "'defined' cannot be used as a macro name", "E-pp-reserved")
            return False
        if name.text.startswith("GL_") and not command_line:
            self._error(name, f"cannot #{directive} '{name.text}': macro names that start with 'GL_' are reserved",
                        "E-pp-reserved")
            return False
        if "__" in name.text:
            return self._check_double_underscore(name, directive)
        return True

    def _check_double_underscore(self, name: _Tok, directive: str) -> bool:
        """Names with ``__`` are reserved, but like glslang only ES 1.00 and the predefined names make that
        an error; elsewhere it is a warning (glumpy's include guards are ``_GLUMPY__CONSTANTS__``)."""
        message = f"cannot #{directive} '{name.text}': macro names that contain '__' are reserved"
        if name.text in PREDEFINED_NAMES or (self.es and self.version < 300):
            self._error(name, message, "E-pp-reserved")
            return False
        warning = f"macro names that contain '__' are reserved: '{name.text}'"
        span = self._span(name)
        self.sink.warning(span, (self.synthetic_context if span is None else "") + warning, code="W-pp-reserved")
        return True

    def _parse_parameters(self, name: _Tok, tokens: list[_Tok]) -> tuple[tuple[str, ...], int] | None:
        params: list[str] = []
        k = 2
        expect_name = True
        while k < len(tokens):
            tok = tokens[k]
            if tok.text == ")" and (not expect_name or not params):
                return tuple(params), k + 1
            if expect_name:
                if tok.kind != "id":
                    break
                if tok.text in params:
                    self._error(tok, f"duplicate macro parameter '{tok.text}'", "E-pp-define")
                    return None
                params.append(tok.text)
            elif tok.text != ",":
                break
            expect_name = not expect_name
            k += 1
        where = tokens[k] if k < len(tokens) else self._after(tokens[-1])
        self._error(where, f"malformed parameter list in definition of macro '{name.text}'", "E-pp-define")
        return None

    def _undef(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        if not args:
            self._error(self._after(name_tok), "expected a macro name after #undef", "E-pp-define")
            return
        if self._check_macro_name(args[0], "undef"):
            self.macros.pop(args[0].text, None)
        self._extra_tokens("undef", args[1:])

    def _if(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        value = self._evaluate_condition(name_tok, args) if self.active else False
        self._push_conditional(hash_tok, value)

    def _ifdef(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        value = False
        if self.active:
            if not args or args[0].kind != "id":
                where = args[0] if args else self._after(name_tok)
                self._error(where, f"expected a macro name after #{name_tok.text}", "E-pp-conditional")
            else:
                value = (args[0].text in self.macros) == (name_tok.text == "ifdef")
                self._extra_tokens(name_tok.text, args[1:])
        self._push_conditional(hash_tok, value)

    def _push_conditional(self, hash_tok: _Tok, value: bool) -> None:
        parent = self.active
        self.conditionals.append(_Conditional(parent, parent and value, not parent or value, False,
                                              self._span(hash_tok)))
        self.active = parent and value

    def _elif(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        frame = self._current_conditional(name_tok)
        if frame is None:
            return
        if frame.else_seen:
            self._error(name_tok, "#elif after #else", "E-pp-conditional")
        if frame.taken:
            frame.active = False
        else:
            frame.active = frame.taken = self._evaluate_condition(name_tok, args)
        self.active = frame.active

    def _else(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        frame = self._current_conditional(name_tok)
        if frame is None:
            return
        if frame.else_seen:
            self._error(name_tok, "#else after #else", "E-pp-conditional")
        if frame.parent_active:
            self._extra_tokens("else", args)
        frame.active = frame.parent_active and not frame.taken
        frame.taken = frame.else_seen = True
        self.active = frame.active

    def _endif(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        frame = self._current_conditional(name_tok)
        if frame is None:
            return
        if frame.parent_active:
            self._extra_tokens("endif", args)
        self.conditionals.pop()
        self.active = frame.parent_active

    def _current_conditional(self, name_tok: _Tok) -> _Conditional | None:
        if not self.conditionals:
            self._error(name_tok, f"#{name_tok.text} without #if", "E-pp-conditional")
            return None
        return self.conditionals[-1]

    def _error_directive(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        message = _join_tokens(args)
        self._error(hash_tok, f"#error {message}" if message else "#error", "E-pp-error")

    def _pragma(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        self.pragmas.append((_join_tokens(args), self._directive_span(hash_tok, args[-1] if args else name_tok)))

    def _extension(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        if not args or args[0].kind != "id":
            self._error(args[0] if args else self._after(name_tok), "expected an extension name after #extension",
                        "E-pp-extension")
            return
        ext = args[0]
        if len(args) < 2 or args[1].text != ":":
            self._error(args[1] if len(args) > 1 else self._after(ext), "expected ':' after the extension name",
                        "E-pp-extension")
            return
        if len(args) < 3 or args[2].text not in EXTENSION_BEHAVIOURS:
            where = args[2] if len(args) > 2 else self._after(args[1])
            self._error(where, f"expected an extension behaviour ({', '.join(EXTENSION_BEHAVIOURS)})",
                        "E-pp-extension")
            return
        behaviour = args[2].text
        self._extra_tokens("extension", args[3:])
        if ext.text == "all" and behaviour in ("require", "enable"):
            self._error(args[2], f"'#extension all : {behaviour}' is not allowed (only warn or disable)",
                        "E-pp-extension")
            return
        self.extensions.append((ext.text, behaviour, self._span(ext)))

    def _line(self, hash_tok: _Tok, name_tok: _Tok, args: list[_Tok]) -> None:
        if not args:
            self._error(self._after(name_tok), "expected a line number after #line", "E-pp-line")
            return
        try:
            tokens = self._expand_list(self._replace_defined(args))
            parser = _ExprParser(self, tokens, what="#line")
            line = parser.parse_expression()
            source = parser.parse_expression() if not parser.at_end() else None
            parser.expect_end()
        except _ExprError as exc:
            self._error(exc.tok or self._after(args[-1]), exc.message, "E-pp-line")
            return
        except RecursionError:
            self._error(args[0], "#line expression is nested too deeply", "E-pp-line")
            return
        if line < 0 or (source is not None and source < 0):
            self._error(args[0], "#line numbers must not be negative", "E-pp-line")
            return
        last_idx = self.i - 1
        # GLSL <= 1.30 and ES 1.00: the line after '#line N' is N + 1; GLSL 3.30 (like C): it is N.
        next_line = line if self.version >= 330 and not self.es else line + 1
        self.delta = next_line - (last_idx + 1)
        if source is not None:
            self.source_string = source
            self.label = self.filename if source == 0 else f"{self.filename}[{source}]"
        self.line_directive_used = True

    # ------------------------------------------------------------------ #if expressions
    def _evaluate_condition(self, name_tok: _Tok, args: list[_Tok]) -> bool:
        if not args:
            self._error(self._after(name_tok), f"#{name_tok.text} with no expression", "E-pp-expression")
            return False
        self.budget = EXPANSION_TOKEN_LIMIT
        try:
            tokens = self._expand_list(self._replace_defined(args))
            parser = _ExprParser(self, tokens, what=f"#{name_tok.text}")
            value = parser.parse_expression()
            parser.expect_end()
        except _ExprError as exc:
            self._error(exc.tok or self._after(args[-1]), exc.message, "E-pp-expression")
            return False
        except RecursionError:
            self._error(args[0], "preprocessor expression is nested too deeply", "E-pp-expression")
            return False
        return value != 0

    def _replace_defined(self, tokens: list[_Tok]) -> list[_Tok]:
        """``defined X`` / ``defined(X)`` -> 1 or 0, before macro expansion can touch X."""
        out: list[_Tok] = []
        k = 0
        while k < len(tokens):
            tok = tokens[k]
            if tok.text != "defined" or tok.kind != "id":
                out.append(tok)
                k += 1
                continue
            value, k = self._defined_operand(tokens, k)
            out.append(_Tok(value, "num", tok.line, tok.col, tok.space, site=tok.site))
        return out

    def _defined_operand(self, tokens: list[_Tok], k: int) -> tuple[str, int]:
        """Evaluate the ``defined`` at ``tokens[k]``; returns ("1"/"0", index after the operand)."""
        rest = tokens[k + 1:k + 4]
        if rest and rest[0].kind == "id":
            return ("1" if rest[0].text in self.macros else "0"), k + 2
        if len(rest) == 3 and rest[0].text == "(" and rest[1].kind == "id" and rest[2].text == ")":
            return ("1" if rest[1].text in self.macros else "0"), k + 4
        raise _ExprError(tokens[k + 1] if len(tokens) > k + 1 else tokens[k],
                         "expected a macro name after 'defined' (defined NAME or defined(NAME))")

    # ------------------------------------------------------------------ finishing
    def _finish(self) -> None:
        if self.in_comment:
            self._error(self.comment_start, "unterminated /* comment", "E-pp-comment")
        for frame in self.conditionals:
            self._error(frame.span, "unterminated conditional: missing #endif", "E-pp-conditional")

    def _result(self) -> PreprocessedSource:
        self._begin_content()  # an empty file still gets __VERSION__ and the -D defines
        anchors = self.emitter.anchors
        line_map = [(label, line, anchors[k]) for k, (label, line) in enumerate(self.line_info)]
        return PreprocessedSource(
            text="\n".join(self.emitter.lines),
            filename=self.filename,
            version=self.version,
            es=self.es,
            version_span=self.version_span,
            extensions=self.extensions,
            pragmas=self.pragmas,
            defines={name: m.body_text() for name, m in self.macros.items() if m.params is None and not m.dynamic},
            sources=self._sources(),
            line_map=line_map,
        )

    def _sources(self) -> dict[str, str]:
        """Original text per file label, arranged so that reported line numbers index it."""
        if not self.line_directive_used:
            return {self.filename: self.text}
        by_label: dict[str, dict[int, str]] = {}
        for k, (label, line) in enumerate(self.line_info):
            by_label.setdefault(label, {}).setdefault(line, self.lines[k])
        sources = {}
        for label, lines in by_label.items():
            last = max(lines)
            if last <= 100_000:  # a '#line 1000000000' must not make us build a gigabyte of text
                sources[label] = "\n".join(lines.get(n, "") for n in range(1, last + 1))
        return sources

    _DIRECTIVES: dict[str, Callable] = {
        "define": _define,
        "undef": _undef,
        "error": _error_directive,
        "pragma": _pragma,
        "extension": _extension,
        "line": _line,
    }
    _CONDITIONAL_DIRECTIVES: dict[str, Callable] = {
        "if": _if,
        "ifdef": _ifdef,
        "ifndef": _ifdef,
        "elif": _elif,
        "else": _else,
        "endif": _endif,
    }


class _ExprParser:
    """Precedence climbing over macro-expanded tokens, computing 32-bit C integer values.

    ``live`` is False inside the unevaluated side of ``&&``, ``||`` and ``?:``: there, division by
    zero and undefined identifiers are not reported (as in C and glslang).
    """

    def __init__(self, pre: _Preprocessor, tokens: list[_Tok], what: str = "#if"):
        self.pre, self.tokens, self.pos = pre, tokens, 0
        self.what = what  # '#line' numbers must be integers: an unknown name there is an error

    def at_end(self) -> bool:
        return self.pos >= len(self.tokens)

    def expect_end(self) -> None:
        if not self.at_end():
            tok = self.tokens[self.pos]
            raise _ExprError(tok, f"unexpected '{tok.text}' in {self.what} expression")

    def _peek(self) -> _Tok | None:
        return self.tokens[self.pos] if self.pos < len(self.tokens) else None

    def _next(self, what: str) -> _Tok:
        tok = self._peek()
        if tok is None:
            raise _ExprError(None, f"expected {what} at end of {self.what} expression")
        self.pos += 1
        return tok

    def parse_expression(self, live: bool = True) -> int:
        condition = self._binary(1, live)
        tok = self._peek()
        if tok is None or tok.text != "?":
            return condition
        self.pos += 1
        then = self.parse_expression(live and condition != 0)
        colon = self._next("':'")
        if colon.text != ":":
            raise _ExprError(colon, f"expected ':' in {self.what} expression, got '{colon.text}'")
        otherwise = self.parse_expression(live and condition == 0)
        return then if condition else otherwise

    def _binary(self, min_precedence: int, live: bool) -> int:
        left = self._unary(live)
        while True:
            op = self._peek()
            precedence = _BINARY_PRECEDENCE.get(op.text) if op is not None and op.kind == "punct" else None
            if precedence is None or precedence < min_precedence:
                return left
            self.pos += 1
            right_live = live and not (op.text == "&&" and not left) and not (op.text == "||" and left)
            right = self._binary(precedence + 1, right_live)
            left = self._apply(op, left, right, live)

    def _apply(self, op: _Tok, a: int, b: int, live: bool) -> int:
        o = op.text
        if o in ("/", "%"):
            if b == 0:
                if live:
                    self.pre._error(op, f"division by zero in {self.what} expression", "E-pp-div-zero")
                return 0
            quotient = _c_div(a, b)
            return _wrap32(quotient if o == "/" else a - b * quotient)
        if o in ("<<", ">>"):
            if not 0 <= b < 32:
                if live:
                    self.pre._error(op, f"shift count {b} is out of range (0 to 31)", "E-pp-expression")
                return 0
            return _wrap32(a << b) if o == "<<" else a >> b
        return _wrap32(int(_BINARY_OPERATORS[o](a, b)))

    def _unary(self, live: bool) -> int:
        tok = self._next("an expression")
        text = tok.text
        if text in ("+", "-", "!", "~"):
            value = self._unary(live)
            return {"+": value, "-": _wrap32(-value), "!": int(not value), "~": ~value}[text]
        if text == "(":
            value = self.parse_expression(live)
            close = self._next("')'")
            if close.text != ")":
                raise _ExprError(close, f"expected ')' in {self.what} expression, got '{close.text}'")
            return value
        if tok.kind == "num":
            return self._integer(tok)
        if tok.kind == "id":
            return self._identifier(tok, live)
        raise _ExprError(tok, f"expected an expression in {self.what}, got '{text}'")

    def _identifier(self, tok: _Tok, live: bool) -> int:
        if tok.text == "defined":  # produced by a macro expansion
            value, self.pos = self.pre._defined_operand(self.tokens, self.pos - 1)
            return int(value)
        if self.what == "#line":
            raise _ExprError(tok, f"expected an integer in #line, got '{tok.text}'")
        if live:
            message = f"undefined identifier '{tok.text}' in {self.what} expression"
            if self.pre.es:
                self.pre._error(tok, message, "E-pp-undefined")
            else:
                self.pre._warning(tok, message + " (treated as 0)", "W-pp-undefined")
        return 0

    def _integer(self, tok: _Tok) -> int:
        m = _INT_RE.fullmatch(tok.text)
        if m is None:
            raise _ExprError(tok, f"'{tok.text}' is not an integer constant ({self.what} expressions are integer only)")
        digits = m.group(1)
        value = int(digits, 16) if digits[:2] in ("0x", "0X") else int(digits, 8) if digits.startswith("0") else int(digits)
        if value > 0xFFFFFFFF:
            raise _ExprError(tok, f"integer constant '{tok.text}' does not fit in 32 bits")
        return _wrap32(value)


def preprocess(text: str, filename: str, defines: dict[str, str], sink: DiagnosticSink) -> PreprocessedSource:
    """Expand ``text``; report problems to ``sink`` with original positions and keep going.

    ``defines`` act like ``#define NAME VALUE`` lines placed right after ``#version`` (a name of
    the form ``F(a,b)`` defines a function-like macro).  Never raises for bad input.

        before:  #define SCALE(x) (x * 0.5)        after:  (empty line)
                 float h = SCALE(t) + 1.0;                 float h = (t * 0.5) + 1.0;
    """
    return _Preprocessor(text, filename, dict(defines), sink).run()
