"""The result cache of ``smcheck budget`` (smcheck/cache.py): same answers warm and cold, never
stale, silently ignored when broken, off on request."""

from __future__ import annotations

import contextlib
import io
import os
import subprocess
import sys
from pathlib import Path

import pytest

from smcheck import cache
from smcheck.cli import main

SHADER = """#version 110
uniform sampler2D tex;
varying vec2 uv;
void main() { gl_FragColor = texture2D(tex, uv) * 0.5; }
"""


@pytest.fixture
def cache_dir(tmp_path, monkeypatch) -> Path:
    folder = tmp_path / "cache"
    monkeypatch.setenv("SMCHECK_CACHE_DIR", str(folder))
    monkeypatch.delenv("SMCHECK_NO_CACHE", raising=False)
    return folder


@pytest.fixture
def shader(tmp_path) -> Path:
    path = tmp_path / "a.frag"
    path.write_text(SHADER)
    return path


def budget(*args: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["budget", "--no-config", "--format", "json", *args])
    return code, out.getvalue(), err.getvalue()


def entries(folder: Path) -> list[Path]:
    return sorted(folder.rglob("*.pickle")) if folder.exists() else []


def test_warm_run_answers_like_a_cold_one(cache_dir, shader):
    cold = budget("--no-cache", str(shader))
    assert entries(cache_dir) == []
    first = budget(str(shader))
    assert len(entries(cache_dir)) == 1
    assert budget(str(shader)) == first == cold


def test_an_edit_or_another_option_is_a_new_result(cache_dir, shader):
    before = budget(str(shader))
    shader.write_text(SHADER.replace("* 0.5", "* 0.5 + vec4(sin(uv.x))"))
    after = budget(str(shader))
    assert after != before and after == budget("--no-cache", str(shader))
    assert budget("--profile", "ps_2_0", str(shader)) == budget("--no-cache", "--profile", "ps_2_0", str(shader))
    assert budget("-DX=1", str(shader)) == budget("--no-cache", "-DX=1", str(shader))
    assert len(entries(cache_dir)) == 4


def test_an_error_result_is_cached_and_stays_located(cache_dir, tmp_path):
    bad = tmp_path / "bad.frag"
    bad.write_text("void main() { gl_FragColor = vec4(undeclared); }\n")
    cold = budget("--no-cache", str(bad))
    assert cold[0] == 1 and f"{bad}:1:" in cold[2]
    assert budget(str(bad)) == cold == budget(str(bad))


def test_a_corrupt_entry_is_ignored(cache_dir, shader):
    expected = budget(str(shader))
    for entry in entries(cache_dir):
        entry.write_bytes(b"not a pickle")
    assert budget(str(shader)) == expected
    for entry in entries(cache_dir):
        entry.write_bytes(entry.read_bytes()[:20])  # truncated
    assert budget(str(shader)) == expected


def test_an_unusable_cache_folder_is_ignored(tmp_path, monkeypatch, shader):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    monkeypatch.setenv("SMCHECK_CACHE_DIR", str(blocker))  # a file: no folder can be made there
    monkeypatch.delenv("SMCHECK_NO_CACHE", raising=False)
    assert budget(str(shader)) == budget("--no-cache", str(shader))


def test_the_environment_turns_it_off_and_xdg_places_it(tmp_path, monkeypatch, shader):
    monkeypatch.delenv("SMCHECK_CACHE_DIR", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    monkeypatch.setenv("SMCHECK_NO_CACHE", "1")
    budget(str(shader))
    assert entries(tmp_path / "xdg") == []
    monkeypatch.delenv("SMCHECK_NO_CACHE")
    assert cache.cache_dir() == tmp_path / "xdg" / "smcheck"
    budget(str(shader))
    assert len(entries(tmp_path / "xdg" / "smcheck")) == 1


def test_no_cache_does_not_leak_into_the_next_call(cache_dir, shader):
    budget("--no-cache", str(shader))
    assert cache.enabled()


def test_the_tool_fingerprint_follows_the_package(monkeypatch, tmp_path):
    package = tmp_path / "pkg"
    package.mkdir()
    (package / "a.py").write_text("x = 1\n")
    monkeypatch.setattr(cache, "PACKAGE", package)
    cache.tool_fingerprint.cache_clear()
    try:
        before = cache.tool_fingerprint()
        (package / "a.py").write_text("x = 22\n")
        cache.tool_fingerprint.cache_clear()
        assert cache.tool_fingerprint() != before
    finally:
        cache.tool_fingerprint.cache_clear()


def test_a_warm_run_loads_no_front_end(cache_dir, shader):
    budget(str(shader))
    probe = ("import contextlib, io, sys; import smcheck.cli\n"
             "with contextlib.redirect_stdout(io.StringIO()):\n"
             f"    smcheck.cli.main(['budget', '--no-config', {str(shader)!r}])\n"
             "print(sorted(m for m in sys.modules if m.split('.')[0] == 'lark' or m.startswith('smcheck.frontend.typecheck')))")
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True,
                         env={**os.environ, "SMCHECK_CACHE_DIR": str(cache_dir)})
    assert out.stdout.strip() == "[]"


def parse(*args: str) -> tuple[int, str, str]:
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = main(["parse", "--no-config", *args])
    return code, out.getvalue(), err.getvalue()


def test_parse_results_are_cached_too_but_not_the_ast(cache_dir, shader, tmp_path):
    bad = tmp_path / "bad.frag"
    bad.write_text("void main() { gl_FragColor = vec4(1.0) }\n")
    cold = [parse("--no-cache", str(shader)), parse("--no-cache", str(bad)),
            parse("--no-cache", "--format", "json", str(shader), str(bad))]
    assert entries(cache_dir) == []
    for _ in range(2):
        assert [parse(str(shader)), parse(str(bad)), parse("--format", "json", str(shader), str(bad))] == cold
    assert len(entries(cache_dir)) == 2
    assert cold[0][1].startswith(f"{shader}: ok (GLSL 110)") and cold[1][0] == 1 and f"{bad}:1:" in cold[1][2]
    assert parse("--dump", "ast", str(shader)) == parse("--no-cache", "--dump", "ast", str(shader))
    assert len(entries(cache_dir)) == 2
