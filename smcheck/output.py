"""Writing the files the commands produce, so that a failed run changes nothing.

Every output goes through :func:`replace_files`: each file is written to a temporary name beside
its target and renamed only when all of them succeeded.  :func:`check_writable` tests an output
path before a long run starts; the ``*_writer`` functions fill one temporary file each.
:func:`finite_or_null` makes a report JSON-safe.  Problems are :class:`FileError` (the CLI
prints one line and exits 1).  The CLI, bench and stress all write through here.

    >>> finite_or_null({"psnr": float("inf"), "rows": [1.0, float("nan")]})
    {'psnr': None, 'rows': [1.0, None]}

Nothing here imports numpy until an image is written.
"""

from __future__ import annotations

import math
import os
import tempfile
from pathlib import Path
from typing import Any, Callable, Sequence

Writer = Callable[[str], None]  # fills the temporary file at the given path


class FileError(Exception):
    """A file a command cannot read or write as asked (exit 1, one line, no traceback)."""


def check_writable(path: Path, shown: str | Path, folder_ok: bool = False) -> None:
    """FileError unless a new file can be created next to ``path`` (and ``path`` is no folder).
    With ``folder_ok``, ``path`` is a folder of outputs, made if missing: its nearest existing
    ancestor must be a folder that takes new files."""
    folder = path.parent
    if folder_ok:
        folder = path
        while not folder.exists() and folder != folder.parent:
            folder = folder.parent
        if folder.is_file():
            raise FileError(f"{shown}: {folder} is a file, not a folder")
    if not folder.exists():
        raise FileError(f"{shown}: folder {folder} does not exist")
    if not folder.is_dir():
        raise FileError(f"{shown}: {folder} is a file, not a folder")
    if not folder_ok and path.is_dir():
        raise FileError(f"{shown}: is a folder, expected a file name")
    try:  # the only reliable test (root ignores modes; read-only mounts and /proc refuse anyway)
        with tempfile.NamedTemporaryFile(dir=folder, prefix=".smcheck-probe-"):
            pass
    except OSError as exc:
        raise FileError(f"{shown}: cannot write into {folder}: {exc.strerror or exc}") from None


def replace_files(writers: Sequence[tuple[Path, Writer]]) -> None:
    """Each ``write(tmp_path)`` fills a temporary file beside its target; only when every one
    has succeeded are they renamed onto the targets.  A failed run never leaves a half-written
    file, and never replaces one of the user's files while another output failed."""
    staged: list[tuple[str, Path]] = []
    try:
        for path, write in writers:
            fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=path.suffix, dir=path.parent)
            os.close(fd)
            staged.append((tmp, path))
            write(tmp)
            umask = os.umask(0)
            os.umask(umask)
            os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes it private; outputs get the usual mode
        for tmp, path in staged:
            os.replace(tmp, path)
    except OSError as exc:
        raise FileError(f"{path}: cannot write: {exc.strerror or exc}") from None
    finally:
        for tmp, _ in staged:
            Path(tmp).unlink(missing_ok=True)


def text_writer(text: str) -> Writer:
    return lambda tmp: Path(tmp).write_text(text, encoding="utf-8")


def png_writer(image) -> Writer:
    """Float RGBA (NaN = transparent, compare.save_png's conversion) or uint8 RGB(A) as PNG."""
    from smcheck.compare import save_png

    return lambda tmp: save_png(tmp, image)


def npy_writer(image) -> Writer:
    """float32 (H, W, C) as one ``numpy.save`` array."""
    import numpy as np

    def save(tmp: str) -> None:
        with open(tmp, "wb") as handle:
            np.save(handle, np.ascontiguousarray(image, np.float32))

    return save


def write_png(path: Path, image) -> None:
    replace_files([(path, png_writer(image))])


def write_images(outputs: dict[str, Path], color, heat=None) -> None:
    """The image outputs asked for, all or none: ``output`` (PNG) and ``npy`` of ``color``,
    ``heatmap`` of the per-pixel counts in ``heat`` (:func:`heatmap_image`)."""
    writers = []
    if "output" in outputs:
        writers.append((outputs["output"], png_writer(color)))
    if "npy" in outputs:
        writers.append((outputs["npy"], npy_writer(color)))
    if "heatmap" in outputs and heat is not None:
        writers.append((outputs["heatmap"], png_writer(heatmap_image(*heat))))
    replace_files(writers)


def heatmap_image(*counts):
    """Counts per pixel side by side, each scaled to its own maximum: black, red, yellow, white."""
    import numpy as np

    from smcheck.compare import to_unorm8

    panels = []
    for count in counts:
        covered = ~np.isnan(count)
        top = float(np.nanmax(count)) if covered.any() else 0.0
        t = np.where(covered, np.nan_to_num(count) / (top or 1.0), 0.0)
        panels.append(to_unorm8(np.stack([3 * t, 3 * t - 1, 3 * t - 2], axis=-1)))
    return np.concatenate(panels, axis=1)


def finite_or_null(value: Any) -> Any:
    """JSON has no inf/NaN (a rendered image may hold inf): such numbers, in nested dicts and
    lists, become null."""
    if isinstance(value, dict):
        return {k: finite_or_null(v) for k, v in value.items()}
    if isinstance(value, list):
        return [finite_or_null(v) for v in value]
    return None if isinstance(value, float) and not math.isfinite(value) else value


#: What a console that cannot show a character gets instead (a cp1252 or ASCII build log).
ASCII_FALLBACK = {
    "✓": "ok", "✗": "x", "×": "x", "·": ".", "±": "+-", "≤": "<=", "≥": ">=", "−": "-", "–": "-",
    "—": "--", "½": "1/2", "²": "^2", "→": "->", "←": "<-", "…": "...", "°": "deg", "µ": "u",
    "─": "-", "━": "-", "│": "|", "┃": "|", "┌": "+", "┐": "+", "└": "+", "┘": "+", "├": "+",
    "┤": "+", "┬": "+", "┴": "+", "┼": "+", "╭": "+", "╮": "+", "╰": "+", "╯": "+", "▶": ">",
}
_HANDLER = "smcheck-ascii"


def _ascii_replacement(error: UnicodeError) -> tuple[str, int]:
    if not isinstance(error, UnicodeEncodeError):
        raise error
    text = error.object[error.start:error.end]
    return "".join(ASCII_FALLBACK.get(ch, "?") for ch in text), error.end


def ascii_fallback_for_unencodable_text() -> None:
    """Let stdout and stderr write characters their encoding lacks as ASCII look-alikes
    (✓ → ok, × → x, box lines → - | +) instead of raising UnicodeEncodeError.

        >>> import codecs; _ = ascii_fallback_for_unencodable_text()
        >>> "✓ fits 12×12".encode("ascii", errors="smcheck-ascii")
        b'ok fits 12x12'
    """
    import codecs
    import sys

    try:
        codecs.lookup_error(_HANDLER)
    except LookupError:
        codecs.register_error(_HANDLER, _ascii_replacement)
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            try:
                reconfigure(errors=_HANDLER)
            except (ValueError, OSError):  # a closed or detached stream: nothing to protect
                pass
