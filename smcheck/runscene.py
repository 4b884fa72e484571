"""From a scene file to interpreter images: the CPU half of ``smcheck run`` and the equivalence tests.

:func:`run_scene` chains the stages the same way for every caller:

1. the front end on the scene's shader (scene ``[defines]``, then the caller's defines on top);
2. ``scene.validate_against_shader`` with the shader's declared uniforms, varyings and samplers
   (errors stop the run as located diagnostics; warnings are kept in :attr:`SceneRun.warnings`);
3. the profile: the caller's, else the scene's ``profile``, else ``budget.select_profile``'s rules
   (comment, folder, ps_3_0);
4. ``compile.compile_program`` for that profile, without specialisation, i.e. the very program
   ``smcheck budget`` counts: in ps_2_0 mode that is the unrolled, if-converted fallback;
5. the precision (ps_3_0: fp32, other profiles: fp24; ``_pp`` results fp16 in both);
6. textures from ``textures.texture_chain`` for the samplers the compiled program still reads,
   per-pixel inputs from ``raster.rasterize``, uniforms in the interpreter's register layout;
7. ``interp.run``, and the per-lane results scattered to images in the ``.npy`` convention
   (float32, row 0 at the top, NaN where the quad does not cover or the shader discarded).

    >>> from smcheck.scene import load_scene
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

from . import ir
from .diagnostics import Diagnostic, DiagnosticSink, SmcheckError
from .frontend import shader_interface
from .scene import Scene

PRECISIONS = ("fp32", "fp24", "fp16", "fp64")
# How the reference driver (Mesa llvmpipe) differentiates, measured in docs/equivalence.md:
# dFdx / dFdy are fine (per row / column), implicit texture LOD is coarse with a fast log2.
DERIVATIVES = "fine"
LOD_MODEL = "llvmpipe"
DEFAULT_PRECISION = {"ps_2_0": "fp24", "ps_2_a": "fp24", "ps_2_b": "fp24", "ps_3_0": "fp32"}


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

    @property
    def limited_pixels(self) -> int:
        """Covered pixels that hit a loop or executed-instruction limit."""
        return int(np.count_nonzero(self.limit_hit))


# ---------------------------------------------------------------- the shader's interface
def choose_profile(scene: Scene, shader_text: str, explicit: str | None) -> tuple[str, str]:
    """``(profile, reason)``: the explicit one, the scene's, else budget's rules."""
    from .budget import select_profile

    if explicit is not None:
        return select_profile(scene.shader_path, shader_text, explicit)
    if scene.profile is not None:
        return scene.profile, "scene"
    return select_profile(scene.shader_path, shader_text)


def compile_scene_shader(scene: Scene, *, profile: str | None = None, shader_override: str | Path | None = None,
                         defines: Mapping[str, str] | None = None):
    """Front end, scene checks and compilation: ``(scene, program, profile, reason, warnings, sources)``.

    ``shader_override`` replaces the scene's shader file (its interface is checked the same way).
    Raises :class:`SmcheckError` with every located error.
    """
    from .compile import compile_program
    from .frontend import load_shader
    from .profiles import PROFILE_NAMES
    from .scene import validate_against_shader

    if shader_override is not None:
        scene = replace(scene, shader_path=Path(shader_override))
    frontend = load_shader(scene.shader_path, {**scene.defines, **(defines or {})})
    if not frontend.ok:
        raise SmcheckError(frontend.sink.items or [Diagnostic("error", None, f"{scene.shader_path}: cannot compile")])
    sink = DiagnosticSink()
    sink.extend(frontend.sink.items)  # front-end warnings
    sink.extend(validate_against_shader(scene, *shader_interface(frontend.unit)))
    if sink.has_errors:
        raise SmcheckError(sink.items)
    text = frontend.sources.get(frontend.filename, "")
    name, reason = choose_profile(scene, text, profile)
    if name not in PROFILE_NAMES:
        raise SmcheckError.at(None, f"{scene.shader_path}: unknown profile '{name}' (known: {', '.join(PROFILE_NAMES)})", "E-profile")
    program = compile_program(frontend, name)
    return scene, program, name, reason, [d for d in sink.items if d.severity != "error"], dict(frontend.sources)


# ---------------------------------------------------------------- inputs for the interpreter
def sampled_names(program: ir.Program) -> set[str]:
    """Samplers the compiled program still reads (dead fetches were removed by the passes)."""
    from .ops import TEXTURE_OPS

    return {inst.attrs["sampler"] for inst in ir.instructions(program.body) if inst.op in TEXTURE_OPS}


def scene_textures(scene: Scene, names: set[str]) -> dict[str, object]:
    """``sampler.Texture`` per sampler name, from the same mip chains the GPU uploads."""
    from .sampler import Texture
    from .textures import texture_chain

    textures = {}
    for name in sorted(names):
        spec = scene.textures[name]
        chain = texture_chain(spec)
        levels = chain.levels() if spec.needs_mipmaps else [chain.base]
        textures[name] = Texture(levels, "2d", spec.filter, spec.wrap, lod_model=LOD_MODEL)
    return textures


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
    from .raster import vertex_attributes, window_positions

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
              shader_override: str | Path | None = None, defines: Mapping[str, str] | None = None) -> SceneRun:
    """Run ``scene``'s shader in the interpreter; see the module docstring for the steps."""
    from . import interp
    from .raster import rasterize

    if precision is not None and precision not in PRECISIONS:
        raise SmcheckError.at(None, f"unknown precision '{precision}' (known: {', '.join(PRECISIONS)})", "E-usage")
    scene, program, name, reason, warnings, sources = compile_scene_shader(
        scene, profile=profile, shader_override=shader_override, defines=defines)
    mode = precision or DEFAULT_PRECISION[name]
    lanes = rasterize(scene)
    samplers = scene_textures(scene, sampled_names(program))
    start = time.perf_counter()
    with np.errstate(all="ignore"):  # 1/0 = inf and 0*inf = nan are shader semantics, not warnings
        result = interp.run(program, program_inputs(program, scene, lanes), uniform_registers(program, scene.uniforms),
                            samplers, precision=mode, covered=lanes.covered, derivatives=DERIVATIVES)
    seconds = time.perf_counter() - start
    return _images(result, lanes, scene, name, reason, mode, program, warnings, sources, seconds)


def _images(result, lanes, scene, profile, reason, mode, program, warnings, sources, seconds) -> SceneRun:
    n = lanes.count
    shown = lanes.covered & ~result.discarded
    color = np.zeros((n, 4), np.float32)
    color[:, 3] = 1.0
    if "color0" in result.colors:
        values = result.colors["color0"]
        color[:, : values.shape[0]] = values[:4].T
    color[~shown] = np.nan
    depth = result.depth if result.depth is not None else lanes.frag_coord[:, 2]
    depth = np.where(shown, depth, np.nan).astype(np.float32)
    return SceneRun(
        color=lanes.to_image(color),
        depth=lanes.to_image(depth),
        executed=lanes.to_image(result.executed.astype(np.float32)),
        texture_reads=lanes.to_image(result.texture_reads.astype(np.float32)),
        limit_hit=lanes.to_image(result.limit_hit, fill=0).astype(np.uint8),
        covered=lanes.coverage_image(),
        discarded=lanes.to_image(result.discarded, fill=0).astype(bool),
        profile=profile,
        profile_reason=reason,
        precision=mode,
        program=program,
        warnings=warnings,
        sources=sources,
        seconds=seconds,
    )


def with_resolution(scene: Scene, width: int, height: int | None = None) -> Scene:
    """The same scene at another resolution (tests and previews run small)."""
    return replace(scene, resolution=(width, height or width))
