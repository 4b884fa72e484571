"""The budget reports of ``smcheck budget``: text, JSON, SARIF, GitHub and Markdown, per shader
and per scene.

The ``format_*`` functions turn :class:`~smcheck.d3d9.budget.BudgetResult` values into text and
compute nothing: :func:`format_text` / :func:`format_json` / :func:`format_markdown` for shader
files, :func:`format_scene_text` / :func:`format_scene_json` for ``--scene`` (a generic and a
specialised result per scene, side by side); :func:`format_results` picks one by name, and SARIF
and GitHub annotations come from :mod:`smcheck.findings`.  The text has a fixed width, so it
never depends on the terminal; ``rich`` draws the tables when it is installed.

:func:`check_files` applies a project's configuration (:mod:`smcheck.config`: profiles, defines)
and its suppressions (:mod:`smcheck.suppress`) to the checks of :mod:`smcheck.d3d9.budget`.
:func:`cmd_budget_files` and :func:`cmd_budget_scene` are the CLI's entries: they run the checks,
print the diagnostics and return the report and the exit code.

    >>> format_value((1.0, 0.5)), format_value(True), format_value(0.05)
    ('(1, 0.5)', 'true', '0.05')

Nothing here imports numpy.
"""

from __future__ import annotations

import importlib.util
import io
import json
import sys
from pathlib import Path
from typing import Any, Mapping, Sequence, TextIO

from smcheck import findings
from smcheck.config import NO_CONFIG, Config, FileSettings
from smcheck.d3d9 import budget, profiles
from smcheck.d3d9.baseline import Baseline, Delta, apply_baseline, baseline_text, deltas
from smcheck.d3d9.budget import BudgetResult, ScenePair
from smcheck.diagnostics import Diagnostic, SmcheckError, Span, format_diagnostic
from smcheck.rules import BUDGET_PREFIX, budget_code
from smcheck.suppress import Suppressions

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
IGNORED_MARK = "ignored"  # over the limit, but a suppression or the baseline accepts it


def _limits(profile: str) -> profiles.Limits | None:
    """The limits of ``profile``; None for a name no profile has (from a shader comment)."""
    return profiles.get_profile(profile).limits if profile in profiles.names() else None


# ---------------------------------------------------------------- shader files: JSON
def format_json(results: Sequence[BudgetResult]) -> str:
    """``{"results": [...]}``, one object per shader: ``file``, ``profile``, ``fits``, ``counts`` and
    ``limits`` (both keyed by the JSON keys of :data:`ROWS`; a limit of null = no separate cap, an
    executed count of null = unbounded) and ``diagnostics`` (``severity``, ``line``, ``column``,
    ``code``, ``message``)."""
    return json.dumps({"results": [_result_json(r) for r in results]}, indent=2, ensure_ascii=False)


def _result_json(result: BudgetResult) -> dict:
    limits = _limits(result.profile)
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


# ---------------------------------------------------------------- shader files: text
def format_text(results: Sequence[BudgetResult], use_rich: bool | None = None) -> str:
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
    return {"option": "from --profile", "comment": "from the smcheck comment", "scene": "from the scene",
            "default": "default"}.get(
        reason, f"from the {reason}"
    )


def _table_rows(result: BudgetResult) -> list[tuple[str, str, str, str]]:
    limits = _limits(result.profile)
    bad = {v.key for v in result.violations}
    ignored = _ignored_codes(result)
    rows = []
    for key, attr, lim, label in ROWS:
        used, limit = getattr(result.counts, attr), getattr(limits, lim)
        mark = BAD_MARK if key in bad else IGNORED_MARK if budget_code(key) in ignored else OK_MARK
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
        c, limit = result.counts, _limits(result.profile).total_slots
        room = f" ({c.total}/{limit} slots)" if limit is not None else f" ({c.total} slots)"
        ignored = sorted(_ignored_codes(result))
        accepted = f"; ignored: {', '.join(ignored)}" if ignored else ""
        return f"  {OK_MARK} fits {result.profile}{room}{accepted}"
    reasons = "; ".join(v.message for v in result.violations) or "see the diagnostics"
    return f"  {BAD_MARK} does not fit {result.profile}: {reasons}"


def _ignored_codes(result: BudgetResult) -> set[str]:
    return {d.code for d, _ in result.suppressed if d.code}


def _summary(results: Sequence[BudgetResult]) -> str:
    fit = sum(1 for r in results if r.fits)
    failed = sum(1 for r in results if not r.compiled)
    too_big = len(results) - fit - failed
    noun = "shader" if len(results) == 1 else "shaders"
    return f"{len(results)} {noun}: {fit} fit, {too_big} do not fit, {failed} with errors"


# ---------------------------------------------------------------- scenes: generic vs specialised
def format_scene_json(pairs: Sequence[ScenePair]) -> str:
    """``{"results": [...]}``: each entry is the generic result's object (as :func:`format_json`)
    with ``specialised`` (the same keys as ``counts``) and ``removed`` after ``counts``, and
    ``scene``, ``specialised_fits``, ``fixed_uniforms``, ``specialised_diagnostics`` at the end."""
    return json.dumps({"results": [_scene_json(g, s) for g, s in pairs]}, indent=2, ensure_ascii=False)


def _scene_json(generic: BudgetResult, special: BudgetResult) -> dict:
    base, other = _result_json(generic), _result_json(special)
    entry = {}
    for key, value in base.items():
        entry[key] = value
        if key == "counts":
            entry["specialised"] = other["counts"]
            entry["removed"] = list(special.removed)
    entry["scene"] = generic.scene
    entry["specialised_fits"] = special.fits
    entry["fixed_uniforms"] = {name: _json_value(v) for name, v in special.fixed_uniforms.items()}
    entry["specialised_diagnostics"] = [d for d in other["diagnostics"] if d not in base["diagnostics"]]
    return entry


def _json_value(value):
    return list(value) if isinstance(value, tuple) else value


def format_scene_text(pairs: Sequence[ScenePair], removed_limit: int = 12) -> str:
    """Per scene: generic | specialised | delta | limit for every count, what specialisation
    removed (at most ``removed_limit`` items, then a count) and a verdict line for each build."""
    parts = [_scene_text(g, s, removed_limit) for g, s in pairs]
    fit = sum(1 for _, s in pairs if s.fits)
    noun = "scene" if len(pairs) == 1 else "scenes"
    parts.append(f"{len(pairs)} {noun}: {fit} fit once specialised, {len(pairs) - fit} do not")
    return "\n\n".join(parts) + "\n"


def _scene_text(generic: BudgetResult, special: BudgetResult, removed_limit: int) -> str:
    head = f"{generic.scene}: {generic.file}" if generic.scene != generic.file else f"{generic.scene}"
    lines = [f"{head}: {generic.profile} ({_reason_text(generic.profile_reason)})"]
    if special.fixed_uniforms:
        fixed = ", ".join(f"{n} = {format_value(v)}" for n, v in special.fixed_uniforms.items())
        lines.append(f"  fixed by the scene: {fixed}")
    if generic.counts is not None or special.counts is not None:
        lines.append(_pair_table(generic, special))
    if special.removed:
        lines.append("  removed by specialisation:")
        lines += [f"    {item}" for item in special.removed[:removed_limit]]
        if len(special.removed) > removed_limit:
            lines.append(f"    ... and {len(special.removed) - removed_limit} more")
    elif generic.counts is not None and special.counts is not None:
        lines.append("  removed by specialisation: nothing")
    lines.append("  generic:     " + _verdict(generic).strip())
    lines.append("  specialised: " + _verdict(special).strip())
    return "\n".join(lines)


def _pair_table(generic: BudgetResult, special: BudgetResult) -> str:
    limits = _limits(generic.profile)
    rows = [("count", "generic", "specialised", "delta", "limit", "")]
    for key, attr, lim, label in ROWS:
        g, s = (_count_cell(r, attr, key) for r in (generic, special))
        delta = _delta(generic, special, attr)
        limit = getattr(limits, lim) if limits is not None else None
        mark = "" if special.counts is None else (BAD_MARK if key in {v.key for v in special.violations} else OK_MARK)
        rows.append((label, g, s, delta, "-" if limit is None else str(limit), mark))
    widths = [max(len(r[i]) for r in rows) for i in range(5)]
    return "\n".join(
        f"  {label:<{widths[0]}}  {g:>{widths[1]}}  {s:>{widths[2]}}  {d:>{widths[3]}}  {lim:>{widths[4]}}  {mark}".rstrip()
        for label, g, s, d, lim, mark in rows
    )


def _count_cell(result: BudgetResult, attr: str, key: str) -> str:
    """A count, 'unbounded' for an unbounded executed count, '-' if not counted; a ✗ marks a
    count over its limit."""
    if result.counts is None:
        return "-"
    used = getattr(result.counts, attr)
    text = "unbounded" if used is None else str(used)
    return text + (" " + BAD_MARK if key in {v.key for v in result.violations} else "")


def _delta(generic: BudgetResult, special: BudgetResult, attr: str) -> str:
    if generic.counts is None or special.counts is None:
        return ""
    g, s = getattr(generic.counts, attr), getattr(special.counts, attr)
    if g is None or s is None:
        return "" if g == s else ("bounded" if g is None else "unbounded")
    return f"{s - g:+d}" if s != g else "0"


def format_value(value: Any) -> str:
    """A uniform value as the report shows it: ``0.05``, ``true``, ``(1, 0.96, 0.9)``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (tuple, list)):
        return "(" + ", ".join(format_value(v) for v in value) + ")"
    return f"{value:g}" if isinstance(value, float) else str(value)


# ---------------------------------------------------------------- Markdown (a pull-request comment)
def format_markdown(results: Sequence[BudgetResult]) -> str:
    """A table with a row per shader and profile (each count as ``used / limit``, marked ✗ over
    the limit or "ignored" when a suppression accepts it), the summary line and the table of findings, ready to post on a pull request."""
    header = ["shader", "profile", *(label for _, _, _, label in ROWS), "result"]
    lines = ["## smcheck budget", "", "| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for result in results:
        cells = [f"`{findings.markdown_cell(findings.display_path(result.file))}`", result.profile,
                 *_markdown_counts(result), findings.markdown_cell(_verdict(result).strip())]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", _summary(results), "", findings.format_markdown_findings(findings_of(results))]
    return "\n".join(lines)


def _markdown_counts(result: BudgetResult) -> list[str]:
    if result.counts is None:
        return ["-"] * len(ROWS)
    cells = []
    for _, used, limit, mark in _table_rows(result):
        cell = f"{used} / {limit}" if limit != "-" else used
        cells.append(cell if mark == OK_MARK else f"{cell} {mark}")
    return cells


# ---------------------------------------------------------------- findings for CI formats
def findings_of(results: Sequence[BudgetResult]) -> list[findings.Finding]:
    """Each result's diagnostics with its file, once (a shader checked against several profiles
    has its front end's warnings in each result)."""
    out = dict.fromkeys((r.file, d) for r in results for d in r.diagnostics)
    return list(out)


def suppressed_of(results: Sequence[BudgetResult]) -> list[tuple[str, Diagnostic, str]]:
    out = dict.fromkeys((r.file, d, kind) for r in results for d, kind in r.suppressed)
    return list(out)


def format_results(results: Sequence[BudgetResult], fmt: str, baseline: Baseline | None = None) -> str:
    """The report of ``results`` in the format ``fmt`` (one of :data:`smcheck.findings.FORMATS`);
    text and Markdown end with the table of ``baseline``'s overruns against this run."""
    if fmt == "json":
        return format_json(results) + "\n"
    if fmt == "sarif":
        return findings.format_sarif(findings_of(results), suppressed_of(results)) + "\n"
    if fmt == "github":
        lines = findings.format_github(findings_of(results))
        return lines + "\n" if lines else ""
    rows = deltas(results, baseline) if baseline is not None else None
    if fmt == "markdown":
        return format_markdown(results) + (_markdown_deltas(rows, baseline) if rows else "") + "\n"
    return format_text(results) + (_text_deltas(rows, baseline) + "\n" if rows else "") + "\n"


def _delta_cells(delta: Delta) -> tuple[str, str, str, str, str, str]:
    def number(n: int | None) -> str:
        return "-" if n is None else str(n)

    known = delta.now is not None and delta.recorded is not None
    change = (f"{delta.now - delta.recorded:+d}" if delta.now != delta.recorded else "0") if known else ""
    return (delta.file, delta.profile, delta.code, number(delta.recorded), number(delta.now), change)


def _text_deltas(rows: Sequence[Delta], baseline: Baseline) -> str:
    table = [("shader", "profile", "code", "baseline", "now", "delta", ""),
             *(_delta_cells(d) + (d.status,) for d in rows)]
    widths = [max(len(r[i]) for r in table) for i in range(6)]
    lines = [f"\nbaseline {baseline.path}:"]
    for file, profile, code, recorded, now, change, status in table:
        lines.append(f"  {file:<{widths[0]}}  {profile:<{widths[1]}}  {code:<{widths[2]}}  {recorded:>{widths[3]}}  "
                     f"{now:>{widths[4]}}  {change:>{widths[5]}}  {status}".rstrip())
    return "\n".join(lines)


def _markdown_deltas(rows: Sequence[Delta], baseline: Baseline) -> str:
    lines = ["", "", f"### baseline `{findings.markdown_cell(str(baseline.path))}`", "",
             "| shader | profile | code | baseline | now | delta | status |", "|---|---|---|---|---|---|---|"]
    for d in rows:
        file, profile, code, recorded, now, change = _delta_cells(d)
        lines.append(f"| `{findings.markdown_cell(file)}` | {profile} | `{code}` | {recorded} | {now} | {change} | {d.status} |")
    return "\n".join(lines)


# ---------------------------------------------------------------- checking a project
def check_files(
    paths: Sequence[str | Path],
    profile: str | None = None,
    defines: Mapping[str, str] | None = None,
    config: Config = NO_CONFIG,
) -> list[BudgetResult]:
    """Each shader against each profile it gets, with the configuration's defines under
    ``defines`` and its suppressions and the shader's own applied."""
    return [result for path in paths for result in check_shader(path, profile, defines, config)]


def check_shader(path: str | Path, profile: str | None = None, defines: Mapping[str, str] | None = None,
                 config: Config = NO_CONFIG) -> list[BudgetResult]:
    """One shader's results (one per profile it gets), as :func:`check_files`."""
    settings = config.settings_for(path)
    merged = {**settings.defines, **(defines or {})}
    group = []
    for name, reason in profile_plan(path, profile, settings):
        group.append(budget.check_file(path, name, merged))
        if reason is not None:
            group[-1].profile_reason = reason
    apply_suppressions(group, settings)
    return group


def profile_plan(path: str | Path, profile: str | None, settings: FileSettings) -> list[tuple[str | None, str | None]]:
    """(profile, reason) for each check of ``path``: ``--profile``; else an override's profiles;
    else the shader's own choice (comment, folder), falling back to the configuration's
    ``profile`` before the built-in default.  None: let the pipeline choose / keep its reason."""
    if profile is not None:
        return [(profile, None)]
    if settings.profiles:
        return [(name, "configuration") for name in settings.profiles]
    if settings.default_profiles and _own_choice(path) == "default":
        return [(name, "configuration") for name in settings.default_profiles]
    return [(None, None)]


def _own_choice(path: str | Path) -> str | None:
    """Why the pipeline would pick the shader's profile by itself (None: the file is unreadable,
    which the check reports)."""
    from smcheck.pipeline import select_profile

    try:
        text = Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return None
    return select_profile(path, text).reason


def apply_suppressions(group: Sequence[BudgetResult], settings: FileSettings) -> None:
    """Move the diagnostics that a comment in the shader or the configuration ignores into
    ``suppressed`` (with their violations), and add the suppressions' own warnings once."""
    if not group:
        return
    found = Suppressions.collect(group[0].sources, settings.ignore)
    for result in group:
        result.diagnostics, result.suppressed = found.split(result.diagnostics)
        ignored = _ignored_codes(result)
        result.violations = [v for v in result.violations if budget_code(v.key) not in ignored]
    group[0].diagnostics += found.warnings()


# ---------------------------------------------------------------- the CLI's entries
def cmd_budget_files(
    paths: Sequence[str | Path],
    profile: str | None = None,
    defines: Mapping[str, str] | None = None,
    fmt: str = "text",
    stderr: TextIO | None = None,
    config: Config = NO_CONFIG,
    baseline: Baseline | None = None,
    write_baseline: str | Path | None = None,
) -> tuple[str, int]:
    """What ``smcheck budget FILE...`` prints on stdout, and its exit code (0 when every shader
    fits, else 1).  Diagnostics, located and with caret excerpts, go to ``stderr`` (default
    ``sys.stderr``); the JSON, SARIF, GitHub and Markdown reports also carry them.

    ``baseline`` holds the accepted overruns (:mod:`smcheck.d3d9.baseline`);
    ``write_baseline`` records this run's overruns there instead of failing on them (exit 0
    unless a shader has other errors, which leave the file as it was).
    """
    stderr = stderr if stderr is not None else sys.stderr
    results: list[BudgetResult] = []
    for path in paths:  # diagnostics appear as each shader is checked
        group = check_shader(path, profile, defines, config)
        if baseline is not None:
            apply_baseline(group, baseline)
        for result in group:
            for diag in result.diagnostics:
                print(format_diagnostic(diag, result.sources), file=stderr)
        results += group
    if write_baseline is not None:
        return format_results(results, fmt), _write_baseline(results, Path(write_baseline), stderr)
    return format_results(results, fmt, baseline), 0 if all(r.fits for r in results) else 1


def _write_baseline(results: Sequence[BudgetResult], path: Path, stderr: TextIO) -> int:
    """Record the overruns of ``results`` in ``path``: exit 0, or 1 (nothing written) when a
    shader has errors a baseline cannot hold."""
    from smcheck.output import replace_files, text_writer

    unusable = [r.file for r in results if not r.compiled or any(
        d.severity == "error" and not (d.code or "").startswith(BUDGET_PREFIX) for d in r.diagnostics)]
    if unusable:
        print(f"smcheck: error: {path} not written: {', '.join(unusable)} "
              f"{'has' if len(unusable) == 1 else 'have'} errors that are not budget overruns", file=stderr)
        return 1
    replace_files([(path, text_writer(baseline_text(results, path)))])
    overruns = sum(len(r.violations) for r in results)
    print(f"smcheck: wrote {path}: {overruns} overrun{'s' if overruns != 1 else ''} accepted", file=stderr)
    return 0


def cmd_budget_scene(
    scene_path: str | Path | Sequence[str | Path],
    profile: str | None = None,
    defines: Mapping[str, str] | None = None,
    fmt: str = "text",
    stderr: TextIO | None = None,
) -> tuple[str, int]:
    """What ``smcheck budget --scene`` prints on stdout, and its exit code.

    Exit 0 when every scene's specialised shader fits, 1 when one does not (or has errors),
    2 for a usage error (an unknown profile, an unknown format, a scene path that does not
    exist).  Diagnostics, located and with caret excerpts, go to ``stderr`` (default
    ``sys.stderr``), as for ``smcheck budget``; the JSON report also carries them.
    """
    stderr = stderr if stderr is not None else sys.stderr
    paths = [scene_path] if isinstance(scene_path, (str, Path)) else list(scene_path)
    if fmt not in findings.FORMATS:
        return f"smcheck: error: unknown format {fmt!r} ({', '.join(findings.FORMATS)})\n", 2
    from smcheck.shipped import resolve_name

    missing = [p for p in paths if not resolve_name(str(p)).exists()]
    if missing or not paths:
        return f"smcheck: error: {missing[0] if missing else '--scene'}: no such scene file\n", 2
    try:
        pairs = [budget.check_scene(p, profile, defines) for p in paths]
    except SmcheckError as exc:  # an unknown explicit profile
        return "".join(f"smcheck: error: {d.message}\n" for d in exc.diagnostics), 2
    for generic, special in pairs:
        printed = set()
        for diag in [*generic.diagnostics, *special.diagnostics]:
            if diag not in printed:
                printed.add(diag)
                print(format_diagnostic(diag, special.sources), file=stderr)
    return format_scene_results(pairs, fmt), 0 if all(special.fits for _, special in pairs) else 1


def format_scene_results(pairs: Sequence[ScenePair], fmt: str) -> str:
    """The ``--scene`` report in the format ``fmt``; SARIF, GitHub and Markdown report the findings
    of both builds (a scene's verdict is its specialised build's)."""
    if fmt == "json":
        return format_scene_json(pairs)
    if fmt in ("sarif", "github"):
        return format_results([r for pair in pairs for r in pair], fmt)
    if fmt == "markdown":
        return format_markdown([special for _, special in pairs]) + "\n"
    return format_scene_text(pairs)
