"""smcheck's budget against Microsoft's compiler on one golden set: front-end rejections, verdicts, slot totals.

Reads the reference-compiler goldens in tests/golden/refcompile/ (written by
benchmarks/refcompile_collect.py) for one ``--set`` and runs the command-line tool on every shader of
it, once per profile::

    smcheck budget FILE... --profile ps_2_0 --format json      (and ps_3_0)

then prints

  1. the shaders the smcheck front end rejects (an error diagnostic that is neither a budget
     violation, E-budget-*, nor one of the refusals smcheck models on fxc's, X####), grouped by their first error message with names and numbers blanked out,
     with one example shader and the raw message per group;
  2. per profile, the verdict agreement with Microsoft's compiler (smcheck "fits" against
     d3dcompiler_47 "compiled"), over the shaders both tools have a verdict on: the toolchain's
     own failures (glslang / spirv-cross, ``refused_by`` "GLSL-to-HLSL toolchain") and the front-end
     rejections are left out and counted separately;
  3. per profile, the distribution of total-slot differences smcheck - Microsoft over the shaders
     Microsoft compiled and smcheck counted: ps_2_0 against the validator's exact ``total``,
     ps_3_0 against the disassembler comment line's ``approx_total``; median and 95th percentile
     of |delta| (and of |delta| / Microsoft), the signed median, and the worst N with both numbers.

  python benchmarks/accuracy_report.py --set realworld --jobs 2
  python benchmarks/accuracy_report.py --set own --worst 5
  python benchmarks/accuracy_report.py --set generated --json /tmp/rows.json

``--json OUT`` saves one row per shader and profile (smcheck's counts and errors next to the golden
numbers); ``--from-json OUT`` renders the report from such a file again without running smcheck.

Sets: ``own`` is refcompile.json, any other NAME is NAME.json in tests/golden/refcompile/. A key
that is a path relative to the repository root is that file; a key "SEED:VERSION" (the generated
set) is regenerated with smcheck.tools.shadergen. Nothing is written unless --json is given.
A shader whose smcheck run breaks or exceeds --timeout is listed as a front-end rejection with code
E-crash and the reason.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "refcompile"
PROFILES = ("ps_2_0", "ps_3_0")
#: which reference number a profile's total is compared with (see the module docstring)
REF_TOTAL = {"ps_2_0": "total", "ps_3_0": "approx_total"}


def golden_path(name: str) -> Path:
    return GOLDEN / ("refcompile.json" if name == "own" else f"{name}.json")


def available_sets() -> list[str]:
    names = sorted(p.stem for p in GOLDEN.glob("*.json") if not p.stem.endswith(".partial"))
    return ["own" if n == "refcompile" else n for n in names]


def default_smcheck() -> str:
    venv = ROOT / ".venv" / "bin" / "smcheck"
    if venv.exists():
        return str(venv)
    found = shutil.which("smcheck")
    return found or str(venv)


@dataclass
class Shader:
    key: str
    name: str
    path: Path
    ref: dict                                   # profile -> golden entry
    result: dict = field(default_factory=dict)  # profile -> smcheck JSON result (or a failure stub)


def load_shaders(set_name: str, scratch: Path, only: list[str] | None) -> list[Shader]:
    document = json.loads(golden_path(set_name).read_text())
    entries = document["shaders"]
    generated = []
    shaders = []
    for key, entry in entries.items():
        if only is not None and key not in only and not any(Path(f).resolve() == (ROOT / key).resolve() for f in only):
            continue
        name = entry.get("name") or key.removeprefix("tests/calibration/realworld/")
        if re.fullmatch(r"\d+:\w+", key):
            generated.append((key, name, entry))
            continue
        shaders.append(Shader(key, name, ROOT / key, entry["profiles"]))
    if generated:
        sys.path.insert(0, str(ROOT))
        # the generated set's programs are not stored
        from smcheck.tools import shadergen

        for key, name, entry in generated:
            seed, version = key.split(":")
            path = scratch / f"gen_{seed}_{version}.frag"
            path.write_text(shadergen.generate(int(seed), version))
            shaders.append(Shader(key, f"gen_{seed}_{version}", path, entry["profiles"]))
    return shaders


def run_smcheck(smcheck: str, paths: list[Path], profile: str, timeout: int) -> dict[Path, dict]:
    """One `smcheck budget --format json` call; a batch that breaks is retried one file at a time."""
    argv = [smcheck, "budget", *map(str, paths), "--profile", profile, "--format", "json"]
    try:
        run = subprocess.run(argv, capture_output=True, text=True, cwd=ROOT, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:   # a batch gets the same time; its files are then retried one by one
        run, message = None, f"smcheck timed out after {timeout} s"
    if run is not None:
        try:
            results = json.loads(run.stdout)["results"]
            if len(results) == len(paths):
                return dict(zip(paths, results))
            message = f"smcheck returned {len(results)} results for {len(paths)} files"
        except (ValueError, KeyError, TypeError):
            last = (run.stderr or "").strip().splitlines()[-1:]
            message = f"smcheck exit {run.returncode} without a JSON result" + (f": {last[0]}" if last else "")
    if len(paths) > 1:
        out: dict[Path, dict] = {}
        for p in paths:
            out.update(run_smcheck(smcheck, [p], profile, timeout))
        return out
    return {paths[0]: {"fits": False, "counts": None,
                       "diagnostics": [{"severity": "error", "code": "E-crash", "message": message}]}}


def run_all(smcheck: str, shaders: list[Shader], jobs: int, batch: int, timeout: int) -> None:
    by_path = {s.path: s for s in shaders}
    tasks = []
    for profile in PROFILES:
        paths = [s.path for s in shaders]
        for i in range(0, len(paths), batch):
            tasks.append((paths[i:i + batch], profile))
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(run_smcheck, smcheck, paths, profile, timeout): profile for paths, profile in tasks}
        for future in concurrent.futures.as_completed(futures):
            profile = futures[future]
            for path, result in future.result().items():
                by_path[path].result[profile] = result


# ---------------------------------------------------------------- classification

def errors(result: dict) -> list[dict]:
    return [d for d in result.get("diagnostics", []) if d.get("severity") == "error"]


def is_verdict(diagnostic: dict) -> bool:
    """A profile verdict: a budget violation (E-budget-*) or a refusal smcheck models on fxc's (X####)."""
    code = diagnostic.get("code") or ""
    return code.startswith("E-budget") or re.fullmatch(r"X\d{4}", code) is not None


def frontend_error(result: dict) -> dict | None:
    """The first error that is not a profile verdict: smcheck did not read (or could not lower) the shader."""
    for d in errors(result):
        if not is_verdict(d):
            return d
    return None


def blank(message: str) -> str:
    """A message with its shader-specific parts blanked, so that one cause makes one group."""
    message = re.sub(r"'[^']*'", "'…'", message)
    message = re.sub(r"\"[^\"]*\"", "\"…\"", message)
    message = re.sub(r"\b\d+(\.\d+)?\b", "N", message)
    return message


def cell(text: str) -> str:
    """Text for a markdown table cell."""
    return text.replace("|", "\\|").replace("\n", " ")


def ref_compiled(ref: dict) -> bool:
    return bool(ref.get("compiled"))


def toolchain_failed(ref: dict) -> bool:
    return not ref.get("compiled") and ref.get("refused_by") == "GLSL-to-HLSL toolchain"


def percentile(values: list[float], q: float) -> float:
    """Nearest-rank percentile (q in 0..100) of a non-empty list."""
    ordered = sorted(values)
    rank = max(1, -(-len(ordered) * q // 100))
    return ordered[int(rank) - 1]


# ---------------------------------------------------------------- report

def report(shaders: list[Shader], set_name: str, worst: int) -> tuple[str, list[dict]]:
    lines = [f"# smcheck against Microsoft d3dcompiler_47: set '{set_name}', {len(shaders)} shaders", ""]
    rows = []

    # 1. front-end rejections: a shader counts once, by its first front-end error (ps_2_0 run first)
    groups: dict[tuple[str, str], list[tuple[Shader, dict]]] = {}
    rejected = set()
    for s in shaders:
        for profile in PROFILES:
            d = frontend_error(s.result.get(profile, {}))
            if d:
                rejected.add(s.key)
                groups.setdefault((d.get("code") or "?", blank(d.get("message", ""))), []).append((s, d))
                break
    lines.append(f"## Front end: {len(rejected)} of {len(shaders)} shaders rejected (not counted)")
    lines.append("")
    if groups:
        lines.append("| shaders | code | first error (names, numbers blanked) | the blanked parts (shaders) | example |")
        lines.append("|---:|---|---|---|---|")
        for (code, msg), members in sorted(groups.items(), key=lambda kv: (-len(kv[1]), kv[0])):
            example, d = members[0]
            where = f"{example.name}:{d.get('line', '?')}"
            variants: dict[str, int] = {}
            for _, m in members:
                parts = ", ".join(re.findall(r"'([^']*)'", m.get("message", ""))) or "-"
                variants[parts] = variants.get(parts, 0) + 1
            shown = "; ".join(f"{v} ({n})" for v, n in sorted(variants.items(), key=lambda kv: (-kv[1], kv[0])))
            lines.append(f"| {len(members)} | {code} | {cell(msg)} | {cell(shown)} | {where} |")
        lines.append("")

    # 2. verdicts
    lines.append("## Verdicts (smcheck fits / Microsoft compiled)")
    lines.append("")
    lines.append("| profile | both fit | both refuse | smcheck fits, MS refuses | smcheck refuses, MS compiles | agreement | "
                 "left out: toolchain failed | left out: front end |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|")
    disagreements = []
    for profile in PROFILES:
        tally = {"ff": 0, "rr": 0, "fr": 0, "rf": 0}
        tool, front = 0, 0
        for s in shaders:
            ref, res = s.ref.get(profile, {}), s.result.get(profile, {})
            if toolchain_failed(ref):
                tool += 1
                continue
            if frontend_error(res):
                front += 1
                continue
            fits, compiled = bool(res.get("fits")), ref_compiled(ref)
            k = ("f" if fits else "r") + ("f" if compiled else "r")
            tally[k] += 1
            if fits != compiled:
                why_ms = ",".join(ref.get("error_codes") or []) or "compiled"
                why_sm = ",".join(sorted({d.get("code", "?") for d in errors(res)})) or "fits"
                disagreements.append((profile, s, why_sm, why_ms))
        n = sum(tally.values())
        agree = f"{100 * (tally['ff'] + tally['rr']) / n:.1f} % of {n}" if n else "-"
        lines.append(f"| {profile} | {tally['ff']} | {tally['rr']} | {tally['fr']} | {tally['rf']} | {agree} | {tool} | {front} |")
    lines.append("")
    if disagreements:
        lines.append("Disagreements:")
        lines.append("")
        lines.append("| profile | shader | smcheck | Microsoft |")
        lines.append("|---|---|---|---|")
        for profile, s, why_sm, why_ms in disagreements:
            total = (s.result[profile].get("counts") or {}).get("total")
            ref_total = s.ref[profile].get(REF_TOTAL[profile])
            lines.append(f"| {profile} | {s.name} | {why_sm} ({total} slots) | {why_ms}"
                         + (f" ({ref_total} slots)" if ref_total is not None else "") + " |")
        lines.append("")

    # 3. total-slot differences
    lines.append("## Total slots, smcheck - Microsoft (ps_2_0: validator `total`; ps_3_0: comment line `approx_total`)")
    lines.append("")
    lines.append("| profile | shaders | median abs | 95th pct abs | signed median | median abs % | 95th pct abs % | exact | within 10 % |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|")
    worst_tables = []
    for profile in PROFILES:
        pairs = []
        for s in shaders:
            ref, res = s.ref.get(profile, {}), s.result.get(profile, {})
            counts = res.get("counts")
            ref_total = ref.get(REF_TOTAL[profile])
            row = {"key": s.key, "name": s.name, "profile": profile, "smcheck_fits": res.get("fits"),
                   "smcheck_total": counts.get("total") if counts else None, "smcheck_counts": counts,
                   "smcheck_errors": [{k: d.get(k) for k in ("code", "line", "column", "message")} for d in errors(res)],
                   "ms_compiled": ref.get("compiled"), "ms_total": ref_total, "ms_error_codes": ref.get("error_codes") or [],
                   "frontend_error": (frontend_error(res) or {}).get("message")}
            rows.append(row)
            uncounted = frontend_error(res) or any(not (d.get("code") or "").startswith("E-budget") for d in errors(res))
            if not ref_compiled(ref) or ref_total is None or counts is None or uncounted:
                continue   # no pair: Microsoft refused, or smcheck stopped before counting (front end, X####)
            pairs.append((s, counts["total"], ref_total))
        if not pairs:
            lines.append(f"| {profile} | 0 | - | - | - | - | - | - | - |")
            continue
        deltas = [m - r for _, m, r in pairs]
        absd = [abs(d) for d in deltas]
        rel = [abs(m - r) / r for _, m, r in pairs if r]
        exact = sum(1 for d in deltas if d == 0)
        within = sum(1 for _, m, r in pairs if r and abs(m - r) <= 0.1 * r)
        lines.append(f"| {profile} | {len(pairs)} | {statistics.median(absd):g} | {percentile(absd, 95):g} | "
                     f"{statistics.median(deltas):+g} | {100 * statistics.median(rel):.1f} % | {100 * percentile(rel, 95):.1f} % | "
                     f"{exact} | {within} |")
        ranked = sorted(pairs, key=lambda p: (-abs(p[1] - p[2]), p[0].key))[:worst]
        table = [f"Worst {len(ranked)} for {profile}:", "", "| shader | smcheck | Microsoft | delta | % |", "|---|---:|---:|---:|---:|"]
        for s, m, r in ranked:
            table.append(f"| {s.name} | {m} | {r} | {m - r:+d} | {100 * (m - r) / r:+.0f} % |" if r else
                         f"| {s.name} | {m} | {r} | {m - r:+d} | - |")
        worst_tables.append("\n".join(table))
    lines.append("")
    for t in worst_tables:
        lines.append(t)
        lines.append("")
    return "\n".join(lines), rows


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--set", dest="set_name", default="realworld",
                        help=f"golden set (default realworld; here: {', '.join(available_sets())})")
    parser.add_argument("--smcheck", default=default_smcheck(), help="the smcheck executable (default: .venv/bin/smcheck)")
    parser.add_argument("--jobs", "-j", type=int, default=os.cpu_count() or 1, help="smcheck processes at once")
    parser.add_argument("--batch", type=int, default=8, help="shaders per smcheck call (default 8)")
    parser.add_argument("--timeout", type=int, default=300, help="seconds allowed per shader (default 300)")
    parser.add_argument("--worst", type=int, default=10, help="rows in the worst-differences tables (default 10)")
    parser.add_argument("--files", nargs="+", metavar="KEY", help="only these golden keys (or paths)")
    parser.add_argument("--json", type=Path, metavar="OUT", help="also write one row per shader and profile")
    parser.add_argument("--from-json", type=Path, metavar="ROWS",
                        help="run no smcheck: report from the rows an earlier --json wrote (with the set's current goldens)")
    args = parser.parse_args()
    if not golden_path(args.set_name).exists():
        sys.exit(f"{golden_path(args.set_name)}: no such golden set (have: {', '.join(available_sets())})")
    with tempfile.TemporaryDirectory() as scratch:
        shaders = load_shaders(args.set_name, Path(scratch), args.files)
        missing = [s.key for s in shaders if not s.path.exists()]
        if missing and not args.from_json:
            sys.exit("golden entries without a shader file: " + ", ".join(missing[:5]) + (" ..." if len(missing) > 5 else ""))
        if args.from_json:
            saved = {(r["key"], r["profile"]): r for r in json.loads(args.from_json.read_text())}
            shaders = [s for s in shaders if all((s.key, p) in saved for p in PROFILES)]
            for s in shaders:
                for p in PROFILES:
                    r = saved[(s.key, p)]
                    s.result[p] = {"fits": r["smcheck_fits"], "counts": r["smcheck_counts"],
                                   "diagnostics": [dict(d, severity="error") for d in r["smcheck_errors"]]}
        else:
            run_all(args.smcheck, shaders, max(1, args.jobs), max(1, args.batch), args.timeout)
        text, rows = report(shaders, args.set_name, args.worst)
    print(text)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
