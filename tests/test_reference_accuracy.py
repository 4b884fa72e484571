"""smcheck's budget against Microsoft's compiler (d3dcompiler_47, the ground truth).

For every shader × profile in ``tests/golden/refcompile/refcompile.json`` (docs/corpus.md), the
budget that ``smcheck budget`` would report (:func:`smcheck.d3d9.budget.check_file`) is compared with the
reference.  The targets (docs/cost-model.md, "Calibration targets"):

* ps_2_0 validator totals: |delta| <= 1 slot for the median shader, <= 10 % for the worst (among
  shaders both compile);
* ps_3_0 disassembler comment-line totals: <= 10 % for the worst;
* the verdict: fxc refused <=> smcheck does not fit, for every shader and profile;
* the dependent-read order where fxc makes it observable: the X5426 refusals have order > 3, and
  every shader fxc accepts for ps_2_0 has order <= 3;
* ps_2_0 temps within ``TEMP_TOLERANCE`` of fxc's: the 12-temp limit decides fits.  The
  ``schedule`` pass puts ps_2_x code in fxc's texture-first order before registers are counted,
  but the packing is still a model of fxc's allocator (docs/cost-model.md, "Registers").

``KNOWN_GAPS`` lists the few (shader, profile, check) cases that are off for a reason the model
does not cover yet, each with that reason; they are still printed, and must stay within a loose
bound so that they cannot silently get worse.  Run with ``-s`` to see the full table.
"""

from __future__ import annotations

import json
import statistics
from dataclasses import dataclass
from pathlib import Path

import pytest

from smcheck.d3d9 import budget

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "golden" / "refcompile" / "refcompile.json"
PROFILES = ("ps_2_0", "ps_3_0")

PS20_MEDIAN_SLOTS = 1
WORST_FRACTION = 0.10
TEMP_TOLERANCE = 2  # registers; see the module docstring
KNOWN_GAP_FRACTION = 0.55  # the bound a listed known total gap must still stay within

#: (shader name as in refcompile.json, profile, check) -> why smcheck is off there
KNOWN_GAPS: dict[tuple[str, str, str], str] = {
    # none left: es100_fog (vec gathering movs, lrp into oC0), v110_matrix_ops (the same movs) and
    # v330_pom_soft_shadow (two const tables on one select chain) are modelled (docs/cost-model.md)
}


@dataclass
class Row:
    name: str
    profile: str
    path: Path | None
    ref: dict
    result: budget.BudgetResult | None

    @property
    def ref_total(self) -> int | None:
        return self.ref.get("total" if self.profile == "ps_2_0" else "approx_total")

    @property
    def counts(self):
        return self.result.counts if self.result is not None else None

    @property
    def total(self) -> int | None:
        return self.counts.total if self.counts is not None else None

    @property
    def delta(self) -> int | None:
        if self.total is None or self.ref_total is None or not self.ref["compiled"]:
            return None
        return self.total - self.ref_total

    @property
    def fraction(self) -> float | None:
        return None if self.delta is None else self.delta / self.ref_total

    @property
    def refused_by_toolchain(self) -> bool:
        """glslang / spirv-cross failed before Microsoft's compiler saw the shader: no verdict."""
        return not self.ref["compiled"] and self.ref.get("refused_by") == "GLSL-to-HLSL toolchain"

    @property
    def fits(self) -> bool:
        return self.result is not None and self.result.fits

    def why_not(self) -> str:
        if self.result is None:
            return "file missing"
        if self.fits:
            return ""
        keys = [v.key for v in self.result.violations]
        keys += sorted({d.code or "error" for d in self.result.diagnostics if d.severity == "error"} - {
            f"E-budget-{k.replace('_', '-')}" for k in keys})
        return ",".join(keys)


def _resolve(key: str) -> Path | None:
    """The shader's path; corpus files may have moved between corpus folders since collection."""
    path = ROOT / key
    if path.exists():
        return path
    moved = sorted(ROOT.glob(f"tests/corpus/*/{Path(key).name}"))
    return moved[0] if moved else None


@pytest.fixture(scope="module")
def rows() -> list[Row]:
    shaders = json.loads(GOLDEN.read_text())["shaders"]
    out = []
    for key, entry in shaders.items():
        path = _resolve(key)
        for profile in PROFILES:
            result = budget.check_file(path, profile) if path is not None else None
            out.append(Row(entry["name"], profile, path, entry["profiles"][profile], result))
    return out


def table(rows: list[Row]) -> str:
    def cell(value) -> str:
        return "-" if value is None else str(value)

    lines = [f"{'shader':38} {'profile':7} {'smcheck':>7} {'fxc':>5} {'delta':>6} {'%':>5} "
             f"{'temps':>5} {'fxc':>4} {'order':>5}  verdict (smcheck/fxc)"]
    for r in rows:
        pct = "-" if r.fraction is None else f"{100 * r.fraction:+.0f}"
        temps = r.counts.temps if r.counts is not None else None
        order = r.counts.dependent_order if r.counts is not None else None
        fxc = "compiled" if r.ref["compiled"] else "refused " + ",".join(r.ref.get("error_codes") or ["toolchain"])
        mine = "fits" if r.fits else f"no ({r.why_not()})"
        lines.append(f"{r.name:38} {r.profile:7} {cell(r.total):>7} {cell(r.ref_total):>5} {cell(r.delta):>6} "
                     f"{pct:>5} {cell(temps):>5} {cell(r.ref.get('temps')):>4} {cell(order):>5}  {mine} / {fxc}")
    for profile in PROFILES:
        deltas = [r for r in rows if r.profile == profile and r.delta is not None]
        if deltas:
            median = statistics.median(abs(r.delta) for r in deltas)
            worst = max(deltas, key=lambda r: abs(r.fraction))
            lines.append(f"{profile}: {len(deltas)} shaders, median |delta| {median}, worst {worst.name} "
                         f"{100 * worst.fraction:+.1f} %")
    return "\n".join(lines)


def _gap(row: Row, check: str) -> str | None:
    return KNOWN_GAPS.get((row.name, row.profile, check))


def test_print_table(rows):
    print("\n" + table(rows))
    assert all(r.path is not None for r in rows), "a shader of refcompile.json is missing"


def test_known_gaps_name_real_rows(rows):
    names = {(r.name, r.profile) for r in rows}
    assert all((name, profile) in names for name, profile, _ in KNOWN_GAPS)


def test_verdicts_match(rows):
    wrong = [r for r in rows if not r.refused_by_toolchain and r.fits != r.ref["compiled"]
             and not _gap(r, "verdict")]
    if wrong:
        pytest.fail("verdicts differ:\n" + table(wrong))


def test_ps20_totals(rows):
    both = [r for r in rows if r.profile == "ps_2_0" and r.delta is not None]
    assert len(both) >= 15
    median = statistics.median(abs(r.delta) for r in both)
    if median > PS20_MEDIAN_SLOTS:
        pytest.fail(f"median |delta| {median}:\n" + table(both))
    _check_worst(both)


def test_ps30_totals(rows):
    both = [r for r in rows if r.profile == "ps_3_0" and r.delta is not None]
    assert len(both) >= 30
    _check_worst(both)


def _check_worst(rows: list[Row]) -> None:
    bad = [r for r in rows if abs(r.fraction) > (KNOWN_GAP_FRACTION if _gap(r, "total") else WORST_FRACTION)]
    if bad:
        pytest.fail(f"totals off by more than {WORST_FRACTION:.0%} (known gaps {KNOWN_GAP_FRACTION:.0%}):\n"
                    + table(bad))


def test_dependent_read_order(rows):
    limit = 3  # ps_2_0
    ps20 = [r for r in rows if r.profile == "ps_2_0"]
    refused = [r for r in ps20 if "X5426" in (r.ref.get("error_codes") or [])]
    assert refused, "the golden data has X5426 refusals"
    too_shallow = [r for r in refused if r.counts is None or r.counts.dependent_order <= limit]
    too_deep = [r for r in ps20 if r.ref["compiled"] and not _gap(r, "verdict")
                and (r.counts is None or r.counts.dependent_order > limit)]
    if too_shallow:
        pytest.fail("fxc refuses these for a 4th-order read (X5426):\n" + table(too_shallow))
    if too_deep:
        pytest.fail("fxc accepts these, so their order is <= 3:\n" + table(too_deep))


def test_ps20_temps(rows):
    both = [r for r in rows if r.profile == "ps_2_0" and r.delta is not None and r.ref.get("temps") is not None]
    bad = [r for r in both if abs(r.counts.temps - r.ref["temps"]) > TEMP_TOLERANCE and not _gap(r, "temps")]
    if bad:
        pytest.fail(f"ps_2_0 temps off by more than {TEMP_TOLERANCE}:\n" + table(bad))
