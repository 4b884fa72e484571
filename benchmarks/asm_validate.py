"""Emit D3D9 assembly for every shader smcheck compiles and let Microsoft's validator count it.

For each hand-built program of tests/test_emit_asm.py, each shipped shader (shaders/ps20 for all
four profiles, shaders/ps30 for ps_3_0) and each corpus shader (tests/corpus/valid, all profiles):
compile, :func:`smcheck.d3d9.emit_asm.emit_asm`, run the listing through the reference compiler's
``refcompile.sh`` (D3DAssemble + the validator probe) and tabulate whether it
assembles and Microsoft's counts of OUR asm against smcheck's counts of the same IR.  ps_2_x
entries use the validator's exact counts, ps_3_0 the disassembler comment line (the only Microsoft
number there), as docs/cost-model.md explains.

    .venv/bin/python benchmarks/asm_validate.py            # table + tests/golden/asm/validated.json
    .venv/bin/python benchmarks/asm_validate.py --keep DIR # also keep the listings and reports
    .venv/bin/python benchmarks/asm_validate.py --changed  # Wine only for listings that changed

Needs Wine and the reference compiler: ``../shared/reference/refcompile.sh`` relative to the
repository root, or the script the ``REFCOMPILE`` environment variable names (``refcompile.sh
--install`` once, as root; docs/references.md says what it is).  CI has neither: it checks the
recorded JSON instead (tests/test_emit_asm.py).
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
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

from smcheck.ir import nodes as ir  # noqa: E402
from smcheck.d3d9.cost import count, fits  # noqa: E402
from smcheck.diagnostics import SmcheckError  # noqa: E402
from smcheck.d3d9.emit_asm import emit_asm, legalisation_slots, listing_slots, listing_temps  # noqa: E402

REFCOMPILE = Path(os.environ.get("REFCOMPILE") or ROOT / "../shared/reference/refcompile.sh")
OUTPUT = ROOT / "tests" / "golden" / "asm" / "validated.json"
PROFILES = ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")
VALIDATOR = re.compile(r"MS validator \(exact[^)]*\): alu=(\d+) tex=(\d+) total=(\d+)")
COMMENT = re.compile(r"MS disassembler comment: approximately (\d+) instruction slots? used(?: \((\d+) texture, (\d+) arithmetic\))?")


def digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def jobs():
    """(id, source, shader, profile, build) for everything to validate."""
    from test_emit_asm import HAND_BUILT

    for name, (build, profiles) in HAND_BUILT.items():
        for profile in profiles:
            yield f"hand:{name}.{profile}", "hand-built", name, profile, build
    shipped = [(p, PROFILES) for p in sorted((ROOT / "shaders/ps20").glob("*.frag"))]
    shipped += [(p, ("ps_3_0",)) for p in sorted((ROOT / "shaders/ps30").glob("*.frag"))]
    corpus = [(p, PROFILES) for p in sorted((ROOT / "tests/corpus/valid").glob("*.frag"))]
    for source, group in (("shipped", shipped), ("corpus", corpus)):
        for path, profiles in group:
            for profile in profiles:
                rel = str(path.relative_to(ROOT))
                yield f"{rel}.{profile}", source, rel, profile, (lambda p=path, prof=profile: compile_shader(p, prof))


def compile_shader(path: Path, profile: str) -> ir.Program:
    from smcheck.pipeline import compile_program
    from smcheck.frontend.load import load_shader

    return compile_program(load_shader(path), profile)


def microsoft_counts(asm: str, profile: str, keep: Path | None, name: str) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / (re.sub(r"[^A-Za-z0-9_.-]", "_", name) + ".asm")
        path.write_text(asm)
        run = subprocess.run(["bash", str(REFCOMPILE), str(path), profile], capture_output=True, text=True, timeout=120)
    report = run.stdout + run.stderr
    if keep:
        (keep / (path.stem + ".txt")).write_text(report)
    if run.returncode != 0:
        errors = [ln.split(": ", 1)[-1] for ln in report.splitlines() if "error X" in ln]
        return {"assembles": False, "error": (errors or [report.strip().splitlines()[-1]])[0][:300]}
    found = VALIDATOR.search(report)
    if found and profile != "ps_3_0":
        alu, tex, total = map(int, found.groups())
        return {"assembles": True, "alu": alu, "tex": tex, "total": total, "count": "validator"}
    found = COMMENT.search(report)
    total = int(found.group(1))
    tex, alu = (int(found.group(2)), int(found.group(3))) if found.group(2) else (0, total)
    return {"assembles": True, "alu": alu, "tex": tex, "total": total, "count": "comment"}


def validate(job, keep: Path | None, recorded: dict | None = None) -> dict | None:
    """One listing's entry; ``recorded`` (id -> entry of validated.json) is reused where the IR and
    the listing are byte for byte the ones it records, as Microsoft's verdict on them is the same."""
    ident, source, shader, profile, build = job
    try:
        program = build()
    except SmcheckError:
        return None  # does not compile for this profile: nothing to emit
    entry = {"id": ident, "source": source, "shader": shader, "profile": profile}
    try:
        asm = emit_asm(program, profile)
    except SmcheckError as exc:
        return {**entry, "assembles": False, "emitted": False, "error": str(exc.diagnostics[0].message)}
    except Exception as exc:  # an emitter bug: record it and go on with the other shaders
        return {**entry, "assembles": False, "emitted": False, "error": f"emit_asm crashed: {exc!r}"}
    if keep:
        (keep / (re.sub(r"[^A-Za-z0-9_.-]", "_", ident) + ".asm")).write_text(asm)
    old = (recorded or {}).get(ident)
    if old and old.get("asm_sha256") == digest(asm) and old.get("ir_sha256") == digest(ir.format_program(program, stable=True)):
        return old
    c = count(program, profile)
    ms = microsoft_counts(asm, profile, keep, ident)
    entry.update({
        "emitted": True,
        "assembles": ms.pop("assembles"),
        "fits": not fits(c, profile),
        "smcheck": {"alu": c.arithmetic, "tex": c.texture, "total": c.total, "temps": c.temps},
        "legalisation_slots": legalisation_slots(asm),
        "listing": dict(zip(("alu", "tex"), listing_slots(asm, profile))),
        "listing_temps": listing_temps(asm),
        "ir_sha256": digest(ir.format_program(program, stable=True)),
        "asm_sha256": digest(asm),
    })
    if entry["assembles"]:
        entry["microsoft"] = ms
    else:
        entry["error"] = ms["error"]
    return entry


def table(entries: list[dict]) -> str:
    rows = ["| listing | assembles | Microsoft alu/tex/total | smcheck alu/tex/total | legalisation | r# listing / smcheck |",
            "|---|---|---|---|---|---|"]
    for e in entries:
        ours = e.get("smcheck")
        ms = e.get("microsoft")
        rows.append("| {} | {} | {} | {} | {} | {} |".format(
            e["id"], "yes" if e["assembles"] else f"no: {e.get('error', '')[:70]}",
            f"{ms['alu']}/{ms['tex']}/{ms['total']} ({ms['count']})" if ms else "-",
            f"{ours['alu']}/{ours['tex']}/{ours['total']}" if ours else "-",
            e.get("legalisation_slots", "-"),
            f"{e['listing_temps']} / {ours['temps']}" if ours else "-"))
    return "\n".join(rows)


def summary(entries: list[dict]) -> str:
    emitted = [e for e in entries if e.get("emitted")]
    ok = [e for e in emitted if e["assembles"]]
    exact = [e for e in ok if e["microsoft"]["alu"] == e["smcheck"]["alu"] and e["microsoft"]["tex"] == e["smcheck"]["tex"]]
    explained = [e for e in ok if e["microsoft"]["alu"] == e["smcheck"]["alu"] + e["legalisation_slots"]
                 and e["microsoft"]["tex"] == e["smcheck"]["tex"]]
    refused_fitting = [e for e in emitted if not e["assembles"] and e["fits"]]
    priced = [e for e in ok if (e["microsoft"]["alu"], e["microsoft"]["tex"]) == (e["listing"]["alu"], e["listing"]["tex"])]
    return (f"{len(entries)} programs, {len(emitted)} emitted, {len(ok)} assembled, {len(priced)} priced by costs.toml "
            f"exactly as Microsoft counts them; Microsoft's count equals smcheck's "
            f"in {len(exact)}, equals smcheck's + legalisation in {len(explained)}; refused although smcheck says it "
            f"fits: {len(refused_fitting)}")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", type=Path, help="directory for the listings and refcompile reports")
    parser.add_argument("--only", help="substring of the ids to run")
    parser.add_argument("--no-write", action="store_true", help="do not rewrite validated.json")
    parser.add_argument("--changed", action="store_true",
                        help="keep the recorded entries whose IR and listing are unchanged (Wine for the others only)")
    args = parser.parse_args()
    if not REFCOMPILE.exists():
        print(f"{REFCOMPILE} not found: the reference compiler is not installed", file=sys.stderr)
        return 1
    if args.keep:
        args.keep.mkdir(parents=True, exist_ok=True)
    entries = []
    recorded = {e["id"]: e for e in json.loads(OUTPUT.read_text())["entries"]} if args.changed and OUTPUT.exists() else None
    for job in jobs():
        if args.only and args.only not in job[0]:
            continue
        entry = validate(job, args.keep, recorded)
        if entry is not None:
            entries.append(entry)
            print(f"{entry['id']}: {'ok' if entry['assembles'] else 'REFUSED ' + entry.get('error', '')}", file=sys.stderr)
    print(table(entries))
    print()
    print(summary(entries))
    if not args.no_write and not args.only:
        OUTPUT.parent.mkdir(parents=True, exist_ok=True)
        OUTPUT.write_text(json.dumps({"reference": "Microsoft d3dcompiler_47 10.0.26100.4654 via refcompile.sh",
                                      "entries": entries}, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
