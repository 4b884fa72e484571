"""Helpers for the tests that drive the command line in-process."""

from __future__ import annotations

from pathlib import Path

from smcheck.cli import main


def smcheck(capsys, *argv):
    """Run the CLI in-process: (exit code, stdout, stderr); stderr never holds a traceback."""
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in err, err
    return code, out, err


def write(folder: Path, name: str, text: str) -> Path:
    """Write ``text`` to ``folder / name``, creating the folders on the way."""
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path
