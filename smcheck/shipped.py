"""The shaders and scenes installed with the package, and the names reports give them.

A regular install puts the shipped shaders under ``site-packages/smcheck/shaders``; reports
name them ``smcheck:<path inside that folder>`` instead of that long, machine-specific path, and
the command line accepts the same names back:

    >>> display_path(shipped_dir() / "ps30" / "steep_parallax.frag")  # doctest: +SKIP
    'smcheck:ps30/steep_parallax.frag'     # from a folder outside the package
    'shaders/ps30/steep_parallax.frag'     # from the root of a source checkout
"""

from __future__ import annotations

import functools
import os
from pathlib import Path

PREFIX = "smcheck:"


@functools.cache
def shipped_dir() -> Path:
    """The folder of the shipped shaders and scenes (``smcheck/shaders``, resolved)."""
    return (Path(__file__).parent / "shaders").resolve()


def resolve_name(name: str) -> Path:
    """``'smcheck:ps30/a.frag'`` -> the installed file; any other name -> ``Path(name)``."""
    if name.startswith(PREFIX):
        return shipped_dir() / name[len(PREFIX):]
    return Path(name)


@functools.cache
def installed() -> bool:
    """True for an installed copy; False in a source checkout, where ``smcheck/shaders`` is a link
    to the top-level ``shaders/`` folder that the user edits (and reports name it so)."""
    return not (Path(__file__).parent / "shaders").is_symlink()


def _display(name: str, cwd: str) -> str:
    path = Path(name)
    if not path.is_absolute():
        return name  # as the user wrote it
    resolved = path.resolve()
    # an installed package may well lie inside the working folder (a project's .venv)
    bases = ((shipped_dir(), PREFIX), (Path(cwd), "")) if installed() else ((Path(cwd), ""), (shipped_dir(), PREFIX))
    for base, prefix in bases:
        try:
            return prefix + resolved.relative_to(base).as_posix()
        except ValueError:
            continue
    return name


def display_path(path: str | Path) -> str:
    """How reports name ``path``: as written when relative, relative to the working folder when
    inside it, ``smcheck:…`` when it is a shipped file, else unchanged."""
    name = str(path)
    if not name or name.startswith(PREFIX) or name.startswith("<"):
        return name  # already a display name, or a pseudo-file such as <stdin>
    return _display(name, os.getcwd())
