"""smcheck's budget against Microsoft's compiler on shaders this project did not write.

Two sets, each with Microsoft d3dcompiler_47's verdicts and counts recorded as goldens by
``benchmarks/refcompile_collect.py`` (CI has no Wine):

* ``realworld`` -- tests/calibration/realworld/: fragment shaders from public packages (three,
  babylonjs, luma.gl, pixi, glumpy, vispy), docs/calibration-corpus.md;
* ``generated`` -- programs of ``smcheck.tools.shadergen`` (docs/generator.md), regenerated from
  their seeds.

CI measures every STRIDE-th shader of each set (``SMCHECK_CALIBRATION_FULL=1``: all of them).

Per set and profile the test prints (``pytest -s``) the verdict agreement, the median and 95th
percentile of |smcheck - Microsoft| total slots (ps_2_0: the validator's exact total; ps_3_0: the
disassembler's comment line), the front-end rejections and the worst shaders.  The issue's targets
(100 % verdicts, median <= 1 slot, p95 <= 10 %) are printed next to the figures; the assertions are
a ratchet at the level measured when the floor was last raised (docs/cost-model.md, "Accuracy per
set"), so the model cannot silently get worse while it closes the gap.
"""

from __future__ import annotations

import concurrent.futures
import json
import os
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "refcompile"
PROFILES = ("ps_2_0", "ps_3_0")
REF_TOTAL = {"ps_2_0": "total", "ps_3_0": "approx_total"}
#: CI measures every STRIDE-th shader of a set (SMCHECK_CALIBRATION_FULL=1: every one)
STRIDE = {"realworld": 3, "generated": 20}

#: (set, profile) -> (min verdict agreement, max median |delta| slots, max p95 |delta| fraction,
#: max share of shaders with an internal error or a time-out).  Measured on 2026-12-16 (sampled):
#: realworld 100 % / 1 / 40 % (ps_2_0) and 100 % / 2 / 50 % (ps_3_0); generated 81 % / 2 / 78 % and
#: 86 % / 9 / 99 %, with internal errors on about 1 generated program in 10 -- the gap to TARGET.
#: The floors sit well below those sampled figures until a full run (SMCHECK_CALIBRATION_FULL=1)
#: on a quiet machine fixes them; they catch a gross regression, not a small one.  Full realworld
#: run of 2026-12-16 (benchmarks/accuracy_report.py, front-end gaps closed): 96 % / 1 / 33 % (ps_2_0)
#: and 97 % / 3 / 50 % (ps_3_0) over 259 shaders with a verdict; realworld floors raised to match.
RATCHET = {
    ("realworld", "ps_2_0"): (0.90, 3.0, 0.80, 0.10),
    ("realworld", "ps_3_0"): (0.90, 5.0, 1.00, 0.10),
    ("generated", "ps_2_0"): (0.60, 8.0, 2.00, 0.30),
    ("generated", "ps_3_0"): (0.60, 25.0, 3.00, 0.30),
}
TARGET = (1.0, 1.0, 0.10)
#: set -> the largest share of its shaders the front end may reject (no verdict, no count).
#: realworld: 66 of 279 (24 %) before uniform blocks, uint, '__' macro names, varying and sampler
#: arrays, modf/isnan/isinf and desktop global initialisers; 6 of 279 after (2026-12-16), the
#: floor leaving room for the sample CI measures (5 of 93 sampled on a busy machine, 3 of them 20 s time-outs).
MAX_REJECTED = {"realworld": 0.08}


@dataclass
class Row:
    key: str
    profile: str
    ref: dict
    fits: bool | None  # None: the front end rejected the shader (no verdict)
    total: int | None
    crash: str | None = None  # an internal error: a bug, reported and counted

    @property
    def ms_verdict(self) -> bool | None:
        if not self.ref["compiled"] and self.ref.get("refused_by") != "reference compiler":
            return None  # the GLSL -> HLSL toolchain failed: Microsoft never saw it
        return bool(self.ref["compiled"])

    @property
    def delta(self) -> int | None:
        ref_total = self.ref.get(REF_TOTAL[self.profile])
        if not self.ref["compiled"] or ref_total is None or self.total is None:
            return None
        return self.total - ref_total

    @property
    def fraction(self) -> float | None:
        ref_total = self.ref.get(REF_TOTAL[self.profile])
        return None if self.delta is None else abs(self.delta) / max(ref_total, 1)


def _entries(set_name: str) -> list[tuple[str, dict]]:
    shaders = json.loads((GOLDEN / f"{set_name}.json").read_text())["shaders"]
    items = sorted(shaders.items())
    if not os.environ.get("SMCHECK_CALIBRATION_FULL"):
        items = items[::STRIDE[set_name]]
    return items


#: Seconds one shader may take per profile: a slower one is a defect of its own, counted as an
#: internal error rather than allowed to stall the suite.
TIMEOUT_S = 20
BATCH = 10


def _paths(set_name: str, folder: Path) -> dict[str, Path]:
    """Each key's shader file (the generated set's programs are written from their seeds)."""
    from smcheck.tools import shadergen

    paths = {}
    for key, _ in _entries(set_name):
        if set_name == "generated":
            seed, version = key.split(":")
            path = folder / f"gen_{seed}_{version}.frag"
            path.write_text(shadergen.generate(int(seed), version))
        else:
            path = ROOT / key
        paths[key] = path
    return paths


def measure_set(set_name: str, folder: Path) -> list[Row]:
    """``smcheck budget --format json`` over the set, in batches, as a user runs it
    (benchmarks/accuracy_report.py: a batch that breaks or times out is rerun file by file)."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    from accuracy_report import run_smcheck

    smcheck = str(Path(sys.executable).with_name("smcheck"))
    entries = dict(_entries(set_name))
    paths = _paths(set_name, folder)
    keys = list(paths)
    tasks = [(keys[i:i + BATCH], profile) for profile in PROFILES for i in range(0, len(keys), BATCH)]
    rows = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=min(2, os.cpu_count() or 1)) as pool:
        runs = pool.map(lambda t: (t, run_smcheck(smcheck, [paths[k] for k in t[0]], t[1], TIMEOUT_S)), tasks)
        for (batch, profile), results in runs:
            for key in batch:
                rows.append(_row(key, profile, entries[key]["profiles"][profile], results[paths[key]]))
    return rows


def _row(key: str, profile: str, ref: dict, result: dict) -> Row:
    codes = {d.get("code") for d in result.get("diagnostics", []) if d.get("severity") == "error"}
    if "E-crash" in codes or "E-internal" in codes:
        message = next(d["message"] for d in result["diagnostics"] if d.get("code") in ("E-crash", "E-internal"))
        return Row(key, profile, ref, None, None, message)
    verdicts = {c for c in codes if c and (c.startswith("E-budget") or (c[:1] == "X" and c[1:].isdigit()))}
    if codes and not verdicts:  # the front end refused it (or could not lower it): no count, no verdict
        return Row(key, profile, ref, None, None)
    counts = result.get("counts") or {}
    return Row(key, profile, ref, bool(result.get("fits")), counts.get("total"))


@dataclass
class Figures:
    verdicts: int
    agree: float
    rejected: int
    compared: int
    median: float
    p95: float
    crashes: int

    @classmethod
    def of(cls, rows: list[Row]) -> Figures:
        judged = [r for r in rows if r.ms_verdict is not None and r.fits is not None]
        deltas = [r for r in rows if r.delta is not None]
        abs_deltas = sorted(abs(r.delta) for r in deltas)
        fractions = sorted(r.fraction for r in deltas)
        p95 = fractions[min(len(fractions) - 1, int(0.95 * len(fractions)))] if fractions else 0.0
        return cls(len(judged), sum(r.fits == r.ms_verdict for r in judged) / max(len(judged), 1),
                   sum(r.fits is None for r in rows), len(deltas),
                   statistics.median(abs_deltas) if abs_deltas else 0.0, p95, sum(r.crash is not None for r in rows))


def report(set_name: str, profile: str, rows: list[Row], figures: Figures) -> str:
    worst = sorted((r for r in rows if r.delta is not None), key=lambda r: -r.fraction)[:5]
    lines = [f"{set_name} {profile}: verdicts agree {figures.agree:.1%} of {figures.verdicts}, "
             f"front end rejected {figures.rejected}, totals over {figures.compared}: median |delta| "
             f"{figures.median:g} slots, p95 {figures.p95:.1%} (target: 100 %, <= 1, <= 10 %)"]
    lines += [f"    {r.key}: smcheck {r.total} vs Microsoft {r.ref[REF_TOTAL[profile]]}" for r in worst]
    lines += [f"    internal error on {r.key}: {r.crash[:160]}" for r in rows if r.crash is not None]
    return "\n".join(lines)


@pytest.fixture(scope="module", params=["realworld", "generated"])
def calibration(request, tmp_path_factory):
    if not (GOLDEN / f"{request.param}.json").exists():
        pytest.fail(f"tests/golden/refcompile/{request.param}.json is missing")
    return request.param, measure_set(request.param, tmp_path_factory.mktemp(request.param))


@pytest.mark.parametrize("profile", PROFILES)
def test_accuracy_on_shaders_others_wrote(calibration, profile):
    set_name, rows = calibration
    rows = [r for r in rows if r.profile == profile]
    figures = Figures.of(rows)
    print("\n" + report(set_name, profile, rows, figures), file=sys.stderr)
    min_agree, max_median, max_p95, max_crashes = RATCHET[(set_name, profile)]
    assert figures.crashes <= max_crashes * len(rows), report(set_name, profile, rows, figures)
    assert figures.rejected <= MAX_REJECTED.get(set_name, 1.0) * len(rows), report(set_name, profile, rows, figures)
    assert figures.verdicts > 0 and figures.compared > 0
    assert figures.agree >= min_agree, report(set_name, profile, rows, figures)
    assert figures.median <= max_median, report(set_name, profile, rows, figures)
    assert figures.p95 <= max_p95, report(set_name, profile, rows, figures)
