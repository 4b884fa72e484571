"""smcheck's pytest plugin (smcheck/pytest_plugin.py, docs/pytest.md): its failure messages, its
light import, its entry point, and the example project under examples/pytest-project run by
pytest in a subprocess."""

from __future__ import annotations

import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

from smcheck.diagnostics import SmcheckError
from smcheck.pipeline import Source
from smcheck.pytest_plugin import assert_equivalent, assert_fits

ROOT = Path(__file__).resolve().parent.parent
EXAMPLE = ROOT / "examples" / "pytest-project"
OVERRUN = "uniform vec4 v; void main() { vec4 c = vec4(0.0); " + "".join(
    f"c += sin(v * {i}.5);" for i in range(12)) + " gl_FragColor = c; }"


def test_assert_fits_passes_a_shader_that_fits():
    assert assert_fits(EXAMPLE / "shaders" / "tint.frag", "ps_2_0") is None


def test_assert_fits_prints_counts_against_limits_and_located_errors():
    with pytest.raises(AssertionError) as caught:
        assert_fits(Source(OVERRUN, "long.frag"), "ps_2_0")
    message = str(caught.value)
    assert message.startswith("long.frag does not fit ps_2_0:")
    assert "arithmetic" in message and " 64" in message  # the count's row with ps_2_0's limit
    assert "long.frag:1:" in message and "error:" in message  # located diagnostics


def test_assert_fits_shows_a_syntax_error_with_its_caret():
    with pytest.raises(AssertionError) as caught:
        assert_fits(Source("void main() { gl_FragColor = vec4(1.0) }", "typo.frag"))
    assert "typo.frag:1:" in str(caught.value) and "^" in str(caught.value)


def test_assert_equivalent_passes_and_returns_the_metrics():
    image = np.full((8, 8, 4), 0.25, np.float32)
    metrics = assert_equivalent(image, image + 0.5 / 255, min_psnr=40.0, min_within=1.0)
    assert metrics.pixels == 64 and metrics.within == 1.0


def test_assert_equivalent_failure_prints_the_numbers_and_writes_a_diff(tmp_path):
    a = np.zeros((8, 8, 4), np.float32)
    b = a.copy()
    b[2, 3, 0] = 0.5
    diff = tmp_path / "out" / "diff.png"
    with pytest.raises(AssertionError) as caught:
        assert_equivalent(a, b, min_psnr=60.0, min_within=0.999, diff=diff)
    message = str(caught.value)
    assert "PSNR 30.10 dB" in message and "below 60 dB" in message
    assert "98.438 % of the pixels within 1/255 is below 99.9 %" in message
    assert "row 2 col 3" in message and str(diff) in message
    assert diff.read_bytes().startswith(b"\x89PNG")


def test_assert_equivalent_rejects_a_percentage_for_a_share():
    image = np.zeros((2, 2, 4), np.float32)
    with pytest.raises(SmcheckError, match="expected a share from 0 to 1"):
        assert_equivalent(image, image, min_within=99.0)


def test_the_fixture_writes_its_diff_into_tmp_path(smcheck_assert, tmp_path):
    a = np.zeros((4, 4, 4), np.float32)
    with pytest.raises(AssertionError, match="difference image"):
        smcheck_assert.equivalent(a, a + 0.5)
    assert (tmp_path / "diff.png").is_file()


def test_importing_the_plugin_loads_no_numpy_nor_the_compiler():
    code = "import sys, smcheck.pytest_plugin; print(sorted(m for m in ('numpy', 'smcheck.pipeline') if m in sys.modules))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.strip() == "[]"


def test_the_entry_point_names_the_plugin():
    data = tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))
    assert data["project"]["entry-points"]["pytest11"] == {"smcheck": "smcheck.pytest_plugin"}


@pytest.mark.gpu
def test_the_example_project_passes_under_pytest():
    env = {**os.environ, "PYTEST_DISABLE_PLUGIN_AUTOLOAD": "1"}  # the plugin by -p, installed or not
    out = subprocess.run([sys.executable, "-m", "pytest", "-p", "smcheck.pytest_plugin", "-p", "no:cacheprovider", "-q"],
                         capture_output=True, text=True, cwd=EXAMPLE, env=env, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "3 passed" in out.stdout
