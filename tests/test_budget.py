"""The budget report: profile choice, results, JSON schema and the text report.

Most tests put a stand-in for the middle end (``pipeline.compile_program``) under the real
driver: it returns hand-built IR with spans into the checked file, so each count is known; the
last tests run the real pipeline.
"""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
import types
from pathlib import Path

import pytest

from smcheck import pipeline
from smcheck.d3d9.budget import check_file
from smcheck.d3d9.report import format_json, format_text
from smcheck.diagnostics import SmcheckError, Span
from smcheck.ir import nodes as ir
from smcheck.pipeline import select_profile

SHADER = """\
uniform sampler2D heightMap;
uniform sampler2D colorMap;
varying vec2 texCoord;
void main() {
    vec4 h = texture2D(heightMap, texCoord);
    vec4 g = texture2D(heightMap, h.xy);
    gl_FragColor = texture2D(colorMap, g.xy) * 0.5;
}
"""


def chain_program(path: str, reads: int) -> ir.Program:
    """IR of a shader whose reads each take their uv from the previous read (lines 5, 6, 7...)."""
    def span(line):
        return Span(path, line, 5)

    program = ir.Program(ir.Block(), file=path)
    program.inputs["texCoord"] = ir.InputInfo("texCoord", 2)
    coord = ir.Value(2)
    items = [ir.Inst("input", (), coord, attrs={"name": "texCoord"}, span=span(3))]
    src = ir.Src(coord)
    for n in range(reads):
        texel = ir.Value(4)
        sampler = "colorMap" if n == reads - 1 else "heightMap"
        items.append(ir.Inst("texld", (src,), texel, attrs={"sampler": sampler, "dim": "2d"}, span=span(5 + n)))
        src = ir.Src(texel, (0, 1))
    scaled = ir.Value(4)
    items.append(ir.Inst("mul", (ir.Src(texel), ir.const(0.5)), scaled, span=span(4 + reads)))
    items.append(ir.Inst("output", (ir.Src(scaled),), attrs={"target": "color0"}, span=span(4 + reads)))
    program.body.items.extend(items)
    return program


@pytest.fixture
def fake_compile(monkeypatch):
    """A stand-in lowering: ``reads`` chained reads; ps_2_0 + 'LOOP' in the source fails like X3511."""
    settings = types.SimpleNamespace(reads=3)

    def compile_program(frontend, profile, *, constants=None, precision=None, check_each_pass=False):
        text = frontend.sources[frontend.filename]
        if "LOOP" in text and profile.name == "ps_2_0":
            raise SmcheckError.at(Span(frontend.filename, 2, 1), "unable to unroll loop", code="X3511")
        return chain_program(frontend.filename, settings.reads)

    monkeypatch.setattr(pipeline, "compile_program", compile_program)
    return settings


def write(tmp_path: Path, relative: str, text: str = SHADER) -> Path:
    path = tmp_path / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


# ---------------------------------------------------------------- profile choice
def test_profile_precedence_option_comment_folder_default():
    commented = "// smcheck: profile=ps_2_b\n" + SHADER
    assert select_profile("a/ps20/x.frag", commented, "ps_2_a") == ("ps_2_a", "option")
    assert select_profile("a/ps20/x.frag", commented) == ("ps_2_b", "comment")
    assert select_profile("a/ps20/x.frag", SHADER) == ("ps_2_0", "folder 'ps20'")
    assert select_profile("ps30/deep/er/x.frag", SHADER)[0] == "ps_3_0"
    assert select_profile("ps30/ps20/x.frag", SHADER)[0] == "ps_2_0"  # the nearest folder wins
    assert select_profile("x.frag", SHADER) == ("ps_3_0", "default")


def test_unknown_explicit_profile_is_refused():
    with pytest.raises(SmcheckError, match="unknown profile 'ps_4_0'"):
        select_profile("x.frag", SHADER, "ps_4_0")


def test_unknown_profile_in_the_comment_is_a_located_diagnostic(tmp_path, fake_compile):
    path = write(tmp_path, "x.frag", "\n// smcheck: profile=ps_9_9\n" + SHADER)
    result = check_file(path)
    (diag,) = result.diagnostics
    assert (diag.span.line, diag.span.column, diag.code) == (2, 21, "E-profile")
    assert not result.fits


# ---------------------------------------------------------------- results
def test_a_fitting_shader(tmp_path, fake_compile):
    result = check_file(write(tmp_path, "ps20/ok.frag"))
    assert result.profile == "ps_2_0" and result.fits
    assert (result.counts.texture, result.counts.dependent_order) == (3, 2)
    assert result.diagnostics == []


def test_a_too_deep_chain_does_not_fit_ps_2_0_but_fits_ps_3_0(tmp_path, fake_compile):
    fake_compile.reads = 5
    path = write(tmp_path, "ps20/deep.frag")
    refused, accepted = check_file(path), check_file(path, profile="ps_3_0")
    assert not refused.fits and accepted.fits
    (diag,) = refused.diagnostics
    assert diag.code == "E-budget-dependent-order" and diag.span.line == 9  # the 5th read


def test_lowering_errors_become_diagnostics(tmp_path, fake_compile):
    path = write(tmp_path, "ps20/loop.frag", "// LOOP\n" + SHADER)
    result = check_file(path)
    assert not result.fits and result.counts is None
    assert [(d.code, d.span.line) for d in result.diagnostics] == [("X3511", 2)]
    payload = json.loads(format_json([result]))["results"][0]
    assert payload["counts"]["executed_max"] is None and payload["counts"]["total"] == 0


def test_front_end_errors_become_diagnostics(tmp_path, fake_compile):
    result = check_file(write(tmp_path, "bad.frag", "void main() { gl_FragColor = vec4(1.0) }\n"))
    assert not result.fits and result.counts is None
    assert result.diagnostics and all(d.span is None or d.span.line == 1 for d in result.diagnostics)
    assert "not counted" in format_text([result], use_rich=False)


def test_unreadable_file_is_a_diagnostic(tmp_path, fake_compile):
    result = check_file(tmp_path / "missing.frag")
    assert not result.fits and result.diagnostics[0].code == "E-io"


# ---------------------------------------------------------------- JSON
def test_json_has_exactly_the_documented_shape(tmp_path, fake_compile):
    results = [check_file(write(tmp_path, "ps20/a.frag")), check_file(write(tmp_path, "ps30/b.frag"))]
    payload = json.loads(format_json(results))
    assert list(payload) == ["results"]
    keys = ["arithmetic", "texture", "total", "temps", "float_constants", "inputs", "samplers",
            "dependent_order", "executed_max"]
    for entry in payload["results"]:
        assert list(entry) == ["file", "profile", "fits", "counts", "limits", "diagnostics"]
        assert list(entry["counts"]) == keys and list(entry["limits"]) == keys
        assert all(type(v) is int for v in entry["counts"].values())
    ps20, ps30 = payload["results"]
    assert ps20["limits"]["arithmetic"] == 64 and ps30["limits"]["arithmetic"] is None
    assert ps30["limits"]["dependent_order"] is None and ps30["limits"]["executed_max"] == 65536
    assert ps20["counts"]["total"] == ps20["counts"]["arithmetic"] + ps20["counts"]["texture"]


def test_json_diagnostics_fields(tmp_path, fake_compile):
    fake_compile.reads = 5
    payload = json.loads(format_json([check_file(write(tmp_path, "ps20/deep.frag"))]))
    (diag,) = payload["results"][0]["diagnostics"]
    assert list(diag) == ["severity", "line", "column", "code", "message"]
    assert diag["severity"] == "error" and diag["line"] == 9 and "4th-order" in diag["message"]


# ---------------------------------------------------------------- text
@pytest.mark.parametrize("use_rich", [False, pytest.param(True, marks=pytest.mark.skipif(
    importlib.util.find_spec("rich") is None, reason="rich not installed"))])
def test_text_report(tmp_path, fake_compile, use_rich):
    fake_compile.reads = 5
    deep = check_file(write(tmp_path, "ps20/deep.frag"))
    fake_compile.reads = 2
    ok = check_file(write(tmp_path, "ps20/ok.frag"))
    text = format_text([deep, ok], use_rich=use_rich)
    row = next(line for line in text.splitlines() if "dependent order" in line)
    assert "4" in row and "3" in row and "✗" in row
    texture_row = next(line for line in text.splitlines() if "texture slots" in line)
    assert "5" in texture_row and "32" in texture_row and "✓" in texture_row
    assert "order 4: line 5 -> line 6 -> line 7 -> line 8 -> line 9" in text
    assert "costliest lines:" in text and "gl_FragColor" in text  # line 7's source text is shown
    assert "does not fit ps_2_0: texture read is 4th-order dependent" in text
    assert "✓ fits ps_2_0 (" in text
    assert text.rstrip().endswith("2 shaders: 1 fit, 1 do not fit, 0 with errors")


def test_text_does_not_depend_on_the_terminal(tmp_path, fake_compile, monkeypatch):
    result = check_file(write(tmp_path, "ps20/ok.frag"))
    monkeypatch.setenv("COLUMNS", "200")
    wide = format_text([result])
    monkeypatch.setenv("COLUMNS", "30")
    assert format_text([result]) == wide


# ---------------------------------------------------------------- no numpy, real pipeline
def test_budget_path_does_not_import_numpy(tmp_path):
    path = write(tmp_path, "ps20/a.frag")
    code = (
        "import sys\n"
        "from smcheck.d3d9 import budget, report\n"
        f"r = budget.check_file({str(path)!r})\n"
        "report.format_text([r]); report.format_json([r])\n"
        "assert 'numpy' not in sys.modules, 'numpy imported'\n"
        "assert 'moderngl' not in sys.modules, 'moderngl imported'\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def test_real_pipeline_on_a_small_shader(tmp_path):
    result = check_file(write(tmp_path, "ps20/real.frag"))
    assert result.counts is not None, [d.message for d in result.diagnostics]
    assert result.counts.texture == 3 and result.counts.dependent_order == 2
    assert result.fits
