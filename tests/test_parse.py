"""Tests for stage 2, the GLSL parser (smcheck/frontend/parse.py + smcheck/frontend/glsl.lark).

Inputs are built as ``PreprocessedSource`` by hand (directive lines blanked), so these tests do
not depend on the preprocessor.  Expressions are compared through a compact s-expression form,
whole shaders through golden ``glsl_ast.dump`` files under tests/golden/ast/.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from smcheck.frontend import glsl_ast as A
from smcheck.diagnostics import DiagnosticSink, Span
from smcheck.frontend.parse import MAX_NESTING, glsl_parser, parse
from smcheck.frontend.preprocess import PreprocessedSource

GOLDEN_AST = Path(__file__).parent / "golden" / "ast"


# ---------------------------------------------------------------- helpers
def source(text: str, version: int = 120, es: bool = False, filename: str = "t.frag", **extra) -> PreprocessedSource:
    return PreprocessedSource(text=text, filename=filename, version=version, es=es, line_map=[], **extra)


def run(text: str, **kw) -> tuple[A.TranslationUnit | None, DiagnosticSink]:
    sink = DiagnosticSink()
    return parse(source(text, **kw), sink), sink


def parse_ok(text: str, **kw) -> A.TranslationUnit:
    unit, sink = run(text, **kw)
    assert unit is not None and not sink.has_errors, sink.format()
    return unit


def errors(text: str, **kw) -> list[str]:
    """Headlines (``file:line:col: error: message``) of the errors for ``text``."""
    _, sink = run(text, **kw)
    return [d.headline() for d in sink.errors]


def expr(text: str, **kw) -> A.Expr:
    """The AST of one expression, parsed as the initialiser of a global."""
    decl = parse_ok(f"float v = {text};", **kw).decls[0]
    return decl.declarators[0].init


def body(text: str, **kw) -> tuple[A.Stmt, ...]:
    """The statements of ``void main() { <text> }``."""
    return parse_ok(f"void main() {{ {text} }}", **kw).decls[0].body.stmts


def sexpr(node) -> str:
    """``a + b * c`` -> ``(+ a (* b c))``: a compact, readable form of an expression tree."""
    match node:
        case A.Name(name=name):
            return name
        case A.IntLit(value=value):
            return str(value)
        case A.FloatLit(text=text):
            return text
        case A.BoolLit(value=value):
            return str(value).lower()
        case A.Binary(op=op, left=left, right=right) | A.Assign(op=op, target=left, value=right):
            return f"({op} {sexpr(left)} {sexpr(right)})"
        case A.Unary(op=op, operand=operand):
            return f"({op} {sexpr(operand)})"
        case A.Postfix(op=op, operand=operand):
            return f"(post{op} {sexpr(operand)})"
        case A.Ternary(cond=c, then=t, otherwise=o):
            return f"(? {sexpr(c)} {sexpr(t)} {sexpr(o)})"
        case A.Sequence(items=items):
            return "(, " + " ".join(map(sexpr, items)) + ")"
        case A.Call(callee=callee, args=args, constructor=ctor):
            head = "new " + callee if ctor is not None else callee
            return f"({head}" + "".join(" " + sexpr(a) for a in args) + ")"
        case A.Field(base=base, name=name):
            return f"(. {sexpr(base)} {name})"
        case A.Index(base=base, index=index):
            return f"([] {sexpr(base)} {sexpr(index)})"
    raise AssertionError(f"no s-expression for {node!r}")


def at(span: Span) -> tuple[int, int, int | None, int | None]:
    return (span.line, span.column, span.end_line, span.end_column)


def hand_preprocess(text: str, filename: str) -> PreprocessedSource:
    """Just enough of a preprocessor for the golden shaders: blank directives, read #version/#extension."""
    version, es, extensions, lines = 110, False, [], []
    for number, line in enumerate(text.splitlines(), 1):
        words = line.replace(":", " ").split()
        if words and words[0] == "#version":
            version = int(words[1])
            es = version == 100 or words[2:3] == ["es"]
        elif words and words[0] == "#extension":
            extensions.append((words[1], words[2], Span(filename, number, 1)))
        lines.append("" if line.lstrip().startswith("#") else line)
    return PreprocessedSource("\n".join(lines) + "\n", filename, version=version, es=es, extensions=extensions)


# ---------------------------------------------------------------- literals
@pytest.mark.parametrize(
    "text, value",
    [("0", 0), ("42", 42), ("0x1F", 31), ("0XfF", 255), ("017", 15), ("00", 0), ("4294967295", 2**32 - 1)],
)
def test_int_literals(text, value):
    lit = expr(text)
    assert isinstance(lit, A.IntLit) and lit.value == value


def test_unsigned_suffix_is_accepted_from_130():
    assert expr("7u", version=330).value == 7
    assert expr("0x10U", version=130).value == 16


@pytest.mark.parametrize("text, value", [("1.", 1.0), (".5", 0.5), ("1e-3", 0.001), ("2E+2", 200.0), ("1.0f", 1.0), ("3.5F", 3.5), ("6.e1", 60.0)])
def test_float_literals_keep_their_spelling(text, value):
    lit = expr(text)
    assert isinstance(lit, A.FloatLit) and lit.value == value and lit.text == text


def test_bool_literals():
    assert sexpr(expr("true || false")) == "(|| true false)"


@pytest.mark.parametrize(
    "text, kw, message",
    [
        ("09", {}, "invalid digit in octal constant '09'"),
        ("4294967296", {}, "integer constant '4294967296' is too large"),
        ("1u", {"version": 120}, "unsigned integer constants ('u' suffix) require GLSL 1.30"),
        ("1.0f", {"version": 110}, "the 'f' suffix on floating-point constants requires GLSL 1.20"),
        ("1.0f", {"version": 100, "es": True}, "(this is GLSL ES 1.00)"),
    ],
)
def test_literal_errors(text, kw, message):
    found = errors(f"float v = {text};", **kw)
    assert len(found) == 1 and message in found[0], found
    assert found[0].startswith("t.frag:1:11: error:")


# ---------------------------------------------------------------- operators and precedence
@pytest.mark.parametrize(
    "text, tree",
    [
        ("a + b * c", "(+ a (* b c))"),
        ("a - b - c", "(- (- a b) c)"),
        ("a / b % c", "(% (/ a b) c)"),
        ("a << 1 + b", "(<< a (+ 1 b))"),
        ("a < b == c > d", "(== (< a b) (> c d))"),
        ("a <= b != c >= d", "(!= (<= a b) (>= c d))"),
        ("a & b ^ c | d", "(| (^ (& a b) c) d)"),
        ("a | b && c", "(&& (| a b) c)"),
        ("a && b ^^ c || d", "(|| (^^ (&& a b) c) d)"),
        ("!a && -b", "(&& (! a) (- b))"),
        ("~a >> +b", "(>> (~ a) (+ b))"),
        ("a ? b : c ? d : e", "(? a b (? c d e))"),
        ("a || b ? c + d : e", "(? (|| a b) (+ c d) e)"),
        ("(a + b) * c", "(* (+ a b) c)"),
        ("-a.x", "(- (. a x))"),
        ("a++ + ++b", "(+ (post++ a) (++ b))"),
        ("--a[i]", "(-- ([] a i))"),
        ("a[i][j].xy", "(. ([] ([] a i) j) xy)"),
        ("-(-a)", "(- (- a))"),
    ],
)
def test_precedence_and_associativity(text, tree):
    assert sexpr(expr(text)) == tree


@pytest.mark.parametrize("op", ["=", "+=", "-=", "*=", "/=", "%=", "<<=", ">>=", "&=", "^=", "|="])
def test_assignment_operators(op):
    (stmt,) = body(f"a {op} b;")
    assert isinstance(stmt, A.ExprStmt) and sexpr(stmt.expr) == f"({op} a b)"


def test_assignment_is_right_associative_and_comma_is_lowest():
    (stmt,) = body("a = b = c, d += 1;")
    assert sexpr(stmt.expr) == "(, (= a (= b c)) (+= d 1))"


def test_comma_sequence_is_flat():
    (stmt,) = body("a++, b++, c++;")
    assert isinstance(stmt.expr, A.Sequence) and len(stmt.expr.items) == 3


def test_ternary_branch_takes_an_assignment_in_the_middle():
    (stmt,) = body("x = c ? a = 1 : b;")
    assert sexpr(stmt.expr) == "(= x (? c (= a 1) b))"


# ---------------------------------------------------------------- calls and constructors
def test_builtin_call_is_not_a_constructor():
    call = expr("texture2D(s, uv).rgb")
    assert sexpr(call) == "(. (texture2D s uv) rgb)"
    assert call.base.constructor is None


@pytest.mark.parametrize("type_name", ["vec3", "mat3", "mat2x4", "ivec2", "bvec4", "float", "int", "bool"])
def test_vector_matrix_scalar_constructors(type_name):
    call = expr(f"{type_name}(1.0, x)")
    assert call.callee == type_name and call.constructor == A.TypeSpec(call.constructor.span, type_name)


def test_call_without_arguments():
    assert sexpr(expr("f()")) == "(f)"


def test_struct_constructor_uses_the_declared_type_name():
    unit = parse_ok("struct Light { vec3 d; float k; }; Light l = Light(vec3(0.0), 1.0);")
    call = unit.decls[1].declarators[0].init
    assert sexpr(call) == "(new Light (new vec3 0.0) 1.0)"
    assert call.constructor.name == "Light" and call.constructor.struct is None


def test_array_constructor_sized_and_unsized():
    sized = expr("float[3](1.0, 2.0, 3.0)[1]").base
    assert sized.constructor.array_size == A.IntLit(sized.constructor.array_size.span, 3)
    unsized = expr("vec2[](vec2(0.0), vec2(1.0))")
    assert unsized.constructor.unsized_array and unsized.constructor.array_size is None


def test_array_syntax_on_the_type_is_rejected_before_120():
    found = errors("float v = float[2](1.0, 2.0)[0];", version=110)
    assert found == ["t.frag:1:16: error: array types written on the type ('float[...]') require GLSL 1.20 or GLSL ES 3.00 (this is GLSL 1.10)"]
    assert errors("float v = float[2](1.0, 2.0)[0];", version=300, es=True) == []


def test_struct_definition_is_not_a_constructor():
    found = errors("void main() { struct S { float a; }(1.0); }")
    assert any("a struct definition cannot be used as a constructor" in f for f in found)


# ---------------------------------------------------------------- declarations and qualifiers
@pytest.mark.parametrize(
    "text, fields",
    [
        ("uniform vec3 a;", {"storage": "uniform"}),
        ("varying vec2 a;", {"storage": "varying"}),
        ("attribute vec4 a;", {"storage": "attribute"}),
        ("in vec2 a;", {"storage": "in"}),
        ("out vec4 a;", {"storage": "out"}),
        ("const float a = 1.0;", {"storage": "const"}),
        ("centroid in vec2 a;", {"storage": "in", "centroid": True}),
        ("centroid varying vec2 a;", {"storage": "varying", "centroid": True}),
        ("flat in int a;", {"storage": "in", "interpolation": "flat"}),
        ("smooth in vec3 a;", {"storage": "in", "interpolation": "smooth"}),
        ("noperspective in vec3 a;", {"storage": "in", "interpolation": "noperspective"}),
        ("invariant varying vec3 a;", {"storage": "varying", "invariant": True}),
        ("uniform highp vec3 a;", {"storage": "uniform", "precision": "highp"}),
        ("mediump float a;", {"precision": "mediump"}),
    ],
)
def test_qualifiers(text, fields):
    decl = parse_ok(text, version=330).decls[0]
    expected = A.Qualifiers(decl.qualifiers.span, **fields)
    assert decl.qualifiers == expected


def test_precision_is_recorded_on_the_type_too():
    decl = parse_ok("uniform lowp sampler2D s;").decls[0]
    assert decl.type.name == "sampler2D" and decl.type.precision == "lowp"


def test_layout_qualifier_ids_with_and_without_values():
    decl = parse_ok("layout(location = 1, index = 0, early) out vec4 color;", version=330).decls[0]
    assert [(l.name, l.value) for l in decl.qualifiers.layout] == [("location", 1), ("index", 0), ("early", None)]
    assert decl.qualifiers.storage == "out"


def test_precision_statement():
    (decl,) = parse_ok("precision mediump float;", version=100, es=True).decls
    assert isinstance(decl, A.PrecisionDecl) and decl.precision == "mediump" and decl.type.name == "float"


def test_qualifier_only_declaration():
    (decl,) = parse_ok("invariant gl_FragColor, gl_FragDepth;").decls
    assert isinstance(decl, A.QualifierDecl) and decl.qualifiers.invariant and decl.names == ("gl_FragColor", "gl_FragDepth")


def test_several_declarators_with_arrays_and_initialisers():
    (decl,) = parse_ok("float a, b[3], c = 1.0, d[] = float[](1.0);").decls
    names = [(d.name, d.array_size is not None, d.unsized_array, d.init is not None) for d in decl.declarators]
    assert names == [("a", False, False, False), ("b", True, False, False), ("c", False, False, True), ("d", False, True, True)]


def test_array_size_may_be_a_constant_expression():
    (decl,) = parse_ok("uniform vec4 v[N * 2 + 1];").decls
    assert sexpr(decl.declarators[0].array_size) == "(+ (* N 2) 1)"


def test_array_written_on_the_type():
    (decl,) = parse_ok("uniform float[4] weights;").decls
    assert sexpr(decl.type.array_size) == "4" and decl.declarators[0].array_size is None


def test_keyword_prefixes_are_identifiers():
    (decl,) = parse_ok("float vec3x, float_, inout2, sampler2Dfoo, iff;").decls
    assert [d.name for d in decl.declarators] == ["vec3x", "float_", "inout2", "sampler2Dfoo", "iff"]


@pytest.mark.parametrize(
    "text, message",
    [
        ("uniform varying float a;", "1:9: error: conflicting storage qualifiers: 'uniform' and 'varying'"),
        ("highp lowp float a;", "1:7: error: conflicting precision qualifiers: 'highp' and 'lowp'"),
        ("uniform uniform float a;", "1:9: error: conflicting qualifier: 'uniform' and 'uniform'"),
        ("void f(uniform float x) {}", "1:8: error: qualifier 'uniform' is not allowed on a function parameter"),
        ("struct S { uniform float a; };", "1:12: error: qualifier 'uniform' is not allowed on a struct member"),
        ("uniform float f() { return 1.0; }", "1:1: error: qualifier 'uniform' is not allowed on a function return type"),
        ("void main() { uniform float a; }", "1:15: error: 'uniform' variables must be declared at global scope"),
        ("void main() { invariant a; }", "1:15: error: qualifier-only declarations are only allowed at global scope"),
        ("uniform B { in float a; } b;", "1:13: error: qualifier 'in' is not allowed on a member of a 'uniform' block"),
        ("uniform B { flat float a; } b;", "1:13: error: interpolation, 'centroid' and 'invariant' are not allowed on a uniform block member"),
        ("void main() { uniform B { float a; } b; }", "1:15: error: uniform blocks must be declared at global scope"),
        ("in V { vec2 uv; } v;", "1:1: error: interface blocks ('in Name { ... };') are not supported by smcheck"),
        ("layout(std140) out O { vec4 c; };", "1:1: error: interface blocks ('out Name { ... };') are not supported by smcheck"),
        ("struct S { };", "1:1: error: a struct must have at least one member"),
    ],
)
def test_declaration_errors(text, message):
    found = errors(text, version=330)
    assert found == [f"t.frag:{message}"]


def test_declaration_without_declarators_is_a_warning():
    unit, sink = run("float;")
    assert unit is not None and unit.decls == ()
    assert [d.headline() for d in sink.items] == ["t.frag:1:1: warning: declaration does not declare anything"]


# ---------------------------------------------------------------- structs
def test_named_struct_declaration():
    (struct,) = parse_ok("struct Light { vec3 dir; highp float power, range[2]; };").decls
    assert isinstance(struct, A.StructDecl) and struct.name == "Light"
    assert [[d.name for d in f.declarators] for f in struct.fields] == [["dir"], ["power", "range"]]
    assert struct.fields[1].type.precision == "highp"


def test_struct_inline_in_a_declaration():
    (decl,) = parse_ok("uniform struct L { vec3 d; } light, lights[2];").decls
    assert isinstance(decl, A.VarDecl) and decl.type.name == "L" and decl.type.struct.name == "L"
    assert [d.name for d in decl.declarators] == ["light", "lights"]


def test_anonymous_inline_struct():
    (decl,) = parse_ok("struct { float a; } s;").decls
    assert decl.type.struct.name is None and decl.declarators[0].name == "s"


def test_nested_structs_and_struct_typed_members():
    unit = parse_ok("struct A { float x; }; struct B { A a; struct C { vec2 y; } c; }; B b;")
    outer = unit.decls[1]
    assert outer.fields[0].type.name == "A"
    assert outer.fields[1].type.struct.name == "C"
    assert unit.decls[2].type.name == "B"


def test_struct_names_are_types_only_after_their_declaration_and_not_after_a_dot():
    unit = parse_ok("struct S { float S2; }; S s; float f() { return s.S2 + S(1.0).S2; }")
    ret = unit.decls[2].body.stmts[0].value
    assert sexpr(ret) == "(+ (. s S2) (. (new S 1.0) S2))"
    # After '.', a struct's name is a plain field name (declared before the struct existed).
    unit = parse_ok("struct T { float S; }; struct S { float x; }; T t; float g = t.S;")
    assert sexpr(unit.decls[3].declarators[0].init) == "(. t S)"


def test_array_of_struct_written_on_the_type():
    (struct, decl) = parse_ok("struct L { float a; }; L[2] ls = L[2](L(1.0), L(2.0));").decls
    assert decl.type.name == "L" and sexpr(decl.type.array_size) == "2"
    assert sexpr(decl.declarators[0].init) == "(new L (new L 1.0) (new L 2.0))"


def test_a_struct_name_cannot_be_reused_as_a_variable_name():
    assert errors("struct S { float a; }; float S;") == ["t.frag:1:30: error: expected identifier before type name 'S'"]


def test_local_struct_declaration():
    (stmt, decl) = body("struct P { float h; } p; P q = P(1.0);")
    assert isinstance(stmt.decl, A.VarDecl) and stmt.decl.type.struct.name == "P"
    assert decl.decl.type.name == "P" and decl.decl.declarators[0].init.constructor.name == "P"


# ---------------------------------------------------------------- functions
def test_prototype_with_unnamed_and_array_parameters():
    (proto,) = parse_ok("float f(float, out vec2 y, inout vec3 z, const in float w[3]);").decls
    assert isinstance(proto, A.FunctionDecl) and proto.body is None
    summary = [(p.name, p.direction, p.const, p.array_size is not None) for p in proto.params]
    assert summary == [(None, "in", False, False), ("y", "out", False, False), ("z", "inout", False, False), ("w", "in", True, True)]


def test_void_parameter_list_is_empty():
    (fn,) = parse_ok("void main(void) {}").decls
    assert fn.params == () and fn.body == A.Block(fn.body.span, ())


def test_parameter_precision_and_return_precision():
    (fn,) = parse_ok("highp float f(mediump vec2 p) { return p.x; }", version=100, es=True).decls
    assert fn.return_type.precision == "highp"
    assert fn.params[0].precision == "mediump" and fn.params[0].type.precision == "mediump"


def test_overloads_are_separate_declarations():
    unit = parse_ok("float f(float x) { return x; } vec2 f(vec2 x) { return x; } float f(float, float);")
    assert [(d.name, d.return_type.name, d.body is not None) for d in unit.decls] == [("f", "float", True), ("f", "vec2", True), ("f", "float", False)]


def test_struct_parameter_and_return_type():
    unit = parse_ok("struct S { float a; }; S make(S s) { return s; }")
    fn = unit.decls[1]
    assert fn.return_type.name == "S" and fn.params[0].type.name == "S"


def test_function_name_span():
    (fn,) = parse_ok("\nvec3  shade(vec3 n) { return n; }").decls
    assert at(fn.name_span) == (2, 7, 2, 12)
    assert at(fn.span) == (2, 1, 2, 34)


# ---------------------------------------------------------------- statements
def test_every_statement_kind():
    stmts = body(
        "{ } ; float x = 1.0; x = 2.0; if (x > 1.0) x = 0.0; else x = 1.0;"
        " while (x < 3.0) x += 1.0; do x -= 1.0; while (x > 0.0);"
        " for (int i = 0; i < 4; i++) { if (i == 2) continue; if (i == 3) break; }"
        " if (x < 0.0) discard; return;"
    )
    kinds = [type(s).__name__ for s in stmts]
    assert kinds == ["Block", "ExprStmt", "DeclStmt", "ExprStmt", "If", "While", "DoWhile", "For", "If", "Return"]
    assert stmts[1].expr is None
    assert isinstance(stmts[8].then, A.Discard) and stmts[9].value is None
    loop_body = stmts[7].body.stmts
    assert isinstance(loop_body[0].then, A.Continue) and isinstance(loop_body[1].then, A.Break)


def test_return_with_value():
    (ret,) = body("return a * 2.0;")
    assert sexpr(ret.value) == "(* a 2.0)"


def test_dangling_else_binds_to_the_inner_if():
    (outer,) = body("if (a) if (b) x = 1; else x = 2;")
    assert outer.otherwise is None and isinstance(outer.then, A.If) and outer.then.otherwise is not None


def test_for_with_declaration_init_and_with_empty_parts():
    loop, forever = body("for (int i = 0, j = 1; i < j; ++i, j--) {} for (;;) break;")
    assert isinstance(loop.init, A.DeclStmt) and [d.name for d in loop.init.decl.declarators] == ["i", "j"]
    assert sexpr(loop.cond) == "(< i j)" and sexpr(loop.step) == "(, (++ i) (post-- j))"
    assert forever.init is None and forever.cond is None and forever.step is None and isinstance(forever.body, A.Break)


def test_for_with_expression_init():
    (loop,) = body("for (i = 0; i < 3; i += 1) x += 1.0;")
    assert isinstance(loop.init, A.ExprStmt) and sexpr(loop.init.expr) == "(= i 0)"


def test_do_while_and_while():
    do_loop, while_loop = body("do { x++; } while (x < 4); while (true) { }")
    assert isinstance(do_loop.body, A.Block) and sexpr(do_loop.cond) == "(< x 4)"
    assert sexpr(while_loop.cond) == "true"


def test_local_precision_statement_and_const():
    prec, const = body("precision highp float; const int n = 3;", version=100, es=True)
    assert isinstance(prec.decl, A.PrecisionDecl) and const.decl.qualifiers.storage == "const"


def test_switch_keeps_its_labels_among_the_statements():
    (switch,) = body("switch (i) { case 0: case 1 + 1: x = 1.0; break; default: x = 2.0; }", version=130)
    assert isinstance(switch, A.Switch) and sexpr(switch.selector) == "i"
    kinds = [type(s).__name__ for s in switch.body]
    assert kinds == ["CaseLabel", "CaseLabel", "ExprStmt", "Break", "CaseLabel", "ExprStmt"]
    assert sexpr(switch.body[1].value) == "(+ 1 1)" and switch.body[4].value is None
    assert at(switch.span)[:2] == (1, 15) and at(switch.body[4].span)[:2] == (1, 64)


def test_switch_needs_130_or_es300_and_labels_belong_directly_in_its_body():
    text = "void main() { switch (i) { case 0: x = 1.0; break; default: x = 2.0; } }"
    assert errors(text) == ["t.frag:1:15: error: 'switch' statements require GLSL 1.30 or GLSL ES 3.00 "
                            "(this is GLSL 1.20)"]
    assert errors(text, version=300, es=True) == []
    assert errors("void main() { default: x = 1.0; }") == ["t.frag:1:15: error: 'case' or 'default' label outside a switch statement"]
    nested = errors("void main() { switch (i) { case 0: if (b) { case 1: x = 1.0; } } }", version=130)
    assert nested == ["t.frag:1:45: error: 'case' and 'default' labels must be directly inside the switch "
                      "body, not nested in another statement"]


def test_comments_are_ignored():
    unit = parse_ok("/* a\n comment */ float a; // trailing\nfloat b;")
    assert [d.declarators[0].name for d in unit.decls] == ["a", "b"]
    assert at(unit.decls[1].span)[:2] == (3, 1)


def test_empty_file_and_stray_semicolons():
    assert parse_ok("").decls == ()
    assert len(parse_ok("; float a;; void main() {};").decls) == 2


# ---------------------------------------------------------------- spans
def test_spans_of_declarations_and_expressions():
    unit = parse_ok("uniform vec3 a;\nvoid main() {\n    gl_FragColor = vec4(a * 2.0, 1.0);\n}\n")
    decl, main = unit.decls
    assert at(decl.span) == (1, 1, 1, 16)
    assert at(decl.qualifiers.span) == (1, 1, 1, 8)
    assert at(decl.type.span) == (1, 9, 1, 13)
    assert at(decl.declarators[0].span) == (1, 14, 1, 15)
    assert at(main.span) == (2, 1, 4, 2)
    stmt = main.body.stmts[0]
    assert at(stmt.span) == (3, 5, 3, 39)
    assign = stmt.expr
    assert at(assign.span) == (3, 5, 3, 38)
    call = assign.value
    assert at(call.span) == (3, 20, 3, 38)
    assert at(call.args[0].span) == (3, 25, 3, 32)
    assert at(call.args[0].right.span) == (3, 29, 3, 32)


def test_statement_spans_include_keywords_and_semicolons():
    loop, ret = body("for (int i = 0; i < 2; i++) x++; return x;")
    assert at(loop.span) == (1, 15, 1, 47)
    assert at(loop.init.span) == (1, 20, 1, 30)
    assert at(ret.span) == (1, 48, 1, 57)


def test_spans_are_mapped_through_the_line_map():
    pre = PreprocessedSource(
        text="\nfloat a = b;\n",
        filename="out.frag",
        line_map=[("orig.frag", 7, ()), ("orig.frag", 12, ())],
    )
    unit = parse(pre, DiagnosticSink())
    decl = unit.decls[0]
    assert decl.span == Span("orig.frag", 12, 1, 12, 13)
    assert decl.declarators[0].init.span == Span("orig.frag", 12, 11, 12, 12)


def test_syntax_errors_are_mapped_through_the_line_map():
    pre = PreprocessedSource(text="float a = ;\n", filename="out.frag", line_map=[("inc.glsl", 40, ())])
    sink = DiagnosticSink()
    assert parse(pre, sink) is None
    assert [d.headline() for d in sink.errors] == ["inc.glsl:40:11: error: unexpected ';'"]


# ---------------------------------------------------------------- the unit
def test_unit_carries_version_es_and_extensions():
    pre = source("void main() {}", version=100, es=True, extensions=[("GL_OES_standard_derivatives", "enable", Span("t.frag", 2, 1))])
    unit = parse(pre, DiagnosticSink())
    assert (unit.version, unit.es, unit.extensions) == (100, True, (("GL_OES_standard_derivatives", "enable"),))


def test_parser_is_built_once():
    assert glsl_parser() is glsl_parser()


# ---------------------------------------------------------------- syntax errors
@pytest.mark.parametrize(
    "text, expected",
    [
        ("float x = 1.0\nvec3 y;", "1:14: error: expected ';' after declaration"),
        ("void main() { x = a b; }", "1:20: error: expected ';' after expression"),
        ("void main() { return x y; }", "1:23: error: expected ';' after return statement"),
        ("void main() { x = }", "1:19: error: unexpected '}'"),
        ("void main() { if (x { } }", "1:21: error: expected ')' before '{'"),
        ("void main() { a = f(1, 2; }", "1:25: error: expected ')' before ';'"),
        ("void main() { a[1 = 2; }", "1:22: error: expected ']' before ';'"),
        ("void main() { a = b ? c d; }", "1:25: error: expected ':' before identifier 'd'"),
        ("void main() { float = 3.0; }", "1:21: error: expected identifier before '='"),
        ("struct S { float a; }\nvoid main() {}", "1:22: error: expected ';' after struct definition"),
        ("void main() { else x = 1; }", "1:15: error: unexpected 'else'"),
        ("x = 1;", "1:1: error: unexpected identifier 'x'"),
        ("uniform vec3 a", "1:15: error: expected ';' at end of file"),
        ("void main() {\n  if (a) {", "2:11: error: expected '}' at end of file"),
        ("float f(", "1:9: error: expected ')' at end of file"),
        ("float a = 2.0 *", "1:16: error: unexpected end of file"),
        ("void main() { } }", "1:17: error: unexpected '}'"),
        ("float a = 1.0 @ 2.0;", "1:15: error: unexpected character '@'"),
    ],
)
def test_syntax_error_messages_and_positions(text, expected):
    unit, sink = run(text)
    assert unit is None
    assert [d.headline() for d in sink.errors][:1] == [f"t.frag:{expected}"]
    assert all(d.code in ("E-syntax", "E-char") for d in sink.errors)


def test_no_raw_lark_text_in_messages():
    for text in ("void main() { x = }", "float f(float a b) {}", "int 3;"):
        for message in errors(text):
            assert "Token" not in message and "Expected one of" not in message and "__ANON" not in message, message


def test_two_errors_in_one_function_are_both_reported():
    found = errors("void main() {\n  x = a b;\n  y = 2.0;\n  z = ;\n}\n")
    assert found == ["t.frag:2:8: error: expected ';' after expression", "t.frag:4:7: error: unexpected ';'"]


def test_errors_in_separate_top_level_declarations_are_all_reported():
    text = "uniform vec3 a\nuniform vec3 b;\nstruct S { float s t; };\nvoid main() { if (a.x) { b = ; } }\nfloat g() { return 1.0 }\n"
    assert errors(text) == [
        "t.frag:1:15: error: expected ';' after declaration",
        "t.frag:3:19: error: expected ';' after declaration",
        "t.frag:4:30: error: unexpected ';'",
        "t.frag:5:23: error: expected ';' after return statement",
    ]


def test_error_inside_a_for_header_skips_the_whole_loop():
    found = errors("void main() { for (int i = 0 i < 3; i++) { x = 1.0; } y = 2.0 }")
    assert found == ["t.frag:1:29: error: expected ';' after declaration", "t.frag:1:62: error: expected ';' after expression"]


def test_one_mistake_gives_one_message():
    # A missing ')' must not produce a cascade for the rest of the statement.
    assert len(errors("void main() { if (a && (b || c) { x = 1.0; } }")) == 1


def test_bad_characters_are_reported_and_parsing_goes_on():
    found = errors("float a = 1.0; $\nvoid main() { int b = 2 }")
    assert found == ["t.frag:1:16: error: unexpected character '$'", "t.frag:2:24: error: expected ';' after declaration"]


def test_error_count_is_capped():
    _, sink = run("void main() {\n" + "x = ;\n" * 200 + "}")
    assert len(sink.errors) == 25 and "too many errors" in sink.items[-1].message


def test_absurd_nesting_is_a_diagnostic_not_a_crash():
    unit, sink = run("float a = " + "-" * 5000 + "1.0;")
    assert unit is None and [d.code for d in sink.errors] == ["E-nesting"]
    assert parse_ok("float a = " + "(" * 200 + "1.0" + ")" * 200 + ";").decls[0].declarators[0].init.value == 1.0


def test_nesting_error_points_at_the_deep_part():
    (error,) = errors("float a = 1.0;\nfloat b = " + "-(" * 300 + "1.0" + ")" * 300 + ";")
    assert error.startswith("t.frag:2:") and f"more than {MAX_NESTING} levels" in error
    assert parse_ok("float a = " + "-(" * 100 + "1.0" + ")" * 100 + ";")  # deep, but within the limit


def _left_spine(node, attribute: str) -> list:
    """The nodes of a left-deep chain, outermost first, followed by its innermost operand."""
    spine = [node]
    while isinstance(spine[-1], (A.Binary, A.Field, A.Index)):
        spine.append(getattr(spine[-1], attribute))
    return spine


def test_a_long_flat_sum_is_a_chain_not_nesting():
    terms = [f"x{i}" for i in range(2000)]
    spine = _left_spine(expr(" + ".join(terms)), "left")
    assert [b.right.name for b in spine[:-1]] == terms[:0:-1]  # left-associative: ((x0 + x1) + x2) ...
    assert spine[-1].name == "x0" and {b.op for b in spine[:-1]} == {"+"}
    lines = A.dump(spine[0]).splitlines()  # the dump copes with the depth too
    assert len(lines) == 1999 + 2000 and lines[-1] == "  right: Name name='x1999'"


def test_long_field_and_index_chains_are_chains():
    fields = _left_spine(expr("s" + ".a" * 600), "base")
    assert len(fields) == 601 and fields[-1].name == "s"
    indices = _left_spine(expr("m" + "[1]" * 600), "base")
    assert len(indices) == 601 and all(i.index.value == 1 for i in indices[:-1])


def test_long_argument_lists_and_sequences():
    call = expr("f(" + ", ".join(["1.0"] * 600) + ")")
    assert isinstance(call, A.Call) and len(call.args) == 600
    (stmt,) = body("x = 1.0" + ", x = 1.0" * 600 + ";")
    assert isinstance(stmt.expr, A.Sequence) and len(stmt.expr.items) == 601


def test_a_long_else_if_chain_is_a_chain():
    (stmt,) = body(" else ".join(f"if (u > {i}.0) x = {i}.0;" for i in range(600)) + " else x = -1.0;")
    links = 0
    while isinstance(stmt, A.If):
        assert stmt.cond.right.value == links
        stmt, links = stmt.otherwise, links + 1
    assert links == 600 and isinstance(stmt, A.ExprStmt)


def test_interface_block_node_keeps_its_names():
    unit, sink = run("uniform B { vec4 v; float w, z; } b;\nin V { vec2 uv; };", version=330)
    assert len(sink.errors) == 1  # the in block; uniform blocks are supported
    named, anonymous = unit.decls
    assert isinstance(named, A.InterfaceBlock) and (named.qualifiers.storage, named.block_name, named.instance) == ("uniform", "B", "b")
    assert [d.name for m in named.members for d in m.declarators] == ["v", "w", "z"]
    assert anonymous.instance is None and anonymous.qualifiers.storage == "in"


def test_syntax_error_result_is_none_but_semantic_problems_keep_the_unit():
    unit, sink = run("float a = 09;")
    assert unit is not None and sink.has_errors


# ---------------------------------------------------------------- golden AST dumps
GOLDEN_SHADERS = sorted(p.name for p in GOLDEN_AST.glob("*.frag"))


def test_golden_shaders_are_present():
    assert len(GOLDEN_SHADERS) >= 6


@pytest.mark.parametrize("name", GOLDEN_SHADERS)
def test_golden_ast(name, golden):
    text = (GOLDEN_AST / name).read_text(encoding="utf-8")
    sink = DiagnosticSink()
    unit = parse(hand_preprocess(text, name), sink)
    assert unit is not None and not sink.items, sink.format({name: text})
    golden(f"ast/{Path(name).stem}.ast", A.dump(unit, spans=True))


# ---------------------------------------------------------------- robustness
_WORDS = [
    "void", "float", "int", "vec3", "vec4", "mat3", "sampler2D", "struct", "S", "uniform", "varying", "in", "out",
    "inout", "const", "highp", "precision", "layout", "location", "invariant", "flat", "centroid", "if", "else",
    "for", "while", "do", "break", "continue", "discard", "return", "true", "false", "x", "main", "gl_FragColor",
    "1", "0x1F", "017", "1u", "1.0", ".5", "1e-3", "2.0f", "09", "99999999999",
]
_PUNCT = list("{}()[];,.=+-*/%<>!~?:&|^") + ["++", "--", "&&", "||", "^^", "<<", ">>", "+=", "<<=", "==", "!="]
_GARBAGE = ["@", "$", "#", "\\", "'", '"', "`", "é", "\x00", "/*", "*/", "//"]

token_soup = st.lists(st.sampled_from(_WORDS + _PUNCT + _GARBAGE), max_size=60).flatmap(
    lambda tokens: st.lists(st.sampled_from([" ", "\n", "", "\t"]), min_size=len(tokens), max_size=len(tokens)).map(
        lambda gaps: "".join(t + g for t, g in zip(tokens, gaps))
    )
)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(text=token_soup, version=st.sampled_from([(110, False), (120, False), (330, False), (100, True)]))
def test_token_soup_gives_a_unit_or_diagnostics(text, version):
    sink = DiagnosticSink()
    unit = parse(source(text, version=version[0], es=version[1]), sink)
    assert unit is None or isinstance(unit, A.TranslationUnit)
    if unit is None:
        assert sink.has_errors
    line_count = text.count("\n") + 1
    for diag in sink.items:
        assert diag.span is not None and 1 <= diag.span.line <= line_count + 1 and diag.span.column >= 1


@settings(max_examples=150, deadline=None)
@given(data=st.data())
def test_mutated_real_shaders_never_crash(data):
    name = data.draw(st.sampled_from(GOLDEN_SHADERS))
    text = hand_preprocess((GOLDEN_AST / name).read_text(encoding="utf-8"), name).text
    start = data.draw(st.integers(0, len(text)))
    cut = data.draw(st.integers(0, 12))
    insert = data.draw(st.sampled_from(["", ";", "}", "{", "(", ")", "else", "float", "=", "@"]))
    sink = DiagnosticSink()
    unit = parse(source(text[:start] + insert + text[start + cut :], filename=name), sink)
    assert unit is not None or sink.has_errors
