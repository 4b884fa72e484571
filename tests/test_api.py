"""The public Python API (smcheck/api.py, docs/api.md): each call against the CLI's stage, and
its inputs checked as the CLI checks them."""

from __future__ import annotations

import importlib
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import smcheck
from smcheck.api import compare, fallback
from smcheck.diagnostics import SmcheckError
from smcheck.pipeline import Source

ROOT = Path(__file__).resolve().parent.parent
SCENE = ROOT / "examples" / "pytest-project" / "shaders" / "tint.toml"
TINT = SCENE.with_name("tint.frag")


def test_every_exported_name_resolves():
    assert set(smcheck.api.__all__) == {"check", "run", "render", "compare", "fallback", "ImageMetrics", "FallbackResult"}
    for name in smcheck.api.__all__:
        assert callable(getattr(smcheck.api, name))
    for name in ("check", "run", "render"):
        assert getattr(smcheck, name) is getattr(smcheck.api, name)
    stage = importlib.import_module("smcheck.compare")  # the stage module keeps its name
    assert smcheck.compare is stage
    with pytest.raises(AttributeError, match="no attribute 'nothing'"):
        smcheck.nothing  # noqa: B018


def test_import_smcheck_and_check_load_no_numpy():
    code = ("import sys, smcheck; r = smcheck.check('smcheck:ps20/normal_map.frag'); "
            "print(r.fits, 'numpy' in sys.modules, 'moderngl' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, cwd=ROOT)
    assert out.stdout.split() == ["True", "False", "False"]


def test_check_a_file_gives_counts_and_the_profile():
    result = smcheck.check(TINT, "ps_2_0")
    assert result.fits and result.profile == "ps_2_0"
    assert result.counts.texture == 1 and result.counts.total >= 2
    assert smcheck.api.limits_of(result).arithmetic_slots == 64


def test_check_reports_shader_errors_located_in_the_result():
    result = smcheck.check(Source("void main() { gl_FragColor = vec4(uv, 0.0, 1.0); }", "bad.frag"))
    assert not result.fits and result.counts is None
    assert [str(d.span) for d in result.diagnostics if d.severity == "error"] == ["bad.frag:1:35"]


def test_check_an_overrun_names_the_limit():
    body = "".join(f"c += sin(v * {i}.5);" for i in range(12))
    text = f"uniform vec4 v; void main() {{ vec4 c = vec4(0.0); {body} gl_FragColor = c; }}"
    result = smcheck.check(Source(text, "long.frag"), "ps_2_0")
    assert not result.fits
    assert "arithmetic" in {v.key for v in result.violations}


@pytest.mark.parametrize("call, message", [
    (lambda: smcheck.check("no/such.frag"), "no/such.frag: no such shader file"),
    (lambda: smcheck.check(ROOT / "shaders"), "is a folder, expected a shader file"),
    (lambda: smcheck.check(""), "expected a shader file name, got an empty string"),
    (lambda: smcheck.check(TINT, "ps_4_0"), "profile 'ps_4_0': expected one of ps_2_0, ps_2_a, ps_2_b, ps_3_0"),
    (lambda: smcheck.check(TINT, defines={"1x": "2"}), "define '1x': expected a macro name"),
    (lambda: smcheck.run("missing.toml"), "missing.toml: no such scene file"),
    (lambda: fallback(TINT, "ps_3_0"), "profile 'ps_3_0': expected one of ps_2_0, ps_2_a, ps_2_b"),
    (lambda: compare([1.0], np.zeros((2, 2, 4))), "a: expected a numpy image array, got list"),
    (lambda: compare(np.zeros((2, 2, 4)), np.zeros((3, 2, 4))), "image sizes differ"),
    (lambda: compare(np.zeros((2, 2, 4), np.uint8), np.zeros((2, 2, 4))), "expected a float"),
])
def test_bad_inputs_are_smcheck_errors_with_a_clear_message(call, message):
    with pytest.raises(SmcheckError) as caught:
        call()
    assert message in str(caught.value)
    assert all(d.code == "E-usage" for d in caught.value.diagnostics)


def test_a_scene_error_is_located(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text(SCENE.read_text().replace('shader = "tint.frag"', f'shader = "{TINT.name}"\nbogus = 1'))
    (tmp_path / TINT.name).write_text(TINT.read_text())
    with pytest.raises(SmcheckError) as caught:
        smcheck.run(scene)
    assert any(d.span is not None and d.span.file == str(scene) for d in caught.value.diagnostics)


def test_run_gives_the_interpreters_image():
    image = smcheck.run(SCENE)
    assert image.shape == (64, 64, 4) and image.dtype == np.float32
    assert np.isfinite(image).any()


@pytest.mark.gpu
def test_render_and_compare_agree_with_run():
    metrics = compare(smcheck.run(SCENE), smcheck.render(SCENE))
    assert metrics.pixels > 1000 and metrics.coverage_mismatch == 0
    assert metrics.psnr > 35.0 and metrics.within > 0.95


def test_compare_identical_images():
    image = np.full((4, 4, 4), 0.5, np.float32)
    metrics = compare(image, image)
    assert (metrics.pixels, metrics.max_abs, metrics.psnr, metrics.within) == (16, 0.0, float("inf"), 1.0)


def test_fallback_gives_text_and_counts_that_fit():
    result = fallback("smcheck:ps30/steep_parallax.frag", "ps_2_0")
    assert result.fits and "#version 120" in result.text
    assert result.counts.total <= result.limits.total_slots
    assert result.knobs and all(trips >= 1 for trips in result.knobs.values())
