"""The random shader generator (smcheck/tools/shadergen.py, docs/generator.md).

Its programs are not stored: tests/golden/refcompile/generated.json keeps Microsoft's verdicts per
"<seed>:<version>" with the sha256 of the text, and these tests make sure that text is still what
the generator writes (so the golden cannot silently go stale), that the programs are valid GLSL for
their version (glslangValidator), deterministic, and that they cover every listed construct.
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from smcheck.tools import shadergen
from smcheck.tools.shadergen import (
    CONSTRUCTS,
    VERSIONS,
    generate,
    generate_with_features,
    version_for_seed,
)

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "refcompile" / "generated.json"
GLSLANG = shutil.which("glslangValidator")
#: every construct and built-in must show up within the first COVERAGE_N programs (mixed versions)
COVERAGE_N = 150


def sha(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def test_deterministic():
    for version in VERSIONS:
        for seed in (0, 1, 17, 123456789, 2**40 + 3):
            assert generate(seed, version) == generate(seed, version)
    texts = {generate(seed, "120") for seed in range(20)}
    assert len(texts) == 20, "different seeds should give different programs"


def test_versions_and_mixed_rule():
    assert [version_for_seed(s) for s in range(8)] == list(VERSIONS) * 2
    with pytest.raises(ValueError):
        generate(0, "450")
    for seed in range(40):
        for version in VERSIONS:
            text = generate(seed, version)
            assert text.startswith(f"#version {version}\n")
            if version == "100":
                assert re.search(r"^precision (mediump|highp) float;$", text, re.MULTILINE)
            if version == "330":
                assert "gl_FragColor" not in text and "out vec4 fragColor;" in text
                assert not re.search(r"\b(varying|texture2D|textureCube)\b", text)
            else:
                assert "gl_FragColor" in text and not re.search(r"^(in|out) ", text, re.MULTILINE)
            if version in ("110", "100"):    # no const arrays, transpose (GLSL 1.20+)
                assert "transpose(" not in text and not re.search(r"\w+\[\d+\]\(", text)
            # nothing Direct3D 9 cannot express at all
            assert not re.search(r"\buint\b|<<|>>|[^&]&[^&]|[^|]\|[^|]|\^|%|textureSize|texelFetch", text)


def test_cli_writes_files(tmp_path):
    assert shadergen.main(["--seed", "5", "--count", "3", "--out", str(tmp_path)]) == 0
    files = sorted(p.name for p in tmp_path.iterdir())
    assert files == sorted(shadergen.file_name(s, version_for_seed(s)) for s in (5, 6, 7))
    assert (tmp_path / shadergen.file_name(6, "100")).read_text() == generate(6, "100")
    assert shadergen.main(["--seed", "9", "--count", "1", "--version", "330", "--out", str(tmp_path)]) == 0
    assert (tmp_path / "gen_9_330.frag").read_text() == generate(9, "330")


@pytest.mark.skipif(GLSLANG is None, reason="glslangValidator not installed")
@pytest.mark.parametrize("version", VERSIONS)
def test_glslang_accepts(tmp_path, version):
    """30 programs per version, checked by one glslangValidator call (stage from .frag)."""
    paths = []
    for seed in range(1000, 1030):
        path = tmp_path / shadergen.file_name(seed, version)
        path.write_text(generate(seed, version))
        paths.append(str(path))
    result = subprocess.run([GLSLANG, *paths], capture_output=True, text=True, timeout=120, check=False)
    assert result.returncode == 0, result.stdout[-3000:]


def test_coverage():
    """Every construct and built-in appears in the first COVERAGE_N programs; spot-check the text."""
    seen: dict[str, int] = {}
    texts = []
    for seed in range(COVERAGE_N):
        text, features = generate_with_features(seed, version_for_seed(seed))
        texts.append(text)
        for name in features:
            seen[name] = seen.get(name, 0) + 1
    wanted = list(CONSTRUCTS) + [f"builtin:{b}" for b in shadergen.BUILTINS + shadergen.BUILTINS_330]
    missing = [name for name in wanted if name not in seen]
    assert not missing, f"not generated in the first {COVERAGE_N} programs: {missing}"
    every = "\n".join(texts)
    for pattern in (r"\bdo \{", r"\bwhile \(", r"\bfor \(int", r"\bbreak;", r"\bcontinue;", r"\bdiscard;",
                    r"\bstruct Surface\b", r"\bconst \w+ K_WEIGHTS\[\d\]", r"\bmat[234]\b", r"transpose\(",
                    r"texture2DLod(EXT)?\(", r"textureLod\(", r"textureGrad\(", r"texture2DGrad(ARB|EXT)\(",
                    r"textureCube\(", r"\bdFdx\(", r"\bfwidth\(", r"\? ", r"\bout vec\d p\d",
                    r"#extension GL_OES_standard_derivatives : enable", r"u_count\b", r"u_steps\b"):
        assert re.search(pattern, every), pattern
    # the size knobs: most programs are small
    lines = sorted(len(t.splitlines()) for t in texts)
    assert lines[len(lines) // 2] < 80


@pytest.fixture(scope="module")
def golden() -> dict:
    return json.loads(GOLDEN.read_text())


def test_golden_is_current(golden):
    """A sample of the golden's entries still hash to what the generator writes for their seed."""
    assert golden["shadergen_version"] == shadergen.GENERATOR_VERSION, \
        "GENERATOR_VERSION changed: rerun benchmarks/refcompile_collect.py --set generated"
    shaders = golden["shaders"]
    assert len(shaders) >= 1000
    assert all(entry["glslang"] for entry in shaders.values())
    keys = list(shaders)
    for key in keys[::25] + keys[-3:]:
        seed, version = key.split(":")
        assert version_for_seed(int(seed)) == version
        assert shaders[key]["source_sha256"] == sha(generate(int(seed), version)), \
            f"{key}: the generator's output changed; bump GENERATOR_VERSION and recollect the golden"


def test_golden_entries_well_formed(golden):
    for key, entry in golden["shaders"].items():
        assert set(entry["profiles"]) == {"ps_2_0", "ps_3_0"}, key
        for profile, result in entry["profiles"].items():
            if result["compiled"]:
                assert result["approx_total"] > 0 and result["instructions"] > 0, (key, profile)
                if profile == "ps_2_0":
                    assert result["total"] == result["alu"] + result["tex"] <= 96, key
            else:
                assert result["error_codes"] or result["refused_by"] != "reference compiler", key
