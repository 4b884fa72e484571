"""``smcheck fallback``: a ps_3_0 shader's ps_2_x fallback, derived from its source.

The result is the original text edited in place, so its comments and names survive:

1. **GLSL 1.20**: ``#version 120``, ``in`` -> ``varying``, the ``out`` colour -> ``gl_FragColor``,
   ``texture`` -> ``texture2D``; what the profile lacks is replaced: explicit LOD
   (``textureLod``; ps_2_x has no ``texldl``) becomes the gradients of the shader's one vec2
   input (``texture2DGradARB``) where the profile has gradients (ps_2_a), else the implicit LOD
   of ``texture2D``; ``textureGrad`` stays a gradient fetch in ps_2_a, else the implicit LOD.
   The ``#if`` branches the given defines did not take are left out (the rewrite never saw them).
2. **Loops with a trip count only known at run time** (``while (h.a < height && i < n)``) become
   a counted loop of N trips that marches *ahead* unconditionally and commits a trip's state
   only while the original condition still holds (the ahead copies' fetch coordinates do not
   depend on earlier fetches, so the reads stay first-order dependent, as in a hand-written
   fallback; the committed state is exactly the original loop's)::

       while (c(x) && i < n) { x = f(x); ++i; }
   ->
       bool marching = true; T xAhead = x; int iAhead = i;
       for (int fallbackStep = 0; fallbackStep < N; ++fallbackStep) {
           marching = marching && (c(xAhead) && iAhead < n);
           xAhead = f(xAhead); ++iAhead;
           if (marching) { x = xAhead; i = iAhead; }
       }

   The local the trip count comes from (``float numSteps = floor(mix(60.0, 10.0, V.z))``, and
   any such whole-number local the loop reads) gets the constant N too, so a step size computed
   from it follows N.  A counted loop whose bound is an integer macro (``#define LINEAR_STEPS
   16``) gets that macro's value as its knob.
3. **The search**: each knob is the largest value that fits the profile (``compile_shader`` and
   the cost model's limits; a binary search per knob).  With several knobs the candidates are the
   splits on the budget's frontier; with a scene, the one whose interpreter image is nearest the
   ps_3_0 original's (RMSE of the colour) wins, else the most balanced one.  A ``confirm``
   callback (benchmarks/fallback_reference.py passes Microsoft's compiler) can step it down.

:func:`derive_fallback` returns a :class:`Fallback` (text, knob values, counts, the frontier);
``smcheck fallback`` writes its GLSL and D3D9 assembly.  docs/fallback.md has the measurements.

    >>> from smcheck.pipeline import Source
    >>> src = Source('''#version 330
    ... uniform sampler2D m; in vec2 uv; out vec4 color;
    ... void main() { float n = floor(uv.x * 8.0); vec2 p = uv; vec4 s = textureLod(m, p, 0.0); int i = 0;
    ...   while (s.a < 0.5 && i < int(n)) { p += vec2(1.0 / n); s = textureLod(m, p, 0.0); ++i; }
    ...   color = s; }''', "tiny.frag")
    >>> result = derive_fallback(src, "ps_2_0")
    >>> [(k.name, k.value) for k in result.knobs], result.fits
    ([('loop at line 4', 8)], True)
"""

from __future__ import annotations

import bisect
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator, Mapping, Sequence

from smcheck.d3d9.profiles import fallback_profiles
from smcheck.diagnostics import Diagnostic, SmcheckError, Span
from smcheck.frontend import glsl_ast as A
from smcheck.pipeline import Compiled, CompileError, Source, compile_shader

MAX_TRIPS = 255  # a knob with no literal upper bound: D3D9's loop counter limit
SCENE_RESOLUTION = 96  # pixels per side of the error runs (a small image ranks the splits alike)
WHOLE_NUMBER_CALLS = ("floor", "ceil", "trunc", "round", "int")
GRADIENT_EXTENSION = "#extension GL_ARB_shader_texture_lod : require"


# ---------------------------------------------------------------- text edits
@dataclass(frozen=True)
class Edit:
    """Replace source offsets [start, end) with ``text`` (an insertion when start == end)."""

    start: int
    end: int
    text: str


class SourceText:
    """The shader text with Span -> offset conversion and edit application."""

    def __init__(self, text: str, filename: str):
        self.text, self.filename = text, filename
        self.line_starts = [0] + [m.end() for m in re.finditer("\n", text)]

    def offset(self, line: int, column: int) -> int:
        return self.line_starts[line - 1] + column - 1

    def range(self, span: Span) -> tuple[int, int]:
        end_line, end_column = span.end()
        return self.offset(span.line, span.column), self.offset(end_line, end_column)

    def at(self, span: Span) -> str:
        start, end = self.range(span)
        return self.text[start:end]

    def line_of(self, offset: int) -> tuple[int, int]:
        """The [start, end) offsets of the line holding ``offset``, newline excluded."""
        line = bisect.bisect_right(self.line_starts, offset) - 1
        start = self.line_starts[line]
        end = self.text.find("\n", start)
        return start, len(self.text) if end < 0 else end

    def apply(self, edits: Sequence[Edit], start: int = 0, end: int | None = None) -> str:
        """The text of [start, end) with the edits inside it applied; an edit inside a wider
        one is part of the wider one's text already and is skipped."""
        end = len(self.text) if end is None else end
        out, position = [], start
        for edit in sorted((e for e in edits if start <= e.start and e.end <= end), key=lambda e: (e.start, -e.end)):
            if edit.start < position:
                continue
            out += [self.text[position:edit.start], edit.text]
            position = edit.end
        out.append(self.text[position:end])
        return "".join(out)


# ---------------------------------------------------------------- AST helpers
def children(node) -> Iterator[A.Node]:
    for name in getattr(node, "__dataclass_fields__", ()):
        value = getattr(node, name)
        for item in value if isinstance(value, tuple) else (value,):
            if isinstance(item, A.Node):
                yield item


def walk(node) -> Iterator[A.Node]:
    yield node
    for child in children(node):
        yield from walk(child)


def symbol_key(symbol) -> tuple:
    """What identifies a symbol (two locals called ``h`` are two); () for none."""
    return () if symbol is None else (symbol.name, symbol.span)


def conjuncts(expr: A.Expr) -> list[A.Expr]:
    if isinstance(expr, A.Binary) and expr.op == "&&":
        return conjuncts(expr.left) + conjuncts(expr.right)
    return [expr]


def written_names(node) -> list[A.Name]:
    """The variables ``node`` assigns, increments or decrements (``x.a = ...`` writes x)."""
    targets = []
    for item in walk(node):
        if isinstance(item, A.Assign):
            targets.append(item.target)
        elif isinstance(item, (A.Unary, A.Postfix)) and item.op in ("++", "--"):
            targets.append(item.operand)
    names = []
    for target in targets:
        while isinstance(target, (A.Field, A.Index)):
            target = target.base
        if isinstance(target, A.Name):
            names.append(target)
    return names


def names_read(node) -> set[tuple]:
    return {symbol_key(n.ref) for n in walk(node) if isinstance(n, A.Name) and n.ref is not None}


def is_constant(expr: A.Expr) -> bool:
    """A literal, or arithmetic on literals and ``const`` ints (what the lowering counts)."""
    if isinstance(expr, (A.IntLit, A.FloatLit)):
        return True
    if isinstance(expr, A.Name):
        return expr.ref is not None and expr.ref.const_value is not None
    if isinstance(expr, A.Binary) and expr.op in "+-*/":
        return is_constant(expr.left) and is_constant(expr.right)
    if isinstance(expr, A.Unary) and expr.op in "+-":
        return is_constant(expr.operand)
    return False


# ---------------------------------------------------------------- knobs
@dataclass
class Knob:
    """One trip count the search chooses: ``edits(value)`` writes it into the text."""

    name: str  # 'loop at line 68', 'macro LINEAR_STEPS'
    upper: int  # the largest value worth trying (the original's most trips)
    edits: Callable[[int], list[Edit]]
    placeholder: str | None = None  # in the rewritten loop's header, replaced by the value
    was: str = ""  # the original trip count, as written
    value: int = 0  # chosen


@dataclass
class Candidate:
    values: tuple[int, ...]
    rmse: float | None = None  # colour against the ps_3_0 original on the scene; None without a scene


@dataclass
class Fallback:
    """A derived fallback: its GLSL, the knobs with their chosen values, its compiled program."""

    text: str
    profile: str
    knobs: list[Knob]
    compiled: Compiled
    frontier: list[Candidate] = field(default_factory=list)  # the splits that fit, when several knobs
    chosen_by: str = "largest that fits"
    notes: list[str] = field(default_factory=list)  # what was replaced (LOD, gradients, ...)

    @property
    def fits(self) -> bool:
        from smcheck.d3d9.cost import fits

        return not fits(self.compiled.counts, self.compiled.profile)

    def asm(self) -> str:
        from smcheck.d3d9.emit_asm import emit_asm

        return emit_asm(self.compiled.program, self.compiled.profile)


class Rewriter:
    """The edits that turn one ps_3_0 shader into the fallback's text, and its knobs."""

    def __init__(self, unit: A.TranslationUnit, source: SourceText, profile):
        self.unit, self.source, self.profile = unit, source, profile
        self.edits: list[Edit] = []
        self.knobs: list[Knob] = []
        self.notes: list[str] = []
        self.taken = set(re.findall(r"[A-Za-z_]\w*", source.text))
        self.declarators = {symbol_key(d.ref): d for d in walk(unit) if isinstance(d, A.Declarator) and d.ref is not None}
        self.needs_extension = False

    def fresh(self, name: str) -> str:
        candidate, n = name, 2
        while candidate in self.taken:
            candidate, n = f"{name}{n}", n + 1
        self.taken.add(candidate)
        return candidate

    def error(self, span: Span | None, message: str) -> SmcheckError:
        return SmcheckError([Diagnostic("error", span, f"cannot derive a fallback: {message}", code="E-fallback")])

    # ------------------------------------------------ version, interface, texture calls
    def rewrite_interface(self) -> None:
        text = self.source.text
        version = re.search(r"^[ \t]*#[ \t]*version[ \t]+\d+[^\n]*", text, re.M)
        header = "#version 120" + (f"\n{GRADIENT_EXTENSION}" if self.needs_extension else "")
        if version:
            self.edits.append(Edit(version.start(), version.end(), header))
        else:
            self.edits.append(Edit(0, 0, header + "\n"))
        outputs = []
        for decl in self.unit.decls:
            if isinstance(decl, A.VarDecl) and decl.qualifiers.storage == "in":
                self.replace_word(decl.span, "in", "varying")
            elif isinstance(decl, A.VarDecl) and decl.qualifiers.storage == "out":
                outputs.append(decl)
        if len(outputs) > 1 or outputs and len(outputs[0].declarators) > 1:
            raise self.error(outputs[-1].span, "GLSL 1.20 has one colour output here (gl_FragColor); the shader declares several")
        if outputs:
            self.drop_declaration(outputs[0])
            # every use, also in #if branches the AST does not hold (SMCHECK_HIT_OUTPUT)
            for use in re.finditer(rf"\b{outputs[0].declarators[0].name}\b", text):
                self.edits.append(Edit(use.start(), use.end(), "gl_FragColor"))

    def replace_word(self, span: Span, word: str, replacement: str) -> None:
        start, end = self.source.range(span)
        found = re.compile(rf"\b{word}\b").search(self.source.text, start, end)
        if found:
            self.edits.append(Edit(found.start(), found.end(), replacement))

    def drop_declaration(self, decl: A.VarDecl) -> None:
        start, end = self.source.range(decl.span)
        semicolon = self.source.text.find(";", end - 1)
        end = semicolon + 1 if semicolon >= 0 else end
        line_start, line_end = self.source.line_of(start)
        before, after = self.source.text[line_start:start], self.source.text[end:line_end]
        if re.fullmatch(r"\s*(layout\s*\([^)]*\)\s*)?", before) and not after.strip():
            start, end = line_start, min(line_end + 1, len(self.source.text))
        self.edits.append(Edit(start, end, ""))

    def rewrite_texture_calls(self) -> None:
        for call in walk(self.unit):
            if isinstance(call, A.Call) and call.callee in ("texture", "textureLod", "textureGrad"):
                self.rewrite_texture_call(call)

    def rewrite_texture_call(self, call: A.Call) -> None:
        sampler_kind = getattr(getattr(call.args[0], "ty", None), "kind", "sampler2D")
        shape = {"sampler2D": "2D", "samplerCube": "Cube", "sampler3D": "3D"}.get(sampler_kind)
        if shape is None:
            raise self.error(call.span, f"no GLSL 1.20 texture function for {sampler_kind}")
        start, _ = self.source.range(call.span)
        name = f"texture{shape}"
        extra = call.args[2:]
        if call.callee == "textureGrad" and self.profile.limits.gradients and shape == "2D":
            name, extra, self.needs_extension = "texture2DGradARB", (), True
            self.note("gradients (textureGrad) kept as texture2DGradARB")
        elif call.callee == "textureLod" and self.profile.limits.gradients and shape == "2D" and self.base_coordinate():
            base = self.base_coordinate()
            name, self.needs_extension = "texture2DGradARB", True
            self.edits.append(Edit(*self.source.range(extra[0].span), f"dFdx({base}), dFdy({base})"))
            extra = ()
            self.note(f"explicit LOD (textureLod) replaced by the gradients of {base}, the unshifted coordinate "
                      f"(texture2DGradARB: {self.profile.name} has gradients but no texldl)")
        elif call.callee == "textureLod":
            self.note("explicit LOD (textureLod) replaced by the implicit LOD of the marched coordinate: "
                      f"{self.profile.name} has no texldl")
        elif call.callee == "textureGrad":
            self.note(f"gradients (textureGrad) replaced by the implicit LOD: {self.profile.name} has no texldd")
        self.edits.append(Edit(start, start + len(call.callee), name))
        if extra:
            _, coord_end = self.source.range(call.args[1].span)
            _, last_end = self.source.range(extra[-1].span)
            self.edits.append(Edit(coord_end, last_end, ""))

    def base_coordinate(self) -> str | None:
        """The shader's one vec2 input: the unshifted texture coordinate whose gradients give the
        LOD the hardware would pick (what the shipped shaders' explicit LOD computes); None when
        there is not exactly one."""
        found = [d.name for decl in self.unit.decls if isinstance(decl, A.VarDecl) and decl.qualifiers.storage == "in"
                 and decl.type.name == "vec2" for d in decl.declarators]
        return found[0] if len(found) == 1 else None

    def note(self, text: str) -> None:
        if text not in self.notes:
            self.notes.append(text)

    # ------------------------------------------------ loops
    def rewrite_loops(self) -> None:
        for function in self.unit.decls:
            if isinstance(function, A.FunctionDecl) and function.body is not None:
                for loop in (n for n in walk(function.body) if isinstance(n, (A.For, A.While, A.DoWhile))):
                    self.rewrite_loop(loop, function)

    def rewrite_loop(self, loop, function: A.FunctionDecl) -> None:
        if isinstance(loop, A.DoWhile):
            raise self.error(loop.span, "a do-while loop; write it as a while loop")
        parts = conjuncts(loop.cond) if loop.cond is not None else []
        bounds = [bound for bound in (self.counter_bound(p, loop) for p in parts) if bound is not None]
        if len(parts) == 1 and bounds and is_constant(bounds[0]):
            self.macro_knob(bounds[0], loop)
            return
        for item in walk(loop.body):
            if isinstance(item, (A.Break, A.Continue, A.Return, A.Discard)):
                raise self.error(item.span, "a break, continue, return or discard in a loop with a run-time trip count")
        if not isinstance(loop.body, A.Block):
            raise self.error(loop.body.span, "the loop's body must be a { block }")
        counts = self.count_locals(loop, function, bounds)
        self.speculate(loop, counts)

    def counter_bound(self, expr: A.Expr, loop) -> A.Expr | None:
        """``E`` of a conjunct ``i < E`` / ``i <= E`` on an int counter the loop steps."""
        if not (isinstance(expr, A.Binary) and expr.op in ("<", "<=") and isinstance(expr.left, A.Name)):
            return None
        counter = symbol_key(expr.left.ref)
        stepped = {symbol_key(n.ref) for n in written_names(loop.body) + written_names(getattr(loop, "step", None))}
        if expr.left.ty is None or expr.left.ty.kind != "int" or counter not in stepped:
            return None
        return expr.right

    def macro_knob(self, bound: A.Expr, loop) -> None:
        """A constant bound written with an integer macro: the macro's value is the knob."""
        for word in re.findall(r"[A-Za-z_]\w*", self.source.at(bound.span)):
            define = re.search(rf"^[ \t]*#[ \t]*define[ \t]+{word}[ \t]+(\d+)[ \t]*$", self.source.text, re.M)
            if define and not any(k.name == f"macro {word}" for k in self.knobs):
                self.knobs.append(Knob(f"macro {word}", int(define.group(1)), value_edit(*define.span(1)),
                                       was=define.group(1)))

    def count_locals(self, loop, function, bounds: list[A.Expr]) -> list[A.Declarator]:
        """The locals a trip count comes from: the root of each counter bound (through
        ``int(x)`` / ``float(x)`` and plain copies), and the whole-number locals (``floor``,
        ``int(...)`` of a run-time value) the loop reads, directly or through other locals."""
        found: dict[tuple, A.Declarator] = {}
        for bound in bounds:
            root = self.trace_root(bound)
            if root is not None:
                found[symbol_key(root.ref)] = root
        loop_start = self.source.range(loop.span)[0]
        for key in self.reads_through_locals(loop):
            decl = self.declarators.get(key)
            if decl is None or decl.init is None or is_constant(decl.init) or self.source.range(decl.span)[0] > loop_start:
                continue
            if not self.source.range(function.span)[0] <= self.source.range(decl.span)[0]:
                continue
            if self.is_whole_number(decl.init) and self.trace_root(decl.init) in (None, decl):
                found[key] = decl
        return list(found.values())

    def trace_root(self, expr: A.Expr) -> A.Declarator | None:
        """The local declaration a bound copies (through conversions and plain copies)."""
        root = None
        while True:
            if isinstance(expr, A.Call) and expr.constructor is not None and len(expr.args) == 1:
                expr = expr.args[0]
            elif isinstance(expr, A.Name) and symbol_key(expr.ref) in self.declarators:
                root = self.declarators[symbol_key(expr.ref)]
                if root.init is None:
                    return root
                expr = root.init
            else:
                return root

    def is_whole_number(self, expr: A.Expr) -> bool:
        return isinstance(expr, A.Call) and expr.callee in WHOLE_NUMBER_CALLS and not is_constant(expr)

    def reads_through_locals(self, loop) -> set[tuple]:
        seen: set[tuple] = set()
        todo = list(names_read(loop))
        while todo:
            key = todo.pop()
            if key in seen:
                continue
            seen.add(key)
            decl = self.declarators.get(key)
            if decl is not None and decl.init is not None:
                todo += names_read(decl.init)
        return seen

    def speculate(self, loop, counts: list[A.Declarator]) -> None:
        """The marching-ahead rewrite (module docstring, 2) with the knob N: three edits around
        the body (header, the body's braces, the commit) and the ahead names inside it."""
        src = self.source
        start, end = src.range(loop.span)
        cond_start, cond_end = src.range(loop.cond.span)
        body_start, body_end = src.range(loop.body.span)
        state = self.loop_state(loop)
        renames = [Edit(*src.range(n.span), state[symbol_key(n.ref)][1]) for n in walk(loop)
                   if isinstance(n, A.Name) and symbol_key(n.ref) in state]
        self.edits += [e for e in renames if cond_start <= e.start < cond_end or body_start <= e.start < body_end]
        marching, step = self.fresh("marching"), self.fresh("fallbackStep")
        before = src.text[src.line_of(start)[0]:start]
        indent = before[: len(before) - len(before.lstrip(" \t"))]
        was = " ".join(src.text[start:body_start].split())
        init = loop.init if isinstance(loop, A.For) else None
        opening = ""
        if init is not None:  # the for statement's variable moves out of its header, into a block of its own
            opening = f"{{   // the for statement's own variable\n{indent}{' '.join(src.at(init.span).split()).rstrip(';')};\n{indent}"
        copies = "".join(f"{indent}{ty} {ahead} = {name};\n" for name, ahead, ty in state.values())
        placeholder = f"@knob{len(self.knobs)}@"
        header = (f"{opening}// smcheck fallback: was {was}; marches ahead N trips, commits while the condition holds\n"
                  f"{indent}bool {marching} = true;\n{copies}"
                  f"{indent}for (int {step} = 0; {step} < {placeholder}; ++{step}) {{\n"
                  f"{indent}    {marching} = {marching} && (")
        tail = []  # after the body's last line, whose newline and indent stay before the brace
        if isinstance(loop, A.For) and loop.step is not None:
            tail.append(f"{src.apply(renames, *src.range(loop.step.span))};")
        tail.append(f"if ({marching}) {{ {' '.join(f'{name} = {ahead};' for name, ahead, _ in state.values())} }}")
        closing = "    " + f"\n{indent}    ".join(tail) + f"\n{indent}}}" + (f"\n{indent}}}" if init is not None else "")
        self.edits += [Edit(start, cond_start, header), Edit(cond_end, body_start + 1, ");"), Edit(body_end - 1, end, closing)]
        self.add_loop_knob(loop, counts, was, placeholder)

    def loop_state(self, loop) -> dict[tuple, tuple[str, str, str]]:
        """The variables the loop carries (written in its body or step, declared outside the
        body): symbol -> (name, the fresh name of its ahead copy, its type)."""
        inner = {symbol_key(d.ref) for d in walk(loop.body) if isinstance(d, A.Declarator)}
        state: dict[tuple, tuple[str, str, str]] = {}
        for name in written_names(loop.body) + written_names(getattr(loop, "step", None)):
            key = symbol_key(name.ref)
            if name.ref is not None and key not in inner and key not in state:
                state[key] = (name.name, self.fresh(f"{name.name}Ahead"), str(name.ref.type))
        return state

    def add_loop_knob(self, loop, counts: list[A.Declarator], was: str, placeholder: str) -> None:
        """The loop's knob: the header's trip count and the count locals' initialisers."""
        sites, uppers = [], []
        for decl in counts:
            if decl.init is not None and decl.ref is not None:
                sites.append((self.source.range(decl.init.span), decl.ref.type.kind == "float"))
                uppers.append(self.largest_literal(decl.init))
        upper = max(uppers, default=MAX_TRIPS)

        def edits(n: int, sites=sites) -> list[Edit]:
            return [Edit(s, e, f"{n}.0" if is_float else str(n)) for (s, e), is_float in sites]

        self.knobs.append(Knob(f"loop at line {loop.span.line}", upper, edits, placeholder, was=was))

    def largest_literal(self, expr: A.Expr) -> int:
        values = [int(n.value) for n in walk(expr) if isinstance(n, (A.IntLit, A.FloatLit)) and float(n.value).is_integer()]
        return max(values, default=MAX_TRIPS) or MAX_TRIPS

    # ------------------------------------------------ the #if branches not taken
    def drop_untaken_branches(self, defines: Mapping[str, str] | None) -> None:
        """The fallback is derived for these defines: the #if branches they did not take (which
        the rewrite never saw) go, with the conditional directives themselves."""
        lines = self.source.text.split("\n")
        active = active_lines(lines, self.source.filename, defines)
        position = 0
        for number, line in enumerate(lines):
            end = position + len(line) + 1
            if number not in active or CONDITIONAL.match(line):
                self.edits.append(Edit(position, min(end, len(self.source.text)), ""))
            position = end

    # ------------------------------------------------ header
    def header_edit(self, original: str, profile: str, defines: Mapping[str, str] | None) -> None:
        from smcheck.pipeline import PROFILE_COMMENT

        found = PROFILE_COMMENT.search(self.source.text)
        given = "".join(f" -D{name}={value}" for name, value in (defines or {}).items())
        line = f"// Generated by `smcheck fallback{given}` from {original} for {profile}; @knobs@"
        if found:
            start, end = found.span(1)
            line_end = self.source.line_of(start)[1]
            self.edits.append(Edit(start, end, profile))
            self.edits.append(Edit(line_end, line_end, "\n" + line))
        else:
            self.edits.append(Edit(0, 0, f"// smcheck: profile={profile}\n{line}\n"))


CONDITIONAL = re.compile(r"[ \t]*#[ \t]*(if|ifdef|ifndef|elif|else|endif)\b")
DIRECTIVE = re.compile(r"[ \t]*#")


def active_lines(lines: list[str], filename: str, defines: Mapping[str, str] | None) -> set[int]:
    """The 0-based numbers of the lines the preprocessor keeps (with these defines), found by
    preprocessing a probe: a marker identifier for each line, followed by the line itself when
    it is a directive.  Lines up to ``#version`` are always kept (nothing may precede it)."""
    from smcheck.diagnostics import DiagnosticSink
    from smcheck.frontend.preprocess import preprocess

    version = next((i for i, line in enumerate(lines) if re.match(r"[ \t]*#[ \t]*version\b", line)), -1)
    probe, continued = lines[: version + 1], False
    for number in range(version + 1, len(lines)):
        line = lines[number]
        if not continued:
            probe.append(f"__fallback_line_{number}")
        if continued or DIRECTIVE.match(line):
            probe.append(line)
            continued = line.endswith("\\")
    text = preprocess("\n".join(probe), filename, dict(defines or {}), DiagnosticSink()).text
    return set(range(version + 1)) | {int(n) for n in re.findall(r"__fallback_line_(\d+)", text)}


def value_edit(start: int, end: int) -> Callable[[int], list[Edit]]:
    """A knob that writes its value over [start, end) (a macro's value)."""
    return lambda n: [Edit(start, end, str(n))]


def render_text(source: SourceText, rewriter: Rewriter, values: Sequence[int]) -> str:
    """The fallback's text with each knob at its value."""
    edits = list(rewriter.edits)
    for knob, value in zip(rewriter.knobs, values):
        edits += knob.edits(value)
    text = source.apply(edits)
    for knob, value in zip(rewriter.knobs, values):
        if knob.placeholder:
            text = text.replace(knob.placeholder, str(value))
    summary = ", ".join(f"{k.name}: {v} (was {k.was})" for k, v in zip(rewriter.knobs, values)) or "no loop to bound"
    return text.replace("@knobs@", summary)


# ---------------------------------------------------------------- search
class Search:
    """Compiles candidate texts for the profile and remembers which fit."""

    def __init__(self, source: SourceText, rewriter: Rewriter, profile: str, defines: Mapping[str, str] | None):
        self.source, self.rewriter, self.profile, self.defines = source, rewriter, profile, defines
        self.results: dict[tuple[int, ...], Compiled | None] = {}
        self.reference: Any = None  # the original's image on the scene (numpy), once measured

    def compiled(self, values: tuple[int, ...]) -> Compiled | None:
        """The candidate compiled when it fits, else None."""
        if values not in self.results:
            self.results[values] = self._fitting(values)
        return self.results[values]

    def _fitting(self, values: tuple[int, ...]) -> Compiled | None:
        from smcheck.d3d9.cost import fits

        text = render_text(self.source, self.rewriter, values)
        try:
            compiled = compile_shader(Source(text, self.source.filename), self.profile, defines=self.defines)
            return None if fits(compiled.counts, compiled.profile) else compiled
        except SmcheckError:
            return None

    def largest(self, values: tuple[int, ...], index: int, top: int) -> int:
        """The largest value of knob ``index`` in [1, top] that fits with the others at
        ``values`` (0 when even 1 does not fit)."""
        def at(n: int) -> tuple[int, ...]:
            return values[:index] + (n,) + values[index + 1:]

        low, high = 0, top
        while low < high:
            middle = (low + high + 1) // 2
            if self.compiled(at(middle)) is not None:
                low = middle
            else:
                high = middle - 1
        return low

    def frontier(self) -> list[tuple[int, ...]]:
        """Every split where no knob can grow: for each value of the first knobs, the largest
        last one."""
        knobs = self.rewriter.knobs
        ones = tuple(1 for _ in knobs)
        if not knobs:
            return [()] if self.compiled(()) is not None else []
        if len(knobs) == 2:
            return self.staircase()
        ranges = [range(1, self.largest(ones, i, k.upper) + 1) for i, k in enumerate(knobs[:-1])]
        points = []
        for head in _product(ranges):
            values = head + (1,)
            last = self.largest(values, len(knobs) - 1, knobs[-1].upper)
            if last:
                points.append(head + (last,))
        return [p for p in points if not any(q != p and all(a >= b for a, b in zip(q, p)) for q in points)]


    def staircase(self) -> list[tuple[int, ...]]:
        """The frontier of two knobs: as the first grows, the largest second one can only
        shrink, so one walk down from its largest costs at most the two ranges' compiles."""
        first_upper, second_upper = (k.upper for k in self.rewriter.knobs)
        second = self.largest((1, 1), 1, second_upper)
        points: list[tuple[int, ...]] = []
        for first in range(1, first_upper + 1):
            while second and self.compiled((first, second)) is None:
                second -= 1
            if not second:
                break
            if points and points[-1][1] == second:
                points.pop()  # the same second with a larger first: the earlier split is dominated
            points.append((first, second))
        return points


def _product(ranges: list[range]) -> Iterator[tuple[int, ...]]:
    if not ranges:
        yield ()
        return
    for first in ranges[0]:
        for rest in _product(ranges[1:]):
            yield (first,) + rest


# ---------------------------------------------------------------- the driver
def derive_fallback(shader: str | Path | Source, profile: str = "ps_2_0", defines: Mapping[str, str] | None = None,
                    scene=None, values: Sequence[int] | None = None,
                    confirm: Callable[[str], bool] | None = None) -> Fallback:
    """The fallback of ``shader`` for ``profile`` (one of ``profiles.fallback_profiles()``).

    ``scene`` (a ``scene.schema.Scene`` of the original) ranks several knobs' splits by image
    error; ``values`` skips the search and uses these knob values; ``confirm`` (a second
    opinion on a text, e.g. Microsoft's compiler) steps the largest knob down until it accepts.  Raises SmcheckError with
    located diagnostics when the shader does not compile or nothing fits.
    """
    from smcheck.d3d9.profiles import get_profile

    targets = fallback_profiles()
    if profile not in targets:
        raise SmcheckError([Diagnostic("error", None, f"--profile {profile}: a fallback is for {', '.join(targets)}",
                                       code="E-usage")])
    original = compile_shader(shader, "ps_3_0", defines=defines)
    source = SourceText(original.sources[original.filename], original.filename)
    if original.frontend.unit is None:  # compile_shader raises before this; a guard for the type checker
        raise SmcheckError([Diagnostic("error", None, f"{original.filename}: no syntax tree", code="E-fallback")])
    rewriter = Rewriter(original.frontend.unit, source, get_profile(profile))
    rewriter.rewrite_texture_calls()
    rewriter.rewrite_interface()
    rewriter.rewrite_loops()
    rewriter.drop_untaken_branches(defines)
    rewriter.header_edit("/".join(Path(original.filename).parts[-2:]), profile, defines)
    search = Search(source, rewriter, profile, defines)
    if values is not None:
        chosen, frontier, chosen_by = tuple(values), [Candidate(tuple(values))], "given"
    else:
        points = search.frontier()
        if not points:
            raise _does_not_fit(search, rewriter, profile)
        frontier = [Candidate(p) for p in points]
        chosen, chosen_by = _choose(frontier, scene, search, shader, defines)
    if confirm is not None:
        chosen, chosen_by = _confirmed(chosen, chosen_by, search, confirm)
    compiled = search.compiled(chosen) or compile_shader(Source(render_text(source, rewriter, chosen), source.filename),
                                                         profile, defines=defines)
    for knob, value in zip(rewriter.knobs, chosen):
        knob.value = value
    return Fallback(render_text(source, rewriter, chosen), profile, rewriter.knobs, compiled,
                    frontier if len(frontier) > 1 else [], chosen_by, rewriter.notes)


def _confirmed(chosen: tuple[int, ...], chosen_by: str, search: Search, confirm) -> tuple[tuple[int, ...], str]:
    """``chosen``, or the first smaller split ``confirm`` accepts (the largest knob down by one
    each time; every step still fits, as fitting only gets easier with fewer trips)."""
    values = chosen
    while not confirm(render_text(search.source, search.rewriter, values)):
        if not values or max(values) <= 1:
            raise SmcheckError([Diagnostic("error", None, "the second opinion refuses every split down to one trip per loop",
                                           code="E-fallback")])
        largest = values.index(max(values))
        values = values[:largest] + (values[largest] - 1,) + values[largest + 1:]
    if values != chosen:
        chosen_by += f"; stepped down from {chosen} to what the second opinion (Microsoft's compiler) accepts"
    return values, chosen_by


def _does_not_fit(search: Search, rewriter: Rewriter, profile: str) -> SmcheckError:
    """Even one trip per loop does not fit: the budget's diagnostics of that text."""
    from smcheck.d3d9.budget import check_compiled

    ones = tuple(1 for _ in rewriter.knobs)
    text = render_text(search.source, rewriter, ones)
    try:
        compiled = compile_shader(Source(text, search.source.filename + " (fallback)"), profile, defines=search.defines)
        errors = [d for d in check_compiled(compiled).diagnostics if d.severity == "error"]
    except CompileError as exc:
        errors = [d for d in exc.diagnostics if d.severity == "error"]
    advice = Diagnostic("error", None, f"no fallback fits {profile}, not even with one trip per loop "
                        "(the locations above are in that fallback's text)", code="E-fallback")
    return SmcheckError([*errors, advice])


def _choose(frontier: list[Candidate], scene, search: Search, shader, defines) -> tuple[tuple[int, ...], str]:
    if len(frontier) == 1:
        return frontier[0].values, "largest that fits"
    if scene is None:
        best = max(frontier, key=lambda c: (min(c.values), sum(c.values)))
        return best.values, "the most balanced split (no scene to measure the error on)"
    for candidate in frontier:
        candidate.rmse = _image_error(scene, search, candidate.values, shader, defines)
    best = min(frontier, key=lambda c: (c.rmse, -sum(c.values)))
    return best.values, f"the smallest colour RMSE against the ps_3_0 original on {Path(str(scene.path)).name}"


def _image_error(scene, search: Search, values: tuple[int, ...], shader, defines) -> float:
    """RMSE of the candidate (interpreter, profile semantics) against the original (ps_3_0)."""
    import tempfile

    from smcheck.compare import compare_images
    from smcheck.scene.run import run_scene, with_resolution

    small = with_resolution(scene, SCENE_RESOLUTION)
    if search.reference is None:
        search.reference = run_scene(small, profile="ps_3_0", defines=defines).color
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / Path(search.source.filename).name
        path.write_text(render_text(search.source, search.rewriter, values), encoding="utf-8")
        candidate = run_scene(small, profile=search.profile, defines=defines, shader_override=path)
    return compare_images(candidate.color, search.reference).rmse


def shipped_scene_of(shader: str | Path):
    """The scene in the ``scenes`` folder beside the shader's folder (``shaders/scenes`` for
    ``shaders/ps30/x.frag``) that draws ``shader`` (the same file), or None."""
    from smcheck.scene.schema import load_scene

    wanted = Path(shader).resolve()
    for path in sorted((wanted.parent.parent / "scenes").glob("*.toml")):
        try:
            scene = load_scene(path)
        except SmcheckError:
            continue
        if Path(scene.shader_path).resolve() == wanted:
            return scene
    return None


# ---------------------------------------------------------------- reports
def summary(fallback: Fallback, shader: str) -> list[str]:
    """What ``smcheck fallback`` prints: the verdict, the knobs, the choice, the replacements."""
    counts, limits = fallback.compiled.counts, fallback.compiled.profile.limits
    verdict = "fits" if fallback.fits else "DOES NOT FIT"
    lines = [f"{shader}: {fallback.profile} fallback {verdict}: {counts.arithmetic}/{limits.arithmetic_slots} arithmetic, "
             f"{counts.texture}/{limits.texture_slots} texture, {counts.temps}/{limits.temps} temps, "
             f"dependent order {counts.dependent_order}/{limits.dependent_read_order or 'unlimited'}"]
    lines += [f"  {k.name}: {k.value} {'trip' if k.value == 1 else 'trips'} (was {k.was})" for k in fallback.knobs]
    if fallback.frontier:
        splits = ", ".join(f"{c.values}" + (f" rmse {c.rmse:.4f}" if c.rmse is not None else "") for c in fallback.frontier)
        lines.append(f"  splits that fit: {splits}")
    lines.append(f"  chosen: {fallback.chosen_by}")
    lines += [f"  replaced: {note}" for note in fallback.notes]
    return lines


def to_json(fallback: Fallback, shader: str) -> dict:
    counts = fallback.compiled.counts
    return {
        "shader": shader, "profile": fallback.profile, "fits": fallback.fits,
        "knobs": [{"name": k.name, "trips": k.value, "was": k.was, "upper": k.upper} for k in fallback.knobs],
        "chosen_by": fallback.chosen_by,
        "frontier": [{"trips": list(c.values), "rmse": c.rmse} for c in fallback.frontier],
        "counts": {"arithmetic": counts.arithmetic, "texture": counts.texture, "total": counts.total,
                   "temps": counts.temps, "dependent_order": counts.dependent_order},
        "replaced": fallback.notes,
    }
