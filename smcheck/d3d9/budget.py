"""The budget report behind ``smcheck budget``: does each shader fit its D3D9 profile?

:func:`check_file` runs the front end, lowers to IR for the chosen profile, counts it
(``cost.count``) and compares with the limits (``cost.fits``), returning a :class:`BudgetResult`.
Front-end and lowering errors become the result's diagnostics (``fits`` is then false), never
exceptions.  :func:`render_text` and :func:`render_json` format a list of results.

:func:`check_scene` is ``smcheck budget --scene``: a scene's shader counted generically and
specialised on the scene's uniforms (docs/specialisation.md), formatted side by side by
:func:`render_scene_text` / :func:`render_scene_json`; :func:`cmd_budget_scene` is the CLI's entry.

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

from smcheck.d3d9.cost import Counts, Violation, count_or_error, fits
from smcheck.diagnostics import Diagnostic, SmcheckError, Span
from smcheck.d3d9.profiles import PROFILE_NAMES, get_profile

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
    # set by check_scene only: the scene file, the uniforms it fixed (specialised result) and
    # what specialising on them removed (specialise.removed_by_specialisation)
    scene: str | None = None
    fixed_uniforms: dict = field(default_factory=dict)
    removed: list[str] = field(default_factory=list)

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


def select_scene_profile(scene, text: str, explicit: str | None = None) -> tuple[str, str]:
    """``(profile, reason)`` for a scene's shader: ``explicit``, else the scene's ``profile`` key
    (reason ``'scene'``), else :func:`select_profile`'s rules for the shader file."""
    if explicit is None and scene.profile is not None:
        return scene.profile, "scene"
    return select_profile(scene.shader_path, text, explicit)


def check_file(
    path: str | Path, profile: str | None = None, defines: Mapping[str, str] | None = None
) -> BudgetResult:
    """Front end, lowering and counting of one shader file against its profile."""
    from smcheck.frontend.load import load_shader

    frontend = load_shader(path, defines)
    text = frontend.sources.get(frontend.filename, "")
    name, reason = select_profile(path, text, profile)
    result = BudgetResult(str(path), name, reason, sources=dict(frontend.sources))
    if name not in PROFILE_NAMES:  # from the comment: point at it
        result.diagnostics.append(unknown_profile_in_comment(frontend.filename, text, name))
        return result
    result.diagnostics.extend(frontend.sink.items)
    if not frontend.ok:
        return result
    return _compile_and_count(frontend, result)[0]


def _compile_and_count(frontend, result: BudgetResult, constants: dict | None = None):
    """Lower ``frontend`` for ``result.profile`` (specialised on ``constants``) and count it.

    Returns ``(result, program)``; the program is None when lowering failed (the errors are
    then in ``result.diagnostics``).
    """
    from smcheck.pipeline import compile_program

    try:
        program = compile_program(frontend, result.profile, constants=constants)
    except SmcheckError as exc:
        result.diagnostics.extend(d for d in exc.diagnostics if d not in result.diagnostics)
        return result, None
    finally:
        result.diagnostics.extend(d for d in frontend.sink.items if d not in result.diagnostics)
    if any(d.severity == "error" for d in result.diagnostics):
        return result, None
    return check_program(program, result.profile, result, where=_main_span(frontend.unit)), program


def _main_span(unit) -> Span | None:
    """Where a whole-shader limit is reported: the name of ``main`` (as compilers point at the
    function whose frame or body is too large)."""
    from smcheck.frontend.glsl_ast import FunctionDecl

    for decl in unit.decls if unit is not None else ():
        if isinstance(decl, FunctionDecl) and decl.name == "main" and decl.body is not None:
            return decl.name_span or decl.span
    return None


def check_program(program, profile: str, result: BudgetResult | None = None,
                  where: Span | None = None) -> BudgetResult:
    """Count an already lowered ``ir.Program``; ``result`` carries the file's diagnostics so far.

    ``where`` locates the limits of the whole shader (slot totals, temps), which have no line
    of their own; limits with a source line (a dependent read, a feature) keep theirs.
    """
    if result is None:
        result = BudgetResult(program.file, profile, "option")
    try:
        result.counts = count_or_error(program, profile)
    except SmcheckError as exc:
        result.diagnostics.extend(exc.diagnostics)
        return result
    result.violations = fits(result.counts, profile)
    result.diagnostics.extend(
        Diagnostic("error", v.span or where, v.message, code=f"E-budget-{v.key.replace('_', '-')}")
        for v in result.violations
    )
    return result


def unknown_profile_in_comment(filename: str, text: str, name: str) -> Diagnostic:
    """The error for a ``// smcheck: profile=NAME`` comment naming no profile, at ``NAME``."""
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
    return {"option": "from --profile", "comment": "from the smcheck comment", "scene": "from the scene",
            "default": "default"}.get(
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


# ---------------------------------------------------------------- scenes: generic vs specialised
def check_scene(
    scene_path: str | Path, profile: str | None = None, defines: Mapping[str, str] | None = None
) -> tuple[BudgetResult, BudgetResult]:
    """``(generic, specialised)`` budgets of a scene's shader (docs/specialisation.md).

    Both are compiled with the scene's ``[defines]`` and ``defines`` on top (macros are
    compile-time, so the generic build takes them too).  The specialised build also turns every
    uniform the scene gives a value into a constant.  Profile: ``profile``, else the scene's
    ``profile`` key, else :func:`select_profile`'s rules (:func:`select_scene_profile`).  A scene that
    does not load gives two uncounted results carrying its located diagnostics; a scene that
    does not match its shader's interface leaves the generic result counted and the specialised
    one uncounted.
    """
    from smcheck.frontend.load import load_shader, shader_interface
    from smcheck.scene.schema import load_scene, validate_against_shader
    from smcheck.d3d9.scene_budget import removed_by_specialisation, scene_constants, scene_defines

    try:
        scene = load_scene(scene_path)
    except SmcheckError as exc:
        return _unloadable_scene(scene_path, profile, exc.diagnostics)
    frontend = load_shader(scene.shader_path, scene_defines(scene, defines))
    text = frontend.sources.get(frontend.filename, "")
    name, reason = select_scene_profile(scene, text, profile)
    sources = {**frontend.sources, str(scene.path): _read_text(scene.path)}
    shown = _display_path(scene.shader_path)
    generic, special = (BudgetResult(shown, name, reason, sources=dict(sources), scene=str(scene.path)) for _ in range(2))
    special.fixed_uniforms = scene_constants(scene)
    for result in (generic, special):
        result.diagnostics.extend(frontend.sink.items)
    if not frontend.ok:
        return generic, special
    special.diagnostics.extend(validate_against_shader(scene, *shader_interface(frontend.unit)))
    generic, generic_program = _compile_and_count(frontend, generic)
    if any(d.severity == "error" for d in special.diagnostics):
        return generic, special
    special, special_program = _compile_and_count(frontend, special, special.fixed_uniforms)
    if generic_program is not None and special_program is not None:
        special.removed = removed_by_specialisation(
            generic_program, special_program, generic.counts.line_slots, special.counts.line_slots, sources)
    return generic, special


def _unloadable_scene(scene_path, profile, diagnostics) -> tuple[BudgetResult, BudgetResult]:
    name = profile if profile is not None else DEFAULT_PROFILE
    reason = "option" if profile is not None else "default"
    sources = {str(scene_path): _read_text(scene_path)}
    return tuple(BudgetResult(str(scene_path), name, reason, diagnostics=list(diagnostics), sources=dict(sources),
                              scene=str(scene_path)) for _ in range(2))


def _display_path(path: Path) -> str:
    """``path`` relative to the working folder when it lies inside it (shipped shaders resolve to
    an absolute path), else as is."""
    try:
        return str(Path(path).relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def _read_text(path) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return ""


ScenePair = tuple[BudgetResult, BudgetResult]


def render_scene_json(pairs: Sequence[ScenePair]) -> str:
    """``{"results": [...]}``: each entry is the generic result's object (as :func:`render_json`)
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


def render_scene_text(pairs: Sequence[ScenePair], removed_limit: int = 12) -> str:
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
        from smcheck.d3d9.scene_budget import format_value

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
    limits = get_profile(generic.profile).limits if generic.profile in PROFILE_NAMES else None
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


def cmd_budget_scene(
    scene_path: str | Path | Sequence[str | Path],
    profile: str | None = None,
    defines: Mapping[str, str] | None = None,
    fmt: str = "text",
    stderr=None,
) -> tuple[str, int]:
    """What ``smcheck budget --scene`` prints on stdout, and its exit code.

    Exit 0 when every scene's specialised shader fits, 1 when one does not (or has errors),
    2 for a usage error (an unknown profile, an unknown format, a scene path that does not
    exist).  Diagnostics, located and with caret excerpts, go to ``stderr`` (default
    ``sys.stderr``), as for ``smcheck budget``; the JSON report also carries them.
    """
    import sys

    from smcheck.diagnostics import format_diagnostic

    stderr = stderr if stderr is not None else sys.stderr
    paths = [scene_path] if isinstance(scene_path, (str, Path)) else list(scene_path)
    if fmt not in ("text", "json"):
        return f"smcheck: error: unknown format {fmt!r} (text or json)\n", 2
    missing = [p for p in paths if not Path(p).exists()]
    if missing or not paths:
        return f"smcheck: error: {missing[0] if missing else '--scene'}: no such scene file\n", 2
    try:
        pairs = [check_scene(p, profile, defines) for p in paths]
    except SmcheckError as exc:  # an unknown explicit profile
        return "".join(f"smcheck: error: {d.message}\n" for d in exc.diagnostics), 2
    for generic, special in pairs:
        printed = set()
        for diag in [*generic.diagnostics, *special.diagnostics]:
            if diag not in printed:
                printed.add(diag)
                print(format_diagnostic(diag, special.sources), file=stderr)
    render = render_scene_json if fmt == "json" else render_scene_text
    return render(pairs), 0 if all(special.fits for _, special in pairs) else 1
