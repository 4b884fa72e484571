"""The public Python API: ``smcheck.check``, ``run``, ``render``, ``compare``, ``fallback``.

Thin wrappers over the stages the command line uses (docs/api.md).  Inputs are checked as the
CLI checks them: a missing file, a folder, an unknown profile or a bad macro name raises
:class:`~smcheck.diagnostics.SmcheckError` with a clear message; a problem in a shader or a scene
is a located ``file:line:col`` diagnostic in the error (``check`` returns them instead).

    >>> result = check("smcheck:ps20/normal_map.frag")
    >>> result.fits, result.profile
    (True, 'ps_2_0')
    >>> check("no/such.frag")
    Traceback (most recent call last):
    smcheck.diagnostics.SmcheckError: error: no/such.frag: no such shader file

numpy is imported only by ``run``, ``render`` and ``compare``.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Mapping, Union

from smcheck.diagnostics import Diagnostic, SmcheckError

if TYPE_CHECKING:
    import numpy as np

    from smcheck.d3d9.budget import BudgetResult
    from smcheck.d3d9.cost import Counts
    from smcheck.d3d9.profiles import Limits
    from smcheck.fallback import Fallback
    from smcheck.pipeline import Source
    from smcheck.scene.schema import Scene

__all__ = ["check", "run", "render", "compare", "fallback", "ImageMetrics", "FallbackResult"]

PathLike = Union[str, "os.PathLike[str]"]


def _usage(message: str) -> SmcheckError:
    return SmcheckError(Diagnostic("error", None, message, code="E-usage"))


def _existing_file(path: PathLike, what: str) -> Path:
    """``path`` (``smcheck:ps30/x.frag`` names a shipped file) as an existing file."""
    from smcheck.shipped import resolve_name

    raw = os.fspath(path)
    if not raw:
        raise _usage(f"expected a {what} file name, got an empty string")
    found = resolve_name(raw)
    if found.is_dir():
        raise _usage(f"{raw}: is a folder, expected a {what} file")
    if not found.is_file():
        raise _usage(f"{raw}: no such {what} file")
    return found


def _profile(profile: str | None, allowed: tuple[str, ...] | None = None) -> str | None:
    from smcheck.d3d9 import profiles

    if profile is None:
        return None
    names = allowed or profiles.names()
    if profile not in names:
        raise _usage(f"profile {profile!r}: expected one of {', '.join(names)}")
    return profile


def _defines(defines: Mapping[str, Any] | None) -> dict[str, str]:
    """Macro names checked as ``-D`` checks them; values as text (``True`` / None -> ``1``)."""
    checked = {}
    for name, value in (defines or {}).items():
        if not isinstance(name, str) or not name.isidentifier():
            raise _usage(f"define {name!r}: expected a macro name (an identifier)")
        checked[name] = "1" if value is None or value is True else str(value)
    return checked


def _scene(scene: PathLike | Scene) -> Scene:
    from smcheck.scene.schema import Scene, load_scene

    if isinstance(scene, Scene):
        return scene
    return load_scene(_existing_file(scene, "scene"))


# ---------------------------------------------------------------- check
def check(shader: PathLike | Source, profile: str | None = None,
          defines: Mapping[str, Any] | None = None) -> BudgetResult:
    """Does ``shader`` (a file, or a :class:`~smcheck.pipeline.Source`) fit ``profile``?

    ``profile`` None picks it as ``smcheck budget`` does (a ``// smcheck: profile=`` comment, the
    folder, else ps_3_0).  Returns a :class:`~smcheck.d3d9.budget.BudgetResult`: ``fits``,
    ``profile``, ``counts`` (None when it did not compile), ``violations`` and the located
    ``diagnostics``; shader errors are in the result, not raised.
    """
    from smcheck.d3d9 import budget
    from smcheck.pipeline import CompileError, Source, compile_shader

    name, macros = _profile(profile), _defines(defines)
    if not isinstance(shader, Source):
        return budget.check_file(_existing_file(shader, "shader"), name, macros)
    try:
        return budget.check_compiled(compile_shader(shader, name, defines=macros))
    except CompileError as exc:
        return budget.uncounted(shader.filename, exc)


def limits_of(result: BudgetResult) -> Limits:
    """The limits of the profile ``result`` was checked against."""
    from smcheck.d3d9.profiles import get_profile

    return get_profile(result.profile).limits


# ---------------------------------------------------------------- run / render
def run(scene: PathLike | Scene, profile: str | None = None, *, precision: str | None = None,
        defines: Mapping[str, Any] | None = None, specialise: bool = False,
        ignore_budget: bool = False) -> np.ndarray:
    """The CPU interpreter's image of ``scene`` (a scene file or a loaded Scene), as ``smcheck
    run`` draws it: float32 (height, width, 4), row 0 at the top, NaN off the quad.  A program
    that does not fit its profile raises unless ``ignore_budget``."""
    from smcheck.scene.run import run_scene

    loaded, name, macros = _scene(scene), _profile(profile), _defines(defines)
    result = run_scene(loaded, profile=name, precision=precision, defines=macros, specialise=specialise,
                       budget="report" if ignore_budget else "enforce")
    return result.color


def render(scene: PathLike | Scene, *, defines: Mapping[str, Any] | None = None) -> np.ndarray:
    """The GPU's image of ``scene`` (moderngl, headless EGL), like :func:`run`'s.  The scene is
    checked against the shader first, as ``smcheck render`` does (the driver would ignore a
    uniform the shader lacks)."""
    from smcheck.frontend.load import shader_interface
    from smcheck.gpu.render import render_scene
    from smcheck.scene.schema import load_scene_shader, validate_against_shader

    loaded, macros = _scene(scene), _defines(defines)
    frontend = load_scene_shader(loaded, macros)
    problems = list(frontend.sink.items)
    if frontend.ok:
        problems += validate_against_shader(loaded, *shader_interface(frontend.unit))
    if not frontend.ok or any(d.severity == "error" for d in problems):
        raise SmcheckError(problems)
    return render_scene(loaded, defines=macros).color


# ---------------------------------------------------------------- compare
@dataclass(frozen=True)
class ImageMetrics:
    """How alike two images are, over the pixels both cover (docs/equivalence.md)."""

    pixels: int  # covered in both
    max_abs: float
    rmse: float
    psnr: float  # dB; inf when identical
    within: float  # share (0..1) of compared pixels within 1/255 on every channel
    coverage_mismatch: int  # pixels covered in one image only
    worst: list[dict] = field(default_factory=list)  # [{"row", "col", "abs", "a", "b"}], worst first


def compare(a: np.ndarray, b: np.ndarray) -> ImageMetrics:
    """Compare two float images (height, width, 1..4 channels; NaN = not covered), such as
    :func:`run` and :func:`render` return."""
    from smcheck.compare import compare_images

    _check_image(a, "a")
    _check_image(b, "b")
    if a.shape[:2] != b.shape[:2]:
        raise _usage(f"image sizes differ: a is {a.shape[1]}x{a.shape[0]}, b is {b.shape[1]}x{b.shape[0]}")
    c = compare_images(a, b)
    return ImageMetrics(c.pixels, c.max_abs, c.rmse, c.psnr_db, 1.0 - c.frac_over_1_255, c.coverage_mismatch, c.worst)


def _check_image(image: Any, name: str) -> None:
    import numpy as np

    if not isinstance(image, np.ndarray):
        raise _usage(f"{name}: expected a numpy image array, got {type(image).__name__}")
    if image.ndim == 2:
        return
    if image.ndim != 3 or not 1 <= image.shape[2] <= 4 or not np.issubdtype(image.dtype, np.floating):
        raise _usage(f"{name}: expected a float (height, width, 4) image, got {image.dtype} {image.shape}")
    if image.size == 0:
        raise _usage(f"{name}: the image has no pixels")


# ---------------------------------------------------------------- fallback
@dataclass
class FallbackResult:
    """A derived ps_2_x fallback: its GLSL ``text``, whether it ``fits``, its ``counts`` against
    the profile's ``limits``, the trip count chosen per loop (``knobs``), and the full
    :class:`~smcheck.fallback.Fallback` (``asm()`` gives its D3D9 assembly)."""

    text: str
    profile: str
    fits: bool
    counts: Counts
    limits: Limits
    knobs: dict[str, int]
    derived: Fallback


def fallback(shader: PathLike | Source, profile: str = "ps_2_0", *, defines: Mapping[str, Any] | None = None,
             scene: PathLike | Scene | None = None) -> FallbackResult:
    """The ps_2_x fallback of a ps_3_0 loop shader, as ``smcheck fallback`` derives it (with
    several loops, ``scene`` ranks the splits by image error)."""
    from smcheck.d3d9.profiles import fallback_profiles
    from smcheck.fallback import derive_fallback
    from smcheck.pipeline import Source

    name = _profile(profile, fallback_profiles()) or "ps_2_0"
    source = shader if isinstance(shader, Source) else _existing_file(shader, "shader")
    loaded: Scene | None = None
    if scene is not None:
        loaded = _scene(scene)
    else:  # as smcheck fallback: the shipped scene that draws the shader, if any
        from smcheck.fallback import shipped_scene_of

        loaded = None if isinstance(source, Source) else shipped_scene_of(source)  # type: ignore[assignment]
    derived = derive_fallback(source, name, _defines(defines), scene=loaded)
    return FallbackResult(derived.text, name, derived.fits, derived.compiled.counts, derived.compiled.profile.limits,
                          {k.name: k.value for k in derived.knobs}, derived)
