"""Snapshot, or compare against a snapshot, the IR and budget JSON of every shader and profile.

Speed work on the middle end must not change a single instruction or count.  Run once with
``--write`` before changing anything, then without it after every change::

    .venv/bin/python benchmarks/check_compile_identical.py --write ../ir-baseline
    .venv/bin/python benchmarks/check_compile_identical.py ../ir-baseline

Covers tests/corpus/valid, tests/corpus/unsupported, shaders/ps20 and shaders/ps30, each for
ps_2_0, ps_2_a, ps_2_b and ps_3_0: ``format_ir`` text (or the error it raised) and
``report.format_json`` of ``budget.check_file``, and the ``emit_asm`` listing.  Exit status 1 lists the files that differ.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FOLDERS = ("tests/corpus/valid", "tests/corpus/unsupported", "shaders/ps20", "shaders/ps30")
PROFILES = ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")


def shader_files() -> list[Path]:
    return sorted(p for folder in FOLDERS for p in (ROOT / folder).rglob("*.frag"))


def snapshot(path: Path, profile: str) -> dict[str, str]:
    """``{'ir': text, 'budget': json}`` for one shader and profile (errors recorded as text)."""
    from smcheck.d3d9 import budget, report
    from smcheck.pipeline import format_ir
    from smcheck.diagnostics import SmcheckError

    try:
        ir_text = format_ir(path, profile)
    except SmcheckError as exc:
        ir_text = "error:\n" + "\n".join(d.message for d in exc.diagnostics) + "\n"
    rel = path.relative_to(ROOT)
    budget_json = report.format_json([budget.check_file(rel, profile)]) + "\n"
    return {"ir": ir_text, "budget": budget_json, "asm": _asm(path, profile)}


def _asm(path: Path, profile: str) -> str:
    """The D3D9 listing: it reuses regalloc's live ranges, so register speed-ups show here too."""
    from smcheck.pipeline import compile_program
    from smcheck.d3d9.emit_asm import emit_asm
    from smcheck.frontend.load import load_shader

    try:
        return emit_asm(compile_program(load_shader(path), profile), profile)
    except Exception as exc:  # noqa: BLE001 - any failure is part of the snapshot
        return f"error: {type(exc).__name__}: {exc}\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="snapshot folder")
    parser.add_argument("--write", action="store_true", help="write the snapshot instead of comparing")
    args = parser.parse_args()
    import os

    os.chdir(ROOT)  # budget JSON carries the relative file name
    differ: list[str] = []
    checked = 0
    for path in shader_files():
        for profile in PROFILES:
            for kind, text in snapshot(path, profile).items():
                name = f"{path.relative_to(ROOT).as_posix().replace('/', '__')}.{profile}.{kind}"
                target = args.folder / name
                checked += 1
                if args.write:
                    target.parent.mkdir(parents=True, exist_ok=True)
                    target.write_text(text)
                elif not target.exists() or target.read_text() != text:
                    differ.append(name)
    if args.write:
        print(f"wrote {checked} snapshots to {args.folder}")
        return 0
    for name in differ:
        print(f"DIFFERS: {name}")
    print(f"{checked - len(differ)}/{checked} identical")
    return 1 if differ else 0


if __name__ == "__main__":
    sys.exit(main())
