"""Cold-start speed of ``smcheck parse`` over the valid corpus, against glslangValidator.

Both sides are measured in the same run, on the same files, as fresh processes:

- smcheck: ONE process, ``.venv/bin/smcheck parse -q --no-cache tests/corpus/valid`` (preprocess,
  parse and type-check every file), wall time of the whole process; and the same with a warm
  result cache (smcheck/cache.py, in a temporary folder filled by one run before);
- glslang: ``glslangValidator FILE`` once per file (it takes one shader per stage), wall time of
  the whole loop.

Each is repeated ``--runs`` times (default 5); the table shows median (min-max) and the ratio of
the medians.  A third row runs smcheck with an empty TMPDIR, so lark has no grammar cache on disk
and rebuilds the LALR tables (a first run on a fresh machine).

It also checks that ``smcheck parse`` loads neither numpy nor moderngl: a child process imports
``smcheck.cli``, runs ``parse`` over the corpus and lists the heavy modules in ``sys.modules``.

    .venv/bin/python benchmarks/bench_frontend.py
    .venv/bin/python benchmarks/bench_frontend.py --runs 9
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "corpus" / "valid"
SMCHECK = ROOT / ".venv" / "bin" / "smcheck"
PYTHON = ROOT / ".venv" / "bin" / "python"
SHADER_SUFFIXES = (".frag", ".fs", ".glsl")  # what `smcheck parse DIR` picks up
HEAVY_MODULES = ("numpy", "moderngl")

IMPORT_PROBE = """
import contextlib, io, sys
import smcheck.cli
with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
    status = smcheck.cli.main(["parse", "-q", sys.argv[1]])
heavy = sorted(m for m in sys.modules if m.split(".")[0] in {heavy!r})
print(status, " ".join(heavy) or "-")
"""


def corpus_files() -> list[Path]:
    return sorted(p for p in CORPUS.rglob("*") if p.suffix in SHADER_SUFFIXES and p.is_file())


def wall_time(commands: list[list[str]], env: dict | None = None) -> tuple[float, list[int]]:
    """Seconds to run ``commands`` one after another, and their exit codes."""
    start = time.perf_counter()
    codes = [subprocess.run(c, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env).returncode
             for c in commands]
    return time.perf_counter() - start, codes


def smcheck_once(env: dict | None = None) -> tuple[float, list[int]]:
    """Cold: ``--no-cache``, every shader checked again."""
    return wall_time([[str(SMCHECK), "parse", "-q", "--no-cache", str(CORPUS)]], env)


def smcheck_warm(cache: str) -> tuple[float, list[int]]:
    """With the result cache (smcheck/cache.py) in ``cache``, filled by an earlier run."""
    env = {**os.environ, "SMCHECK_CACHE_DIR": cache, "SMCHECK_NO_CACHE": "0"}
    return wall_time([[str(SMCHECK), "parse", "-q", str(CORPUS)]], env)


def smcheck_without_grammar_cache() -> tuple[float, list[int]]:
    with tempfile.TemporaryDirectory() as empty:  # lark keeps its cache in tempfile.gettempdir()
        return smcheck_once({**os.environ, "TMPDIR": empty})


def glslang_once(glslang: str, files: list[Path]) -> tuple[float, list[int]]:
    return wall_time([[glslang, str(f)] for f in files])


def measure(label: str, run, runs: int) -> dict:
    times, codes = [], []
    for _ in range(runs):
        seconds, exit_codes = run()
        times.append(seconds)
        codes = exit_codes
    return {"label": label, "times": times, "median": statistics.median(times), "codes": codes}


def heavy_imports_of_parse() -> tuple[str, str]:
    probe = IMPORT_PROBE.replace("{heavy!r}", repr(set(HEAVY_MODULES)))
    out = subprocess.run([str(PYTHON), "-c", probe, str(CORPUS)], capture_output=True, text=True, check=True)
    status, heavy = out.stdout.split(maxsplit=1)
    return status, heavy.strip()


def import_time_ms() -> float:
    """Cumulative ``-X importtime`` of ``smcheck.cli`` (microseconds in the log)."""
    out = subprocess.run([str(PYTHON), "-X", "importtime", "-c", "import smcheck.cli"],
                         capture_output=True, text=True, check=True)
    for line in out.stderr.splitlines():
        parts = [p.strip() for p in line.split("|")]
        if len(parts) == 3 and parts[2] == "smcheck.cli":
            return int(parts[1]) / 1000
    raise RuntimeError("smcheck.cli not found in -X importtime output")


def row(m: dict, files: int) -> str:
    t = m["times"]
    return (f"| {m['label']} | {1000 * m['median']:.0f} ({1000 * min(t):.0f}-{1000 * max(t):.0f}) "
            f"| {1000 * m['median'] / files:.1f} |")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="fresh processes per measurement (default 5)")
    args = parser.parse_args()

    files = corpus_files()
    glslang = shutil.which("glslangValidator")
    if not files:
        print(f"no shaders under {CORPUS}", file=sys.stderr)
        return 1

    smcheck_once()  # let lark write its grammar cache once, so "warm" rows are comparable
    results = [measure("smcheck parse -q --no-cache, 1 process", smcheck_once, args.runs)]
    if glslang:
        results.append(measure(f"glslangValidator, {len(files)} processes", lambda: glslang_once(glslang, files), args.runs))
    results.append(measure("smcheck parse -q --no-cache, no lark cache on disk", smcheck_without_grammar_cache, args.runs))
    with tempfile.TemporaryDirectory() as cache:
        smcheck_warm(cache)
        results.append(measure("smcheck parse -q, warm result cache", lambda: smcheck_warm(cache), args.runs))

    print(f"{len(files)} shaders in {CORPUS.relative_to(ROOT)}, {args.runs} runs each, wall ms median (min-max)\n")
    print("| command | total ms | ms per file |")
    print("|---|---|---|")
    for m in results:
        print(row(m, len(files)))
    smcheck_ms = results[0]["median"]
    if glslang:
        glslang_ms = results[1]["median"]
        print(f"\nratio smcheck / glslangValidator (medians): cold {smcheck_ms / glslang_ms:.2f}, "
              f"warm {results[-1]['median'] / glslang_ms:.2f}")
        rejected = sum(code != 0 for code in results[1]["codes"])
        print(f"glslangValidator rejected {rejected} of {len(files)} files")
    else:
        print("\nglslangValidator not installed (apt-get install glslang-tools): no comparison")
    print(f"smcheck exit status: {results[0]['codes'][0]} (1 = some shader has errors, e.g. an unsupported construct)")

    status, heavy = heavy_imports_of_parse()
    print(f"\nimport smcheck.cli: {import_time_ms():.0f} ms cumulative (-X importtime)")
    print(f"modules from {', '.join(HEAVY_MODULES)} loaded by `smcheck parse`: {heavy}")
    return 0 if heavy == "-" else 1


if __name__ == "__main__":
    sys.exit(main())
