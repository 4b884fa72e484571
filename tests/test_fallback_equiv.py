"""smcheck equiv (the emulated fallback against the native loop) and compare's --min-psnr / --min-within gates."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from cliutil import smcheck

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "shaders" / "scenes"
HAND_WRITTEN = ROOT / "shaders" / "ps20" / "steep_parallax_fallback.frag"



def small_scene(tmp_path: Path, name: str, size: int = 96) -> Path:
    text = (SCENES / f"{name}.toml").read_text()
    shader = text.split('shader = "')[1].split('"')[0]
    text = text.replace("resolution = [512, 512]", f"resolution = [{size}, {size}]")
    text = text.replace(f'shader = "{shader}"', f'shader = "{ROOT / "shaders" / shader}"')
    path = tmp_path / f"{name}.toml"
    path.write_text(text)
    assert f"[{size}, {size}]" in text
    return path


@pytest.mark.gpu
def test_equal_steps_match_at_mip_level_0_and_the_lod_rule_explains_the_rest(tmp_path, capsys):
    scene = small_scene(tmp_path, "steep_parallax")
    code, out, _ = smcheck(capsys, "equiv", scene, "--fallback", HAND_WRITTEN, "-D", "STEPS=11",
                           "--min-psnr", "40", "--min-within", "98", "--format", "json")
    report = json.loads(out)
    assert code == 0 and report["passed"], report["failures"]
    assert report["colour_level0"]["psnr_db"] > 40 > report["colour"]["psnr_db"]
    causes = report["over_1_255_by_cause"]
    assert causes["LOD rule"] > 10 * (causes["march"] + causes["precision or other"])
    assert report["hit"]["within_half_texel"] > 0.95


@pytest.mark.gpu
def test_the_derived_fallback_against_the_real_loop_fails_a_strict_gate(tmp_path, capsys):
    scene = small_scene(tmp_path, "steep_parallax", 64)
    diff = tmp_path / "diff.png"
    code, out, err = smcheck(capsys, "equiv", scene, "--min-psnr", "40", "--diff", diff)
    assert code == 1 and "derived by smcheck fallback (loop at line 68 8)" in out
    assert "FAIL: PSNR at MIP level 0" in out and "< --min-psnr 40" in out and diff.stat().st_size > 0
    assert "march (hit output): uv max" in out and "by cause: LOD rule" in out


@pytest.mark.gpu
def test_a_fallback_that_does_not_fit_is_refused(tmp_path, capsys):
    scene = small_scene(tmp_path, "steep_parallax", 32)
    code, _, err = smcheck(capsys, "equiv", scene, "--fallback", HAND_WRITTEN, "-D", "STEPS=20")
    assert code == 1 and "steep_parallax_fallback.frag does not fit ps_2_0, so it cannot run there" in err


def test_equiv_usage_errors(tmp_path, capsys):
    scene = small_scene(tmp_path, "steep_parallax", 32)
    assert smcheck(capsys, "equiv", scene, "--min-within", "150")[0] == 2
    code, _, err = smcheck(capsys, "equiv", scene, "--fallback", tmp_path / "nope.frag")
    assert code == 2 and "no such shader file" in err


def test_compare_gates_on_psnr_and_share_within(tmp_path, capsys):
    a = np.zeros((4, 4, 4), np.float32)
    b = a.copy()
    b[0, 0, 0] = 0.5  # one pixel of 16 off: 93.75 % within 1/255, PSNR 24.1 dB (4 channels)
    np.save(tmp_path / "a.npy", a)
    np.save(tmp_path / "b.npy", b)
    pair = (tmp_path / "a.npy", tmp_path / "b.npy")
    assert smcheck(capsys, "compare", *pair, "--min-psnr", "24", "--min-within", "93")[0] == 0
    code, _, err = smcheck(capsys, "compare", *pair, "--min-psnr", "25")
    assert code == 1 and "PSNR 24.1 dB is below --min-psnr 25" in err
    code, _, err = smcheck(capsys, "compare", *pair, "--min-within", "94")
    assert code == 1 and "93.750 % within 1/255 is below --min-within 94 %" in err
