"""Does each shader fit its D3D9 profile?  The checks behind ``smcheck budget``.

:func:`check_file` compiles one shader (``pipeline.compile_shader``, which also picks the
profile), counts it (``Compiled.counts``) and compares the counts with the profile's limits
(``cost.fits``), returning a :class:`BudgetResult`.  Front-end, lowering and counting errors
become the result's diagnostics (``fits`` is then false), never exceptions.

:func:`check_scene` is ``smcheck budget --scene``: a scene's shader counted generically and
specialised on the scene's uniforms (docs/specialisation.md).  The reports of both are made by
:mod:`smcheck.d3d9.report`.

    >>> from smcheck.pipeline import Source, compile_shader
    >>> result = check_compiled(compile_shader(Source("void main() { gl_FragColor = vec4(0.5); }", "a.frag")))
    >>> result.profile, result.profile_reason, result.fits, result.counts.total
    ('ps_3_0', 'default', True, 1)

Nothing here imports numpy.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Mapping

from smcheck.d3d9 import profiles
from smcheck.d3d9.cost import Counts, Violation, fits
from smcheck.diagnostics import Diagnostic, SmcheckError, Span
from smcheck.rules import budget_code
from smcheck.shipped import display_path

if TYPE_CHECKING:  # the pipeline is imported when a shader is compiled: a cached result needs none of it
    from smcheck.pipeline import Compiled, CompileError


@dataclass
class BudgetResult:
    file: str
    profile: str
    profile_reason: str  # why this profile: 'option', 'scene', 'comment', "folder 'ps20'", 'default'
    counts: Counts | None = None
    violations: list[Violation] = field(default_factory=list)
    diagnostics: list[Diagnostic] = field(default_factory=list)
    sources: dict[str, str] = field(default_factory=dict)  # for caret excerpts and line text
    # set by check_scene only: the scene file, the uniforms it fixed (specialised result) and
    # what specialising on them removed (scene_budget.removed_by_specialisation)
    scene: str | None = None
    fixed_uniforms: dict = field(default_factory=dict)
    removed: list[str] = field(default_factory=list)
    # diagnostics a suppression ignored, each with SARIF's kind: 'inSource' (a comment) or
    # 'external' (the configuration); their violations are no longer in ``violations``
    suppressed: list[tuple[Diagnostic, str]] = field(default_factory=list)

    @property
    def fits(self) -> bool:
        return (
            self.counts is not None
            and not self.violations
            and not any(d.severity == "error" for d in self.diagnostics)
        )

    @property
    def compiled(self) -> bool:
        return self.counts is not None


ScenePair = tuple[BudgetResult, BudgetResult]


# ---------------------------------------------------------------- shader files
def check_file(
    path: str | Path, profile: str | None = None, defines: Mapping[str, str] | None = None
) -> BudgetResult:
    """Compile and count one shader file against its profile (from the result cache,
    :mod:`smcheck.cache`, when the file and the tool are unchanged)."""
    from smcheck.cache import memoised

    options = (profile, sorted((defines or {}).items()))
    return memoised("budget", path, options, lambda: _compile_and_count(path, profile, defines),
                    depends_on=lambda result: [str(path), *result.sources])


def _compile_and_count(path: str | Path, profile: str | None, defines: Mapping[str, str] | None) -> BudgetResult:
    from smcheck.pipeline import CompileError, compile_shader

    try:
        compiled = compile_shader(path, profile, defines=defines)
    except CompileError as exc:
        return uncounted(display_path(path), exc)
    result = check_compiled(compiled, display_path(path))
    if result.counts is not None:  # keyed by id() of instructions, which a cached copy would not keep
        result.counts.vec_copies = {}
    return result


def check_compiled(compiled: Compiled, file: str | None = None, *, with_scene: bool = False, **scene_fields) -> BudgetResult:
    """Count ``compiled`` against its profile's limits.  The result starts with the front end's
    diagnostics (and, ``with_scene``, the scene check's); ``file`` is the name it reports
    (default: the compiled file's name); ``scene_fields`` fill the scene fields of
    :class:`BudgetResult`.

    Whole-shader limits (slot totals, temps) have no line of their own: they point at the name
    of ``main``, as compilers point at the function whose body is too large; limits with a
    source line (a dependent read, a feature) keep theirs.
    """
    from smcheck.ir.ub import undefined_behaviour

    diagnostics = [*compiled.frontend.sink.items, *(compiled.scene_diagnostics if with_scene else ()),
                   *undefined_behaviour(compiled.program)]
    result = BudgetResult(file or compiled.filename, compiled.profile.name, compiled.profile_reason,
                          diagnostics=diagnostics, sources=dict(compiled.sources), **scene_fields)
    try:
        result.counts = compiled.counts
    except SmcheckError as exc:
        result.diagnostics.extend(exc.diagnostics)
        return result
    result.violations = fits(result.counts, compiled.profile)
    where = _main_span(compiled.frontend.unit)
    result.diagnostics.extend(
        Diagnostic("error", v.span or where, v.message, code=budget_code(v.key))
        for v in result.violations
    )
    return result


def uncounted(file: str, error: CompileError, *, with_scene: bool = False, **scene_fields) -> BudgetResult:
    """The result of a shader that did not compile: ``error``'s diagnostics (without the scene
    check's unless ``with_scene``), its profile choice (the default when none was made)."""
    name, reason = error.choice or (profiles.default_profile(), "default")
    diagnostics = [d for d in error.diagnostics if with_scene or d not in error.scene_diagnostics]
    return BudgetResult(file, name, reason, diagnostics=diagnostics, sources=dict(error.sources), **scene_fields)


def _main_span(unit) -> Span | None:
    from smcheck.frontend.glsl_ast import FunctionDecl

    for decl in unit.decls if unit is not None else ():
        if isinstance(decl, FunctionDecl) and decl.name == "main" and decl.body is not None:
            return decl.name_span or decl.span
    return None


# ---------------------------------------------------------------- scenes: generic vs specialised
def check_scene(
    scene_path: str | Path, profile: str | None = None, defines: Mapping[str, str] | None = None
) -> ScenePair:
    """``(generic, specialised)`` budgets of a scene's shader (docs/specialisation.md).

    Both are compiled with the scene's ``[defines]`` and ``defines`` on top (macros are
    compile-time, so the generic build takes them too) and for the same profile; the
    specialised build also turns every uniform the scene gives a value into a constant.  A scene
    that does not load gives two uncounted results carrying its located diagnostics; a scene
    that does not match its shader's interface leaves the generic result counted and the
    specialised one uncounted.
    """
    from smcheck.d3d9.scene_budget import removed_by_specialisation, scene_constants
    from smcheck.scene.schema import load_scene

    try:
        scene = load_scene(scene_path)
    except SmcheckError as exc:
        return _unloadable_scene(scene_path, profile, exc.diagnostics)
    shown = display_path(scene.shader_path)
    scene_text = {str(scene.path): _read_text(scene.path)}
    fixed = scene_constants(scene)
    generic = _scene_build(scene, shown, scene_text, profile=profile, defines=defines)
    special = _scene_build(scene, shown, scene_text, profile=profile, defines=defines, constants=fixed)
    special[0].fixed_uniforms = fixed
    (generic_result, generic_build), (special_result, special_build) = generic, special
    if generic_build is not None and special_build is not None and generic_result.compiled and special_result.compiled:
        special_result.removed = removed_by_specialisation(
            generic_build.program, special_build.program, generic_result.counts.line_slots,
            special_result.counts.line_slots, special_result.sources)
    return generic_result, special_result


def _scene_build(scene, shown: str, scene_text: dict[str, str], **options) -> tuple[BudgetResult, Compiled | None]:
    """One build of a scene's shader, counted: the generic build reports no scene check (its
    values are not compiled in), the specialised one does."""
    from smcheck.pipeline import CompileError, compile_shader

    specialised = options.get("constants") is not None
    fields = {"scene": str(scene.path)}
    try:
        compiled = compile_shader(scene, **options)
    except CompileError as exc:
        result = uncounted(shown, exc, with_scene=specialised, **fields)
        result.sources.update(scene_text)
        return result, None
    result = check_compiled(compiled, shown, with_scene=specialised, **fields)
    result.sources.update(scene_text)
    return result, compiled


def _unloadable_scene(scene_path, profile, diagnostics) -> ScenePair:
    name = profile if profile is not None else profiles.default_profile()
    reason = "option" if profile is not None else "default"
    sources = {str(scene_path): _read_text(scene_path)}
    return tuple(BudgetResult(str(scene_path), name, reason, diagnostics=list(diagnostics), sources=dict(sources),
                              scene=str(scene_path)) for _ in range(2))


def _read_text(path) -> str:
    try:
        return Path(path).read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError):
        return ""
