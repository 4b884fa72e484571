"""The op table: D3D9 meanings, identical under numpy and the pure-Python folding namespace; every
op fact in one OpDef, checked on import; the places an op must be named."""

import dataclasses
import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from smcheck.backends import precision
from smcheck.ir import foldxp
from smcheck.ir.ops import OPS, OpDef, OpTableError, check_table, expected_src_widths, result_width

finite = st.floats(-1e3, 1e3, allow_nan=False, width=32)


def run_both(op, *cols):
    """Evaluate ``op`` on single-lane columns with numpy and with foldxp."""
    np_args = [np.array([[v] for v in c], dtype=np.float64) for c in cols]
    fx_args = [foldxp.array([[v] for v in c]) for c in cols]
    with np.errstate(all="ignore"):
        expected = OPS[op].evaluate(np, *np_args)
    actual = foldxp.tolist(OPS[op].evaluate(foldxp, *fx_args))
    return [row[0] for row in expected.tolist()], [row[0] for row in actual]


@pytest.mark.parametrize("op", ["add", "mul", "min", "max", "slt", "sge", "seq", "sne", "pow"])
@given(a=st.lists(finite, min_size=3, max_size=3), b=st.lists(finite, min_size=3, max_size=3))
@settings(max_examples=30, deadline=None)
def test_binary_ops_agree_between_numpy_and_foldxp(op, a, b):
    expected, actual = run_both(op, a, b)
    assert actual == pytest.approx(expected, nan_ok=True, rel=1e-12)


@given(a=st.lists(finite, min_size=4, max_size=4), b=st.lists(finite, min_size=4, max_size=4),
       c=st.lists(finite, min_size=4, max_size=4))
@settings(max_examples=30, deadline=None)
def test_cmp_lrp_mad_follow_d3d_formulas(a, b, c):
    cmp_expected = [y if x >= 0 else z for x, y, z in zip(a, b, c)]
    assert run_both("cmp", a, b, c)[1] == cmp_expected
    lrp = run_both("lrp", a, b, c)[1]
    assert lrp == pytest.approx([x * y + (1 - x) * z for x, y, z in zip(a, b, c)], rel=1e-9, abs=1e-6)
    assert run_both("mad", a, b, c)[1] == pytest.approx([x * y + z for x, y, z in zip(a, b, c)])


def test_d3d_special_values():
    assert run_both("rcp", [0.0, 2.0])[1] == [math.inf, 0.5]
    assert run_both("rsq", [0.0, -4.0])[1] == [math.inf, 0.5]  # rsq takes |x|
    assert run_both("log", [0.0, -8.0])[1] == [-math.inf, 3.0]  # log2|x|
    assert run_both("pow", [-2.0], [3.0])[1] == [8.0]  # pow uses |a|
    assert run_both("exp", [3.0])[1] == [8.0]
    assert run_both("frc", [-0.25, 1.75])[1] == [0.75, 0.75]


def test_vector_ops():
    assert run_both("dp3", [1, 2, 3], [4, 5, 6])[1] == [32.0]
    assert run_both("dp2add", [1, 2], [3, 4], [0.5])[1] == [11.5]
    assert run_both("crs", [1, 0, 0], [0, 1, 0])[1] == [0.0, 0.0, 1.0]
    n = run_both("nrm", [3, 0, 4])[1]
    assert n == pytest.approx([0.6, 0.0, 0.8])
    assert run_both("nrm", [0, 0, 0])[1] == [0.0, 0.0, 0.0]  # FLT_MAX factor, not NaN
    cos_sin = run_both("sincos", [0.5])
    assert cos_sin[1] == pytest.approx([math.cos(0.5), math.sin(0.5)])
    assert run_both("vec", [1.0], [2.0, 3.0])[1] == [1.0, 2.0, 3.0]


def test_numpy_lanes_and_broadcast():
    a = np.arange(6, dtype=float).reshape(3, 2)
    s = np.array([[2.0, 3.0]])
    assert OPS["mul"].evaluate(np, a, s).tolist() == [[0, 3], [4, 9], [8, 15]]
    assert OPS["dp3"].evaluate(np, a, a).shape == (1, 2)


def test_result_widths_and_flags():
    assert result_width("mad", (3, 1, 3)) == 3
    assert result_width("dp4", (4, 4)) == 1
    assert result_width("sincos", (1,)) == 2
    assert result_width("texld", (2,)) == 4
    assert result_width("vec", (3, 1)) == 4
    assert expected_src_widths("texld", 1, {"dim": "cube"}) == (3,)
    assert not OPS["frc"].can_saturate and not OPS["sincos"].can_saturate and not OPS["texld"].can_saturate
    assert OPS["rcp"].per_component and OPS["sincos"].per_component and not OPS["dp3"].per_component
    assert not OPS["store"].pure and not OPS["texkill"].pure and OPS["texld"].pure
    assert {op.budget for op in OPS.values()} <= {"alu", "tex", "none"}


# ---------------------------------------------------------------- the table itself
LISTINGS = Path(__file__).parent / "golden" / "refcompile" / "listings"
SOURCE_SWIZZLE = re.compile(r",\s*-?\w+\d*\.([xyzw]+)")


def test_scalar_ops_are_the_ones_microsoft_writes_one_component_at_a_time():
    """rcp rsq exp log pow sincos read one replicated source component in every fxc listing
    (``sincos r1.y, r0.x``), so a wider use is one instruction per component: that is
    ``OpDef.per_component``, the one definition of a scalar op."""
    scalar = {name for name, op in OPS.items() if op.per_component}
    assert scalar == {"rcp", "rsq", "exp", "log", "pow", "sincos"}
    seen = set()
    for listing in LISTINGS.glob("*.txt"):
        for line in listing.read_text().splitlines():
            opcode, _, operands = line.strip().partition(" ")
            base = opcode.split("_")[0]
            if base in scalar:
                seen.add(base)
                first_source = SOURCE_SWIZZLE.search(operands)
                assert first_source and len(set(first_source.group(1))) == 1, (listing.name, line)
    assert {"rcp", "rsq", "sincos"} <= seen


def test_the_table_is_checked_when_ops_is_imported():
    good = OPS["add"]
    with pytest.raises(TypeError, match="encoding"):  # a required fact left out
        OpDef("atan", 1, lambda xp, a: a, "alu", result="same")
    contradictions = [
        (dataclasses.replace(good, name="add2", evaluate=lambda xp, a: a), "evaluate must take xp and 2 sources"),
        (dataclasses.replace(OPS["slt"], name="slt2", compare=None), "names its D3D suffix"),
        (dataclasses.replace(OPS["dp3"], name="dp3b", packable=True), "only pure componentwise ops"),
        (dataclasses.replace(OPS["dp3"], name="dp3s", encoding="scalar"), "a scalar op computes"),
        (dataclasses.replace(good, name="add4", budget="flow"), "budget 'flow'"),
        (dataclasses.replace(OPS["texld"], name="texld2", evaluate=lambda xp, a: a), "evaluate must be given"),
    ]
    for op, problem in contradictions:
        with pytest.raises(OpTableError, match=f"op '{op.name}'.*{re.escape(problem)}"):
            check_table([op])
    with pytest.raises(OpTableError, match="defined twice"):
        check_table([good, good])
    assert check_table(OPS.values()) == dict(OPS)  # what ops.py builds OPS with


def test_every_op_is_named_where_it_must_be():
    """Adding an op touches ops.py, costs.toml and the two code generators (docs/ir.md, "How to
    add an op"); nothing else lists ops.  This names what is missing."""
    from smcheck.backends import emit_glsl, interp_numba
    from smcheck.d3d9.profiles import all_profiles

    missing = {f"costs.toml [{name}.ops]": sorted(set(OPS) - set(p.costs)) for name, p in all_profiles().items()}
    missing["emit_glsl.TEMPLATES"] = sorted(set(OPS) - set(emit_glsl.TEMPLATES))
    missing["interp_numba.ALU_TEMPLATES"] = sorted(
        name for name, op in OPS.items() if op.evaluate is not None and name not in interp_numba.ALU_TEMPLATES)
    assert not any(missing.values()), {where: ops for where, ops in missing.items() if ops}


# ---------------------------------------------------------------- foldxp computes like numpy
float32s = st.floats(width=32)


@pytest.mark.parametrize("op", ["add", "mul", "mad", "min", "max", "cmp", "lrp", "dp3", "dp2add", "rcp", "rsq", "nrm",
                                "crs", "frc", "slt", "seq"])
@given(data=st.data())
@settings(max_examples=30, deadline=None)
def test_foldxp_float32_arithmetic_is_numpys(op, data):
    """Step by step in float32, the sum of products from +0, min / max returning the second of
    two equal values (+0 vs -0): what numpy does, bit for bit (NaNs equal)."""
    widths = expected_src_widths(op, OPS[op].arity) or (3,) * OPS[op].arity
    cols = [[data.draw(float32s) for _ in range(w)] for w in widths]
    with np.errstate(all="ignore"):
        expected = OPS[op].evaluate(np, *[np.array([[v] for v in c], np.float32) for c in cols])
    actual = foldxp.tolist(OPS[op].evaluate(foldxp, *[foldxp.array([[v] for v in c], foldxp.FLOAT32) for c in cols]))
    want = np.asarray(expected, np.float32).ravel()
    got = np.array([row[0] for row in actual], np.float32)
    numbers = ~np.isnan(want)  # a NaN is a NaN, whatever its sign and payload
    assert np.array_equal(want, got, equal_nan=True) and np.array_equal(np.signbit(want)[numbers],
                                                                         np.signbit(got)[numbers]), (cols, want, got)


@given(bits=st.integers(0, 2**32 - 1))
@settings(max_examples=500, deadline=None)
def test_foldxp_rounds_fp24_and_fp16_as_the_interpreter_does(bits):
    x = np.array([bits], np.uint32).view(np.float32)
    with np.errstate(all="ignore"):
        for pure, vectorised in ((foldxp.round_fp24, precision.round_fp24), (foldxp.round_fp16, precision.round_fp16)):
            want = float(vectorised(x)[0])
            got = pure(float(x[0]))
            assert (math.isnan(want) and math.isnan(got)) or (want == got and math.copysign(1, want) == math.copysign(1, got))
