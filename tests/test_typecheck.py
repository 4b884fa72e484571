"""Stage 3: the type checker and the built-in table, driven through the real front end.

Each rule has a passing and a failing shader.  ``errors(src)`` returns the error messages; the
negative cases assert on a stable fragment of the message and on the reported line.
"""

from __future__ import annotations

import re
from dataclasses import fields, is_dataclass
from pathlib import Path

import pytest

from smcheck.frontend import glsl_ast as A
from smcheck.frontend.builtins import BUILTIN_FUNCTIONS, unavailable_reason
from smcheck.diagnostics import DiagnosticSink, SmcheckError
from smcheck.frontend.load import compile_source
from smcheck.frontend.typecheck import ERROR, check, fold, parse_swizzle
from smcheck.frontend.types import FLOAT, INT, Type


def compile_ok(src: str):
    result = compile_source(src, "t.frag")
    assert result.sink.errors == [], result.sink.format(result.sources)
    return result.unit


def errors(src: str) -> list[str]:
    result = compile_source(src, "t.frag")
    return [d.message for d in result.sink.errors]


def error_lines(src: str) -> list[tuple[int, str]]:
    result = compile_source(src, "t.frag")
    return [(d.span.line, d.message) for d in result.sink.errors]


def walk(node):
    """Every AST node under ``node`` (depth first, annotations not followed)."""
    if isinstance(node, tuple):
        for item in node:
            yield from walk(item)
        return
    if not (is_dataclass(node) and isinstance(node, A.Node)):
        return
    yield node
    for f in fields(node):
        if f.name not in ("ty", "ref", "swizzle", "span"):
            yield from walk(getattr(node, f.name))


def find(unit, cls, **attrs):
    return [n for n in walk(unit) if isinstance(n, cls) and all(getattr(n, k) == v for k, v in attrs.items())]


def declarator(unit, name) -> A.Declarator:
    (d,) = find(unit, A.Declarator, name=name)
    return d


def main_body(body: str, header: str = "", version: str = "#version 120") -> str:
    return f"{version}\n{header}\nvoid main() {{\n{body}\n}}\n"


# ---------------------------------------------------------------- built-in table
def test_gentype_expansion_gives_concrete_overloads():
    mix = {f.signature() for f in BUILTIN_FUNCTIONS["mix"]}
    assert "mix(vec3, vec3, float)" in mix and "mix(vec3, vec3, vec3)" in mix
    assert "mix(float, float, float)" in mix
    assert len([f for f in BUILTIN_FUNCTIONS["min"] if f.params == (FLOAT, FLOAT)]) == 1  # deduplicated
    assert {str(f.result) for f in BUILTIN_FUNCTIONS["lessThan"]} == {"bvec2", "bvec3", "bvec4"}
    proj = {f.signature() for f in BUILTIN_FUNCTIONS["texture2DProj"]}
    assert proj == {"texture2DProj(sampler2D, vec3)", "texture2DProj(sampler2D, vec3, float)",
                    "texture2DProj(sampler2D, vec4)", "texture2DProj(sampler2D, vec4, float)"}
    outer = {f.signature(): str(f.result) for f in BUILTIN_FUNCTIONS["outerProduct"]}
    assert outer["outerProduct(vec3, vec2)"] == "mat2x3"
    assert [f.directions for f in BUILTIN_FUNCTIONS["modf"]][0] == ("in", "out")


@pytest.mark.parametrize("name, version, es, extensions, expected", [
    ("texture2D", 110, False, set(), None),
    ("texture2D", 100, True, set(), None),
    ("texture2D", 330, False, set(), "removed in GLSL 3.30"),
    ("texture", 120, False, set(), "requires GLSL 1.30"),
    ("texture", 330, False, set(), None),
    ("texture2DLod", 120, False, set(), "GL_ARB_shader_texture_lod"),
    ("texture2DLod", 120, False, {"GL_ARB_shader_texture_lod"}, None),
    ("texture2DLod", 100, True, set(), "GL_EXT_shader_texture_lod"),
    ("texture2DLod", 100, True, {"GL_EXT_shader_texture_lod"}, None),
    ("dFdx", 110, False, set(), None),
    ("dFdx", 100, True, set(), "GL_OES_standard_derivatives"),
    ("transpose", 110, False, set(), "requires GLSL 1.20"),
    ("roundEven", 130, False, set(), None),
])
def test_builtin_availability(name, version, es, extensions, expected):
    reason = unavailable_reason(BUILTIN_FUNCTIONS[name][0].availability, version, es, extensions)
    if expected is None:
        assert reason is None
    else:
        assert reason is not None and expected in reason


# ---------------------------------------------------------------- names and scopes
def test_every_expression_is_typed_and_names_resolved():
    unit = compile_ok(main_body("vec3 n = normalize(vec3(uv, 1.0)); gl_FragColor = vec4(n * 0.5, 1.0);",
                                "varying vec2 uv;"))
    exprs = [n for n in walk(unit) if isinstance(n, A.Expr)]
    assert exprs and all(e.ty is not None and e.ty != ERROR for e in exprs)
    assert all(n.ref is not None for n in walk(unit) if isinstance(n, (A.Name, A.Call)))
    uses = find(unit, A.Name, name="n")
    assert uses[0].ref is declarator(unit, "n").ref and uses[0].ref.kind == "local"


def test_undeclared_identifier():
    assert error_lines(main_body("float u = foo + 1.0;")) == [(4, "'foo': undeclared identifier")]


def test_inner_scope_shadows_and_ends():
    unit = compile_ok(main_body("float h = 1.0; { vec2 h = vec2(2.0); h.x = 0.0; } h = 3.0;"))
    inner, outer = find(unit, A.Field)[0].base, find(unit, A.Assign)[-1].target
    assert inner.ty == Type("float", 2) and outer.ty == FLOAT and inner.ref is not outer.ref
    assert "'h': redefinition" in errors(main_body("float h = 1.0; vec2 h = vec2(1.0);"))


def test_user_variable_hides_builtin_function():
    src = main_body("gl_FragColor = vec4(0.0);", "uniform sampler2D texture;", "#version 130")
    assert errors(src) == []
    msgs = errors(main_body("gl_FragColor = texture(texture, vec2(0.0));", "uniform sampler2D texture;",
                            "#version 130"))
    assert len(msgs) == 1 and "'texture' is not a function" in msgs[0]


def test_reserved_gl_prefix():
    assert any("reserved" in m for m in errors(main_body("float gl_Mine = 1.0;")))


# ---------------------------------------------------------------- structs
STRUCT = "struct Light { vec3 dir; float power; };\nuniform Light light;"


def test_struct_fields_and_constructor():
    unit = compile_ok(main_body("Light l = Light(vec3(0.0, 0.0, 1.0), 2.0); float p = l.power * light.power;"
                                "gl_FragColor = vec4(l.dir, p);", STRUCT))
    (ctor,) = find(unit, A.Call, callee="Light")
    assert ctor.ty.kind == "struct" and ctor.ref.kind == "constructor"
    assert find(unit, A.Field, name="dir")[0].ty == Type("float", 3)


@pytest.mark.parametrize("body, message", [
    ("float x = light.colour;", "'colour': no such field in struct 'Light'"),
    ("Light l = Light(vec3(0.0), 1.0, 2.0);", "constructor 'Light' expects 2 arguments, got 3"),
    ("Light l = Light(vec2(0.0), 1.0);", "cannot convert from 'vec2' to 'vec3' (field 'dir')"),
])
def test_struct_errors(body, message):
    assert any(message in m for m in errors(main_body(body, STRUCT)))


# ---------------------------------------------------------------- overloads
def test_user_overloads_pick_exact_match():
    unit = compile_ok(main_body("float a = f(1.0); vec2 b = f(vec2(1.0));",
                                "float f(float x) { return x; }\nvec2 f(vec2 x) { return x * 2.0; }"))
    calls = find(unit, A.Call, callee="f")
    assert [str(c.ty) for c in calls] == ["float", "vec2"]
    assert calls[0].ref.decl is not None and calls[0].ref.decl.body is not None
    assert calls[0].ref is find(unit, A.FunctionDecl, name="f")[0].ref


def test_implicit_int_to_float_only_from_120():
    src = "float f(float x) { return x; }\n"
    assert errors(main_body("float a = f(2);", src, "#version 120")) == []
    assert errors(main_body("float a = max(1, 2.0);", "", "#version 120")) == []
    assert any("no matching overload for 'f(int)'" in m for m in errors(main_body("float a = f(2);", src,
                                                                                  "#version 110")))
    assert any("cannot convert from 'int' to 'float'" in m for m in errors(main_body("float a = 1;", "",
                                                                                      "#version 100")))


def test_ambiguous_overload():
    src = "float f(float x, int y) { return x; }\nfloat f(int x, float y) { return y; }\n"
    assert any("ambiguous call to overloaded function 'f(int, int)'" in m
               for m in errors(main_body("float a = f(1, 2);", src)))
    assert errors(main_body("float a = f(1.0, 2);", src)) == []


def test_builtin_overload_mismatch_message():
    assert errors(main_body("vec3 c = vec3(1.0); vec3 m = mix(c, c, true);")) == [
        "no matching overload for 'mix(vec3, vec3, bool)'"]
    assert errors(main_body("vec3 c = vec3(1.0); vec3 m = mix(c, c, 0.5);")) == []


def test_int_min_max_need_130_or_convert():
    unit = compile_ok(main_body("int a = min(1, 2);", "", "#version 130"))
    assert find(unit, A.Call, callee="min")[0].ty == INT
    unit = compile_ok(main_body("float a = min(1, 2);", "", "#version 120"))  # converts to min(float, float)
    assert find(unit, A.Call, callee="min")[0].ref.params == (FLOAT, FLOAT)


def test_out_argument_needs_lvalue():
    src = "void get(out float v) { v = 1.0; }\nuniform float u;"
    assert errors(main_body("float x; get(x);", src)) == []
    assert any("argument 1 of 'get' ('out' parameter): cannot assign to uniform 'u'" in m
               for m in errors(main_body("get(u);", src)))
    assert any("not an l-value" in m for m in errors(main_body("get(1.0);", src)))


def test_prototype_then_definition_and_undefined_function():
    assert errors(main_body("float a = f(1.0);", "float f(float);\n") + "float f(float x) { return x; }\n") == []
    assert any("called but never defined" in m for m in errors(main_body("float a = g(1.0);", "float g(float);")))


# ---------------------------------------------------------------- constructors
@pytest.mark.parametrize("expr, ty", [
    ("vec4(1.0)", "vec4"), ("vec4(vec2(1.0), 0.0, 1.0)", "vec4"), ("vec3(vec4(1.0))", "vec3"),
    ("mat3(1.0)", "mat3"), ("mat2(1.0, 0.0, 0.0, 1.0)", "mat2"), ("mat3(mat4(1.0))", "mat3"),
    ("ivec2(vec2(1.5))", "ivec2"), ("bvec3(1.0, 0, true)", "bvec3"), ("float(2)", "float"),
    ("float[3](1.0, 2.0, 3.0)", "float[3]"), ("mat2x3(1.0)", "mat2x3"),
])
def test_constructor_forms(expr, ty):
    unit = compile_ok(main_body(f"{ty.split('[')[0]} unused{'[3]' if '[' in ty else ''} = {expr};"))
    call = declarator(unit, "unused").init
    assert call.ref.kind == "constructor" and str(call.ty) == ty and call.ref.result == call.ty


@pytest.mark.parametrize("body, message", [
    ("vec3 v = vec3(1.0, 2.0);", "not enough data for constructor 'vec3': 2 of 3 components"),
    ("vec2 v = vec2(1.0, 2.0, 3.0);", "too many arguments to constructor 'vec2'"),
    ("vec2 v = vec2(vec2(1.0), 3.0);", "too many arguments to constructor 'vec2'"),
    ("mat2 m = mat2(mat2(1.0), 1.0);", "must be its only argument"),
    ("float x = float(1.0, 2.0);", "too many arguments to constructor 'float'"),
    ("float a[2] = float[2](1.0, 2.0, 3.0);", "given 3 arguments"),
])
def test_constructor_errors(body, message):
    assert any(message in m for m in errors(main_body(body)))


def test_matrix_from_matrix_needs_120():
    assert any("constructing a matrix from a matrix requires GLSL 1.20" in m
               for m in errors(main_body("mat3 m = mat3(mat4(1.0));", "", "#version 110")))


# ---------------------------------------------------------------- swizzles
def test_swizzle_indices_and_types():
    unit = compile_ok(main_body("vec4 c = vec4(1.0); vec3 a = c.zyx; vec2 b = c.ga; float s = c.q;"))
    swz = {f.name: (f.swizzle, str(f.ty)) for f in find(unit, A.Field)}
    assert swz == {"zyx": ((2, 1, 0), "vec3"), "ga": ((1, 3), "vec2"), "q": ((3,), "float")}


@pytest.mark.parametrize("body, message", [
    ("vec4 c; vec4 d = c.xyzq;", "swizzle '.xyzq' mixes component sets"),
    ("vec3 c; vec4 d = c.xyzw;", "selects component 'w' beyond a 3-component vector"),
    ("vec4 c; vec4 d = c.xyzwx;", "has more than 4 components"),
    ("vec4 c; vec4 d = c.foo;", "invalid swizzle '.foo'"),
    ("float f; float g = f.x;", "cannot select a field or swizzle of 'float'"),
])
def test_swizzle_errors(body, message):
    assert any(message in m for m in errors(main_body(body)))


def test_parse_swizzle_directly():
    assert parse_swizzle("stp", 3) == ((0, 1, 2), None)
    assert parse_swizzle("rgb", 2)[1] is not None


# ---------------------------------------------------------------- l-values
@pytest.mark.parametrize("header, body, message", [
    ("uniform float bumpScale;", "bumpScale = 2.0;", "cannot assign to uniform 'bumpScale'"),
    ("varying vec2 uv;", "uv = vec2(0.0);", "cannot assign to input 'uv'"),
    ("const float k = 1.0;", "k = 2.0;", "cannot assign to const variable 'k'"),
    ("", "vec2 v; v.xx = vec2(1.0);", "cannot assign to swizzle '.xx' with repeated components"),
    ("", "vec2 v; (v + v) = vec2(1.0);", "assignment target is not an l-value"),
    ("", "gl_FragCoord = vec4(1.0);", "cannot assign to built-in input 'gl_FragCoord'"),
    ("", "gl_MaxDrawBuffers = 2;", "cannot assign to built-in constant 'gl_MaxDrawBuffers'"),
    ("float f(const in float x) { x = 1.0; return x; }", "", "cannot assign to const parameter 'x'"),
    ("uniform float u;", "u++;", "'++': cannot assign to uniform 'u'"),
])
def test_lvalue_errors(header, body, message):
    assert any(message in m for m in errors(main_body(body, header)))


def test_lvalues_that_are_fine():
    assert errors(main_body("vec4 v; v.zx = vec2(1.0); v[1] = 2.0; gl_FragData[0] = v; float a[2]; a[1]++;")) == []


# ---------------------------------------------------------------- constants
def test_const_folding_records_int_and_bool_values_only():
    """Typing needs int and bool values; a float const means its run-time value, so the lowering
    computes it from the initialiser (kept on the symbol) and the checker records none."""
    unit = compile_ok(main_body("float x = n * 2.0;", "const float n = 8.0;\nconst int N = 4*2;\n"
                                "const vec3 v = vec3(1.0, 2.0, 3.0) * 2.0;\nconst float z = v.z + float(N);\n"
                                "const float f = 1;\nconst bool b = N > 7 && true;\nconst ivec2 k = ivec2(N, -N / 3);"))
    values = {n: declarator(unit, n).ref.const_value for n in ("n", "N", "v", "z", "f", "b", "k")}
    assert values == {"n": None, "N": 8, "v": None, "z": None, "f": None, "b": True, "k": (8, -2)}
    assert isinstance(values["N"], int) and values["b"] is True
    assert isinstance(declarator(unit, "z").ref.initialiser, A.Binary)
    assert declarator(unit, "x").ref.initialiser is None  # only consts keep it


def test_float_parts_of_int_constants_are_computed_by_the_ir():
    """``int(2.5 * PI)``: the float product is lowered and folded by the IR constant folder
    (float32), not evaluated by a second evaluator in the checker."""
    from smcheck.ir.lower import evaluate_constant

    unit = compile_ok(main_body("float a[int(2.5 * PI)]; a[6] = 1.0;",
                                "const float PI = 3.14159;\nconst int N = int(sqrt(50.0));\n"
                                "const float A = atan(0.5);\nconst bool B = A < 0.4636;\n"
                                "const int M = ivec2(vec2(2.9, -2.9)).y;"))
    assert declarator(unit, "a").ref.type == Type("float", array=7)
    assert declarator(unit, "N").ref.const_value == 7
    assert declarator(unit, "M").ref.const_value == -2
    atan = declarator(unit, "A").init
    assert fold(atan) == evaluate_constant(atan, "fp32")  # the lowering's expansion, folded
    assert declarator(unit, "B").ref.const_value is (evaluate_constant(atan, "fp32") < 0.4636)
    assert any("index 7 is out of range" in m for m in errors(main_body("float a[7]; a[int(2.5 * PI)] = 1.0;",
                                                                       "const float PI = 3.14159;")))


def test_const_needs_constant_initialiser():
    assert any("const initialiser is not a constant expression" in m
               for m in errors(main_body("const float k = u;", "uniform float u;")))
    assert any("const variable needs an initialiser" in m for m in errors(main_body("const float k;")))


def test_array_size_must_be_constant():
    unit = compile_ok(main_body("float a[N + 1]; a[4] = 1.0;", "const int N = 4;"))
    assert declarator(unit, "a").ref.type == Type("float", array=5)
    assert any("array size must be a constant integer expression" in m
               for m in errors(main_body("int n = 3; float a[n];")))
    assert any("greater than zero" in m for m in errors(main_body("float a[0];")))
    assert any("index 5 is out of range" in m for m in errors(main_body("float a[5]; a[5] = 1.0;")))


def test_fold_matrix_times_vector():
    unit = compile_ok(main_body("", "const mat2 m = mat2(1.0, 2.0, 3.0, 4.0);\nconst vec2 v = m * vec2(1.0, 1.0);"
                                "\nconst vec2 w = vec2(1.0, 1.0) * m;"))
    # columns (1,2) and (3,4): m*v = (4, 6); v*m = (3, 7)
    assert fold(declarator(unit, "v").init) == (4.0, 6.0)
    assert fold(declarator(unit, "w").init) == (3.0, 7.0)
    assert fold(declarator(unit, "m").init) == (1.0, 2.0, 3.0, 4.0)


def test_fold_computes_floats_at_float32():
    unit = compile_ok(main_body("", "const float t = 0.1;\nconst float u = t * 3.0;"))
    assert fold(declarator(unit, "t").init) == 0.10000000149011612  # the literal, converted to float32
    assert fold(declarator(unit, "u").init) == 0.30000001192092896  # float32 0.1 * 3, rounded to float32


def test_fold_returns_none_for_non_constants():
    unit = compile_ok(main_body("float y = u * 2.0;", "uniform float u;"))
    assert fold(declarator(unit, "y").init) is None


# ---------------------------------------------------------------- operators
@pytest.mark.parametrize("decl, expr, ty", [
    ("mat3 m; vec3 v;", "m * v", "vec3"), ("mat3 m; vec3 v;", "v * m", "vec3"),
    ("mat2x3 m; vec2 v;", "m * v", "vec3"), ("mat2x3 m; vec3 v;", "v * m", "vec2"),
    ("mat3x2 a; mat2x3 b;", "a * b", "mat2"), ("mat2x3 a; mat3x2 b;", "a * b", "mat3"), ("vec3 v;", "v * 2.0", "vec3"), ("vec3 v;", "2.0 - v", "vec3"),
    ("mat3 m;", "m + m", "mat3"), ("vec3 v;", "v * v", "vec3"), ("int i;", "i * 2 + 1", "int"),
    ("float f;", "f < 1.0", "bool"), ("vec2 a;", "a == a", "bool"), ("bool b;", "b && !b", "bool"),
])
def test_operator_result_types(decl, expr, ty):
    unit = compile_ok(main_body(f"{decl} {ty} r = {expr};", "", "#version 120"))
    assert str(declarator(unit, "r").init.ty) == ty


@pytest.mark.parametrize("decl, expr", [
    ("vec3 a; vec2 b;", "a + b"), ("mat3 m; vec2 v;", "m * v"), ("vec3 v;", "v < v"), ("float f;", "f && f"),
    ("bool b;", "b + b"), ("int i;", "-true"),
])
def test_operator_errors(decl, expr):
    msgs = errors(main_body(f"{decl} float r = {expr};"))
    assert len(msgs) == 1 and "no operation" in msgs[0]


def test_int_float_mixing_only_with_conversion():
    assert errors(main_body("float f = 2.0 * 3;", "", "#version 120")) == []
    msgs = errors(main_body("float f = 2.0 * 3;", "", "#version 110"))
    assert len(msgs) == 1 and "implicit int-to-float conversion needs desktop GLSL 1.20" in msgs[0]


def test_integer_operators_need_130():
    assert errors(main_body("int a = 7 % 2;", "", "#version 130")) == []
    assert any("operator '%' requires GLSL 1.30" in m for m in errors(main_body("int a = 7 % 2;")))


def test_compound_assignment_types():
    assert errors(main_body("vec3 v; mat3 m; v *= m; v += 1.0;")) == []
    assert any("'*='" in m for m in errors(main_body("vec3 v; mat3 m; m *= v;")))


# ---------------------------------------------------------------- statements
@pytest.mark.parametrize("body", ["if (1.0) {}", "while (vec2(1.0)) {}", "for (int i = 0; i; i++) {}",
                                  "float x = 1 > 0 ? 1.0 : 2.0; float y = x ? 1.0 : 2.0;"])
def test_conditions_must_be_bool(body):
    msgs = errors(main_body(body))
    assert len(msgs) == 1 and "condition must be a scalar bool" in msgs[0]


def test_break_outside_loop():
    assert "'break' outside a loop or switch" in errors(main_body("break;"))
    assert errors(main_body("for (int i = 0; i < 4; i++) { if (i == 2) break; continue; }")) == []


def switch_errors(cases: str, selector: str = "int band = 2;") -> list[tuple[int, str]]:
    header = "uniform float u;\nout vec4 c;"
    return error_lines(main_body(f"{selector}\nswitch (band) {{\n{cases}\n}}", header, "#version 130"))


def test_switch_with_fallthrough_default_and_break_checks():
    assert switch_errors("case 0: case 1: c = vec4(1.0); break;\ncase 2: c = vec4(0.5);\ndefault: c = vec4(0.0);") == []


@pytest.mark.parametrize("cases, selector, expected", [
    ("case 0: break;\ncase 0: break;", "int band = 2;", (8, "duplicate case label '0' (first used at line 7)")),
    ("case 1: break;\ncase 3 - 2: break;", "int band = 2;", (8, "duplicate case label '1'")),
    ("case int(u): break;", "int band = 2;", (7, "case label must be a constant integer expression")),
    ("case 1.0: break;", "int band = 2;", (7, "case label must be a scalar integer, not 'float'")),
    ("default: break;\ndefault: break;", "int band = 2;", (8, "more than one 'default' label")),
    ("c = vec4(1.0);\ncase 0: break;", "int band = 2;", (7, "statement before the first 'case'")),
    ("case 0: break;", "float band = 2.0;", (6, "switch selector must be a scalar integer, not 'float'")),
])
def test_switch_errors(cases, selector, expected):
    found = switch_errors(cases, selector)
    assert len(found) == 1 and found[0][0] == expected[0] and expected[1] in found[0][1], found


def test_break_leaves_a_switch_but_continue_needs_a_loop():
    assert switch_errors("case 0: continue;") == [(7, "'continue' outside a loop")]
    assert switch_errors("case 0: break;") == []


def test_a_switch_whose_every_entry_returns_counts_as_returning():
    src = ("#version 130\nout vec4 c;\nfloat f(int b) {{ switch (b) {{ {} }} }}\n"
           "void main() {{ c = vec4(f(1)); }}\n")
    assert errors(src.format("case 0: return 1.0; default: return 2.0;")) == []
    assert any("not all paths return" in m for m in errors(src.format("case 0: return 1.0; case 1: return 2.0;")))
    assert any("not all paths return" in m for m in errors(src.format("case 0: break; default: return 2.0;")))


def test_return_type_checks():
    assert any("cannot convert return value from 'vec3' to 'float'" in m
               for m in errors(main_body("", "float f() { return vec3(1.0); }")))
    assert any("'return' with a value in a function returning 'void'" in m
               for m in errors(main_body("return 1.0;")))
    assert any("'return' without a value" in m for m in errors(main_body("", "float f() { return; }")))


def test_not_all_paths_return():
    header = "float f(float x) { if (x > 0.0) return 1.0; }"
    assert error_lines(main_body("", header)) == [(2, "'f': not all paths return a value")]
    fine = ("float f(float x) { if (x > 0.0) return 1.0; else return 2.0; }\n"
            "float g(float x) { for (;;) { return x; } }\nfloat h() { discard; }")
    assert errors(main_body("", fine)) == []


def test_recursion_is_an_error():
    direct = "float f(float x) { return f(x); }"
    assert errors(main_body("", direct)) == ["'f': recursion is not allowed in GLSL"]
    mutual = "float g(float x);\nfloat f(float x) { return g(x); }\nfloat g(float x) { return f(x); }"
    assert len([m for m in errors(main_body("", mutual)) if "recursion" in m]) == 1
    assert errors(main_body("float y = f(1.0);", "float h(float x) { return x; }\n"
                                                  "float f(float x) { return h(x) + h(x); }")) == []


def test_main_must_exist_and_be_void():
    assert any("missing 'void main()'" in m for m in errors("#version 120\nfloat f() { return 1.0; }\n"))
    assert any("'main' must be declared 'void main()'" in m for m in errors("float main() { return 1.0; }"))


def test_discard_is_allowed():
    assert errors(main_body("if (gl_FragCoord.x > 1.0) discard;")) == []


# ---------------------------------------------------------------- versions
def test_varying_and_gl_fragcolor_errors_in_330():
    src = "#version 330\nvarying vec2 uv;\nvoid main() { gl_FragColor = vec4(uv, 0.0, 1.0); }\n"
    msgs = error_lines(src)
    assert (2, "'varying' is not allowed in GLSL 3.30 core (use 'in')") in msgs
    assert any(line == 3 and "'gl_FragColor' is removed in GLSL 3.30 core" in m for line, m in msgs)
    assert any("gl_FragData" in m and "removed" in m
               for m in errors("#version 330\nvoid main() { gl_FragData[0] = vec4(1.0); }"))


def test_in_out_globals_need_130():
    ok = "#version 130\nin vec2 uv;\nout vec4 color;\nvoid main() { color = vec4(uv, 0.0, 1.0); }\n"
    assert errors(ok) == []
    msgs = errors(ok.replace("130", "120"))
    assert any("'in' global variables require GLSL 1.30" in m for m in msgs)
    assert any("'out' global variables require GLSL 1.30" in m for m in msgs)


def test_layout_location_needs_330_and_sets_location():
    src = ("#version 330\nlayout(location = 1) out vec4 normal;\nout vec4 color;\n"
           "void main() { color = vec4(1.0); normal = vec4(0.0); }\n")
    unit = compile_ok(src)
    assert declarator(unit, "normal").ref.location == 1 and declarator(unit, "color").ref.location == 0
    assert any("layout(location=) requires GLSL 3.30" in m for m in errors(src.replace("330", "130")))
    ext = src.replace("#version 330", "#version 130\n#extension GL_ARB_explicit_attrib_location : enable")
    assert errors(ext) == []


def test_texture_functions_by_version():
    header = "uniform sampler2D t;\nvarying vec2 uv;"
    assert errors(main_body("gl_FragColor = texture(t, uv);", header, "#version 120")) == [
        "'texture' requires GLSL 1.30 (#version 130)"]
    assert errors(main_body("gl_FragColor = texture(t, uv) + textureLod(t, uv, 0.0);", header,
                            "#version 130")) == []
    new = "#version 330\nuniform sampler2D t;\nin vec2 uv;\nout vec4 c;\nvoid main() { c = texture2D(t, uv); }"
    assert errors(new) == ["'texture2D' is removed in GLSL 3.30 core (use 'texture')"]


def test_texture2d_lod_needs_extension_in_1x():
    header = "uniform sampler2D t;\nvarying vec2 uv;"
    body = "gl_FragColor = texture2DLod(t, uv, 0.0);"
    assert any("GL_ARB_shader_texture_lod" in m for m in errors(main_body(body, header, "#version 120")))
    assert errors(main_body(body, header, "#version 120\n#extension GL_ARB_shader_texture_lod : enable")) == []
    es = "#version 100\n#extension GL_EXT_shader_texture_lod : enable\nprecision mediump float;\n"
    assert errors(main_body(body, header, es)) == []


def test_es_derivatives_need_extension():
    header = "varying vec2 uv;"
    es = "#version 100\nprecision mediump float;"
    assert any("GL_OES_standard_derivatives" in m for m in errors(main_body("float w = fwidth(uv.x);", header, es)))
    es_ext = "#version 100\n#extension GL_OES_standard_derivatives : enable\nprecision mediump float;"
    assert errors(main_body("float w = fwidth(uv.x);", header, es_ext)) == []


def test_texture_bias_overloads():
    header = "uniform sampler2D t;\nuniform samplerCube c;\nvarying vec3 p;"
    unit = compile_ok(main_body("gl_FragColor = texture2D(t, p.xy, 1.0) + texture2DProj(t, p) + "
                                "texture2DProj(t, vec4(p, 1.0), 0.5) + textureCube(c, p);", header))
    assert all(str(c.ty) == "vec4" for c in find(unit, A.Call) if c.callee.startswith("texture"))


# ---------------------------------------------------------------- precision
def test_es_needs_float_precision():
    src = "#version 100\nvarying vec2 uv;\nvoid main() { gl_FragColor = vec4(uv, 0.0, 1.0); }\n"
    msgs = error_lines(src)
    assert len(msgs) == 1 and msgs[0][0] == 2 and "no precision for 'float'" in msgs[0][1]
    unit = compile_ok(src.replace("#version 100\n", "#version 100\nprecision mediump float;\n"))
    assert declarator(unit, "uv").ref.precision == "mediump"
    unit = compile_ok(src.replace("varying vec2", "varying highp vec2"))
    assert declarator(unit, "uv").ref.precision == "highp"


def test_precision_scopes_and_es_defaults():
    src = ("#version 100\nprecision mediump float;\nuniform sampler2D t;\nvoid main() {\n"
           "  precision lowp float; float a = 1.0; int i = 1; gl_FragColor = vec4(a);\n}\nfloat b = 2.0;\n")
    unit = compile_ok(src)
    assert declarator(unit, "a").ref.precision == "lowp"
    assert declarator(unit, "b").ref.precision == "mediump"
    assert declarator(unit, "i").ref.precision == "mediump"
    assert declarator(unit, "t").ref.precision == "lowp"


def test_precision_qualifiers_need_130_on_desktop():
    assert any("precision qualifiers require GLSL 1.30" in m
               for m in errors(main_body("mediump float x = 1.0;", "", "#version 120")))
    assert errors(main_body("mediump float x = 1.0;", "", "#version 130")) == []


# ---------------------------------------------------------------- error recovery
def test_all_errors_reported_without_cascades():
    body = ("float a = foo + 1.0;\n"           # one error: foo
            "vec3 b = normalize(bar) * a;\n"   # one error: bar (normalize/multiply stay silent)
            "vec2 c = vec3(1.0).xyzq;\n"       # one error: swizzle
            "gl_FragColor = vec4(a, b);\n")    # no error
    assert [line for line, _ in error_lines(main_body(body))] == [4, 5, 6]


def test_checker_only_raises_smcheck_error():
    broken = A.TranslationUnit(A.SPAN, (A.VarDecl(A.SPAN, A.Qualifiers(A.SPAN), A.TypeSpec(A.SPAN, "float"),
                                                  (A.Declarator(A.SPAN, "x", init="not an expr"),)),))
    with pytest.raises(SmcheckError):
        check(broken, DiagnosticSink())


def test_hand_built_ast_is_checked():
    """The checker also works on trees built without the parser (used by other stages' tests)."""
    e = A.Binary(A.SPAN, "*", A.Name(A.SPAN, "gl_FragCoord"), A.FloatLit(A.SPAN, 0.5, "0.5"))
    body = A.Block(A.SPAN, (A.ExprStmt(A.SPAN, A.Assign(A.SPAN, "=", A.Name(A.SPAN, "gl_FragColor"), e)),))
    main = A.FunctionDecl(A.SPAN, A.TypeSpec(A.SPAN, "void"), "main", (), body)
    sink = DiagnosticSink()
    typed = check(A.TranslationUnit(A.SPAN, (main,)), sink)
    assert not sink.has_errors
    (binary,) = find(typed, A.Binary)
    assert str(binary.ty) == "vec4" and binary.left.ref.kind == "builtin"


@pytest.mark.parametrize("header, body, message", [
    ("in V { vec2 uv; } v;\nout vec4 c;", "c = vec4(v.uv, 0.0, 1.0);", "interface blocks ('in Name"),
    ("out O { vec4 c; };", "c = vec4(1.0); c.x = 0.5;", "interface blocks ('out Name"),
    ("out vec4 c;", "in V { vec4 v; } b; c = b.v;", "interface blocks ('in Name"),
])
def test_an_unsupported_interface_block_gives_one_error(header, body, message):
    """Its names are declared with the error type, so their uses add no 'undeclared identifier'."""
    (only,) = errors(main_body(body, header, version="#version 330"))
    assert only.startswith(message)


def test_a_uniform_block_declares_a_struct_uniform_or_its_members():
    header = ("out vec4 c;\nlayout(std140) uniform B { uniform float k; layout(row_major) mat3 m; } b[2];\n"
              "uniform G { highp vec2 scale; };")
    typed = compile_ok(main_body("c = vec4(b[1].m * vec3(b[0].k), scale.x);", header, version="#version 330"))
    instance, members = [d for d in typed.decls if isinstance(d, A.InterfaceBlock)]
    (b,) = instance.declarators
    assert (b.ref.kind, str(b.ref.type), b.ref.type.struct.fields[0]) == ("uniform", "B[2]", ("k", FLOAT))
    assert [(d.name, d.ref.kind, str(d.ref.type)) for d in members.declarators] == [("scale", "uniform", "vec2")]


@pytest.mark.parametrize("header, body, message", [
    ("uniform B { vec4 v; } b;", "gl_FragColor = b.v;", "uniform blocks requires GLSL 1.40"),
    ("#version 330\nuniform B { sampler2D s; } b;\nout vec4 c;", "c = vec4(1.0);", "a sampler cannot be a member"),
    ("#version 330\nlayout(bogus) uniform B { float k; } b;\nout vec4 c;", "c = vec4(b.k);", "unknown layout qualifier 'bogus'"),
    ("#version 330\nuniform B { float k; } b;\nout vec4 c;", "c = vec4(b.w);", "'w': no such field in struct 'B'"),
])
def test_uniform_block_errors(header, body, message):
    version, _, rest = header.partition("\n") if header.startswith("#") else ("#version 120", "", header)
    found = errors(main_body(body, rest, version=version))
    assert found and message in found[0], found


def test_an_interface_block_name_still_clashes():
    assert errors(main_body("gl_FragColor = vec4(1.0);", "uniform B { vec4 v; } b;\nfloat b;"))[1:] == [
        "'b': redefinition"]


# ---------------------------------------------------------------- long chains (no recursion per link)
def test_a_long_sum_is_typed_and_folded():
    unit = compile_ok(main_body("gl_FragColor = vec4(float(k) + x);",
                                "const int k = " + " + ".join(["1"] * 3000) + ";\nuniform float x;"))
    k = unit.decls[0].declarators[0]  # not declarator(): its tree walk recurses along the chain
    assert k.name == "k" and k.ref.const_value == 3000
    unit = compile_ok(main_body("gl_FragColor = vec4(f + x);",
                                "const float f = " + " + ".join(["1.0"] * 3000) + ";\nuniform float x;"))
    assert unit.decls[0].declarators[0].ref.type == FLOAT  # typed; its value is the lowering's business


def test_long_swizzle_and_index_chains_are_typed():
    unit = compile_ok(main_body("vec4 v = m[0]" + ".wzyx" * 1500 + ";\nfloat f = v" + ".xy" * 1500 + ".y;\n"
                                "gl_FragColor = v * f;", "const mat4 m = mat4(1.0);"))
    v, f = (stmt.decl.declarators[0] for stmt in unit.decls[-1].body.stmts[:2])
    assert str(v.init.ty) == "vec4" and v.init.swizzle == (3, 2, 1, 0) and f.init.ty == FLOAT


def test_long_lvalue_chains_are_checked():
    assert errors(main_body("vec4 v = vec4(1.0);\nv" + ".xyzw" * 1500 + ".xx = vec2(0.0);")) == [
        "cannot assign to swizzle '.xx' with repeated components (duplicate 'x')"]
    assert errors(main_body("u" + ".xyzw" * 1500 + " = vec4(0.0);", "uniform vec4 u;")) == [
        "cannot assign to uniform 'u' (read-only)"]


@pytest.mark.parametrize("last, expected", [("else return -1.0;", []), ("", ["'g': not all paths return a value"])])
def test_a_long_else_if_chain_is_checked(last, expected):
    chain = " else ".join(f"if (u > {i}.0) {{ float t = {i}.0; return t; }}" for i in range(1500))
    assert errors(f"uniform float u;\nfloat g() {{ {chain} {last} }}\nvoid main() {{ gl_FragColor = vec4(g()); }}\n") == expected


# ---------------------------------------------------------------- technique shaders
NORMAL_MAPPING = """#version 120
uniform sampler2D colorMap;
uniform sampler2D normalMap;
varying vec2 uv;
varying vec3 tsLight;
varying vec3 tsEye;
void main() {
    vec3 n = normalize(texture2D(normalMap, uv).xyz * 2.0 - 1.0);
    vec3 l = normalize(tsLight);
    vec3 h = normalize(l + normalize(tsEye));
    float diffuse = max(dot(n, l), 0.0);
    float spec = pow(max(dot(n, h), 0.0), 32.0);
    vec3 base = texture2D(colorMap, uv).rgb;
    gl_FragColor = vec4(base * diffuse + vec3(spec), 1.0);
}
"""

PARALLAX = """#version 120
uniform sampler2D colorMap;
uniform sampler2D heightMap;
uniform float bumpScale;
uniform float bumpBias;
varying vec2 uv;
varying vec3 tsEye;
void main() {
    vec3 e = normalize(tsEye);
    float height = texture2D(heightMap, uv).a * bumpScale - bumpBias;
    vec2 offset = e.xy * height;            // offset limiting (Welsh): no divide by e.z
    gl_FragColor = texture2D(colorMap, uv + offset);
}
"""

STEEP_PARALLAX = """#version 130
uniform sampler2D heightMap;
uniform sampler2D colorMap;
uniform float bumpScale;
in vec2 uv;
in vec3 tsE;
out vec4 fragColor;
const int MAX_STEPS = 60;
void main() {
    vec3 e = normalize(tsE);
    float numSteps = mix(60.0, 10.0, e.z);
    float stepSize = 1.0 / numSteps;
    vec2 delta = -e.xy * bumpScale / (e.z * numSteps);
    float height = 1.0;
    vec2 t = uv;
    float nb = textureLod(heightMap, t, 0.0).a;
    for (int i = 0; i < MAX_STEPS; ++i) {
        if (nb >= height || float(i) >= numSteps) break;
        height -= stepSize;
        t += delta;
        nb = textureLod(heightMap, t, 0.0).a;
    }
    fragColor = vec4(texture(colorMap, t).rgb, 1.0);
    gl_FragDepth = gl_FragCoord.z - height * 0.01;
}
"""


def test_normal_mapping_shader_types():
    unit = compile_ok(NORMAL_MAPPING)
    assert str(declarator(unit, "n").init.ty) == "vec3"
    assert declarator(unit, "diffuse").init.ty == FLOAT
    (swizzle,) = [f for f in find(unit, A.Field) if f.name == "xyz"]
    assert str(swizzle.base.ty) == "vec4" and swizzle.swizzle == (0, 1, 2)
    assert {c.ref.name for c in find(unit, A.Call) if c.ref.kind == "builtin"} >= {"texture2D", "normalize", "pow"}


def test_parallax_shader_types():
    unit = compile_ok(PARALLAX)
    assert str(declarator(unit, "offset").init.ty) == "vec2"
    lookups = [c for c in find(unit, A.Call) if c.callee == "texture2D"]
    assert [str(c.args[1].ty) for c in lookups] == ["vec2", "vec2"]
    assert declarator(unit, "bumpScale").ref.kind == "uniform"


def test_steep_parallax_loop_shader_types():
    unit = compile_ok(STEEP_PARALLAX)
    (loop,) = find(unit, A.For)
    assert loop.cond.ty.kind == "bool"
    assert declarator(unit, "MAX_STEPS").ref.const_value == 60
    lods = [c for c in find(unit, A.Call) if c.callee == "textureLod"]
    assert len(lods) == 2 and all(c.ref.params == (Type("sampler2D"), Type("float", 2), FLOAT) for c in lods)
    assert declarator(unit, "fragColor").ref.location == 0 and declarator(unit, "fragColor").ref.kind == "output"
    depth = [n for n in find(unit, A.Name, name="gl_FragDepth")]
    assert depth and depth[0].ref.direction == "out"


def test_mcguire_2005_style_shader_is_rejected():
    """The 2005 code relies on bool->float conversion and non-constant consts; both are errors."""
    src = STEEP_PARALLAX.replace("float numSteps = mix(60.0, 10.0, e.z);",
                                 "const float numSteps = mix(60.0, 10.0, e.z); float s = (e.z < 0.5);")
    msgs = errors(src)
    assert any("const initialiser is not a constant expression" in m for m in msgs)
    assert any("cannot convert from 'bool' to 'float'" in m for m in msgs)


# ---------------------------------------------------------------- the shared corpus
CORPUS = Path(__file__).parent / "corpus"
ANNOTATION = re.compile(r"^// E: (\d+):(\d+) (\S.*)$", re.M)


@pytest.mark.parametrize("path", sorted((CORPUS / "valid").glob("*.frag")), ids=lambda p: p.name)
def test_valid_corpus_typechecks(path):
    result = compile_source(path.read_text(), path.name)
    assert result.sink.errors == [], result.sink.format(result.sources)


SEMANTIC_ERRORS = [p for p in sorted((CORPUS / "invalid").glob("*.frag"))
                   if not p.name.startswith(("syntax_", "pp_", "version_"))]  # other stages' errors


@pytest.mark.parametrize("path", SEMANTIC_ERRORS, ids=lambda p: p.name)
def test_invalid_corpus_reports_the_annotated_line(path):
    (line, _col, _text), = ANNOTATION.findall(path.read_text())
    result = compile_source(path.read_text(), path.name)
    assert int(line) in [d.span.line for d in result.sink.errors if d.span is not None]
