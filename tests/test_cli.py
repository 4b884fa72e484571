"""smcheck run / render / compare / demo end to end, and every error path's message and exit code."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from smcheck.cli import main
from cliutil import smcheck

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "shaders" / "scenes"


@pytest.fixture
def scene32(tmp_path):
    """normal_map.toml at 32x32, written next to a copy of its shader path (shipped name)."""
    text = (SCENES / "normal_map.toml").read_text().replace("resolution = [512, 512]", "resolution = [32, 32]")
    path = tmp_path / "nm.toml"
    path.write_text(text)
    return path



def test_run_writes_png_npy_and_heatmap(tmp_path, scene32, capsys):
    png, npy, heat = tmp_path / "o.png", tmp_path / "o.npy", tmp_path / "h.png"
    code, out, _ = smcheck(capsys, "run", scene32, "-o", png, "--npy", npy, "--heatmap", heat)
    assert code == 0 and "ps_2_0" in out and "fp24" in out
    image = np.load(npy)
    assert image.shape == (32, 32, 4) and image.dtype == np.float32 and np.isnan(image).any()
    assert Image.open(png).size == (32, 32) and Image.open(heat).size == (64, 32)
    assert not list(tmp_path.glob(".*"))  # no temporary files left


@pytest.mark.parametrize("name, precision", [("normal_map", None), ("normal_map", "fp16"),
                                             ("steep_parallax_depth", None), ("steep_parallax_depth", "fp24")])
def test_run_specialise_draws_the_generic_pixels_bit_for_bit(tmp_path, capsys, name, precision):
    """--specialise runs the program with the scene's uniforms folded in (budget --scene's second
    column); folding computes at the precision the program runs at, so not one bit changes."""
    text = (SCENES / f"{name}.toml").read_text().replace("resolution = [512, 512]", "resolution = [32, 32]")
    scene = tmp_path / f"{name}.toml"
    scene.write_text(text)
    extra = ["--precision", precision] if precision else []
    images = {}
    for flag in ([], ["--specialise"]):
        npy = tmp_path / f"{name}{len(flag)}.npy"
        code, out, _ = smcheck(capsys, "run", scene, "--npy", npy, *extra, *flag)
        assert code == 0 and (", specialised," in out) == bool(flag)
        images[bool(flag)] = np.load(npy)
    assert images[True].tobytes() == images[False].tobytes()


def test_run_profile_and_precision_options(scene32, capsys):
    code, out, _ = smcheck(capsys, "run", scene32, "--profile", "ps_3_0", "--precision", "fp16")
    assert code == 0 and "ps_3_0 (option), fp16" in out


@pytest.mark.gpu
def test_render_and_compare_with_npy(tmp_path, scene32, capsys):
    npy = tmp_path / "gpu.npy"
    code, out, _ = smcheck(capsys, "render", scene32, "--npy", npy, "--time")
    assert code == 0 and "llvmpipe" in out and "wall" in out
    diff = tmp_path / "d.png"
    code, out, _ = smcheck(capsys, "compare", f"run:{scene32}", npy, "--format", "json", "--diff", diff, "--tolerance", "0.01")
    report = json.loads(out)
    assert code == 0 and report["pixels"] > 300 and report["max_abs"] < 0.01 and diff.exists()
    assert set(report) >= {"pixels", "max_abs", "rmse", "psnr_db", "frac_over_1_255", "worst"}


@pytest.mark.gpu
def test_compare_tolerance_and_shader_override(scene32, capsys):
    same = ROOT / "shaders/ps20/normal_map.frag"
    code, out, _ = smcheck(capsys, "compare", f"render:{scene32}", f"render:{scene32}@{same}", "--tolerance", "0")
    assert code == 0 and "max_abs 0 " in out
    code, out, err = smcheck(capsys, "compare", f"run:{scene32}", f"render:{scene32}", "--tolerance", "0")
    assert code == 1 and "exceeds --tolerance 0" in err  # fp24 vs the GPU's fp32: not bit-equal


def test_compare_identical_npy_text_report(tmp_path, capsys):
    image = np.random.default_rng(1).random((8, 8, 4)).astype(np.float32)
    a, b = tmp_path / "a.npy", tmp_path / "b.npy"
    np.save(a, image)
    image[2, 3, 1] += 0.5
    np.save(b, image)
    code, out, _ = smcheck(capsys, "compare", a, b)
    assert code == 0 and "64 pixels" in out and "row 2 col 3" in out
    code, _, err = smcheck(capsys, "compare", a, b, "--tolerance", "0.1")
    assert code == 1 and "exceeds --tolerance" in err


def test_demo_writes_four_labelled_panels(tmp_path, capsys):
    out_png = tmp_path / "fig.png"
    code, _, _ = smcheck(capsys, "demo", "-o", out_png, "--size", "32")
    figure = np.asarray(Image.open(out_png))
    assert code == 0 and figure.shape[1] == 4 * 32 and figure.shape[0] > 32
    panels = figure[-32:].reshape(32, 4, 32, -1)
    assert len({panels[:, k].tobytes() for k in range(4)}) == 4  # four different pictures


@pytest.mark.parametrize("argv, code, message", [
    (["run", "missing.toml"], 2, "smcheck: error: missing.toml: no such scene file"),
    (["run", "{scene}", "--precision", "fp8"], 2, "smcheck: error: argument --precision: invalid choice: 'fp8'"),
    (["run", "{scene}", "--profile", "ps_9_9"], 2, "invalid choice: 'ps_9_9'"),
    (["run", "{scene}", "-o", "{tmp}/no/such/dir/x.png"], 1, "does not exist"),
    (["compare", "{tmp}/bad.npy", "{tmp}/bad.npy"], 1, "not a readable .npy file"),
    (["compare", "{tmp}/wrong_shape.npy", "{tmp}/wrong_shape.npy"], 1, "expected a float (height, width, 4) image"),
    (["compare", "{tmp}/nothing.npy", "{tmp}/nothing.npy"], 1, "no such file"),
    (["compare", "{tmp}/a8.npy", "{tmp}/a4.npy"], 1, "image sizes differ"),
    (["run", "{tmp}/bad_key.toml"], 1, "bad_key.toml:2:1: error: unknown key 'resolutoin'"),
    (["run", "{tmp}/bad_uniform.toml"], 1, "error: uniforms.nosuch: normal_map.frag has no uniform 'nosuch'"),
    (["render", "{tmp}/bad_key.toml"], 1, "unknown key 'resolutoin'"),
    (["compare", "run:{scene}@{tmp}/missing.frag", "{tmp}/a4.npy"], 1, "no such shader file"),
    (["demo", "--size", "3"], 2, "--size 3: expected a panel size from 16 to 2048"),
    (["compare", "{tmp}/a4.npy", "{tmp}/a4.npy", "--tolerance", "-1"], 2, "expected a number >= 0"),
])
def test_error_paths(tmp_path, scene32, capsys, argv, code, message):
    (tmp_path / "bad.npy").write_bytes(b"junk")
    np.save(tmp_path / "wrong_shape.npy", np.zeros((4, 4, 7), np.float32))
    np.save(tmp_path / "a8.npy", np.zeros((8, 8, 4), np.float32))
    np.save(tmp_path / "a4.npy", np.zeros((4, 4, 4), np.float32))
    (tmp_path / "bad_key.toml").write_text('shader = "ps20/normal_map.frag"\nresolutoin = [4, 4]\n')
    (tmp_path / "bad_uniform.toml").write_text(scene32.read_text().replace("[uniforms]", "[uniforms]\nnosuch = 1.0"))
    args = [a.format(scene=scene32, tmp=tmp_path) for a in argv]
    got, _, err = smcheck(capsys, *args)
    assert got == code, err
    assert message in err


def test_failed_run_keeps_the_users_file(tmp_path, capsys):
    keep = tmp_path / "keep.png"
    keep.write_bytes(b"precious")
    (tmp_path / "bad.toml").write_text('shader = "ps20/normal_map.frag"\n[uniforms]\nnosuch = 1.0\n')
    code, _, _ = smcheck(capsys, "run", tmp_path / "bad.toml", "-o", keep)
    assert code == 1 and keep.read_bytes() == b"precious"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml", "keep.png"]


def test_parse_and_budget_still_avoid_numpy():
    import subprocess
    import sys

    code = ("import sys; from smcheck.cli import main; main(['parse', '-q', 'shaders/ps20/normal_map.frag']); "
            "print('numpy' in sys.modules, 'moderngl' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True).stdout
    assert out.strip().endswith("False False")


@pytest.mark.parametrize("emit, marker", [("ir", "= texld"), ("asm", "texld r"), ("glsl", "#version 330")])
def test_ir_prints_the_compiled_program_in_each_form(capsys, emit, marker):

    assert main(["ir", "shaders/ps20/normal_map.frag", "--emit", emit]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"// shaders/ps20/normal_map.frag (ps_2_0, {emit})") and marker in out


def test_ir_reports_a_loop_ps_2_0_cannot_unroll(capsys):

    assert main(["ir", "shaders/ps30/pom.frag", "--profile", "ps_2_0"]) == 1
    err = capsys.readouterr().err
    assert "shaders/ps30/pom.frag:46:5: error: unable to unroll loop" in err


def test_ir_reports_an_unknown_profile_in_the_comment_at_the_comment(tmp_path, capsys):
    shader = tmp_path / "x.frag"
    shader.write_text("// smcheck: profile=ps_9_9\nvoid main() { gl_FragColor = vec4(1.0); }\n", encoding="utf-8")
    code, _, err = smcheck(capsys, "ir", shader)
    assert code == 1 and f"{shader}:1:21: error: unknown profile 'ps_9_9' (known: ps_2_0, ps_2_a, ps_2_b, ps_3_0)" in err


def test_profile_and_precision_choices_come_from_the_profile_data(capsys):
    from smcheck.d3d9.profiles import PRECISIONS, names

    code, _, err = smcheck(capsys, "budget", "--profile", "ps_1_4")
    assert code == 2 and all(name in err for name in names())
    code, _, err = smcheck(capsys, "run", "x.toml", "--precision", "fp8")
    assert code == 2 and all(mode in err for mode in PRECISIONS)


# ---------------------------------------------------------------- help, version, encodings
def test_version_and_help_say_what_the_tool_does_and_list_exit_codes(capsys):
    from smcheck import __version__

    code, out, _ = smcheck(capsys, "--version")
    assert code == 0 and out.strip() == f"smcheck {__version__}"
    code, out, _ = smcheck(capsys, "--help")
    assert code == 0 and "Direct3D 9 pixel-shader" in out
    assert all(f"  {n}  " in out for n in "0123")


def test_demo_size_out_of_range_is_a_usage_error(capsys, tmp_path):
    code, _, err = smcheck(capsys, "demo", "--size", "0", "-o", str(tmp_path / "f.png"))
    assert code == 2 and "--size 0" in err and not (tmp_path / "f.png").exists()


@pytest.mark.parametrize("encoding", ["cp1252", "ascii"])
def test_a_console_that_cannot_show_marks_gets_ascii(encoding):
    """A Windows build log (cp1252) or a plain ASCII pipe must not crash on ✓ ✗ × or box lines."""
    import os
    import subprocess
    import sys

    env = {**os.environ, "PYTHONIOENCODING": encoding}
    shader = str(ROOT / "shaders" / "ps20" / "normal_map.frag")
    for args in (["budget", shader], ["budget", str(ROOT / "shaders" / "ps30" / "relief.frag"), "--profile", "ps_2_0"]):
        done = subprocess.run([sys.executable, "-m", "smcheck", *args], capture_output=True, env=env)
        assert done.returncode in (0, 1), done.stderr.decode(encoding, "replace")
        assert b"internal error" not in done.stderr
        done.stdout.decode(encoding)  # what was written is valid in that encoding
    assert b"ok fits ps_2_0" in subprocess.run([sys.executable, "-m", "smcheck", "budget", shader],
                                               capture_output=True, env=env).stdout
