"""Cross-check of the shader corpus and the shipped shaders against Khronos' glslangValidator.

glslangValidator is the reference front end for GLSL: what it accepts is valid GLSL for the
stated ``#version``, what it rejects is not.  So this test keeps the corpus honest: every file
in ``tests/corpus/valid`` and every shipped shader must be accepted, every file in
``tests/corpus/invalid`` must be rejected, unless it carries a ``// glslang: skip <reason>``
line (glslangValidator is more lenient than the spec in a few places, see docs/corpus.md).

Invocation: ``glslangValidator -S frag FILE`` with no ``-V``/``-G``.  Without a SPIR-V target
glslangValidator runs its OpenGL GLSL semantic check, which accepts ``#version 100`` (ES) and
every desktop version from 110 on; ``-V``/``-G`` would reject ES 1.00 ("ES shaders for SPIR-V
require version 310") and loose uniforms, neither of which is an error in this corpus.
``-S frag`` names the stage explicitly instead of relying on the file extension.

glslangValidator comes from Debian's ``glslang-tools`` package.  When it is missing the test
fails (it is not skipped): CI installs it, and a silent skip would hide a broken corpus.
"""

from __future__ import annotations

import re
import shutil
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
VALID = sorted((ROOT / "tests" / "corpus" / "valid").glob("*.frag"))
INVALID = sorted((ROOT / "tests" / "corpus" / "invalid").glob("*.frag"))
SHIPPED = sorted((ROOT / "shaders").glob("ps*/*.frag"))

EXPECTED_ERROR = re.compile(r"^// E: (\d+):(\d+) (\S.*)$", re.M)
GLSLANG_SKIP = re.compile(r"^// glslang: skip (\S.*)$", re.M)


def glslang() -> str:
    path = shutil.which("glslangValidator")
    if path is None:
        pytest.fail("glslangValidator not found: run `apt-get install glslang-tools` "
                    "(Debian/Ubuntu; CI installs it)")
    return path


def run_glslang(shader: Path) -> subprocess.CompletedProcess[str]:
    return subprocess.run([glslang(), "-S", "frag", str(shader)],
                          capture_output=True, text=True, timeout=60)


def rel(path: Path) -> str:
    return str(path.relative_to(ROOT))


def test_corpus_is_large_enough():
    assert len(VALID) >= 34 and len(INVALID) >= 34 and len(SHIPPED) >= 10


@pytest.mark.parametrize("shader", VALID + SHIPPED, ids=rel)
def test_glslang_accepts(shader: Path):
    result = run_glslang(shader)
    assert result.returncode == 0, f"{rel(shader)} rejected:\n{result.stdout}{result.stderr}"


@pytest.mark.parametrize("shader", INVALID, ids=rel)
def test_glslang_rejects(shader: Path):
    skip = GLSLANG_SKIP.search(shader.read_text())
    if skip:
        pytest.skip(f"glslang disagrees with the spec here: {skip.group(1)}")
    result = run_glslang(shader)
    assert result.returncode != 0, f"{rel(shader)} was accepted, expected an error"
    assert "ERROR" in result.stdout + result.stderr


@pytest.mark.parametrize("shader", INVALID, ids=rel)
def test_invalid_annotation_points_at_a_token(shader: Path):
    """Exactly one `// E: LINE:COL message` line; LINE:COL is the start of a token, or, for a
    missing token ("expected ';'"), the place right after the previous one, as clang reports it."""
    text = shader.read_text()
    annotations = EXPECTED_ERROR.findall(text)
    assert len(annotations) == 1, f"{rel(shader)}: want one '// E: LINE:COL message' line"
    line, col, message = int(annotations[0][0]), int(annotations[0][1]), annotations[0][2]
    lines = text.splitlines()
    assert 1 <= line <= len(lines), f"{rel(shader)}: line {line} out of range"
    source_line = lines[line - 1]
    if message.strip().startswith("expected") and col == len(source_line.rstrip()) + 1:
        return  # the caret stands where the missing token goes
    assert 1 <= col <= len(source_line), f"{rel(shader)}: column {col} out of range"
    assert not source_line[col - 1].isspace(), f"{rel(shader)}:{line}:{col} is whitespace"
    before = source_line[col - 2] if col > 1 else " "
    assert not (before.isalnum() or before == "_") or not source_line[col - 1].isalnum(), \
        f"{rel(shader)}:{line}:{col} is inside a word, not at a token start"
    assert not source_line.lstrip().startswith("//"), f"{rel(shader)}:{line} is a comment"
    assert message.strip()


def test_time_glslang_over_valid_corpus():
    """For the record (docs/corpus.md): one glslangValidator process per valid corpus file."""
    glslang()
    start = time.perf_counter()
    failures = [rel(s) for s in VALID if run_glslang(s).returncode != 0]
    elapsed = time.perf_counter() - start
    print(f"\nglslangValidator -S frag over {len(VALID)} valid corpus files: "
          f"{elapsed:.3f} s total, {1000 * elapsed / len(VALID):.1f} ms per file")
    assert not failures


# --------------------------------------------------------------------------------------------
# Reference-compiler golden data (tests/golden/refcompile, made by benchmarks/refcompile_collect.py
# with Microsoft's d3dcompiler_47 under Wine; these tests only read the committed files).

GOLDEN = ROOT / "tests" / "golden" / "refcompile"
PS20_LIMITS = {"alu": 64, "tex": 32, "total": 96}


def golden_shaders() -> dict:
    import json
    return json.loads((GOLDEN / "refcompile.json").read_text())["shaders"]


@pytest.mark.parametrize("shader", SHIPPED + VALID, ids=rel)
def test_golden_is_current(shader: Path):
    import hashlib
    entry = golden_shaders().get(rel(shader))
    assert entry is not None, f"{rel(shader)} has no golden: run benchmarks/refcompile_collect.py"
    assert entry["source_sha256"] == hashlib.sha256(shader.read_bytes()).hexdigest(), \
        f"{rel(shader)} changed since its golden was made: run benchmarks/refcompile_collect.py"
    for profile in ("ps_2_0", "ps_3_0"):
        assert (GOLDEN / "listings" / f"{entry['name']}.{profile}.txt").is_file()


@pytest.mark.parametrize("shader", [s for s in SHIPPED if s.parent.name == "ps20"], ids=rel)
def test_shipped_ps20_fits_ps_2_0_per_reference(shader: Path):
    ps20 = golden_shaders()[rel(shader)]["profiles"]["ps_2_0"]
    assert ps20["compiled"], ps20.get("reason")
    over = {k: ps20[k] for k, limit in PS20_LIMITS.items() if ps20[k] > limit}
    assert not over, f"{rel(shader)} over the ps_2_0 limits: {over}"
    assert ps20["temps"] <= 12


@pytest.mark.parametrize("shader", [s for s in SHIPPED if s.parent.name == "ps30"], ids=rel)
def test_shipped_ps30_needs_ps_3_0_per_reference(shader: Path):
    profiles = golden_shaders()[rel(shader)]["profiles"]
    assert profiles["ps_3_0"]["compiled"], profiles["ps_3_0"].get("reason")
    assert not profiles["ps_2_0"]["compiled"], f"{rel(shader)} would fit ps_2_0; ship it in ps20/"


@pytest.mark.parametrize("shader", SHIPPED, ids=rel)
def test_shipped_header_names_its_profile(shader: Path):
    expected = "ps_2_0" if shader.parent.name == "ps20" else "ps_3_0"
    assert shader.read_text().splitlines()[0] == f"// smcheck: profile={expected}"
