"""Regenerate tests/golden/fallback/: every shipped ps30 shader's derived fallback and Microsoft's verdicts.

For each ``shaders/ps30/*.frag`` and each profile in ``--profile`` (default ps_2_0) this runs
``smcheck.fallback.derive_fallback`` with Microsoft's compiler (``../shared/reference/refcompile.sh``
relative to the repository root, or ``$REFCOMPILE``) as the second opinion on the GLSL, so the
recorded trip counts are the largest that both smcheck's budget and Microsoft's compiler accept.
It writes

  tests/golden/fallback/<name>.<profile>.frag   the fallback's GLSL 1.20
  tests/golden/fallback/<name>.<profile>.asm    smcheck's D3D9 assembly of it
  tests/golden/fallback/verdicts.json           per shader/profile: the trips, smcheck's counts,
                                                Microsoft's verdict on the GLSL and on the assembly

CI has no Wine: tests/test_fallback.py reads these files (and re-derives each text from the
recorded trips).  About 1-2 minutes per profile on 2 cores.

  python benchmarks/fallback_reference.py
  python benchmarks/fallback_reference.py --profile ps_2_0 --profile ps_2_a
"""

from __future__ import annotations

import argparse
import hashlib
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "fallback"
sys.path.insert(0, str(ROOT))

from smcheck.fallback import derive_fallback, shipped_scene_of, to_json  # noqa: E402


def _collect_module():
    spec = importlib.util.spec_from_file_location("refcompile_collect", ROOT / "benchmarks" / "refcompile_collect.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


COLLECT = _collect_module()


def reference(refcompile: str, text: str, suffix: str, profile: str) -> dict:
    """Microsoft's verdict on one text (GLSL through glslang/spirv-cross, or assembly)."""
    with tempfile.TemporaryDirectory() as scratch:
        path = Path(scratch) / f"fallback{suffix}"
        path.write_text(text, encoding="utf-8")
        result = subprocess.run([refcompile, str(path), profile], capture_output=True, text=True,
                                timeout=300, check=False, cwd=ROOT)
    return COLLECT.compact(COLLECT.summarise(result.stdout + result.stderr, result.returncode))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--profile", action="append", help="ps_2_0, ps_2_a, ps_2_b (repeatable; default ps_2_0)")
    args = parser.parse_args()
    refcompile = os.environ.get("REFCOMPILE", str((ROOT / "../shared/reference/refcompile.sh").resolve()))
    GOLDEN.mkdir(parents=True, exist_ok=True)
    verdicts_path = GOLDEN / "verdicts.json"
    verdicts = json.loads(verdicts_path.read_text()) if verdicts_path.exists() else {}
    os.chdir(ROOT)
    for profile in args.profile or ["ps_2_0"]:
        for shader in sorted(Path("shaders/ps30").glob("*.frag")):
            def accepted(text: str, profile=profile) -> bool:
                return reference(refcompile, text, ".frag", profile)["compiled"]

            fallback = derive_fallback(shader, profile, scene=shipped_scene_of(shader), confirm=accepted)
            stem = f"{shader.stem}.{profile}"
            (GOLDEN / f"{stem}.frag").write_text(fallback.text, encoding="utf-8")
            asm = fallback.asm() + "\n"
            (GOLDEN / f"{stem}.asm").write_text(asm, encoding="utf-8")
            verdicts[stem] = {
                "source_sha256": hashlib.sha256(shader.read_bytes()).hexdigest(),
                "smcheck": to_json(fallback, str(shader)),
                "microsoft_glsl": reference(refcompile, fallback.text, ".frag", profile),
                "microsoft_asm": reference(refcompile, asm, ".asm", profile),
            }
            print(stem, [k.value for k in fallback.knobs], verdicts[stem]["microsoft_glsl"].get("compiled"),
                  verdicts[stem]["microsoft_asm"].get("compiled"), flush=True)
    verdicts_path.write_text(json.dumps(verdicts, indent=1, sort_keys=True) + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
