"""Budget baselines: accept the overruns a project has today, fail on new ones and on growth.

``smcheck budget --write-baseline budgets.json`` records every budget overrun (shader, profile,
code, count and limit); ``smcheck budget --baseline budgets.json`` then accepts a recorded
overrun while its count stays at or below the recorded one.  A new overrun, or one whose count
grew, fails as before, with a note saying what the baseline holds; :func:`deltas` compares each
recorded overrun with today's count for the report's table.  Files are named relative to the
baseline's folder, so the file means the same from any working folder.

    >>> entry = Entry("a.frag", "ps_2_0", "E-budget-arithmetic", 80, 64)
    >>> Baseline({entry.key: entry}).accepts(entry.key, 80), Baseline({entry.key: entry}).accepts(entry.key, 81)
    (True, False)

Nothing here imports numpy.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Sequence

from smcheck.d3d9.budget import BudgetResult
from smcheck.diagnostics import Diagnostic, SmcheckError, Span
from smcheck.rules import BUDGET_RULES, budget_code

FORMAT_KEY = "smcheck_baseline"
FORMAT_VERSION = 1


@dataclass(frozen=True)
class Entry:
    file: str  # relative to the baseline's folder, '/' separators
    profile: str
    code: str
    used: int | None  # None: a feature the profile lacks, or an unbounded count
    limit: int | None

    @property
    def key(self) -> tuple[str, str, str]:
        return (self.file, self.profile, self.code)


@dataclass
class Baseline:
    entries: dict[tuple[str, str, str], Entry] = field(default_factory=dict)
    path: Path = Path("baseline.json")  # where it is (or will be) written; names are relative to its folder

    def accepts(self, key: tuple[str, str, str], used: int | None) -> bool:
        entry = self.entries.get(key)
        if entry is None:
            return False
        return entry.used is None or (used is not None and used <= entry.used)

    def name(self, file: str) -> str:
        """``file`` as the baseline names it."""
        path = Path(file).resolve()
        try:
            return path.relative_to(self.path.parent.resolve()).as_posix()
        except ValueError:
            return path.as_posix()


def read_baseline(path: str | Path) -> Baseline:
    """The baseline in ``path``; a file that is not one is a located SmcheckError (E-baseline)."""
    from smcheck.frontend.load import read_text_file

    path = Path(path)
    text = read_text_file(path, "baseline")
    try:
        data = json.loads(text)
        if not isinstance(data, dict) or data.get(FORMAT_KEY) != FORMAT_VERSION:
            raise ValueError(f"expected an object with \"{FORMAT_KEY}\": {FORMAT_VERSION} (written by --write-baseline)")
        entries = [_entry(e) for e in data["overruns"]]
    except json.JSONDecodeError as exc:
        raise SmcheckError.at(Span(str(path), exc.lineno, exc.colno), f"not JSON: {exc.msg}", "E-baseline") from None
    except KeyError as exc:
        raise SmcheckError.at(Span(str(path), 1, 1), f"not a smcheck baseline: missing key {exc}", "E-baseline") from None
    except (ValueError, TypeError) as exc:
        raise SmcheckError.at(Span(str(path), 1, 1), f"not a smcheck baseline: {exc}", "E-baseline") from None
    return Baseline({e.key: e for e in entries}, path)


def _entry(item: object) -> Entry:
    if not isinstance(item, dict):
        raise ValueError("each overrun is an object")
    entry = Entry(item["file"], item["profile"], item["code"], item["used"], item["limit"])
    if not all(isinstance(v, str) for v in (entry.file, entry.profile, entry.code)) or not all(
            v is None or (isinstance(v, int) and not isinstance(v, bool)) for v in (entry.used, entry.limit)):
        raise ValueError(f"overrun {item}: file, profile and code are strings, used and limit integers or null")
    return entry


def apply_baseline(group: Sequence[BudgetResult], baseline: Baseline) -> None:
    """Move each overrun the baseline accepts into ``suppressed`` (kind ``external``) with its
    violation; an overrun it does not accept gets a note with the recorded count."""
    for result in group:
        accepted = set()
        for v in result.violations:
            key = (baseline.name(result.file), result.profile, budget_code(v.key))
            if baseline.accepts(key, v.used):
                accepted.add(key[2])
        kept = []
        for diag in result.diagnostics:
            if diag.code in accepted:
                result.suppressed.append((diag, "external"))
                continue
            entry = baseline.entries.get((baseline.name(result.file), result.profile, diag.code or ""))
            kept.append(_with_recorded(diag, entry, baseline.path) if entry is not None else diag)
        result.diagnostics = kept
        result.violations = [v for v in result.violations if budget_code(v.key) not in accepted]


def _with_recorded(diag: Diagnostic, entry: Entry, path: Path) -> Diagnostic:
    note = Diagnostic("note", diag.span, f"the baseline {path} accepts up to {entry.used}")
    return replace(diag, notes=(*diag.notes, note))


def baseline_text(results: Sequence[BudgetResult], path: Path) -> str:
    """The baseline of ``results``' overruns, to be written to ``path``."""
    base = Baseline(path=path)
    entries = sorted({
        Entry(base.name(r.file), r.profile, budget_code(v.key), v.used, v.limit)
        for r in results for v in r.violations
    }, key=lambda e: e.key)
    data = {FORMAT_KEY: FORMAT_VERSION, "overruns": [
        {"file": e.file, "profile": e.profile, "code": e.code, "used": e.used, "limit": e.limit} for e in entries]}
    return json.dumps(data, indent=2) + "\n"


@dataclass(frozen=True)
class Delta:
    """A recorded overrun against this run: ``status`` is 'accepted' (still over, not grown),
    'grew' (fails), 'fixed' (within the limit now: --write-baseline tightens the file) or
    'not counted' (the shader has errors)."""

    file: str
    profile: str
    code: str
    recorded: int | None
    now: int | None
    status: str


def deltas(results: Sequence[BudgetResult], baseline: Baseline) -> list[Delta]:
    """Each recorded overrun of the shaders and profiles in ``results`` (after
    :func:`apply_baseline`), in the baseline's order."""
    checked = {(baseline.name(r.file), r.profile): r for r in results}
    return [_delta(checked[e.file, e.profile], e) for e in sorted(baseline.entries.values(), key=lambda e: e.key)
            if (e.file, e.profile) in checked]


_COUNT_OF_CODE = {budget_code(key): key for key in BUDGET_RULES}


def _delta(result: BudgetResult, entry: Entry) -> Delta:
    def delta(now: int | None, status: str) -> Delta:
        return Delta(entry.file, entry.profile, entry.code, entry.used, now, status)

    if result.counts is None:
        return delta(None, "not counted")
    now = getattr(result.counts, _COUNT_OF_CODE.get(entry.code, ""), None)
    failing = {budget_code(v.key) for v in result.violations}
    over = failing | {d.code for d, _ in result.suppressed}
    if entry.code not in over:
        return delta(now, "fixed")
    return delta(now, "grew" if entry.code in failing else "accepted")
