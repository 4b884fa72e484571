"""Measure what skipping unneeded work saves, one saving at a time, on the shipped scenes.

Each saving is switched on and off in the same process, the two runs interleaved, and the ratio
of the medians is reported (off / on: above 1 means the saving pays).  Savings of the CPU path
(``smcheck.scene.run.SceneSkip`` and ``specialise=``) are checked to leave the image and the counters
unchanged (``same`` column; the specialised program may round differently at fp24, so that row
reports the largest colour difference instead).  The GPU rows time ``smcheck.gpu.render.render_scene``: the
first frame of the process (context, compile, upload), a steady frame (everything cached), a
frame after ``clear_cache()`` (programs and textures rebuilt), and a second scene that shares the
first one's textures.

    .venv/bin/python benchmarks/bench_skip.py                      # 256², 3 repeats, all scenes
    .venv/bin/python benchmarks/bench_skip.py --resolution 128 --repeats 1 --scene normal_map --no-gpu

Output: a Markdown table per part on stdout (docs/benchmarks.md, "Skipping what a scene
doesn't need", has the numbers of one run).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from dataclasses import replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from smcheck.scene import textures  # noqa: E402
from smcheck.scene.run import SceneSkip, run_scene, with_resolution  # noqa: E402
from smcheck.scene.schema import load_scene  # noqa: E402

SCENES = sorted((ROOT / "shaders" / "scenes").glob("*.toml"))
# Variants where a scene value switches work off (as in docs/specialisation.md): what
# specialisation and texture skipping are for.  The shipped files are not changed.
VARIANTS = [
    ("normal_map", "lightColor", (0.0, 0.0, 0.0)),
    ("steep_parallax", "bumpScale", 0.0),
    ("pom", "bumpScale", 0.0),
]
CPU_SAVINGS = ("unread_textures", "mip_levels", "lazy_levels", "uncovered", "compact", "early_exit")
TEXTURE_SAVINGS = ("unread_textures", "mip_levels", "lazy_levels")


def scene_cases(names: list[str] | None, resolution: int):
    """(label, scene) for the shipped scenes and the variants, at ``resolution``²."""
    cases = []
    for path in SCENES:
        if names and path.stem not in names:
            continue
        cases.append((path.stem, with_resolution(load_scene(path), resolution)))
    for stem, uniform, value in VARIANTS:
        if names and stem not in names:
            continue
        base = with_resolution(load_scene(ROOT / "shaders" / "scenes" / f"{stem}.toml"), resolution)
        shown = value if not isinstance(value, tuple) else list(value)
        cases.append((f"{stem}, {uniform} = {shown}", replace(base, uniforms={**base.uniforms, uniform: value})))
    return cases


def stage_seconds(run, stages: tuple[str, ...]) -> float:
    return sum(run.timings[s] for s in stages)


def compare(scene, on: dict, off: dict, stages: tuple[str, ...], repeats: int, cold: bool):
    """Median seconds of ``stages`` with the saving on and off, and the two runs' results."""
    times = {"on": [], "off": []}
    runs = {}
    for _ in range(repeats):
        for side, kwargs in (("on", on), ("off", off)):
            if cold:
                textures.clear_caches()
            run = run_scene(scene, **kwargs)
            times[side].append(stage_seconds(run, stages))
            runs[side] = run
    return statistics.median(times["on"]), statistics.median(times["off"]), runs["on"], runs["off"]


def same_result(a, b) -> bool:
    return (np.array_equal(a.color, b.color, equal_nan=True) and np.array_equal(a.executed, b.executed, equal_nan=True)
            and np.array_equal(a.texture_reads, b.texture_reads, equal_nan=True))


def cpu_rows(cases, repeats: int):
    """One row per (scene, saving): ms on, ms off, ratio, and whether the result is the same."""
    rows = []
    for label, scene in cases:
        run_scene(scene)  # warm the caches and imports once
        on_ms, off_ms, on, off = compare(scene, {"specialise": True}, {"specialise": False}, ("interpret",), repeats, False)
        diff = float(np.nanmax(np.abs(on.color - off.color))) if on.covered.any() else 0.0
        detail = f"max diff {diff:.2g}; samplers {len(on.textures_built)} vs {len(off.textures_built)}"
        rows.append((label, "specialise (interpret)", on_ms, off_ms, detail))
        for saving in CPU_SAVINGS:
            stages = ("textures", "interpret") if saving in TEXTURE_SAVINGS else \
                ("raster", "interpret") if saving == "uncovered" else ("interpret",)
            cold = saving in TEXTURE_SAVINGS
            # lazy_levels is off by default: its "on" side is the opt-in
            on_skip = replace(SceneSkip(), lazy_levels=True) if saving == "lazy_levels" else SceneSkip()
            off_skip = replace(on_skip, **{saving: False})
            # texture savings are measured on the specialised program: what it no longer reads
            base = {"specialise": saving == "unread_textures"}
            on_ms, off_ms, on, off = compare(scene, {**base, "skip": on_skip}, {**base, "skip": off_skip}, stages, repeats, cold)
            detail = "same" if same_result(on, off) else "DIFFERENT"
            if saving in TEXTURE_SAVINGS:
                detail += (f"; samplers {len(on.textures_built)} vs {len(off.textures_built)}, "
                           f"levels built {sum(on.textures_built.values())} vs {sum(off.textures_built.values())}")
            if saving == "uncovered":
                detail += f"; lanes {on.lanes_run} vs {off.lanes_run}"
            rows.append((label, f"{saving} ({'+'.join(stages)}{', cold' if cold else ''})", on_ms, off_ms, detail))
        print(f"  measured {label}", file=sys.stderr)
    return rows


def gpu_rows(cases, repeats: int):
    """First frame, steady frame, rebuilt frame, and a scene sharing the previous textures."""
    from smcheck.gpu.render import gl_context, render_scene

    rows = []
    previous = None
    for label, scene in cases:
        first_label = "first of the process (context)" if previous is None else "first of this scene"
        before = dict(gl_context().stats) if previous is not None else dict.fromkeys(("texture_hits",), 0)
        start = time.perf_counter()
        render_scene(scene)
        first = (time.perf_counter() - start) * 1e3
        gl = gl_context()
        hits = gl.stats["texture_hits"] - before["texture_hits"]
        steady, rebuilt = [], []
        for _ in range(repeats):
            start = time.perf_counter()
            render_scene(scene)
            steady.append((time.perf_counter() - start) * 1e3)
            gl.clear_cache()
            start = time.perf_counter()
            render_scene(scene)
            rebuilt.append((time.perf_counter() - start) * 1e3)
        rows.append((label, first_label, first, hits, statistics.median(steady), statistics.median(rebuilt)))
        previous = label
    return rows


def markdown_cpu(rows) -> str:
    lines = ["| scene | saving (stages timed) | on ms | off ms | off/on | result |", "|---|---|---|---|---|---|"]
    for label, saving, on_s, off_s, detail in rows:
        ratio = off_s / on_s if on_s > 0 else float("nan")
        lines.append(f"| {label} | {saving} | {on_s * 1e3:.1f} | {off_s * 1e3:.1f} | {ratio:.2f}x | {detail} |")
    return "\n".join(lines)


def markdown_gpu(rows) -> str:
    lines = ["| scene | first frame | first ms | texture cache hits | steady ms | rebuilt ms | rebuilt/steady | first/steady |",
             "|---|---|---|---|---|---|---|---|"]
    for label, kind, first, hits, steady, rebuilt in rows:
        lines.append(f"| {label} | {kind} | {first:.1f} | {hits} | {steady:.1f} | {rebuilt:.1f} | "
                     f"{rebuilt / steady:.2f}x | {first / steady:.2f}x |")
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--resolution", type=int, default=256)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--scene", action="append", help="scene file stem (repeatable); default all")
    parser.add_argument("--no-gpu", action="store_true")
    parser.add_argument("--no-cpu", action="store_true")
    args = parser.parse_args(argv)
    cases = scene_cases(args.scene, args.resolution)
    print(f"# bench_skip: {args.resolution}x{args.resolution}, {args.repeats} repeats (median)\n")
    if not args.no_cpu:
        print(markdown_cpu(cpu_rows(cases, args.repeats)), "\n", flush=True)
    if not args.no_gpu:
        shipped = [c for c in cases if "=" not in c[0]]
        print(markdown_gpu(gpu_rows(shipped, args.repeats)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
