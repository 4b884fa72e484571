"""The shader corpus, run through the whole front end (``smcheck.frontend.load.load_shader``).

- ``tests/corpus/valid/*.frag`` must compile with no error.
- ``tests/corpus/invalid/*.frag`` each carry one ``// E: LINE:COL message-substring`` line.  The
  file's *first* error (in the order smcheck reports them, so no cascade may come before it) must
  sit at exactly LINE:COL and contain the substring, case-insensitively.
- Shaders that are valid GLSL but use a construct smcheck leaves out of its subset are listed in
  ``UNSUPPORTED`` with the reason.  They may live in ``tests/corpus/valid/`` or in
  ``tests/corpus/unsupported/``; either way the first error must be smcheck's own
  "not supported by smcheck" diagnostic at the listed position, and every error it reports must be
  such a diagnostic (no cascade of ordinary type errors behind it).  A construct the front end
  accepts and the lowering refuses (``uint``: type-checked, so an uncalled helper costs nothing)
  is looked for in the lowering's error.

Example of an invalid corpus file::

    // vec3 + vec2.
    // E: 11:22 operand
    ...
        vec3 shifted = V + texCoord;     <- line 11; column 22 is the '+'
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

import pytest

from smcheck.frontend.load import FrontendResult, load_shader

CORPUS = Path(__file__).resolve().parent / "corpus"
ROOT = CORPUS.parent.parent
EXPECTED_ERROR = re.compile(r"^// E: (\d+):(\d+) (\S.*?)\s*$", re.M)
MIN_VALID, MIN_INVALID = 30, 30


@dataclass(frozen=True)
class Unsupported:
    line: int
    column: int
    construct: str  # appears in the diagnostic: "type 'uint' is not supported by smcheck"
    reason: str


UNSUPPORTED = {
    "v130_tonemap_uint.frag": Unsupported(
        22, 19, "'uint'",
        "D3D9 ps_2_x / ps_3_0 have no unsigned integers (only float registers and the i# loop "
        "counters), so uint arithmetic has no faithful lowering"),
}

# Annotations that contradict a behaviour pinned by another test: the corpus file is expected to
# fail until the owner of the convention decides.  strict=True: the day it passes, this entry must go.
KNOWN_CONFLICTS: dict[str, str] = {}  # file name -> why the annotation and smcheck disagree


def _files(folder: str) -> list[Path]:
    return sorted((CORPUS / folder).glob("*.frag"))


def _rel(path: Path) -> str:
    return str(path.relative_to(ROOT))


UNSUPPORTED_FILES = [p for p in _files("valid") + _files("unsupported") if p.name in UNSUPPORTED]
VALID = [p for p in _files("valid") if p.name not in UNSUPPORTED]
INVALID = _files("invalid")


def _with_conflicts(paths: list[Path]) -> list:
    return [pytest.param(p, marks=pytest.mark.xfail(reason=KNOWN_CONFLICTS[p.name], strict=True))
            if p.name in KNOWN_CONFLICTS else p for p in paths]


def _report(result: FrontendResult) -> str:
    return result.sink.format(result.sources) or "(no diagnostics)"


def _first_error(path: Path):
    result = load_shader(path)
    errors = result.sink.errors
    assert errors, f"{_rel(path)}: accepted, but an error was expected"
    first = errors[0]
    assert first.span is not None, f"{_rel(path)}: first error has no location:\n{_report(result)}"
    return result, first


# ---------------------------------------------------------------- corpus shape
def test_corpus_is_large_enough():
    assert len(VALID) >= MIN_VALID, f"only {len(VALID)} accepted shaders in tests/corpus/valid"
    assert len(INVALID) >= MIN_INVALID, f"only {len(INVALID)} shaders in tests/corpus/invalid"


def test_every_unsupported_entry_names_a_corpus_file():
    found = {p.name for p in UNSUPPORTED_FILES}
    assert found == set(UNSUPPORTED), f"UNSUPPORTED lists files not in the corpus: {set(UNSUPPORTED) - found}"


def test_every_unsupported_folder_file_has_a_reason():
    unlisted = [p.name for p in _files("unsupported") if p.name not in UNSUPPORTED]
    assert not unlisted, f"add these to UNSUPPORTED with a reason: {unlisted}"


def test_known_conflicts_name_invalid_files():
    assert set(KNOWN_CONFLICTS) <= {p.name for p in INVALID}


# ---------------------------------------------------------------- valid shaders
@pytest.mark.parametrize("path", VALID, ids=_rel)
def test_valid_shader_compiles(path: Path):
    result = load_shader(path)
    assert result.ok, f"{_rel(path)} was rejected:\n{_report(result)}"
    assert result.unit.version == int(re.search(r"^#version (\d+)", path.read_text(), re.M).group(1))


# ---------------------------------------------------------------- invalid shaders
def _annotation(path: Path) -> tuple[int, int, str]:
    found = EXPECTED_ERROR.findall(path.read_text(encoding="utf-8"))
    assert len(found) == 1, f"{_rel(path)}: want exactly one '// E: LINE:COL message' line, found {len(found)}"
    line, column, message = found[0]
    return int(line), int(column), message


@pytest.mark.parametrize("path", _with_conflicts(INVALID), ids=_rel)
def test_invalid_shader_reports_the_annotated_error_first(path: Path):
    line, column, substring = _annotation(path)
    result, first = _first_error(path)
    where = f"{first.span.line}:{first.span.column}"
    assert (first.span.line, first.span.column) == (line, column), \
        f"{_rel(path)}: first error at {where}, annotation says {line}:{column}:\n{_report(result)}"
    assert substring.lower() in first.message.lower(), \
        f"{_rel(path)}: first error {first.message!r} does not contain {substring!r}:\n{_report(result)}"
    assert first.span.file == str(path)


# ---------------------------------------------------------------- unsupported constructs
def _unsupported_errors(path: Path):
    """The front end's errors, or where it accepts the shader, the lowering's refusal."""
    from smcheck.diagnostics import SmcheckError
    from smcheck.pipeline import compile_program

    result = load_shader(path)
    if result.sink.errors:
        return result, result.sink.errors
    with pytest.raises(SmcheckError) as refused:
        compile_program(result, "ps_3_0")
    return result, refused.value.diagnostics


@pytest.mark.parametrize("path", UNSUPPORTED_FILES, ids=_rel)
def test_unsupported_construct_is_named(path: Path):
    expected = UNSUPPORTED[path.name]
    result, errors = _unsupported_errors(path)
    first = errors[0]
    assert (first.span.line, first.span.column) == (expected.line, expected.column), _report(result)
    assert first.code == "E-unsupported", _report(result)
    assert expected.construct in first.message and "not supported by smcheck" in first.message, _report(result)
    cascade = [d for d in errors if d.code != "E-unsupported"]
    assert not cascade, f"{_rel(path)}: errors behind the unsupported construct:\n{_report(result)}"


# ---------------------------------------------------------------- columns the corpus does not pin
# The corpus pins '+' (binary), the member name (field, swizzle) and a declarator's '[' (array
# size).  These pin the same rule for the other operator, member and array-size errors, and
# through a macro expansion.
@pytest.mark.parametrize(
    "body, where, fragment",
    [
        ("    vec3 a = vec3(1.0);\n    vec2 b = vec2(1.0);\n    a = b;", "5:7", "in assignment"),
        ("    vec3 a = vec3(1.0);\n    vec2 b = vec2(1.0);\n    a += b;", "5:7", "'+='"),
        ("    vec3 a = vec3(1.0);\n    a.xx = vec2(0.0);", "4:7", "repeated components"),
        ("    vec2 v = vec2(1.0);\n    float f = (v).z;", "4:19", "swizzle"),
        ("    bool b = true;\n    float f = 1.0 * (b ? 1.0 : 2.0) - b;", "4:37", "'-'"),
        ("    int n = 3 % 2;", "3:15", "operator '%'"),
        ("    float[0] a;", "3:10", "greater than zero"),
    ],
)
def test_operator_and_member_errors_point_at_the_token(body: str, where: str, fragment: str):
    from smcheck.frontend.load import compile_source

    result = compile_source(f"#version 120\nvoid main() {{\n{body}\n}}\n", "t.frag")
    first = result.sink.errors[0]
    assert (f"{first.span.line}:{first.span.column}", fragment in first.message) == (where, True), _report(result)


def test_operator_from_a_macro_body_points_at_the_invocation():
    from smcheck.frontend.load import compile_source

    src = "#version 110\n#define SHIFTED(v) v + vec2(1.0)\nvoid main() {\n  vec3 V = vec3(0.0);\n  vec3 s = SHIFTED(V);\n}\n"
    result = compile_source(src, "t.frag")
    (error,) = result.sink.errors
    assert "wrong operand types" in error.message, _report(result)
    assert (error.span.line, error.span.column) == (5, 12), _report(result)  # the 'SHIFTED' of line 5
