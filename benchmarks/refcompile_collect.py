"""Regenerate the reference-compiler golden data in tests/golden/refcompile/.

Runs the project's reference compiler (Microsoft d3dcompiler_47 under Wine, driven by
``/work/shared/reference/refcompile.sh``; see its reference-compiler.md) on every shipped shader
and every valid corpus shader, for ps_2_0 and ps_3_0, and writes

  tests/golden/refcompile/listings/<name>.<profile>.txt   the full output, temp paths normalised
  tests/golden/refcompile/refcompile.json                  the numbers, one entry per shader/profile

CI never runs this (it needs Wine and a Windows DLL); tests read the committed files.

  python benchmarks/refcompile_collect.py                  # compile everything (about 1 s per run)
  python benchmarks/refcompile_collect.py --from-listings  # rebuild the JSON from saved listings only
  REFCOMPILE=/path/to/refcompile.sh python benchmarks/refcompile_collect.py

Example entry (ps_2_0)::

    "compiled": true, "error_codes": [], "approx_total": 15, "approx_tex": 2, "approx_alu": 13,
    "alu": 13, "tex": 2, "total": 15, "temps": 3, "float_constants": 3, "instructions": 11
"""

from __future__ import annotations

import argparse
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
PROFILES = ("ps_2_0", "ps_3_0")
DEFAULT_REFCOMPILE = "/work/shared/reference/refcompile.sh"

# "(T texture, A arithmetic)" is left out when the shader has no texture instruction
APPROX = re.compile(r"^// approximately (\d+) instruction slots used(?: \((\d+) texture, (\d+) arithmetic\))?", re.M)
VALIDATOR = re.compile(r"MS validator \(exact[^)]*\): alu=(\d+) tex=(\d+) total=(\d+)")
INSTRUCTIONS = re.compile(r"instructions in the listing \(not def/dcl\): (\d+)")
ERROR_CODE = re.compile(r"error (X\d{4})")
ERROR_LINE = re.compile(r"^.*(?:error X\d{4}: |ERROR: ).*$", re.M)
SHADER_VERSION = re.compile(r"^\s*(ps_\d_\w+)\s*$", re.M)
TEMP_PATH = re.compile(r"(?:/tmp/tmp\.\w+/|Z:\\tmp\\tmp\.\w+\\)")


def shader_sources() -> list[tuple[str, Path]]:
    """(golden name, path): shipped shaders first, then the valid corpus."""
    shipped = [(f"{p.parent.name}.{p.stem}", p) for p in sorted((ROOT / "shaders").glob("ps*/*.frag"))]
    corpus = [(f"corpus.{p.stem}", p) for p in sorted((ROOT / "tests/corpus").glob("[vu]*/*.frag"))
              if p.parent.name in ("valid", "unsupported")]
    return shipped + corpus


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
    if re.search(r"^\s*#version\s+130\b", text, re.M):
        adapted = re.sub(r"^(\s*)#version\s+130\b", r"\1#version 330", adapted, count=1, flags=re.M)
        adapted = re.sub(r"^out(\s+vec4\s+\w+\s*;)", r"layout(location = 0) out\1", adapted, flags=re.M)
    adapted = re.sub(r"\btexture3D\s*\(", "texture(", adapted)
    if adapted == text:
        return path
    copy = scratch / path.name
    copy.write_text(adapted)
    return copy


def compile_one(refcompile: str, path: Path, profile: str) -> tuple[str, int]:
    with tempfile.TemporaryDirectory() as scratch:
        source = reference_input(path, Path(scratch))
        result = subprocess.run([refcompile, str(source), profile], capture_output=True, text=True,
                                cwd=path.parent, timeout=300)
    output = result.stdout + result.stderr
    if source != path:
        output = output.replace(str(source.parent) + "/", "<tmp>/")
    return TEMP_PATH.sub("<tmp>/", output), result.returncode


def write_json(shaders: dict) -> None:
    document = {
        "generator": "benchmarks/refcompile_collect.py",
        "reference": "Microsoft d3dcompiler_47 10.0.26100.4654 (-O1) via refcompile.sh: GLSL -> glslang "
                     "-> SPIR-V -> spirv-cross HLSL SM3 -> D3DCompile; ps_2_0 alu/tex/total are the "
                     "validator's exact counts, approx_* the disassembler's comment line",
        "shaders": shaders,
    }
    (GOLDEN / "refcompile.json").write_text(json.dumps(document, indent=1, sort_keys=False) + "\n")


def collect(refcompile: str) -> dict:
    LISTINGS.mkdir(parents=True, exist_ok=True)
    shaders: dict = {}
    start = time.perf_counter()
    runs = 0
    for name, path in shader_sources():
        entry = shaders.setdefault(str(path.relative_to(ROOT)), source_entry(name, path))
        for profile in PROFILES:
            output, returncode = compile_one(refcompile, path, profile)
            runs += 1
            (LISTINGS / f"{name}.{profile}.txt").write_text(f"// exit status {returncode}\n{output}")
            entry["profiles"][profile] = summarise(output, returncode)
            print(f"{name:40s} {profile}: {'ok' if returncode == 0 else 'refused'}", flush=True)
    elapsed = time.perf_counter() - start
    print(f"refcompile.sh: {runs} runs over {len(shaders)} shaders in {elapsed:.1f} s "
          f"({elapsed / runs:.2f} s per run)")
    return shaders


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
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--from-listings", action="store_true",
                        help="re-derive refcompile.json from the saved listings (no Wine needed)")
    args = parser.parse_args()
    if args.from_listings:
        shaders = from_listings()
    else:
        refcompile = os.environ.get("REFCOMPILE", DEFAULT_REFCOMPILE)
        if not Path(refcompile).exists():
            sys.exit(f"{refcompile}: not found (set REFCOMPILE)")
        shaders = collect(refcompile)
    write_json(shaders)
    return 0


if __name__ == "__main__":
    sys.exit(main())
