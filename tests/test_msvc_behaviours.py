"""Microsoft's compiler on small shaders, one behaviour each: its recorded numbers against smcheck's.

Every shader here was compiled by Microsoft's d3dcompiler_47 (10.0.26100.4654, -O1) through
``../shared/reference/refcompile.sh FILE.frag PROFILE`` (GLSL -> glslang -> SPIR-V -> spirv-cross
HLSL -> D3DCompile), and its numbers are recorded in the tables below: CI has no Wine, so no test
calls the reference.  ps_2_0 numbers are the validator's exact ``(alu, tex, total)``, ps_3_0 the
disassembler's "approximately N instruction slots used", a string is the error code of a refusal.
docs/cost-model.md has the listings these rules were read from.

Accuracy engineers add their own behaviour tables and test functions; each table says which
behaviour its shaders isolate.
"""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from smcheck.d3d9.budget import check_compiled
from smcheck.ir import nodes as ir
from smcheck.pipeline import CompileError, Source, compile_shader


@dataclass(frozen=True)
class Recorded:
    """One shader and what Microsoft made of it (see the module docstring)."""

    source: str
    ps20: tuple[int, int, int] | str
    ps30: int | str
    ps30_loops: int = 0  # rep / loop instructions in Microsoft's ps_3_0 listing
    ps30_ifs: int = 0  # if instructions in Microsoft's ps_3_0 listing
    ps20_slack: int = 0  # |smcheck - Microsoft| allowed on the ps_2_0 total, for a reason the case gives
    ps30_slack: int = 0  # the same for the ps_3_0 total
    why: str = ""  # what the slack is for: a behaviour outside this table's


#: Microsoft's refusal -> the smcheck violation (or error code) that gives the same reason
REFUSALS = {"X5608": "arithmetic", "X5426": "dependent_order", "X5589": "float_constants", "X3511": "X3511"}


def _budget(source: str, profile: str):
    try:
        compiled = compile_shader(Source(source, "t.frag"), profile)
    except CompileError as exc:
        return None, [d.code for d in exc.diagnostics]
    return compiled, check_compiled(compiled, "t.frag")


def _flow(program: ir.Program) -> tuple[int, int]:
    """(loops, branches) of a ps_3_0 program; a loop's ``if (c) break`` is its exit, not a branch."""
    items = list(ir.walk(program.body))
    exits = [i for i in items if isinstance(i, ir.If) and [type(x) for x in i.then.items] == [ir.Break]]
    return sum(isinstance(i, ir.Loop) for i in items), sum(isinstance(i, ir.If) for i in items) - len(exits)


def _check(case: Recorded, profile: str):
    """smcheck's budget of ``case`` against the record; returns the compiled program."""
    compiled, result = _budget(case.source, profile)
    expected = case.ps20 if profile == "ps_2_0" else case.ps30
    if isinstance(expected, str):  # Microsoft refused: smcheck refuses for the same reason
        reasons = result if compiled is None else [v.key for v in result.violations]
        assert REFUSALS[expected] in reasons, (expected, reasons)
        return compiled
    assert compiled is not None, result
    counts = result.counts
    if profile == "ps_2_0":
        alu, tex, total = expected
        assert abs(counts.total - total) <= case.ps20_slack, (counts.arithmetic, counts.texture, counts.total, expected)
        if not case.ps20_slack:
            assert (counts.arithmetic, counts.texture) == (alu, tex)
        assert result.fits
    else:
        assert abs(counts.total - expected) <= case.ps30_slack, (counts.total, expected)
    return compiled


# ---------------------------------------------------------------- control flow (issue 10)
FLOW = {
    # early returns: the rest of a block goes into the arm that does not return, one select
    # chain per result (ps_2_0 exact; ps_3_0 flattened too: no rep / if / break)
    "nested_returning_ifs": Recorded("""#version 110
varying vec2 uv; uniform float k;
float f(float x) {
    if (x < 0.25) return x * 2.0;
    if (x < 0.5) { if (x < 0.375) return x + 0.1; return x * x; }
    return 1.0 - x;
}
void main() { gl_FragColor = vec4(f(uv.x), f(uv.y), k, 1.0); }
""", (23, 0, 23), 13),
    "guard_clauses": Recorded("""#version 110
varying vec3 n; uniform vec3 l;
vec3 shade(vec3 N) {
    float d = dot(N, l);
    if (d <= 0.0) return vec3(0.05);
    if (d > 0.95) return vec3(1.0);
    if (d > 0.5) return vec3(0.7) * d;
    return vec3(0.3) * d;
}
void main() { gl_FragColor = vec4(shade(normalize(n)), 1.0); }
""", (13, 0, 13), 10, ps30_slack=1, why="fxc's ps_3_0 select chain shares one more register read"),
    # a return on some paths only: the rest is guarded by the "returned" flag
    "partly_returning_if": Recorded("""#version 110
varying vec2 uv;
float f(float x, float y) {
    float r = x * 0.5;
    if (x > 0.5) { if (y > 0.5) return 1.0; r = y * 3.0; }
    r += 0.25;
    return r * r;
}
void main() { gl_FragColor = vec4(f(uv.x, uv.y), f(uv.y, uv.x), 0.0, 1.0); }
""", (22, 0, 22), 10, ps30_slack=7, why="fxc computes the two calls as one vec2 (vectorise)"),
    # a return inside a counted loop: each unrolled copy keeps its counter a constant, so the
    # coordinates stay first-order reads (smcheck before: 3rd order, 45 ALU)
    "return_in_counted_march": Recorded("""#version 110
varying vec2 uv; uniform sampler2D tex;
float march(vec2 p, vec2 d) {
    for (int i = 0; i < 4; i++) {
        float h = texture2D(tex, p + d * float(i)).x;
        if (h > 0.5) return float(i) / 4.0;
    }
    return 1.0;
}
void main() { gl_FragColor = vec4(march(uv, vec2(0.01, 0.02))); }
""", (28, 4, 32), 27, ps30_slack=1, why="ps_3_0: fxc's flag selects pack differently"),
    # while / do-while with a counter: counted (ps_2_0 unrolled, was X3511; ps_3_0 rep 6)
    "while_counter": Recorded("""#version 110
varying vec2 uv; uniform sampler2D tex;
void main() {
    float s = 0.0; vec2 p = uv; int i = 0;
    while (i < 6) { s += texture2D(tex, p).x; p += vec2(0.01, 0.02); i++; }
    gl_FragColor = vec4(s);
}
""", (11, 6, 17), 15, ps30_loops=1, ps30_slack=4,
        why="fxc's while-rep guards the trip's updates with a select on i < 6 (4 slots a trip)"),
    "do_while_counter": Recorded("""#version 110
varying vec2 uv; uniform sampler2D tex;
void main() {
    float s = 0.0; vec2 p = uv; int i = 0;
    do { s += texture2D(tex, p).x; p += vec2(0.01, 0.02); i++; } while (i < 6);
    gl_FragColor = vec4(s);
}
""", (11, 6, 17), 13, ps30_loops=1, ps30_slack=2, why="fxc peels the first trip and writes rep 5"),
    # an exit on the counter against an inlined constant argument: rep 4, the test gone
    "counter_exit_on_constant_argument": Recorded("""#version 110
varying vec2 uv;
float hash(vec2 p) { return fract(sin(dot(p, vec2(12.9898, 78.233))) * 43758.5453); }
float fbm(vec2 p, int n) {
    float s = 0.0; float a = 0.5;
    for (int i = 0; i < 32; i++) { if (i >= n) break; s += a * hash(p); p *= 2.0; a *= 0.5; }
    return s;
}
void main() { gl_FragColor = vec4(fbm(uv, 4)); }
""", "X5608", 26, ps30_loops=1, ps30_slack=1),
    # an arithmetic loop with if (i < n), n a constant argument: fxc unrolls and the dead trips go
    "arithmetic_loop_with_constant_argument": Recorded("""#version 110
varying vec2 uv;
float hash(vec2 p) { p = fract(p * vec2(0.1031, 0.103)); p += dot(p, p.yx + 33.33); return fract((p.x + p.y) * p.x); }
float fbm(vec2 p, int n) {
    float s = 0.0; float a = 0.5;
    for (int i = 0; i < 32; i++) { if (i < n) { s += a * hash(p); p *= 2.0; a *= 0.5; } }
    return s;
}
void main() { gl_FragColor = vec4(fbm(uv, 3)); }
""", (34, 0, 34), 23, ps20_slack=3, ps30_slack=6,
        why="fxc fuses the accumulating add into dp2add and packs the fract pairs (vectorise)"),
    # a gradient in a loop that breaks: fxc must unroll (X3553), every tap counts
    "gradient_loop_with_break": Recorded("""#version 110
varying vec2 uv; uniform sampler2D tex;
void main() {
    float s = 0.0; vec2 p = uv;
    for (int i = 0; i < 8; i++) {
        float h = texture2D(tex, p).x;
        if (h > 0.5) break;
        s += h; p += vec2(0.01, 0.02);
    }
    gl_FragColor = vec4(s);
}
""", "X5426", 63, ps30_slack=4, why="fxc packs the guarded s and p into one select"),
    "gradient_loop_with_break_and_uniform_count": Recorded("""#version 110
varying vec2 uv; uniform sampler2D tex; uniform int n;
void main() {
    float s = 0.0; vec2 p = uv;
    for (int i = 0; i < n; i++) {
        float h = texture2D(tex, p).x;
        if (h > 0.5) break;
        s += h; p += vec2(0.01, 0.02);
    }
    gl_FragColor = vec4(s);
}
""", "X3511", "X3511"),
}

BREAK_LOOP = """#version 110
varying vec2 uv;
void main() {
    float s = 0.0; vec2 p = uv;
    for (int i = 0; i < TRIPS; i++) { p = p * 1.7 + vec2(0.3, 0.1); if (dot(p, p) > 4.0) break; s += 0.1; }
    gl_FragColor = vec4(s, p, 1.0);
}
"""
HEAVY_IF = """#version 110
varying vec2 uv;
void main() {
    vec2 p = uv;
    if (p.x > 0.5) {
BODY    }
    gl_FragColor = vec4(p, 0.0, 1.0);
}
"""


def _mads(n: int) -> str:
    return "".join(f"        p = p * 1.1 + vec2(0.05, 0.0{j});\n" for j in range(1, n + 1))


# ps_3_0's flattening and unrolling thresholds (flowrules), at both sides of each; only their
# ps_3_0 numbers are checked (ps_2_0 unrolls and flattens everything)
FXC_PS30_CHOICES = {
    "break_loop_15_trips_unrolled": Recorded(BREAK_LOOP.replace("TRIPS", "15"), "X5608", 120, 0, ps30_slack=14,
                                             why="the unrolled flags: two selects a trip here, fxc's pack"),
    "break_loop_16_trips_kept": Recorded(BREAK_LOOP.replace("TRIPS", "16"), "X5608", 22, 1, ps30_slack=5,
                                         why="fxc moves the carried p in the break's if_lt block"),
    "if_of_48_mads_flattened": Recorded(HEAVY_IF.replace("BODY", _mads(48)), "X5589", 51),
    "if_of_50_mads_kept": Recorded(HEAVY_IF.replace("BODY", _mads(50)), "X5589", 58, 0, 1, ps30_slack=1,
                                   why="the else arm's mov of p"),
    "if_fetching_at_an_interpolant_kept": Recorded(HEAVY_IF.replace("varying vec2 uv;", "varying vec2 uv; uniform sampler2D tex;")
                                                   .replace("BODY", "        p += texture2D(tex, p).xy;\n"),
                                                   (5, 1, 6), 10, 0, 1, ps30_slack=1, why="the else arm's mov of p"),
    "if_fetching_at_a_computed_coordinate_flattened": Recorded(
        HEAVY_IF.replace("varying vec2 uv;", "varying vec2 uv; uniform sampler2D tex;")
        .replace("BODY", "        p += texture2D(tex, p * 2.0).xy;\n"), (6, 1, 7), 6),
    "loop_with_exp_kept": Recorded(BREAK_LOOP.replace("TRIPS", "4").replace("if (dot", "p = exp2(p); if (dot"),
                                   (27, 0, 27), 24, 1, ps30_slack=5, why="the if_lt block's movs of p"),
}


# ---------------------------------------------------------------- built-in expansions (issue 10)
# fxc's own code for each built-in (calls.py): atan / atan2 / acos polynomials, sin / cos of a
# vector as its cos polynomial, tan, mod as x - y * floor(x / y), sign as two cmp + add, trunc,
# sinh / cosh / tanh.  ``a`` is a varying, ``b`` and ``e`` uniforms.  Their values are checked
# against llvmpipe below (test_builtin_expansions_compute_what_the_gpu_computes).
_ES110 = "#version 110\nvarying vec4 a;\nuniform vec4 b;\nuniform float e;\nvoid main() { gl_FragColor = %s; }\n"
_V330 = "#version 330\nin vec4 a;\nuniform vec4 b;\nout vec4 color;\nvoid main() { color = %s; }\n"
BUILTINS = {
    "acos1": Recorded(_ES110 % 'vec4(acos(a.x))', (12, 0, 12), 10),
    "acos3": Recorded(_ES110 % 'vec4(acos(a.xyz), 1.0)', (17, 0, 17), 15),
    "asin1": Recorded(_ES110 % 'vec4(asin(a.x))', (13, 0, 13), 11),
    "asin3": Recorded(_ES110 % 'vec4(asin(a.xyz), 1.0)', (18, 0, 18), 16),
    "atan1": Recorded(_ES110 % 'vec4(atan(a.x))', (21, 0, 21), 19),
    "atan2_1": Recorded(_ES110 % 'vec4(atan(a.x, b.x))', (26, 0, 26), 24, ps30_slack=1,
                        why="ps_3_0: fxc writes abs r0.x, c0.x for |uniform| where the _abs modifier would do"),
    "atan2_2": Recorded(_ES110 % 'vec4(atan(a.xy, b.xy), 0.0, 1.0)', (28, 0, 28), 26, ps30_slack=1,
                        why="ps_3_0: fxc writes abs r0.x, c0.x for |uniform| where the _abs modifier would do"),
    "atan2v": Recorded(_ES110 % 'vec4(atan(a.xy), 0.0, 1.0)', (22, 0, 22), 20),
    "atan3": Recorded(_ES110 % 'vec4(atan(a.xyz), 1.0)', (23, 0, 23), 21),
    "atan4": Recorded(_ES110 % 'atan(a)', (23, 0, 23), 21),
    "cos1": Recorded(_ES110 % 'vec4(cos(a.x))', (13, 0, 13), 12, ps20_slack=1, ps30_slack=1,
                        why="a sincos result is moved before it is written (sincos writes .x / .y of a temp only)"),
    "cos4": Recorded(_ES110 % 'cos(a)', (10, 0, 10), 9),
    "cosh4": Recorded(_V330 % 'cosh(a)', (12, 0, 12), 11),
    "faceforward": Recorded(_ES110 % 'vec4(faceforward(a.xyz, b.xyz, b.zxy), 1.0)', (6, 0, 6), 5),
    "mod1": Recorded(_ES110 % 'vec4(mod(a.x, b.x))', (6, 0, 6), 5),
    "mod3": Recorded(_ES110 % 'vec4(mod(a.xyz, b.xyz), 1.0)', (9, 0, 9), 8),
    "modlit": Recorded(_ES110 % 'vec4(mod(a.xyz, 3.0), 1.0)', (6, 0, 6), 5),
    "refract_lit": Recorded(_ES110 % 'vec4(refract(a.xyz, b.xyz, 0.66), 1.0)', (10, 0, 10), 9),
    "refract_uni": Recorded(_ES110 % 'vec4(refract(a.xyz, b.xyz, e), 1.0)', (14, 0, 14), 13),
    "sign1": Recorded(_ES110 % 'vec4(sign(a.x))', (4, 0, 4), 3),
    "sign4": Recorded(_ES110 % 'sign(a)', (4, 0, 4), 3),
    "sin1": Recorded(_ES110 % 'vec4(sin(a.x))', (13, 0, 13), 12, ps20_slack=1, ps30_slack=1,
                        why="a sincos result is moved before it is written (sincos writes .x / .y of a temp only)"),
    "sin2": Recorded(_ES110 % 'vec4(sin(a.xy), 0.0, 1.0)', (12, 0, 12), 10, ps20_slack=1,
                        why="ps_2_0: the (0, 1) literal pair is two movs (no .zy swizzle)"),
    "sin3": Recorded(_ES110 % 'vec4(sin(a.xyz), 1.0)', (11, 0, 11), 10),
    "sin4": Recorded(_ES110 % 'sin(a)', (10, 0, 10), 9),
    "sincos1": Recorded(_ES110 % 'vec4(sin(a.x), cos(a.x), 0.0, 1.0)', (15, 0, 15), 13, ps20_slack=2, ps30_slack=1,
                        why="the sincos move, and ps_2_0's .yx swizzle split into two movs"),
    "sinh4": Recorded(_V330 % 'sinh(a)', (12, 0, 12), 11),
    "tan1": Recorded(_ES110 % 'vec4(tan(a.x))', (14, 0, 14), 13),
    "tan2": Recorded(_ES110 % 'vec4(tan(a.xy), 0.0, 1.0)', (16, 0, 16), 13, ps20_slack=2,
                        why="ps_2_0: swizzle splits without arbitrary swizzles"),
    "tan3": Recorded(_ES110 % 'vec4(tan(a.xyz), 1.0)', (24, 0, 24), 23),
    "tanh1": Recorded(_V330 % 'vec4(tanh(a.x))', (8, 0, 8), 7),
    "tanh4": Recorded(_V330 % 'tanh(a)', (17, 0, 17), 16),
    "trunc1": Recorded(_V330 % 'vec4(trunc(a.x))', (6, 0, 6), 5),
    "trunc4": Recorded(_V330 % 'trunc(a)', (6, 0, 6), 5),
}


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
@pytest.mark.parametrize("name", sorted(BUILTINS))
def test_builtins_cost_what_microsoft_spends_on_them(name, profile):
    _check(BUILTINS[name], profile)


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
@pytest.mark.parametrize("name", sorted(FLOW))
def test_control_flow_as_microsoft_counts_it(name, profile):
    case = FLOW[name]
    compiled = _check(case, profile)
    if profile == "ps_3_0" and compiled is not None:
        assert _flow(compiled.program)[0] == case.ps30_loops


@pytest.mark.parametrize("name", sorted(FXC_PS30_CHOICES))
def test_ps30_flattens_and_unrolls_where_microsoft_does(name):
    case = FXC_PS30_CHOICES[name]
    compiled = _check(case, "ps_3_0")
    assert _flow(compiled.program) == (case.ps30_loops, case.ps30_ifs)


def test_counted_loops_execute_their_count():
    """rep 4 runs 4 trips (executed maximum), not the 32 of the source bound nor ps_3_0's 255."""
    compiled, result = _budget(FLOW["counter_exit_on_constant_argument"].source, "ps_3_0")
    loop = next(i for i in ir.walk(compiled.program.body) if isinstance(i, ir.Loop))
    assert (loop.trip_count, loop.max_trips) == (4, 4)
    assert result.counts.executed_max < 4 * (result.counts.total + 1)
    compiled, _ = _budget(FLOW["while_counter"].source, "ps_3_0")
    loop = next(i for i in ir.walk(compiled.program.body) if isinstance(i, ir.Loop))
    assert loop.trip_count == 6


def test_return_in_a_counted_march_reads_at_first_order():
    _, result = _budget(FLOW["return_in_counted_march"].source, "ps_2_0")
    assert result.counts.dependent_order == 1


def test_dependent_order_through_a_counted_loop_grows_once_per_trip():
    """A 6-step binary search adds 6 orders in ps_3_0 (shaders/ps30/relief.frag was 258, the
    fixpoint bound)."""
    source = """#version 110
varying vec2 uv; uniform sampler2D tex;
void main() {
    float d = 0.5; float step = 0.25;
    for (int i = 0; i < 6; i++) { d += texture2D(tex, uv + vec2(d)).x > d ? step : -step; step *= 0.5; }
    gl_FragColor = vec4(d);
}
"""
    _, result = _budget(source, "ps_3_0")
    assert result.counts.dependent_order == 6


#: built-in -> (GLSL 3.30 expression of the vec4s a and b, range of a and b, allowed |smcheck - GPU|
#: relative to max(1, |GPU|)): fxc's polynomials' own errors (atan 1.2e-5 rad, acos 6.8e-5 rad,
#: cos of a vector 9.4e-5) plus llvmpipe's
BUILTIN_VALUES = {
    "atan": ("atan(a)", 8.0, 5e-5),
    "atan2": ("atan(a, b)", 4.0, 5e-5),
    "acos": ("acos(a)", 1.0, 5e-4),
    "asin": ("asin(a)", 1.0, 5e-4),
    "sin_vector": ("sin(a)", 20.0, 2e-4),
    "cos_scalar": ("vec4(cos(a.x), cos(a.y), cos(a.z), cos(a.w))", 20.0, 1e-5),
    "tan": ("tan(a)", 1.4, 2e-4),
    "tanh": ("tanh(a)", 3.0, 1e-5),
    "mod": ("mod(a, b)", 10.0, 1e-5),
    "sign_trunc": ("sign(a) + trunc(b)", 5.0, 0.0),
}


@pytest.mark.gpu
@pytest.mark.parametrize("name", sorted(BUILTIN_VALUES))
def test_builtin_expansions_compute_what_the_gpu_computes(name):
    """atan(0.5) is 0.46365 on the interpreter as on llvmpipe (the old two-term atan gave 0.46095)."""
    import numpy as np
    from test_emit_glsl import LANES, draw_points

    from smcheck.backends import interp
    from smcheck.frontend.load import compile_source
    from smcheck.pipeline import compile_program

    expr, spread, tolerance = BUILTIN_VALUES[name]
    source = f"#version 330\nin vec4 a;\nin vec4 b;\nout vec4 color;\nvoid main() {{ color = {expr}; }}\n"
    rng = np.random.default_rng(7)
    a, b = (rng.uniform(-spread, spread, (4, LANES)).astype(np.float32) for _ in range(2))
    a[:, 0] = 0.5
    gpu = draw_points(source, {"a": a, "b": b})
    program = compile_program(compile_source(source, f"{name}.frag"), "ps_3_0")
    cpu = interp.run(program, {"a": a, "b": b}, {}, {}, quad_layout=False).colors["color0"]
    both = np.isfinite(cpu) & np.isfinite(gpu)
    error = np.abs(cpu - gpu)[both] / np.maximum(1.0, np.abs(gpu[both]))
    assert both.mean() > 0.99 and error.max() <= tolerance, (error.max(), cpu[:, 0], gpu[:, 0])
