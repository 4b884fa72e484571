"""The compile driver: a shader source -> front end -> profile -> IR passes -> :class:`Compiled`.

:func:`compile_shader` is the one place that chains the stages; ``smcheck budget`` and
``smcheck ir``, the interpreter's scene runs (``scene.run.run_scene``), bench and stress all call it.

    >>> src = Source("uniform float k; void main() { gl_FragColor = vec4(k); }", "a.frag")
    >>> compiled = compile_shader(src, "ps_2_0", constants={"k": 0.25})
    >>> print(ir.format_program(compiled.program))
    output target=color0, (0.25, 0.25, 0.25, 0.25)
    >>> compiled.profile.name, compiled.profile_reason, compiled.precision, compiled.counts.total
    ('ps_2_0', 'option', 'fp24', 1)

The source is a shader file path, a :class:`Source` (text and the file name its diagnostics name),
or a scene (``scene.schema.Scene``: its shader, with the scene's ``[defines]`` under ``defines``).

The profile, strongest first (:func:`select_profile`, the only place that decides): the
``profile`` argument (``--profile``), a scene's ``profile`` key, a ``// smcheck: profile=ps_2_0``
comment in the shader, the nearest folder named like a profile (``folder`` in
``d3d9/data/profiles.toml``: ps20, ps2a, ps2b, ps30, or the profile's own name), else the default
profile of that file (ps_3_0).  The precision is the ``precision`` argument, else the profile's
``default_precision``; constant folding rounds to it, so the program computes what it will run.

User errors raise :class:`CompileError`, a located :class:`SmcheckError` that also carries the
sources and the profile choice as far as they were known (the budget report shows both).

:func:`compile_program` is the middle end alone, for callers that hold a front-end result
already; :func:`format_ir` is what ``smcheck ir FILE`` prints: the IR after the profile's passes,
with Values and Locals numbered by first appearance (``format_program(stable=True)``).

Nothing here imports numpy.
"""

from __future__ import annotations

import functools
import re
import sys
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Iterable, Mapping, NamedTuple, Union

from smcheck.d3d9 import profiles
from smcheck.d3d9.profiles import Profile, get_profile
from smcheck.diagnostics import Diagnostic, SmcheckError, Span
from smcheck.frontend.load import FrontendResult
from smcheck.ir import nodes as ir

if TYPE_CHECKING:
    from smcheck.d3d9.cost import Counts
    from smcheck.scene.schema import Scene

PROFILE_COMMENT = re.compile(r"//\s*smcheck:\s*profile\s*=\s*([A-Za-z0-9_]+)")


@dataclass(frozen=True)
class Source:
    """Shader text with the file name its diagnostics and spans name (no file is read)."""

    text: str
    filename: str


ShaderSource = Union[str, Path, Source, "Scene"]


class ProfileChoice(NamedTuple):
    """The profile a shader is compiled for, and why: ``reason`` is 'option', 'scene',
    'comment', "folder 'ps20'" (the folder as written) or 'default'."""

    name: str
    reason: str


@dataclass(frozen=True)
class Compiled:
    """One shader compiled for one profile: what every consumer (budget, interpreter, emitters)
    takes.  ``counts`` (the D3D9 budget) is computed on first use."""

    frontend: FrontendResult  # the typed AST, the source texts, the front end's warnings
    program: ir.Program  # after the profile's passes: the program that is counted and run
    profile: Profile
    profile_reason: str  # see ProfileChoice.reason
    precision: str  # the arithmetic the program runs at (and was folded at)
    constants: Mapping[str, Any] = field(default_factory=dict)  # the uniforms it was specialised on
    scene: Scene | None = None
    # the scene checked against the shader's interface (errors only when ``constants`` were not
    # given: a caller that binds the scene's values raises them, see compile_shader)
    scene_diagnostics: tuple[Diagnostic, ...] = ()

    @property
    def filename(self) -> str:
        return self.frontend.filename

    @property
    def sources(self) -> dict[str, str]:
        """Source texts by file name (the shader and its #includes), for caret excerpts."""
        return self.frontend.sources

    @property
    def warnings(self) -> list[Diagnostic]:
        """The front end's and the scene check's diagnostics that are no errors."""
        return [d for d in [*self.frontend.sink.items, *self.scene_diagnostics] if d.severity != "error"]

    @functools.cached_property
    def counts(self) -> Counts:
        """Slots, registers, dependent reads and executed maximum; a program the counter cannot
        charge (a loop without a bound) raises SmcheckError."""
        from smcheck.d3d9.cost import count_or_error

        return count_or_error(self.program, self.profile)


class CompileError(SmcheckError):
    """:func:`compile_shader` stopped.  ``diagnostics`` holds every diagnostic so far (front-end
    warnings and the scene check included); ``scene_diagnostics`` the scene check's alone;
    ``sources`` the texts read; ``choice`` the profile choice (None only before one is made)."""

    def __init__(self, diagnostics: Iterable[Diagnostic], frontend: FrontendResult, choice: ProfileChoice | None,
                 scene_diagnostics: Iterable[Diagnostic] = ()):
        super().__init__(diagnostics)
        self.filename = frontend.filename
        self.sources = dict(frontend.sources)
        self.choice = choice
        self.scene_diagnostics = tuple(scene_diagnostics)


# ---------------------------------------------------------------- the driver
def compile_shader(
    source: ShaderSource,
    profile: str | Profile | None = None,
    *,
    defines: Mapping[str, str] | None = None,
    constants: Mapping[str, Any] | None = None,
    precision: str | None = None,
) -> Compiled:
    """Compile ``source`` for ``profile`` (None: chosen by :func:`select_profile`).

    ``defines`` are macros (for a scene, on top of its ``[defines]``); ``constants`` map uniform
    names to values that become constants (specialisation); ``precision`` overrides the
    profile's default precision.  For a scene, the scene is also checked against the shader's
    declared uniforms, varyings and samplers: an error there stops the compile when
    ``constants`` are given (their values must fit the shader), else it is left in
    :attr:`Compiled.scene_diagnostics` for the caller that binds the scene (``run_scene``).

    An unknown ``profile`` or ``precision`` is a plain :class:`SmcheckError` (a usage error); a
    problem with the shader or the scene is a :class:`CompileError`.
    """
    if profile is not None:
        get_profile(profile)  # an unknown explicit name fails before any work
    _check_precision(precision)
    scene = _scene_of(source)
    frontend = _front_end(source, scene, defines)
    text = frontend.sources.get(frontend.filename, "")
    choice = select_profile(frontend.filename, text, profile, scene.profile if scene is not None else None)
    if choice.name not in profiles.names():
        raise CompileError([unknown_profile_in_comment(frontend.filename, text, choice.name)], frontend, choice)
    if not frontend.ok:
        problems = frontend.sink.items or [Diagnostic("error", None, f"{frontend.filename}: cannot compile")]
        raise CompileError(problems, frontend, choice)
    scene_diagnostics = _check_scene(scene, frontend)
    so_far = [*frontend.sink.items, *scene_diagnostics]
    if constants is not None and any(d.severity == "error" for d in scene_diagnostics):
        raise CompileError(so_far, frontend, choice, scene_diagnostics)
    target = get_profile(choice.name)
    mode = precision or target.default_precision
    try:
        program = compile_program(frontend, target, constants=constants, precision=mode)
    except SmcheckError as exc:
        raise CompileError(_merged(so_far, exc.diagnostics), frontend, choice, scene_diagnostics) from None
    return Compiled(frontend, program, target, choice.reason, mode, dict(constants or {}), scene, scene_diagnostics)


def select_profile(
    path: str | Path,
    text: str,
    explicit: str | Profile | None = None,
    scene_profile: str | None = None,
) -> ProfileChoice:
    """The profile for the shader ``path`` with the text ``text``, by the precedence in the
    module docstring.  A comment may name an unknown profile: the caller reports it at the
    comment (:func:`unknown_profile_in_comment`); an unknown ``explicit`` name raises.

        >>> select_profile("shaders/ps20/x.frag", "void main() {}")
        ProfileChoice(name='ps_2_0', reason="folder 'ps20'")
        >>> select_profile("x.frag", "// smcheck: profile=ps_2_b\\n")
        ProfileChoice(name='ps_2_b', reason='comment')
    """
    if explicit is not None:
        return ProfileChoice(get_profile(explicit).name, "option")
    if scene_profile is not None:
        return ProfileChoice(scene_profile, "scene")
    match = PROFILE_COMMENT.search(text)
    if match:
        return ProfileChoice(match.group(1), "comment")
    by_folder = _profiles_by_folder()
    for folder in Path(path).parent.parts[::-1]:
        if folder.lower() in by_folder:
            return ProfileChoice(by_folder[folder.lower()], f"folder '{folder}'")
    return ProfileChoice(profiles.default_profile(), "default")


def unknown_profile_in_comment(filename: str, text: str, name: str) -> Diagnostic:
    """The error for a ``// smcheck: profile=NAME`` comment naming no profile, at ``NAME``."""
    match = PROFILE_COMMENT.search(text)
    line = text.count("\n", 0, match.start(1)) + 1
    column = match.start(1) - (text.rfind("\n", 0, match.start(1)) + 1) + 1
    span = Span(filename, line, column, line, column + len(name))
    return Diagnostic("error", span, profiles.unknown_profile_message(name), code="E-profile")


def _profiles_by_folder() -> dict[str, str]:
    """Folder name (lower case) -> profile: each profile's ``folder`` and its own name."""
    by_folder = {}
    for name in profiles.names():
        by_folder[get_profile(name).folder.lower()] = name
        by_folder[name.lower()] = name
    return by_folder


def _check_precision(precision: str | None) -> None:
    if precision is not None and precision not in profiles.PRECISIONS:
        raise SmcheckError.at(None, f"unknown precision '{precision}' (known: {', '.join(profiles.PRECISIONS)})",
                              "E-usage")


def _scene_of(source: ShaderSource) -> Scene | None:
    if isinstance(source, (str, Path, Source)):
        return None
    from smcheck.scene.schema import Scene

    if isinstance(source, Scene):
        return source
    raise TypeError(f"compile_shader: expected a path, a Source or a Scene, got {type(source).__name__}")


def _front_end(source: ShaderSource, scene: Scene | None, defines: Mapping[str, str] | None) -> FrontendResult:
    from smcheck.frontend.load import compile_source, load_shader

    if scene is not None:
        from smcheck.scene.schema import load_scene_shader

        return load_scene_shader(scene, defines)
    if isinstance(source, Source):
        return compile_source(source.text, source.filename, defines)
    return load_shader(source, defines)


def _check_scene(scene: Scene | None, frontend: FrontendResult) -> tuple[Diagnostic, ...]:
    if scene is None:
        return ()
    from smcheck.frontend.load import shader_interface
    from smcheck.scene.schema import validate_against_shader

    return tuple(validate_against_shader(scene, *shader_interface(frontend.unit)))


def _merged(first: Iterable[Diagnostic], then: Iterable[Diagnostic]) -> list[Diagnostic]:
    merged = list(first)
    merged += [d for d in then if d not in merged]
    return merged


# ---------------------------------------------------------------- the middle end
def compile_program(
    frontend: FrontendResult,
    profile: str | Profile,
    *,
    constants: Mapping[str, Any] | None = None,
    precision: str | None = None,
    check_each_pass: bool = False,
) -> ir.Program:
    """Lower a front-end result and run ``profile``'s passes.

    ``constants`` maps uniform names to values known from a scene (specialisation);
    ``precision`` is the arithmetic the program will run at, which folding rounds to (None: the
    profile's default precision).  A front-end result with errors and lowering errors raise :class:`SmcheckError`.

        >>> from smcheck.frontend.load import compile_source
        >>> fe = compile_source("uniform float k; void main() { gl_FragColor = vec4(k); }", "a.frag")
        >>> print(ir.format_program(compile_program(fe, "ps_2_0", constants={"k": 0.25})))
        output target=color0, (0.25, 0.25, 0.25, 0.25)
    """
    from smcheck.ir import passes
    from smcheck.ir.lower import lower_program
    from smcheck.ir.verify import verify_program

    if not frontend.ok:
        raise SmcheckError(frontend.sink.errors or [Diagnostic("error", None, f"{frontend.filename}: cannot compile")])
    with _deep_recursion(frontend.filename):
        program = lower_program(frontend.unit, frontend.filename)
        verify_program(program, after="lower")
        ctx = passes.context_for(profile, dict(constants or {}), precision=precision)
        return passes.run_pipeline(program, ctx, check=check_each_pass)


#: Python frames the lowering may use: it recurses along expression chains (a 500-term sum is
#: ~1500 frames); the front end already refuses real nesting deeper than parse.MAX_NESTING.
RECURSION_LIMIT = 20_000


@contextmanager
def _deep_recursion(filename: str):
    """Let the lowering follow long chains; a chain too long even for that is a user error."""
    previous = sys.getrecursionlimit()
    sys.setrecursionlimit(max(previous, RECURSION_LIMIT))
    try:
        yield
    except RecursionError:
        raise SmcheckError.at(Span(filename, 1, 1), "shader too long for smcheck's lowering: an expression or "
                              "else-if chain has thousands of links; split it into statements",
                              "E-nesting") from None
    finally:
        sys.setrecursionlimit(previous)


def format_ir(
    source: ShaderSource | Compiled,
    profile: str | Profile | None = None,
    defines: Mapping[str, str] | None = None,
    *,
    constants: Mapping[str, Any] | None = None,
) -> str:
    """The IR of a shader after its profile's pass pipeline, as text (one line per item).

    ``source`` is what :func:`compile_shader` takes (compiled with ``profile``, ``defines`` and
    ``constants``), or an already :class:`Compiled` shader.  Errors raise :class:`CompileError`.

        >>> src = Source("varying vec2 uv; void main() { gl_FragColor = vec4(uv, uv * 2.0); }", "b.frag")
        >>> print(format_ir(src, "ps_3_0"), end="")
        %1:2 = input name=uv
        %2:2 = mul %1, 2.0
        %3:4 = vec %1, %2
        output target=color0, %3
    """
    if not isinstance(source, Compiled):
        source = compile_shader(source, profile, defines=defines, constants=constants)
    return ir.format_program(source.program, stable=True) + "\n"
