"""Regenerate the reference-compiler golden data in tests/golden/refcompile/.

Runs the project's reference compiler (Microsoft d3dcompiler_47 under Wine, driven by
``../shared/reference/refcompile.sh`` relative to the repository root; see its
reference-compiler.md) for ps_2_0 and ps_3_0 on one named set of shaders:

  own        every shipped shader and every valid/unsupported corpus shader (the default), writes
               tests/golden/refcompile/listings/<name>.<profile>.txt   the full output, temp paths normalised
               tests/golden/refcompile/refcompile.json                  the numbers, one entry per shader/profile
  realworld  every tests/calibration/realworld/**/*.frag, writes tests/golden/refcompile/realworld.json
             (compact entries keyed by the path relative to the repository root; no listings)
  generated  programs of the random generator smcheck/tools/shadergen.py, keyed "<seed>:<version>"
             (the text is regenerated from the seed, never stored), writes
             tests/golden/refcompile/generated.json (compact, no listings); every program is also run
             through glslangValidator and the entry records whether it was accepted

CI never runs this (it needs Wine and a Windows DLL); tests read the committed files.

  python benchmarks/refcompile_collect.py                          # own set (about 1.5 s per shader)
  python benchmarks/refcompile_collect.py --from-listings          # own set: rebuild the JSON from saved listings
  python benchmarks/refcompile_collect.py --set realworld --jobs 2 # every realworld shader, 2 in parallel
  python benchmarks/refcompile_collect.py --set realworld --files tests/calibration/realworld/x/a.frag
  python benchmarks/refcompile_collect.py --set generated --jobs 2 --seeds 0:1000
  python benchmarks/refcompile_collect.py --set generated --files 17:120 18:100
  REFCOMPILE=/path/to/refcompile.sh python benchmarks/refcompile_collect.py

``--files`` restricts a run to some shaders (paths for own/realworld, "<seed>:<version>" keys for
generated) and merges their new entries into the existing JSON; without it the JSON is rewritten
from scratch (entries of deleted shaders disappear). ``--jobs N`` runs N refcompile.sh processes at
once (they share one Wine prefix; 2 suits a 2-core machine).

Example entry (ps_2_0)::

    "compiled": true, "error_codes": [], "approx_total": 15, "approx_tex": 2, "approx_alu": 13,
    "alu": 13, "tex": 2, "total": 15, "temps": 3, "float_constants": 3, "instructions": 11

A compact entry (realworld, generated) is one line per shader::

    "17:120": {"source_sha256": "...", "glslang": true, "profiles": {"ps_2_0": {...}, "ps_3_0": {...}}}

with the same per-profile numbers; a refused profile has "compiled": false, its error codes, and
"refused_by" / "reason" (the first error line) instead of the numbers.
"""

from __future__ import annotations

import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "refcompile"
LISTINGS = GOLDEN / "listings"
REALWORLD = ROOT / "tests" / "calibration" / "realworld"
PROFILES = ("ps_2_0", "ps_3_0")
SETS = ("own", "realworld", "generated")
#: relative to the repository root (the REFCOMPILE environment variable overrides it)
DEFAULT_REFCOMPILE = "../shared/reference/refcompile.sh"
REFERENCE = ("Microsoft d3dcompiler_47 10.0.26100.4654 (-O1) via refcompile.sh: GLSL -> glslang -> SPIR-V "
             "-> spirv-cross HLSL SM3 -> D3DCompile; ps_2_0 alu/tex/total are the validator's exact counts, "
             "approx_* the disassembler's comment line")
#: the numbers a compact entry keeps, in this order
COMPACT_KEYS = ("compiled", "error_codes", "refused_by", "reason", "alu", "tex", "total", "approx_total",
                "approx_tex", "approx_alu", "temps", "float_constants", "instructions")
#: generated set: seeds 0..999, versions in turn (seed % 4), unless --seeds says otherwise
DEFAULT_SEEDS = "0:1000"

# "(T texture, A arithmetic)" is left out when the shader has no texture instruction
APPROX = re.compile(r"^// approximately (\d+) instruction slots? used(?: \((\d+) texture, (\d+) arithmetic\))?", re.MULTILINE)
VALIDATOR = re.compile(r"MS validator \(exact[^)]*\): alu=(\d+) tex=(\d+) total=(\d+)")
INSTRUCTIONS = re.compile(r"instructions in the listing \(not def/dcl\): (\d+)")
ERROR_CODE = re.compile(r"error (X\d{4})")
ERROR_LINE = re.compile(r"^.*(?:error X\d{4}: |ERROR: ).*$", re.MULTILINE)
SHADER_VERSION = re.compile(r"^\s*(ps_\d_\w+)\s*$", re.MULTILINE)
TEMP_PATH = re.compile(r"(?:/tmp/tmp\.\w+/|Z:\\tmp\\tmp\.\w+\\)")


# ---------------------------------------------------------------- the shader sets

class Source:
    """One shader of a set: its golden key, golden name, and where its text comes from."""

    def __init__(self, key: str, name: str, path: Path | None = None, text: str | None = None):
        self.key, self.name, self.path, self._text = key, name, path, text

    def text(self) -> str:
        return self._text if self._text is not None else self.path.read_text()

    def sha256(self) -> str:
        data = self._text.encode() if self._text is not None else self.path.read_bytes()
        return hashlib.sha256(data).hexdigest()


def shader_sources() -> list[tuple[str, Path]]:
    """(golden name, path) of the own set: shipped shaders first, then the valid corpus."""
    shipped = [(f"{p.parent.name}.{p.stem}", p) for p in sorted((ROOT / "shaders").glob("ps*/*.frag"))]
    corpus = [(f"corpus.{p.stem}", p) for p in sorted((ROOT / "tests/corpus").glob("[vu]*/*.frag"))
              if p.parent.name in ("valid", "unsupported")]
    return shipped + corpus


def realworld_sources() -> list[tuple[str, Path]]:
    """(golden name, path) of every tests/calibration/realworld/**/*.frag."""
    return [(str(p.relative_to(REALWORLD).with_suffix("")).replace(os.sep, "."), p)
            for p in sorted(REALWORLD.glob("**/*.frag"))]


def parse_seeds(spec: str) -> list[int]:
    """'0:1000' (first:count) or '3,7,11' (a list)."""
    if ":" in spec:
        first, count = spec.split(":")
        return list(range(int(first), int(first) + int(count)))
    return [int(s) for s in spec.split(",") if s.strip()]


def generated_key(seed: int, version: str) -> str:
    return f"{seed}:{version}"


def generated_sources(seeds: list[int], keys: list[str] | None = None) -> list[Source]:
    """The generator's programs: seed s gets version VERSIONS[s % len(VERSIONS)] (or explicit keys)."""
    sys.path.insert(0, str(ROOT))
    from smcheck.tools import shadergen

    pairs = ([(int(k.split(":")[0]), k.split(":")[1]) for k in keys] if keys is not None
             else [(s, shadergen.version_for_seed(s)) for s in seeds])
    return [Source(generated_key(s, v), f"gen_{s}_{v}", text=shadergen.generate(s, v)) for s, v in pairs]


def path_sources(kind: str, files: list[str] | None) -> list[Source]:
    listed = shader_sources() if kind == "own" else realworld_sources()
    if files is not None:
        wanted = {Path(f).resolve() for f in files}
        missing = wanted - {p.resolve() for _, p in listed}
        if missing:
            sys.exit(f"not in the {kind} set: {', '.join(sorted(map(str, missing)))}")
        listed = [(n, p) for n, p in listed if p.resolve() in wanted]
    return [Source(str(p.relative_to(ROOT)), n, path=p) for n, p in listed]


# ---------------------------------------------------------------- one refcompile.sh run

def source_entry(name: str, path: Path) -> dict:
    """Golden entry head; the hash lets tests notice a shader edited without regenerating."""
    return {"name": name, "source_sha256": hashlib.sha256(path.read_bytes()).hexdigest(), "profiles": {}}


def listing_body(output: str) -> list[str]:
    """The assembly lines of the Microsoft listing: from the `ps_x_y` line to the comment line."""
    start = SHADER_VERSION.search(output)
    if not start:
        return []
    body = []
    for line in output[start.end():].splitlines():
        if line.startswith("//"):
            break
        if line.strip():
            body.append(line.strip())
    return body


def distinct_registers(body: list[str], prefix: str) -> int:
    pattern = re.compile(rf"(?<![\w.]){prefix}(\d+)\b")
    return len({m.group(1) for line in body for m in pattern.finditer(line)})


def summarise(output: str, returncode: int) -> dict:
    """Numbers from one refcompile.sh run (its exit status 0 = compiled, 2 = refused)."""
    entry: dict = {"compiled": returncode == 0,
                   "error_codes": sorted(set(ERROR_CODE.findall(output)))}
    if returncode != 0:
        # 2: Microsoft's compiler refused the shader; 1: the GLSL -> HLSL route failed first
        entry["refused_by"] = "reference compiler" if returncode == 2 else "GLSL-to-HLSL toolchain"
        errors = [TEMP_PATH.sub("", line).strip() for line in ERROR_LINE.findall(output)]
        entry["reason"] = "\n".join(errors[:4]) or output.strip().splitlines()[-1]
        return entry
    approx = APPROX.search(output)
    if approx:
        total = int(approx[1])
        tex = int(approx[2]) if approx[2] else 0
        entry.update(approx_total=total, approx_tex=tex, approx_alu=int(approx[3]) if approx[3] else total)
    validator = VALIDATOR.search(output)
    if validator:
        entry.update(alu=int(validator[1]), tex=int(validator[2]), total=int(validator[3]))
    body = listing_body(output)
    entry["temps"] = distinct_registers(body, "r")
    entry["float_constants"] = distinct_registers(body, "c")
    instructions = INSTRUCTIONS.search(output)
    if instructions:
        entry["instructions"] = int(instructions[1])
    return entry


def compact(entry: dict) -> dict:
    """A summarise() entry cut down for the compact sets: only the first error line is kept."""
    out = {k: entry[k] for k in COMPACT_KEYS if k in entry}
    if "reason" in out:
        out["reason"] = out["reason"].splitlines()[0][:200]
    return out


def reference_input(path: Path, scratch: Path) -> Path:
    """The source refcompile.sh gets: the shader itself, or a copy adapted to its GLSL route.

    refcompile.sh upgrades GLSL 1.x to 4.50 assuming the shader writes gl_FragColor, so
    (a) a 1.30 shader with its own `out vec4` would get a second COLOR0 output (fxc X4504):
        it is relabelled #version 330 with layout(location = 0) on that output (same
        meaning: 1.30 is a subset of 3.30 core for these shaders);
    (b) its upgrade does not rename texture3D: done here.
    gl_FragData (MRT at 1.10) is not upgraded either; such shaders are recorded as refused
    by the toolchain.
    """
    text = path.read_text()
    adapted = text
    if re.search(r"^\s*#version\s+130\b", text, re.MULTILINE):
        adapted = re.sub(r"^(\s*)#version\s+130\b", r"\1#version 330", adapted, count=1, flags=re.MULTILINE)
        adapted = re.sub(r"^out(\s+vec4\s+\w+\s*;)", r"layout(location = 0) out\1", adapted, flags=re.MULTILINE)
    adapted = re.sub(r"\btexture3D\s*\(", "texture(", adapted)
    if adapted == text:
        return path
    copy = scratch / path.name
    copy.write_text(adapted)
    return copy


#: environment of every subprocess (see direct_python)
ENV: dict[str, str] | None = None


def direct_python(scratch: Path) -> None:
    """Put this interpreter, as `python3`, first on the subprocesses' PATH.

    refcompile.sh runs `python3 d3d9_exact.py ...` 4-6 times per run; where `python3` is a pyenv
    shim each call costs 0.1 s on an idle machine and seconds on a loaded one, more than the
    compiler itself. The helper is standard-library Python, so any Python 3 does.
    """
    global ENV
    bin_dir = scratch / "bin"
    bin_dir.mkdir(exist_ok=True)
    (bin_dir / "python3").symlink_to(os.path.realpath(sys.executable))
    ENV = {**os.environ, "PATH": f"{bin_dir}{os.pathsep}{os.environ.get('PATH', '')}"}


def run_refcompile(argv: list[str], cwd: Path, attempts: int = 3) -> subprocess.CompletedProcess:
    """One refcompile.sh run, retried when it was interrupted rather than refused.

    A refusal prints Microsoft's errors (and "COMPILE FAILED"); a run that exits 2 with neither,
    or dies of a signal, had its wine process killed from outside (e.g. `wineserver -k` by another
    user of the same Wine prefix), and says nothing about the shader.
    """
    for _ in range(attempts):
        result = subprocess.run(argv, capture_output=True, text=True, cwd=cwd, timeout=300, check=False, env=ENV)
        output = result.stdout + result.stderr
        interrupted = result.returncode < 0 or (
            result.returncode == 2 and not ERROR_CODE.search(output) and "COMPILE FAILED" not in output)
        if not interrupted:
            return result
        time.sleep(2)
    return result


def compile_one(refcompile: str, path: Path, profile: str) -> tuple[str, int]:
    with tempfile.TemporaryDirectory() as scratch:
        source = reference_input(path, Path(scratch))
        result = run_refcompile([refcompile, str(source), profile], path.parent)
    output = result.stdout + result.stderr
    if source != path:
        output = output.replace(str(source.parent) + "/", "<tmp>/")
    return TEMP_PATH.sub("<tmp>/", output), result.returncode


def compile_pair(refcompile: str, path: Path) -> dict[str, tuple[str, int]]:
    """Both profiles of one shader, the GLSL -> HLSL route taken once (compact sets only).

    The ps_2_0 run keeps its intermediate files (refcompile.sh --keep); ps_3_0 then compiles the
    kept HLSL directly, which skips the GLSL upgrade, glslang and spirv-cross (about 0.3 s a shader).
    The listing then lacks the '// GLSL -> SPIR-V' line, which the compact entries do not use.
    """
    results: dict[str, tuple[str, int]] = {}
    with tempfile.TemporaryDirectory() as scratch:
        keep = Path(scratch) / "keep"
        wine_scratch = "Z:" + str(Path(scratch).resolve()).replace("/", "\\")

        def clean(output: str) -> str:
            output = output.replace(wine_scratch + "\\keep\\", "<tmp>/").replace(wine_scratch + "\\", "<tmp>/")
            output = output.replace(str(keep) + "/", "<tmp>/").replace(scratch + "/", "<tmp>/")
            return TEMP_PATH.sub("<tmp>/", output)

        source = reference_input(path, Path(scratch))
        first = run_refcompile([refcompile, "--keep", str(keep), str(source), PROFILES[0]], path.parent)
        results[PROFILES[0]] = (clean(first.stdout + first.stderr), first.returncode)
        hlsl = keep / f"{source.stem}.hlsl"
        for profile in PROFILES[1:]:
            argv = [refcompile, str(hlsl), profile] if hlsl.exists() else [refcompile, str(source), profile]
            run = run_refcompile(argv, path.parent)
            results[profile] = (clean(run.stdout + run.stderr), run.returncode)
    return results


def glslang_accepts(path: Path) -> bool:
    """glslangValidator's verdict on the program as written (its own #version, stage from .frag)."""
    result = subprocess.run(["glslangValidator", str(path)], capture_output=True, text=True, timeout=60, check=False, env=ENV)
    return result.returncode == 0


def resolve_refcompile() -> str:
    refcompile = os.environ.get("REFCOMPILE")
    path = Path(refcompile) if refcompile else ROOT / DEFAULT_REFCOMPILE
    if not path.exists():
        sys.exit(f"{path}: not found (set REFCOMPILE)")
    return str(path.resolve())


# ---------------------------------------------------------------- running a set

def run_all(refcompile: str, sources: list[Source], jobs: int, scratch: Path, check_glslang: bool,
            on_result=None, shared_hlsl: bool = False) -> tuple[dict, dict, float]:
    """Compile every source for every profile, `jobs` at a time (shared_hlsl: see compile_pair).

    Returns ({key: {profile: (output, returncode)}}, {key: glslang verdict}, wall seconds).
    Sources without a file on disk (generated ones) are written into `scratch` first.
    """
    paths: dict[str, Path] = {}
    for i, src in enumerate(sources):
        if src.path is not None:
            paths[src.key] = src.path
        else:
            sub = scratch / f"{i:05d}"
            sub.mkdir()
            paths[src.key] = sub / f"{src.name}.frag"
            paths[src.key].write_text(src.text())
    results: dict[str, dict] = {src.key: {} for src in sources}
    glslang: dict[str, bool] = {}
    start = time.perf_counter()
    done = 0
    total = len(sources) * len(PROFILES)

    def both(src: Source) -> dict:
        if check_glslang:
            glslang[src.key] = glslang_accepts(paths[src.key])
        return compile_pair(refcompile, paths[src.key])

    def one(src: Source, profile: str) -> dict:
        if check_glslang and profile == PROFILES[0]:
            glslang[src.key] = glslang_accepts(paths[src.key])
        return {profile: compile_one(refcompile, paths[src.key], profile)}

    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        if shared_hlsl:
            futures = {pool.submit(both, src): src for src in sources}
        else:
            futures = {pool.submit(one, src, profile): src for src in sources for profile in PROFILES}
        for future in concurrent.futures.as_completed(futures):
            src = futures[future]
            pairs = future.result()
            for profile, (output, returncode) in pairs.items():
                results[src.key][profile] = (output, returncode)
                done += 1
                if on_result:
                    on_result(src, profile, output, returncode, results=results, glslang=glslang)
                print(f"[{done:5d}/{total}] {src.name:40s} {profile}: "
                      f"{'ok' if returncode == 0 else 'refused'}", flush=True)
    elapsed = time.perf_counter() - start
    print(f"refcompile.sh: {total} runs over {len(sources)} shaders in {elapsed:.1f} s with {jobs} job(s) "
          f"({elapsed / max(total, 1):.2f} s per run)", flush=True)
    return results, glslang, elapsed


def write_json(shaders: dict) -> None:
    """The own set's refcompile.json (one field per line, as it always was)."""
    document = {"generator": "benchmarks/refcompile_collect.py", "reference": REFERENCE, "shaders": shaders}
    (GOLDEN / "refcompile.json").write_text(json.dumps(document, indent=1, sort_keys=False) + "\n")


def write_compact(path: Path, head: dict, shaders: dict) -> None:
    """A compact golden: the head fields, then one line per shader."""
    lines = ["{"]
    for key, value in head.items():
        lines.append(f" {json.dumps(key)}: {json.dumps(value)},")
    lines.append(' "shaders": {')
    items = list(shaders.items())
    for i, (key, entry) in enumerate(items):
        comma = "," if i + 1 < len(items) else ""
        lines.append(f"  {json.dumps(key)}: {json.dumps(entry)}{comma}")
    lines.append(" }")
    lines.append("}")
    path.write_text("\n".join(lines) + "\n")


def collect_own(refcompile: str, jobs: int, files: list[str] | None) -> dict:
    LISTINGS.mkdir(parents=True, exist_ok=True)
    sources = path_sources("own", files)

    def save_listing(src, profile, output, returncode, **_):
        (LISTINGS / f"{src.name}.{profile}.txt").write_text(f"// exit status {returncode}\n{output}")

    with tempfile.TemporaryDirectory() as scratch:
        results, _, _ = run_all(refcompile, sources, jobs, Path(scratch), False, save_listing)
    shaders: dict = {}
    if files is not None and (GOLDEN / "refcompile.json").exists():
        shaders = json.loads((GOLDEN / "refcompile.json").read_text())["shaders"]
    for src in sources:
        entry = source_entry(src.name, src.path)
        for profile in PROFILES:
            entry["profiles"][profile] = summarise(*results[src.key][profile])
        shaders[src.key] = entry   # with --files: replaced in place, so the file keeps its order
    return shaders


def collect_compact(refcompile: str, kind: str, jobs: int, files: list[str] | None, seeds_spec: str,
                    resume: bool = False) -> None:
    target = GOLDEN / f"{kind}.json"
    partial = target.with_name(f"{kind}.partial.json")     # checkpoint while a run is under way
    previous = json.loads(target.read_text()) if target.exists() else {}
    if kind == "generated":
        seeds = parse_seeds(seeds_spec)
        sources = generated_sources(seeds, files)
    else:
        if not REALWORLD.is_dir():
            sys.exit(f"{REALWORLD}: no such folder")
        sources = path_sources(kind, files)
    if not sources:
        sys.exit(f"{kind}: no shaders")
    kept: dict = {}        # --resume: entries whose source is unchanged
    if resume:
        for document in (previous, json.loads(partial.read_text()) if partial.exists() else {}):
            kept.update(document.get("shaders", {}))
        kept = {s.key: kept[s.key] for s in sources
                if s.key in kept and kept[s.key].get("source_sha256") == s.sha256()}
        print(f"--resume: {len(kept)} of {len(sources)} shaders already collected")
    todo = [s for s in sources if s.key not in kept]
    fresh: dict = {}

    def entry_of(src: Source, results: dict, glslang: dict) -> dict:
        entry: dict = {"source_sha256": src.sha256()}
        if kind == "generated":
            entry["glslang"] = glslang[src.key]
        entry["profiles"] = {p: compact(summarise(*results[src.key][p])) for p in PROFILES}
        return entry

    def checkpoint(src, profile, output, returncode, results=None, glslang=None):
        if results is None or any(p not in results[src.key] for p in PROFILES):
            return
        fresh[src.key] = entry_of(src, results, glslang)
        if len(fresh) % 25 == 0:
            write_compact(partial, {"set": kind, "incomplete": True}, {**kept, **fresh})

    with tempfile.TemporaryDirectory() as scratch:
        results, glslang, elapsed = run_all(refcompile, todo, jobs, Path(scratch), kind == "generated",
                                            on_result=checkpoint, shared_hlsl=True)
    shaders: dict = dict(previous.get("shaders", {})) if files is not None else {}
    for src in sources:
        shaders[src.key] = kept[src.key] if src.key in kept else entry_of(src, results, glslang)
    head: dict = {"generator": "benchmarks/refcompile_collect.py", "set": kind, "reference": REFERENCE}
    if kind == "generated":
        from smcheck.tools import shadergen
        head["shadergen_version"] = shadergen.GENERATOR_VERSION
        head["seeds"] = (previous.get("seeds", seeds_spec) if files is not None else seeds_spec)
        head["seed_rule"] = "seed s is generated as version shadergen.version_for_seed(s); keys are '<seed>:<version>'"
        head["glslang_accepted"] = sum(1 for e in shaders.values() if e.get("glslang"))
    if files is None and not kept:
        head["batch"] = {"shaders": len(sources), "runs": len(sources) * len(PROFILES), "jobs": jobs,
                         "wall_s": round(elapsed, 1)}
    elif files is None:
        head["batch"] = {"shaders": len(sources), "resumed_with": len(kept), "runs": len(todo) * len(PROFILES),
                         "jobs": jobs, "wall_s": round(elapsed, 1)}
    elif "batch" in previous:
        head["batch"] = previous["batch"]
    write_compact(target, head, shaders)
    partial.unlink(missing_ok=True)
    print(f"wrote {target} ({len(shaders)} shaders)")


def summary(kind: str) -> str:
    """Markdown: per profile, how many shaders of the set's JSON compiled, and the refusals' codes."""
    path = GOLDEN / ("refcompile.json" if kind == "own" else f"{kind}.json")
    document = json.loads(path.read_text())
    shaders = document["shaders"]
    out = [f"{path.relative_to(ROOT)}: {len(shaders)} shaders"]
    if "batch" in document:
        b = document["batch"]
        out[0] += f"; collected in {b['wall_s']} s wall with {b['jobs']} job(s) ({b['runs']} refcompile.sh runs)"
    if "glslang_accepted" in document:
        out[0] += f"; glslangValidator accepted {document['glslang_accepted']}"
    out += ["", "| profile | compiled | refused | median total | 95th pct total | max total |",
            "|---|---:|---:|---:|---:|---:|"]
    codes_table = []
    for profile in PROFILES:
        entries = [e["profiles"][profile] for e in shaders.values()]
        ok = [e for e in entries if e["compiled"]]
        totals = sorted(e.get("total", e.get("approx_total", 0)) for e in ok)

        def pct(q: float, totals: list = totals) -> int:
            return totals[min(len(totals) - 1, int(q * len(totals)))] if totals else 0
        n = len(entries)
        out.append(f"| {profile} | {len(ok)} ({100 * len(ok) / n:.1f} %) | {n - len(ok)} | {pct(0.5)} | "
                   f"{pct(0.95)} | {totals[-1] if totals else 0} |")
        codes: dict[str, int] = {}
        for e in entries:
            if not e["compiled"]:
                for code in e["error_codes"] or [e.get("refused_by", "?")]:
                    codes[code] = codes.get(code, 0) + 1
        for code, count in sorted(codes.items(), key=lambda kv: (-kv[1], kv[0])):
            codes_table.append(f"| {profile} | {code} | {count} | {100 * count / n:.1f} % |")
    out += ["", "| profile | error code | shaders | % of all |", "|---|---|---:|---:|"] + codes_table
    return "\n".join(out)


def from_listings() -> dict:
    """Re-derive the numbers; source hashes stay those of the run that made the listings."""
    previous = json.loads((GOLDEN / "refcompile.json").read_text())["shaders"]
    shaders: dict = {}
    for name, path in shader_sources():
        key = str(path.relative_to(ROOT))
        entry = shaders.setdefault(key, source_entry(name, path))
        entry["source_sha256"] = previous.get(key, {}).get("source_sha256", "unknown")
        for profile in PROFILES:
            listing = LISTINGS / f"{name}.{profile}.txt"
            if not listing.exists():
                sys.exit(f"{listing}: missing; run without --from-listings")
            status, _, output = listing.read_text().partition("\n")
            entry["profiles"][profile] = summarise(output, int(status.split()[-1]))
    return shaders


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter,
                                     epilog=__doc__.split("\n\n", 1)[1])
    parser.add_argument("--set", choices=SETS, default="own", dest="kind",
                        help="which shaders (default: own)")
    parser.add_argument("--jobs", "-j", type=int, default=1, help="refcompile.sh runs at once (default 1)")
    parser.add_argument("--files", nargs="+", metavar="FILE",
                        help="only these shaders (paths; for --set generated '<seed>:<version>' keys); "
                             "their entries are merged into the existing JSON")
    parser.add_argument("--seeds", default=DEFAULT_SEEDS,
                        help=f"--set generated: FIRST:COUNT or a comma list (default {DEFAULT_SEEDS})")
    parser.add_argument("--resume", action="store_true",
                        help="realworld/generated: keep the entries (of the JSON or an interrupted run's "
                             "<set>.partial.json) whose source is unchanged; compile only the rest")
    parser.add_argument("--summary", action="store_true",
                        help="compile nothing; print the set's compiled/refused shares and error codes (markdown)")
    parser.add_argument("--from-listings", action="store_true",
                        help="own set: re-derive refcompile.json from the saved listings (no Wine needed)")
    args = parser.parse_args()
    if args.summary:
        print(summary(args.kind))
        return 0
    if args.from_listings:
        if args.kind != "own":
            sys.exit("--from-listings: only the own set keeps listings")
        write_json(from_listings())
        return 0
    refcompile = resolve_refcompile()
    with tempfile.TemporaryDirectory() as scratch:
        direct_python(Path(scratch))
        if args.kind == "own":
            write_json(collect_own(refcompile, args.jobs, args.files))
        else:
            collect_compact(refcompile, args.kind, args.jobs, args.files, args.seeds, args.resume)
    return 0


if __name__ == "__main__":
    sys.exit(main())
