"""Speed of the interpreter on the shipped steep-parallax scene, against its references, in one run.

Times, in the same process and run, median of ``--runs`` (>= 5):

* ``run_scene`` on ``shaders/scenes/steep_parallax.toml`` (the real compiled ps_3_0 shader) with
  the numpy backend and, if numba is installed, the numba backend (``SceneRun.seconds``: the
  interpreter alone; numba's one-off compile is reported separately);
* against the speed baseline's best hand-written numpy kernel, variant (h) (tiled, quad table,
  packed state, single thread): its recorded times in ``benchmarks/data/speed_baseline.toml``
  (the kernel is not in this repository; the file names the runs they come from);
* llvmpipe rendering the same scene (``render.render_scene(time_frames=...)``, which sets
  ``GALLIVM_PERF=no_aos_sampling``), wall time per frame with ``ctx.finish()``;
* with ``--skips``: the numpy backend with each work saving of ``interp.Skip`` switched off, on
  every shipped ps_3_0 scene (ratios off / on).

    .venv/bin/python benchmarks/bench_interp.py                 # 512 and 1024, 5 runs
    .venv/bin/python benchmarks/bench_interp.py 256 --runs 5 --skips
"""

from __future__ import annotations

import argparse
import os
import statistics
import time
import tomllib
from pathlib import Path

import numpy as np

from smcheck.backends import interp
from smcheck.scene.run import (compile_for_scene, program_inputs, run_scene, sampled_names, scene_textures,
                               uniform_registers, with_resolution)
from smcheck.scene.schema import load_scene

ROOT = Path(__file__).resolve().parent.parent
BASELINE = ROOT / "benchmarks/data/speed_baseline.toml"
SCENE = ROOT / "shaders/scenes/steep_parallax.toml"


def median_ms(fn, runs: int) -> tuple[float, float, float]:
    times = []
    for _ in range(runs):
        times.append(fn())
    return 1000 * statistics.median(times), 1000 * min(times), 1000 * max(times)


def interpreter(size: int, backend: str, runs: int) -> dict:
    scene = with_resolution(load_scene(SCENE), size)
    os.environ["SMCHECK_BACKEND"] = backend
    try:
        start = time.perf_counter()
        first = run_scene(scene)  # numba: includes the one-off compile
        first_s = time.perf_counter() - start
        med, lo, hi = median_ms(lambda: run_scene(scene).seconds, runs)
    finally:
        os.environ.pop("SMCHECK_BACKEND", None)
    return {"median": med, "min": lo, "max": hi, "first_s": first_s,
            "reads": float(np.nanmean(first.texture_reads))}


def baseline_h(size: int) -> dict | None:
    """Kernel (h)'s recorded medians at ``size``: the median of the runs, and their range."""
    recorded = tomllib.loads(BASELINE.read_text(encoding="utf-8"))["h"].get(str(size))
    if not recorded:
        return None
    return {"median": statistics.median(recorded), "min": min(recorded), "max": max(recorded)}


def llvmpipe(size: int, runs: int) -> dict | None:
    try:
        from smcheck.gpu.render import render_scene

        result = render_scene(with_resolution(load_scene(SCENE), size), time_frames=max(runs, 10))
    except Exception as error:  # no EGL here: say so, time the rest
        print(f"llvmpipe: not available ({error})")
        return None
    return {"median": result.wall_ms, "renderer": result.renderer}


def skip_table(size: int, runs: int) -> None:
    """Each work saving off, one at a time, on every shipped ps_3_0 scene (numpy backend)."""
    offs = {"uncovered": interp.Skip(uncovered=False), "compact": interp.Skip(compact=False),
            "early_exit": interp.Skip(early_exit=False)}
    print(f"\nwork savings, numpy backend, {size}^2, median of {runs} (ratio = off / on):")
    print(f"| scene | all on | {' | '.join(offs)} |")
    for path in sorted((ROOT / "shaders/scenes").glob("*.toml")):
        scene = with_resolution(load_scene(path), size)
        compiled = compile_for_scene(scene)
        if not compiled.profile.flow_control:  # the savings skip work in loops
            continue
        program = compiled.program
        from smcheck.scene.raster import rasterize

        lanes = rasterize(scene)
        args = (program, program_inputs(program, scene, lanes),
                uniform_registers(program, scene.uniforms),
                scene_textures(scene, sampled_names(program)))

        def timed(skip):
            def once():
                start = time.perf_counter()
                with np.errstate(all="ignore"):
                    interp.run(*args, covered=lanes.covered, skip=skip)
                return time.perf_counter() - start
            return median_ms(once, runs)[0]
        on = timed(interp.Skip())
        cells = [f"{timed(skip) / on:.2f}x" for skip in offs.values()]
        print(f"| {path.stem} | {on:.0f} ms | {' | '.join(cells)} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sizes", nargs="*", type=int, default=[512, 1024])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--skips", action="store_true", help="also time the work savings off")
    args = parser.parse_args()
    from smcheck.backends.interp_numba import available

    backends = ["numpy"] + (["numba"] if available() else [])
    if "numba" not in backends:
        print("numba is not installed: only the numpy backend is timed (pip install '.[fast]')")
    for size in args.sizes:
        gl = llvmpipe(size, args.runs)
        base = baseline_h(size)
        rows = {b: interpreter(size, b, args.runs) for b in backends}
        gl2 = llvmpipe(size, args.runs)  # again after the CPU work: the two should agree
        gl_ms = statistics.median([g["median"] for g in (gl, gl2) if g]) if gl else None
        print(f"\n{size}^2, median of {args.runs} (min-max), one process:")
        if gl_ms:
            print(f"  llvmpipe ({gl['renderer']}, no_aos_sampling): {gl_ms:.1f} ms "
                  f"(before {gl['median']:.1f}, after {gl2['median']:.1f})")
        if base:
            print(f"  baseline (h), hand-written numpy, recorded (not timed now): {base['median']:.0f} ms "
                  f"(runs {base['min']:.0f}-{base['max']:.0f}; {BASELINE.relative_to(ROOT)})")
        for b, r in rows.items():
            ratios = []
            if base:
                ratios.append(f"{r['median'] / base['median']:.2f}x (h) recorded")
            if gl_ms:
                ratios.append(f"{r['median'] / gl_ms:.2f}x llvmpipe")
            print(f"  interpreter {b}: {r['median']:.0f} ms ({r['min']:.0f}-{r['max']:.0f}) = "
                  f"{', '.join(ratios)}; first call {r['first_s']:.1f} s; "
                  f"texture reads/pixel {r['reads']:.1f}")
    if args.skips:
        skip_table(min(args.sizes), args.runs)


if __name__ == "__main__":
    main()
