"""``smcheck stress``: the numerical stability stress suite of the shipped technique shaders.

Every shipped shader (the scenes in ``shaders/scenes``) runs in the interpreter at fp32, fp24
and fp16 and, as the reference, at fp64, on small batches of *direct lane inputs* instead of a
rendered image: each probe is a set of 2x2 pixel quads scattered over the texture, with one view
vector ``tsE``, one light vector ``tsL`` and one pixel footprint.  The families of probes:

``view``        N·V from 1 down to 1e-4 (grazing), plus N·V = 0 and a view from below
``light``       the light from overhead down to the horizon (L.z = 1e-4, 0) and from below
``bump``        bumpScale from 0 to 1000, at N·V = 0.5 and at N·V = 0.001
``length``      |tsE| from 1e-6 to 1e6 at N·V = 0.5 (normalize's range per format)
``degenerate``  eye at the surface point, denormal and huge vectors, zero light
``uniform``     NaN / Inf uniforms, a zero or absurd map size, a loop bound of 1e9
``uv``          texture coordinates offset by up to 1e4 (uv_scale / offsets)
``lod``         pixel footprints from 1e-7 to 100 uv per pixel (LOD extremes)

Per case the report gives the largest error against fp64 over the probe's lanes (colour, and
gl_FragDepth where written), the share of lanes over 1/255, the lanes with a NaN/Inf output and
those with a NaN/Inf texture coordinate (the sampler reads a defined texel for one, as hardware
does, so it no longer reaches the colour), the largest uv offset of the shading fetch (the
``colorMap`` read), how far that uv moved from the fp64 one in texels, and the failure mode by
name with a short explanation.

A probe is *valid* when the view is a real one (N·V > 0, |tsE| in the scene range
[VALID_EYE_LENGTH]) and every uniform is finite and sensible: a valid probe must never produce a
NaN/Inf, in the output or a texture coordinate, at fp64, fp32 or fp24, nor at fp16 while fp16
can hold the shader's intermediate values (``FP16_SAFE``).  docs/stability.md has the findings
and the documented error bounds.

    >>> probe = Probe("view", "N·V=0.5", 0.5, True, n_dot_v=0.5)
    >>> eye = probe_lanes(probe, 1, Light((0.0, 0.0, 1.0)))["tangent_eye"][:, 0]
    >>> round(float(eye[2] / np.linalg.norm(eye)), 6)
    0.5
"""

from __future__ import annotations

import json
import math
import sys
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Iterable, Sequence

import numpy as np

MODES = ("fp32", "fp24", "fp16")
REFERENCE = "fp64"
FAMILIES = ("view", "light", "bump", "length", "degenerate", "uniform", "uv", "lod")

# 50·N·V is never a whole number here: floor(mix(60, 10, N·V)) is then decided by more than an
# ulp (the boundaries are probed on their own, STEP_BOUNDARIES).
NV_SWEEP = (0.99, 0.71, 0.51, 0.19, 0.11, 0.05, 0.03, 0.01, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4)
STEP_BOUNDARIES = (1.0, 0.5, 0.2)  # mix(60, 10, N·V) is a whole number: the step count flips
LIGHT_SWEEP = (0.9, 0.3, 1e-2, 1e-4, 0.0, -0.5)
BUMP_SWEEP = (0.0, 1e-3, 0.05, 0.2, 1.0, 10.0, 1000.0)
LENGTH_SWEEP = (1e-6, 1e-3, 1e-2, 1.0, 100.0, 300.0, 1e4, 1e6)
UV_OFFSETS = (0.0, 1.0, 4.0, 16.0, 64.0, 256.0, 1024.0, 4096.0, 1e4)
PIXEL_UV_SWEEP = (1e-7, 1e-5, 1e-3, 1 / 200, 0.05, 1.0, 100.0)

VALID_EYE_LENGTH = (1e-2, 1e2)  # |tsE| of a real scene (world units): the valid range
AZIMUTH = math.radians(30.0)  # the view's direction in the tangent plane
EYE_DISTANCE = 2.0  # |tsE| of the shipped scenes' cameras, roughly
PIXEL_UV = 1 / 200  # one pixel's uv footprint: 1.3 texels of a 256 map (LOD about 0.4)
DEFAULT_QUADS = 16  # 2x2 quads per probe (64 lanes)
ONE_STEP = 1 / 255  # one step of an 8-bit display
FP16_MAX = 65504.0


# ================================================================ what is probed
@dataclass(frozen=True)
class Light:
    direction: tuple[float, float, float]


@dataclass(frozen=True)
class Probe:
    """One batch of lanes sharing a view, a light, a footprint and the uniforms."""

    family: str
    label: str
    x: float  # the swept quantity (plots, JSON)
    valid: bool  # a real view with finite, sensible uniforms: a NaN/Inf output is a defect
    n_dot_v: float = 0.7
    eye_length: float = EYE_DISTANCE
    eye: tuple[float, float, float] | None = None  # explicit tsE (degenerate cases)
    light: tuple[float, float, float] | None = None  # explicit tsL, else the scene's light
    uv_offset: float = 0.0
    pixel_uv: float = PIXEL_UV
    uniforms: tuple[tuple[str, object], ...] = ()  # overrides; probes group into runs by these
    boundary: bool = False  # N·V where the march's step count changes (a discontinuity)


def view_direction(n_dot_v: float) -> np.ndarray:
    """The unit view vector with V.z = N·V, leaning towards ``AZIMUTH`` in the tangent plane."""
    z = float(np.clip(n_dot_v, -1.0, 1.0))
    s = math.sqrt(max(0.0, 1.0 - z * z))
    return np.array([s * math.cos(AZIMUTH), s * math.sin(AZIMUTH), z])


def probes_for(family: str, uniform_names: Iterable[str]) -> list[Probe]:
    """The probes of ``family``; uniform overrides only for uniforms the shader has."""
    names = set(uniform_names)
    if family == "view":
        sweep = [Probe("view", f"N·V={nv:g}", nv, True, n_dot_v=nv) for nv in NV_SWEEP]
        sweep += [Probe("view", f"N·V={nv:g} (step-count boundary)", nv, True, n_dot_v=nv, boundary=True)
                  for nv in STEP_BOUNDARIES]
        return sweep + [Probe("view", "N·V=0 (in the tangent plane)", 0.0, False, n_dot_v=0.0),
                        Probe("view", "N·V=-0.5 (from below)", -0.5, False, n_dot_v=-0.5)]
    if family == "light":
        return [Probe("light", f"L.z={z:g}", z, z > 0, light=tuple(view_direction(z)[[1, 0, 2]]))
                for z in LIGHT_SWEEP]
    if family == "bump":
        return [Probe("bump", f"bumpScale={b:g} N·V={nv:g}", b, True, n_dot_v=nv, uniforms=(("bumpScale", b),))
                for b in BUMP_SWEEP for nv in (0.5, 1e-3)] if "bumpScale" in names else []
    if family == "length":
        low, high = VALID_EYE_LENGTH
        return [Probe("length", f"|tsE|={d:g}", d, low <= d <= high, n_dot_v=0.5, eye_length=d)
                for d in LENGTH_SWEEP]
    if family == "degenerate":
        return _degenerate_probes()
    if family == "uniform":
        return _uniform_probes(names)
    if family == "uv":
        return [Probe("uv", f"uv+{o:g}", o, True, uv_offset=o) for o in UV_OFFSETS]
    if family == "lod":
        return [Probe("lod", f"pixel={p:g} uv", p, True, pixel_uv=p) for p in PIXEL_UV_SWEEP]
    raise ValueError(f"unknown family {family!r}")


def _degenerate_probes() -> list[Probe]:
    def case(label, eye=None, light=None, x=0.0):
        return Probe("degenerate", label, x, False, eye=eye, light=light)

    return [
        case("eye at the surface point (tsE=0)", eye=(0.0, 0.0, 0.0)),
        case("denormal tsE (1e-40)", eye=(1e-40, 0.0, 1e-40), x=1e-40),
        case("tiny tsE (1e-30, below fp24)", eye=(1e-30, 0.0, 1e-30), x=1e-30),
        case("huge tsE (1e20)", eye=(1e20, 0.0, 1e20), x=1e20),
        case("zero light (tsL=0)", light=(0.0, 0.0, 0.0)),
        case("denormal light (1e-40)", light=(1e-40, 0.0, 1e-40), x=1e-40),
    ]


# (label, uniform, value, valid): NaN/Inf are never valid; some finite values are absurd
_UNIFORM_CASES = (
    ("bumpScale=NaN", "bumpScale", math.nan),
    ("bumpScale=+Inf", "bumpScale", math.inf),
    ("bumpScale=-Inf", "bumpScale", -math.inf),
    ("ambient=NaN", "ambient", math.nan),
    ("lightColor=+Inf", "lightColor", (math.inf, math.inf, math.inf)),
    ("normalBumpMapSize=0", "normalBumpMapSize", (0.0, 0.0)),
    ("normalBumpMapSize=+Inf", "normalBumpMapSize", (math.inf, math.inf)),
    ("normalBumpMapSize=1e30", "normalBumpMapSize", (1e30, 1e30)),
    ("furMapSize=NaN", "furMapSize", (math.nan, math.nan)),
    ("maxSamples=1e9", "maxSamples", 1e9),
    ("minSamples=0 maxSamples=0", ("minSamples", "maxSamples"), (0.0, 0.0)),
    ("worldUnitsPerUV=Inf", "worldUnitsPerUV", math.inf),
    ("nearPlane=farPlane", ("nearPlane", "farPlane"), (1.0, 1.0)),
)


def _uniform_probes(names: set[str]) -> list[Probe]:
    probes = []
    for label, uniform, value in _UNIFORM_CASES:
        keys = uniform if isinstance(uniform, tuple) else (uniform,)
        if not set(keys) <= names:
            continue
        values = value if isinstance(uniform, tuple) else (value,)
        overrides = tuple(zip(keys, values))
        probes.append(Probe("uniform", label, 0.0, False, uniforms=overrides))
    return probes


# ================================================================ the shaders
@dataclass
class Target:
    """One shader compiled for its scene's profile, with the scene's textures and uniforms."""

    name: str  # 'ps20/parallax_offset_limit'
    technique: str  # normal_map | offset_limit | nv_scaled | plain_parallax | march | relief | pom
    shipped: bool
    scene: object  # scene.Scene
    program: object  # ir.Program
    profile: str
    textures: dict

    @property
    def uniform_names(self) -> set[str]:
        return set(self.program.uniforms)

    @property
    def bump_scale(self) -> float:
        return float(self.scene.uniforms.get("bumpScale", 0.0))

    @property
    def color_size(self) -> float:
        tex = self.textures.get("colorMap")
        return float(tex.width_i[0]) if tex is not None else 256.0


def technique_of(name: str) -> str:
    base = name.rsplit("/", 1)[-1]
    for key, technique in (("normal_map", "normal_map"), ("offset_limit", "offset_limit"),
                           ("nv_scaled", "nv_scaled"), ("plain", "plain_parallax"),
                           ("relief", "relief"), ("pom", "pom")):
        if key in base:
            return technique
    return "march"  # steep parallax (all variants), its ps_2_0 fallback, fur


def shipped_scenes() -> list[Path]:
    from smcheck.shipped import shipped_dir as shipped_shader_dir

    return sorted((shipped_shader_dir() / "scenes").glob("*.toml"))


def load_targets(shaders: Sequence[str] | None = None, plain_parallax: bool = True) -> list[Target]:
    """The shipped shaders (all, or those whose name contains one of ``shaders``), compiled.

    ``plain_parallax`` adds the comparison variant: the offset-limited shader with Welsh's
    limit removed (``offset * V.xy / V.z``), the classic parallax of Kaneko et al.
    """
    from smcheck.scene.run import compile_for_scene, sampled_names, scene_textures
    from smcheck.scene.schema import load_scene

    targets = []
    for path in shipped_scenes():
        scene = load_scene(path)
        name = f"{scene.shader_path.parent.name}/{scene.shader_path.stem}"  # 'ps20/normal_map'
        if shaders and not any(s in name for s in shaders):
            continue
        compiled = compile_for_scene(scene)
        program, profile = compiled.program, compiled.profile.name
        textures = scene_textures(scene, sampled_names(program))
        targets.append(Target(name, technique_of(name), True, scene, program, profile, textures))
        if plain_parallax and targets[-1].technique == "offset_limit":
            targets.append(_plain_parallax(targets[-1]))
    return targets


def _plain_parallax(welsh: Target) -> Target:
    from smcheck.diagnostics import SmcheckError
    from smcheck.pipeline import Source, compile_shader

    text = welsh.scene.shader_path.read_text(encoding="utf-8")
    limited = "vec2 uv = texCoord + offset * V.xy;"
    if limited not in text:
        raise SmcheckError.at(None, f"{welsh.scene.shader_path}: cannot derive plain parallax (no '{limited}')")
    plain = Source(text.replace(limited, "vec2 uv = texCoord + offset * V.xy / V.z;"), "plain_parallax.frag")
    program = compile_shader(plain, welsh.profile).program
    return replace(welsh, name="variant/plain_parallax", technique="plain_parallax", shipped=False,
                   program=program)


# ================================================================ lanes and runs
QUAD_CORNERS = np.array([[0, 0], [1, 0], [0, 1], [1, 1]], np.float64)  # interp's lane order


def probe_lanes(probe: Probe, quads: int, light: Light, seed: int = 1) -> dict[str, np.ndarray]:
    """Per-lane attributes ``(width, lanes)`` in float64 for ``quads`` 2x2 quads of ``probe``.

    Quads sit at random places of the texture (one seed for every probe, so modes and probes see
    the same texels); inside a quad the pixels are ``pixel_uv`` apart, which sets the LOD.
    """
    rng = np.random.default_rng(seed)
    origins = rng.random((quads, 2)) + probe.uv_offset
    uv = (origins[:, None, :] + QUAD_CORNERS[None] * probe.pixel_uv).reshape(-1, 2).T
    n = uv.shape[1]
    if probe.eye is not None:
        eye = np.asarray(probe.eye, np.float64)
    else:
        eye = view_direction(probe.n_dot_v) * probe.eye_length
    if probe.light is not None:
        to_light = np.asarray(probe.light, np.float64)
    else:
        to_light = np.asarray(light.direction, np.float64)
        to_light = to_light / np.linalg.norm(to_light)
    return {
        "texcoord": uv,
        "tangent_eye": np.repeat(eye[:, None], n, axis=1),
        "tangent_light": np.repeat(to_light[:, None], n, axis=1),
        "eye_depth": np.full((1, n), float(np.linalg.norm(eye))),
    }


class RecordingTexture:
    """A ``sampler.Texture`` that remembers what every fetch was asked to read.

    The shipped shaders read ``colorMap`` once, after any march, at the uv they shade, so the
    last full-width ``colorMap`` fetch is the shading uv of every lane.  The sampler reads a
    defined texel for a NaN / ±inf coordinate (docs/interpreter.md), so a non-finite coordinate
    no longer shows in the output: it is counted here instead.  Full-width fetches give it per
    lane (``nan_lanes`` / ``inf_lanes``); a narrowed fetch (a loop or branch that still runs only
    some quads) cannot be mapped to lanes, so it only counts (``narrow_nonfinite``).
    """

    def __init__(self, texture, lanes: int):
        self._texture, self._lanes = texture, lanes
        self.coords: list[np.ndarray] = []
        self.nan_lanes = np.zeros(lanes, bool)
        self.inf_lanes = np.zeros(lanes, bool)
        self.narrow_nonfinite = 0

    def __getattr__(self, name):
        return getattr(self._texture, name)

    def sample(self, coords, **kwargs):
        coords = np.asarray(coords)
        if coords.shape[-1] == self._lanes:
            self.coords.append(np.array(coords[:2], np.float64))
            self.nan_lanes |= np.isnan(coords).any(axis=0)
            self.inf_lanes |= np.isinf(coords).any(axis=0)
        elif not np.isfinite(coords).all():
            self.narrow_nonfinite += 1
        return self._texture.sample(coords, **kwargs)


@dataclass
class Outputs:
    """One run's per-lane results for one probe."""

    values: np.ndarray  # (lanes, channels): rgba (+ depth)
    shading_uv: np.ndarray | None  # (2, lanes) or None
    tex_coord: np.ndarray  # (2, lanes), float64
    limit_hit: np.ndarray  # (lanes,)
    texture_reads: np.ndarray  # (lanes,)
    nan_coord: np.ndarray  # (lanes,): some full-width fetch of any texture had a NaN coordinate
    inf_coord: np.ndarray  # (lanes,): ... an infinite one
    narrow_nonfinite: int  # narrowed fetches with a non-finite coordinate, over the whole run


def run_probes(target: Target, probes: Sequence[Probe], mode: str, quads: int) -> list[Outputs]:
    """Run ``probes`` (one uniform set) as one batch of lanes; outputs per probe."""
    from smcheck.backends import interp
    from smcheck.scene.run import DERIVATIVES, uniform_registers

    lanes = [probe_lanes(p, quads, target.scene.light) for p in probes]
    attrs = {k: np.concatenate([lv[k] for lv in lanes], axis=1) for k in lanes[0]}
    n = attrs["texcoord"].shape[1]
    inputs = {name: attrs[target.scene.varyings[name]][: info.width] for name, info in target.program.inputs.items()}
    values = {**target.scene.uniforms, **dict(probes[0].uniforms)}
    textures = {k: RecordingTexture(t, n) for k, t in target.textures.items()}
    with np.errstate(all="ignore"):  # inf and nan are what is being measured
        result = interp.run(target.program, inputs, uniform_registers(target.program, values), textures,
                            precision=mode, derivatives=DERIVATIVES, tile_lanes=max(n, 4))
    columns = [result.colors["color0"].astype(np.float64)]
    if result.depth is not None:
        columns.append(result.depth[None].astype(np.float64))
    table = np.concatenate(columns).T
    recorder = textures.get("colorMap")
    shading = recorder.coords[-1] if recorder is not None and recorder.coords else None
    nan_coord = np.any([t.nan_lanes for t in textures.values()] or [np.zeros(n, bool)], axis=0)
    inf_coord = np.any([t.inf_lanes for t in textures.values()] or [np.zeros(n, bool)], axis=0)
    narrow = sum(t.narrow_nonfinite for t in textures.values())
    out, start = [], 0
    for lv in lanes:
        stop = start + lv["texcoord"].shape[1]
        out.append(Outputs(table[start:stop], None if shading is None else shading[:, start:stop],
                           lv["texcoord"], result.limit_hit[start:stop], result.texture_reads[start:stop],
                           nan_coord[start:stop], inf_coord[start:stop], narrow))
        start = stop
    return out


def run_attributed(target: Target, probes: Sequence[Probe], mode: str, quads: int) -> list[Outputs]:
    """``run_probes``, but a narrowed fetch with a NaN/inf coordinate in a shared run (it cannot
    be mapped to lanes, so to a probe) makes each probe run again alone, to find whose it was."""
    outs = run_probes(target, probes, mode, quads)
    if len(probes) > 1 and outs[0].narrow_nonfinite:
        return [run_probes(target, [p], mode, quads)[0] for p in probes]
    return outs


def grouped_runs(probes: Sequence[Probe]) -> list[list[Probe]]:
    """Valid probes with the same uniform overrides share an interpreter run, in first-seen
    order; an invalid probe runs alone, so a non-finite coordinate in a narrowed fetch (which
    cannot be mapped to lanes) is still its own."""
    groups: dict[tuple, list[Probe]] = {}
    for p in probes:
        groups.setdefault((p.uniforms, p.valid or p.label), []).append(p)
    return list(groups.values())


# ================================================================ measuring
@dataclass
class CaseResult:
    shader: str
    shipped: bool
    family: str
    case: str
    x: float
    valid: bool
    mode: str
    lanes: int
    boundary: bool  # a step-count boundary of the march (see STEP_BOUNDARIES)
    max_error: float  # vs fp64, over lanes where both are finite
    p99_error: float
    over_1_255: float  # share of lanes with an error over 1/255
    nonfinite: int  # lanes with a NaN/Inf output in this mode
    reference_nonfinite: int  # ... at fp64
    limit_lanes: int  # lanes that hit a ps_3_0 loop / executed limit
    max_offset: float | None  # max |shading uv - texCoord| at fp64, uv units
    uv_error_texels: float | None  # max |shading uv(mode) - shading uv(fp64)|, colorMap texels
    nan_coord_lanes: int = 0  # lanes whose texture coordinate was NaN in some fetch (read "coordinate 0")
    inf_coord_lanes: int = 0  # ... ±inf (clamped to ±2^24 texels)
    narrow_nonfinite: int = 0  # narrowed fetches of the probe's run with a non-finite coordinate
    reference_coord_lanes: int = 0  # lanes with a NaN/inf coordinate at fp64 (_lanes_seen)
    failure_mode: str = ""
    explanation: str = ""

    @property
    def coord_lanes(self) -> int:
        """Lanes with a NaN/inf texture coordinate in this mode (_lanes_seen)."""
        return _lanes_seen(self.nan_coord_lanes + self.inf_coord_lanes, self.narrow_nonfinite)

    @property
    def nonfinite_coords(self) -> bool:
        """A NaN/inf reached a texture coordinate in this mode (the sampler hides it from the output)."""
        return bool(self.nan_coord_lanes or self.inf_coord_lanes or self.narrow_nonfinite)

    @property
    def anomalous(self) -> bool:
        """A NaN/inf anywhere the suite looks: the output or a texture coordinate."""
        return bool(self.nonfinite or self.nonfinite_coords)

    @property
    def reference_anomalous(self) -> bool:
        return bool(self.reference_nonfinite or self.reference_coord_lanes)

    def to_json(self) -> dict:
        return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in asdict(self).items()}


def _lane_errors(values: np.ndarray, reference: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per lane: the largest channel error where both are finite, and 'output not finite'."""
    bad = ~np.isfinite(values).all(axis=1)
    both = np.isfinite(values) & np.isfinite(reference)
    with np.errstate(invalid="ignore"):  # inf - inf where one side is not finite; masked out
        diff = np.where(both, np.abs(values - reference), 0.0)
    return diff.max(axis=1), bad


def measure(target: Target, probe: Probe, mode: str, out: Outputs, ref: Outputs) -> CaseResult:
    errors, bad = _lane_errors(out.values, ref.values)
    _, ref_bad = _lane_errors(ref.values, ref.values)
    offset = uv_error = None
    if ref.shading_uv is not None:
        with np.errstate(all="ignore"):
            shift = np.linalg.norm(ref.shading_uv - ref.tex_coord, axis=0)
            moved = np.linalg.norm(out.shading_uv - ref.shading_uv, axis=0) * target.color_size
        offset = _finite_max(shift)
        uv_error = _finite_max(moved)
    return CaseResult(
        shader=target.name, shipped=target.shipped, family=probe.family, case=probe.label, x=probe.x,
        valid=probe.valid, mode=mode, lanes=len(errors), boundary=probe.boundary,
        max_error=float(errors.max()) if errors.size else 0.0,
        p99_error=float(np.percentile(errors, 99)) if errors.size else 0.0,
        over_1_255=float(np.mean(errors > ONE_STEP)) if errors.size else 0.0,
        nonfinite=int(bad.sum()), reference_nonfinite=int(ref_bad.sum()),
        limit_lanes=int(np.count_nonzero(out.limit_hit)),
        max_offset=offset, uv_error_texels=uv_error,
        nan_coord_lanes=int(out.nan_coord.sum()), inf_coord_lanes=int((out.inf_coord & ~out.nan_coord).sum()),
        narrow_nonfinite=out.narrow_nonfinite,
        reference_coord_lanes=_lanes_seen(int((ref.nan_coord | ref.inf_coord).sum()), ref.narrow_nonfinite))


def _lanes_seen(lanes: int, narrowed: int) -> int:
    """Lanes with a NaN/inf coordinate; at least 1 when only a narrowed fetch (no lanes known) saw one."""
    return max(lanes, 1) if narrowed else lanes


def _finite_max(values: np.ndarray) -> float:
    finite = values[np.isfinite(values)]
    return float(finite.max()) if finite.size else math.inf if values.size else 0.0


def stress_target(target: Target, families: Sequence[str], modes: Sequence[str], quads: int) -> list[CaseResult]:
    """Every probe of ``families`` in every mode of ``modes``, measured against fp64."""
    results = []
    for family in families:
        probes = probes_for(family, target.uniform_names)
        if not target.shipped and family not in ("view", "bump"):
            continue  # the plain-parallax variant is only the comparison for the offset
        for group in grouped_runs(probes):
            reference = run_attributed(target, group, REFERENCE, quads)
            for mode in (REFERENCE, *modes):
                outs = reference if mode == REFERENCE else run_attributed(target, group, mode, quads)
                for probe, out, ref in zip(group, outs, reference):
                    case = measure(target, probe, mode, out, ref)
                    case.failure_mode, case.explanation = diagnose(target, probe, case)
                    results.append(case)
    return results


# ================================================================ naming what happened
MANTISSA_BITS = {"fp16": 10, "fp24": 16, "fp32": 23, "fp64": 52}


def quantisation_texels(uv: float, size: float, mode: str) -> float:
    """The spacing of ``mode`` at texture coordinate ``uv``, in texels of a ``size`` map."""
    if uv <= 0:
        return 0.0
    return 2.0 ** (math.floor(math.log2(uv)) - MANTISSA_BITS[mode]) * size


def march_steps(n_dot_v: float) -> float:
    """The steep parallax step count, floor(mix(60, 10, N·V))."""
    return math.floor(60.0 + (10.0 - 60.0) * n_dot_v)


def diagnose(target: Target, probe: Probe, case: CaseResult) -> tuple[str, str]:
    """(failure mode, short explanation) of one measured case."""
    bad_uniforms = [(k, v) for k, v in probe.uniforms if not np.isfinite(np.asarray(v, float)).all()]
    if case.nonfinite or case.reference_nonfinite:
        return _nonfinite_cause(target, probe, case, bad_uniforms)
    if case.anomalous or case.reference_anomalous:
        return _absorbed_by_sampler(target, probe, case, bad_uniforms)
    if bad_uniforms:
        names = ", ".join(k for k, _ in bad_uniforms)
        return "non-finite uniform absorbed", f"{names} does not reach the output (max / select / saturate drop it)"
    if case.limit_lanes:
        return "loop limit", f"{case.limit_lanes} lanes hit the ps_3_0 limit of 255 iterations; the march stops there"
    for rule in (_uv_rule, _view_rule, _bump_rule, _lod_rule, _length_rule, _degenerate_rule, _invalid_rule):
        found = rule(target, probe, case)
        if found:
            return found
    if case.over_1_255 > 0:
        return "precision near-tie", (f"{case.over_1_255:.1%} of lanes over 1/255: rounding moves a comparison "
                                      "(march step / search) across a texel height")
    return "stable", "within the mode's documented bound"


def _absorbed_by_sampler(target, probe, case, bad_uniforms) -> tuple[str, str]:
    """A NaN/inf reached a texture coordinate (in this mode or at fp64) but not the output: the
    sampler read a defined texel, as hardware does (NaN: where coordinate 0 lands; ±inf: clamped
    to ±2^24 texels, one texel with weight 0)."""
    if not case.nonfinite_coords:  # only fp64 saw one: this mode's rounding kept it finite
        cause, why = _nonfinite_cause(target, probe, case, bad_uniforms)
        return f"{cause} at fp64 only", f"{case.mode} stays finite; at fp64: {why}"
    seen = (f"{case.nan_coord_lanes} lanes NaN, {case.inf_coord_lanes} lanes ±inf"
            + (f", {case.narrow_nonfinite} narrowed fetches" if case.narrow_nonfinite else ""))
    if bad_uniforms:
        names = ", ".join(f"{k}={v}" for k, v in bad_uniforms)
        return "non-finite uniform absorbed by the sampler", (f"{names} makes the texture coordinate "
                                                              f"non-finite ({seen}); the output stays finite")
    cause, why = _nonfinite_cause(target, probe, case, bad_uniforms)
    if case.nan_coord_lanes or not case.inf_coord_lanes:
        return f"{cause}: NaN coordinate read texel 0 (hardware-like)", f"{why}; {seen}"
    return f"{cause}: inf coordinate clamped to 2^24 texels (hardware-like)", f"{why}; {seen}"


def _nonfinite_cause(target, probe, case, bad_uniforms) -> tuple[str, str]:
    """What made a NaN/inf, in the output or (through _absorbed_by_sampler) in a coordinate."""
    where = "also at fp64" if case.reference_anomalous else f"only at {case.mode}"
    if bad_uniforms:
        names = ", ".join(f"{k}={v}" for k, v in bad_uniforms)
        return "non-finite uniform propagates", f"{names} reaches the output ({where})"
    if probe.family == "view" and probe.n_dot_v <= 0:
        return "division by N·V", f"N·V = {probe.n_dot_v:g}: the offset V.xy / V.z is infinite or flips ({where})"
    if probe.family == "light" and probe.x <= 0:
        return "division by L.z", (f"L.z = {probe.x:g}: the shadow march's step L.xy / L.z is infinite "
                                   f"({where})")
    if probe.eye == (0.0, 0.0, 0.0) or (probe.x and probe.x < 1e-20 and case.reference_anomalous):
        return "normalize of a zero vector", ("D3D nrm gives 0 (GLSL: NaN); then V.z = 0 and the / V.z offset "
                                              f"is 0/0 ({where})")
    eye_length = probe.eye_length if probe.eye is None else float(np.linalg.norm(probe.eye))
    if case.mode == "fp16" and eye_length > FP16_MAX / 2 and not case.reference_anomalous:
        return "fp16 input overflow", (f"|tsE| = {eye_length:.3g}: a component over 65504 is inf in an fp16 "
                                       "register; normalize(inf) is NaN")
    if eye_length ** 2 > 3.4e38 and not case.reference_anomalous:
        return "normalize overflow", (f"dot(tsE, tsE) = {eye_length ** 2:.3g} overflows float32 inside nrm: "
                                      "rsq(inf) = 0 gives V = 0, then 0 / V.z")
    if case.mode in ("fp24", "fp16") and 0 < eye_length < 1e-18 and not case.reference_anomalous:
        return "denormal flushed to zero", (f"|tsE| = {eye_length:.3g} is below {case.mode}'s smallest value: the "
                                            "register holds 0, normalize(0) = 0, then 0 / V.z")
    zero_steps = [k for k, v in probe.uniforms if k.endswith("Samples") and v == 0]
    if zero_steps:
        return "zero step count", (f"{', '.join(zero_steps)} = 0: stepHeight = 1/0 = inf and the hit uv "
                                   f"uv + delta·(1 - t) is inf ({where})")
    if case.mode == "fp16" and not case.reference_anomalous:
        return "fp16 overflow", "an intermediate (offset / step / map size) exceeds 65504 and becomes inf"
    return "non-finite result", f"{case.nonfinite or case.coord_lanes} lanes ({where})"


def _uv_rule(target, probe, case):
    if probe.family != "uv" or probe.x <= 0:
        return None
    step = quantisation_texels(probe.x + 1.0, target.color_size, case.mode)
    if case.mode == "fp16" and step >= 2:  # 11 significant bits: whole texels skipped past 2^11
        return ("fp16 UV quantisation above 2^11 texels",
                f"uv {probe.x:g} = {probe.x * target.color_size:.3g} texels: fp16 spacing {step:g} texels")
    if step >= 1 / 16:
        return (f"{case.mode} UV quantisation",
                f"uv {probe.x:g}: {case.mode} spacing {step:g} texels (filter weights lose precision)")
    return None


def _view_rule(target, probe, case):
    if probe.family != "view":
        return None
    nv, bump = probe.n_dot_v, target.bump_scale
    t = target.technique
    if probe.boundary and t in ("march", "pom") and "fallback" not in target.name and case.over_1_255 > 0:
        return ("step-count boundary", f"mix(60, 10, N·V) = {60 - 50 * nv:g} exactly: an ulp of N·V decides "
                                       "floor(), one layer more or less moves every hit")
    if nv <= 0 or nv >= 0.2:
        return None
    if t == "plain_parallax":
        return "plain parallax offset grows as 1/N·V", f"max offset {case.max_offset:.3g} uv (bound bumpScale/2 = {bump / 2:g})"
    if t == "offset_limit":
        return "offset limiting bounded", f"max offset {case.max_offset:.3g} uv <= bumpScale/2 = {bump / 2:g} for any view"
    if t == "nv_scaled":
        return "N·V scaling flattens", f"offset x N·V: {case.max_offset:.3g} uv, the relief vanishes at grazing"
    if t in ("march", "relief", "pom"):
        steps = march_steps(nv) if "fallback" not in target.name else 11
        if t == "relief":
            steps = 16
        travel = bump * math.sqrt(1 - nv * nv) / max(nv, 1e-300) * target.color_size
        per_step = travel / steps
        if per_step > 1:
            return ("steep parallax step count saturates at grazing angles",
                    f"{steps:g} steps over {travel:.3g} texels: {per_step:.3g} texels per step (undersampled)")
    return None


def _bump_rule(target, probe, case):
    if probe.family != "bump":
        return None
    if probe.x == 0:
        return "flat", "bumpScale 0: no offset, the parallax shaders reduce to normal mapping"
    travel = probe.x / max(probe.n_dot_v, 1e-300) * target.color_size
    if target.technique in ("offset_limit", "nv_scaled"):
        return "offset limiting bounded", f"offset <= bumpScale/2 = {probe.x / 2:g} uv"
    if travel > 256 * target.color_size:
        return "ray leaves the texture many times", f"the ray crosses {travel / target.color_size:.3g} uv: samples are unrelated texels"
    return None


def _lod_rule(target, probe, case):
    if probe.family != "lod":
        return None
    texels = probe.pixel_uv * target.color_size
    if texels < 1:
        return "magnification: LOD clamps to 0", f"{texels:.3g} texels per pixel, level 0 (bilinear)"
    levels = int(math.log2(target.color_size))
    if math.log2(texels) > levels:
        return "LOD past the last level", f"{texels:.3g} texels per pixel > 2^{levels}: the 1x1 level (the average)"
    return None


def _length_rule(target, probe, case):
    if probe.family == "length":
        return None if probe.valid else ("normalize range ok", f"|tsE| = {probe.x:g} normalised without overflow")
    return None


def _degenerate_rule(target, probe, case):
    if probe.family != "degenerate":
        return None
    if probe.light is not None:
        return "normalize of a zero vector", "D3D nrm(0) = 0 (GLSL: NaN): N·L = 0, only ambient light"
    return "degenerate vector normalised", "nrm's factor is clamped to FLT_MAX: a short V, finite output"


def _invalid_rule(target, probe, case):
    """An invalid input (a view, light or uniform a real scene cannot give) whose output and
    texture coordinates all stayed finite: still reported, never 'stable'."""
    if probe.valid:
        return None
    nv = probe.n_dot_v
    if probe.family == "view" and nv < 0 and target.technique in ("march", "relief", "pom", "plain_parallax"):
        return "view from below: the ray runs the wrong way", (f"N·V = {nv:g}: V.xy / V.z flips the offset "
                                                               f"(steep parallax: {march_steps(nv):g} steps); finite")
    ties = f"; {case.over_1_255:.1%} of lanes over 1/255" if case.over_1_255 else ""
    return "invalid input, finite output", f"{probe.label}: no NaN/Inf in the output or any texture coordinate{ties}"


# ================================================================ documented bounds
# Per mode, over the *valid* view probes N·V >= 0.01 of the shipped shaders (docs/stability.md).
# straight: shaders without a march (normal map, both offset-limited parallax shaders);
# march: the share of lanes over 1/255 (a step apart) and the 99th percentile.
BOUNDS = {
    "fp32": {"straight_max": 1e-5, "march_over": 0.01, "march_p99": 2e-4},
    "fp24": {"straight_max": 1.5e-3, "march_over": 0.15, "march_p99": 0.4},
    "fp16": {"straight_max": 0.04, "march_over": 0.95, "march_p99": 0.95},
}
STRAIGHT = ("normal_map", "offset_limit", "nv_scaled")
FP16_SAFE_EYE = 256.0  # |tsE| below this: dot(tsE, tsE) fits fp16


def bound_violations(results: Iterable[CaseResult]) -> list[str]:
    """The documented guarantees that ``results`` break, one line each (empty: all hold)."""
    problems = []
    for r in results:
        if not r.shipped or not r.valid:
            continue
        if r.anomalous and (r.mode != "fp16" or _fp16_safe(r)):
            problems.append(f"{r.shader} {r.mode} {r.case}: {r.nonfinite} NaN/Inf output lanes, "
                            f"{r.coord_lanes} NaN/Inf texture-coordinate lanes for a valid input")
        if r.family == "view" and r.x >= 0.01 and not r.boundary and r.mode in BOUNDS:
            problems.extend(_precision_problems(r))
    return problems


def _fp16_safe(r: CaseResult) -> bool:
    if r.family == "bump":
        return r.x / 0.001 < FP16_MAX / 64 if "N·V=0.001" in r.case else r.x <= 1000
    return r.family != "length" or r.x < FP16_SAFE_EYE


def _precision_problems(r: CaseResult) -> list[str]:
    bound = BOUNDS[r.mode]
    technique = technique_of(r.shader)
    if technique in STRAIGHT:
        if r.max_error > bound["straight_max"]:
            return [f"{r.shader} {r.mode} {r.case}: max error {r.max_error:.3g} > {bound['straight_max']:g}"]
        return []
    out = []
    if r.over_1_255 > bound["march_over"]:
        out.append(f"{r.shader} {r.mode} {r.case}: {r.over_1_255:.1%} lanes over 1/255 > {bound['march_over']:.0%}")
    if r.p99_error > bound["march_p99"]:
        out.append(f"{r.shader} {r.mode} {r.case}: p99 error {r.p99_error:.3g} > {bound['march_p99']:g}")
    return out


# ================================================================ the whole suite and its report
def run_suite(shaders: Sequence[str] | None = None, families: Sequence[str] = FAMILIES,
              modes: Sequence[str] = MODES, quads: int = DEFAULT_QUADS, progress=None) -> list[CaseResult]:
    results = []
    for target in load_targets(shaders):
        if progress:
            progress(target.name)
        results.extend(stress_target(target, families, modes, quads))
    return results


def case_rows(results: Sequence[CaseResult], show_stable: bool = False) -> list[list[str]]:
    """One row per (shader, case) with the modes side by side; stable, finite cases only with
    ``show_stable``.  Columns: TABLE_HEADER."""
    by_case: dict[tuple, dict[str, CaseResult]] = {}
    for r in results:
        by_case.setdefault((r.shader, r.family, r.case), {})[r.mode] = r
    rows = []
    for (shader, family, case), modes in by_case.items():
        named = [(m, r) for m, r in modes.items() if r.failure_mode != "stable" or r.anomalous]
        if not named and not show_stable:
            continue
        ref = modes.get(REFERENCE)
        errors = [_cell(modes[m].max_error) if m in modes else "-" for m in MODES]
        nans = "/".join(str(modes[m].nonfinite) if m in modes else "-" for m in (REFERENCE, *MODES))
        coords = "/".join(_coord_cell(modes[m]) if m in modes else "-" for m in (REFERENCE, *MODES))
        offset = _cell(ref.max_offset) if ref is not None else "-"
        failures: dict[str, list[CaseResult]] = {}
        for m, r in named or list(modes.items())[:1]:
            failures.setdefault(r.failure_mode, []).append(r)
        names = "; ".join(f"{name} [{','.join(r.mode for r in rs)}]" for name, rs in failures.items())
        worst = list(failures.values())[-1][-1]
        rows.append([shader, family, case, *errors, nans, coords, offset, names, worst.explanation])
    return rows


_MODE_DIGITS = '/'.join(m[2:] for m in (REFERENCE, *MODES))
TABLE_HEADER = ("shader", "family", "case", *(f"err {m}" for m in MODES), f"NaN out {_MODE_DIGITS}",
                f"NaN/inf uv {_MODE_DIGITS}", "offset uv", "failure mode [modes]", "explanation (last mode)")


def _coord_cell(r: CaseResult) -> str:
    """Lanes with a NaN/inf texture coordinate; '+' marks one seen only in a narrowed fetch."""
    return f"{r.coord_lanes}+" if r.narrow_nonfinite else str(r.coord_lanes)


def _cell(value) -> str:
    if value is None:
        return "-"
    if isinstance(value, float):
        return f"{value:.3g}" if math.isfinite(value) else str(value)
    return str(value)


def print_table(results: Sequence[CaseResult], stream=None, show_stable: bool = False) -> None:
    """The cases as a table (rich when installed, else tab-separated)."""
    stream = stream or sys.stdout
    rows = case_rows(results, show_stable)
    try:
        from rich.console import Console
        from rich.table import Table
    except ImportError:
        print("\t".join(TABLE_HEADER), file=stream)
        for row in rows:
            print("\t".join(row), file=stream)
        return
    table = Table(*TABLE_HEADER, title="smcheck stress: errors against fp64", show_lines=False)
    for row in rows:
        table.add_row(*row)
    import shutil

    Console(file=stream, width=max(180, shutil.get_terminal_size().columns)).print(table)


def summary(results: Sequence[CaseResult]) -> dict:
    """Per shader and mode: over the valid view probes max error and worst share over 1/255; over
    all probes, valid and not, the lanes with a NaN/Inf output and with a NaN/Inf texture coordinate."""
    out: dict[str, dict] = {}
    for r in results:
        if r.mode == REFERENCE:
            continue
        s = out.setdefault(r.shader, {}).setdefault(r.mode, {
            "view_max_error": 0.0, "view_over_1_255": 0.0, "valid_nonfinite": 0, "invalid_nonfinite": 0,
            "valid_nonfinite_coords": 0, "invalid_nonfinite_coords": 0})
        kind = "valid" if r.valid else "invalid"
        s[f"{kind}_nonfinite"] += r.nonfinite
        s[f"{kind}_nonfinite_coords"] += r.coord_lanes
        if r.family == "view" and r.valid:
            s["view_max_error"] = max(s["view_max_error"], r.max_error)
            s["view_over_1_255"] = max(s["view_over_1_255"], r.over_1_255)
    return out


def print_summary(results: Sequence[CaseResult], report: dict, stream=None) -> None:
    """Per shader, one line: the worst valid-view error per mode and the NaN/Inf lanes; then the
    named failure modes with how many cases show each, the broken guarantees, and a verdict line.
    The per-case table is ``--all`` (or ``--json``)."""
    stream = stream or sys.stdout
    header = ["shader", *(f"max err {m}" for m in MODES), "over 1/255 (worst)", "NaN/Inf lanes valid/invalid"]
    rows = []
    for shader, modes in report["summary"].items():
        worst_share = max((m["view_over_1_255"] for m in modes.values()), default=0.0)
        valid = sum(m["valid_nonfinite"] for m in modes.values())
        invalid = sum(m["invalid_nonfinite"] for m in modes.values())
        rows.append([shader, *(_cell(modes[m]["view_max_error"]) if m in modes else "-" for m in MODES),
                     f"{worst_share:.1%}", f"{valid}/{invalid}"])
    widths = [max(len(str(r[i])) for r in [header, *rows]) for i in range(len(header))]
    for row in [header, *rows]:
        print("  ".join(str(c).ljust(w) for c, w in zip(row, widths)).rstrip(), file=stream)
    modes_seen: dict[str, int] = {}
    for r in results:
        if r.failure_mode and r.failure_mode != "stable":
            modes_seen[r.failure_mode] = modes_seen.get(r.failure_mode, 0) + 1
    if modes_seen:
        print("\nnamed failure modes (cases; docs/stability.md explains each, --all lists them):", file=stream)
        for name, count in sorted(modes_seen.items(), key=lambda kv: -kv[1]):
            print(f"  {count:5d}  {name}", file=stream)
    violations = report["violations"]
    for line in violations[:10]:
        print(f"stress: violated: {line}", file=stream)
    if len(violations) > 10:
        print(f"stress: ... and {len(violations) - 10} more (--json has them all)", file=stream)
    shaders = len(report["summary"])
    if violations:
        print(f"\nstress: FAIL: {len(violations)} documented guarantee(s) broken over {shaders} shaders and "
              f"{len(results)} cases (docs/stability.md, 'Guarantees')", file=stream)
    else:
        print(f"\nstress: PASS: every documented guarantee holds over {shaders} shaders and {len(results)} cases "
              f"(no NaN/Inf for valid inputs, precision bounds of docs/stability.md)", file=stream)


def report_json(results: Sequence[CaseResult]) -> dict:
    return {"reference": REFERENCE, "modes": list(MODES), "bounds": BOUNDS,
            "summary": summary(results), "violations": bound_violations(results),
            "cases": [r.to_json() for r in results]}


# ================================================================ plots (docs/stability.md)
def write_plots(results: Sequence[CaseResult], folder: Path) -> list[Path]:
    """The three figures of docs/stability.md as small PNGs under ``folder``."""
    from smcheck.tools.plotting import pyplot

    plt = pyplot()

    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, draw in (("stability-error-vs-nv.png", _plot_error_vs_nv),
                       ("stability-offset-vs-nv.png", _plot_offset_vs_nv),
                       ("stability-fp16-uv-error.png", _plot_uv_error)):
        fig = draw(plt, results)
        if fig is None:
            continue
        path = folder / name
        fig.savefig(path, dpi=80)
        plt.close(fig)
        written.append(path)
    return written


def _series(results, **match):
    rows = [r for r in results if all(getattr(r, k) == v for k, v in match.items())]
    return sorted(rows, key=lambda r: r.x)


def _plot_error_vs_nv(plt, results):
    shaders = sorted({r.shader for r in results if r.family == "view" and r.shipped})
    if not shaders:
        return None
    fig, axes = plt.subplots(1, len(MODES), figsize=(13, 4), sharey=True)
    for ax, mode in zip(axes, MODES):
        for shader in shaders:
            rows = [r for r in _series(results, shader=shader, family="view", mode=mode) if r.valid and not r.boundary]
            ax.loglog([r.x for r in rows], [max(r.max_error, 1e-9) for r in rows], marker=".", label=shader)
        ax.axhline(ONE_STEP, color="grey", linestyle=":", linewidth=1)
        ax.set_title(f"{mode} vs fp64")
        ax.set_xlabel("N·V")
        ax.invert_xaxis()
    axes[0].set_ylabel("max |error| (colour, depth)")
    axes[-1].legend(fontsize=6, loc="lower right")
    fig.tight_layout()
    return fig


def _plot_offset_vs_nv(plt, results):
    fig, ax = plt.subplots(figsize=(6, 4))
    drawn = False
    for shader, label in (("variant/plain_parallax", "plain parallax (h·V.xy / V.z)"),
                          ("ps20/parallax_offset_limit", "offset limiting (Welsh)"),
                          ("ps20/parallax_nv_scaled", "offset limiting × N·V")):
        rows = [r for r in _series(results, shader=shader, family="view", mode=REFERENCE) if r.valid and not r.boundary]
        if rows:
            ax.loglog([r.x for r in rows], [max(r.max_offset or 0, 1e-9) for r in rows], marker=".", label=label)
            drawn = True
    if not drawn:
        plt.close(fig)
        return None
    ax.axhline(0.025, color="grey", linestyle=":", label="bumpScale / 2")
    ax.set_xlabel("N·V")
    ax.set_ylabel("max |uv offset| (uv)")
    ax.invert_xaxis()
    ax.legend(fontsize=7)
    fig.tight_layout()
    return fig


def _plot_uv_error(plt, results):
    fig, ax = plt.subplots(figsize=(6, 4))
    drawn = False
    for shader in sorted({r.shader for r in results if r.family == "uv"}):
        rows = [r for r in _series(results, shader=shader, family="uv", mode="fp16") if r.x > 0]
        if rows and rows[0].uv_error_texels is not None:
            ax.loglog([r.x for r in rows], [max(r.uv_error_texels, 1e-6) for r in rows], marker=".", label=shader)
            drawn = True
    if not drawn:
        plt.close(fig)
        return None
    offsets = np.array([o for o in UV_OFFSETS if o > 0])
    ax.loglog(offsets, [quantisation_texels(o + 1, 256, "fp16") / 2 for o in offsets], "k--", label="½ fp16 spacing")
    ax.set_xlabel("uv offset")
    ax.set_ylabel("max |shading uv − fp64| (texels)")
    ax.legend(fontsize=6)
    fig.tight_layout()
    return fig


# ================================================================ command line
def main(args) -> int:
    """Run the suite; 0 when every documented guarantee holds, 1 when one is broken, 2 on bad usage."""
    if args.quads < 1:
        print(f"smcheck: error: --quads {args.quads}: expected a whole number >= 1", file=sys.stderr)
        return 2
    for option, given, known in (("--family", args.family, FAMILIES), ("--precision", args.precision, MODES)):
        unknown = [name for name in given or () if name not in known]
        if unknown:
            print(f"smcheck: error: {option} {unknown[0]}: choose from {', '.join(known)}", file=sys.stderr)
            return 2
    families = args.family or list(FAMILIES)
    modes = args.precision or list(MODES)
    to_stdout = args.json == "-"
    log = (lambda name: print(f"stress: {name}", file=sys.stderr)) if not to_stdout else None
    results = run_suite(args.shader, families, modes, args.quads, progress=log)
    report = report_json(results)
    if args.json:
        text = json.dumps(report, indent=1, allow_nan=False)
        if to_stdout:
            print(text)
        else:
            from smcheck.output import replace_files, text_writer  # temp file + rename: a failed write keeps the old file

            replace_files([(Path(args.json), text_writer(text + "\n"))])
    if not to_stdout:
        if args.all:
            print_table(results, show_stable=True)
        print_summary(results, report)
    if args.plots:
        for path in write_plots(results, Path(args.plots)):
            print(f"wrote {path}", file=sys.stderr)
    return 1 if report["violations"] else 0
