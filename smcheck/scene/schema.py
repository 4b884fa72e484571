"""Scene files: the TOML description that the CPU interpreter and the GPU renderer both consume.

:func:`load_scene` reads and validates a scene (schema in ``docs/scenes.md``) into frozen
dataclasses.  Every problem is a located diagnostic naming the key
(``scene.toml:7:1: error: [camera] unknown key 'fovy' (did you mean 'fov_y'?)``); all problems of a
file are reported together.  tomllib keeps no positions, so :func:`key_positions` recovers each
key's line and column from the raw text.  Checks that need the shader's interface live in
:func:`validate_against_shader`, which the pipeline calls after the front end.

    >>> scene = load_scene("shaders/scenes/normal_map.toml")      # doctest: +SKIP
    >>> scene.resolution, scene.textures["normalBumpMap"].generator  # doctest: +SKIP
    ((512, 512), 'bricks')
"""

from __future__ import annotations

import difflib
import math
import os
import re
import stat
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Mapping

from smcheck.d3d9.profiles import names as profile_names
from smcheck.diagnostics import Diagnostic, DiagnosticSink, SmcheckError, Span
from smcheck.scene.images import MAX_SIDE, is_power_of_two
from smcheck.shipped import resolve_name, shipped_dir

try:  # Python >= 3.11
    import tomllib
except ModuleNotFoundError:  # pragma: no cover - Python 3.10
    import tomli as tomllib  # type: ignore[no-redef]

PROFILES = profile_names()  # d3d9/data/profiles.toml
FILTERS = ("nearest", "linear", "trilinear")
WRAPS = ("repeat", "clamp", "mirror")
# Built-in per-pixel attributes a [varyings] entry can name, with their GLSL types (raster.py).
ATTRIBUTE_TYPES: dict[str, str] = {
    "texcoord": "vec2",
    "tangent_eye": "vec3",
    "tangent_light": "vec3",
    "world_position": "vec3",
    "world_normal": "vec3",
    "tangent": "vec3",
    "bitangent": "vec3",
    "eye_depth": "float",
    "clip_position": "vec4",
}
SAMPLER_TYPES = ("sampler2D", "samplerCube", "sampler3D")
MAX_RESOLUTION = 8192
MAX_TEXTURE_SIZE = MAX_SIDE  # images.py checks image files against the same limit
DEFAULT_BUMP_SCALE = 0.05


# ---------------------------------------------------------------- the scene model
@dataclass(frozen=True)
class Camera:
    eye: tuple[float, float, float] = (0.0, -1.6, 0.9)
    target: tuple[float, float, float] = (0.0, 0.0, 0.0)
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov_y: float = 45.0  # degrees, full vertical angle


@dataclass(frozen=True)
class Quad:
    size: tuple[float, float] = (2.0, 2.0)
    uv_scale: tuple[float, float] = (1.0, 1.0)


@dataclass(frozen=True)
class Light:
    direction: tuple[float, float, float] = (0.3, -0.4, 0.85)  # towards the light, world space


@dataclass(frozen=True)
class TextureSpec:
    """One ``[textures.NAME]`` table: a generator or an image file, and how to sample it."""

    name: str
    generator: str | None = None
    path: Path | None = None  # resolved against the scene file's folder
    size: int = 256
    filter: str = "trilinear"
    wrap: str = "repeat"
    seed: int = 1
    bump_scale: float = DEFAULT_BUMP_SCALE
    text: str | None = None  # raised_text only

    @property
    def needs_mipmaps(self) -> bool:
        return self.filter == "trilinear"


@dataclass(frozen=True)
class Scene:
    path: Path
    shader: str  # as written in the file
    shader_path: Path  # resolved
    profile: str | None = None
    resolution: tuple[int, int] = (512, 512)  # (width, height)
    camera: Camera = Camera()
    quad: Quad = Quad()
    light: Light = Light()
    textures: Mapping[str, TextureSpec] = field(default_factory=dict)
    uniforms: Mapping[str, Any] = field(default_factory=dict)  # float | int | bool | tuple
    varyings: Mapping[str, str] = field(default_factory=dict)  # shader varying -> attribute
    defines: Mapping[str, str] = field(default_factory=dict)
    spans: Mapping[tuple[str, ...], Span] = field(default_factory=dict, compare=False, repr=False)

    def span(self, *key: str) -> Span:
        """Where ``key`` (e.g. ``("uniforms", "bumpScale")``; a struct member's ``"light.color"``
        is ``("uniforms", "light", "color")``) is written, or its closest table."""
        return locate(self.spans, tuple(part for k in key for part in k.split(".")), str(self.path))

    @property
    def width(self) -> int:
        return self.resolution[0]

    @property
    def height(self) -> int:
        return self.resolution[1]


# ---------------------------------------------------------------- key positions
_HEADER = re.compile(r"^\s*\[\[?\s*([^\]]+?)\s*\]\]?\s*(#.*)?$")
_KEY = re.compile(r"""^\s*((?:[A-Za-z0-9_-]+|"[^"]*"|'[^']*')(?:\s*\.\s*(?:[A-Za-z0-9_-]+|"[^"]*"|'[^']*'))*)\s*=""")
_KEY_PART = re.compile(r"""[A-Za-z0-9_-]+|"[^"]*"|'[^']*'""")


def _split_key(dotted: str) -> tuple[str, ...]:
    return tuple(p.strip("\"'") for p in _KEY_PART.findall(dotted))


def key_positions(text: str) -> dict[tuple[str, ...], tuple[int, int]]:
    """1-based (line, column) of every table header and ``key =`` in a TOML text.

        >>> key_positions('a = 1\\n[cam]\\n  eye = [1,\\n 2]\\n')[("cam", "eye")]
        (3, 3)

    Lines inside multi-line arrays and strings are skipped; keys of inline tables are not
    indexed (their diagnostics point at the enclosing key).
    """
    positions: dict[tuple[str, ...], tuple[int, int]] = {}
    table: tuple[str, ...] = ()
    depth = 0  # open brackets of a multi-line value
    in_string: str | None = None
    for number, line in enumerate(text.splitlines(), 1):
        if in_string:
            if in_string in line:
                in_string = None
            continue
        if depth == 0:
            header = _HEADER.match(line)
            key = None if header else _KEY.match(line)
            if header:
                table = _split_key(header.group(1))
                positions.setdefault(table, (number, line.index("[") + 1))
                continue
            if key:
                path = table + _split_key(key.group(1))
                positions.setdefault(path, (number, len(line) - len(line.lstrip()) + 1))
                line = line[key.end():]
        if line.count('"""') % 2 or line.count("'''") % 2:
            in_string = '"""' if '"""' in line else "'''"
        depth = max(0, depth + _bracket_balance(line))
    return positions


def _bracket_balance(line: str) -> int:
    balance, quote = 0, None
    for ch in line:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "\"'":
            quote = ch
        elif ch == "#":
            break
        elif ch in "[{":
            balance += 1
        elif ch in "]}":
            balance -= 1
    return balance


def locate(spans: Mapping[tuple[str, ...], Span], key: tuple[str, ...], filename: str) -> Span:
    """The span of ``key``, else of the nearest enclosing table that is written (or the first of
    its sub-tables, as ``[textures.a]`` for ``textures``), else line 1."""
    for n in range(len(key), 0, -1):
        if key[:n] in spans:
            return spans[key[:n]]
        inside = [span for k, span in spans.items() if k[:n] == key[:n]]
        if inside:
            return min(inside, key=lambda span: (span.line, span.column))
    return Span(filename, 1, 1)


# ---------------------------------------------------------------- value checkers
class _Bad(Exception):
    """A value of the wrong shape; the message completes 'KEY: ...'."""


#: The largest magnitude a scene number may have: what a float32 uniform register can hold.
FLOAT32_MAX = 3.4028234663852886e38


def _number(v: Any) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise _Bad(f"expected a number, got {_describe(v)}")
    _check_float32(v)
    return float(v)


def _check_float32(v: int | float) -> None:
    """TOML allows nan, inf and integers of any size; a scene number must fit a float32."""
    if isinstance(v, float) and not math.isfinite(v):
        raise _Bad(f"expected a finite number, got {v}")
    if not _finite_float32(v):
        raise _Bad(f"expected a number within +-{FLOAT32_MAX:.4g} (float32), got {_short(v)}")


def _finite_float32(v: int | float) -> bool:
    return abs(v) <= FLOAT32_MAX if isinstance(v, int) else math.isfinite(v) and abs(v) <= FLOAT32_MAX


def _short(v: Any) -> str:
    text = str(v)
    return text if len(text) <= 24 else f"{text[:10]}...{text[-6:]} ({len(text)} digits)"


def _numbers(n: int) -> Callable[[Any], tuple[float, ...]]:
    def check(v: Any) -> tuple[float, ...]:
        if not isinstance(v, list) or len(v) != n:
            raise _Bad(f"expected an array of {n} numbers, got {_describe(v)}")
        return tuple(_number(x) for x in v)

    return check


def _positive_ints(n: int, limit: int) -> Callable[[Any], tuple[int, ...]]:
    def check(v: Any) -> tuple[int, ...]:
        if not isinstance(v, list) or len(v) != n or not all(_is_int(x) and 0 < x <= limit for x in v):
            got = _describe(v) if not isinstance(v, list) or len(v) != n else _toml(v)
            raise _Bad(f"expected an array of {n} integers in 1..{limit}, got {got}")
        return tuple(v)

    return check


def _string(v: Any) -> str:
    if not isinstance(v, str):
        raise _Bad(f"expected a string, got {_describe(v)}")
    return v


def _integer(v: Any) -> int:
    if not _is_int(v):
        raise _Bad(f"expected an integer, got {_describe(v)}")
    return v


def _seed(v: Any) -> int:
    n = _integer(v)
    if not 0 <= n < 2**32:
        raise _Bad(f"expected an integer in 0..{2**32 - 1}, got {_short(n)}")
    return n


def _choice(options: tuple[str, ...]) -> Callable[[Any], str]:
    def check(v: Any) -> str:
        s = _string(v)
        if s not in options:
            raise _Bad(f"unknown value {s!r}{_suggest(s, options)}; expected one of {', '.join(options)}")
        return s

    return check


def _texture_size(v: Any) -> int:
    n = _integer(v)
    if not (is_power_of_two(n) and n <= MAX_TEXTURE_SIZE):
        raise _Bad(f"expected a power of two in 1..{MAX_TEXTURE_SIZE}, got {n}")
    return n


def _fov(v: Any) -> float:
    f = _number(v)
    if not 0.0 < f < 180.0:
        raise _Bad(f"expected an angle in degrees between 0 and 180, got {v}")
    return f


#: Numbers one scene uniform may hold: an array uniform as large as the roomiest profile's 224
#: float constant registers, four components each.
MAX_UNIFORM_NUMBERS = 1024


def _uniform_value(v: Any) -> Any:
    """A number, boolean or scene quantity name; an array of up to 16 of them (a vector, a matrix
    column by column, or an array of scalars); an array of such arrays (an array uniform,
    element by element); or a table (a struct, member by member)."""
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        _check_float32(v)
    if isinstance(v, (bool, int, float, str)):  # a string names a scene quantity (resolved later)
        return v
    if isinstance(v, dict):
        return {name: _uniform_value(member) for name, member in v.items()}
    if isinstance(v, list) and v and all(isinstance(x, list) for x in v):
        elements = tuple(_numbers_list(x, 16) for x in v)
        if sum(map(len, elements)) > MAX_UNIFORM_NUMBERS:
            raise _Bad(f"expected at most {MAX_UNIFORM_NUMBERS} numbers in all, got {sum(map(len, elements))}")
        return elements
    if isinstance(v, list):
        return _numbers_list(v, MAX_UNIFORM_NUMBERS)
    raise _Bad("expected a number, a boolean, an array of them, an array of arrays, a table (a struct) "
               f"or a scene quantity name, got {_describe(v)}")


def _numbers_list(v: list, most: int) -> tuple:
    if not (1 <= len(v) <= most and all(isinstance(x, (bool, int, float)) for x in v)):
        raise _Bad(f"expected an array of 1 to {most} numbers or booleans, got {_short(_toml(v))}")
    if not all(isinstance(x, bool) or math.isfinite(x) for x in v):
        raise _Bad(f"expected finite numbers, got {_short(_toml(v))}")
    if not all(isinstance(x, bool) or _finite_float32(x) for x in v):
        raise _Bad(f"expected numbers within +-{FLOAT32_MAX:.4g} (float32), got {_short(_toml(v))}")
    return tuple(v)


def _struct_members(values: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"light": {"color": (1, 1, 1)}}`` -> ``{"light.color": (1, 1, 1)}``: the names the IR
    and GL give struct members."""
    flat: dict[str, Any] = {}
    for name, value in values.items():
        if isinstance(value, dict):
            flat.update(_struct_members(value, f"{prefix}{name}."))
        else:
            flat[prefix + name] = value
    return flat


def _define_value(v: Any) -> str:
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, (int, float, str)):
        return str(v)
    raise _Bad(f"expected a number, a boolean or a string, got {_describe(v)}")


def _toml(v: Any) -> str:
    """A value as written in TOML (``[0, 16]``, ``nan``), for messages."""
    if isinstance(v, list):
        return "[" + ", ".join(_toml(x) for x in v) + "]"
    if isinstance(v, bool):
        return "true" if v else "false"
    return repr(v) if isinstance(v, str) else str(v)


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _describe(v: Any) -> str:
    kinds = {bool: "a boolean", int: "an integer", float: "a number", str: "a string", dict: "a table"}
    if isinstance(v, list):
        return f"an array of {len(v)}"
    return kinds.get(type(v), type(v).__name__)


def _suggest(name: str, options) -> str:
    close = difflib.get_close_matches(name, list(options), n=1, cutoff=0.6)
    return f" (did you mean {close[0]!r}?)" if close else ""


#: The procedural generators of textures.py (a test keeps the two lists equal); named here so
#: that loading a scene does not import numpy.
GENERATOR_NAMES = ("bricks", "bumps", "raised_text", "flat", "fur", "checker", "albedo_bricks", "albedo_wood", "albedo_fur")

# Fixed-key tables: key -> checker.  "textures", "uniforms", "varyings", "defines" are open tables.
TOP_KEYS: dict[str, Callable[[Any], Any] | None] = {
    "shader": _string,
    "profile": _choice(PROFILES),
    "resolution": _positive_ints(2, MAX_RESOLUTION),
    "camera": None,
    "quad": None,
    "light": None,
    "textures": None,
    "uniforms": None,
    "varyings": None,
    "defines": None,
}
CAMERA_KEYS = {"eye": _numbers(3), "target": _numbers(3), "up": _numbers(3), "fov_y": _fov}
QUAD_KEYS = {"size": _numbers(2), "uv_scale": _numbers(2)}
LIGHT_KEYS = {"direction": _numbers(3)}
TEXTURE_KEYS = {
    "generator": None,  # checked against GENERATOR_NAMES
    "path": _string,
    "size": _texture_size,
    "filter": _choice(FILTERS),
    "wrap": _choice(WRAPS),
    "seed": _seed,
    "bump_scale": _number,
    "text": _string,
}


# ---------------------------------------------------------------- loading
class _Reader:
    """Walks the parsed TOML and collects located diagnostics."""

    def __init__(self, filename: str, spans: dict[tuple[str, ...], Span], sink: DiagnosticSink):
        self.filename, self.spans, self.sink = filename, spans, sink

    def error(self, key: tuple[str, ...], message: str, code: str) -> None:
        self.sink.error(locate(self.spans, key, self.filename), message, code=code)

    def table(self, data: Any, key: tuple[str, ...]) -> dict:
        if data is None:
            return {}
        if not isinstance(data, dict):
            self.error(key, f"{_name(key)}: expected a table, got {_describe(data)}", "E-scene-type")
            return {}
        return data

    def fields(self, data: dict, key: tuple[str, ...], schema: Mapping[str, Callable | None]) -> dict:
        """Check a fixed-key table: unknown keys and bad values are reported, good ones returned."""
        out = {}
        for name, value in data.items():
            where = key + (name,)
            if name not in schema:
                self.error(where, f"{_table(key)}unknown key {name!r}{_suggest(name, schema)}", "E-scene-key")
            elif schema[name] is not None:
                checked = self.value(where, value, schema[name])
                if checked is not None:
                    out[name] = checked
            else:
                out[name] = value
        return out

    def value(self, key: tuple[str, ...], value: Any, check: Callable[[Any], Any]) -> Any:
        try:
            return check(value)
        except _Bad as exc:
            self.error(key, f"{_name(key)}: {exc}", "E-scene-type")
            return None


def _name(key: tuple[str, ...]) -> str:
    return ".".join(key)


def _table(key: tuple[str, ...]) -> str:
    return f"[{_name(key)}] " if key else ""


#: Folders besides the scene's own and the shipped shaders that a scene may read files from
#: (``--allow-path DIR``, the configuration's ``allow_paths``); set by the command line.
allowed_roots: tuple[Path, ...] = ()


def access_problem(path: Path, scene_dir: Path) -> str | None:
    """Why a scene may not read ``path``, or None: it must be a regular file (a FIFO would block
    the read forever, a device never end) whose real location, links followed, lies inside the
    scene's folder, the shipped shaders or an allowed root (so a published CI log can never show
    a line of ``/etc/passwd`` that a scene named).  A missing file or a folder is the caller's to
    report."""
    try:
        real = path.resolve(strict=True)
        mode = os.stat(real).st_mode  # stat, never open: opening a FIFO blocks
    except (OSError, RuntimeError):  # missing, or a loop of links
        return None
    roots = (scene_dir.resolve(), shipped_dir(), *(Path(r).resolve() for r in allowed_roots))
    if not any(real.is_relative_to(root) for root in roots):
        return (f"{real} lies outside the scene's folder and the shipped shaders; "
                "--allow-path DIR (or allow_paths in the configuration) allows another folder")
    if not (stat.S_ISREG(mode) or stat.S_ISDIR(mode)):  # a folder: the caller says "is a folder"
        return "is not a regular file (a FIFO, device or socket); scenes read only files"
    return None


def resolve_shader(name: str, scene_dir: Path) -> Path | None:
    """A shader path relative to the scene file, else a shipped shader name (``ps30/a.frag`` or
    ``smcheck:ps30/a.frag``); None if neither."""
    if name.startswith("smcheck:"):
        shipped = resolve_name(name)
        return shipped if shipped.is_file() else None
    for candidate in (scene_dir / name, shipped_dir() / name):
        if candidate.is_file():
            return candidate
    return None


def parse_scene(text: str, filename: str, base_dir: Path | None = None, sink: DiagnosticSink | None = None) -> Scene:
    """Validate scene ``text``; raise :class:`SmcheckError` with every error found.

    Warnings go to ``sink`` when one is given.
    """
    sink = sink if sink is not None else DiagnosticSink()
    errors_before = len(sink.errors)
    base_dir = base_dir if base_dir is not None else Path(filename).parent
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise SmcheckError(toml_syntax_error(exc, filename, text)) from None
    spans = {k: Span(filename, line, col) for k, (line, col) in key_positions(text).items()}
    reader = _Reader(filename, spans, sink)
    top = reader.fields(data, (), TOP_KEYS)
    if "shader" not in data:
        sink.error(Span(filename, 1, 1), "missing required key 'shader' (the fragment shader to render)", code="E-scene-missing")
    shader = top.get("shader")
    shader_path = resolve_shader(shader, base_dir) if shader else None
    refused = access_problem(shader_path or base_dir / shader, base_dir) if shader else None
    if refused:
        reader.error(("shader",), f"shader: {shader!r}: {refused}", "E-scene-access")
        shader_path = None
    elif shader and shader_path is None and (base_dir / shader).is_dir():
        reader.error(("shader",), f"shader: {shader!r} is a folder, expected a shader file", "E-scene-file")
    elif shader and shader_path is None:
        reader.error(("shader",), f"shader: no file {shader!r} next to the scene nor among the shipped shaders ({shipped_dir()})", "E-scene-file")
    scene = Scene(
        path=Path(filename),
        shader=shader or "",
        shader_path=shader_path or Path(shader or ""),
        profile=top.get("profile"),
        resolution=top.get("resolution", (512, 512)),
        camera=Camera(**reader.fields(reader.table(data.get("camera"), ("camera",)), ("camera",), CAMERA_KEYS)),
        quad=Quad(**reader.fields(reader.table(data.get("quad"), ("quad",)), ("quad",), QUAD_KEYS)),
        light=Light(**reader.fields(reader.table(data.get("light"), ("light",)), ("light",), LIGHT_KEYS)),
        textures=_textures(reader, data, base_dir),
        uniforms=_struct_members(_open_table(reader, data, "uniforms", _uniform_value)),
        varyings=_open_table(reader, data, "varyings", _choice(tuple(ATTRIBUTE_TYPES))),
        defines=_open_table(reader, data, "defines", _define_value, identifiers=True),
        spans=spans,
    )
    _check_geometry(reader, scene)
    if len(sink.errors) == errors_before:
        scene = _resolve_uniforms(reader, scene)
    if len(sink.errors) > errors_before:
        raise SmcheckError(sink.errors[errors_before:])
    return scene


def load_scene(path: str | Path, sink: DiagnosticSink | None = None) -> Scene:
    """Read and validate a scene file (see :func:`parse_scene`); ``smcheck:scenes/a.toml`` names
    a shipped one."""
    from smcheck.frontend.load import read_text_file

    path = resolve_name(str(path))
    text = read_text_file(path, "scene")
    return parse_scene(text, str(path), path.parent, sink)


def toml_syntax_error(exc: Exception, filename: str, text: str | None = None, code: str = "E-scene-syntax") -> Diagnostic:
    """tomllib's error, located at the line and column it names (the scene loader's and the
    configuration's)."""
    message = str(exc)
    found = re.search(r"\(at line (\d+), column (\d+)\)", message)
    at_end = re.search(r"\(at end of document\)", message)
    if found:
        message = message[: found.start()].strip()
        span = Span(filename, int(found.group(1)), int(found.group(2)))
    elif at_end and text is not None:  # point after the last character, where the parser gave up
        message = message[: at_end.start()].strip() + " at the end of the file"
        lines = text.splitlines() or [""]
        span = Span(filename, len(lines), len(lines[-1]) + 1)
    else:
        span = Span(filename, 1, 1)
    return Diagnostic("error", span, f"TOML syntax error: {message}", code)


def _open_table(reader: _Reader, data: dict, name: str, check: Callable, identifiers: bool = False) -> dict:
    out = {}
    for key, value in reader.table(data.get(name), (name,)).items():
        if identifiers and not key.isidentifier():
            reader.error((name, key), f"[{name}] {key!r} is not a valid macro name", "E-scene-key")
            continue
        checked = reader.value((name, key), value, check)
        if checked is not None:
            out[key] = checked
    return out


def _textures(reader: _Reader, data: dict, base_dir: Path) -> dict[str, TextureSpec]:
    from smcheck.scene.images import ImageError, probe_image

    bump_default = data.get("uniforms", {}).get("bumpScale", DEFAULT_BUMP_SCALE) if isinstance(data.get("uniforms"), dict) else DEFAULT_BUMP_SCALE
    if not isinstance(bump_default, (int, float)) or isinstance(bump_default, bool):
        bump_default = DEFAULT_BUMP_SCALE
    specs = {}
    for name, table in reader.table(data.get("textures"), ("textures",)).items():
        key = ("textures", name)
        fields = reader.fields(reader.table(table, key), key, TEXTURE_KEYS)
        if not isinstance(table, dict):
            continue
        generator, path = fields.get("generator"), fields.get("path")
        if ("generator" in table) == ("path" in table):
            reader.error(key, f"[textures.{name}] needs exactly one of 'generator' or 'path'", "E-scene-missing")
            continue
        if generator is not None:
            generator = reader.value(key + ("generator",), generator, _choice(GENERATOR_NAMES))
            if generator is None:
                continue
        resolved = None
        if path is not None:
            resolved = base_dir / path
            refused = access_problem(resolved, base_dir)
            if refused:
                reader.error(key + ("path",), f"textures.{name}.path: {path!r}: {refused}", "E-scene-access")
                continue
            try:
                probe_image(resolved)
            except ImageError as exc:
                reader.error(key + ("path",), f"textures.{name}.path: {path!r}: {exc}", "E-scene-file")
                continue
        fields.update(generator=generator, path=resolved)
        fields.setdefault("bump_scale", float(bump_default))
        specs[name] = TextureSpec(name=name, **fields)
    return specs


#: Pixels a scene may have unless the command line allows more (``--max-pixels``): the interpreter
#: needs about BYTES_PER_PIXEL bytes per pixel (measured: 2.4 GB at 4096 x 4096), so the default
#: keeps a run near 1.2 GB.
DEFAULT_MAX_PIXELS = 2048 * 4096
BYTES_PER_PIXEL = 150
max_pixels = DEFAULT_MAX_PIXELS


def _pixel_count(pixels: int) -> str:
    """``8388608`` -> ``'8.4M pixels'``; counts under a million are written out whole."""
    return f"{pixels / 1e6:.1f}M pixels" if pixels >= 1_000_000 else f"{pixels} pixels"


def _check_size(reader: _Reader, scene: Scene) -> None:
    pixels = scene.width * scene.height
    if pixels > max_pixels:
        need = pixels * BYTES_PER_PIXEL / 2**20
        reader.error(("resolution",), f"resolution: {scene.width}x{scene.height} is {_pixel_count(pixels)}, which "
                     f"would need about {need:,.0f} MiB; scenes are limited to {_pixel_count(max_pixels)} "
                     "(--max-pixels N raises the limit)", "E-scene-limit")


def _check_geometry(reader: _Reader, scene: Scene) -> None:
    """The camera must see the front side of a non-degenerate quad that lies wholly in front of it."""
    import math

    _check_size(reader, scene)
    cam = scene.camera
    forward = [t - e for t, e in zip(cam.target, cam.eye)]
    if math.hypot(*forward) < 1e-9:
        reader.error(("camera", "target"), "camera.target: must differ from camera.eye", "E-scene-value")
        return
    cross = (forward[1] * cam.up[2] - forward[2] * cam.up[1], forward[2] * cam.up[0] - forward[0] * cam.up[2], forward[0] * cam.up[1] - forward[1] * cam.up[0])
    if math.hypot(*cross) < 1e-9 * math.hypot(*forward) * max(math.hypot(*cam.up), 1e-30):
        reader.error(("camera", "up"), "camera.up: must not be zero or parallel to the view direction", "E-scene-value")
        return
    if min(scene.quad.size) <= 0:
        reader.error(("quad", "size"), "quad.size: both sides must be positive", "E-scene-value")
        return
    if 0.0 in scene.quad.uv_scale:
        reader.error(("quad", "uv_scale"), "quad.uv_scale: must not be 0 (the texture would be squeezed to a line)", "E-scene-value")
    depths = corner_depths(scene)
    if min(depths) <= 1e-6 * max(1.0, max(depths)):
        reader.error(("camera", "eye"), "camera: every corner of the quad must lie in front of the eye", "E-scene-value")
    if math.hypot(*scene.light.direction) < 1e-12:
        reader.error(("light", "direction"), "light.direction: must not be the zero vector", "E-scene-value")


def corner_depths(scene: Scene) -> list[float]:
    """Distance of each quad corner (raster.py's order) along the view axis; > 0 in front."""
    import math

    eye, target = scene.camera.eye, scene.camera.target
    forward = [t - e for t, e in zip(target, eye)]
    length = math.hypot(*forward)
    sx, sy = scene.quad.size
    corners = [(-sx / 2, -sy / 2), (sx / 2, -sy / 2), (-sx / 2, sy / 2), (sx / 2, sy / 2)]
    return [((x - eye[0]) * forward[0] + (y - eye[1]) * forward[1] - eye[2] * forward[2]) / length for x, y in corners]


def near_far(scene: Scene) -> tuple[float, float]:
    """The projection's clip planes: half the nearest corner's depth, twice the farthest's."""
    depths = corner_depths(scene)
    return 0.5 * min(depths), 2.0 * max(depths)


# Uniform values that may be given as a string naming a scene quantity, resolved on load.
SCENE_QUANTITIES = ("camera.near", "camera.far", "camera.eye", "light.direction", "quad.world_units_per_uv", "resolution", "textures.NAME.size")


def _scene_quantity(scene: Scene, name: str, texture_sizes: Mapping[str, tuple[int, int]]) -> Any:
    import math

    texture = re.fullmatch(r"textures\.(\w+)\.size", name)
    if texture:
        if texture.group(1) not in texture_sizes:
            raise _Bad(f"{name!r}: the scene has no texture {texture.group(1)!r}{_suggest(texture.group(1), texture_sizes)}")
        return tuple(float(n) for n in texture_sizes[texture.group(1)])
    light = scene.light.direction
    norm = math.hypot(*light) or 1.0
    values = {
        "camera.near": near_far(scene)[0],
        "camera.far": near_far(scene)[1],
        "camera.eye": tuple(scene.camera.eye),
        "light.direction": tuple(c / norm for c in light),
        "quad.world_units_per_uv": scene.quad.size[0] / scene.quad.uv_scale[0],
        "resolution": tuple(float(n) for n in scene.resolution),
    }
    if name not in values:
        raise _Bad(f"unknown scene quantity {name!r}{_suggest(name, values)}; expected a value or one of {', '.join(SCENE_QUANTITIES)}")
    return values[name]


def _resolve_uniforms(reader: _Reader, scene: Scene) -> Scene:
    """Replace string uniform values ("camera.near", ...) by the numbers they name."""
    from dataclasses import replace

    sizes = {n: (t.size, t.size) for n, t in scene.textures.items() if t.generator}
    for name, spec in scene.textures.items():
        if spec.path is not None:
            from smcheck.scene.images import probe_image

            sizes[name] = probe_image(spec.path)
    resolved = {}
    for name, value in scene.uniforms.items():
        if isinstance(value, str):
            value = reader.value(("uniforms", name), value, lambda v: _scene_quantity(scene, v, sizes))
            if value is None:
                continue
        resolved[name] = value
    return replace(scene, uniforms=resolved)


# ---------------------------------------------------------------- checks against the shader
def load_scene_shader(scene: Scene, defines: Mapping[str, str] | None = None):
    """The front end's result for the scene's shader with its ``[defines]`` (``defines``, the
    command line's ``-D``, win); a problem with a scene define is reported at its key, not as a
    ``-D`` the user never gave."""
    from smcheck.frontend.load import load_shader

    frontend = load_shader(scene.shader_path, {**scene.defines, **(defines or {})})
    from_scene = {f"-D {k}={v}: ": k for k, v in scene.defines.items() if k not in (defines or {})}
    frontend.sink.items[:] = [_at_scene_define(scene, d, from_scene) for d in frontend.sink.items]
    return frontend


def _at_scene_define(scene: Scene, diag: Diagnostic, from_scene: Mapping[str, str]) -> Diagnostic:
    from dataclasses import replace

    if diag.span is not None:
        return diag
    for prefix, name in from_scene.items():
        if diag.message.startswith(prefix):
            return replace(diag, span=scene.span("defines", name), message=f"defines.{name}: {diag.message[len(prefix):]}")
    return diag


def validate_against_shader(
    scene: Scene,
    uniforms: Mapping[str, str],
    varyings: Mapping[str, str],
    samplers: Mapping[str, str] | None = None,
) -> list[Diagnostic]:
    """Diagnostics for a scene that does not fit a shader's interface (name -> GLSL type string).

    Samplers may be passed separately or among ``uniforms``; they are told apart by type.
    Errors: a scene uniform the shader lacks or of the wrong shape, a shader varying with no
    source (or a source of another type), a scene varying the shader lacks, a sampler without a
    texture, a texture for no sampler.  Warning: a shader uniform the scene leaves at 0.
    """
    samplers = dict(samplers or {})
    samplers.update({n: t for n, t in uniforms.items() if t in SAMPLER_TYPES})
    plain = {n: t for n, t in uniforms.items() if n not in samplers}
    sink = DiagnosticSink()
    shader = scene.shader_path.name
    for name, value in scene.uniforms.items():
        where = scene.span("uniforms", name)
        if name in samplers:
            sink.error(where, f"uniforms.{name}: is a {samplers[name]}; give it a [textures.{name}] table instead", code="E-scene-uniform")
        elif name not in plain:
            sink.error(where, f"uniforms.{name}: {shader} has no uniform {name!r}{_suggest(name, plain)}", code="E-scene-uniform")
        else:
            problem = uniform_shape_problem(plain[name], value)
            if problem:
                sink.error(where, f"uniforms.{name}: {problem}", code="E-scene-type")
    for name, ty in plain.items():
        if name not in scene.uniforms:
            sink.warning(scene.span("uniforms"), f"uniform {name!r} ({ty}) of {shader} has no value in the scene; it will be 0", code="W-scene-uniform")
    for name, ty in varyings.items():
        source = scene.varyings.get(name)
        if source is None:
            sink.error(scene.span("varyings"), f"varying {name!r} ({ty}) of {shader} has no source: add {name} = \"<attribute>\" to [varyings]"
                       f" (one of {', '.join(a for a, t in ATTRIBUTE_TYPES.items() if t == ty) or 'none of that type'})", code="E-scene-varying")
        elif ATTRIBUTE_TYPES[source] != ty:
            sink.error(scene.span("varyings", name), f"varyings.{name}: {source!r} is a {ATTRIBUTE_TYPES[source]} but {shader} declares {ty} {name}", code="E-scene-varying")
    for name in scene.varyings:
        if name not in varyings:
            sink.error(scene.span("varyings", name), f"varyings.{name}: {shader} has no varying {name!r}{_suggest(name, varyings)}", code="E-scene-varying")
    for name, ty in samplers.items():
        if name not in scene.textures:
            sink.error(scene.span("textures"), f"sampler {name!r} ({ty}) of {shader} has no texture: add a [textures.{name}] table", code="E-scene-texture")
        elif ty != "sampler2D":
            sink.error(scene.span("textures", name), f"textures.{name}: {ty} is not supported by scenes (only sampler2D)", code="E-scene-texture")
    for name in scene.textures:
        if name not in samplers:
            sink.error(scene.span("textures", name), f"textures.{name}: {shader} has no sampler {name!r}{_suggest(name, samplers)}", code="E-scene-texture")
    return sink.items


_COMPONENTS = {"float": 1, "int": 1, "bool": 1, "vec2": 2, "vec3": 3, "vec4": 4, "ivec2": 2, "ivec3": 3, "ivec4": 4,
               "bvec2": 2, "bvec3": 3, "bvec4": 4, "mat2": 4, "mat3": 9, "mat4": 16}


def uniform_shape_problem(glsl_type: str, value: Any) -> str | None:
    """Why ``value`` cannot be a ``glsl_type`` uniform, or None if it can."""
    array = re.fullmatch(r"(\w+)\[(\d+)\]", glsl_type)
    if array:
        return _array_shape_problem(array.group(1), int(array.group(2)), value)
    want = _COMPONENTS.get(glsl_type)
    if want is None:
        return f"uniforms of type {glsl_type} cannot be set from a scene"
    items = value if isinstance(value, tuple) else (value,)
    if any(isinstance(x, tuple) for x in items):
        return f"{glsl_type} needs {want} value{'s' if want > 1 else ''}, got an array of arrays"
    if len(items) != want:
        return f"{glsl_type} needs {want} value{'s' if want > 1 else ''}, got {len(items)}"
    integral = glsl_type.startswith(("int", "ivec"))
    if integral and not all(_is_int(x) for x in items):
        return f"{glsl_type} needs integers"
    if glsl_type.startswith(("bool", "bvec")) and not all(isinstance(x, bool) for x in items):
        return f"{glsl_type} needs true/false"
    return None


def _array_shape_problem(element: str, count: int, value: Any) -> str | None:
    """Why ``value`` cannot be a ``element[count]`` uniform: every element must be given, each an
    array of the element's values (``[[0.4, -0.3, 0.866]]``; scalars may be a flat array)."""
    elements = value if isinstance(value, tuple) else (value,)
    if _COMPONENTS.get(element) == 1 and not any(isinstance(x, tuple) for x in elements):
        elements = tuple((x,) for x in elements)
    if len(elements) != count:
        return f"{element}[{count}] needs {count} element{'s' if count > 1 else ''}, got {len(elements)}"
    for index, item in enumerate(elements):
        problem = uniform_shape_problem(element, item)
        if problem:
            return f"element {index}: {problem}"
    return None
