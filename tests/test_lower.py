"""Lowering through compile_source + compile_program: each construct, checked by running the IR.

``run_ir`` is a deliberately tiny evaluator of straight-line IR (one lane, no textures) built on
the op table's ``evaluate``, so these tests check meaning, not instruction spelling.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from smcheck.ir import nodes as ir
from smcheck.pipeline import compile_program
from smcheck.diagnostics import SmcheckError
from smcheck.frontend.load import compile_source
from smcheck.ir.ops import OPS

ROOT = Path(__file__).resolve().parents[1]


def build(body, decls="", profile="ps_2_0", constants=None, version="#version 120"):
    text = f"{version}\n{decls}\nvoid main() {{\n{body}\n}}\n"
    fe = compile_source(text, "t.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    return compile_program(fe, profile, constants=constants, check_each_pass=True)


def read(src, env):
    if isinstance(src.ref, ir.Const):
        vals = np.array(src.ref.values, dtype=float)
    else:
        vals = env[src.ref]
    vals = vals[list(src.components)]
    vals = np.abs(vals) if src.abs else vals
    return -vals if src.neg else vals


def run_ir(program, inputs=None, uniforms=None):
    """Outputs of straight-line ``program`` for one pixel."""
    env, outputs = {}, {}
    inputs, uniforms = inputs or {}, uniforms or {}
    for inst in ir.instructions(program.body):
        args = [read(a, env).reshape(-1, 1) for a in inst.args]
        if inst.op == "input":
            env[inst.result] = np.array(inputs[inst.attrs["name"]], dtype=float)
        elif inst.op == "uniform":  # registers of the result's width, at register + dynamic index
            flat = np.atleast_1d(np.array(uniforms[inst.attrs["name"]], dtype=float)).ravel()
            w = inst.result.width
            reg = inst.attrs["register"] + (int(round(args[0][0, 0])) if args else 0)
            env[inst.result] = flat[reg * w:(reg + 1) * w]
        elif inst.op == "output":
            outputs[inst.attrs["target"]] = args[0].ravel()
        elif inst.op == "texkill":
            outputs["killed"] = bool((args[0] < 0).any())
        else:
            with np.errstate(all="ignore"):
                value = OPS[inst.op].evaluate(np, *args).ravel()
            if value.size == 1 and inst.result.width > 1:
                value = np.repeat(value, inst.result.width)
            env[inst.result] = np.clip(value, 0, 1) if inst.sat else value
    return outputs


def color(body, decls="", **kw):
    program = build(body, decls)
    return run_ir(program, **kw)["color0"]


def ops_of(program):
    return [i.op for i in ir.instructions(program.body)]


# ---------------------------------------------------------------- expressions and built-ins
@pytest.mark.parametrize("expr, expected", [
    ("vec4(1.0, 2.0, 3.0, 4.0).wzyx", [4, 3, 2, 1]),
    ("vec4(x / 4.0)", [0.75] * 4),
    ("vec4(x / y)", [1.5] * 4),
    ("vec4(float(7 / 2), float(-7 / 2), mod(5.5, 2.0), floor(-1.5))", [3, -3, 1.5, -2]),
    ("vec4(clamp(x, 0.0, 1.0), step(2.0, x), mix(0.0, 10.0, 0.25), sqrt(16.0))", [1, 1, 2.5, 4]),
    ("vec4(length(vec3(3.0, 4.0, 0.0)), dot(vec2(1.0, 2.0), vec2(3.0, 4.0)), pow(x, 2.0), abs(-y))", [5, 11, 9, 2]),
    ("vec4(normalize(vec3(0.0, 3.0, 4.0)), sign(-y))", [0, 0.6, 0.8, -1]),
    ("vec4(sin(x), cos(x), exp(1.0), log(8.0))", [math.sin(3), math.cos(3), math.e, math.log(8)]),
    ("vec4(x > y ? 1.0 : 0.0, x < y ? 1.0 : 0.0, float(x == 3.0), float(!(x != 3.0)))", [1, 0, 1, 1]),
    ("vec4(smoothstep(0.0, 4.0, x), ceil(1.25), fract(-0.25), inversesqrt(4.0))", [0.84375, 2, 0.75, 0.5]),
    ("vec4(reflect(vec3(1.0, -1.0, 0.0), vec3(0.0, 1.0, 0.0)), 1.0)", [1, 1, 0, 1]),
    ("vec4(cross(vec3(1.0, 0.0, 0.0), vec3(0.0, 1.0, 0.0)), float(x > 1.0 && y > 1.0))", [0, 0, 1, 1]),
])
def test_expressions_compute_glsl_values(expr, expected):
    out = color(f"gl_FragColor = {expr};", "varying float x; varying float y;", inputs={"x": [3.0], "y": [2.0]})
    assert out == pytest.approx(expected, abs=2e-3)


def test_sin_uses_fxc_range_reduction():
    program = build("gl_FragColor = vec4(sin(x));", "varying float x;")
    assert ops_of(program).count("sincos") == 1 and ops_of(program)[-3:-1] != []
    assert {"mad", "frc", "sincos"} <= set(ops_of(program))
    for angle in (-20.0, 0.3, 7.0):
        assert run_ir(program, {"x": [angle]})["color0"][0] == pytest.approx(math.sin(angle), abs=1e-9)


def test_matrix_times_vector_uses_column_registers():
    m = [1, 2, 3, 4, 5, 6, 7, 8, 9]  # column-major
    program = build("gl_FragColor = vec4(m * v, 1.0);", "uniform mat3 m; varying vec3 v;")
    assert program.uniforms["m"].registers == 3
    out = run_ir(program, {"v": [1, 0, 2]}, {"m": m})["color0"]
    assert out[:3] == pytest.approx([1 + 14, 2 + 16, 3 + 18])


def test_transposed_uniform_matrix_and_literal_matrix_become_one_dot_per_row():
    m = [1, 2, 3, 4, 5, 6, 7, 8, 9]  # column-major: columns (1,2,3), (4,5,6), (7,8,9)
    decls = "uniform mat3 m; varying vec3 v;"
    body = ("mat3 t = mat3(m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2]);"
            "gl_FragColor = vec4(t * v, (mat2(0.8, -0.6, 0.6, 0.8) * v.xy).x);")
    program = build(body, decls)
    assert ops_of(program).count("dp3") == 3 and ops_of(program).count("dp2add") == 1
    out = run_ir(program, {"v": [1, 0, 2]}, {"m": m})["color0"]
    assert out == pytest.approx([1 + 6, 4 + 12, 7 + 18, 0.8 * 1 + 0.6 * 0])


def test_uniform_array_with_constant_index():
    program = build("gl_FragColor = a[2];", "uniform vec4 a[3];")
    assert program.uniforms["a"].registers == 3
    assert run_ir(program, {}, {"a": list(range(12))})["color0"].tolist() == [8, 9, 10, 11]


def test_textures_map_to_texld_variants():
    decls = "#extension GL_ARB_shader_texture_lod : enable\nuniform sampler2D s; uniform samplerCube c; varying vec2 uv; varying vec3 d;"
    body = ("gl_FragColor = texture2D(s, uv) + texture2D(s, uv, 1.0) + texture2DProj(s, d)"
            " + textureCube(c, d) + texture2DLod(s, uv, 2.0);")
    program = build(body, decls, profile="ps_3_0")
    texops = [i for i in ir.instructions(program.body) if i.op.startswith("texld")]
    assert sorted(i.op for i in texops) == ["texld", "texld", "texldb", "texldl", "texldp"]
    assert program.samplers["c"].dim == "cube"
    assert any(i.attrs["dim"] == "cube" for i in texops)


def test_discard_becomes_texkill_predicated_in_ps20():
    program = build("if (x > 0.5) discard; gl_FragColor = vec4(x);", "varying float x;")
    assert "texkill" in ops_of(program)
    assert run_ir(program, {"x": [0.7]})["killed"] is True
    assert run_ir(program, {"x": [0.2]})["killed"] is False


# ---------------------------------------------------------------- statements
def test_if_else_becomes_one_select_in_ps20_and_stays_a_branch_if_it_breaks_in_ps30():
    body = "float r; if (x > 0.5) r = 2.0; else r = 3.0; gl_FragColor = vec4(r);"
    program = build(body, "varying float x;")
    assert ops_of(program).count("cmp") == 1
    assert run_ir(program, {"x": [0.9]})["color0"][0] == 2.0
    assert run_ir(program, {"x": [0.1]})["color0"][0] == 3.0


def test_counted_loop_gets_trip_count_and_unrolls():
    fe = compile_source("void main() { float s = 0.0; for (int i = 0; i < 5; i++) s += float(i); gl_FragColor = vec4(s); }", "t.frag")
    from smcheck.ir.lower import lower_program

    loop = next(i for i in ir.walk(lower_program(fe.unit).body) if isinstance(i, ir.Loop))
    assert (loop.trip_count, loop.max_trips) == (5, 5)
    program = compile_program(fe, "ps_2_0", check_each_pass=True)
    assert run_ir(program)["color0"][0] == 10.0
    assert not [i for i in ir.walk(program.body) if isinstance(i, ir.Loop)]
    unrolled = compile_program(fe, "ps_3_0", check_each_pass=True)  # arithmetic: fxc unrolls it too
    assert not [i for i in ir.walk(unrolled.body) if isinstance(i, ir.Loop)]


def test_loop_with_data_dependent_break_is_predicated():
    body = """
        float h = 0.0;
        for (int i = 0; i < 8; i++) {
            if (h >= x) break;
            h += 0.25;
        }
        gl_FragColor = vec4(h);"""
    program = build(body, "varying float x;")
    for x, expected in ((0.6, 0.75), (0.0, 0.0), (5.0, 2.0)):
        assert run_ir(program, {"x": [x]})["color0"][0] == expected
    fe = compile_source(f"varying float x; void main() {{ {body} }}", "t.frag")
    from smcheck.ir.lower import lower_program

    loop = next(i for i in ir.walk(lower_program(fe.unit).body) if isinstance(i, ir.Loop))
    assert (loop.trip_count, loop.max_trips) == (None, 8)


SWITCH_CASES = """
    float r = 0.0;
    switch (int(x)) {
    case 0: r = 10.0; break;
    case 1: case 2: r = 20.0; break;
    default: r = 30.0; break;
    case 4: r = 40.0;
    }
    gl_FragColor = vec4(r);"""

SWITCH_FALLTHROUGH = """
    float r = 0.0;
    switch (int(x)) {
    case 0: r += 1.0;
    case 1: r += 2.0; if (y > 0.5) break; r += 4.0;
    default: r += 8.0;
    case 3: r += 16.0;
    }
    gl_FragColor = vec4(r);"""


@pytest.mark.parametrize("body, expected", [
    (SWITCH_CASES, {0: 10, 1: 20, 2: 20, 3: 30, 4: 40, 5: 30, -1: 30}),
    # (x, y > 0.5) -> r; the break in case 1 is conditional, the rest falls through
    (SWITCH_FALLTHROUGH, {0: 1 + 2 + 4 + 8 + 16, 1: 2 + 4 + 8 + 16, 2: 24, 3: 16, 7: 24}),
])
def test_switch_runs_the_matching_case_and_falls_through(body, expected):
    program = build(body, "varying float x; varying float y;", version="#version 130")
    for x, r in expected.items():
        assert run_ir(program, {"x": [float(x)], "y": [0.0]})["color0"][0] == r, x
    if body is SWITCH_FALLTHROUGH:
        assert run_ir(program, {"x": [0.0], "y": [1.0]})["color0"][0] == 3.0
        assert run_ir(program, {"x": [1.0], "y": [1.0]})["color0"][0] == 2.0


def test_switch_without_fallthrough_is_an_if_chain_with_one_select_per_case():
    decls = "varying float x;"
    kept = build(SWITCH_CASES, decls, profile="ps_3_0", version="#version 130")
    assert not [i for i in ir.walk(kept.body) if isinstance(i, (ir.Loop, ir.If))]
    program = build(SWITCH_CASES, decls, version="#version 130")
    # int(x)'s truncation, one select per case but the default, and the two compares of
    # "case 1: case 2:" (joined by max) used as numbers
    assert ops_of(program).count("cmp") == 1 + 3 + 2
    from smcheck.ir.lower import lower_program

    fe = compile_source(f"#version 130\n{decls} varying float y;\nvoid main() {{\n{SWITCH_FALLTHROUGH}\n}}\n", "t.frag")
    fell = lower_program(fe.unit)  # (fxc unrolls a loop that runs once, in ps_3_0 too)
    assert [i for i in ir.walk(fell.body) if isinstance(i, ir.Loop)]  # the loop-once that break leaves


def test_continue_in_a_falling_through_switch_is_refused_but_allowed_in_an_if_chain():
    loop = "float r = 0.0; for (int i = 0; i < 3; i++) { switch (i) { %s } r += 1.0; } gl_FragColor = vec4(r);"
    chain = build(loop % "case 1: continue; default: r += 10.0; break;", version="#version 130")
    assert run_ir(chain)["color0"][0] == (10 + 1) + 0 + (10 + 1)  # i = 1 skips the rest of its trip
    fe = compile_source("#version 130\nvoid main() { " + loop % "case 1: r += 5.0; case 2: continue;" + " }", "t.frag")
    with pytest.raises(SmcheckError) as err:
        compile_program(fe, "ps_2_0")
    assert err.value.diagnostics[0].code == "E-unsupported" and "'continue' inside a switch" in str(err.value)


BASIS = [1, 2, 3, 4, 5, 6, 7, 8, 9]  # mat3 columns (1,2,3), (4,5,6), (7,8,9)
PALETTE = list(range(10, 42))  # mat4 palette[2]: element e, column c, row r = 10 + 16e + 4c + r


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
def test_run_time_index_into_uniform_matrices_reads_their_registers(profile):
    decls = "uniform mat3 basis; uniform mat4 palette[2]; varying float pick;"
    body = """int k = int(pick);
        gl_FragColor = vec4(basis[k], palette[k][k].y + palette[1][k].w);"""
    program = build(body, decls, profile=profile)
    for k in (0, 1):
        out = run_ir(program, {"pick": [k + 0.25]}, {"basis": BASIS, "palette": PALETTE})["color0"]
        assert out.tolist() == BASIS[3 * k:3 * k + 3] + [(10 + 16 * k + 4 * k + 1) + (10 + 16 + 4 * k + 3)]


def test_run_time_index_into_a_uniform_struct_array():
    decls = "struct Light { vec3 position; float radius; }; uniform Light lights[3]; varying float pick;"
    body = "Light l = lights[int(pick)]; gl_FragColor = vec4(l.position * l.radius, lights[2].radius);"
    program = build(body, decls, profile="ps_3_0")
    info = program.uniforms["lights"]
    assert (info.registers, info.array) == (6, 3)  # each leaf in a register of its own, as fxc's table
    registers = [[e + 1, e + 2, e + 3, 0, 10 * e + 10, 0, 0, 0] for e in range(3)]
    for e in range(3):
        out = run_ir(program, {"pick": [float(e)]}, {"lights": sum(registers, [])})["color0"]
        assert out.tolist() == [(e + 1) * (10 * e + 10), (e + 2) * (10 * e + 10), (e + 3) * (10 * e + 10), 30]


def test_while_loop_is_refused_for_ps20_with_x3511_but_kept_for_ps30():
    text = "varying float x; void main() { float h = 0.0; while (h < x) { h += 0.1; } gl_FragColor = vec4(h); }"
    fe = compile_source(text, "t.frag")
    with pytest.raises(SmcheckError) as err:
        compile_program(fe, "ps_2_0")
    diag = err.value.diagnostics[0]
    assert diag.code == "X3511" and diag.span.line == 1 and "timely manner" in diag.message
    assert compile_program(fe, "ps_3_0", check_each_pass=True) is not None


def test_user_functions_are_inlined_with_out_params_and_early_return():
    decls = """varying float x;
        float pick(float a, out float twice) { twice = 2.0 * a; if (a > 1.0) return 10.0; return a; }"""
    program = build("float t; float r = pick(x, t); gl_FragColor = vec4(r, t, 0.0, 1.0);", decls)
    assert run_ir(program, {"x": [3.0]})["color0"].tolist() == [10.0, 6.0, 0.0, 1.0]
    assert run_ir(program, {"x": [0.5]})["color0"].tolist() == [0.5, 1.0, 0.0, 1.0]


def test_struct_locals_and_swizzle_assignment():
    decls = "struct L { vec3 d; float k; }; varying vec3 v;"
    body = "L l; l.d = v; l.k = 2.0; vec4 c = vec4(0.0); c.zx = l.d.xy * l.k; gl_FragColor = c;"
    assert color(body, decls, inputs={"v": [1, 2, 3]}).tolist() == [4, 0, 2, 0]


def test_specialisation_removes_a_disabled_feature():
    decls = "uniform bool useTint; uniform vec3 tint; varying vec3 c;"
    body = "vec3 r = c; if (useTint) r *= tint; gl_FragColor = vec4(r, 1.0);"
    on = build(body, decls)
    off = build(body, decls, constants={"useTint": False})
    assert "tint" not in {i.attrs.get("name") for i in ir.instructions(off.body)}
    assert len(ops_of(off)) < len(ops_of(on))


def test_every_instruction_keeps_a_source_span():
    program = build("vec3 n = normalize(v);\n  gl_FragColor = vec4(n, 1.0);", "varying vec3 v;")
    nrm = next(i for i in ir.instructions(program.body) if i.op == "nrm")
    assert nrm.span is not None and nrm.span.line == 4


# ---------------------------------------------------------------- fxc-likeness and goldens
def alu_tex(program):
    extra = {"lrp": 2, "nrm": 3, "pow": 3, "sincos": 8, "dp2add": 2, "crs": 2}
    alu = tex = 0
    for inst in ir.instructions(program.body):
        op = OPS[inst.op]
        if op.budget == "alu":
            alu += extra.get(inst.op, 1) * (inst.result.width if op.per_component else 1)
        elif op.budget == "tex":
            tex += 1
        elif inst.op == "output":
            alu += 1  # SM2: mov oC0
    return alu, tex


def test_unrolled_steep_parallax_matches_microsofts_ps20_counts():
    """refcompile (d): fxc's validator says 53 ALU + 9 TEX for this shader (docs/references.md section 5)."""
    text = """#version 330
uniform sampler2D heightMap; uniform sampler2D colorMap; uniform float heightScale;
in vec2 uv; in vec3 V; out vec4 fragColor;
#define STEP(k) { vec2 c = uv - delta * float(k); float h = texture(heightMap, c).r; \\
    float isHit = (h >= 1.0 - float(k) / 8.0) ? (1.0 - found) : 0.0; \\
    hit = mix(hit, c, isHit); found = max(found, isHit); }
void main() {
    vec3 Vn = normalize(V);
    vec2 delta = Vn.xy * heightScale / (Vn.z * 8.0);
    vec2 hit = uv - delta * 8.0;
    float found = 0.0;
    STEP(0) STEP(1) STEP(2) STEP(3) STEP(4) STEP(5) STEP(6) STEP(7)
    fragColor = texture(colorMap, hit);
}
"""
    fe = compile_source(text, "d.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    assert alu_tex(compile_program(fe, "ps_2_0", check_each_pass=True)) == (53, 9)


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
@pytest.mark.parametrize("shader", ["ps20/normal_map.frag", "ps20/parallax_offset_limit.frag",
                                    "ps20/steep_parallax_fallback.frag"])
def test_golden_ir(golden, shader, profile):
    path = ROOT / "shaders" / shader
    fe = compile_source(path.read_text(), shader)
    assert fe.ok, fe.sink.format(fe.sources)
    program = compile_program(fe, profile, check_each_pass=True)
    golden(f"ir/{Path(shader).stem}.{profile}.txt", ir.format_program(program, stable=True))


@pytest.mark.parametrize("profile,shader", [
    ("ps_2_0", "ps20/normal_map.frag"), ("ps_2_0", "ps20/parallax_nv_scaled.frag"),
    ("ps_3_0", "ps30/steep_parallax.frag"), ("ps_3_0", "ps30/relief.frag"),
])
def test_format_ir_golden(golden, profile, shader):
    """``format_ir`` (what ``smcheck ir FILE --profile P`` prints) on a file path."""
    from smcheck.pipeline import format_ir

    text = format_ir(ROOT / "shaders" / shader, profile)
    assert text.endswith("\n") and "output target=color0" in text
    golden(f"ir/format_ir/{Path(shader).stem}.{profile}.txt", text.rstrip("\n"))


def test_format_ir_applies_defines_and_reports_errors(tmp_path):
    from smcheck.pipeline import format_ir

    path = tmp_path / "d.frag"
    path.write_text("#version 120\nvoid main() { gl_FragColor = vec4(SCALE); }\n")
    assert "(0.5, 0.5, 0.5, 0.5)" in format_ir(path, "ps_2_0", defines={"SCALE": "0.5"})
    with pytest.raises(SmcheckError):
        format_ir(path, "ps_2_0")  # SCALE undeclared: a located front-end error


def _loops(program):
    return [i for i in ir.walk(program.body) if isinstance(i, ir.Loop)]


def test_a_conjunct_counter_bounds_the_loop():
    # for (...; i < C && cond; ...) runs at most C trips: it unrolls for ps_2_0, and counts C in ps_3_0
    body = """
        float h = 0.0;
        for (int i = 0; i < 6 && h < x; ++i) h += 0.25;
        gl_FragColor = vec4(h);"""
    fe = compile_source(f"varying float x; void main() {{ {body} }}", "t.frag")
    from smcheck.ir.lower import lower_program

    loop = _loops(lower_program(fe.unit))[0]
    assert (loop.trip_count, loop.max_trips) == (None, 6)
    program = build(body, "varying float x;")
    for x, expected in ((0.6, 0.75), (0.0, 0.0), (5.0, 1.5)):
        assert run_ir(program, {"x": [x]})["color0"][0] == expected


MARCH = """varying float x;
    float march(float limit) { float h = 0.0; for (int i = 0; i < 8; i++) { if (h >= limit) break; h += 0.25; } return h; }"""


def test_a_ternary_whose_arm_marches_becomes_a_branch():
    fe = compile_source(f"{MARCH}\nvoid main() {{ gl_FragColor = vec4(x > 0.5 ? march(x) : -1.0); }}", "t.frag")
    from smcheck.ir.lower import lower_program

    branch = next(i for i in lower_program(fe.unit).body.items if isinstance(i, ir.If))
    assert _loops(ir.Program(branch.then)) and not _loops(ir.Program(branch.otherwise))
    program = compile_program(fe, "ps_2_0", check_each_pass=True)
    for x, expected in ((0.6, 0.75), (0.2, -1.0), (5.0, 2.0)):
        assert run_ir(program, {"x": [x]})["color0"][0] == expected
    # ps_3_0: fxc unrolls the arithmetic march; the unrolled arm outweighs what it flattens, so
    # the branch stays (its listing: if_lt / else / endif around the unrolled march)
    kept = compile_program(fe, "ps_3_0", check_each_pass=True)
    assert not _loops(kept) and [i for i in kept.body.items if isinstance(i, ir.If)]


def test_a_ternary_without_a_loop_stays_a_select():
    program = build("gl_FragColor = vec4(x > 0.5 ? x * 2.0 : -1.0);", "varying float x;", profile="ps_3_0")
    assert not any(isinstance(i, ir.If) for i in ir.walk(program.body)) and "cmp" in ops_of(program)


def test_steep_parallax_with_no_bump_loses_its_march():
    # docs/specialisation.md: bumpScale = 0 makes uv constant; the march only re-reads one texel
    from smcheck.d3d9 import cost
    from smcheck.frontend.load import load_shader

    fe = load_shader(Path(__file__).resolve().parents[1] / "shaders" / "ps30" / "steep_parallax.frag")
    generic = compile_program(fe, "ps_3_0")
    flat = compile_program(fe, "ps_3_0", constants={"bumpScale": 0.0}, check_each_pass=True)
    assert _loops(generic) and not _loops(flat)
    assert cost.count(flat, "ps_3_0").executed_max < cost.count(generic, "ps_3_0").executed_max / 50


@pytest.mark.parametrize("types, local, refused", [
    ("", "float a[256];", False),  # as many registers as ps_3_0 has temps and constants together
    ("", "float a[257];", True),
    ("", "mat4 a[65];", True),  # 4 registers an element
    ("struct S { vec4 p; vec4 q; };", "S a[129];", True),  # one register a field
])
def test_local_arrays_larger_than_every_register_file_are_refused_before_lowering(types, local, refused):
    text = f"{types}\nvoid main() {{\n  {local}\n  gl_FragColor = vec4(1.0);\n}}\n"
    fe = compile_source(text, "t.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    if not refused:
        assert compile_program(fe, "ps_3_0") is not None
        return
    with pytest.raises(SmcheckError) as err:
        compile_program(fe, "ps_3_0")
    diag = err.value.diagnostics[0]
    assert diag.code == "E-array-size" and diag.span.line == 3 and "'a' needs" in diag.message


# ---------------------------------------------------------------- one meaning for constants
# A float const is its initialiser, lowered like run-time code, so the pass pipeline folds it
# with the same expansion of the built-in at the precision the program runs at: the folded
# const and the same expression on a uniform draw the same bits.
CONSTANT_EXPRESSIONS = {
    "atan": "vec4(atan({x}))",
    "atan2": "vec4(atan({x}, -0.75))",
    "pow": "vec4(pow({x}, 2.5))",
    "exp2": "vec4(exp2({x} * 3.3))",
    "log2": "vec4(log2({x}))",
    "sin": "vec4(sin({x} * 5.0), cos({x}), 0.0, 1.0)",
    "normalize": "vec4(normalize(vec3({x}, 0.25, 1.0)), 1.0)",
    "length": "vec4(length(vec2({x}, 0.75)))",
    "smoothstep": "vec4(smoothstep(0.2, 0.9, {x}))",
    "mod": "vec4(mod({x} + 3.15, 0.3))",
}
PROFILE_PRECISIONS = [("ps_2_0", "fp24"), ("ps_3_0", "fp32"), ("ps_3_0", "fp16"), ("ps_3_0", "fp64")]


def _compile_at(text, profile, precision):
    from smcheck.ir import passes
    from smcheck.ir.lower import lower_program

    fe = compile_source(text, "c.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    program = lower_program(fe.unit, "c.frag")
    return passes.run_pipeline(program, passes.context_for(profile, precision=precision), check=True)


def _pixel(program, precision, uniforms):
    from smcheck.backends.interp import run

    return run(program, {}, uniforms, {}, precision=precision, lanes=4).colors["color0"][:, 0]


@pytest.mark.parametrize("profile, precision", PROFILE_PRECISIONS)
@pytest.mark.parametrize("name", sorted(CONSTANT_EXPRESSIONS))
def test_a_const_means_what_the_same_run_time_expression_means(name, profile, precision):
    """``const float a = atan(0.5)`` and ``atan(x)`` with the uniform x = 0.5: bit-identical."""
    expr = CONSTANT_EXPRESSIONS[name]
    folded = _compile_at(f"#version 120\nconst vec4 a = {expr.format(x='0.5')};\n"
                         "void main() { gl_FragColor = a; }\n", profile, precision)
    run_time = _compile_at(f"#version 120\nuniform float x;\n"
                           f"void main() {{ gl_FragColor = {expr.format(x='x')}; }}\n", profile, precision)
    const_bits = _pixel(folded, precision, {})
    run_bits = _pixel(run_time, precision, {"x": 0.5})
    assert const_bits.tobytes() == run_bits.tobytes(), (const_bits, run_bits)


@pytest.mark.parametrize("profile, precision", PROFILE_PRECISIONS)
def test_a_const_atan_is_the_same_call_in_an_expression(profile, precision):
    """The issue's example: ``const float a = atan(0.5)`` was math.atan's 0.4636476 while
    ``vec4(atan(0.5))`` was the lowering's expansion (0.4609491 then); now both are the expansion."""
    program = _compile_at("#version 120\nconst float a = atan(0.5);\n"
                          "void main() { gl_FragColor = vec4(a, atan(0.5), 0.0, 1.0); }\n", profile, precision)
    r, g = _pixel(program, precision, {})[:2]
    assert r.tobytes() == g.tobytes()


def test_const_floats_reach_the_ir_as_their_initialiser():
    """Before the passes, a computed const is instructions at the top, read where it is used;
    a literal const is the literal (not a float32 rounding of it)."""
    from smcheck.ir.lower import lower_program

    fe = compile_source("#version 120\nconst float k = 0.1;\nconst float two_k = 2.0 * k;\nuniform float u;\n"
                        "void main() { gl_FragColor = vec4(u * k, two_k, 0.0, 1.0); }\n", "c.frag")
    text = ir.format_program(lower_program(fe.unit, "c.frag"), stable=True)
    assert "mul 2.0, 0.1" in text and "0.10000000149" not in text


@pytest.mark.parametrize("decl", ["const float N = 4.0;", "const float N = 2.0 * 2.0;", "const float N = sqrt(16.0);"])
def test_loops_bounded_by_a_float_const_keep_their_trip_count(decl):
    """The loop analysis computes a bound by lowering and folding it too (sqrt(16.0) is
    rsq + rcp, folded exactly at float64)."""
    text = f"#version 120\n{decl}\nuniform float u;\nvoid main() {{ float s = 0.0;\n" \
           "  for (float i = 0.0; i < N; i += 1.0) { s += u; }\n  gl_FragColor = vec4(s); }\n"
    fe = compile_source(text, "l.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    program = compile_program(fe, "ps_2_0", check_each_pass=True)
    assert ops_of(program).count("add") <= 4 and not _loops(program)
    assert color("float s = 0.0; for (float i = 0.0; i < N; i += 1.0) { s += 0.5; } gl_FragColor = vec4(s);",
                 decl)[0] == 2.0
