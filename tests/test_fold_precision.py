"""Folding is execution: a program with the scene's uniforms folded in draws what the generic one draws.

Three levels, each at fp16, fp24, fp32 and fp64 (ps_2_0 and ps_3_0 pipelines):

* one instruction of literals: ``fold.evaluate_const`` against the interpreter, bit for bit, for
  every op with an ``evaluate`` and awkward operands (+-0, +-inf, NaN, denormals, fp16 / fp24
  overflow), ``_sat``, ``_pp`` and source modifiers;
* random expression programs over uniforms, after the folding passes (specialise and the
  cleanup passes): generic (uniforms read at run time) and specialised (uniforms known) give the
  same bits, the sign of zero included;
* the same programs through the whole pipeline, as ``smcheck budget`` and ``smcheck run`` compile
  them: the same bits, except the sign of a zero.  fxc's select peepholes, which the passes copy,
  write ``c ? 0 : x`` for ``x * (c ? 0 : 1)``: +0 where the product is -0 for a negative x.

Programs whose source-level values hit a NaN are left out (``assume``): the sign facts of
``passes/ranges.py`` and folding's identities (``x * 0 = 0``) hold for every number but not for
NaN, and a NaN meeting them in the generic program is no longer one in the specialised program.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, note, settings
from hypothesis import strategies as st

from smcheck.backends import interp
from smcheck.frontend.load import compile_source
from smcheck.ir import nodes as ir
from smcheck.ir.lower import lower_program
from smcheck.ir.ops import OPS, result_width
from smcheck.ir.passes import specialise
from smcheck.ir.passes.fold import evaluate_const
from smcheck.pipeline import compile_program

from irbuild import op_shapes

PRECISIONS = ("fp16", "fp24", "fp32", "fp64")
PROFILES = ("ps_2_0", "ps_3_0")
UNIFORMS = ("u0", "u1", "u2", "u3")
# magnitudes that round, overflow, flush or go subnormal somewhere between fp16 and fp64
MAGNITUDES = (0.0, 1.0, 0.1, 0.5, 2.0, 3.0, 2.5, 1.0 / 3.0, 1.0 + 2.0**-17, 1e-3, 6e-8, 1e-8, 2.0**-62, 1e-20,
              1e-30, 1e-38, 1e8, 1e20, 1e30, 3e38, 65504.0, 65520.0)
EXAMPLES = settings(max_examples=150, deadline=None, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])


def same_bits(a: float, b: float, *, zero_sign: bool = True) -> bool:
    """Equal as the float the interpreter holds (any NaN equals any NaN)."""
    if math.isnan(a) or math.isnan(b):
        return math.isnan(a) and math.isnan(b)
    return a == b and (not zero_sign or math.copysign(1.0, a) == math.copysign(1.0, b))


# ---------------------------------------------------------------- one instruction
SPECIALS = (0.0, -0.0, math.inf, -math.inf, math.nan, 1e-40, 2.0**-63, 65520.0, 3e38)
number = st.one_of(st.sampled_from(SPECIALS), st.sampled_from(MAGNITUDES).map(lambda v: -v),
                   st.floats(-4.0, 4.0), st.floats(width=32, allow_nan=False))
FOLDABLE = sorted(name for name, op in OPS.items() if op.foldable)


def run_instruction(inst: ir.Inst, precision: str) -> list[float]:
    """The interpreter's result of one instruction of literals (a one-pixel program)."""
    out = ir.Value(4)
    width = inst.result.width
    pad = (ir.Src(inst.result, tuple(range(width)) + (width - 1,) * (4 - width)),) if width < 4 else (ir.Src(inst.result),)
    program = ir.Program(ir.Block([inst, ir.Inst("mov", pad, out), ir.Inst("output", (ir.Src(out),),
                                                                          attrs={"target": "color0"})]),
                         outputs={"color0": 4})
    with np.errstate(all="ignore"):
        result = interp.run(program, {}, {}, {}, precision=precision, lanes=1, quad_layout=False)
    return result.colors["color0"][:width, 0].astype(np.float64).tolist()


@st.composite
def instructions(draw):
    name = draw(st.sampled_from(FOLDABLE))
    widths = draw(st.sampled_from(op_shapes(name)))
    args = tuple(ir.Src(ir.Const(tuple(draw(number) for _ in range(w))), neg=draw(st.booleans()),
                        abs=draw(st.booleans()) and draw(st.booleans())) for w in widths)
    sat = OPS[name].can_saturate and draw(st.booleans())
    return name, args, result_width(name, widths), sat, draw(st.booleans())


@settings(max_examples=300, deadline=None, database=None)
@given(instructions(), st.sampled_from(PRECISIONS))
def test_folding_computes_each_op_as_the_interpreter_does(case, precision):
    name, args, width, sat, partial = case
    assume(not (OPS[name].transcendental and precision == "fp64"))  # left to the interpreter (fold.py)
    inst = ir.Inst(name, args, ir.Value(width), sat=sat, partial=partial)
    folded = list(evaluate_const(name, args, sat, width, precision=precision, partial=partial).ref.values)
    ran = run_instruction(inst, precision)
    assert all(same_bits(f, r) for f, r in zip(folded, ran)), (folded, ran)


def test_the_issue_examples():
    """0.1 * (k + 0.1) with k = 0, and length(vec2(1e30, 1e30)), fold to what runs."""
    k_shader = compile_source("uniform float k; void main() { gl_FragColor = vec4(0.1 * (k + 0.1)); }", "k.frag")
    for precision, expected in (("fp32", 0.010000000707805157), ("fp16", 0.0099945068359375)):
        generic = compile_program(k_shader, "ps_3_0", precision=precision)
        folded = compile_program(k_shader, "ps_3_0", constants={"k": 0.0}, precision=precision)
        assert run_uniforms(generic, {"k": 0.0}, precision)[0] == expected
        assert run_uniforms(folded, {"k": 0.0}, precision)[0] == expected
    length = compile_source("void main() { gl_FragColor = vec4(length(vec2(1e30, 1e30))); }", "l.frag")
    assert "inf" in ir.format_program(compile_program(length, "ps_3_0"))  # float32, like the GPU
    assert "1.4142135623730953e+30" in ir.format_program(compile_program(length, "ps_3_0", precision="fp64"))


# ---------------------------------------------------------------- random programs
def literal(value: float) -> str:
    return f"({value!r})"


leaf = st.one_of(st.sampled_from(UNIFORMS),
                 st.tuples(st.sampled_from(MAGNITUDES), st.booleans()).map(lambda t: literal(-t[0] if t[1] else t[0])))
UNARY = ("(-{})", "abs({})", "floor({})", "ceil({})", "fract({})", "sign({})", "sqrt({})", "inversesqrt({})",
         "exp2({})", "log2({})", "exp({})", "log({})", "sin({})", "cos({})", "clamp({}, 0.0, 1.0)",
         "normalize(vec3({}, 1.0, 2.0)).x", "pow(vec3({}, 2.0, 0.5), vec3(2.2)).x")
BINARY = ("({} + {})", "({} - {})", "({} * {})", "({} / {})", "min({}, {})", "max({}, {})", "pow({}, {})",
          "step({}, {})", "mod({}, {})", "length(vec2({}, {}))", "distance({}, {})", "dot(vec2({0}, {1}), vec2({1}, 0.5))")
TERNARY = ("mix({}, {}, {})", "clamp({}, {}, {})", "smoothstep({}, {}, {})", "({} > {} ? {} : 1.0)")


def extend(children):
    return st.one_of(
        st.tuples(st.sampled_from(UNARY), children).map(lambda t: t[0].format(t[1])),
        st.tuples(st.sampled_from(BINARY), children, children).map(lambda t: t[0].format(*t[1:])),
        st.tuples(st.sampled_from(TERNARY), children, children, children).map(lambda t: t[0].format(*t[1:])))


expressions = st.recursive(leaf, extend, max_leaves=6)
uniform_value = st.tuples(st.sampled_from(MAGNITUDES), st.booleans()).map(lambda t: -t[0] if t[1] else t[0])


@st.composite
def programs(draw):
    exprs = draw(st.lists(expressions, min_size=4, max_size=4))
    source = "uniform float %s;\nvoid main() { gl_FragColor = vec4(%s); }\n" % (", ".join(UNIFORMS), ", ".join(exprs))
    values = {name: draw(uniform_value) for name in UNIFORMS}
    return source, values, draw(st.sampled_from(PRECISIONS)), draw(st.sampled_from(PROFILES))


def run_uniforms(program: ir.Program, values: dict[str, float], precision: str) -> list[float]:
    uniforms = {name: np.array([value]) for name, value in values.items()}
    with np.errstate(all="ignore"):
        result = interp.run(program, {}, uniforms, {}, precision=precision, lanes=4)
    return result.colors["color0"][:, 0].astype(np.float64).tolist()


def source_values(frontend, values: dict[str, float], precision: str) -> list[float]:
    """Every value the lowered, unoptimised program computes (its instructions one by one, with
    the uniforms as registers hold them), through the folder the test above checks op by op."""
    register = specialise.register_rounding(precision)
    known: dict[ir.Value, ir.Src] = {}
    seen: list[float] = []
    for inst in ir.instructions(lower_program(frontend.unit, frontend.filename).body):
        if inst.op == "uniform":
            known[inst.result] = ir.Src(ir.Const((register(values[inst.attrs["name"]]),)))
        elif inst.result is not None and inst.op != "load":
            args = tuple(ir.Src(known[a.ref].ref, a.swizzle, a.neg, a.abs) if isinstance(a.ref, ir.Value) else a
                         for a in inst.args)
            known[inst.result] = evaluate_const(inst.op, args, inst.sat, inst.result.width, precision=precision,
                                                partial=inst.partial)
        else:
            continue
        seen += known[inst.result].ref.values
    return seen


def both_runs(case) -> tuple[list[float], list[float], str]:
    """(generic result, specialised result, both programs as text) of a program, its uniforms,
    precision and profile, compiled as ``smcheck budget`` / ``smcheck run`` compile them."""
    source, values, precision, profile = case
    frontend = compile_source(source, "random.frag")
    assert frontend.ok, source
    generic = compile_program(frontend, profile, precision=precision)
    folded = compile_program(frontend, profile, constants=values, precision=precision)
    text = (f"{source}{values}\ngeneric:\n{ir.format_program(generic, stable=True)}\n"
            f"specialised:\n{ir.format_program(folded, stable=True)}")
    return run_uniforms(generic, values, precision), run_uniforms(folded, values, precision), text


@EXAMPLES
@given(programs())
def test_specialised_programs_draw_what_generic_ones_draw(case):
    source, values, precision, _ = case
    assume(not any(math.isnan(v) for v in source_values(compile_source(source, "random.frag"), values, precision)))
    want, got, text = both_runs(case)
    note(text)
    assert all(same_bits(w, g, zero_sign=False) for w, g in zip(want, got)), (want, got)


@pytest.mark.parametrize("precision", PRECISIONS)
def test_a_product_of_scene_values_is_rounded_as_the_generic_mad_rounds_it(precision):
    """madfuse makes ``k * 0.1 + j`` one mad (rounded once at fp24); folded, it must not round
    the product on its own (u0 = 2.9 gave 0.66000366 instead of 0.65999603 at fp24)."""
    case = ("uniform float u0, u1, u2, u3;\nvoid main() { gl_FragColor = vec4(u0 * 0.1 + u1, u0 * 0.1 + 0.37, "
            "pow(vec2(u0, u1), vec2(2.2))); }\n", {"u0": 2.9, "u1": 0.37, "u2": 0.0, "u3": 0.0}, precision, "ps_2_0")
    want, got, text = both_runs(case)
    assert all(same_bits(w, g) for w, g in zip(want, got)), text
