"""``smcheck budget`` over the valid corpus, cold and warm, against glslangValidator, same run.

Rows (whole commands or loops; the repetitions interleave the rows, so load on the machine hits
them alike; median wall and CPU seconds of ``--runs`` repetitions, and ratios to glslang):

- glslangValidator once per file (front end only: what a CI lint would otherwise run);
- smcheck budget, ONE process, every corpus shader, ``--no-cache`` (cold: compile everything);
- the same with a warm result cache (smcheck/cache.py, in a temporary folder filled once before);
- with ``--baseline-tree DIR``: the cold run from another copy of the package (a folder holding
  an ``smcheck/`` package, e.g. an older checkout);
- the reference compiler (``refcompile.sh FILE PROFILE``, Microsoft's d3dcompiler_47 under Wine:
  ``../shared/reference/refcompile.sh`` relative to the repository root, or ``$REFCOMPILE``) once
  per file and profile — slow, so it runs once (``--ref-runs``), without ratios.

CPU seconds (user + system of the children) are the steadier figure on a shared machine.

    .venv/bin/python benchmarks/bench_budget.py
    .venv/bin/python benchmarks/bench_budget.py --runs 5 --ref-runs 0    # skip the reference
    .venv/bin/python benchmarks/bench_budget.py --ref-runs 0 --baseline-tree ../old  # vs ../old/smcheck
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_frontend import CORPUS, PYTHON, SMCHECK, corpus_files, wall_time  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
REFCOMPILE = Path(os.environ.get("REFCOMPILE") or ROOT / "../shared/reference/refcompile.sh")
PROFILES = ("ps_2_0", "ps_3_0")


def timed(commands: list[list[str]], env: dict | None = None) -> tuple[float, float]:
    """(wall, CPU) seconds of running ``commands`` one after another."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    wall = wall_time(commands, env)[0]
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, (after.ru_utime + after.ru_stime) - (before.ru_utime + before.ru_stime)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--ref-runs", type=int, default=1)
    parser.add_argument("--baseline-tree", type=Path, help="folder with another smcheck/ package to time too")
    args = parser.parse_args()
    files = corpus_files()
    budget = [str(SMCHECK), "budget", "--no-config", "--format", "json", str(CORPUS)]
    with tempfile.TemporaryDirectory() as cache:
        warm_env = {**os.environ, "SMCHECK_CACHE_DIR": cache, "SMCHECK_NO_CACHE": "0"}
        rows: dict[str, tuple[list[list[str]], dict | None]] = {}
        glslang = shutil.which("glslangValidator")
        if glslang:
            rows[f"glslangValidator, 1 process per file ({len(files)})"] = ([[glslang, str(f)] for f in files], None)
        rows[f"smcheck budget --no-cache, 1 process ({len(files)} files)"] = ([[*budget, "--no-cache"]], None)
        rows["smcheck budget, warm result cache"] = ([budget], warm_env)
        if args.baseline_tree:  # -P: the package comes from PYTHONPATH, not the editable install
            env = {**os.environ, "PYTHONPATH": str(args.baseline_tree.resolve())}
            rows[f"  cold, from {args.baseline_tree}"] = ([[str(PYTHON), "-P", "-m", "smcheck", *budget[1:], "--no-cache"]], env)
        wall_time([budget], warm_env)  # fill the cache
        times: dict[str, list[tuple[float, float]]] = {label: [] for label in rows}
        for _ in range(args.runs):
            for label, (commands, env) in rows.items():
                times[label].append(timed(commands, env))
    if REFCOMPILE.exists() and args.ref_runs > 0:
        ref = [["bash", str(REFCOMPILE), str(f), p] for f in files for p in PROFILES]
        times[f"refcompile.sh (Microsoft, Wine), per file and profile ({len(ref)})"] = [
            timed(ref) for _ in range(args.ref_runs)]

    medians = {label: (statistics.median(t[0] for t in ts), statistics.median(t[1] for t in ts))
               for label, ts in times.items()}
    base = medians[next(iter(rows))] if glslang else None
    print(f"{len(files)} shaders, {args.runs} interleaved runs, medians\n")
    print("| command | wall s | CPU s | wall / glslang | CPU / glslang |")
    print("|---|---|---|---|---|")
    for label, (wall, cpu) in medians.items():
        ratio = f"{wall / base[0]:.2f} | {cpu / base[1]:.2f}" if base and not label.startswith("refcompile") else "- | -"
        print(f"| {label} | {wall:.2f} | {cpu:.2f} | {ratio} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
