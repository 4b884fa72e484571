"""``[tool.smcheck]`` / ``smcheck.toml``: discovery, precedence against the command line, and
located errors for a bad configuration (docs/ci.md)."""

from __future__ import annotations

import json

import pytest

from smcheck.config import CONFIG_NAME, find_config, load_config
from cliutil import smcheck, write

#: Fits ps_3_0 but not ps_2_0 once BIG is defined (3 x sin of a vec4: 111 arithmetic slots).
SHADER = """varying vec2 uv;
void main() {
    vec4 v = vec4(uv, 0.0, 1.0);
#if BIG
    v = sin(v * 1.5 + 0.25);
    v = sin(v * 2.5 + 0.25);
    v = sin(v * 3.5 + 0.25);
    v = sin(v * 4.5 + 0.25);
    v = sin(v * 5.5 + 0.25);
    v = sin(v * 6.5 + 0.25);
    v = sin(v * 7.5 + 0.25);
    v = sin(v * 8.5 + 0.25);
    v = sin(v * 9.5 + 0.25);
    v = sin(v * 10.5 + 0.25);
#endif
    gl_FragColor = v;
}
"""



@pytest.fixture
def project(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    return tmp_path



def budget_json(capsys, *argv) -> tuple[int, list[dict]]:
    code, out, _ = smcheck(capsys, "budget", "--format", "json", *argv)
    return code, json.loads(out)["results"]


# ---------------------------------------------------------------- discovery
def test_smcheck_toml_is_found_from_a_sub_folder(project, monkeypatch):
    write(project, CONFIG_NAME, 'profile = "ps_2_0"\n')
    (project / "a" / "b").mkdir(parents=True)
    monkeypatch.chdir(project / "a" / "b")
    assert find_config() == (project / CONFIG_NAME).resolve()


def test_pyproject_counts_only_with_a_tool_smcheck_table(project):
    write(project, "pyproject.toml", '[tool.smcheck]\nprofile = "ps_2_0"\n')
    write(project, "pkg/pyproject.toml", '[project]\nname = "pkg"\n[tool.ruff]\nline-length = 100\n')
    assert find_config(project / "pkg") == (project / "pyproject.toml").resolve()
    assert load_config(project / "pyproject.toml").profiles == ("ps_2_0",)


def test_smcheck_toml_wins_over_pyproject_in_the_same_folder(project):
    write(project, "pyproject.toml", '[tool.smcheck]\nprofile = "ps_2_0"\n')
    write(project, CONFIG_NAME, 'profile = "ps_2_b"\n')
    assert find_config(project) == (project / CONFIG_NAME).resolve()


def test_no_configuration_leaves_the_defaults(project, capsys):
    write(project, "s.frag", SHADER)
    code, (result,) = budget_json(capsys, "s.frag")
    assert code == 0 and result["profile"] == "ps_3_0"


# ---------------------------------------------------------------- precedence
def test_the_configured_profile_is_the_default(project, capsys):
    write(project, CONFIG_NAME, 'profile = "ps_2_0"\n')
    write(project, "s.frag", SHADER)
    write(project, "c.frag", "// smcheck: profile=ps_2_b\n" + SHADER)
    write(project, "ps30/f.frag", SHADER)
    code, results = budget_json(capsys, "s.frag", "c.frag", "ps30/f.frag")
    assert [r["profile"] for r in results] == ["ps_2_0", "ps_2_b", "ps_3_0"]  # comment and folder say more
    assert "s.frag: ps_2_0 (from the configuration)" in smcheck(capsys, "budget", "s.frag")[1]


def test_an_override_beats_the_comment_and_the_command_line_beats_both(project, capsys):
    write(project, CONFIG_NAME, '[overrides."legacy/*.frag"]\nprofile = "ps_2_a"\n')
    write(project, "legacy/c.frag", "// smcheck: profile=ps_2_b\n" + SHADER)
    assert [r["profile"] for r in budget_json(capsys, "legacy")[1]] == ["ps_2_a"]
    assert [r["profile"] for r in budget_json(capsys, "legacy", "--profile", "ps_3_0")[1]] == ["ps_3_0"]


def test_later_overrides_win_and_globs_without_a_slash_match_names(project, capsys):
    write(project, CONFIG_NAME, '[overrides."*.frag"]\nprofile = "ps_2_a"\n[overrides."deep/*"]\nprofile = "ps_2_b"\n')
    write(project, "deep/er/x.frag", SHADER)
    write(project, "y.frag", SHADER)
    assert [r["profile"] for r in budget_json(capsys, "deep", "y.frag")[1]] == ["ps_2_b", "ps_2_a"]


def test_a_list_of_profiles_checks_each(project, capsys):
    write(project, CONFIG_NAME, 'profile = ["ps_2_0", "ps_3_0"]\ndefines = { BIG = 1 }\n')
    write(project, "s.frag", SHADER)
    code, results = budget_json(capsys, "s.frag")
    assert code == 1 and [(r["profile"], r["fits"]) for r in results] == [("ps_2_0", False), ("ps_3_0", True)]


def test_defines_merge_and_minus_d_wins(project, capsys):
    write(project, CONFIG_NAME, 'profile = "ps_2_0"\ndefines = { BIG = 1 }\n[overrides."small/*"]\ndefines = { BIG = 0 }\n')
    write(project, "s.frag", SHADER)
    write(project, "small/t.frag", SHADER)
    code, results = budget_json(capsys, "s.frag", "small/t.frag")
    assert code == 1 and [r["fits"] for r in results] == [False, True]
    code, results = budget_json(capsys, "s.frag", "-D", "BIG=0")
    assert code == 0 and results[0]["fits"]


def test_format_from_the_configuration_and_the_option_wins(project, capsys):
    write(project, CONFIG_NAME, 'format = "github"\nprofile = "ps_2_0"\ndefines = { BIG = 1 }\n')
    write(project, "s.frag", SHADER)
    out = smcheck(capsys, "budget", "s.frag")[1]
    assert out.startswith("::error file=s.frag,line=2,col=6,")
    assert smcheck(capsys, "budget", "s.frag", "--format", "text")[1].startswith("s.frag: ps_2_0")


def test_paths_and_exclude(project, capsys, monkeypatch):
    write(project, CONFIG_NAME, 'paths = ["shaders"]\nexclude = ["shaders/vendor", "*.glsl"]\n')
    write(project, "shaders/a.frag", SHADER)
    write(project, "shaders/vendor/v.frag", "not a shader")
    write(project, "shaders/inc.glsl", "not a shader either")
    (project / "sub").mkdir()
    monkeypatch.chdir(project / "sub")  # the paths are the configuration's, not the working folder's
    code, out, err = smcheck(capsys, "budget")
    assert code == 0 and out.startswith("../shaders/a.frag: ps_3_0") and "1 shader:" in out
    assert "smcheck: note: 2 files skipped by 'exclude' in ../smcheck.toml" in err
    code, out, _ = smcheck(capsys, "parse", "../shaders/vendor/v.frag")  # named files too (pre-commit)
    assert code == 0 and out == ""


def test_configured_ignores_apply_to_their_files(project, capsys):
    write(project, CONFIG_NAME, 'profile = "ps_2_0"\ndefines = { BIG = 1 }\n'
          '[overrides."old/*"]\nignore = ["E-budget-arithmetic", "E-budget-total", "E-budget-executed-max"]\n')
    write(project, "old/s.frag", SHADER)
    write(project, "new/s.frag", SHADER)
    code, results = budget_json(capsys, "old", "new")
    assert code == 1 and [r["fits"] for r in results] == [True, False]
    assert results[0]["diagnostics"] == []


def test_config_and_no_config(project, capsys):
    write(project, CONFIG_NAME, 'profile = "ps_9_9"\n')
    write(project, "other.toml", 'profile = "ps_2_b"\n')
    write(project, "s.frag", SHADER)
    assert smcheck(capsys, "budget", "s.frag")[0] == 2
    assert budget_json(capsys, "s.frag", "--no-config")[1][0]["profile"] == "ps_3_0"
    assert budget_json(capsys, "s.frag", "--config", "other.toml")[1][0]["profile"] == "ps_2_b"
    code, _, err = smcheck(capsys, "budget", "s.frag", "--config", "missing.toml")
    assert code == 2 and err.strip() == "smcheck: error: --config missing.toml: no such file"
    code, _, err = smcheck(capsys, "budget", "s.frag", "--config", "other.toml", "--no-config")
    assert code == 2 and "not allowed with argument" in err


# ---------------------------------------------------------------- bad configuration
@pytest.mark.parametrize("text, where, message", [
    ('format = "text"\ncolour = 1\n', "2:1", "colour: unknown key 'colour'"),
    ('profile = "ps_4_0"\n', "1:1", "profile: unknown profile 'ps_4_0' (known: ps_2_0, ps_2_a, ps_2_b, ps_3_0)"),
    ("profile = 3\n", "1:1", "profile: expected a profile name or an array of them, got the number 3"),
    ('format = "xml"\n', "1:1", "format: expected one of text, json, sarif, github, markdown, got 'xml'"),
    ("defines = { A = true }\n", "1:1", "defines: A: expected a string or a number, got true"),
    ('paths = "shaders"\n', "1:1", "paths: expected an array of strings, got 'shaders'"),
    ('\n[overrides."a/*"]\nprofile = "ps_2_0"\n[overrides."b/*"]\n  profil = "ps_2_0"\n', "5:3",
     "overrides.\"b/*\".profil: unknown key 'profil' (did you mean 'profile'?)"),
    ('profile = "ps_2_0"\nformat = \n', "2:10", "TOML syntax error: Invalid value"),
])
def test_bad_configuration_is_a_located_error_and_exit_2(project, capsys, text, where, message):
    write(project, CONFIG_NAME, text)
    write(project, "s.frag", SHADER)
    for verb in ("budget", "parse"):
        code, out, err = smcheck(capsys, verb, "s.frag")
        assert code == 2 and out == ""
        assert err.startswith(f"{CONFIG_NAME}:{where}: error: {message}"), err


def test_errors_in_pyproject_name_the_full_key_at_its_line(project, capsys, monkeypatch):
    write(project, "pyproject.toml", '[project]\nname = "x"\n\n[tool.smcheck]\nprofile = "ps_2_0"\nformats = "sarif"\n')
    (project / "sub").mkdir()
    monkeypatch.chdir(project / "sub")
    write(project, "sub/s.frag", SHADER)
    code, _, err = smcheck(capsys, "budget", "s.frag")
    assert code == 2
    assert err.startswith("../pyproject.toml:6:1: error: tool.smcheck.formats: unknown key 'formats' (did you mean 'format'?)")
    assert 'formats = "sarif"' in err.splitlines()[1]  # the caret excerpt


def test_every_problem_is_reported_at_once(project, capsys):
    write(project, CONFIG_NAME, 'profile = "ps_4_0"\nformat = "xml"\n')
    err = smcheck(capsys, "budget", "x.frag")[2]
    assert f"{CONFIG_NAME}:1:1: error:" in err and f"{CONFIG_NAME}:2:1: error:" in err


def test_unknown_ignore_code_in_the_configuration_is_a_warning(project, capsys):
    write(project, CONFIG_NAME, 'ignore = ["W-qualifer"]\n')
    write(project, "s.frag", SHADER)
    code, _, err = smcheck(capsys, "budget", "s.frag")
    assert code == 0
    assert err.startswith(f"{CONFIG_NAME}:1:1: warning: unknown code 'W-qualifer' (did you mean 'W-qualifier'?)")


def test_a_configured_path_that_does_not_exist_names_the_configuration(project, capsys):
    write(project, CONFIG_NAME, 'paths = ["shaderz"]\n')
    code, _, err = smcheck(capsys, "budget")
    assert code == 2 and err.strip() == "smcheck: error: shaderz: no such file or directory ('paths' in smcheck.toml)"
