"""A project's smcheck settings: ``smcheck.toml`` or ``[tool.smcheck]`` in ``pyproject.toml``.

:func:`find_config` walks up from the working folder, as ruff does, to the first folder with a
``smcheck.toml`` (its top level is the table) or a ``pyproject.toml`` with a ``[tool.smcheck]``
table; :func:`load_config` reads and checks it.  The table (docs/ci.md has the reference)::

    profile = "ps_2_0"              # or a list: every shader is checked against each
    defines = { QUALITY = 2 }
    format = "github"               # text, json, sarif, github, markdown
    paths = ["shaders"]             # what a bare `smcheck budget` / `smcheck parse` checks
    exclude = ["shaders/vendor"]    # globs, relative to the configuration's folder
    ignore = ["W-qualifier"]        # codes ignored in every file
    baseline = "budgets.json"       # accepted overruns (smcheck budget --write-baseline)
    allow_paths = ["../textures"]   # folders scenes may read besides their own (docs/scenes.md)
    [overrides."fallback/*.frag"]   # later tables win over earlier ones
    profile = "ps_2_0"
    defines = { STEPS = 8 }
    ignore = ["E-budget-arithmetic"]

Command-line options win over the file.  A bad key, a wrong type or an unknown profile is a
located :class:`ConfigError` (the CLI exits 2); a code no rule has is a located warning.

    >>> config = parse_config('profile = "ps_2_0"\\n[overrides."ps30/*"]\\nprofile = "ps_3_0"\\n', "smcheck.toml")
    >>> config.settings_for("ps30/a.frag").profiles, config.settings_for("b.frag").default_profiles
    (('ps_3_0',), ('ps_2_0',))

Nothing here imports numpy.
"""

from __future__ import annotations

import difflib
import fnmatch
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

from smcheck.d3d9 import profiles
from smcheck.diagnostics import Diagnostic, DiagnosticSink, SmcheckError, Span
from smcheck.findings import FORMATS
from smcheck.rules import RULES, suppressible
from smcheck.scene.schema import key_positions, locate, toml_syntax_error
from smcheck.suppress import unknown_code_message

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib  # type: ignore[no-redef]

CONFIG_NAME = "smcheck.toml"
PYPROJECT = "pyproject.toml"
_TOOL_TABLE = re.compile(r"^\s*\[\s*tool\s*\.\s*smcheck\s*[\].]", re.MULTILINE)


class ConfigError(SmcheckError):
    """The configuration cannot be used (the CLI exits 2)."""


IgnoredCodes = tuple[tuple[str, Span], ...]  # (code, where the configuration names it)


@dataclass(frozen=True)
class FileSettings:
    """What the configuration says about one shader file."""

    profiles: tuple[str, ...] | None = None  # from an override: used like --profile
    default_profiles: tuple[str, ...] | None = None  # when no comment or folder picks one
    defines: dict[str, str] = field(default_factory=dict)
    ignore: IgnoredCodes = ()


@dataclass(frozen=True)
class Override:
    pattern: str
    profiles: tuple[str, ...] | None
    defines: dict[str, str]
    ignore: IgnoredCodes


@dataclass(frozen=True)
class Config:
    path: Path | None = None  # the file it was read from; None: no configuration
    profiles: tuple[str, ...] | None = None
    defines: dict[str, str] = field(default_factory=dict)
    format: str | None = None
    paths: tuple[str, ...] = ()  # as written, relative to the configuration's folder
    exclude: tuple[str, ...] = ()
    ignore: IgnoredCodes = ()
    overrides: tuple[Override, ...] = ()
    baseline: str | None = None  # as written, relative to the configuration's folder
    allow_paths: tuple[str, ...] = ()  # folders scenes may read from, relative to the configuration's folder
    warnings: tuple[Diagnostic, ...] = ()

    @property
    def shown(self) -> str:
        """The file's name in messages (relative to the working folder)."""
        return _shown(self.path) if self.path is not None else "(no configuration)"

    @property
    def root(self) -> Path:
        """The folder the globs and paths are relative to."""
        return self.path.parent if self.path is not None else Path.cwd()

    def default_paths(self) -> list[str]:
        """``paths`` as the working folder reaches them."""
        return [os.path.relpath(self.root / p) for p in self.paths]

    def allowed_roots(self) -> list[Path]:
        """``allow_paths`` as folders (scenes may read files inside them)."""
        return [self.root / p for p in self.allow_paths]

    def baseline_path(self) -> str | None:
        """``baseline`` as the working folder reaches it."""
        return os.path.relpath(self.root / self.baseline) if self.baseline is not None else None

    def settings_for(self, file: str | Path) -> FileSettings:
        matching = [o for o in self.overrides if self._matches(file, o.pattern)]
        chosen = next((o.profiles for o in reversed(matching) if o.profiles is not None), None)
        defines = dict(self.defines)
        for o in matching:
            defines.update(o.defines)
        ignore = self.ignore + tuple(i for o in matching for i in o.ignore)
        return FileSettings(chosen, self.profiles, defines, ignore)

    def excluded(self, file: str | Path) -> bool:
        return any(self._matches(file, pattern) for pattern in self.exclude)

    def _matches(self, file: str | Path, pattern: str) -> bool:
        try:
            relative = Path(file).resolve().relative_to(self.root.resolve()).as_posix()
        except ValueError:  # outside the project
            return False
        pattern = pattern.rstrip("/")
        return (fnmatch.fnmatchcase(relative, pattern) or fnmatch.fnmatchcase(relative, pattern + "/*")
                or ("/" not in pattern and fnmatch.fnmatchcase(Path(relative).name, pattern)))


NO_CONFIG = Config()


# ---------------------------------------------------------------- finding and loading
def find_config(start: Path | None = None) -> Path | None:
    """The nearest ``smcheck.toml``, or ``pyproject.toml`` with ``[tool.smcheck]``, in ``start``
    (default: the working folder) or a folder above it."""
    start = (start or Path.cwd()).resolve()
    for folder in (start, *start.parents):
        if (folder / CONFIG_NAME).is_file():
            return folder / CONFIG_NAME
        pyproject = folder / PYPROJECT
        if pyproject.is_file() and _TOOL_TABLE.search(_read(pyproject)):
            return pyproject
    return None


def discover(explicit: str | None = None, disabled: bool = False) -> Config:
    """The configuration the CLI uses: ``--config PATH``, none with ``--no-config``, else the
    one :func:`find_config` finds (none: every setting at its default)."""
    if disabled:
        return NO_CONFIG
    if explicit is not None:
        path = Path(explicit)
        if not path.is_file():
            raise ConfigError(Diagnostic("error", None, f"--config {explicit}: no such file", "E-config"))
        return load_config(path)
    found = find_config()
    return load_config(found) if found is not None else NO_CONFIG


def load_config(path: str | Path) -> Config:
    from smcheck.frontend.load import read_text_file

    path = Path(path)
    shown = _shown(path)
    try:
        text = read_text_file(path, "configuration")
    except SmcheckError as exc:
        raise ConfigError(exc.diagnostics) from None
    return parse_config(text, shown, table=("tool", "smcheck") if path.name == PYPROJECT else (), path=path)


def parse_config(text: str, filename: str, table: tuple[str, ...] = (), path: Path | None = None) -> Config:
    """Check the configuration ``text`` (the table at the key path ``table``, e.g.
    ``("tool", "smcheck")`` in a pyproject.toml); a ConfigError lists every problem."""
    try:
        data: Any = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(toml_syntax_error(exc, filename, text, "E-config-syntax")) from None
    for key in table:
        data = data.get(key, {}) if isinstance(data, dict) else {}
    spans = {k[len(table):]: Span(filename, *pos) for k, pos in key_positions(text).items() if k[:len(table)] == table}
    reader = _Reader(filename, spans, table)
    config = reader.config(data, path if path is not None else Path(filename))
    if reader.sink.has_errors:
        raise ConfigError(reader.sink.errors)
    return config


def _shown(path: Path) -> str:
    """The configuration's name in messages: relative to the working folder (``../pyproject.toml``
    when found above it)."""
    try:
        return os.path.relpath(path)
    except ValueError:  # another drive on Windows
        return str(path)


def _read(path: Path) -> str:
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return ""


# ---------------------------------------------------------------- checking
class _Bad(Exception):
    """A value of the wrong type; the message completes 'KEY: expected ...'."""


def _describe(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return repr(value)
    if isinstance(value, (int, float)):
        return f"the number {value}"
    return {list: "an array", dict: "a table"}.get(type(value), type(value).__name__)


def _suggest(name: str, options) -> str:
    close = difflib.get_close_matches(name, list(options), n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


def _key_text(key: tuple[str, ...]) -> str:
    """A key path as TOML writes it: ``overrides."ps20/*.frag".profile``."""
    return ".".join(part if re.fullmatch(r"[A-Za-z0-9_-]+", part) else f'"{part}"' for part in key)


def _strings(value: Any) -> tuple[str, ...]:
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise _Bad(f"expected an array of strings, got {_describe(value)}")
    return tuple(value)


def _string(value: Any) -> str:
    if not isinstance(value, str) or not value:
        raise _Bad(f"expected a file name, got {_describe(value)}")
    return value


def _profile_list(value: Any) -> tuple[str, ...]:
    names = (value,) if isinstance(value, str) else value
    if not isinstance(names, list | tuple) or not names or not all(isinstance(v, str) for v in names):
        raise _Bad(f"expected a profile name or an array of them, got {_describe(value)}")
    for name in names:
        if name not in profiles.names():
            raise _Bad(profiles.unknown_profile_message(name))
    return tuple(names)


def _define_table(value: Any) -> dict[str, str]:
    if not isinstance(value, dict):
        raise _Bad(f"expected a table of macros (NAME = value), got {_describe(value)}")
    out = {}
    for name, v in value.items():
        if not name.isidentifier():
            raise _Bad(f"{name!r} is not a macro name")
        if isinstance(v, bool) or not isinstance(v, (str, int, float)):
            raise _Bad(f"{name}: expected a string or a number, got {_describe(v)}")
        out[name] = str(v)
    return out


def _format(value: Any) -> str:
    if value not in FORMATS:
        raise _Bad(f"expected one of {', '.join(FORMATS)}, got {_describe(value)}")
    return value


_TOP_KEYS: dict[str, Callable[[Any], Any]] = {
    "profile": _profile_list, "defines": _define_table, "format": _format, "paths": _strings,
    "exclude": _strings, "ignore": _strings, "overrides": lambda v: v, "baseline": _string,
    "allow_paths": _strings,
}
_OVERRIDE_KEYS: dict[str, Callable[[Any], Any]] = {"profile": _profile_list, "defines": _define_table,
                                                   "ignore": _strings}


class _Reader:
    """Checks the parsed table key by key, collecting located diagnostics."""

    def __init__(self, filename: str, spans: Mapping[tuple[str, ...], Span], table: tuple[str, ...]):
        self.filename, self.spans, self.sink = filename, spans, DiagnosticSink()
        self.prefix = ".".join(table) + "." if table else ""

    def config(self, data: Any, path: Path) -> Config:
        top = self.fields(data, (), _TOP_KEYS)
        overrides = tuple(self.override(pattern, body) for pattern, body in self.table(top.get("overrides"), ("overrides",)).items())
        return Config(path=path, profiles=top.get("profile"), defines=top.get("defines", {}), format=top.get("format"),
                      paths=top.get("paths", ()), exclude=top.get("exclude", ()),
                      ignore=self.codes(top.get("ignore", ()), ("ignore",)), overrides=overrides,
                      baseline=top.get("baseline"), allow_paths=top.get("allow_paths", ()),
                      warnings=tuple(d for d in self.sink.items if d.severity == "warning"))

    def override(self, pattern: str, body: Any) -> Override:
        key = ("overrides", pattern)
        fields = self.fields(self.table(body, key), key, _OVERRIDE_KEYS)
        return Override(pattern, fields.get("profile"), fields.get("defines", {}),
                        self.codes(fields.get("ignore", ()), key + ("ignore",)))

    def table(self, value: Any, key: tuple[str, ...]) -> dict:
        if value is None:
            return {}
        if not isinstance(value, dict):
            self.error(key, f"expected a table, got {_describe(value)}")
            return {}
        return value

    def fields(self, data: Any, key: tuple[str, ...], schema: Mapping[str, Callable[[Any], Any]]) -> dict:
        out = {}
        for name, value in self.table(data, key).items():
            where = key + (name,)
            if name not in schema:
                self.error(where, f"unknown key {name!r}{_suggest(name, schema)} (known: {', '.join(schema)})")
                continue
            try:
                out[name] = schema[name](value)
            except _Bad as exc:
                self.error(where, str(exc))
        return out

    def codes(self, codes: tuple[str, ...], key: tuple[str, ...]) -> IgnoredCodes:
        span = self.span(key)
        for code in codes:
            if code not in RULES:
                self.sink.warning(span, unknown_code_message(code), "W-suppression-unknown")
            elif not suppressible(code):
                self.sink.warning(span, f"{code} cannot be ignored: only budget overruns (E-budget-*) and "
                                  "warnings can", "W-suppression-not-allowed")
        return tuple((code, span) for code in codes)

    def error(self, key: tuple[str, ...], message: str) -> None:
        self.sink.error(self.span(key), f"{self.prefix}{_key_text(key)}: {message}", "E-config")

    def span(self, key: tuple[str, ...]) -> Span:
        return locate(self.spans, key, self.filename)
