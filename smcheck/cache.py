"""The on-disk cache: ``smcheck budget`` does not compile a shader that has not changed again,
and the numba backend keeps its generated kernels here (``numba/``, see
:mod:`smcheck.backends.interp_numba`).

:func:`memoised` keys a result by everything that can change it: the content hash of the
shader file, its path as given and the working folder (reports name files relative to it, a
folder name can pick the profile), the options (profile, defines), and the tool itself (the
size and modification time of every source and data file of the ``smcheck`` package, profile
data included, and the versions of Python and lark).  Each entry also lists the files the result was read from with their
hashes, and is used only while all of them still match, so a cache never gives a stale answer.

The cache lives in ``$SMCHECK_CACHE_DIR``, else ``$XDG_CACHE_HOME/smcheck``, else
``~/.cache/smcheck``; ``SMCHECK_NO_CACHE=1`` (or ``--no-cache``) turns it off.  A cache that
cannot be read or written, or holds a corrupt entry, is ignored: the result is computed as if
there were none.  Deleting the folder is always safe.

    >>> import os, tempfile
    >>> saved = dict(os.environ)
    >>> os.environ.update(SMCHECK_CACHE_DIR=(folder := tempfile.mkdtemp()), SMCHECK_NO_CACHE="0")
    >>> with open(os.path.join(folder, "a.frag"), "w") as f:
    ...     _ = f.write("void main() {}")
    >>> shader = os.path.join(folder, "a.frag")
    >>> memoised("demo", shader, ("ps_3_0",), lambda: "computed", depends_on=lambda v: [shader])
    'computed'
    >>> memoised("demo", shader, ("ps_3_0",), lambda: "again", depends_on=lambda v: [shader])
    'computed'
    >>> os.environ.clear(); os.environ.update(saved)
"""

from __future__ import annotations

import contextlib
import functools
import hashlib
import os
import pickle
import sys
import tempfile
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, TypeVar

T = TypeVar("T")
#: Bumped when the entry layout changes.
LAYOUT = "1"
PACKAGE = Path(__file__).resolve().parent
_disabled = False


@contextlib.contextmanager
def turned_off(off: bool = True) -> Iterator[None]:
    """No cache inside the ``with`` block when ``off`` (``--no-cache``); restored after it, so
    one in-process call does not leak its option into the next."""
    global _disabled
    saved, _disabled = _disabled, _disabled or off
    try:
        yield
    finally:
        _disabled = saved


def enabled() -> bool:
    return not _disabled and os.environ.get("SMCHECK_NO_CACHE", "0") in ("", "0")


def cache_dir() -> Path:
    """Where entries live: ``$SMCHECK_CACHE_DIR``, ``$XDG_CACHE_HOME/smcheck``, ``~/.cache/smcheck``."""
    if os.environ.get("SMCHECK_CACHE_DIR"):
        return Path(os.environ["SMCHECK_CACHE_DIR"])
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "smcheck"


@functools.cache
def tool_fingerprint() -> str:
    """A hash of the code and data that compute results: the package's folder (reports name
    shipped shaders after it), the name, size and modification time of every source and data
    file in it (as Python checks its own bytecode against a source file; an edit in a source
    checkout counts), the Python and lark versions."""
    digest = hashlib.sha256(f"{LAYOUT} {sys.version} {_lark_version()} {PACKAGE}".encode())
    for folder, subfolders, files in os.walk(PACKAGE):
        subfolders[:] = sorted(d for d in subfolders if d not in ("__pycache__", "shaders"))
        for name in sorted(files):
            if name.endswith((".py", ".lark", ".toml")):
                stat = os.stat(os.path.join(folder, name))
                digest.update(f"{folder[len(str(PACKAGE)):]}/{name} {stat.st_size} {stat.st_mtime_ns}\0".encode())
    return digest.hexdigest()


def _lark_version() -> str:
    """The hash of lark's ``__init__.py``, which holds its version (cheaper than importing it
    or reading its metadata)."""
    from importlib.util import find_spec

    spec = find_spec("lark")
    return (spec and spec.origin and file_hash(spec.origin)) or "?"


def file_hash(name: str) -> str | None:
    """The content hash of file ``name``; None when it cannot be read."""
    try:
        return hashlib.sha256(Path(name).read_bytes()).hexdigest()
    except OSError:
        return None


def memoised(kind: str, path: str | os.PathLike, options: Any, compute: Callable[[], T],
             depends_on: Callable[[T], Iterable[str]]) -> T:
    """``compute()`` for shader ``path`` with ``options`` (anything with a stable ``repr``),
    from the cache when an entry with the same key exists and every file ``depends_on`` named
    for it is unchanged; else computed and stored.  ``kind`` separates the results of
    different computations."""
    if not enabled():
        return compute()
    content = file_hash(os.fspath(path))
    if content is None:  # unreadable: let compute report it, and do not remember it
        return compute()
    key = _key(kind, os.fspath(path), options, content)
    entry = cache_dir() / f"{kind}-{LAYOUT}" / key[:2] / f"{key}.pickle"
    found = _load(entry, {os.fspath(path): content})
    if found is not None:
        return found
    value = compute()
    deps = {name: file_hash(name) for name in depends_on(value)}
    if None not in deps.values():
        _store(entry, {"deps": deps, "value": value})
    return value


def _key(kind: str, path: str, options: Any, content: str) -> str:
    parts = (tool_fingerprint(), kind, os.getcwd(), path, repr(options), content)
    return hashlib.sha256("\0".join(parts).encode()).hexdigest()


def _load(entry: Path, known: dict[str, str]) -> Any | None:
    """The entry's value when it is readable and its files are unchanged (``known``: hashes
    already taken), else None."""
    try:
        with open(entry, "rb") as f:
            data = pickle.load(f)
        if all((known.get(name) or file_hash(name)) == digest for name, digest in data["deps"].items()):
            return data["value"]
    except Exception:  # missing, truncated, corrupt or from an incompatible layout: a miss
        pass
    return None


def _store(entry: Path, data: dict) -> None:
    """Store ``data``; any failure (read-only folder, full disk, unpicklable value) is ignored."""
    try:
        write_atomically(entry, pickle.dumps(data, protocol=pickle.HIGHEST_PROTOCOL))
    except Exception:
        pass


def write_atomically(path: Path, data: bytes) -> None:
    """Write ``data`` under a temporary name in ``path``'s folder and rename it, so a reader
    (another process too) never sees half a file.  Raises OSError."""
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
