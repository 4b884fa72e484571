"""The code base lints and type-checks clean (ruff and mypy, configured in pyproject.toml).

mypy runs as a ratchet: the modules listed under ``[[tool.mypy.overrides]]`` still have type
errors and are skipped; every other module, and every new one, must type-check.
"""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def _run(*argv: str, timeout: int) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", *argv], cwd=ROOT, capture_output=True, text=True, timeout=timeout)


def test_ruff_finds_nothing():
    done = _run("ruff", "check", "--no-cache", "smcheck", "tests", "benchmarks", timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr


def test_mypy_finds_nothing_outside_the_ratchet_list(tmp_path):
    done = _run("mypy", "--cache-dir", str(tmp_path / "mypy"), "smcheck", timeout=400)
    assert done.returncode == 0, done.stdout[-6000:] + done.stderr[-2000:]
