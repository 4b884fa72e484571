"""Suppressions: findings a team has decided to accept, named by their code.

A comment ``// smcheck: ignore[E-budget-arithmetic]`` ignores that code on its own line and on
the line below it (so it can stand above ``void main()``, where whole-shader overruns point);
``// smcheck: ignore-file[CODE, ...]`` anywhere in a shader ignores the codes in the whole file, as
the configuration's ``ignore`` lists do (:mod:`smcheck.config`).  Only budget overruns
(``E-budget-*``) and warnings can be ignored: an error that stops the shader compiling leaves
nothing to count.  :meth:`Suppressions.warnings` reports a comment that names an unknown code,
one that names an error that cannot be ignored, and one that matched nothing.

    >>> from smcheck.diagnostics import Diagnostic, Span
    >>> text = "// smcheck: ignore[E-budget-temps]\\nvoid main() {}\\n"
    >>> found = Suppressions.collect({"a.frag": text})
    >>> kept, ignored = found.split([Diagnostic("error", Span("a.frag", 2, 6), "too many temps", "E-budget-temps")])
    >>> kept, [(d.code, kind) for d, kind in ignored], found.warnings()
    ([], [('E-budget-temps', 'inSource')], [])
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass, field
from typing import Iterable, Mapping, Sequence

from smcheck.diagnostics import Diagnostic, Span
from smcheck.rules import RULES, suppressible

COMMENT = re.compile(r"(?://|/\*)\s*smcheck:\s*ignore(-file)?\[([^\]]*)\]")
_CODE = re.compile(r"[^\s,]+")

#: A diagnostic a suppression matched, with SARIF's name for where the suppression is written:
#: 'inSource' (a comment in the shader) or 'external' (the configuration).
Ignored = tuple[Diagnostic, str]


@dataclass
class Suppression:
    code: str
    span: Span  # of the code in the comment, or of the configuration key
    whole_file: bool
    from_config: bool = False
    used: bool = False

    def covers(self, diag: Diagnostic) -> bool:
        """Whether this suppression ignores ``diag`` (one of its shader's diagnostics)."""
        if diag.code != self.code:
            return False
        if self.whole_file:  # configured: the whole shader; a comment: the file it is in
            return self.from_config or diag.span is None or diag.span.file == self.span.file
        return diag.span is not None and diag.span.file == self.span.file and diag.span.line in (
            self.span.line, self.span.line + 1)


@dataclass
class Suppressions:
    """The suppressions that apply to one shader file: its comments and configured codes."""

    items: list[Suppression] = field(default_factory=list)

    @classmethod
    def collect(cls, sources: Mapping[str, str], configured: Iterable[tuple[str, Span]] = ()) -> "Suppressions":
        """The comments in every source text of the shader, plus ``configured`` (code, where the
        configuration names it) for the whole file."""
        items = [Suppression(code, span, True, from_config=True) for code, span in configured]
        for name, text in sources.items():
            items += _comments(name, text)
        return cls(items)

    def split(self, diagnostics: Sequence[Diagnostic]) -> tuple[list[Diagnostic], list[Ignored]]:
        """(kept, ignored); the suppressions that matched are marked used."""
        kept: list[Diagnostic] = []
        ignored: list[Ignored] = []
        for diag in diagnostics:
            match = next((s for s in self.items if _allowed(s) and s.covers(diag)), None)
            if match is None:
                kept.append(diag)
            else:
                match.used = True
                ignored.append((diag, "external" if match.from_config else "inSource"))
        return kept, ignored

    def warnings(self) -> list[Diagnostic]:
        """Comments naming an unknown code, an error that cannot be ignored, or nothing found.
        Configured codes are checked when the configuration loads, and a project-wide ignore
        that one file does not need is not worth a warning."""
        out = []
        for s in self.items:
            if s.from_config:
                continue
            if s.code not in RULES:
                out.append(Diagnostic("warning", s.span, unknown_code_message(s.code), "W-suppression-unknown"))
            elif not suppressible(s.code):
                out.append(Diagnostic("warning", s.span, f"{s.code} cannot be ignored: only budget overruns "
                                      "(E-budget-*) and warnings can", "W-suppression-not-allowed"))
            elif not s.used:
                out.append(Diagnostic("warning", s.span, f"unused suppression: no {s.code} here",
                                      "W-suppression-unused"))
        return out


def unknown_code_message(code: str) -> str:
    close = difflib.get_close_matches(code, list(RULES), n=1, cutoff=0.6)
    hint = f" (did you mean {close[0]!r}?)" if close else ""
    return f"unknown code {code!r}{hint}; docs/ci.md lists the codes"


def _allowed(s: Suppression) -> bool:
    return s.code in RULES and suppressible(s.code)


def _comments(file: str, text: str) -> list[Suppression]:
    out = []
    for number, line in enumerate(text.splitlines(), 1):
        for match in COMMENT.finditer(line):
            for code in _CODE.finditer(match.group(2)):
                column = match.start(2) + code.start() + 1
                span = Span(file, number, column, number, column + len(code.group()))
                out.append(Suppression(code.group(), span, whole_file=bool(match.group(1))))
    return out
