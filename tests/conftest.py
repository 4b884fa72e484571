"""Shared pytest fixtures.

``golden(path, text)`` compares ``text`` with ``tests/golden/<path>``; run
``pytest --update-golden`` to (re)write the files instead, then review the diff with git.

    def test_dump(golden):
        golden("ast/simple.ast", dump(unit))
"""

from __future__ import annotations

import difflib
import os
from pathlib import Path
from typing import Callable

import pytest

GOLDEN_DIR = Path(__file__).parent / "golden"

# No test writes smcheck's result cache into the user's home (subprocesses inherit this);
# tests/test_cache.py turns it on in a temporary folder.
os.environ["SMCHECK_NO_CACHE"] = "1"


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--update-golden",
        action="store_true",
        default=False,
        help="rewrite the files under tests/golden/ with the current output instead of comparing",
    )


@pytest.fixture
def golden(request: pytest.FixtureRequest) -> Callable[[str, str], None]:
    """Check ``text`` against the golden file ``tests/golden/<path>`` (a trailing newline is added)."""
    update = request.config.getoption("--update-golden")

    def check(path: str, text: str) -> None:
        target = GOLDEN_DIR / path
        if not text.endswith("\n"):
            text += "\n"
        if update:
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(text, encoding="utf-8")
            return
        if not target.exists():
            pytest.fail(f"golden file tests/golden/{path} does not exist; run pytest --update-golden to create it")
        expected = target.read_text(encoding="utf-8")
        if text != expected:
            diff = difflib.unified_diff(
                expected.splitlines(keepends=True),
                text.splitlines(keepends=True),
                fromfile=f"golden/{path}",
                tofile="actual",
            )
            pytest.fail("output differs from the golden file (pytest --update-golden rewrites it):\n" + "".join(diff))

    return check


@pytest.fixture
def golden_array(request: pytest.FixtureRequest) -> Callable[..., None]:
    """Check a float image against ``tests/golden/<path>`` (.npy) within ``atol``; NaN must match NaN.
    ``pytest --update-golden`` rewrites the file instead."""
    import numpy as np

    update = request.config.getoption("--update-golden")

    def check(path: str, image, atol: float) -> None:
        target = GOLDEN_DIR / path
        if update:
            target.parent.mkdir(parents=True, exist_ok=True)
            np.save(target, np.asarray(image, np.float32))
            return
        if not target.exists():
            pytest.fail(f"golden file tests/golden/{path} does not exist; run pytest --update-golden to create it")
        expected = np.load(target)
        assert expected.shape == image.shape, f"golden/{path}: shape {image.shape} != {expected.shape}"
        assert (np.isnan(expected) == np.isnan(image)).all(), f"golden/{path}: coverage differs"
        worst = float(np.nanmax(np.abs(expected - image))) if (~np.isnan(image)).any() else 0.0
        assert worst <= atol, f"golden/{path}: max difference {worst:.3g} > {atol} (pytest --update-golden rewrites it)"

    return check
