"""Source locations and diagnostics shared by every stage.

Every user-facing problem becomes a :class:`Diagnostic` with a :class:`Span` that points into the
*original* file (the preprocessor's line map undoes macro expansion and ``#line``).  Stages collect
diagnostics in a :class:`DiagnosticSink` and keep going where they can, so one run reports every
error of a file; :class:`SmcheckError` is raised only when a stage cannot continue at all.

    >>> sink = DiagnosticSink()
    >>> sink.error(Span("a.frag", 3, 7, 3, 9), "'uv': undeclared identifier", code="E-undeclared")
    >>> print(sink.format(sources={"a.frag": "\\n\\n  x = uv;\\n"}))
    a.frag:3:7: error: 'uv': undeclared identifier
          x = uv;
              ^~
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Iterable, Literal, Mapping

from smcheck.shipped import display_path

Severity = Literal["error", "warning", "note"]


@dataclass(frozen=True)
class Span:
    """A 1-based, inclusive-start / exclusive-end range in one source file."""

    file: str
    line: int
    column: int
    end_line: int | None = None
    end_column: int | None = None

    def __str__(self) -> str:
        return f"{display_path(self.file)}:{self.line}:{self.column}"

    def merge(self, other: "Span") -> "Span":
        """The smallest span covering ``self`` and ``other`` (same file assumed)."""
        first = min((self.line, self.column), (other.line, other.column))
        last = max(self.end(), other.end())
        return Span(self.file, first[0], first[1], last[0], last[1])

    def end(self) -> tuple[int, int]:
        if self.end_line is None or self.end_column is None:
            return (self.line, self.column + 1)
        return (self.end_line, self.end_column)


@dataclass(frozen=True)
class Diagnostic:
    severity: Severity
    span: Span | None
    message: str
    code: str | None = None
    notes: tuple["Diagnostic", ...] = ()

    def headline(self) -> str:
        where = f"{self.span}: " if self.span else ""
        return f"{where}{self.severity}: {self.message}"

    def to_json(self) -> dict:
        return {
            "severity": self.severity,
            "file": display_path(self.span.file) if self.span else None,
            "line": self.span.line if self.span else None,
            "column": self.span.column if self.span else None,
            "code": self.code,
            "message": self.message,
        }


@dataclass
class DiagnosticSink:
    """Collects diagnostics in the order they were found."""

    items: list[Diagnostic] = field(default_factory=list)

    def error(self, span: Span | None, message: str, code: str | None = None) -> None:
        self.items.append(Diagnostic("error", span, message, code))

    def warning(self, span: Span | None, message: str, code: str | None = None) -> None:
        self.items.append(Diagnostic("warning", span, message, code))

    def note(self, span: Span | None, message: str, code: str | None = None) -> None:
        self.items.append(Diagnostic("note", span, message, code))

    def extend(self, diagnostics: Iterable[Diagnostic]) -> None:
        self.items.extend(diagnostics)

    @property
    def errors(self) -> list[Diagnostic]:
        return [d for d in self.items if d.severity == "error"]

    @property
    def has_errors(self) -> bool:
        return any(d.severity == "error" for d in self.items)

    def format(self, sources: Mapping[str, str] | None = None) -> str:
        return "\n".join(format_diagnostic(d, sources) for d in self.items)


class SmcheckError(Exception):
    """A stage could not continue; carries the diagnostics that explain why."""

    def __init__(self, diagnostics: Iterable[Diagnostic] | Diagnostic):
        if isinstance(diagnostics, Diagnostic):
            diagnostics = [diagnostics]
        self.diagnostics = list(diagnostics)
        super().__init__("\n".join(d.headline() for d in self.diagnostics))

    @classmethod
    def at(cls, span: Span | None, message: str, code: str | None = None) -> "SmcheckError":
        return cls(Diagnostic("error", span, message, code))


def format_diagnostic(diag: Diagnostic, sources: Mapping[str, str] | None = None) -> str:
    """``file:line:col: severity: message`` followed by the source line and a caret; a diagnostic
    without a location reads ``smcheck: severity: message``, as command-line errors do."""
    lines = [diag.headline() if diag.span else f"smcheck: {diag.headline()}"]
    excerpt = _excerpt(diag.span, sources) if sources is not None else None
    if excerpt:
        lines.extend(excerpt)
    for note in diag.notes:
        lines.append(format_diagnostic(note, sources))
    return "\n".join(lines)


def _excerpt(span: Span | None, sources: Mapping[str, str]) -> list[str] | None:
    if span is None or span.file not in sources:
        return None
    text_lines = sources[span.file].splitlines()
    if not 1 <= span.line <= len(text_lines):
        return None
    text = text_lines[span.line - 1].expandtabs(1)
    start = max(span.column - 1, 0)
    end_line, end_col = span.end()
    width = (end_col - span.column) if end_line == span.line else len(text) - start
    width = max(1, min(width, max(len(text) - start, 1)))
    text, start, width = _clip(text, start, width)
    return ["    " + text, "    " + " " * start + "^" + "~" * (width - 1)]


EXCERPT_WIDTH = 100  # longer source lines are shown as a window around the caret


def _clip(text: str, start: int, width: int) -> tuple[str, int, int]:
    """A window of a long line around ``start`` with ``...`` where text was cut, so a
    minified one-line shader does not flood the terminal.

        >>> _clip("x" * 300, 200, 3)[1:]
        (43, 3)
    """
    if len(text) <= EXCERPT_WIDTH:
        return text, start, width
    left = max(0, min(start - 40, len(text) - EXCERPT_WIDTH))
    window = text[left:left + EXCERPT_WIDTH]
    prefix = "..." if left else ""
    suffix = "..." if left + EXCERPT_WIDTH < len(text) else ""
    start = start - left + len(prefix)
    width = max(1, min(width, len(window) + len(prefix) - start))
    return prefix + window + suffix, start, width
