"""Whole-process ``smcheck run`` with the numpy backend against the numba backend, first and repeated.

Rows (``smcheck run SCENE``, one process each; median wall and CPU seconds of ``--runs``
repetitions that interleave the rows, ratios to numpy):

- numpy (the default backend);
- numba, repeated: the kernel module and numba's machine code are in the cache folder (a
  temporary one, filled by the first run below);
- numba, first run of the program: an empty cache folder, so numba compiles (once, not repeated:
  it takes tens of seconds).

    .venv/bin/python benchmarks/bench_numba_cache.py
    .venv/bin/python benchmarks/bench_numba_cache.py shaders/scenes/pom.toml --runs 5
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_budget import timed  # noqa: E402
from bench_frontend import SMCHECK  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", nargs="?", default=str(ROOT / "shaders/scenes/steep_parallax.toml"))
    parser.add_argument("--runs", type=int, default=3)
    args = parser.parse_args()
    command = [[str(SMCHECK), "run", args.scene]]
    with tempfile.TemporaryDirectory() as cache:
        numba = {**os.environ, "SMCHECK_BACKEND": "numba", "SMCHECK_CACHE_DIR": cache, "SMCHECK_NO_CACHE": "0"}
        rows = {"numpy": {**os.environ, "SMCHECK_BACKEND": "numpy"}, "numba, repeated (kernel cached)": numba}
        first = {"numba, first run (compiles)": [timed(command, numba)]}
        times: dict[str, list[tuple[float, float]]] = {label: [] for label in rows}
        for _ in range(args.runs):
            for label, env in rows.items():
                times[label].append(timed(command, env))
    times.update(first)
    base = [statistics.median(t[i] for t in times["numpy"]) for i in (0, 1)]
    print(f"smcheck run {Path(args.scene).name}, {args.runs} interleaved runs, medians\n")
    print("| backend | wall s | CPU s | wall / numpy | CPU / numpy |")
    print("|---|---|---|---|---|")
    for label, ts in times.items():
        wall, cpu = (statistics.median(t[i] for t in ts) for i in (0, 1))
        print(f"| {label} | {wall:.2f} | {cpu:.2f} | {wall / base[0]:.2f} | {cpu / base[1]:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
