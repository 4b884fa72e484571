"""The op table: D3D9 meanings, identical under numpy and the pure-Python folding namespace."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from smcheck.ir import foldxp
from smcheck.ir.ops import OPS, expected_src_widths, result_width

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
    assert OPS["rcp"].per_component and not OPS["dp3"].per_component
    assert not OPS["store"].pure and not OPS["texkill"].pure and OPS["texld"].pure
    assert {op.budget for op in OPS.values()} <= {"alu", "tex", "flow", "none"}
