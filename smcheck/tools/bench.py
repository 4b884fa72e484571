"""``smcheck bench``: run time against error for the parallax technique family.

For each *surface* (a shipped scene's camera, quad and textures: ``bricks``, ``raised_text``,
``fur``) the bench computes a reference once, then runs every technique over a sweep of its
quality knob and measures cost and error:

* **Reference** -- ``smcheck/tools/bench_reference.frag`` in the interpreter at fp64: 1024 linear steps in
  two nested loops (ps_3_0 allows 255 iterations per loop) plus 16 binary halvings, shaded like
  the techniques.  It also writes the hit, the ray and where the ray leaves the first solid
  region, so a technique's error is its distance from the surface itself.  The hit is shaded
  with the technique's own MIP rule (explicit: the unshifted texCoord's level, as the ps_3_0
  loops; implicit: ``texture()`` at the hit, as relief and the ps_2_0 shaders), because the rule
  alone moves the colour by more than a fine march does (``lod_rules_rmse`` in the JSON).
* **Cost** -- static slots and the cost model's worst-case executed count (``cost.count``), the
  interpreter's executed IR instructions and texture reads per pixel (mean, max), the interpreter's
  time, and the GPU's median wall time per frame (llvmpipe's timer query misses the deferred
  drawing, docs/scenes.md).
* **Error** -- colour RMSE / PSNR against the reference; mean and max distance of the hit from the
  reference hit, in texels of the height map; the share of pixels whose hit lies more than half a
  texel beyond the far side of the first solid region the ray enters (it *missed* the first
  intersection).  Colour and hit come from the interpreter at the profile's precision (ps_2_0:
  fp24), the hit from a second run with ``-DSMCHECK_HIT_OUTPUT`` (each shipped march shader
  then writes ``(hit uv, hit height, 1)``).

Output: a table (rich when installed), ``--json``, ``--markdown``, PNG plots (``--plots``: error
against GPU time with each technique's Pareto front, error against static slots).

    >>> pareto_front([(1.0, 5.0), (2.0, 3.0), (3.0, 4.0), (4.0, 1.0)])
    [0, 1, 3]
"""

from __future__ import annotations

import argparse
import json
import math
import platform
import sys
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Callable, Sequence

from smcheck.diagnostics import SmcheckError

REFERENCE_SHADER = Path(__file__).resolve().with_name("bench_reference.frag")
REFERENCE_INNER = 64  # inner loop of the reference march; the outer loop makes up the step count
HIT_DEFINE = "SMCHECK_HIT_OUTPUT"
MISS_TOLERANCE_TEXELS = 0.5
STEP_SWEEP = (4, 8, 16, 32, 64, 128)
FALLBACK_SWEEP = (4, 8, 11, 16, 32)  # 11 = the most ps_2_0 holds; more runs but does not fit
BINARY_SWEEP = (0, 2, 4, 8)  # at the shipped 16 linear steps (6 is in the linear sweep)
SLOT_BUDGETS = (16, 32, 64, 96, 128, 256, 512)
TIME_BUDGET_FACTORS = (1.5, 2.0, 3.0, 5.0, 8.0, 12.0)


# ---------------------------------------------------------------- what is measured
@dataclass(frozen=True)
class Surface:
    name: str
    scene: str  # shipped scene file whose camera, quad, light and textures are used
    height_map: str  # the sampler holding the height in alpha
    techniques: tuple[str, ...]


BRICK_FAMILY = ("normal_map", "parallax_offset_limit", "parallax_nv_scaled", "steep_parallax_fallback",
                "steep_parallax", "relief", "pom")
SURFACES = {
    "bricks": Surface("bricks", "steep_parallax.toml", "normalBumpMap", BRICK_FAMILY),
    "raised_text": Surface("raised_text", "relief.toml", "normalBumpMap", BRICK_FAMILY),
    "fur": Surface("fur", "fur.toml", "furMap", ("fur",)),
}


@dataclass(frozen=True)
class Config:
    """One technique at one setting of its quality knob."""

    technique: str
    knob: str  # as shown in tables, e.g. "STEPS=16", "8-50"
    shader: str  # shipped shader name
    profile: str
    steps: float | None = None  # linear steps (for plots); None for the non-marching techniques
    defines: dict = field(default_factory=dict)
    uniforms: dict = field(default_factory=dict)
    shipped: bool = False  # the setting the shipped scene uses

    @property
    def lod_rule(self) -> str:
        """How the shading fetches at the hit pick their MIP level: 'explicit' (textureLod /
        textureGrad at the unshifted texCoord's level) or 'implicit' (texture() at the hit uv)."""
        return "explicit" if self.profile == "ps_3_0" and self.technique != "relief" else "implicit"


def technique_configs(technique: str, quick: bool = False) -> list[Config]:
    """The sweep of ``technique``'s knob (``quick``: two settings, for smoke tests)."""
    steps = (4, 16) if quick else STEP_SWEEP
    if technique in ("normal_map", "parallax_offset_limit", "parallax_nv_scaled"):
        return [Config(technique, "-", f"ps20/{technique}.frag", "ps_2_0", shipped=True)]
    if technique == "steep_parallax_fallback":
        return [Config(technique, f"STEPS={n}", "ps20/steep_parallax_fallback.frag", "ps_2_0", n, {"STEPS": str(n)},
                       shipped=n == 11) for n in ((4, 11) if quick else FALLBACK_SWEEP)]
    if technique in ("steep_parallax", "fur"):
        fixed = [Config(technique, f"STEPS={n}", f"ps30/{technique}.frag", "ps_3_0", n, {"STEPS": str(n)}) for n in steps]
        return fixed + [Config(technique, "10-60", f"ps30/{technique}.frag", "ps_3_0", 35.0, shipped=True)]
    if technique == "relief":
        def relief(linear: int, binary: int) -> Config:
            return Config(technique, f"{linear}+{binary}", "ps30/relief.frag", "ps_3_0", linear,
                          {"LINEAR_STEPS": str(linear), "BINARY_STEPS": str(binary)}, shipped=(linear, binary) == (16, 6))
        linear_sweep = [relief(n, 6) for n in steps]
        binary_sweep = [] if quick else [relief(16, b) for b in BINARY_SWEEP]
        return linear_sweep + binary_sweep
    if technique == "pom":
        fixed = [Config(technique, f"{n}-{n}", "ps30/pom.frag", "ps_3_0", n, uniforms={"minSamples": n, "maxSamples": n})
                 for n in steps]
        return fixed + [Config(technique, "8-50", "ps30/pom.frag", "ps_3_0", 29.0,
                               uniforms={"minSamples": 8, "maxSamples": 50}, shipped=True)]
    raise SmcheckError.at(None, f"unknown technique '{technique}'", "E-usage")


@dataclass
class Settings:
    resolution: int = 256
    frames: int = 10
    reference_steps: int = 1024
    surfaces: tuple[str, ...] = tuple(SURFACES)
    techniques: tuple[str, ...] | None = None  # None: every technique of each surface
    gpu: bool = True
    quick: bool = False


# ---------------------------------------------------------------- scenes
def shipped_scene(name: str, resolution: int):
    from smcheck.scene.run import with_resolution
    from smcheck.scene.schema import load_scene
    from smcheck.shipped import shipped_dir as shipped_shader_dir

    return with_resolution(load_scene(shipped_shader_dir() / "scenes" / name), resolution)


def shader_path(name: str) -> Path:
    from smcheck.shipped import shipped_dir as shipped_shader_dir

    return shipped_shader_dir() / name


def technique_scene(base, shader: Path, profile: str, defines: dict, uniforms: dict):
    """``base`` with another shader: keep only the uniforms, varyings and textures that shader
    declares (the scene checks reject extra ones), add ``uniforms``, and give every
    ``<sampler>Size`` uniform its texture's size."""
    from smcheck.frontend.load import load_shader, shader_interface

    frontend = load_shader(shader, defines)
    if not frontend.ok:
        raise SmcheckError(frontend.sink.items)
    declared_uniforms, declared_varyings, samplers = shader_interface(frontend.unit)
    values = {k: v for k, v in {**base.uniforms, **uniforms}.items() if k in declared_uniforms}
    for name in declared_uniforms:
        if name.endswith("Size") and name[:-4] in base.textures:
            values[name] = (float(base.textures[name[:-4]].size),) * 2
    if "heightMapSize" in declared_uniforms:
        values["heightMapSize"] = (float(base.textures[_height_map(samplers)].size),) * 2
    return replace(base, shader_path=shader, profile=profile, defines=dict(defines), uniforms=values,
                   varyings={k: v for k, v in base.varyings.items() if k in declared_varyings},
                   textures={k: v for k, v in base.textures.items() if k in samplers})


def _height_map(samplers: dict) -> str:
    return "furMap" if "furMap" in samplers else "normalBumpMap"


# ---------------------------------------------------------------- the reference
@dataclass
class Reference:
    color: Any  # float (H, W, 4), NaN off the quad
    hit: Any  # (H, W, 4): hit uv, hit height, exit height
    ray: Any  # (H, W, 4): texCoord, ray uv offset from height 1 to 0
    texels: int  # height-map size, for errors in texels
    seconds: float
    steps: int


def run_reference(base, surface: Surface, steps: int, lod_rule: str = "explicit") -> Reference:
    """The dense fp64 march of ``surface`` (see the module docstring), shaded with ``lod_rule``."""
    import numpy as np

    from smcheck.backends import interp
    from smcheck.scene.raster import rasterize
    from smcheck.scene.run import (DERIVATIVES, compile_for_scene, program_inputs, sampled_names, scene_textures,
                           uniform_registers)

    if not REFERENCE_SHADER.is_file():
        raise SmcheckError.at(None, f"{REFERENCE_SHADER}: the bench's reference shader is missing (a source checkout has it)", "E-io")
    defines = {"REF_OUTER": str(max(1, steps // REFERENCE_INNER)), "REF_INNER": str(min(steps, REFERENCE_INNER))}
    if surface.height_map == "furMap":
        defines["REF_FUR"] = "1"
    if lod_rule == "implicit":
        defines["REF_IMPLICIT_LOD"] = "1"
    scene = technique_scene(base, REFERENCE_SHADER, "ps_3_0", defines, {})
    program = compile_for_scene(scene, precision="fp64").program
    lanes = rasterize(scene)
    start = time.perf_counter()
    with np.errstate(all="ignore"):
        result = interp.run(program, program_inputs(program, scene, lanes), uniform_registers(program, scene.uniforms),
                            scene_textures(scene, sampled_names(program)), precision="fp64", covered=lanes.covered,
                            derivatives=DERIVATIVES)
    seconds = time.perf_counter() - start
    images = [lanes.to_image(np.where(lanes.covered[:, None], result.colors[f"color{i}"][:4].T, np.nan))
              for i in range(3)]
    texels = base.textures[surface.height_map].size
    return Reference(*images, texels=texels, seconds=seconds, steps=int(defines["REF_OUTER"]) * int(defines["REF_INNER"]))


# ---------------------------------------------------------------- error metrics
def error_metrics(color, hit, reference: Reference) -> dict:
    """Colour and hit-position error of one technique's images against ``reference``.

    ``hit`` is the ``SMCHECK_HIT_OUTPUT`` image: (hit uv, hit height, 1).  A pixel *missed* the
    first intersection when its hit lies more than MISS_TOLERANCE_TEXELS beyond the point where
    the reference ray leaves the first solid region it entered.
    """
    import numpy as np

    from smcheck.compare import compare_images

    colour = compare_images(color, reference.color, channels=3, worst=0)
    both = ~np.isnan(hit[..., :3]).any(-1) & ~np.isnan(reference.hit).any(-1)
    if not both.any():
        return {"rmse": colour.rmse, "psnr_db": colour.psnr_db, "hit_mean_texels": 0.0, "hit_max_texels": 0.0,
                "height_mean": 0.0, "missed_share": 0.0, "pixels": 0}
    ref_hit, ray, ours = reference.hit[both].astype(np.float64), reference.ray[both].astype(np.float64), hit[both].astype(np.float64)
    distance = np.hypot(*(ours[:, :2] - ref_hit[:, :2]).T) * reference.texels
    offset = ray[:, 2:4]
    length = np.hypot(*offset.T)
    direction = offset / np.where(length > 0, length, 1.0)[:, None]
    along = np.sum((ray[:, :2] - ours[:, :2]) * direction, axis=1)  # how far the hit is along the ray, uv
    exit_along = length * (1.0 - ref_hit[:, 3])
    beyond = (along - exit_along) * reference.texels
    return {
        "rmse": colour.rmse,
        "psnr_db": colour.psnr_db,
        "hit_mean_texels": float(distance.mean()),
        "hit_max_texels": float(distance.max()),
        "height_mean": float(np.abs(ours[:, 2] - ref_hit[:, 2]).mean()),
        "missed_share": float(np.mean(beyond > MISS_TOLERANCE_TEXELS)),
        "pixels": int(both.sum()),
    }


def reference_as_technique(reference: Reference):
    """The reference's own (colour, hit) images, shaped like a technique's (for self-checks)."""
    import numpy as np

    hit = reference.hit.copy()
    hit[..., 3] = np.where(np.isnan(hit[..., 3]), np.nan, 1.0)
    return reference.color, hit


# ---------------------------------------------------------------- one measurement
def measure(config: Config, base, reference: Reference, settings: Settings, gpu_available: bool) -> dict:
    """Cost and error of ``config`` on the surface ``base`` (a row of the report)."""
    import numpy as np

    from smcheck.d3d9 import cost
    from smcheck.scene.run import run_scene

    scene = technique_scene(base, shader_path(config.shader), config.profile, config.defines, config.uniforms)
    run = run_scene(scene)
    hit = run_scene(scene, defines={HIT_DEFINE: "1"})
    counts = cost.count(run.program, config.profile)
    covered = run.covered & ~np.isnan(run.executed)
    row = {
        "technique": config.technique, "knob": config.knob, "shader": config.shader, "profile": config.profile,
        "precision": run.precision, "steps": config.steps, "shipped": config.shipped,
        "slots": counts.total, "alu": counts.arithmetic, "tex": counts.texture, "executed_max_static": counts.executed_max,
        "fits": not cost.fits(counts, config.profile),
        "executed_mean": float(run.executed[covered].mean()), "executed_max": float(run.executed[covered].max()),
        "texture_reads_mean": float(run.texture_reads[covered].mean()),
        "texture_reads_max": float(run.texture_reads[covered].max()),
        "interp_s": run.seconds, "gpu_ms": None, "gpu_query_ms": None, "interp_gpu_ratio": None,
        "gpu_psnr_db": None,
    }
    row.update(error_metrics(run.color, hit.color, reference))
    if gpu_available:
        row.update(_gpu_timing(scene, run.color, settings.frames))
    return row


def _gpu_timing(scene, interp_color, frames: int) -> dict:
    from smcheck.compare import compare_images
    from smcheck.gpu.render import render_scene

    rendered = render_scene(scene, time_frames=frames)
    agreement = compare_images(rendered.color, interp_color, channels=3, worst=0)
    return {"gpu_ms": rendered.wall_ms, "gpu_query_ms": rendered.gpu_ms, "gpu_psnr_db": agreement.psnr_db}


def gpu_renderer() -> str | None:
    """GL_RENDERER of the headless context, or None when there is no GL stack."""
    try:
        from smcheck.gpu.render import gl_context

        return gl_context().renderer
    except SmcheckError:
        return None


# ---------------------------------------------------------------- the whole run
def run_bench(settings: Settings, progress: Callable[[str], None] | None = None) -> dict:
    """Every surface's reference and every technique's sweep; the report as a JSON-able dict."""
    renderer = gpu_renderer() if settings.gpu else None
    report = {"machine": machine_info(renderer), "settings": _settings_json(settings), "references": {}, "rows": []}
    for surface, configs in bench_plan(settings):
        base = shipped_scene(surface.scene, settings.resolution)
        if progress:
            progress(f"{surface.name}: reference ({settings.reference_steps} steps, fp64)")
        references = {rule: run_reference(base, surface, settings.reference_steps, rule)
                      for rule in dict.fromkeys(c.lod_rule for c in configs)}
        report["references"][surface.name] = _reference_json(surface, references)
        for config in configs:
            if progress:
                progress(f"{surface.name}: {config.technique} {config.knob}")
            row = measure(config, base, references[config.lod_rule], settings, renderer is not None)
            row["lod_rule"] = config.lod_rule
            row["surface"] = surface.name
            if row["gpu_ms"]:
                row["interp_gpu_ratio"] = row["interp_s"] * 1e3 / row["gpu_ms"]
            report["rows"].append(row)
    report["winners"] = winners(report["rows"])
    return report


def _reference_json(surface: Surface, references: dict) -> dict:
    """What the report says about a surface's references; with both LOD rules, how far apart
    they are in colour (what the LOD rule alone costs)."""
    first = next(iter(references.values()))
    out = {"scene": surface.scene, "steps": first.steps, "binary_steps": 16, "texels": first.texels,
           "seconds": {rule: ref.seconds for rule, ref in references.items()}}
    if len(references) == 2:
        from smcheck.compare import compare_images

        apart = compare_images(references["explicit"].color, references["implicit"].color, channels=3, worst=0)
        out["lod_rules_rmse"], out["lod_rules_psnr_db"] = apart.rmse, apart.psnr_db
    return out


def bench_plan(settings: Settings) -> list[tuple[Surface, list[Config]]]:
    """Each chosen surface with the configurations of its chosen techniques, in run order."""
    plan = []
    for name in settings.surfaces:
        surface = SURFACES[name]
        techniques = [t for t in surface.techniques if settings.techniques is None or t in settings.techniques]
        plan.append((surface, [c for t in techniques for c in technique_configs(t, settings.quick)]))
    return plan


def plan_size(settings: Settings) -> int:
    """Steps the progress bar counts: one reference per surface plus one per configuration."""
    return sum(1 + len(configs) for _, configs in bench_plan(settings))


def machine_info(renderer: str | None) -> dict:
    import os

    return {"python": platform.python_version(), "machine": platform.machine(), "cpus": os.cpu_count(),
            "renderer": renderer, "date": time.strftime("%Y-%m-%d")}


def _settings_json(settings: Settings) -> dict:
    return {"resolution": settings.resolution, "frames": settings.frames, "reference_steps": settings.reference_steps,
            "surfaces": list(settings.surfaces), "quick": settings.quick, "gpu": settings.gpu}


# ---------------------------------------------------------------- analysis
def pareto_front(points: Sequence[tuple[float, float]]) -> list[int]:
    """Indices of the points no other point beats in both coordinates (lower is better),
    ordered by the first coordinate."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


RANKINGS = ("rmse", "hit_mean_texels")  # colour error as seen; geometric error, blind to the LOD choice


def winners(rows: list[dict]) -> dict:
    """Per surface and ranking metric: the best setting within each slot budget (among settings
    that fit their profile) and within each GPU-time budget (multiples of the cheapest time)."""
    out: dict[str, dict] = {}
    for surface in dict.fromkeys(r["surface"] for r in rows):
        mine = [r for r in rows if r["surface"] == surface]
        timed = [r for r in mine if r["gpu_ms"]]
        cheapest = min((r["gpu_ms"] for r in timed), default=None)
        out[surface] = {}
        for metric in RANKINGS:
            by_slots = [{"budget": b, **_best([r for r in mine if r["fits"] and r["slots"] <= b], metric)}
                        for b in SLOT_BUDGETS]
            by_time = [{"budget": round(cheapest * f, 2), "factor": f,
                        **_best([r for r in timed if r["gpu_ms"] <= cheapest * f], metric)}
                       for f in TIME_BUDGET_FACTORS] if timed else []
            out[surface][metric] = {"slots": by_slots, "time": by_time}
    return out


def _best(rows: list[dict], metric: str) -> dict:
    if not rows:
        return {"technique": None}
    best = min(rows, key=lambda r: r[metric])
    return {key: best[key] for key in ("technique", "knob", "slots", "gpu_ms", "rmse", "psnr_db", "hit_mean_texels",
                                       "missed_share")}


# ---------------------------------------------------------------- output
COLUMNS = (  # (heading, row key, format)
    ("surface", "surface", "{}"), ("technique", "technique", "{}"), ("knob", "knob", "{}"), ("slots", "slots", "{}"),
    ("fits", "fits", "{}"), ("exec mean", "executed_mean", "{:.0f}"), ("exec max", "executed_max", "{:.0f}"),
    ("tex mean", "texture_reads_mean", "{:.1f}"), ("GPU ms", "gpu_ms", "{:.2f}"), ("interp s", "interp_s", "{:.3f}"),
    ("interp/GPU", "interp_gpu_ratio", "{:.0f}x"), ("RMSE", "rmse", "{:.4f}"), ("PSNR dB", "psnr_db", "{:.1f}"),
    ("hit mean tx", "hit_mean_texels", "{:.2f}"), ("hit max tx", "hit_max_texels", "{:.1f}"),
    ("missed %", "missed_share", "{:.2%}"),
)


def _cell(row: dict, key: str, fmt: str) -> str:
    value = row.get(key)
    if value is None:
        return "-"
    if key == "fits":
        return "yes" if value else "no"
    if key == "missed_share":
        return f"{100 * value:.2f}"
    if isinstance(value, float) and math.isinf(value):
        return "inf"
    return fmt.format(value)


def table_rows(report: dict) -> tuple[list[str], list[list[str]]]:
    headings = [c[0] for c in COLUMNS]
    return headings, [[_cell(r, key, fmt) for _, key, fmt in COLUMNS] for r in report["rows"]]


def render_table(report: dict, use_rich: bool | None = None) -> str:
    """The results table: rich when installed (and wanted), plain aligned text otherwise."""
    headings, rows = table_rows(report)
    if use_rich is not False:
        try:
            from rich.console import Console
            from rich.table import Table
        except ImportError:
            pass
        else:
            table = Table(*headings, title="smcheck bench: cost against error (reference: dense fp64 march)")
            for row in rows:
                table.add_row(*row)
            console = Console(width=240)
            with console.capture() as captured:
                console.print(table)
            return captured.get()
    widths = [max(len(h), *(len(r[i]) for r in rows)) if rows else len(h) for i, h in enumerate(headings)]
    lines = ["  ".join(h.ljust(w) for h, w in zip(headings, widths))]
    lines += ["  ".join(c.rjust(w) if i > 2 else c.ljust(w) for i, (c, w) in enumerate(zip(row, widths))) for row in rows]
    return "\n".join(lines) + "\n"


def render_markdown(report: dict) -> str:
    """The report as Markdown tables (results, interpreter against GPU, winners by budget)."""
    headings, rows = table_rows(report)
    out = [_md_table(headings, rows), ""]
    out += ["Interpreter time against GPU time, the shipped settings:", ""]
    shipped = [r for r in report["rows"] if r["shipped"] and r["gpu_ms"]]
    out.append(_md_table(["surface", "technique", "knob", "interp s", "GPU ms", "interp/GPU"],
                         [[r["surface"], r["technique"], r["knob"], f"{r['interp_s']:.3f}", f"{r['gpu_ms']:.2f}",
                           f"{r['interp_gpu_ratio']:.0f}x"] for r in shipped]))
    titles = {"rmse": "colour RMSE", "hit_mean_texels": "mean hit error"}
    headings = ["technique", "knob", "slots", "RMSE", "PSNR dB", "hit mean tx", "missed %"]
    for surface, rankings in report["winners"].items():
        for metric, found in rankings.items():
            out += ["", f"Best {titles[metric]} within a budget, {surface}:", ""]
            out.append(_md_table(["slots ≤", *headings], [[str(w["budget"]), *_winner_cells(w)] for w in found["slots"]]))
            if found["time"]:
                out += [""]
                out.append(_md_table(["GPU ms ≤", *headings],
                                     [[f"{w['budget']:.2f} ({w['factor']}x)", *_winner_cells(w)] for w in found["time"]]))
    return "\n".join(out) + "\n"


def _winner_cells(w: dict) -> list[str]:
    if w["technique"] is None:
        return ["(nothing fits)"] + ["-"] * 6
    return [w["technique"], w["knob"], str(w["slots"]), f"{w['rmse']:.4f}", f"{w['psnr_db']:.1f}",
            f"{w['hit_mean_texels']:.2f}", f"{100 * w['missed_share']:.2f}"]


def _md_table(headings: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(headings) + " |", "|" + "---|" * len(headings)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def to_json(report: dict) -> str:
    """JSON text; infinities (identical images) and NaN become null."""
    from smcheck.output import finite_or_null

    return json.dumps(finite_or_null(report), indent=2)


# ---------------------------------------------------------------- plots
def write_plots(report: dict, folder: Path) -> list[Path]:
    """error_vs_time.png (RMSE against GPU ms, each technique's Pareto front) and
    error_vs_slots.png (RMSE against static slots, with the ps_2_0 / ps_3_0 limits)."""
    from smcheck.tools.plotting import pyplot

    plt = pyplot()

    folder.mkdir(parents=True, exist_ok=True)
    surfaces = list(dict.fromkeys(r["surface"] for r in report["rows"]))
    techniques = list(dict.fromkeys(r["technique"] for r in report["rows"]))
    colours = {t: plt.get_cmap("tab10")(i % 10) for i, t in enumerate(techniques)}
    written = []
    for name, key, label in (("error_vs_time.png", "gpu_ms", "GPU wall time per frame, ms (llvmpipe)"),
                             ("error_vs_slots.png", "slots", "static instruction slots")):
        rows = [r for r in report["rows"] if r.get(key)]
        if not rows:
            continue
        fig, axes = plt.subplots(1, len(surfaces), figsize=(4.2 * len(surfaces), 3.6), squeeze=False)
        for ax, surface in zip(axes[0], surfaces):
            _plot_surface(ax, [r for r in rows if r["surface"] == surface], key, colours)
            ax.set_title(surface, fontsize=10)
            ax.set_xlabel(label, fontsize=8)
            if key == "slots":
                for limit, text in ((64, "ps_2_0 ALU"), (96, "ps_2_0 total")):
                    ax.axvline(limit, color="grey", lw=0.6, ls=":")
                    ax.text(limit, ax.get_ylim()[1], text, fontsize=6, rotation=90, va="top", ha="right", color="grey")
        axes[0][0].set_ylabel("colour RMSE vs reference", fontsize=8)
        handles = [plt.Line2D([], [], color=colours[t], marker="o", lw=1, label=t) for t in techniques]
        columns = min(len(techniques), 3 * len(surfaces))
        legend_rows = -(-len(techniques) // columns)
        fig.legend(handles=handles, loc="lower center", ncol=columns, fontsize=7, frameon=False)
        fig.tight_layout(rect=(0, 0.015 + 0.055 * legend_rows, 1, 1))
        path = folder / name
        fig.savefig(path, dpi=80)
        plt.close(fig)
        written.append(path)
    return written


def _plot_surface(ax, rows: list[dict], key: str, colours: dict) -> None:
    """Every point (hollow), each technique's Pareto front joined (filled); log-log axes."""
    for technique in dict.fromkeys(r["technique"] for r in rows):
        mine = [r for r in rows if r["technique"] == technique]
        points = [(r[key], max(r["rmse"], 1e-5)) for r in mine]
        front = pareto_front(points)
        colour = colours[technique]
        ax.scatter(*zip(*points), s=14, facecolors="none", edgecolors=[colour], lw=0.8)
        ax.plot(*zip(*[points[i] for i in front]), color=colour, marker="o", ms=3, lw=1)
        for r, (x, y) in zip(mine, points):
            if r["shipped"]:
                ax.annotate(r["knob"] if r["knob"] != "-" else "", (x, y), fontsize=5, xytext=(2, 2), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.tick_params(labelsize=7)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)


# ---------------------------------------------------------------- command line
def add_arguments(parser: argparse.ArgumentParser) -> None:
    """The ``smcheck bench`` options (cli.py adds them to its sub-parser)."""
    parser.add_argument("--surface", action="append", choices=sorted(SURFACES), dest="surfaces",
                        help="surface to bench (repeatable; default: all)")
    parser.add_argument("--technique", action="append", dest="techniques",
                        choices=sorted({t for s in SURFACES.values() for t in s.techniques}),
                        help="technique to bench (repeatable; default: all of each surface)")
    parser.add_argument("--resolution", type=int, default=None, help="image width = height (default 256; --quick 32)")
    parser.add_argument("--frames", type=int, default=None, help="timed GPU frames per setting, median (default 10)")
    parser.add_argument("--reference-steps", type=int, default=None,
                        help="linear steps of the reference march, a multiple of 64 (default 1024)")
    parser.add_argument("--quick", action="store_true", help="smoke test: 32x32, bricks only, two settings per knob")
    parser.add_argument("--no-gpu", action="store_true", help="skip the GPU timing (interpreter only)")
    parser.add_argument("--json", metavar="FILE", help="write the full report as JSON")
    parser.add_argument("--markdown", metavar="FILE", help="write the tables as Markdown")
    parser.add_argument("--plots", metavar="DIR", help="write error_vs_time.png and error_vs_slots.png")
    parser.add_argument("--plain", action="store_true", help="plain text table and progress, even if rich is installed")


def settings_from_args(args: argparse.Namespace) -> Settings:
    quick = bool(args.quick)
    steps = args.reference_steps if args.reference_steps is not None else (256 if quick else 1024)
    if steps < 1 or (steps > REFERENCE_INNER and steps % REFERENCE_INNER):
        raise SmcheckError.at(None, f"--reference-steps {steps}: use a multiple of {REFERENCE_INNER} (at most 255 x 64)", "E-usage")
    if steps // REFERENCE_INNER > 255:
        raise SmcheckError.at(None, f"--reference-steps {steps}: at most {255 * REFERENCE_INNER}", "E-usage")
    resolution = args.resolution if args.resolution is not None else (32 if quick else 256)
    if resolution < 2 or resolution > 4096:
        raise SmcheckError.at(None, f"--resolution {resolution}: use 2 to 4096", "E-usage")
    frames = args.frames if args.frames is not None else (2 if quick else 10)
    if frames < 1:
        raise SmcheckError.at(None, f"--frames {frames}: use at least 1", "E-usage")
    surfaces = tuple(args.surfaces or (("bricks",) if quick else SURFACES))
    return Settings(resolution=resolution, frames=frames, reference_steps=steps, surfaces=surfaces,
                    techniques=tuple(args.techniques) if args.techniques else None, gpu=not args.no_gpu, quick=quick)


def main_bench(args: argparse.Namespace) -> int:
    """``smcheck bench``: run, print the table, write JSON / Markdown / plots. Returns the exit code."""
    settings = settings_from_args(args)
    report = _run_with_progress(settings, use_rich=not args.plain)
    print(render_table(report, use_rich=False if args.plain else None), end="")
    for surface, ref in report["references"].items():
        seconds = ", ".join(f"{rule} LOD {s:.2f} s" for rule, s in ref["seconds"].items())
        print(f"reference {surface}: {ref['steps']} + 16 binary steps, fp64 interpreter: {seconds}")
    from smcheck.output import replace_files, text_writer  # temp file + rename: a failed write keeps the old file

    if args.json:
        replace_files([(Path(args.json), text_writer(to_json(report) + "\n"))])
    if args.markdown:
        replace_files([(Path(args.markdown), text_writer(render_markdown(report)))])
    if args.plots:
        for path in write_plots(report, Path(args.plots)):
            print(f"wrote {path}")
    problems = bench_problems(report)
    print(summary_text(report, problems), end="")
    return 1 if problems else 0


#: The interpreter must draw what the GPU draws for every setting it times (docs/benchmarks.md).
MIN_GPU_AGREEMENT_DB = 40.0


def bench_problems(report: dict) -> list[str]:
    """The bench's own criteria, one line per broken one (empty: all hold): every setting gives a
    finite error, the interpreter agrees with the GPU to MIN_GPU_AGREEMENT_DB where both ran, and
    every shipped setting fits its profile."""
    problems = []
    for row in report["rows"]:
        where = f"{row['surface']} {row['technique']} {row['knob']} ({row['shader']}, {row['profile']})"
        if row["rmse"] is None or not math.isfinite(row["rmse"]):
            problems.append(f"{where}: error against the reference is not finite")
        agreement = row.get("gpu_psnr_db")
        if agreement is not None and agreement < MIN_GPU_AGREEMENT_DB:
            problems.append(f"{where}: interpreter vs GPU {agreement:.1f} dB < {MIN_GPU_AGREEMENT_DB:g} dB")
        if row["shipped"] and not row["fits"]:
            problems.append(f"{where}: the shipped setting does not fit {row['profile']}")
    return problems


def summary_text(report: dict, problems: list[str]) -> str:
    """The closing lines: each technique's shipped setting, then the verdict."""
    lines = ["", "shipped settings (surface, technique: slots, PSNR against the reference, hit error):"]
    for row in report["rows"]:
        if row["shipped"]:
            hit = "-" if row["hit_mean_texels"] is None else f"{row['hit_mean_texels']:.2f} texels"
            psnr = "-" if row["psnr_db"] is None else f"{row['psnr_db']:.1f} dB"
            lines.append(f"  {row['surface']}, {row['technique']}: {row['slots']} slots ({row['profile']}), {psnr}, {hit}")
    lines += [f"bench: failed: {line}" for line in problems]
    settings = len(report["rows"])
    if problems:
        lines.append(f"bench: FAIL: {len(problems)} of the bench's criteria broken over {settings} settings "
                     "(docs/benchmarks.md, 'Criteria')")
    else:
        lines.append(f"bench: PASS: {settings} settings measured; every error finite, the interpreter within "
                     f"{MIN_GPU_AGREEMENT_DB:g} dB of the GPU where timed, every shipped setting fits")
    return "\n".join(lines) + "\n"


def _run_with_progress(settings: Settings, use_rich: bool) -> dict:
    total = plan_size(settings)
    if use_rich:
        try:
            from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
        except ImportError:
            use_rich = False
    if not use_rich:
        counter = iter(range(1, total + 1))
        return run_bench(settings, lambda text: print(f"[{next(counter)}/{total}] {text}", file=sys.stderr, flush=True))
    from rich.console import Console

    columns = (TextColumn("{task.description:<48}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn())
    with Progress(*columns, console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("smcheck bench", total=total)
        started = [False]

        def step(text: str) -> None:
            if started[0]:
                bar.advance(task)
            started[0] = True
            bar.update(task, description=text)

        report = run_bench(settings, step)
        bar.advance(task)
    return report
