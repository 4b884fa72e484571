"""Tests for stage 1, the GLSL preprocessor (smcheck/frontend/preprocess.py)."""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from smcheck.diagnostics import DiagnosticSink, Span
from smcheck.frontend.preprocess import PreprocessedSource, preprocess

ROOT = Path(__file__).resolve().parent.parent


def run(src: str, defines: dict[str, str] | None = None, filename: str = "a.frag"):
    sink = DiagnosticSink()
    pre = preprocess(src, filename, defines or {}, sink)
    return pre, sink


def out_lines(pre: PreprocessedSource) -> list[str]:
    return pre.text.split("\n")


def diags(sink: DiagnosticSink, severity: str = "error") -> list[tuple[int, int, str]]:
    return [(d.span.line, d.span.column, d.message) for d in sink.items if d.severity == severity]


def only_error(sink: DiagnosticSink) -> tuple[int, int, str]:
    errors = diags(sink)
    assert len(errors) == 1, sink.format()
    return errors[0]


def body(src: str, **kw) -> str:
    """The output text with white space normalised (expansions leave padding to keep columns)."""
    pre, sink = run(src, **kw)
    assert not sink.has_errors, sink.format()
    return re.sub(r" (?=[;,)\]])|(?<=[(\[]) ", "", " ".join(pre.text.split()))


# --------------------------------------------------------------------------- #version
def test_missing_version_means_110_desktop():
    pre, sink = run("void main() {}\n")
    assert (pre.version, pre.es, pre.version_span) == (110, False, None)
    assert body("int v = __VERSION__;") == "int v = 110;"
    assert not sink.items


@pytest.mark.parametrize("number", [100, 110, 120, 130, 330])
def test_supported_versions_set_version_and_version_macro(number):
    pre, sink = run(f"#version {number}\nint v = __VERSION__;\n")
    assert not sink.items, sink.format()
    assert pre.version == number and pre.es == (number == 100)
    assert [line.split() for line in out_lines(pre)] == [[], ["int", "v", "=", f"{number}", ";"], []]


def test_version_100_is_es_and_defines_gl_es():
    assert body("#version 100\n#ifdef GL_ES\nes GL_ES\n#endif\n") == "es 1"
    assert body("#version 120\n#ifdef GL_ES\nes\n#else\ndesktop\n#endif\n") == "desktop"
    assert run("#version 100\n")[0].defines["GL_ES"] == "1"


def test_unsupported_version_is_an_error_at_the_number():
    pre, sink = run("#version 450\nvoid main() {}\n")
    assert only_error(sink)[:2] == (1, 10)
    assert "unsupported GLSL version 450" in only_error(sink)[2]
    assert pre.version == 110  # the documented fallback


def test_version_span_covers_the_directive():
    pre, _ = run("  #version 330 core\n")
    assert pre.version_span == Span("a.frag", 1, 3, 1, 20)


def test_version_may_follow_comments_and_blank_lines():
    pre, sink = run("// header\n/* block\n   comment */\n\n#version 120\n")
    assert not sink.items and pre.version == 120


@pytest.mark.parametrize("src, where", [
    ("float x;\n#version 120\n", (2, 1)),
    ("#define A 1\n#version 120\n", (2, 1)),
    ("#version 120\n#version 120\n", (2, 1)),
])
def test_version_after_anything_else_is_an_error(src, where):
    pre, sink = run(src)
    line, col, message = only_error(sink)
    assert (line, col) == where and "#version" in message
    assert pre.version == 110 or "duplicate" in message


@pytest.mark.parametrize("src, ok", [
    ("#version 330 core", True), ("#version 330 compatibility", True), ("#version 100 es", True),
    ("#version 120 core", False), ("#version 330 es", False), ("#version 100 core", False),
])
def test_version_profiles(src, ok):
    _, sink = run(src + "\n")
    assert sink.has_errors != ok
    if not ok:
        assert only_error(sink)[:2] == (1, 14)


# --------------------------------------------------------------------------- #extension / #pragma
def test_extension_and_pragma_are_recorded_with_spans():
    src = "#version 120\n#extension GL_ARB_shader_texture_lod : require\n#pragma optimize(off)\n#extension all : warn\n"
    pre, sink = run(src)
    assert not sink.items
    assert pre.extensions == [
        ("GL_ARB_shader_texture_lod", "require", Span("a.frag", 2, 12, 2, 37)),
        ("all", "warn", Span("a.frag", 4, 12, 4, 15)),
    ]
    assert pre.pragmas == [("optimize(off)", Span("a.frag", 3, 1, 3, 22))]
    assert out_lines(pre) == [""] * 5


@pytest.mark.parametrize("directive, column, fragment", [
    ("#extension GL_foo : maybe", 21, "behaviour"),
    ("#extension GL_foo require", 19, "':'"),
    ("#extension all : enable", 18, "not allowed"),
    ("#extension : enable", 12, "extension name"),
])
def test_bad_extension_directives(directive, column, fragment):
    pre, sink = run(directive + "\n")
    line, col, message = only_error(sink)
    assert (line, col) == (1, column) and fragment in message
    assert pre.extensions == []


# --------------------------------------------------------------------------- #define / #undef
def test_object_like_macro():
    assert body("#define K 2.0\nfloat x = K * K;") == "float x = 2.0 * 2.0;"


def test_function_like_macro_with_parameters():
    src = "#define MADD(a, b, c) ((a) * (b) + (c))\nfloat x = MADD(u, v.x, 1.0);"
    assert body(src) == "float x = ((u) * (v.x) + (1.0));"


def test_nested_expansion_and_argument_pre_expansion():
    src = "#define N 4\n#define SQ(x) ((x) * (x))\n#define AREA SQ(N)\nint a = AREA + SQ(SQ(2));"
    assert body(src) == "int a = ((4) * (4)) + ((((2) * (2))) * (((2) * (2))));"


def test_no_recursive_self_expansion():
    assert body("#define x x + 1\nint y = x;") == "int y = x + 1;"
    assert body("#define a b\n#define b a\nint y = a + b;") == "int y = a + b;"
    assert body("#define f(v) f(v + 1)\nint y = f(2);") == "int y = f(2 + 1);"


def test_rescan_includes_following_tokens():
    assert body("#define f(x) x * 2\n#define g f\nint y = g(3);") == "int y = 3 * 2;"


def test_function_like_name_without_arguments_is_left_alone():
    assert body("#define F(x) x\nint F = 1; F;") == "int F = 1; F;"


def test_object_like_macro_with_parenthesised_body_needs_space():
    # '#define P (1)' is object-like: the '(' is separated from the name.
    assert body("#define P (1)\nint y = P;") == "int y = (1);"


def test_zero_parameter_macro():
    assert body("#define Z() 7\nint y = Z();") == "int y = 7;"


def test_arguments_may_span_lines_and_keep_line_count():
    pre, sink = run("#define ADD(a, b) (a + b)\nx = ADD(1,\n  2) + tail;\nnext;\n")
    assert not sink.items
    lines = out_lines(pre)
    assert len(lines) == 5
    assert lines[1].split() == ["x", "=", "(1", "+", "2)"]
    assert lines[2].split() == ["+", "tail;"] and lines[3] == "next;"
    assert pre.locate(3, lines[2].index("tail") + 1) == ("a.frag", 3, 8)


def test_nested_parentheses_and_commas_in_arguments():
    assert body("#define FIRST(a, b) a\nv = FIRST(f(1, 2), 3);") == "v = f(1, 2);"


def test_expansion_never_pastes_tokens():
    pre, _ = run("#define M -\n#define W a\n#define ONE 1\n#define P(x) x\n-M W.x W W ONE.5 P(.)5 P(+)= P(/)/ P(a)+1\n")
    line = out_lines(pre)[4]
    assert " ".join(line.split()) == "- - a.x a a 1 .5 . 5 + = / / a +1", line


def test_hash_operators_are_errors():
    pre, sink = run("#define CAT(a, b) a ## b\n#define STR(a) # a\n")
    assert diags(sink) == [
        (1, 21, "'##' operator is not supported in GLSL macros"),
        (2, 16, "'#' operator is not supported in GLSL macros"),
    ]


def test_redefinition():
    _, sink = run("#define A 1\n#define A 1\n#define A  1\n#define F(x) x\n#define F(x) x\n")
    assert not sink.items
    _, sink = run("#define A 1\n#define A 2\n")
    assert only_error(sink) == (2, 9, "macro 'A' redefined with a different body")
    _, sink = run("#define F(x) x\n#define F(y) y\n")
    assert only_error(sink)[:2] == (2, 9)


@pytest.mark.parametrize("src, column", [
    ("#define GL_FOO 1", 9), ("#version 100\n#define MY__NAME 1", 9), ("#define __VERSION__ 3", 9),
    ("#undef GL_ES", 8), ("#undef __LINE__", 8), ("#define defined 1", 9),
])
def test_reserved_macro_names(src, column):
    _, sink = run(src + "\n")
    line, col, message = only_error(sink)
    assert (line, col) == (src.count("\n") + 1, column)
    assert "reserved" in message or "defined" in message


def test_double_underscore_names_outside_es_100_are_a_warning_and_defined():
    # glslang: an error only in ES < 3.00; glumpy's include guards are _GLUMPY__CONSTANTS__
    pre, sink = run("#version 120\n#define A__B 2\nint y = A__B;\n")
    assert not sink.errors
    [warning] = sink.items
    assert warning.severity == "warning" and (warning.span.line, warning.span.column) == (2, 9)
    assert "A__B" in warning.message and "reserved" in warning.message
    assert out_lines(pre)[2].split() == ["int", "y", "=", "2", ";"]


def test_undef():
    assert body("#define A 1\nA\n#undef A\nA\n#undef NEVER\n") == "1 A"


def test_malformed_define_parameter_lists():
    _, sink = run("#define F(a b) a\n")
    assert only_error(sink)[:2] == (1, 13)
    _, sink = run("#define F(a, a) a\n")
    assert only_error(sink) == (1, 14, "duplicate macro parameter 'a'")
    _, sink = run("#define\n")
    assert only_error(sink)[:2] == (1, 8)


def test_wrong_argument_count_is_located_at_the_use():
    pre, sink = run("#define F(a, b) a\nint y = F(1);\n")
    assert only_error(sink) == (2, 9, "macro 'F' expects 2 arguments, got 1")


def test_unterminated_argument_list():
    pre, sink = run("#define F(a) a\nint y = F(1,\n#define X\n")
    assert only_error(sink) == (2, 9, "unterminated argument list invoking macro 'F'")


def test_runaway_expansion_is_cut_off():
    src = "".join(f"#define L{k} L{k - 1} L{k - 1}\n" for k in range(1, 25)) + "#define L0 x\nL24\n"
    pre, sink = run(src)
    assert "too large" in only_error(sink)[2]


# --------------------------------------------------------------------------- -D defines
def test_command_line_defines_act_after_version():
    src = "#version 120\n#if STEPS == 8\nint s = STEPS;\n#endif\n"
    pre, sink = run(src, {"STEPS": "8"})
    assert not sink.items and pre.version == 120
    assert out_lines(pre)[2].split() == ["int", "s", "=", "8", ";"]
    assert pre.defines["STEPS"] == "8"


def test_command_line_define_can_be_overridden_only_with_the_same_body():
    _, sink = run("#define STEPS 8\n", {"STEPS": "8"})
    assert not sink.items
    _, sink = run("#define STEPS 4\n", {"STEPS": "8"})
    assert only_error(sink)[:2] == (1, 9)


def test_command_line_function_like_define_and_reserved_name():
    assert body("int y = TWICE(3);", defines={"TWICE(x)": "(2 * x)"}) == "int y = (2 * 3);"
    _, sink = run("#version 100\nvoid main() {}\n", {"A__B": "1"})
    [diag] = sink.errors
    assert diag.span is None and diag.message.startswith("-D A__B=1: ") and "reserved" in diag.message
    _, sink = run("void main() {}\n", {"A__B": "1"})
    [diag] = sink.items
    assert diag.severity == "warning" and diag.message.startswith("-D A__B=1: ")


def test_supported_extensions_are_predefined_macros():
    es = "#version 100\n#ifdef GL_OES_standard_derivatives\nint d = GL_ES;\n#else\nint d = 0;\n#endif\n"
    assert "int d = 1;" in body(es)
    desktop = "#version 120\n#ifdef GL_OES_standard_derivatives\nint d = 1;\n#else\nint d = GL_ARB_shader_texture_lod + 1;\n#endif\n"
    assert "int d = 1 + 1;" in body(desktop)


def test_command_line_may_define_or_redefine_a_gl_name_but_source_may_not():
    es = "#version 100\nint d = GL_OES_standard_derivatives;\n"
    assert "int d = 0;" in body(es, defines={"GL_OES_standard_derivatives": "0"})
    _, sink = run("void main() {}\n", {"GL_MY_EXT": "1"})
    assert not sink.errors
    _, sink = run("#define GL_MINE 1\n", {})
    assert "reserved" in only_error(sink)[2]


# --------------------------------------------------------------------------- conditionals
def test_ifdef_ifndef_elif_else_chain():
    src = """#define B 1
#ifdef A
a
#elif defined(B) && !defined A
b
#else
c
#endif
#ifndef A
not_a
#endif
#if defined B
defined_b
#endif
"""
    assert body(src) == "b not_a defined_b"


def test_else_branch_and_first_true_elif_wins():
    assert body("#if 0\na\n#elif 1\nb\n#elif 1\nc\n#else\nd\n#endif\n") == "b"
    assert body("#if 0\na\n#elif 0\nb\n#else\nd\n#endif\n") == "d"


def test_directives_in_false_branches_are_skipped_but_nesting_is_tracked():
    src = "#if 0\n#if 1\ninner\n#else\nelse\n#endif\n#bogus\n#error no\n#define X 1\nout\n#endif\nX\n"
    pre, sink = run(src)
    assert not sink.items, sink.format()
    assert " ".join(pre.text.split()) == "X"


def test_comments_in_false_branches_still_hide_directives():
    assert body("#if 0\n/*\n#endif\n*/\n#endif\nafter\n") == "after"


C_EXPRESSIONS = [
    ("7 / 2", 3), ("-7 / 2", -3), ("-7 % 2", -1), ("7 % -2", 1), ("1 << 4", 16), ("-16 >> 2", -4),
    ("~0", -1), ("!5", 0), ("!0", 1), ("+3", 3), ("2 + 3 * 4", 14), ("(2 + 3) * 4", 20), ("10 - 4 - 3", 3),
    ("1 ? 2 : 3", 2), ("0 ? 2 : 3", 3), ("0 ? 1 : 0 ? 5 : 6", 6), ("3 & 5", 1), ("3 ^ 5", 6), ("3 | 5", 7),
    ("1 < 2", 1), ("2 <= 1", 0), ("2 >= 2", 1), ("3 > 2", 1), ("3 > 2 == 1", 1), ("1 != 1", 0),
    ("0 || 2", 1), ("2 && 0", 0), ("2 && 3", 1), ("1 | 2 ^ 3 & 4", 3), ("1 + 2 << 1", 6),
    ("0x1F + 010", 39), ("2147483647 + 1 < 0", 1), ("5u", 5),
]


@pytest.mark.parametrize("expression, value", C_EXPRESSIONS)
def test_if_expression_values(expression, value):
    src = f"#if ({expression}) == ({value})\nyes\n#else\nno\n#endif\n#if {expression}\nnonzero\n#endif\n"
    expected = "yes nonzero" if value else "yes"
    assert body(src) == expected


def test_undefined_identifier_warns_on_desktop_and_errors_on_es():
    pre, sink = run("#version 120\n#if FOO\nx\n#else\ny\n#endif\n")
    assert diags(sink, "warning") == [(2, 5, "undefined identifier 'FOO' in #if expression (treated as 0)")]
    assert not sink.has_errors and " ".join(pre.text.split()) == "y"
    pre, sink = run("#version 100\n#if FOO\nx\n#endif\n")
    assert only_error(sink) == (2, 5, "undefined identifier 'FOO' in #if expression")


def test_short_circuit_sides_are_not_diagnosed():
    _, sink = run("#version 100\n#if defined(FOO) && FOO > 1\n#endif\n#if 1 || 1 / 0\n#endif\n#if 0 ? 1 % 0 : 2\n#endif\n")
    assert not sink.items, sink.format()


def test_division_by_zero_is_located_at_the_operator():
    _, sink = run("#if 1 + 4 / (2 - 2)\n#endif\n#if 3 % 0\n#endif\n")
    assert diags(sink) == [(1, 11, "division by zero in #if expression"),
                           (3, 7, "division by zero in #if expression")]


@pytest.mark.parametrize("condition, column, fragment", [
    ("1 +", 8, "expected an expression at end"),
    ("(1", 7, "expected ')'"),
    ("1 2", 7, "unexpected '2'"),
    ("1.5", 5, "not an integer"),
    ("defined", 5, "expected a macro name after 'defined'"),
    ("defined(", 12, "expected a macro name after 'defined'"),
    ("1 << 40", 7, "shift count"),
])
def test_malformed_if_expressions(condition, column, fragment):
    _, sink = run(f"#if {condition}\n#endif\n")
    line, col, message = only_error(sink)
    assert (line, col) == (1, column) and fragment in message, message


def test_if_with_macros_in_the_expression():
    assert body("#define N 4\n#define TWICE(x) (2 * (x))\n#if TWICE(N) == 8 && N\nok\n#endif\n") == "ok"


def test_unbalanced_conditionals_are_located():
    _, sink = run("x\n#endif\n")
    assert only_error(sink) == (2, 2, "#endif without #if")
    _, sink = run("#ifdef A\n#if 1\nx\n#endif\n")
    assert only_error(sink) == (1, 1, "unterminated conditional: missing #endif")
    _, sink = run("#if 1\n#else\n#else\n#endif\n")
    assert only_error(sink) == (3, 2, "#else after #else")
    _, sink = run("#elif 1\n")
    assert only_error(sink) == (1, 2, "#elif without #if")
    _, sink = run("#if 1\n#endif junk\n")
    assert only_error(sink) == (2, 8, "unexpected 'junk' after #endif")


# --------------------------------------------------------------------------- #error, unknown directives
def test_error_directive_reports_its_message():
    pre, sink = run("#version 120\nvoid main() {}\n  #error  STEPS must be set\n")
    assert only_error(sink) == (3, 3, "#error STEPS must be set")
    assert out_lines(pre)[1] == "void main() {}"


def test_unknown_directive_and_null_directive():
    _, sink = run("#\n#include <x.glsl>\n")
    assert only_error(sink) == (2, 2, "unknown preprocessor directive '#include'")


# --------------------------------------------------------------------------- #line and builtins
def test_line_and_file_builtins():
    assert body("\n\nint l = __LINE__; int f = __FILE__;") == "int l = 3; int f = 0;"
    assert body("#define WHERE __LINE__\n\nint l = WHERE;") == "int l = 3;"


def test_line_directive_renumbers_following_lines_by_version():
    # GLSL <= 1.30 and ES 1.00: the line after '#line N' is N + 1; GLSL 3.30 follows C: it is N.
    pre, sink = run("#version 120\n#line 20\nint l = __LINE__;\n#error here\n")
    assert out_lines(pre)[2].split()[3] == "21" and only_error(sink)[:2] == (22, 1)
    pre, sink = run("#version 330\n#line 20\nint l = __LINE__;\n#error here\n")
    assert out_lines(pre)[2].split()[3] == "20" and only_error(sink)[:2] == (21, 1)


def test_line_directive_with_source_string_changes_the_file_label():
    pre, sink = run("#version 330\n#line 7 2\nint f = __FILE__;\n  #error here\n")
    assert out_lines(pre)[2].split()[3] == "2"
    [diag] = sink.errors
    assert diag.span == Span("a.frag[2]", 8, 3, 8, 4)
    assert pre.locate(3, 1) == ("a.frag[2]", 7, 1)
    # the excerpt shows the right source line under the new numbering
    assert "  #error here" in sink.format(pre.sources)
    pre, _ = run("#version 330\n#line 7 0\nx\n")
    assert pre.locate(3, 1) == ("a.frag", 7, 1)


def test_line_directive_errors():
    _, sink = run("#line\n")
    assert only_error(sink)[:2] == (1, 6)
    _, sink = run("#line x\n")
    assert only_error(sink) == (1, 7, "expected an integer in #line, got 'x'")


def test_line_directive_accepts_macros():
    pre, _ = run("#version 330\n#define BASE 40\n#line BASE + 2\nx\n")
    assert pre.locate(4, 1) == ("a.frag", 42, 1)


# --------------------------------------------------------------------------- comments, continuation
def test_comments_become_spaces_and_keep_line_numbering():
    src = "float a; // tail\nfloat b; /* start\n still\n end */ float c;\nfloat d;\n"
    pre, sink = run(src)
    lines = out_lines(pre)
    assert lines[:5] == ["float a;", "float b;", "", "        float c;", "float d;"]
    assert pre.locate(4, 9) == ("a.frag", 4, 9) and not sink.items


def test_block_comment_inside_a_directive_continues_it():
    assert body("#define A 1 /* a\n comment */ + 2\nint y = A;") == "int y = 1 + 2;"


def test_line_continuation_in_directives_and_text():
    src = "#define B 1 + \\\n    2\nint y = B;\nfloat lo\\\nng = 3.0;\n"
    pre, sink = run(src)
    assert not sink.items
    lines = out_lines(pre)
    assert len(lines) == 6 and lines[2] == "int y = 1 + 2;"
    assert lines[3].split() == ["float", "long"] and lines[4].split() == ["=", "3.0;"]
    assert pre.locate(5, lines[4].index("=") + 1) == ("a.frag", 5, 4)


def test_crlf_line_ends_and_byte_order_mark():
    pre, sink = run("\ufeff#version 120\r\n#define K 1\r\nint k = K;\r\n")
    assert not sink.items and pre.version == 120
    assert out_lines(pre)[2] == "int k = 1;"


def test_unterminated_comment_is_located_at_its_start():
    _, sink = run("int x;\n  /* never closed\n\n")
    assert only_error(sink) == (2, 3, "unterminated /* comment")


# --------------------------------------------------------------------------- positions
def test_untouched_lines_are_copied_verbatim():
    src = "#version 120\nuniform\tfloat k;   \n  vec3 n = normalize(v); // c\n"
    pre, _ = run(src)
    assert out_lines(pre)[1] == "uniform\tfloat k;   "
    assert out_lines(pre)[2] == "  vec3 n = normalize(v);"
    assert all(pre.locate(2, c) == ("a.frag", 2, c) for c in range(1, 20))


def test_positions_after_a_longer_and_a_shorter_expansion():
    pre, _ = run("#define LONG longer_text_here\n#define SHORTENED 1\nx = LONG + y; z = SHORTENED + w;\n")
    line = out_lines(pre)[2]
    original = "x = LONG + y; z = SHORTENED + w;"
    for name in ("y", "z", "w", "+ y", "+ w", ";"):
        assert pre.locate(3, line.index(name) + 1) == ("a.frag", 3, original.index(name) + 1), name


def test_columns_inside_an_expansion_map_to_the_use_site():
    pre, _ = run("#define F(a) (a * 2.0 + OFFSET)\n#define OFFSET 0.5\nfloat v = F(t);\n")
    line = out_lines(pre)[2]
    assert line.startswith("float v = (t * 2.0 + 0.5)")
    for column in range(11, 11 + len("(t * 2.0 + 0.5)")):
        assert pre.locate(3, column) == ("a.frag", 3, 11)
    # a span ending inside the expansion covers the whole use 'F(t)'
    end = line.index(";")
    assert pre.span(3, 11, 3, end + 1) == Span("a.frag", 3, 11, 3, 15)
    assert pre.span(3, end + 1, 3, end + 2) == Span("a.frag", 3, 15, 3, 16)


def test_locate_outside_the_text_continues_numbering():
    pre, _ = run("#line 9\nx\n")  # 3 output lines; line 2 is reported as 10 (GLSL 1.10 rule)
    assert pre.locate(2, 1) == ("a.frag", 10, 1)
    assert pre.locate(5, 1) == ("a.frag", 13, 1)


IDENTS = ["a", "bb", "c1", "dd_", "e"]
MACRO_USES = ["M", "MM", "F(x)", "F(q + M)", "F(F(1))", "G(yy + 1)", "E", "F(\n q)", "F\n(q)"]
MACROS = "#define M (1 + 2)\n#define MM 77777777\n#define F(x) ((x) * 3.0)\n#define G(y) F(y) + M\n#define E\n"


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.lists(st.one_of(st.sampled_from(IDENTS), st.sampled_from(MACRO_USES),
                                   st.sampled_from(["+", "*", ";", "(", ")", ".", "1.0", "2"])),
                         max_size=8).map(lambda parts: (" " if parts else "").join(parts)),
                min_size=1, max_size=6))
def test_plain_identifiers_always_locate_to_themselves(lines):
    """Every identifier not produced by a macro maps back to where it was written."""
    src = MACROS + "\n".join(lines) + "\n"
    pre, sink = run(src)
    assert not sink.items, sink.format()
    original = src.split("\n")
    out = out_lines(pre)
    assert len(out) == len(original)
    for k, text in enumerate(out, start=1):
        for m in re.finditer(r"\b[a-e][a-z0-9_]*", text):
            file, line, col = pre.locate(k, m.start() + 1)
            assert (file, line) == ("a.frag", k)
            assert original[k - 1][col - 1:col - 1 + len(m.group())] == m.group(), (text, m.group())


# --------------------------------------------------------------------------- robustness, speed
FRAGMENTS = [
    "#version 120", "#version 100", "#version 7", "#define", "#define A", "#define A 1", "#define F(x) x ## x",
    "#define F(", "#define G(a,b) a+b", "#undef A", "#undef", "#if", "#if A", "#if 1/0", "#if (", "#if defined(",
    "#ifdef", "#ifdef A", "#ifndef F", "#elif", "#elif 0", "#else", "#endif", "#line", "#line 3 4", "#line 99 x",
    "#error", "#error boom", "#pragma x", "#extension", "#extension all : enable", "#extension E : warn", "#",
    "#bogus", "/*", "*/", "//", "\\", "A", "F(", "F(1,2)", "G(1)", "G(", ")", "(", ",", "__LINE__", "__FILE__",
    "GL_ES", "1", "0x", "08", "1e", "?", ":", "&&", "||", "!", "~", "<<", ">>", "-", "\t", " ", "é", "\x00", "defined",
]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.lists(st.sampled_from(FRAGMENTS), max_size=6).map(" ".join), max_size=12),
       st.dictionaries(st.sampled_from(["A", "F(x)", "GL_X", "B__C", "1"]), st.sampled_from(["", "1", "(", "/*", "1\n2", "\\"]),
                       max_size=2))
def test_directive_soup_never_raises(lines, defines):
    src = "\n".join(lines)
    pre, sink = run(src, defines)
    assert isinstance(pre, PreprocessedSource)
    assert len(out_lines(pre)) == len(src.split("\n"))
    for d in sink.items:
        assert d.span is None or d.span.line >= 0 and d.span.column >= 1
    sink.format(pre.sources)  # excerpts must not fail either
    for k in range(1, len(out_lines(pre)) + 2):
        pre.locate(k, 1)


def corpus_files() -> list[Path]:
    return sorted(ROOT.glob("tests/corpus/valid/*.frag")) + sorted(ROOT.glob("shaders/**/*.frag"))


PREPROCESSOR_FAILURES = sorted(ROOT.glob("tests/corpus/invalid/pp_*.frag")) + sorted(
    ROOT.glob("tests/corpus/invalid/version_not_first.frag"))


@pytest.mark.parametrize("path", PREPROCESSOR_FAILURES, ids=lambda p: p.name)
def test_invalid_corpus_preprocessor_errors(path):
    """Each file says '// E: line:col text' for the error it must produce."""
    text = path.read_text(encoding="utf-8")
    line, col, fragment = re.search(r"// E: (\d+):(\d+) (.*)", text).groups()
    _, sink = run(text, filename=path.name)
    assert any(d.span and (d.span.line, d.span.column) == (int(line), int(col)) and fragment in d.message
               for d in sink.errors), sink.format()


def test_corpus_preprocesses_cleanly_and_fast():
    files = corpus_files()
    assert files, "tests/corpus holds no shaders"
    texts = [(str(f), f.read_text(encoding="utf-8")) for f in files]
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        results = [run(text, filename=name) for name, text in texts]
        best = min(best, time.perf_counter() - start)
    for (name, text), (pre, sink) in zip(texts, results):
        assert not sink.has_errors, sink.format(pre.sources)
        assert len(out_lines(pre)) == len(text.split("\n")), name
    # The budget is 100 ms for ~60 shaders; allow slack for a loaded CI machine.
    assert best < 0.25 * max(1, len(files) / 60), f"{best * 1000:.1f} ms for {len(files)} files"
