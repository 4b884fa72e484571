"""Shipped shaders are named ``smcheck:<path>`` outside the package, and those names work as input."""

import json

from smcheck.cli import main
from smcheck.diagnostics import Span
from smcheck import shipped
from smcheck.shipped import display_path, resolve_name, shipped_dir


def test_names_outside_the_working_folder_use_the_package_prefix(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    shipped = shipped_dir() / "ps30" / "steep_parallax.frag"
    assert display_path(shipped) == "smcheck:ps30/steep_parallax.frag"
    assert str(Span(str(shipped), 3, 5)) == "smcheck:ps30/steep_parallax.frag:3:5"
    assert display_path(tmp_path / "mine.frag") == "mine.frag"
    assert display_path("../elsewhere/x.frag") == "../elsewhere/x.frag"  # as the user wrote it


def test_names_inside_a_checkout_stay_relative(monkeypatch):
    monkeypatch.setattr(shipped, "installed", lambda: False)
    monkeypatch.chdir(shipped_dir().parent)
    assert display_path(shipped_dir() / "ps20" / "normal_map.frag") == f"{shipped_dir().name}/ps20/normal_map.frag"


def test_an_installed_copy_inside_the_working_folder_still_uses_the_prefix(monkeypatch):
    """A project's own .venv lies inside its folder: its shaders are not the project's files."""
    monkeypatch.setattr(shipped, "installed", lambda: True)
    monkeypatch.chdir(shipped_dir().parent)
    assert display_path(shipped_dir() / "ps20" / "normal_map.frag") == "smcheck:ps20/normal_map.frag"


def test_prefixed_names_resolve_to_the_installed_files():
    assert resolve_name("smcheck:ps20/normal_map.frag") == shipped_dir() / "ps20" / "normal_map.frag"
    assert resolve_name("ps20/normal_map.frag").as_posix() == "ps20/normal_map.frag"


def test_budget_reports_and_accepts_prefixed_names(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["budget", "--format", "json"]) in (0, 1)
    files = {r["file"] for r in json.loads(capsys.readouterr().out)["results"]}
    assert "smcheck:ps30/steep_parallax.frag" in files and not any(str(shipped_dir()) in f for f in files)
    assert main(["budget", "smcheck:ps20/normal_map.frag"]) == 0
    assert capsys.readouterr().out.startswith("smcheck:ps20/normal_map.frag: ps_2_0")


def test_a_scene_may_name_its_shader_with_the_prefix(tmp_path, monkeypatch, capsys):
    scene = (shipped_dir() / "scenes" / "normal_map.toml").read_text()
    scene = scene.replace('shader = "ps20/normal_map.frag"', 'shader = "smcheck:ps20/normal_map.frag"')
    assert "smcheck:ps20" in scene
    (tmp_path / "s.toml").write_text(scene)
    monkeypatch.chdir(tmp_path)
    assert main(["budget", "--scene", "s.toml"]) in (0, 1)
    assert "smcheck:ps20/normal_map.frag" in capsys.readouterr().out


def test_scene_commands_accept_prefixed_scene_names(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["budget", "--scene", "smcheck:scenes/normal_map.toml"]) in (0, 1)
    assert "smcheck:ps20/normal_map.frag" in capsys.readouterr().out
