"""The CI side of ``smcheck budget`` / ``smcheck parse``: SARIF, GitHub annotations, Markdown,
suppression comments, the rule registry and the pre-commit hook (docs/ci.md)."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from smcheck import __version__
from smcheck.cli import build_parser
from smcheck.diagnostics import Diagnostic, Span
from smcheck.findings import escape_data, escape_property, format_github, format_sarif, markdown_cell
from smcheck.rules import BUDGET_RULES, RULES, budget_code
from cliutil import smcheck, write

ROOT = Path(__file__).resolve().parent.parent

#: 10 x sin of a vec4 (fxc's 9-instruction polynomial each): 103 arithmetic slots: over ps_2_0's 64 and its 96 in total, on 'main'.
OVERFLOW = """// smcheck: profile=ps_2_0
varying vec2 uv;
{above}void main() {{
    vec4 v = vec4(uv, 0.0, 1.0);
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
    gl_FragColor = v;
}}
"""
OVERRUNS = ["E-budget-arithmetic", "E-budget-total", "E-budget-executed-max"]
FITS = "varying vec2 uv;\nvoid main() { gl_FragColor = vec4(uv, 0.0, 1.0); }\n"



@pytest.fixture
def project(tmp_path, monkeypatch):
    """An empty project folder as the working folder (no configuration above it)."""
    monkeypatch.chdir(tmp_path)
    return tmp_path



# ---------------------------------------------------------------- SARIF
def test_sarif_has_every_required_field(project, capsys):
    write(project, "shaders/big.frag", OVERFLOW.format(above=""))
    code, out, _ = smcheck(capsys, "budget", "shaders", "--format", "sarif")
    assert code == 1
    log = json.loads(out)
    assert log["version"] == "2.1.0"
    assert log["$schema"].endswith("sarif-schema-2.1.0.json")
    (run,) = log["runs"]
    driver = run["tool"]["driver"]
    assert driver["name"] == "smcheck" and driver["version"] == __version__
    assert [r["id"] for r in driver["rules"]] == sorted(OVERRUNS)
    for rule in driver["rules"]:
        assert rule["shortDescription"]["text"] == RULES[rule["id"]]
        assert rule["defaultConfiguration"]["level"] == "error"
    assert run["columnKind"] == "unicodeCodePoints"
    assert [r["ruleId"] for r in run["results"]] == OVERRUNS
    for result in run["results"]:
        assert driver["rules"][result["ruleIndex"]]["id"] == result["ruleId"]
        assert result["level"] == "error" and "(ps_2_0)" in result["message"]["text"]
        (location,) = result["locations"]
        physical = location["physicalLocation"]
        assert physical["artifactLocation"] == {"uri": "shaders/big.frag", "uriBaseId": "%SRCROOT%"}
        assert physical["region"] == {"startLine": 3, "startColumn": 6, "endLine": 3, "endColumn": 10}  # 'main'
        assert "suppressions" not in result


def test_sarif_of_a_shader_that_fits_has_no_results(project, capsys):
    write(project, "ok.frag", FITS)
    code, out, _ = smcheck(capsys, "budget", "ok.frag", "--format", "sarif")
    run = json.loads(out)["runs"][0]
    assert code == 0 and run["results"] == [] and run["tool"]["driver"]["rules"] == []


def test_sarif_keeps_suppressed_results_marked_with_their_kind(project, capsys):
    write(project, "big.frag", OVERFLOW.format(above="// smcheck: ignore[E-budget-arithmetic]\n"))
    write(project, "smcheck.toml", 'ignore = ["E-budget-total"]\n')
    code, out, _ = smcheck(capsys, "budget", "big.frag", "--format", "sarif")
    results = json.loads(out)["runs"][0]["results"]
    kinds = {r["ruleId"]: [s["kind"] for s in r.get("suppressions", [])] for r in results}
    assert kinds == {"E-budget-executed-max": [], "E-budget-arithmetic": ["inSource"], "E-budget-total": ["external"]}
    assert code == 1  # the executed-instruction overrun is not ignored


def test_sarif_location_without_a_span_names_the_file_only(project):
    log = json.loads(format_sarif([("sub/a.frag", Diagnostic("error", None, "cannot read", "E-io"))]))
    (location,) = log["runs"][0]["results"][0]["locations"]
    assert location == {"physicalLocation": {"artifactLocation": {"uri": "sub/a.frag", "uriBaseId": "%SRCROOT%"}}}


def test_sarif_uri_outside_the_working_folder_is_a_file_uri(project, tmp_path_factory):
    outside = tmp_path_factory.mktemp("elsewhere") / "x y.frag"
    log = json.loads(format_sarif([(str(outside), Diagnostic("error", Span(str(outside), 1, 1), "m", "E-syntax"))]))
    artifact = log["runs"][0]["results"][0]["locations"][0]["physicalLocation"]["artifactLocation"]
    assert artifact == {"uri": outside.resolve().as_uri()} and "%20" in artifact["uri"]


def test_parse_sarif_reports_a_syntax_error(project, capsys):
    write(project, "bad.frag", "void main() { gl_FragColor = vec4(1.0) }\n")
    code, out, _ = smcheck(capsys, "parse", "bad.frag", "--format", "sarif")
    (result,) = json.loads(out)["runs"][0]["results"]
    assert code == 1 and result["ruleId"] == "E-syntax"
    assert result["locations"][0]["physicalLocation"]["region"]["startLine"] == 1


# ---------------------------------------------------------------- GitHub
def test_github_escaping_follows_the_workflow_command_rules():
    assert escape_data("100% a\r\nb: c, d") == "100%25 a%0D%0Ab: c, d"
    assert escape_property("100% a\r\nb: c, d") == "100%25 a%0D%0Ab%3A c%2C d"


def test_github_lines_are_exact(project, capsys):
    write(project, "shaders/big.frag", OVERFLOW.format(above=""))
    code, out, _ = smcheck(capsys, "budget", "shaders/big.frag", "--format", "github")
    assert code == 1
    head = "::error file=shaders/big.frag,line=3,col=6,endColumn=10,title=smcheck "
    assert out.splitlines() == [
        head + "E-budget-arithmetic::too many arithmetic instruction slots: 103 > 64 (ps_2_0)",
        head + "E-budget-total::too many instruction slots in total: 103 > 96 (ps_2_0)",
        head + "E-budget-executed-max::too many executed instructions (worst case): 103 > 96 (ps_2_0)",
    ]


def test_github_escapes_file_names_messages_and_notes():
    note = Diagnostic("note", Span("a,b:c.frag", 2, 1), "declared here")
    diag = Diagnostic("warning", Span("a,b:c.frag", 4, 2, 6, 1), "50% of\nit", "W-qualifier", notes=(note,))
    assert format_github([("a,b:c.frag", diag)]) == (
        "::warning file=a%2Cb%3Ac.frag,line=4,col=2,endLine=6,title=smcheck W-qualifier::"
        "50%25 of%0Ait%0Aa,b:c.frag:2:1: note: declared here")


def test_github_without_a_location_or_a_code():
    diag = Diagnostic("error", None, "cannot compile")
    assert format_github([("x.frag", diag)]) == "::error file=x.frag,title=smcheck::cannot compile"


def test_github_prints_nothing_when_everything_fits(project, capsys):
    write(project, "ok.frag", FITS)
    assert smcheck(capsys, "budget", "ok.frag", "--format", "github")[:2] == (0, "")


# ---------------------------------------------------------------- Markdown
def test_markdown_table_for_a_pull_request(project, capsys):
    write(project, "big.frag", OVERFLOW.format(above=""))
    write(project, "ok.frag", FITS)
    code, out, _ = smcheck(capsys, "budget", "big.frag", "ok.frag", "--profile", "ps_2_0", "--format", "markdown")
    lines = out.splitlines()
    assert code == 1 and lines[0] == "## smcheck budget"
    header, rule, big, ok = lines[2:6]
    assert header.startswith("| shader | profile | arithmetic slots |") and header.endswith("| result |")
    assert rule == "|" + "---|" * 12
    cells = [c.strip() for c in big.strip("|").split("|")]
    assert cells[:5] == ["`big.frag`", "ps_2_0", "103 / 64 ✗", "0 / 32", "103 / 96 ✗"]
    assert cells[-1].startswith("✗ does not fit ps_2_0: too many arithmetic")
    assert ok.endswith("| ✓ fits ps_2_0 (3/96 slots) |")
    assert "2 shaders: 1 fit, 1 do not fit, 0 with errors" in lines
    assert "| `big.frag:3:6` | error | `E-budget-arithmetic` | too many arithmetic instruction slots: 103 > 64 (ps_2_0) |" in lines


def test_markdown_cells_escape_pipes_and_newlines():
    assert markdown_cell("a|b\nc\\d") == "a\\|b c\\\\d"


# ---------------------------------------------------------------- suppressions
@pytest.mark.parametrize("above, ignored", [
    ("// smcheck: ignore[E-budget-arithmetic, E-budget-total, E-budget-executed-max]\n", True),  # the line above
    ("/* smcheck: ignore-file[E-budget-arithmetic E-budget-total E-budget-executed-max] */\n\n\n", True),
    ("// smcheck: ignore[E-budget-arithmetic, E-budget-total, E-budget-executed-max]\n\n", False),  # two lines up
])
def test_a_comment_ignores_an_overrun_on_its_line_or_the_next(project, capsys, above, ignored):
    write(project, "big.frag", OVERFLOW.format(above=above))
    code, out, err = smcheck(capsys, "budget", "big.frag")
    assert code == (0 if ignored else 1)
    if ignored:
        assert "fits ps_2_0 (103/96 slots); ignored: E-budget-arithmetic, E-budget-executed-max, E-budget-total" in out
        assert re.search(r"arithmetic slots\s+103\s+64\s+ignored", out) and "error:" not in err
    else:
        assert "big.frag:5:6: error: too many arithmetic" in err
        assert "warning: unused suppression: no E-budget-arithmetic here" in err


def test_a_comment_on_the_same_line(project, capsys):
    text = OVERFLOW.format(above="").replace("void main() {", "void main() { // smcheck: ignore[E-budget-total]")
    write(project, "big.frag", text)
    code, _, err = smcheck(capsys, "budget", "big.frag", "--format", "github")
    assert code == 1 and "error: too many instruction slots in total" not in err
    assert "error: too many arithmetic instruction slots" in err


def test_bad_suppressions_are_located_warnings(project, capsys):
    above = "// smcheck: ignore[E-budget-alu, E-syntax, E-budget-temps, E-budget-arithmetic]\n"
    write(project, "big.frag", OVERFLOW.format(above=above))
    code, out, err = smcheck(capsys, "budget", "big.frag", "--format", "github")
    warnings = [line for line in out.splitlines() if line.startswith("::warning")]
    assert warnings == [
        "::warning file=big.frag,line=3,col=20,endColumn=32,title=smcheck W-suppression-unknown::"
        "unknown code 'E-budget-alu' (did you mean 'E-budget-total'?); docs/ci.md lists the codes",
        "::warning file=big.frag,line=3,col=34,endColumn=42,title=smcheck W-suppression-not-allowed::"
        "E-syntax cannot be ignored: only budget overruns (E-budget-*) and warnings can",
        "::warning file=big.frag,line=3,col=44,endColumn=58,title=smcheck W-suppression-unused::"
        "unused suppression: no E-budget-temps here",
    ]
    assert code == 1 and "big.frag:3:20: warning: unknown code 'E-budget-alu'" in err


def test_an_error_that_stops_compiling_cannot_be_ignored(project, capsys):
    write(project, "bad.frag", "// smcheck: ignore[E-syntax]\nvoid main() { gl_FragColor = vec4(1.0) }\n")
    code, _, err = smcheck(capsys, "parse", "bad.frag")
    assert code == 1 and "bad.frag:2:" in err and "E-syntax cannot be ignored" in err


def test_parse_warnings_can_be_ignored(project, capsys):
    write(project, "w.frag", "float;\nvoid main() { gl_FragColor = vec4(1.0); }\n")
    assert "declaration does not declare anything" in smcheck(capsys, "parse", "w.frag")[2]
    write(project, "w.frag", "float; // smcheck: ignore[W-empty-decl]\nvoid main() { gl_FragColor = vec4(1.0); }\n")
    code, out, err = smcheck(capsys, "parse", "w.frag")
    assert code == 0 and err == "" and out.startswith("w.frag: ok")


def test_parse_json_and_github(project, capsys):
    write(project, "w.frag", "float;\nvoid main() { gl_FragColor = vec4(1.0); }\n")
    code, out, _ = smcheck(capsys, "parse", "w.frag", "--format", "json")
    (entry,) = json.loads(out)["results"]
    assert code == 0 and entry["file"] == "w.frag" and entry["ok"] is True
    assert [(d["code"], d["line"], d["column"]) for d in entry["diagnostics"]] == [("W-empty-decl", 1, 1)]
    out = smcheck(capsys, "parse", "w.frag", "--format", "github")[1]
    assert out.startswith("::warning file=w.frag,line=1,col=1,") and "title=smcheck W-empty-decl::" in out


# ---------------------------------------------------------------- the rule registry
def _codes_in_source() -> set[str]:
    text = "\n".join(p.read_text() for p in (ROOT / "smcheck").rglob("*.py"))
    return set(re.findall(r"""["']((?:E|W)-[a-z0-9-]+[a-z0-9]|X\d{4})["']""", text)) - {"E-budget-", "W-"}


def test_every_code_in_the_source_is_a_rule():
    missing = sorted(c for c in _codes_in_source() if c not in RULES)
    assert not missing, f"add these codes to smcheck/rules.py: {missing}"


def test_every_budget_limit_has_a_rule():
    from smcheck.d3d9 import cost
    from smcheck.d3d9.report import ROWS

    keys = {key for key, *_ in ROWS} | set(cost._FEATURE_TEXT) | {"flow_nesting", "loop_nesting"}
    assert keys == set(BUDGET_RULES) and {budget_code(k) for k in keys} <= set(RULES)


# ---------------------------------------------------------------- pre-commit
def test_pre_commit_hook_runs_a_real_command():
    text = (ROOT / ".pre-commit-hooks.yaml").read_text()
    assert re.search(r"^- id: smcheck$", text, re.MULTILINE)
    entry = re.search(r"^\s+entry: (.+)$", text, re.MULTILINE).group(1).split()
    assert entry[0] == "smcheck"
    args = build_parser().parse_args([*entry[1:], "x.frag"])
    assert args.command == "budget" and args.paths == ["x.frag"]
    assert re.search(r"^\s+language: python$", text, re.MULTILINE)
    files = re.search(r"^\s+files: (.+)$", text, re.MULTILINE).group(1).strip("'\"")
    assert re.search(files, "shaders/a.frag") and not re.search(files, "shaders/a.vert")


# ---------------------------------------------------------------- baselines
def test_a_baseline_accepts_todays_overruns_and_fails_on_growth(project, capsys):
    write(project, "big.frag", OVERFLOW.format(above=""))
    write(project, "ok.frag", FITS)
    code, _, err = smcheck(capsys, "budget", "big.frag", "ok.frag", "--write-baseline", "budgets.json")
    assert code == 0 and "smcheck: wrote budgets.json: 3 overruns accepted" in err
    recorded = json.loads((project / "budgets.json").read_text())
    assert recorded["smcheck_baseline"] == 1
    assert [(e["file"], e["profile"], e["code"], e["used"], e["limit"]) for e in recorded["overruns"]] == [
        ("big.frag", "ps_2_0", "E-budget-arithmetic", 103, 64),
        ("big.frag", "ps_2_0", "E-budget-executed-max", 103, 96),
        ("big.frag", "ps_2_0", "E-budget-total", 103, 96)]
    code, out, err = smcheck(capsys, "budget", "big.frag", "ok.frag", "--baseline", "budgets.json")
    assert code == 0 and "error:" not in err and "2 shaders: 2 fit" in out
    write(project, "big.frag", OVERFLOW.format(above="").replace("gl_FragColor = v;", "gl_FragColor = sin(v);"))
    code, out, err = smcheck(capsys, "budget", "big.frag", "--baseline", "budgets.json", "--format", "github")
    assert code == 1 and out.splitlines()[0] == (
        "::error file=big.frag,line=3,col=6,endColumn=10,title=smcheck E-budget-arithmetic::"
        "too many arithmetic instruction slots: 112 > 64 (ps_2_0)%0Abig.frag:3:6: note: the baseline budgets.json "
        "accepts up to 103")


def test_a_new_overrun_is_not_in_the_baseline(project, capsys):
    write(project, "ok.frag", FITS)
    assert smcheck(capsys, "budget", "ok.frag", "--write-baseline", "budgets.json")[0] == 0
    write(project, "big.frag", OVERFLOW.format(above=""))
    code, _, err = smcheck(capsys, "budget", "big.frag", "ok.frag", "--baseline", "budgets.json")
    assert code == 1 and "big.frag:3:6: error: too many arithmetic" in err and "note:" not in err


def test_the_configured_baseline_is_read_from_the_configurations_folder(project, capsys, monkeypatch):
    write(project, "big.frag", OVERFLOW.format(above=""))
    assert smcheck(capsys, "budget", "big.frag", "--write-baseline", "budgets.json")[0] == 0
    write(project, "smcheck.toml", 'baseline = "budgets.json"\n')
    (project / "sub").mkdir()
    monkeypatch.chdir(project / "sub")
    assert smcheck(capsys, "budget", "../big.frag")[0] == 0
    assert smcheck(capsys, "budget", "../big.frag", "--no-config")[0] == 1


def test_a_shader_with_errors_leaves_the_baseline_alone(project, capsys):
    write(project, "budgets.json", "precious")
    write(project, "bad.frag", "void main() { gl_FragColor = vec4(1.0) }\n")
    code, _, err = smcheck(capsys, "budget", "bad.frag", "--write-baseline", "budgets.json")
    assert code == 1 and "budgets.json not written: bad.frag has errors that are not budget overruns" in err
    assert (project / "budgets.json").read_text() == "precious"


@pytest.mark.parametrize("text, message", [
    ('{"a": ', "budgets.json:1:7: error: not JSON: Expecting value"),
    ("[]", 'budgets.json:1:1: error: not a smcheck baseline: expected an object with "smcheck_baseline": 1'),
    ('{"smcheck_baseline": 1, "overruns": [{"file": "a"}]}', "not a smcheck baseline: missing key 'profile'"),
    ('{"smcheck_baseline": 1, "overruns": [{"file": "a", "profile": "ps_2_0", "code": "E-budget-total", '
     '"used": "9", "limit": 1}]}', "used and limit integers or null"),
])
def test_a_bad_baseline_is_a_usage_error(project, capsys, text, message):
    write(project, "budgets.json", text)
    write(project, "ok.frag", FITS)
    code, _, err = smcheck(capsys, "budget", "ok.frag", "--baseline", "budgets.json")
    assert code == 2 and message in err and "smcheck: error: --baseline budgets.json: cannot use this file" in err


def test_a_missing_baseline_is_a_usage_error(project, capsys):
    write(project, "ok.frag", FITS)
    code, _, err = smcheck(capsys, "budget", "ok.frag", "--baseline", "nope.json")
    assert code == 2 and "--baseline nope.json: no such file (--write-baseline nope.json records one)" in err


def test_docs_list_every_rule():
    text = (ROOT / "docs" / "ci.md").read_text().split("## Rule codes")[1]
    listed = set(re.findall(r"^\| `([^`]+)` \|", text, re.MULTILINE))
    assert listed == set(RULES)


def test_dump_cannot_be_mixed_with_a_machine_format(project, capsys):
    write(project, "ok.frag", FITS)
    code, out, err = smcheck(capsys, "parse", "ok.frag", "--dump", "ast", "--format", "json")
    assert code == 2 and out == "" and "--dump prints the AST as text" in err


def test_a_missing_configured_baseline_names_the_configuration(project, capsys):
    write(project, "smcheck.toml", 'baseline = "budgets.json"\n')
    write(project, "ok.frag", FITS)
    code, _, err = smcheck(capsys, "budget", "ok.frag")
    assert code == 2 and "baseline (from smcheck.toml) budgets.json: no such file" in err
    assert smcheck(capsys, "budget", "ok.frag", "--write-baseline", "budgets.json")[0] == 0
    assert smcheck(capsys, "budget", "ok.frag")[0] == 0


def test_the_ci_formats_and_the_configuration_import_no_numpy(project):
    import subprocess
    import sys

    write(project, "smcheck.toml", 'profile = "ps_2_0"\nformat = "sarif"\n')
    write(project, "ok.frag", FITS)
    code = ("import sys; from smcheck.cli import main; main(['budget', 'ok.frag']); main(['parse', 'ok.frag']); "
            "print('numpy' in sys.modules, 'moderngl' in sys.modules)")
    done = subprocess.run([sys.executable, "-c", code], cwd=project, capture_output=True, text=True)
    assert done.stdout.strip().endswith("False False"), done.stderr


def test_the_baseline_table_shows_growth_and_fixes(project, capsys):
    write(project, "big.frag", OVERFLOW.format(above=""))
    write(project, "small.frag", OVERFLOW.format(above=""))
    assert smcheck(capsys, "budget", "big.frag", "small.frag", "--write-baseline", "budgets.json")[0] == 0
    write(project, "big.frag", OVERFLOW.format(above="").replace("gl_FragColor = v;", "gl_FragColor = sin(v);"))
    write(project, "small.frag", FITS.replace("void main", "// smcheck: profile=ps_2_0\nvoid main"))
    code, out, _ = smcheck(capsys, "budget", "big.frag", "small.frag", "--baseline", "budgets.json")
    table = out.split("baseline budgets.json:\n")[1].splitlines()
    assert code == 1 and [line.split() for line in table[:4]] == [
        ["shader", "profile", "code", "baseline", "now", "delta"],
        ["big.frag", "ps_2_0", "E-budget-arithmetic", "103", "112", "+9", "grew"],
        ["big.frag", "ps_2_0", "E-budget-executed-max", "103", "112", "+9", "grew"],
        ["big.frag", "ps_2_0", "E-budget-total", "103", "112", "+9", "grew"]]
    assert table[4].split() == ["small.frag", "ps_2_0", "E-budget-arithmetic", "103", "3", "-100", "fixed"]
    out = smcheck(capsys, "budget", "small.frag", "--baseline", "budgets.json", "--format", "markdown")[1]
    assert "### baseline `budgets.json`" in out
    assert "| `small.frag` | ps_2_0 | `E-budget-total` | 103 | 3 | -100 | fixed |" in out
