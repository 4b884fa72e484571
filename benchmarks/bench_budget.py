"""``smcheck budget`` over the valid corpus in one process, against per-file tools, same run.

Rows (wall time of the whole command or loop, median of ``--runs`` fresh runs):

- smcheck budget, ONE process, every corpus shader for ps_2_0 and again for ps_3_0;
- the same from another copy of the package (``--baseline-tree DIR``, a folder holding an
  ``smcheck/`` package, e.g. an older checkout): before/after numbers from the same run;
- glslangValidator once per file (front end only: what a CI lint would otherwise run);
- the reference compiler (``refcompile.sh FILE PROFILE``, Microsoft's d3dcompiler_47 under Wine:
  ``../shared/reference/refcompile.sh`` relative to the repository root, or ``$REFCOMPILE``) once
  per file and profile — slow, so it runs once (``--ref-runs``).

    .venv/bin/python benchmarks/bench_budget.py
    .venv/bin/python benchmarks/bench_budget.py --runs 5 --ref-runs 0    # skip the reference
    .venv/bin/python benchmarks/bench_budget.py --ref-runs 0 --baseline-tree ../old  # vs ../old/smcheck
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_frontend import CORPUS, PYTHON, SMCHECK, corpus_files, wall_time  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
REFCOMPILE = Path(os.environ.get("REFCOMPILE") or ROOT / "../shared/reference/refcompile.sh")
PROFILES = ("ps_2_0", "ps_3_0")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--ref-runs", type=int, default=1)
    parser.add_argument("--baseline-tree", type=Path, help="folder with another smcheck/ package to time too")
    args = parser.parse_args()
    files = corpus_files()
    rows: list[tuple[str, list[float]]] = []

    smcheck = [[str(SMCHECK), "budget", "--profile", p, "--format", "json", str(CORPUS)] for p in PROFILES]
    rows.append((f"smcheck budget, 1 process per profile ({len(files)} files x 2)",
                 [wall_time(smcheck)[0] for _ in range(args.runs)]))
    if args.baseline_tree:  # -P: the package comes from PYTHONPATH, not the editable install
        env = {**os.environ, "PYTHONPATH": str(args.baseline_tree.resolve())}
        baseline = [[str(PYTHON), "-P", "-m", "smcheck", *command[1:]] for command in smcheck]
        rows.append((f"  the same, from {args.baseline_tree}", [wall_time(baseline, env)[0] for _ in range(args.runs)]))
    glslang = shutil.which("glslangValidator")
    if glslang:
        loop = [[glslang, str(f)] for f in files]
        rows.append((f"glslangValidator, 1 process per file ({len(files)})", [wall_time(loop)[0] for _ in range(args.runs)]))
    if REFCOMPILE.exists() and args.ref_runs > 0:
        ref = [["bash", str(REFCOMPILE), str(f), p] for f in files for p in PROFILES]
        rows.append((f"refcompile.sh (Microsoft, Wine), per file and profile ({len(ref)})",
                     [wall_time(ref)[0] for _ in range(args.ref_runs)]))

    base = statistics.median(rows[0][1])
    print(f"{'command':70} {'median s':>9} {'min-max':>15} {'x smcheck':>10}")
    for label, times in rows:
        med = statistics.median(times)
        print(f"{label:70} {med:9.2f} {min(times):7.2f}-{max(times):<7.2f} {med / base:10.1f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
