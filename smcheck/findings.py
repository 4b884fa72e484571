"""Diagnostics as CI findings: SARIF 2.1.0, GitHub Actions workflow commands, a Markdown table.

``smcheck parse`` and ``smcheck budget`` hand their diagnostics here, each with the shader file
it belongs to (a diagnostic without a location is reported on that file).  File names are
written relative to the working folder, as code-scanning services and GitHub expect them.

* :func:`format_sarif`: one run, ``tool.driver`` with the rules (:mod:`smcheck.rules`) the
  results name, one result per diagnostic; columns count Unicode code points, as smcheck's do.
* :func:`format_github`: ``::error file=…,line=…,col=…,title=…::message`` lines, escaped as
  GitHub requires (``%``, CR and LF everywhere; also ``:`` and ``,`` in properties).
* :func:`format_markdown_findings`: a table for a pull-request comment.

    >>> from smcheck.diagnostics import Diagnostic, Span
    >>> found = [("a.frag", Diagnostic("error", Span("a.frag", 3, 7), "100% over: a, b", "E-budget-total"))]
    >>> print(format_github(found))
    ::error file=a.frag,line=3,col=7,title=smcheck E-budget-total::100%25 over: a, b

Nothing here imports numpy.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Sequence
from urllib.parse import quote

from smcheck import __version__
from smcheck.diagnostics import Diagnostic, Span
from smcheck.rules import UNCODED, describe

#: The report formats of ``smcheck parse`` and ``smcheck budget``.
FORMATS = ("text", "json", "sarif", "github", "markdown")

#: (shader file, diagnostic): the file names the diagnostic's artifact when it has no span.
Finding = tuple[str, Diagnostic]

SARIF_SCHEMA = "https://docs.oasis-open.org/sarif/sarif/v2.1.0/errata01/os/schemas/sarif-schema-2.1.0.json"
SARIF_VERSION = "2.1.0"


def display_path(file: str) -> str:
    """``file`` relative to the working folder with ``/`` separators when it lies inside it,
    else absolute."""
    path = Path(file).resolve()
    try:
        return path.relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return path.as_posix()


def rule_id(diag: Diagnostic) -> str:
    return diag.code or UNCODED


# ---------------------------------------------------------------- SARIF
def format_sarif(findings: Sequence[Finding], suppressed: Sequence[tuple[str, Diagnostic, str]] = ()) -> str:
    """The SARIF 2.1.0 log of ``findings`` (one run of smcheck).  ``suppressed`` findings, each
    with the kind of its suppression (``inSource``: a comment, ``external``: the configuration),
    are results too, marked suppressed, as code-scanning services expect."""
    everything = [*findings, *((file, d) for file, d, _ in suppressed)]
    rule_ids = sorted({rule_id(d) for _, d in everything})
    index = {rid: n for n, rid in enumerate(rule_ids)}
    results = [_sarif_result(file, d, index) for file, d in findings]
    results += [{**_sarif_result(file, d, index), "suppressions": [{"kind": kind}]} for file, d, kind in suppressed]
    run = {
        "tool": {"driver": {
            "name": "smcheck",
            "version": __version__,
            "rules": [_sarif_rule(rid, everything) for rid in rule_ids],
        }},
        "columnKind": "unicodeCodePoints",
        "results": results,
    }
    log = {"version": SARIF_VERSION, "$schema": SARIF_SCHEMA, "runs": [run]}
    return json.dumps(log, indent=2, ensure_ascii=False)


def _sarif_rule(rid: str, findings: Sequence[Finding]) -> dict:
    severity = next(d.severity for _, d in findings if rule_id(d) == rid)
    return {
        "id": rid,
        "shortDescription": {"text": describe(rid)},
        "defaultConfiguration": {"level": _sarif_level(severity)},
    }


def _sarif_level(severity: str) -> str:
    return {"error": "error", "warning": "warning"}.get(severity, "note")


def _sarif_result(file: str, diag: Diagnostic, index: dict[str, int]) -> dict:
    result = {
        "ruleId": rule_id(diag),
        "ruleIndex": index[rule_id(diag)],
        "level": _sarif_level(diag.severity),
        "message": {"text": diag.message},
        "locations": [_sarif_location(diag.span, file)],
    }
    related = [n for n in diag.notes if n.span is not None]
    if related:
        result["relatedLocations"] = [
            {**_sarif_location(n.span, file), "id": i, "message": {"text": n.message}} for i, n in enumerate(related)]
    return result


def _sarif_location(span: Span | None, file: str) -> dict:
    shown = display_path(span.file if span else file)
    artifact = {"uri": quote(shown) if not Path(shown).is_absolute() else Path(shown).as_uri()}
    if not Path(shown).is_absolute():
        artifact["uriBaseId"] = "%SRCROOT%"
    physical: dict = {"artifactLocation": artifact}
    if span is not None:
        end_line, end_column = span.end()
        physical["region"] = {"startLine": span.line, "startColumn": span.column,
                              "endLine": end_line, "endColumn": end_column}
    return {"physicalLocation": physical}


# ---------------------------------------------------------------- GitHub Actions
def escape_data(text: str) -> str:
    """A workflow command's message: ``%``, CR and LF escaped."""
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def escape_property(text: str) -> str:
    """A workflow command's property value: as :func:`escape_data`, and ``:`` and ``,``."""
    return escape_data(text).replace(":", "%3A").replace(",", "%2C")


_GITHUB_COMMAND = {"error": "error", "warning": "warning", "note": "notice"}


def format_github(findings: Sequence[Finding]) -> str:
    """One workflow command per finding (an annotation on the file and line); notes follow
    the message on their own lines."""
    return "\n".join(_github_line(file, d) for file, d in findings)


def _github_line(file: str, diag: Diagnostic) -> str:
    properties = [("file", display_path(diag.span.file if diag.span else file))]
    span = diag.span
    if span is not None:
        properties += [("line", str(span.line)), ("col", str(span.column))]
        if span.end_line is not None and span.end_line != span.line:
            properties.append(("endLine", str(span.end_line)))
        elif span.end_column is not None:
            properties.append(("endColumn", str(span.end_column)))
    properties.append(("title", f"smcheck {diag.code}" if diag.code else "smcheck"))
    message = "\n".join([diag.message, *(n.headline() for n in diag.notes)])
    props = ",".join(f"{k}={escape_property(v)}" for k, v in properties)
    return f"::{_GITHUB_COMMAND[diag.severity]} {props}::{escape_data(message)}"


# ---------------------------------------------------------------- Markdown
def markdown_cell(text: str) -> str:
    """Text safe inside a Markdown table cell (``|`` escaped, one line)."""
    return text.replace("\\", "\\\\").replace("|", "\\|").replace("\r", " ").replace("\n", " ")


def format_markdown_findings(findings: Sequence[Finding]) -> str:
    """A table of the findings (location, severity, code, message), or a line saying none."""
    if not findings:
        return "No findings."
    lines = ["| location | severity | code | message |", "|---|---|---|---|"]
    for file, d in findings:
        where = display_path(d.span.file if d.span else file) + (f":{d.span.line}:{d.span.column}" if d.span else "")
        lines.append(f"| `{markdown_cell(where)}` | {d.severity} | `{rule_id(d)}` | {markdown_cell(d.message)} |")
    return "\n".join(lines)


# ---------------------------------------------------------------- smcheck parse
#: One shader of ``smcheck parse``: its file, whether the front end accepted it, the diagnostics
#: it reports and those a suppression ignored (with the suppression's kind).
Checked = tuple[str, bool, Sequence[Diagnostic], Sequence[tuple[Diagnostic, str]]]


def format_parse_report(checked: Sequence[Checked], fmt: str) -> str:
    """The machine formats of ``smcheck parse`` (its text is the ``FILE: ok`` lines)."""
    found = [(file, d) for file, _, diags, _ in checked for d in diags]
    if fmt == "json":
        results = [{"file": file, "ok": ok, "diagnostics": [d.to_json() for d in diags]}
                   for file, ok, diags, _ in checked]
        return json.dumps({"results": results}, indent=2, ensure_ascii=False) + "\n"
    if fmt == "sarif":
        return format_sarif(found, [(file, d, kind) for file, _, _, ignored in checked for d, kind in ignored]) + "\n"
    if fmt == "github":
        return format_github(found) + "\n" if found else ""
    failed = sum(1 for _, ok, _, _ in checked if not ok)
    noun = "shader" if len(checked) == 1 else "shaders"
    summary = f"{len(checked)} {noun}: {len(checked) - failed} ok, {failed} with errors"
    return "\n".join(["## smcheck parse", "", summary, "", format_markdown_findings(found)]) + "\n"
