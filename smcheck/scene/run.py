"""From a scene file to interpreter images: the CPU half of ``smcheck run`` and the equivalence tests.

:func:`run_scene` chains the stages the same way for every caller:

1. ``pipeline.compile_shader`` on the scene: the front end on its shader (scene ``[defines]``,
   then the caller's defines on top), the profile (the caller's, else the scene's ``profile``,
   else the comment, folder, default rules), the precision (the caller's, else the profile's
   ``default_precision``: fp32 for ps_3_0, fp24 for ps_2_x; ``_pp`` results fp16 in both) and the
   profile's passes.  By default without specialisation, i.e. the very program ``smcheck
   budget`` counts (in ps_2_0 mode the unrolled, if-converted fallback); with
   ``specialise=True`` the scene's uniforms become constants first
   (``scene_budget.scene_constants``), the program ``smcheck budget --scene`` counts in its
   "specialised" column, so folding and DCE drop what the scene cannot reach;
   with ``budget="enforce"`` (``smcheck run``, compare's ``run:``) a program that does not fit
   its profile stops here with the budget's located diagnostics; ``budget="report"``
   (``--ignore-budget``) runs it anyway and records why in :attr:`SceneRun.budget_errors`;
   the default ``"skip"`` does not count (the research callers run any profile);
2. the scene checked against the shader's declared uniforms, varyings and samplers
   (``scene.validate_against_shader``, done by the driver): errors stop the run as located
   diagnostics, warnings are kept in :attr:`SceneRun.warnings`;
3. textures from ``textures.texture_chain`` for the samplers the compiled program still reads
   (a sampler that specialisation made dead is never generated), with only the mip levels its
   fetches can reach when a literal LOD bounds them (:func:`mip_levels_needed`), else every
   level (``SceneSkip(lazy_levels=True)`` builds them on first use instead); per-pixel inputs from
   ``raster.rasterize`` (only quads with a covered pixel), uniforms in the interpreter's layout;
4. ``interp.run``, and the per-lane results scattered to images in the ``.npy`` convention
   (float32, row 0 at the top, NaN where the quad does not cover or the shader discarded).

Every saving can be switched off for measurement with ``skip=SceneSkip(...)``
(``benchmarks/bench_skip.py``); the images and counters are the same either way.

    >>> from smcheck.scene.schema import load_scene
    >>> result = run_scene(load_scene("shaders/scenes/normal_map.toml"))   # doctest: +SKIP
    >>> result.color.shape, result.profile, result.precision               # doctest: +SKIP
    ((512, 512, 4), 'ps_2_0', 'fp24')
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Mapping

import numpy as np

from smcheck.ir import nodes as ir
from smcheck.diagnostics import Diagnostic, SmcheckError
from smcheck.pipeline import Compiled, compile_shader
from smcheck.scene.schema import Scene
from smcheck.d3d9.scene_budget import sampled_names  # noqa: F401  (part of this module's interface: bench, stress)

# How the reference driver (Mesa llvmpipe) differentiates, measured in docs/equivalence.md:
# dFdx / dFdy are fine (per row / column), implicit texture LOD is coarse with a fast log2.
DERIVATIVES = "fine"
LOD_MODEL = "llvmpipe"


@dataclass
class SceneRun:
    """What the interpreter drew for a scene, as images (row 0 = top)."""

    color: np.ndarray  # float32 (H, W, 4), NaN where not covered or discarded
    depth: np.ndarray  # float32 (H, W): gl_FragDepth if written, else window z; NaN as colour
    executed: np.ndarray  # float32 (H, W): executed IR instructions per pixel, NaN off the quad
    texture_reads: np.ndarray  # float32 (H, W): texture reads per pixel, NaN off the quad
    limit_hit: np.ndarray  # uint8 (H, W): interp.LIMIT_LOOP | LIMIT_EXECUTED bits, 0 off the quad
    covered: np.ndarray  # bool (H, W)
    discarded: np.ndarray  # bool (H, W)
    profile: str
    profile_reason: str  # 'option', 'scene', "comment", "folder 'ps20'", 'default'
    precision: str
    program: ir.Program
    warnings: list[Diagnostic] = field(default_factory=list)
    sources: dict[str, str] = field(default_factory=dict)  # shader texts, for caret excerpts
    seconds: float = 0.0  # interpreter time (not counting the front end)
    # every colour target the program writes, 'color0'.. -> float32 (H, W, 4) like ``color``
    # (a narrower output is padded as GL does: missing rgb 0, missing alpha 1)
    colors: dict[str, np.ndarray] = field(default_factory=dict)
    depth_output: np.ndarray | None = None  # gl_FragDepth as written (clamped), NaN as colour; None if never written
    specialised: bool = False  # the program had the scene's uniforms as constants
    textures_built: dict[str, int] = field(default_factory=dict)  # sampler -> mip levels built for it
    lanes_run: int = 0  # lanes handed to the interpreter (covered pixels plus quad helpers)
    timings: dict[str, float] = field(default_factory=dict)  # seconds: compile, raster, textures, interpret
    fits: bool | None = None  # the program fits its profile; None when the budget was not checked
    budget_errors: list[str] = field(default_factory=list)  # why it does not fit (budget="report")

    @property
    def limited_pixels(self) -> int:
        """Covered pixels that hit a loop or executed-instruction limit."""
        return int(np.count_nonzero(self.limit_hit))

    def output(self, target: str) -> np.ndarray:
        """A colour target by name ('color0'..), as an image; KeyError names the ones written."""
        if target not in self.colors:
            raise KeyError(f"{target!r} is not written by the shader (written: {', '.join(sorted(self.colors)) or 'none'})")
        return self.colors[target]


@dataclass(frozen=True)
class SceneSkip:
    """Work :func:`run_scene` leaves out because the scene does not need it (all on by default).
    Switch one off to measure what it saves; the images and counters are the same either way.

    ``unread_textures``: build textures only for samplers the (specialised) program reads;
    ``mip_levels``: a sampler whose every fetch has a literal LOD gets only the levels it reaches;
    ``lazy_levels`` (off by default): other trilinear samplers build their levels on first fetch,
    as far as it reaches (measured slower on every shipped scene: the first tiles reach fewer
    levels than later ones, so the texture is built twice; docs/benchmarks.md);
    ``uncovered``: rasterise and run only quads with a covered pixel (off: every quad of the image);
    ``compact`` / ``early_exit``: the interpreter's loop savings (``interp.Skip``).
    """

    unread_textures: bool = True
    mip_levels: bool = True
    lazy_levels: bool = False
    uncovered: bool = True
    compact: bool = True
    early_exit: bool = True

    def interpreter_skip(self):
        """The matching ``interp.Skip``."""
        from smcheck.backends import interp

        return interp.Skip(uncovered=self.uncovered, compact=self.compact, early_exit=self.early_exit)


# ---------------------------------------------------------------- the shader
def compile_for_scene(scene: Scene, *, profile: str | None = None, defines: Mapping[str, str] | None = None,
                      specialise: bool = False, precision: str | None = None) -> Compiled:
    """``pipeline.compile_shader`` on ``scene``, refusing a scene that does not fit the shader's
    interface (the run binds its uniforms, varyings and textures).  ``specialise`` compiles
    with the scene's uniform values as constants (docs/specialisation.md).  Raises
    :class:`SmcheckError` with every located error."""
    constants = None
    if specialise:
        from smcheck.d3d9.scene_budget import scene_constants

        constants = scene_constants(scene)
    compiled = compile_shader(scene, profile, defines=defines, constants=constants, precision=precision)
    if any(d.severity == "error" for d in compiled.scene_diagnostics):
        raise SmcheckError([*compiled.frontend.sink.items, *compiled.scene_diagnostics])
    return compiled


# ---------------------------------------------------------------- inputs for the interpreter
def scene_textures(scene: Scene, names: set[str], levels: Mapping[str, int | None] | None = None,
                   lazy: bool = False) -> dict[str, object]:
    """A texture per sampler name, from the same mip chains the GPU uploads.

    By default every one is a complete ``sampler.Texture`` (shared with earlier runs of the same
    texture: ``textures.sampler_texture``).  ``levels`` (sampler -> level count or None, from
    :func:`mip_levels_needed`) limits a trilinear texture to that many levels; with ``lazy`` a
    None builds its levels as the fetches reach them (``textures.LazyLevelTexture``).  The
    samples are the same either way.
    """
    from smcheck.scene.textures import LazyLevelTexture, sampler_texture

    textures = {}
    for name in sorted(names):
        spec = scene.textures[name]
        count = (levels or {}).get(name)
        if spec.needs_mipmaps and (count is not None or lazy):
            textures[name] = LazyLevelTexture(spec, LOD_MODEL, count)
        else:
            textures[name] = sampler_texture(spec, None, LOD_MODEL)
    return textures


def _constant_scalar(src: ir.Src) -> float | None:
    """The first component of a literal operand, with its modifiers; None for a Value."""
    if not isinstance(src.ref, ir.Const):
        return None
    value = src.ref.values[src.components[0]]
    value = abs(value) if src.abs else value
    return -value if src.neg else value


def mip_levels_needed(program: ir.Program, chain_levels: Mapping[str, int]) -> dict[str, int | None]:
    """Per sampler: how many mip levels (from 0) its fetches can read, when every fetch of it
    is a ``texldl`` with a literal LOD (``textureLod(s, uv, 2.0)``); None when a fetch's LOD is
    only known at run time (implicit, gradients, bias, a computed LOD).

    A constant λ reads levels ⌊λ⌋ and ⌊λ⌋ + 1 (the sampler clamps λ to the top level, so the
    texture must reach past λ for the clamp not to bite); a little margin covers the rounding
    of the literal to the working precision.

        >>> b = ir.Block(); v = ir.Value(4)
        >>> b.items.append(ir.Inst("texldl", [ir.const(0.5, 0.5), ir.const(1.0)], v, attrs={"sampler": "s"}))
        >>> mip_levels_needed(ir.Program(b), {"s": 9})
        {'s': 3}
    """
    from smcheck.ir.ops import TEXTURE_OPS
    from smcheck.scene.textures import LazyLevelTexture

    needed: dict[str, int | None] = {}
    for inst in ir.instructions(program.body):
        if inst.op not in TEXTURE_OPS:
            continue
        name = inst.attrs["sampler"]
        lod = _constant_scalar(inst.args[1]) if inst.op == "texldl" else None
        if lod is None or not np.isfinite(lod) or name in needed and needed[name] is None:
            needed[name] = None
            continue
        top = chain_levels.get(name, 1) - 1
        reach = int(np.floor(min(max(lod, 0.0), top) + LazyLevelTexture.LEVEL_MARGIN)) + 2
        needed[name] = min(max(needed.get(name) or 0, reach), top + 1)
    return needed


def uniform_registers(program: ir.Program, values: Mapping[str, object]) -> dict[str, np.ndarray]:
    """Scene uniform values -> ``(registers, width)`` arrays (matrices column by column).

        >>> p = ir.Program(ir.Block(), uniforms={"m": ir.UniformInfo("m", 2, 2), "k": ir.UniformInfo("k", 1)})
        >>> uniform_registers(p, {"m": (1.0, 2.0, 3.0, 4.0)})["m"].tolist()
        [[1.0, 2.0], [3.0, 4.0]]
        >>> uniform_registers(p, {})["k"].tolist()  # unset: 0, as GL leaves it
        [[0.0]]
    """
    registers = {}
    for name, info in program.uniforms.items():
        value = values.get(name, 0.0)
        flat = np.asarray(value if isinstance(value, tuple) else (value,), np.float64).ravel()
        rows = np.zeros(info.registers * info.width, np.float64)
        rows[: flat.size] = flat[: rows.size]
        registers[name] = rows.reshape(info.registers, info.width)
    return registers


def front_facing(scene: Scene) -> float:
    """1.0 if the quad's triangles are counter-clockwise on screen (GL's default front face)."""
    from smcheck.scene.raster import vertex_attributes, window_positions

    win = window_positions(scene, vertex_attributes(scene)["clip_position"])
    a, b, c = win[0, :2], win[1, :2], win[3, :2]
    area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return 1.0 if area > 0 else 0.0


def program_inputs(program: ir.Program, scene: Scene, lanes) -> dict[str, np.ndarray]:
    """Per-lane ``(width, lanes)`` values of every input the program reads."""
    inputs = {}
    for name, info in program.inputs.items():
        if info.builtin == "frag_coord":
            value = lanes.frag_coord.T
        elif info.builtin == "front_facing":
            value = np.full((1, lanes.count), front_facing(scene), np.float32)
        elif info.builtin is not None:
            raise SmcheckError.at(scene.span("shader"), f"{scene.shader_path.name}: {name} is not available for a quad", "E-scene-varying")
        else:
            value = lanes.attributes[scene.varyings[name]]
            value = value[None] if value.ndim == 1 else value.T
        inputs[name] = np.ascontiguousarray(value[: info.width], np.float32)
    return inputs


# ---------------------------------------------------------------- the whole pipeline
def run_scene(scene: Scene, *, profile: str | None = None, precision: str | None = None,
              shader_override: str | Path | None = None, defines: Mapping[str, str] | None = None,
              specialise: bool = False, skip: SceneSkip | None = None,
              backend: str | None = None, budget: str = "skip", ub: str = "d3d9") -> SceneRun:
    """Run ``scene``'s shader in the interpreter; see the module docstring for the steps.

    ``specialise=False`` (the default) runs the generic program, the one ``smcheck budget``
    counts; ``specialise=True`` the scene-specialised one (``smcheck budget --scene``'s second
    column).  ``skip`` switches savings off for measurement (:class:`SceneSkip`).  ``backend``
    is the interpreter's ('numpy' or 'numba'; None: ``$SMCHECK_BACKEND``, else numpy); ``ub``
    its convention for undefined results ('d3d9' or 'gpu', ``interp.UB_CONVENTIONS``).
    ``budget`` is "skip", "enforce" or "report" (module docstring, step 1).
    """
    from smcheck.backends import interp
    from smcheck.scene.raster import rasterize
    from smcheck.scene.textures import texture_chain

    skip = skip or SceneSkip()
    clock = _Clock()
    if shader_override is not None:
        scene = replace(scene, shader_path=Path(shader_override))
    compiled = compile_for_scene(scene, profile=profile, defines=defines, specialise=specialise, precision=precision)
    program, mode = compiled.program, compiled.precision
    budget_errors = check_budget(compiled, budget)
    clock.lap("compile")
    lanes = rasterize(scene) if skip.uncovered else rasterize_every_quad(scene)
    clock.lap("raster")
    names = sampled_names(program) if skip.unread_textures else set(scene.textures)
    levels = None
    if skip.mip_levels:
        levels = mip_levels_needed(program, {n: texture_chain(scene.textures[n]).count for n in names})
    samplers = scene_textures(scene, names, levels, lazy=skip.lazy_levels)
    clock.lap("textures")
    with np.errstate(all="ignore"):  # 1/0 = inf and 0*inf = nan are shader semantics, not warnings
        result = interp.run(program, program_inputs(program, scene, lanes), uniform_registers(program, scene.uniforms),
                            samplers, precision=mode, covered=lanes.covered, derivatives=DERIVATIVES,
                            skip=skip.interpreter_skip(), backend=backend, ub=ub)
    clock.lap("interpret")
    run = _images(result, lanes, compiled, clock.laps["interpret"])
    run.specialised = specialise
    run.textures_built = {n: _levels_built(t) for n, t in samplers.items()}
    run.lanes_run = lanes.count
    run.timings = clock.laps
    if budget != "skip":
        run.fits, run.budget_errors = not budget_errors, [d.message for d in budget_errors]
    return run


BUDGET_MODES = ("skip", "enforce", "report")


def check_budget(compiled: Compiled, budget: str) -> list[Diagnostic]:
    """The budget's errors for ``compiled`` ([] when it fits or ``budget`` is "skip"); with
    "enforce" a program that does not fit raises them, followed by how to run it anyway."""
    if budget not in BUDGET_MODES:
        raise ValueError(f"budget={budget!r}: expected one of {', '.join(BUDGET_MODES)}")
    if budget == "skip":
        return []
    from smcheck.d3d9.budget import check_compiled

    errors = [d for d in check_compiled(compiled).diagnostics if d.severity == "error"]
    if errors and budget == "enforce":
        advice = Diagnostic("error", None, f"{Path(compiled.filename).name} does not fit {compiled.profile.name}, "
                                           "so it cannot run there; --ignore-budget runs it anyway", code="E-run-over-budget")
        raise SmcheckError([*errors, advice])
    return errors


class _Clock:
    """Seconds per named stage, measured back to back."""

    def __init__(self) -> None:
        self.laps: dict[str, float] = {}
        self._last = time.perf_counter()

    def lap(self, name: str) -> None:
        now = time.perf_counter()
        self.laps[name] = now - self._last
        self._last = now


def _levels_built(texture) -> int:
    if hasattr(type(texture), "levels_reached"):  # a LazyLevelTexture (never asks for the full build)
        return texture.levels_built
    return int(texture.max_level) + 1


def rasterize_every_quad(scene: Scene):
    """``raster.rasterize`` without its quad culling: every 2×2 quad of the image, the pixels
    off the quad as helper lanes.  Only for measuring what the culling saves
    (``SceneSkip(uncovered=False)``); the covered lanes are exactly ``rasterize``'s."""
    from smcheck.scene.raster import PixelLanes, rasterize

    culled = rasterize(scene)
    quads_x, quads_y = (scene.width + 1) // 2, (scene.height + 1) // 2
    x, y = np.meshgrid(np.arange(0, scene.width, 2), np.arange(0, scene.height, 2), indexing="xy")
    x = (x.ravel()[:, None] + np.array([0, 1, 0, 1])).ravel()
    y = (y.ravel()[:, None] + np.array([0, 0, 1, 1])).ravel()
    # where each culled lane sits among all quads (quads row by row from the bottom, as raster.py)
    culled_x, culled_y = culled.cols, scene.height - 1 - culled.rows
    slot = ((culled_y // 2) * quads_x + culled_x // 2) * 4 + (culled_x % 2) + 2 * (culled_y % 2)
    # quads the culling dropped repeat the first kept quad's inputs: they cost a typical quad's
    # time, and their outputs are dropped as helper lanes' are
    source = np.tile(np.arange(4), quads_x * quads_y)
    source[slot] = np.arange(culled.count)
    covered = np.zeros(source.size, bool)
    covered[slot] = culled.covered
    return PixelLanes(
        width=scene.width, height=scene.height,
        attributes={k: v[source] for k, v in culled.attributes.items()},
        frag_coord=culled.frag_coord[source], covered=covered,
        rows=scene.height - 1 - y, cols=x,
    )


def _images(result, lanes, compiled: Compiled, seconds: float) -> SceneRun:
    shown = lanes.covered & ~result.discarded
    colors = {target: lanes.to_image(_rgba(values, shown)) for target, values in sorted(result.colors.items())}
    color = colors["color0"] if "color0" in colors else lanes.to_image(_rgba(None, shown, lanes.count))
    written = None
    if result.depth is not None:
        written = lanes.to_image(np.where(shown, result.depth, np.nan).astype(np.float32))
    depth = result.depth if result.depth is not None else lanes.frag_coord[:, 2]
    depth = np.where(shown, depth, np.nan).astype(np.float32)
    return SceneRun(
        color=color,
        depth=lanes.to_image(depth),
        executed=lanes.to_image(result.executed.astype(np.float32)),
        texture_reads=lanes.to_image(result.texture_reads.astype(np.float32)),
        limit_hit=lanes.to_image(result.limit_hit, fill=0).astype(np.uint8),
        covered=lanes.coverage_image(),
        discarded=lanes.to_image(result.discarded, fill=0).astype(bool),
        profile=compiled.profile.name,
        profile_reason=compiled.profile_reason,
        precision=compiled.precision,
        program=compiled.program,
        warnings=compiled.warnings,
        sources=dict(compiled.sources),
        seconds=seconds,
        colors=colors,
        depth_output=written,
    )


def _rgba(values, shown, count=None) -> np.ndarray:
    """Per-lane RGBA float32 of one colour output ``(width, lanes)``: missing rgb 0, missing
    alpha 1 (GL's rule for narrower outputs), NaN where the pixel is not shown."""
    n = values.shape[1] if values is not None else count
    rgba = np.zeros((n, 4), np.float32)
    rgba[:, 3] = 1.0
    if values is not None:
        rgba[:, : min(4, values.shape[0])] = values[:4].T
    rgba[~shown] = np.nan
    return rgba


def with_resolution(scene: Scene, width: int, height: int | None = None) -> Scene:
    """The same scene at another resolution (tests and previews run small)."""
    return replace(scene, resolution=(width, height or width))
