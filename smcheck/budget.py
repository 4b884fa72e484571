"""The budget report behind ``smcheck budget``: does each shader fit its D3D9 profile?

:func:`check_file` runs the front end, lowers to IR for the chosen profile, counts it
(``cost.count``) and compares with the limits (``cost.fits``), returning a :class:`BudgetResult`.
Front-end and lowering errors become the result's diagnostics (``fits`` is then false), never
exceptions.  :func:`render_text` and :func:`render_json` format a list of results.

Profile choice, strongest first: the explicit ``profile`` argument (``--profile``), a
``// smcheck: profile=ps_2_0`` comment in the shader, the nearest folder named ``ps20`` /
``ps2a`` / ``ps2b`` / ``ps30`` (or a profile name), else ps_3_0.

    >>> select_profile("shaders/ps20/x.frag", "void main() {}")
    ('ps_2_0', "folder 'ps20'")
    >>> select_profile("x.frag", "// smcheck: profile=ps_2_b\\n")[0]
    'ps_2_b'

Nothing here imports numpy.
"""

from __future__ import annotations

import importlib.util
import io
import json
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping, Sequence

from .cost import Counts, Violation, count_or_error, fits
from .diagnostics import Diagnostic, SmcheckError, Span
from .profiles import PROFILE_NAMES, get_profile

DEFAULT_PROFILE = "ps_3_0"
FOLDER_PROFILES = {"ps20": "ps_2_0", "ps2a": "ps_2_a", "ps2b": "ps_2_b", "ps30": "ps_3_0"}
FOLDER_PROFILES.update({name: name for name in PROFILE_NAMES})
PROFILE_COMMENT = re.compile(r"//\s*smcheck:\s*profile\s*=\s*([A-Za-z0-9_]+)")

#: (JSON key, Counts attribute, Limits attribute, label in the text table)
ROWS = (
    ("arithmetic", "arithmetic", "arithmetic_slots", "arithmetic slots"),
    ("texture", "texture", "texture_slots", "texture slots"),
    ("total", "total", "total_slots", "total slots"),
    ("temps", "temps", "temps", "temp registers"),
    ("float_constants", "float_constants", "float_constants", "float constants"),
    ("inputs", "inputs", "inputs", "inputs"),
    ("samplers", "samplers", "samplers", "samplers"),
    ("dependent_order", "dependent_order", "dependent_read_order", "dependent order"),
    ("executed_max", "executed_max", "executed_max", "executed (worst)"),
)
OK_MARK, BAD_MARK = "✓", "✗"


@dataclass
class BudgetResult:
    file: str
    profile: str
    profile_reason: str  # why this profile: 'option', "comment", "folder 'ps20'", 'default'
    counts: Counts | None = None
    violations: list[Violation] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    sources: dict[str, str] = field(default_factory=dict)  # for caret excerpts and line text

    @property
    def fits(self) -> bool:
        return (
            self.counts is not None
            and not self.violations
            and not any(d.severity == "error" for d in self.diagnostics)
        )

    @property
    def compiled(self) -> bool:
        return self.counts is not None


# ---------------------------------------------------------------- checking
def select_profile(path: str | Path, text: str, explicit: str | None = None) -> tuple[str, str]:
    """``(profile, reason)`` by the precedence in the module docstring."""
    if explicit is not None:
        get_profile(explicit)  # unknown names raise a diagnostic
        return explicit, "option"
    match = PROFILE_COMMENT.search(text)
    if match:
        return match.group(1), "comment"
    for folder in Path(path).parent.parts[::-1]:
        if folder.lower() in FOLDER_PROFILES:
            return FOLDER_PROFILES[folder.lower()], f"folder '{folder}'"
    return DEFAULT_PROFILE, "default"


def check_file(
    path: str | Path, profile: str | None = None, defines: Mapping[str, str] | None = None
) -> BudgetResult:
    """Front end, lowering and counting of one shader file against its profile."""
    from .frontend import load_shader

    frontend = load_shader(path, defines)
    text = frontend.sources.get(frontend.filename, "")
    name, reason = select_profile(path, text, profile)
    result = BudgetResult(str(path), name, reason, sources=dict(frontend.sources))
    if name not in PROFILE_NAMES:  # from the comment: point at it
        result.diagnostics.append(_comment_error(frontend.filename, text, name))
        return result
    result.diagnostics.extend(frontend.sink.items)
    if not frontend.ok:
        return result
    try:
        from .compile import compile_program

        program = compile_program(frontend, name)
    except ModuleNotFoundError as exc:
        if exc.name != f"{__package__}.compile":
            raise
        result.diagnostics.append(Diagnostic("error", None, "the IR lowering stage (smcheck.compile) is not installed", code="E-internal"))
        return result
    except SmcheckError as exc:
        result.diagnostics.extend(d for d in exc.diagnostics if d not in result.diagnostics)
        return result
    finally:
        result.diagnostics.extend(d for d in frontend.sink.items if d not in result.diagnostics)
    if program is None or any(d.severity == "error" for d in result.diagnostics):
        return result
    return check_program(program, name, result)


def check_program(program, profile: str, result: BudgetResult | None = None) -> BudgetResult:
    """Count an already lowered ``ir.Program``; ``result`` carries the file's diagnostics so far."""
    if result is None:
        result = BudgetResult(program.file, profile, "option")
    try:
        result.counts = count_or_error(program, profile)
    except SmcheckError as exc:
        result.diagnostics.extend(exc.diagnostics)
        return result
    result.violations = fits(result.counts, profile)
    result.diagnostics.extend(
        Diagnostic("error", v.span, v.message, code=f"E-budget-{v.key.replace('_', '-')}") for v in result.violations
    )
    return result


def _comment_error(filename: str, text: str, name: str) -> Diagnostic:
    match = PROFILE_COMMENT.search(text)
    line = text.count("\n", 0, match.start(1)) + 1
    column = match.start(1) - (text.rfind("\n", 0, match.start(1)) + 1) + 1
    span = Span(filename, line, column, line, column + len(name))
    return Diagnostic("error", span, f"unknown profile '{name}' (known: {', '.join(PROFILE_NAMES)})", code="E-profile")


# ---------------------------------------------------------------- JSON
def render_json(results: Sequence[BudgetResult]) -> str:
    return json.dumps({"results": [_result_json(r) for r in results]}, indent=2, ensure_ascii=False)


def _result_json(result: BudgetResult) -> dict:
    limits = get_profile(result.profile).limits if result.profile in PROFILE_NAMES else None
    counts = {}
    for key, attr, _, _ in ROWS:
        value = getattr(result.counts, attr) if result.counts is not None else (None if key == "executed_max" else 0)
        counts[key] = value
    return {
        "file": result.file,
        "profile": result.profile,
        "fits": result.fits,
        "counts": counts,
        "limits": {key: (getattr(limits, lim) if limits else None) for key, _, lim, _ in ROWS},
        "diagnostics": [
            {
                "severity": d.severity,
                "line": d.span.line if d.span else None,
                "column": d.span.column if d.span else None,
                "code": d.code,
                "message": d.message,
            }
            for d in result.diagnostics
        ],
    }


# ---------------------------------------------------------------- text
def render_text(results: Sequence[BudgetResult], use_rich: bool | None = None) -> str:
    """The human report: a table per shader, dependent-read chains, costliest lines, verdicts.

    ``use_rich`` None = use ``rich`` tables if it is installed.  The width is fixed, so the text
    never depends on the terminal.
    """
    if use_rich is None:
        use_rich = importlib.util.find_spec("rich") is not None
    parts = [_shader_text(r, use_rich) for r in results]
    parts.append(_summary(results))
    return "\n\n".join(parts) + "\n"


def _shader_text(result: BudgetResult, use_rich: bool) -> str:
    lines = [f"{result.file}: {result.profile} ({_reason_text(result.profile_reason)})"]
    if result.counts is not None:
        table = _table_rows(result)
        lines.append(_rich_table(table) if use_rich else _plain_table(table))
        lines += _chain_lines(result)
        lines += _costly_lines(result)
    lines.append(_verdict(result))
    return "\n".join(lines)


def _reason_text(reason: str) -> str:
    return {"option": "from --profile", "comment": "from the smcheck comment", "default": "default"}.get(
        reason, f"from the {reason}"
    )


def _table_rows(result: BudgetResult) -> list[tuple[str, str, str, str]]:
    limits = get_profile(result.profile).limits
    bad = {v.key for v in result.violations}
    rows = []
    for key, attr, lim, label in ROWS:
        used, limit = getattr(result.counts, attr), getattr(limits, lim)
        mark = BAD_MARK if key in bad else OK_MARK
        rows.append((label, "unbounded" if used is None else str(used), "-" if limit is None else str(limit), mark))
    return rows


def _plain_table(rows: list[tuple[str, str, str, str]]) -> str:
    header = ("count", "used", "limit", "")
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(3)]
    out = []
    for label, used, limit, mark in [header, *rows]:
        out.append(f"  {label:<{widths[0]}}  {used:>{widths[1]}}  {limit:>{widths[2]}}  {mark}".rstrip())
    return "\n".join(out)


def _rich_table(rows: list[tuple[str, str, str, str]]) -> str:
    from rich import box
    from rich.console import Console
    from rich.table import Table

    table = Table(box=box.SIMPLE_HEAD, show_edge=False, pad_edge=False)
    table.add_column("count")
    table.add_column("used", justify="right")
    table.add_column("limit", justify="right")
    table.add_column("")
    for row in rows:
        table.add_row(*row)
    buffer = io.StringIO()
    Console(file=buffer, width=100, color_system=None, force_terminal=False, highlight=False).print(table)
    return "\n".join("  " + line.rstrip() for line in buffer.getvalue().rstrip("\n").splitlines())


def _source_line(result: BudgetResult, span_or_key) -> str:
    file, line = (span_or_key.file, span_or_key.line) if isinstance(span_or_key, Span) else span_or_key
    text_lines = result.sources.get(file, "").splitlines()
    text = text_lines[line - 1].strip() if 1 <= line <= len(text_lines) else ""
    return text if len(text) <= 60 else text[:57] + "..."


def _line_ref(span: Span | None) -> str:
    return f"line {span.line}" if span is not None else "line ?"


def _chain_lines(result: BudgetResult, limit: int = 5) -> list[str]:
    reads = sorted((r for r in result.counts.dependent_reads if r.order > 0), key=lambda r: -r.order)
    seen, shown = set(), []
    for read in reads:
        key = tuple((s.line if s else None) for s in read.chain)
        if any(k[: len(key)] == key for k in seen):
            continue  # the same chain, or the start of a longer one already shown
        seen.add(key)
        shown.append(read)
    if not shown:
        return ["  dependent reads: none (every read uses an interpolant as is)"]
    out = ["  dependent reads (deepest first):"]
    for read in shown[:limit]:
        path = " -> ".join(_line_ref(s) for s in read.chain)
        out.append(f"    order {read.order}: {path}: {_source_line(result, read.span) if read.span else ''}".rstrip())
    if len(shown) > limit:
        out.append(f"    ... and {len(shown) - limit} more")
    return out


def _costly_lines(result: BudgetResult) -> list[str]:
    ranked = result.counts.costliest_lines(5)
    if not ranked:
        return []
    out = ["  costliest lines:"]
    width = max(len(str(slots)) for _, _, slots in ranked)
    for file, line, slots in ranked:
        where = f"line {line}" if file == result.file else f"{file}:{line}"
        noun = "slot " if slots == 1 else "slots"
        out.append(f"    {where:<9} {slots:>{width}} {noun}  {_source_line(result, (file, line))}".rstrip())
    return out


def _verdict(result: BudgetResult) -> str:
    if result.counts is None:
        errors = sum(1 for d in result.diagnostics if d.severity == "error")
        return f"  {BAD_MARK} not counted: {errors} error{'s' if errors != 1 else ''} (see the diagnostics)"
    if result.fits:
        c, limit = result.counts, get_profile(result.profile).limits.total_slots
        room = f" ({c.total}/{limit} slots)" if limit is not None else f" ({c.total} slots)"
        return f"  {OK_MARK} fits {result.profile}{room}"
    reasons = "; ".join(v.message for v in result.violations) or "see the diagnostics"
    return f"  {BAD_MARK} does not fit {result.profile}: {reasons}"


def _summary(results: Sequence[BudgetResult]) -> str:
    fit = sum(1 for r in results if r.fits)
    failed = sum(1 for r in results if not r.compiled)
    too_big = len(results) - fit - failed
    noun = "shader" if len(results) == 1 else "shaders"
    return f"{len(results)} {noun}: {fit} fit, {too_big} do not fit, {failed} with errors"
