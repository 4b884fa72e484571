"""Rounding functions of the precision modes, against an independent float64 reference."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from smcheck.backends.precision import (
    FP24_MAX,
    FP24_MIN_NORMAL,
    precision_mode,
    round_fp16,
    round_fp24,
    round_fp32,
    round_mantissa,
    ulp,
)

float32s = st.floats(width=32, allow_nan=True, allow_infinity=True, allow_subnormal=True)
finite32 = st.floats(width=32, allow_nan=False, allow_infinity=False)


def reference_fp24(x: float) -> float:
    """frexp / rint in float64: an implementation that shares nothing with the bit trick."""
    if np.isnan(x) or np.isinf(x):
        return x
    m, e = np.frexp(x)  # x = m * 2**e, 0.5 <= |m| < 1
    r = float(np.ldexp(np.rint(m * 2.0**17), e - 17))  # rint = round half to even
    if abs(r) < FP24_MIN_NORMAL:
        return float(np.copysign(0.0, x))
    if abs(r) > FP24_MAX:
        return float(np.copysign(FP24_MAX, x))
    return r


def same(a, b) -> bool:
    return bool(np.array_equal(np.asarray(a), np.asarray(b), equal_nan=True)) and np.all(
        np.signbit(a) == np.signbit(b)
    )


@given(finite32)
def test_fp24_matches_independent_reference(x):
    assert float(round_fp24(np.float32(x))) == reference_fp24(float(np.float32(x)))


@given(float32s)
def test_fp24_is_idempotent(x):
    once = round_fp24(np.float32(x))
    assert same(round_fp24(once), once)


@given(finite32, finite32)
def test_fp24_is_monotonic(x, y):
    lo, hi = sorted((np.float32(x), np.float32(y)))
    assert round_fp24(lo) <= round_fp24(hi)


@given(st.floats(min_value=FP24_MIN_NORMAL, max_value=2.0**63, width=32), st.booleans())
def test_fp24_error_within_half_ulp(x, negative):
    x = -np.float32(x) if negative else np.float32(x)
    err = abs(float(round_fp24(x)) - float(x))
    assert err <= 0.5 * float(ulp(x, "fp24"))


@given(st.integers(-62, 63), st.integers(0, 2**16 - 1), st.booleans())
def test_fp24_representable_values_are_exact(exponent, mantissa, negative):
    v = (1.0 + mantissa / 2.0**16) * 2.0**exponent * (-1 if negative else 1)
    assert float(round_fp24(np.float32(v))) == v
    assert float(round_fp24(np.float64(v))) == v


def test_fp24_ties_round_to_even():
    step = 2.0**-16
    assert float(round_fp24(np.float32(1 + step / 2))) == 1.0  # tie, 1.0 is even
    assert float(round_fp24(np.float32(1 + 3 * step / 2))) == 1 + 2 * step  # tie, rounds up
    assert float(round_fp24(np.float32(2 - step / 4))) == 2.0  # carry into the exponent


def test_fp24_special_values():
    x = np.array([0.0, -0.0, np.inf, -np.inf, np.nan, 1e-40, -1e-40, 1e-20, -1e-19, 3e38],
                 dtype=np.float32)
    r = round_fp24(x)
    assert r.dtype == np.float32
    assert same(r[:4], x[:4])
    assert np.isnan(r[4])
    assert same(r[5:9], np.array([0.0, -0.0, 0.0, -0.0], np.float32))  # denormal / tiny: flush
    assert r[9] == np.float32(FP24_MAX)  # finite overflow saturates


def test_nan_payload_in_dropped_bits_stays_nan():
    nan_low = np.array([0x7F800001], np.uint32).view(np.float32)
    assert np.isnan(round_mantissa(nan_low, 16))[0]


@given(float32s)
def test_fp16_matches_ieee_half(x):
    with np.errstate(over="ignore"):
        expected = np.float32(np.float16(np.float32(x)))
    assert same(round_fp16(np.float32(x)), expected)


@given(float32s)
def test_fp16_is_idempotent_and_fp32_is_identity(x):
    once = round_fp16(np.float32(x))
    assert same(round_fp16(once), once)
    assert same(round_fp32(np.float32(x)), np.float32(x))


@given(st.floats(allow_nan=False, allow_infinity=False, width=64))
@settings(max_examples=50)
def test_fp32_on_float64_rounds_to_float32(x):
    with np.errstate(over="ignore"):
        expected = float(np.float32(x))
    assert float(round_fp32(np.float64(x))) == expected


def test_rounding_is_vectorised_and_keeps_shape_and_dtype():
    x = np.linspace(-3, 3, 12, dtype=np.float64).reshape(3, 4)
    for fn in (round_fp16, round_fp24, round_fp32):
        r = fn(x)
        assert r.shape == x.shape and r.dtype == np.float64


def test_precision_modes():
    assert precision_mode("fp64").dtype is np.float64
    assert precision_mode("fp64").partial is None
    assert precision_mode("fp32").full is None
    assert precision_mode("fp32").partial is round_fp16
    assert precision_mode("fp32", honour_partial=False).partial is None
    assert precision_mode("fp24").full is round_fp24
    with pytest.raises(ValueError):
        precision_mode("fp8")
