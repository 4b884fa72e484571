"""Bad inputs to every sub-command: each gets one clear message and the right exit code.

The contract: a bad shader, scene, image or output path exits 1 with ``file:line:col: error: ...``
(or ``smcheck: error: ...`` when there is no location), a bad option exits 2, an smcheck bug exits
3 with one line and a hint; never a Python traceback; a failed run leaves the user's files alone.
Tests marked xfail(strict) are bugs in modules owned by others; the reason names the fix.
"""

from __future__ import annotations

import pickle
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from smcheck.cli import main
from smcheck import output
from smcheck.output import finite_or_null
from cliutil import smcheck

ROOT = Path(__file__).resolve().parent.parent
SCENE_TEXT = (ROOT / "shaders" / "scenes" / "normal_map.toml").read_text().replace(
    "resolution = [512, 512]", "resolution = [16, 16]")
MAIN = "void main() { gl_FragColor = vec4(1.0); }\n"



def shader(tmp_path: Path, text: str | bytes, name: str = "s.frag") -> Path:
    path = tmp_path / name
    path.write_bytes(text if isinstance(text, bytes) else text.encode())
    return path


def scene(tmp_path: Path, old: str = "", new: str = "", name: str = "scene.toml") -> Path:
    assert old in SCENE_TEXT
    path = tmp_path / name
    path.write_text(SCENE_TEXT.replace(old, new) if old else SCENE_TEXT)
    return path


# ---------------------------------------------------------------- shader files
@pytest.mark.parametrize("command", ["parse", "budget", "ir"])
def test_missing_shader_path_is_a_usage_error(tmp_path, capsys, command):
    code, _, err = smcheck(capsys, command, tmp_path / "nosuch.frag")
    assert code == 2 and err.strip() == f"smcheck: error: {tmp_path / 'nosuch.frag'}: no such file or directory"


def test_folder_without_shaders_names_the_folder(tmp_path, capsys):
    (tmp_path / "empty").mkdir()
    code, _, err = smcheck(capsys, "parse", tmp_path / "empty")
    assert code == 2 and "empty: folder holds no shader files (.frag" in err


@pytest.mark.parametrize("text, expected", [
    ("", "s.frag:1:1: error: missing 'void main()'"),
    ("#version 999\n", "s.frag:1:10: error: unsupported GLSL version 999"),
    ("#version 330\nout vec4 c;\nuniform sampler1D s;\nvoid main() { c = vec4(1.0); }\n",
     "s.frag:3:9: error: type 'sampler1D' is not supported by smcheck"),
    ("#version 330\nout vec4 c;\nin B { vec4 v; } b;\nvoid main() { c = b.v; }\n",
     "s.frag:3:1: error: interface blocks"),
    ("#define A0 x\n" + "".join(f"#define A{i} A{i - 1} A{i - 1}\n" for i in range(1, 40)) +
     "void main() { gl_FragColor = vec4(A39); }\n", "s.frag:41:35: error: macro expansion is too large"),
    ("\x00" + MAIN, "s.frag:1:1: error: unexpected character '\\x00'"),
    ("void main() { int i = 99999999999999999999; gl_FragColor = vec4(1.0); }\n",
     "s.frag:1:23: error: integer constant '99999999999999999999' is too large"),
])
def test_bad_shader_text_gets_a_located_error(tmp_path, capsys, text, expected):
    code, _, err = smcheck(capsys, "parse", shader(tmp_path, text))
    assert code == 1
    assert err.startswith(str(tmp_path / expected.split(":")[0]) + expected[len(expected.split(":")[0]):]), err


@pytest.mark.parametrize("data, where", [
    (b"\xff\xfe\xfd" * 64, ":1:1:"),
    (b"void main() {}\n// caf\xe9 au lait\n", ":2:7:"),
])
@pytest.mark.parametrize("command", ["parse", "budget"])
def test_binary_or_non_utf8_shader_is_located(tmp_path, capsys, data, where, command):
    path = shader(tmp_path, data)
    code, _, err = smcheck(capsys, command, path)
    assert code == 1
    assert f"{path}{where} error: not UTF-8 text: byte 0x" in err


def test_ten_thousand_nested_parentheses_parse(tmp_path, capsys):
    text = "void main() { float x = " + "(" * 10000 + "1.0" + ")" * 10000 + "; gl_FragColor = vec4(x); }\n"
    code, out, err = smcheck(capsys, "parse", shader(tmp_path, text))
    assert code == 0 and "ok" in out, err


def test_a_huge_line_is_shown_as_a_window_around_the_caret(tmp_path, capsys):
    text = "void main() { gl_FragColor = vec4(1.0); " + "float pad = 1.0; " * 20000 + "oops }\n"
    code, _, err = smcheck(capsys, "parse", shader(tmp_path, text))
    lines = err.splitlines()
    assert code == 1 and ": error: " in lines[0]
    assert max(len(line) for line in lines[1:]) < 120  # not the 340 000-character line
    assert lines[1].strip().startswith("...") and "oops" in lines[1]
    column = int(lines[0].split(":")[2])  # the caret points at the same character as the column
    assert lines[1][lines[2].index("^")] == text[column - 1]


def test_unlocated_diagnostics_say_smcheck(tmp_path, capsys):
    (tmp_path / "d.frag").mkdir()
    (tmp_path / "d.frag" / "x.frag").write_text(MAIN)
    (tmp_path / "scene.toml").mkdir()
    code, _, err = smcheck(capsys, "budget", "--scene", tmp_path / "scene.toml")
    assert code == 1 and err.strip() == f"smcheck: error: {tmp_path / 'scene.toml'}: is a folder, expected a scene file"


# ---------------------------------------------------------------- options
@pytest.mark.parametrize("argv, message", [
    ([], "smcheck: error: no command given"),
    (["frobnicate"], "smcheck: error: argument COMMAND: invalid choice: 'frobnicate'"),
    (["run", "{scene}", "--precision", "fp8"], "smcheck: error: argument --precision: invalid choice: 'fp8'"),
    (["budget", "--profile", "ps_9_9", "{shader}"], "smcheck: error: argument --profile: invalid choice: 'ps_9_9'"),
    (["compare", "{npy}", "{npy}", "--tolerance", "-1"], "smcheck: error: --tolerance -1.0: expected a number >= 0"),
    (["compare", "{npy}", "{npy}", "--tolerance", "nan"], "smcheck: error: --tolerance nan: expected a number >= 0"),
    (["parse", "-D", "1BAD", "{shader}"], "smcheck: error: -D '1BAD': expected NAME or NAME=VALUE"),
    (["parse", "-D", "=x", "{shader}"], "smcheck: error: -D '=x': expected NAME or NAME=VALUE"),
    (["stress", "--quads", "0"], "smcheck: error: --quads 0: expected a whole number >= 1"),
    (["bench", "--resolution", "0"], "smcheck: error: --resolution 0: use 2 to 4096"),
    (["bench", "--reference-steps", "0"], "smcheck: error: --reference-steps 0"),
    (["run", "{scene}", "-o", ""], "smcheck: error: --output: expected a file name, got an empty string"),
    (["compare", "run:", "{npy}"], "smcheck: error: run:: expected a scene file after 'run:'"),
    (["budget", "--scene", "{scene}", "{shader}"], "smcheck: error: give shader paths or --scene, not both"),
])
def test_impossible_options_exit_2(tmp_path, capsys, argv, message):
    np.save(tmp_path / "a.npy", np.zeros((4, 4, 4), np.float32))
    names = {"scene": scene(tmp_path), "shader": shader(tmp_path, MAIN), "npy": tmp_path / "a.npy"}
    code, out, err = smcheck(capsys, *[a.format(**names) for a in argv])
    assert code == 2 and message in err and out == ""
    assert len([line for line in err.splitlines() if "error" in line]) == 1


def test_help_returns_instead_of_exiting(capsys):
    assert main(["run", "--help"]) == 0
    assert "usage: smcheck run" in capsys.readouterr().out


# ---------------------------------------------------------------- scene files
SCENE_CASES = [
    ("resolution = [16, 16]", "resolution = [16, 16", "6:1: error: TOML syntax error: Unclosed array"),
    ("fov_y = 45.0", 'fov_y = "wide"', "10:1: error: camera.fov_y: expected a number, got a string"),
    ("fov_y = 45.0", "fov_y = -45.0", "10:1: error: camera.fov_y: expected an angle in degrees between 0 and 180, got -45.0"),
    ("fov_y = 45.0", "fov_y = nan", "10:1: error: camera.fov_y: expected a finite number, got nan"),
    ("fov_y = 45.0", "fovy = 45.0", "10:1: error: [camera] unknown key 'fovy' (did you mean 'fov_y'?)"),
    ('shader = "ps20/normal_map.frag"\n', "", "1:1: error: missing required key 'shader'"),
    ("ps20/normal_map.frag", "nosuch.frag", "2:1: error: shader: no file 'nosuch.frag'"),
    ("resolution = [16, 16]", "resolution = [0, 16]", "4:1: error: resolution: expected an array of 2 integers in 1..8192, got [0, 16]"),
    ("resolution = [16, 16]", "resolution = [100000, 100000]", "got [100000, 100000]"),
    ("eye = [0.25, -1.9, 0.85]", "eye = [nan, -1.9, 0.85]", "7:1: error: camera.eye: expected a finite number, got nan"),
    ("eye = [0.25, -1.9, 0.85]", "eye = [inf, -1.9, 0.85]", "7:1: error: camera.eye: expected a finite number, got inf"),
    ("direction = [0.45, -0.35, 0.82]", "direction = [0.45, -inf, 0.82]", "17:1: error: light.direction: expected a finite number, got -inf"),
    ("uv_scale = [3.0, 3.0]", "uv_scale = [0.0, 3.0]", "14:1: error: quad.uv_scale: must not be 0"),
    ("ambient = 0.15", "ambient = nan", "33:1: error: uniforms.ambient: expected a finite number, got nan"),
    ("ambient = 0.15", "ambient = 0.15\nnosuch = 1.0", "34:1: error: uniforms.nosuch: normal_map.frag has no uniform 'nosuch'"),
    ('tsL = "tangent_light"\n', "", "35:1: error: varying 'tsL' (vec3) of normal_map.frag has no source"),
    ('tsL = "tangent_light"', 'tsL = "moon"', "37:1: error: varyings.tsL: unknown value 'moon'"),
    ('generator = "bricks"', 'path = "notimage.png"', "20:1: error: textures.normalBumpMap.path: 'notimage.png': not a valid image"),
    ('generator = "bricks"', 'path = "npot.png"', "'npot.png': image is 100×64; width and height must be powers of two"),
    ('generator = "bricks"', 'path = "trunc.png"', "'trunc.png': not a valid image"),
    ('generator = "bricks"', 'path = "missing.png"', "'missing.png': no such file"),
    ('generator = "bricks"', 'path = "folder.png"', "'folder.png': is a folder, expected an image file"),
    ('generator = "bricks"', 'generator = "bricks"\nseed = -1', "21:1: error: textures.normalBumpMap.seed: expected an integer in 0..4294967295, got -1"),
    ("fov_y = 45.0", "fov_y = " + "9" * 400, "10:1: error: camera.fov_y: expected a number within +-3.403e+38 (float32), got 9999999999...999999 (400 digits)"),
    ("eye = [0.25, -1.9, 0.85]", "eye = [1e39, -1.9, 0.85]", "7:1: error: camera.eye: expected a number within +-3.403e+38 (float32), got 1e+39"),
    ("ambient = 0.15", "ambient = " + "1" * 60, "33:1: error: uniforms.ambient: expected a number within +-3.403e+38 (float32)"),
    ("resolution = [16, 16]", "resolution = [8192, 8192]", "4:1: error: resolution: 8192x8192 is 67.1M pixels, which would need about 9,600 MiB; scenes are limited to 8.4M pixels (--max-pixels N raises the limit)"),
]


@pytest.fixture
def scene_dir(tmp_path):
    (tmp_path / "notimage.png").write_text("not an image")
    Image.new("RGBA", (100, 64)).save(tmp_path / "npot.png")
    Image.new("RGBA", (64, 64), (1, 2, 3, 4)).save(tmp_path / "full.png")
    data = (tmp_path / "full.png").read_bytes()
    (tmp_path / "trunc.png").write_bytes(data[: len(data) // 2])
    (tmp_path / "folder.png").mkdir()
    return tmp_path


@pytest.mark.parametrize("old, new, expected", SCENE_CASES)
@pytest.mark.parametrize("command", ["run", "render", "budget --scene"])
def test_bad_scene_gets_a_located_error(scene_dir, capsys, old, new, expected, command):
    path = scene(scene_dir, old, new)
    code, _, err = smcheck(capsys, *command.split(), path)
    assert code == 1
    assert f"{path}:" in err and expected in err, err


def test_texture_image_too_large_is_refused_not_a_crash(tmp_path, capsys):
    Image.new("L", (16384, 16384)).save(tmp_path / "huge.png")  # past Pillow's decompression-bomb limit
    path = scene(tmp_path, 'generator = "bricks"', 'path = "huge.png"')
    code, _, err = smcheck(capsys, "budget", "--scene", path)
    assert code == 1 and "20:1: error: textures.normalBumpMap.path: 'huge.png': image is too large" in err


@pytest.mark.parametrize("data, expected", [
    (b"\xff\xfe\x00garbage", ":1:1: error: not UTF-8 text: byte 0xff"),
    (b"", ":1:1: error: missing required key 'shader'"),
])
def test_binary_or_empty_scene_file(tmp_path, capsys, data, expected):
    path = tmp_path / "s.toml"
    path.write_bytes(data)
    code, _, err = smcheck(capsys, "run", path)
    assert code == 1 and f"{path}{expected}" in err


def test_scene_path_that_is_a_folder(tmp_path, capsys):
    (tmp_path / "s.toml").mkdir()
    code, _, err = smcheck(capsys, "run", tmp_path / "s.toml")
    assert code == 2 and err.strip() == f"smcheck: error: {tmp_path / 's.toml'}: is a folder, expected a scene file (.toml)"


def test_scene_shader_that_is_not_utf8_is_located(tmp_path, capsys):
    shader(tmp_path, b"\xff" + MAIN.encode(), "bad.frag")
    path = scene(tmp_path, "ps20/normal_map.frag", "bad.frag")
    code, _, err = smcheck(capsys, "run", path)
    assert code == 1 and f"{tmp_path / 'bad.frag'}:1:1: error: not UTF-8 text" in err


# ---------------------------------------------------------------- compare inputs
def _arrays(folder: Path) -> None:
    np.save(folder / "a4.npy", np.zeros((4, 4, 4), np.float32))
    np.save(folder / "a8.npy", np.zeros((8, 8, 4), np.float32))
    np.save(folder / "int.npy", np.zeros((4, 4, 4), np.int32))
    np.save(folder / "wide.npy", np.zeros((4, 4, 7), np.float32))
    np.save(folder / "empty.npy", np.zeros((0, 0, 4), np.float32))
    np.save(folder / "inf.npy", np.full((4, 4, 4), np.inf, np.float32))
    np.save(folder / "object.npy", np.array([{"a": 1}], dtype=object), allow_pickle=True)
    (folder / "pickle.npy").write_bytes(pickle.dumps({"a": 1}))
    np.savez(folder / "archive.npz", a=np.zeros((4, 4, 4), np.float32))
    (folder / "archive.npz").rename(folder / "archive.npy")
    (folder / "junk.npy").write_bytes(b"junk")
    header = np.lib.format.header_data_from_array_1_0(np.zeros((1, 1, 4), np.float32))
    with open(folder / "huge.npy", "wb") as f:  # a header claiming 149 GiB, and no data
        np.lib.format.write_array_header_1_0(f, {**header, "shape": (100000, 100000, 4)})
    (folder / "badheader.npy").write_bytes(b"\x93NUMPY\x01\x00\x16\x00{'descr': (((( }     \n")


@pytest.mark.parametrize("a, b, expected", [
    ("a4.npy", "int.npy", "int.npy: expected a float (height, width, 4) image, got int32 (4, 4, 4)"),
    ("wide.npy", "a4.npy", "wide.npy: expected a float (height, width, 4) image, got float32 (4, 4, 7)"),
    ("empty.npy", "empty.npy", "empty.npy: the image has no pixels (0x0)"),
    ("inf.npy", "a4.npy", "inf.npy: holds an infinite value at row 0 col 0"),
    ("object.npy", "a4.npy", "object.npy: not a readable .npy file (Object arrays cannot be loaded when allow_pickle=False)"),
    ("pickle.npy", "a4.npy", "pickle.npy: not a readable .npy file"),
    ("archive.npy", "a4.npy", "archive.npy: is an .npz archive"),
    ("junk.npy", "a4.npy", "junk.npy: not a readable .npy file"),
    ("a4.npy", "a8.npy", "image sizes differ: {tmp}/a4.npy is 4x4, {tmp}/a8.npy is 8x8"),
    ("a4.npy", "nothing.npy", "nothing.npy: no such file"),
    ("a4.npy", ".", ": is a folder, expected an .npy file"),
    ("huge.npy", "a4.npy", "huge.npy: the array (100000, 100000, 4) float32 would need 149.0 GiB; compare reads images up to 1 GiB"),
    ("badheader.npy", "a4.npy", "badheader.npy: not a readable .npy file (bad header: "),
])
def test_compare_bad_images(tmp_path, capsys, a, b, expected):
    _arrays(tmp_path)
    code, out, err = smcheck(capsys, "compare", tmp_path / a, tmp_path / b)
    assert code == 1 and out == ""
    assert err.startswith("smcheck: error: ") and expected.format(tmp=tmp_path) in err


def test_compare_never_unpickles(tmp_path, capsys, monkeypatch):
    _arrays(tmp_path)
    monkeypatch.setattr(pickle, "loads", lambda *a, **k: pytest.fail("unpickled a user file"))
    monkeypatch.setattr(pickle, "load", lambda *a, **k: pytest.fail("unpickled a user file"))
    assert smcheck(capsys, "compare", tmp_path / "object.npy", tmp_path / "pickle.npy")[0] == 1


def test_compare_json_with_an_infinite_difference_stays_json():
    from smcheck.compare import compare_images

    a = np.zeros((2, 2, 4), np.float32)
    b = a.copy()
    b[0, 0, 0] = np.inf
    data = finite_or_null(compare_images(a, b).to_json())
    assert data["max_abs"] is None and data["psnr_db"] is None and data["pixels"] == 4
    assert compare_images(b, b.copy()).max_abs == 0.0  # equal infinities do not differ


@pytest.mark.parametrize("spec, status, expected", [
    ("run:{tmp}/bad.toml", 1, "bad.toml:2:19: error: TOML syntax error"),
    ("run:{tmp}/nosuch.toml", 2, "smcheck: error: {tmp}/nosuch.toml: no such scene file"),
    ("run:{scene}@{tmp}/missing.frag", 1, "no such shader file"),
    ("run:{scene}@{tmp}", 1, "is a folder, expected a shader file"),
])
def test_compare_with_a_bad_run_spec(tmp_path, capsys, spec, status, expected):
    (tmp_path / "bad.toml").write_text('shader = "ps20/normal_map.frag"\nresolution = [4, 4\n')
    np.save(tmp_path / "a.npy", np.zeros((16, 16, 4), np.float32))
    args = [spec.format(tmp=tmp_path, scene=scene(tmp_path)), tmp_path / "a.npy"]
    code, _, err = smcheck(capsys, "compare", *args)
    assert code == status and expected.format(tmp=tmp_path) in err


# ---------------------------------------------------------------- output paths
@pytest.fixture
def outputs(tmp_path):
    """A scene, an image, a user file that must survive, a regular file used as a 'folder'."""
    np.save(tmp_path / "a.npy", np.zeros((16, 16, 4), np.float32))
    (tmp_path / "keep.png").write_bytes(b"precious")
    (tmp_path / "afile").write_text("x")
    (tmp_path / "adir").mkdir()
    return tmp_path


OUTPUT_CASES = [
    ("{tmp}/no/such/x.png", "folder {tmp}/no/such does not exist"),
    ("{tmp}/adir", "is a folder, expected a file name"),
    ("{tmp}/afile/x.png", "{tmp}/afile is a file, not a folder"),
    ("/proc/smcheck-x.png", "cannot write into /proc: "),
]


@pytest.mark.parametrize("target, expected", OUTPUT_CASES)
@pytest.mark.parametrize("command", [
    ["run", "{scene}", "-o", "{tmp}/keep.png", "--npy"],
    ["run", "{scene}", "--heatmap"],
    ["render", "{scene}", "-o"],
    ["compare", "{tmp}/a.npy", "{tmp}/a.npy", "--diff"],
    ["demo", "--size", "16", "-o"],
])
def test_unwritable_outputs_fail_before_any_work_and_keep_files(outputs, capsys, target, expected, command):
    before = sorted(p.name for p in outputs.iterdir())
    argv = [a.format(tmp=outputs, scene=scene(outputs, name="s.toml")) for a in command + [target]]
    code, out, err = smcheck(capsys, *argv)
    assert code == 1 and out == ""
    assert len(err.splitlines()) == 1
    assert err.startswith(f"smcheck: error: {target.format(tmp=outputs)}: {expected.format(tmp=outputs)}")
    assert (outputs / "keep.png").read_bytes() == b"precious"
    assert sorted(p.name for p in outputs.iterdir()) == sorted(before + ["s.toml"])


def test_a_write_that_fails_midway_replaces_none_of_the_outputs(outputs, capsys, monkeypatch):
    """The PNG is written, the .npy write fails (disk full): the user's PNG must stay as it was."""
    def disk_full(image):
        def write(tmp):
            raise OSError(28, "No space left on device")
        return write

    monkeypatch.setattr(output, "npy_writer", disk_full)
    path = scene(outputs, name="s.toml")
    code, _, err = smcheck(capsys, "run", path, "-o", outputs / "keep.png", "--npy", outputs / "x.npy")
    assert code == 1 and err.strip().endswith("x.npy: cannot write: No space left on device")
    assert (outputs / "keep.png").read_bytes() == b"precious"
    assert not (outputs / "x.npy").exists() and not [p for p in outputs.iterdir() if p.name.startswith(".")]


@pytest.mark.parametrize("option, name", [("-o", "out"), ("-o", "out.jpeg"), ("--npy", "x.png"), ("--heatmap", "h")])
def test_output_names_of_the_wrong_type_are_usage_errors_before_any_work(outputs, capsys, option, name):
    code, out, err = smcheck(capsys, "run", scene(outputs, name="s.toml"), option, outputs / name)
    assert code == 2 and out == "" and "expected a ." in err and not (outputs / name).exists()


def test_max_pixels_lets_a_larger_scene_run(tmp_path, capsys):
    path = scene(tmp_path, "resolution = [16, 16]", "resolution = [64, 32]")
    code, _, err = smcheck(capsys, "run", path, "--max-pixels", "1000")
    assert code == 1 and "64x32 is 2048 pixels" in err and "limited to 1000 pixels" in err
    code, _, err = smcheck(capsys, "run", path, "--max-pixels", "4096")
    assert code == 0, err


def test_max_pixels_of_one_call_does_not_leak_into_the_next(tmp_path, capsys):
    path = scene(tmp_path, "resolution = [16, 16]", "resolution = [64, 32]")
    assert smcheck(capsys, "run", path, "--max-pixels", "10")[0] == 1
    code, _, err = smcheck(capsys, "run", path)
    assert code == 0, err


def test_successful_run_replaces_the_file(outputs, capsys):
    code, _, _ = smcheck(capsys, "run", scene(outputs, name="s.toml"), "-o", outputs / "keep.png")
    assert code == 0 and Image.open(outputs / "keep.png").size == (16, 16)


def test_stress_and_bench_check_their_outputs_first(outputs, capsys):
    code, _, err = smcheck(capsys, "stress", "--json", outputs / "afile" / "r.json")
    assert code == 1 and "afile is a file, not a folder" in err
    code, _, err = smcheck(capsys, "bench", "--plots", outputs / "afile" / "plots")
    assert code == 1 and "afile is a file, not a folder" in err


# ---------------------------------------------------------------- internal errors
def _crash(*args, **kwargs):
    raise ZeroDivisionError("forced for the test")


def test_internal_error_is_one_line_and_a_hint(tmp_path, capsys, monkeypatch):
    from smcheck.frontend import load as frontend

    monkeypatch.setattr(frontend, "compile_source", _crash)
    monkeypatch.delenv("SMCHECK_TRACEBACK", raising=False)
    code, _, err = smcheck(capsys, "parse", shader(tmp_path, MAIN))
    assert code == 3
    assert err.splitlines() == ["smcheck: internal error: ZeroDivisionError: forced for the test",
                                "smcheck: this is a bug in smcheck; rerun with SMCHECK_TRACEBACK=1 to see where"]


@pytest.mark.parametrize("value, shown", [("1", True), ("0", False)])
def test_smcheck_traceback_shows_where(tmp_path, capsys, monkeypatch, value, shown):
    from smcheck.frontend import load as frontend

    monkeypatch.setattr(frontend, "compile_source", _crash)
    monkeypatch.setenv("SMCHECK_TRACEBACK", value)
    code = main(["parse", str(shader(tmp_path, MAIN))])
    err = capsys.readouterr().err
    assert code == 3 and ("Traceback" in err) == shown
    assert ("in _crash" in err) == shown


def test_no_traceback_as_a_real_process(tmp_path):
    """The whole program, not just main(): a bad scene and a missing file exit cleanly."""
    bad = tmp_path / "bad.toml"
    bad.write_text('shader = "ps20/normal_map.frag"\ncamera = 3\n')
    for argv, code in ((["run", str(bad)], 1), (["parse", str(tmp_path / "nope.frag")], 2), ([], 2)):
        done = subprocess.run([sys.executable, "-m", "smcheck", *argv], capture_output=True, text=True, cwd=ROOT)
        assert done.returncode == code and "Traceback" not in done.stderr and done.stderr.strip()


# ---------------------------------------------------------------- bugs in modules owned by others
def test_a_long_flat_sum_parses(tmp_path, capsys):
    text = "void main() { float x = " + " + ".join(["1.0"] * 500) + "; gl_FragColor = vec4(x); }\n"
    code, _, err = smcheck(capsys, "parse", shader(tmp_path, text))
    assert code == 0, err


def test_input_block_message_names_in(tmp_path, capsys):
    text = "#version 330\nin V { vec2 uv; } v;\nout vec4 c;\nvoid main() { c = vec4(v.uv, 0.0, 1.0); }\n"
    code, _, err = smcheck(capsys, "parse", shader(tmp_path, text))
    assert code == 1 and "('in Name {" in err


def test_unsupported_block_gives_one_error(tmp_path, capsys):
    text = "#version 330\nout vec4 c;\nin B { vec4 v; } b;\nvoid main() { c = b.v; }\n"
    code, _, err = smcheck(capsys, "parse", shader(tmp_path, text))
    assert code == 1 and err.count("error:") == 1, err


def test_huge_local_array_is_refused_quickly(tmp_path):
    path = shader(tmp_path, "#version 120\nvoid main() { float a[100000000]; a[0] = 1.0; gl_FragColor = vec4(a[0]); }\n")
    try:
        done = subprocess.run([sys.executable, "-m", "smcheck", "budget", str(path)], capture_output=True,
                              text=True, cwd=ROOT, timeout=10)
    except subprocess.TimeoutExpired:
        pytest.fail("budget did not finish in 10 s")
    assert done.returncode == 1 and f"{path}:2:" in done.stderr


def test_a_long_flat_expression_is_counted_not_an_internal_error(tmp_path, capsys):
    """Lowering follows a 3000-term sum (the front end only limits real nesting).  The terms
    differ, so no identity shortens the sum (3000 x uv.x is one mul)."""
    shader = tmp_path / "sum.frag"
    shader.write_text("varying vec2 uv; void main() { float x = "
                      + " + ".join(f"fract(uv.x * {k + 1}.5)" for k in range(3000)) + "; gl_FragColor = vec4(x); }\n")
    code, out, err = smcheck(capsys, "budget", "--profile", "ps_3_0", shader)
    assert code == 1 and re.search(r"too many instruction slots in total: \d{4,} > 512", err) and "internal" not in err
