"""A pytest plugin for a project's own shaders (docs/pytest.md): ``assert_fits`` and
``assert_equivalent``, as functions and as the ``smcheck_assert`` fixture.

Installed with smcheck, it is registered through the ``pytest11`` entry point, so it loads in
every pytest run: importing it imports neither numpy nor the compiler (they load on first use).

    from smcheck.pytest_plugin import assert_fits

    def test_relief_fits():
        assert_fits("shaders/relief.frag", "ps_3_0")

A failing assertion says why: the counts against the profile's limits and the located
diagnostics, or the image metrics against the thresholds and where the difference image went.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Any, Mapping

import pytest

DEFAULT_MIN_PSNR = 40.0  # dB, when neither threshold is given


def assert_fits(shader: Any, profile: str | None = None, defines: Mapping[str, Any] | None = None) -> None:
    """Fail unless ``shader`` (a path or a ``Source``) compiles and fits ``profile``."""
    __tracebackhide__ = True
    from smcheck.api import check

    result = check(shader, profile, defines)
    if not result.fits:
        raise AssertionError(fits_message(result))


def fits_message(result: Any) -> str:
    """The budget report of ``result`` (counts against limits) and its located diagnostics."""
    from smcheck.d3d9.report import format_text
    from smcheck.diagnostics import format_diagnostic

    located = [format_diagnostic(d, result.sources) for d in result.diagnostics if d.severity == "error"]
    return "\n".join([f"{result.file} does not fit {result.profile}:", format_text([result], use_rich=False).rstrip(),
                      *located])


def assert_equivalent(a: Any, b: Any, min_psnr: float | None = None, min_within: float | None = None,
                      diff: str | os.PathLike[str] | None = None) -> Any:
    """Fail unless images ``a`` and ``b`` agree: PSNR >= ``min_psnr`` dB and a share >=
    ``min_within`` (0..1) of the pixels within 1/255 (neither given: PSNR >= 40 dB).  On failure
    |a - b| x16 is written as PNG to ``diff`` (default: a new temporary folder) and the message
    names it.  Returns the :class:`~smcheck.api.ImageMetrics`."""
    __tracebackhide__ = True
    from smcheck.api import compare
    from smcheck.diagnostics import SmcheckError

    if min_within is not None and not 0.0 <= min_within <= 1.0:
        raise SmcheckError.at(None, f"min_within={min_within!r}: expected a share from 0 to 1 (0.99 = 99 %)", "E-usage")
    if min_psnr is None and min_within is None:
        min_psnr = DEFAULT_MIN_PSNR
    metrics = compare(a, b)
    failed = []
    if min_psnr is not None and not metrics.psnr >= min_psnr:
        failed.append(f"PSNR {metrics.psnr:.2f} dB is below {min_psnr:g} dB")
    if min_within is not None and not metrics.within >= min_within:
        failed.append(f"{metrics.within * 100:.3f} % of the pixels within 1/255 is below {min_within * 100:g} %")
    if metrics.coverage_mismatch:
        failed.append(f"coverage differs at {metrics.coverage_mismatch} pixels")
    if failed:
        path = write_diff(a, b, diff)
        raise AssertionError(equivalence_message(metrics, failed, path))
    return metrics


def write_diff(a: Any, b: Any, diff: str | os.PathLike[str] | None) -> Path:
    """|a - b| x16 as PNG (magenta where coverage differs) at ``diff`` or in a new temporary folder."""
    from smcheck.compare import difference_image
    from smcheck.output import write_png

    path = Path(diff) if diff is not None else Path(tempfile.mkdtemp(prefix="smcheck-diff-")) / "diff.png"
    path.parent.mkdir(parents=True, exist_ok=True)
    write_png(path, difference_image(a, b))
    return path


def equivalence_message(metrics: Any, failed: list[str], path: Path) -> str:
    lines = ["images differ: " + "; ".join(failed),
             f"  pixels {metrics.pixels}, max_abs {metrics.max_abs:.6g} ({metrics.max_abs * 255:.2f}/255), "
             f"rmse {metrics.rmse:.3g}, PSNR {metrics.psnr:.2f} dB, within 1/255 {metrics.within * 100:.3f} %"]
    lines += [f"  row {w['row']} col {w['col']}: |d| {w['abs']:.4g}" for w in metrics.worst[:3]]
    lines.append(f"  difference image (x16): {path}")
    return "\n".join(lines)


class Assertions:
    """What the ``smcheck_assert`` fixture gives: the assertions, diff images in the test's tmp_path."""

    def __init__(self, tmp_path: Path):
        self.tmp_path = tmp_path

    def fits(self, shader: Any, profile: str | None = None, defines: Mapping[str, Any] | None = None) -> None:
        __tracebackhide__ = True
        assert_fits(shader, profile, defines)

    def equivalent(self, a: Any, b: Any, min_psnr: float | None = None, min_within: float | None = None,
                   diff: str | os.PathLike[str] | None = None) -> Any:
        __tracebackhide__ = True
        return assert_equivalent(a, b, min_psnr, min_within, diff if diff is not None else self.tmp_path / "diff.png")


@pytest.fixture
def smcheck_assert(tmp_path: Path) -> Assertions:
    """``smcheck_assert.fits(shader, profile)`` and ``smcheck_assert.equivalent(a, b, ...)``; a
    failed comparison writes its difference image to ``tmp_path / "diff.png"``."""
    return Assertions(tmp_path)
