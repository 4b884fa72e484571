"""Issue 14, item 3: a scene reads only files inside its own folder, the shipped shaders or a
folder the user allowed (``--allow-path``, ``allow_paths``); never a FIFO or device; and error
excerpts never quote a file that is not a shader source."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from cliutil import smcheck

ROOT = Path(__file__).resolve().parent.parent
SCENE_TEXT = (ROOT / "shaders" / "scenes" / "normal_map.toml").read_text().replace(
    "resolution = [512, 512]", "resolution = [8, 8]")
SECRET = "root:x:0:0:secret-line\n"



def scene_with(folder: Path, shader: str | None = None, texture: str | None = None) -> Path:
    text = SCENE_TEXT
    if shader is not None:
        text = text.replace('shader = "ps20/normal_map.frag"', f'shader = "{shader}"')
    if texture is not None:
        text = text.replace('generator = "bricks"', f'path = "{texture}"')
    folder.mkdir(parents=True, exist_ok=True)
    path = folder / "scene.toml"
    path.write_text(text)
    return path


@pytest.fixture
def outside(tmp_path: Path) -> Path:
    """A folder beside the scene's, holding a non-shader file and a .frag and a .png."""
    folder = tmp_path / "outside"
    folder.mkdir()
    (folder / "passwd").write_text(SECRET)
    (folder / "a.frag").write_text((ROOT / "shaders" / "ps20" / "normal_map.frag").read_text())
    from PIL import Image

    Image.new("RGBA", (4, 4)).save(folder / "t.png")
    return folder


@pytest.mark.parametrize("name", ["ABSOLUTE", "../outside/a.frag", "../../outside/../outside/a.frag"])
def test_a_shader_outside_the_scene_folder_is_refused_at_the_key(tmp_path, capsys, outside, name):
    name = str(outside / "a.frag") if name == "ABSOLUTE" else name
    path = scene_with(tmp_path / "scenes" / "deep" if name.startswith("../../") else tmp_path / "scenes", shader=name)
    code, _, err = smcheck(capsys, "run", path)
    assert code == 1
    assert f"{path}:2:1: error: shader: {name!r}: " in err and "lies outside the scene's folder" in err and "--allow-path" in err


def test_a_link_pointing_out_of_the_folder_is_refused(tmp_path, capsys, outside):
    folder = tmp_path / "scenes"
    folder.mkdir()
    (folder / "link.frag").symlink_to(outside / "passwd")
    code, _, err = smcheck(capsys, "run", scene_with(folder, shader="link.frag"))
    assert code == 1 and "lies outside" in err and "secret-line" not in err


def test_allow_path_lets_the_scene_read_that_folder(tmp_path, capsys, outside):
    path = scene_with(tmp_path / "scenes", shader="../outside/a.frag", texture="../outside/t.png")
    assert smcheck(capsys, "run", path)[0] == 1
    code, out, err = smcheck(capsys, "run", "--allow-path", outside, path)
    assert code == 0, err


def test_configuration_allow_paths_lets_the_scene_read_that_folder(tmp_path, capsys, outside, monkeypatch):
    path = scene_with(tmp_path / "scenes", shader="../outside/a.frag")
    (tmp_path / "smcheck.toml").write_text('allow_paths = ["outside"]\n')
    monkeypatch.chdir(tmp_path)
    code, _, err = smcheck(capsys, "run", path)
    assert code == 0, err


def test_allow_path_must_name_a_folder(tmp_path, capsys):
    code, _, err = smcheck(capsys, "run", "--allow-path", tmp_path / "nosuch", scene_with(tmp_path))
    assert code == 2 and "--allow-path" in err and "no such folder" in err


def test_a_texture_outside_the_scene_folder_is_refused_at_its_key(tmp_path, capsys, outside):
    path = scene_with(tmp_path / "scenes", texture="../outside/t.png")
    code, _, err = smcheck(capsys, "run", path)
    assert code == 1 and f"{path}:20:1: error: textures.normalBumpMap.path: '../outside/t.png': " in err


@pytest.mark.parametrize("key", ["shader", "texture"])
def test_a_fifo_is_refused_without_being_opened(tmp_path, capsys, key):
    """Opening a FIFO blocks until a writer comes: the check must stat, never open."""
    folder = tmp_path / "scenes"
    folder.mkdir()
    os.mkfifo(folder / "pipe.frag")
    os.mkfifo(folder / "pipe.png")
    path = scene_with(folder, **({"shader": "pipe.frag"} if key == "shader" else {"texture": "pipe.png"}))
    code, _, err = smcheck(capsys, "run", path)
    assert code == 1 and "is not a regular file" in err and "E-scene-access" not in err


def test_a_device_is_refused(tmp_path, capsys):
    folder = tmp_path / "scenes"
    code, _, err = smcheck(capsys, "run", "--allow-path", "/dev", scene_with(folder, shader="/dev/zero"))
    assert code == 1 and "'/dev/zero': is not a regular file" in err


def test_an_allowed_file_that_is_not_a_shader_is_never_quoted(tmp_path, capsys, outside):
    """A syntax error in a "shader" that is really a password file names the place, not the line."""
    path = scene_with(tmp_path / "scenes", shader=str(outside / "passwd"))
    code, _, err = smcheck(capsys, "run", "--allow-path", outside, path)
    assert code == 1 and f"{outside / 'passwd'}:1:1: error:" in err
    assert "secret-line" not in err


def test_the_shipped_shaders_stay_readable(tmp_path, capsys):
    code, _, err = smcheck(capsys, "run", scene_with(tmp_path, shader="smcheck:ps20/normal_map.frag"))
    assert code == 0, err
