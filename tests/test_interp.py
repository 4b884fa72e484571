"""The interpreter on hand-built IR: control flow per lane, derivatives, limits, every ALU op."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError
from smcheck.backends.interp import LIMIT_EXECUTED, LIMIT_LOOP, Limits, run
from smcheck.ir.ops import OPS, expected_src_widths, result_width
from smcheck.backends.precision import round_fp16, round_fp24, ulp
from smcheck.backends.sampler import Texture

F32 = np.float32


class B:
    """A tiny IR builder: each method appends one instruction and returns its result Value."""

    def __init__(self):
        self.items: list = []
        self.stack: list = []

    def op(self, opname, *args, width=None, **attrs):
        srcs = tuple(a if isinstance(a, ir.Src) else (ir.const(a) if isinstance(a, (int, float))
                                                        else ir.Src(a)) for a in args)
        sat = attrs.pop("sat", False)
        partial = attrs.pop("partial", False)
        if width is None and OPS[opname].result not in ("none", "given"):
            width = result_width(opname, [s.width for s in srcs], attrs)
        value = ir.Value(width) if width else None
        self.items.append(ir.Inst(opname, srcs, value, sat=sat, partial=partial, attrs=attrs))
        return value

    def input(self, name, width=1):
        return self.op("input", width=width, name=name)

    def out(self, value, target="color0"):
        self.op("output", value, target=target)

    def load(self, local):
        return self.op("load", width=local.width, local=local)

    def store(self, local, value, **attrs):
        self.op("store", value, local=local, **attrs)

    def block(self, fn):
        saved, self.items = self.items, []
        fn()
        block, self.items = ir.Block(self.items), saved
        return block

    def if_(self, cond, then, otherwise=None):
        self.items.append(ir.If(ir.Src(cond), self.block(then),
                                self.block(otherwise) if otherwise else ir.Block()))

    def loop(self, body, continuing=None):
        self.items.append(ir.Loop(self.block(body), self.block(continuing) if continuing
                                  else ir.Block()))

    def emit(self, item):
        self.items.append(item)

    def program(self, profile=None, **outputs):
        return ir.Program(ir.Block(self.items), outputs=outputs or {"color0": 1}, profile=profile)


def lanes(*vals):
    return np.array([vals], F32)


def x_of(res, target="color0"):
    return res.colors[target][0]


# ---------------------------------------------------------------- control flow
def counting_loop():
    """i = 0; loop { if (i >= n) break; i += 1 }  ->  i."""
    b = B()
    n = b.input("n")
    i = ir.Local("i", 1)
    b.store(i, 0.0)

    def body():
        cur = b.load(i)
        b.if_(b.op("sge", cur, n), lambda: b.emit(ir.Break()))
        b.store(i, b.op("add", cur, 1.0))
    b.loop(body)
    b.out(b.load(i))
    return b.program()


def test_loop_breaks_per_lane():
    n = lanes(0, 3, 1, 7, 2, 2, 5, 0)
    res = run(counting_loop(), {"n": n}, {}, {}, quad_layout=False)
    np.testing.assert_array_equal(x_of(res), n[0])
    # every extra trip costs the same: executed count is affine in n
    slope = np.diff(res.executed[np.argsort(n[0])]) / np.maximum(np.diff(np.sort(n[0])), 1)
    assert len(set(slope[np.diff(np.sort(n[0])) > 0])) == 1


def test_loop_with_quads_tiles_and_compaction_matches_per_lane_answer():
    rng = np.random.default_rng(3)
    n = rng.integers(0, 40, size=(1, 4 * 300)).astype(F32)
    whole = run(counting_loop(), {"n": n}, {}, {})
    tiled = run(counting_loop(), {"n": n}, {}, {}, tile_lanes=64)
    np.testing.assert_array_equal(x_of(whole), n[0])
    np.testing.assert_array_equal(x_of(tiled), n[0])
    np.testing.assert_array_equal(whole.executed, tiled.executed)


def test_continue_skips_to_the_continuing_block():
    """acc = sum of i < 8 except i == skip (for loop with continue)."""
    b = B()
    skip = b.input("skip")
    i, acc = ir.Local("i", 1), ir.Local("acc", 1)
    b.store(i, 0.0)
    b.store(acc, 0.0)

    def body():
        cur = b.load(i)
        b.if_(b.op("sge", cur, 8.0), lambda: b.emit(ir.Break()))
        b.if_(b.op("seq", cur, skip), lambda: b.emit(ir.Continue()))
        b.store(acc, b.op("add", b.load(acc), cur))
    b.loop(body, lambda: b.store(i, b.op("add", b.load(i), 1.0)))
    b.out(b.load(acc))
    skips = lanes(0, 3, 7, 9)
    res = run(b.program(), {"skip": skips}, {}, {})
    np.testing.assert_array_equal(x_of(res), [28 - 0, 28 - 3, 28 - 7, 28])


def test_nested_ifs_classify_each_lane():
    b = B()
    x = b.input("x")
    r = ir.Local("r", 1)

    def pos():
        b.if_(b.op("slt", x, 10.0), lambda: b.store(r, 1.0), lambda: b.store(r, 2.0))

    def neg():
        b.if_(b.op("slt", x, -10.0), lambda: b.store(r, -2.0), lambda: b.store(r, -1.0))
    b.if_(b.op("sge", x, 0.0), pos, neg)
    b.out(b.load(r))
    xs = lanes(5, 50, -5, -50, 0, 10, -10, -11)
    res = run(b.program(), {"x": xs}, {}, {})
    np.testing.assert_array_equal(x_of(res), [1, 2, -1, -2, 1, 2, -1, -2])


def test_texkill_discards_and_return_keeps_earlier_writes():
    b = B()
    x = b.input("x")
    b.op("texkill", x)  # kills x < 0
    b.out(b.op("mov", 1.0))
    b.if_(b.op("slt", x, 5.0), lambda: b.emit(ir.Return()))
    b.out(b.op("mov", 2.0))
    res = run(b.program(), {"x": lanes(-1, 1, 6, -0.5)}, {}, {})
    np.testing.assert_array_equal(res.discarded, [True, False, False, True])
    np.testing.assert_array_equal(x_of(res)[1:3], [1, 2])


def test_return_inside_a_loop_leaves_the_shader():
    b = B()
    n = b.input("n")
    i = ir.Local("i", 1)
    b.store(i, 0.0)

    def body():
        cur = b.op("add", b.load(i), 1.0)
        b.store(i, cur)
        b.out(cur, "color1")  # written before the return: stands
        b.if_(b.op("sge", cur, n), lambda: b.emit(ir.Return()))
    b.loop(body)
    b.out(b.op("mov", -1.0))  # never reached
    prog = b.program(color0=1, color1=1)
    res = run(prog, {"n": lanes(1, 2, 3, 4)}, {}, {})
    np.testing.assert_array_equal(x_of(res), 0)  # the write after the loop never happened
    np.testing.assert_array_equal(x_of(res, "color1"), [1, 2, 3, 4])
    assert not res.limit_hit.any()


# ---------------------------------------------------------------- derivatives and helper lanes
def quad_grid(width, height):
    """Window x, y (pixel centres) of a width x height image in 2x2-quad lane order."""
    qx, qy = np.meshgrid(np.arange(width // 2), np.arange(height // 2))
    qx, qy = qx.ravel(), qy.ravel()
    x = (2 * qx[:, None] + np.array([0, 1, 0, 1])).ravel() + 0.5
    y = (2 * qy[:, None] + np.array([0, 0, 1, 1])).ravel() + 0.5
    return x.astype(F32), y.astype(F32)


def derivative_program(inside_branch=False):
    b = B()
    v = b.input("v")
    d = ir.Local("d", 2)

    def emit():
        b.store(d, b.op("vec", b.op("dsx", v), b.op("dsy", v)))
    if inside_branch:
        b.if_(b.op("slt", b.input("sel"), 0.5), emit)
    else:
        emit()
    b.out(b.load(d))
    return b.program(color0=2)


def test_derivatives_of_a_linear_input_are_its_slopes():
    x, y = quad_grid(8, 6)
    res = run(derivative_program(), {"v": 3 * x - 5 * y + 7}, {}, {})
    np.testing.assert_allclose(res.colors["color0"][0], 3)
    np.testing.assert_allclose(res.colors["color0"][1], -5)


def test_coarse_derivatives_are_one_per_quad():
    x, y = quad_grid(4, 4)
    res = run(derivative_program(), {"v": x * y}, {}, {}, derivatives="coarse")
    y0 = np.repeat(y[::4], 4)
    x0 = np.repeat(x[::4], 4)
    np.testing.assert_allclose(res.colors["color0"][0], y0)  # (x0+1) y0 - x0 y0
    np.testing.assert_allclose(res.colors["color0"][1], x0)


def test_derivatives_are_fine_by_default_like_llvmpipe():
    x, y = quad_grid(4, 4)
    res = run(derivative_program(), {"v": x * y}, {}, {})
    # d(xy)/dx along the lane's own row is its own y; d/dy along its own column is its own x
    np.testing.assert_allclose(res.colors["color0"][0], y)
    np.testing.assert_allclose(res.colors["color0"][1], x)


def test_derivatives_in_divergent_branch_use_passenger_lanes():
    x, y = quad_grid(4, 4)
    sel = np.ones_like(x)
    sel[::4] = 0  # only the first lane of each quad takes the branch
    res = run(derivative_program(True), {"v": 2 * x + 9 * y, "sel": sel}, {}, {})
    np.testing.assert_allclose(res.colors["color0"][0][::4], 2)
    np.testing.assert_allclose(res.colors["color0"][1][::4], 9)
    np.testing.assert_array_equal(res.colors["color0"][:, 1::4], 0)  # not taken: untouched


def test_helper_lanes_feed_derivatives_but_write_nothing():
    x, y = quad_grid(4, 2)
    covered = np.array([True, False, False, False] * 2)
    res = run(derivative_program(), {"v": 4 * x + y}, {}, {}, covered=covered)
    np.testing.assert_allclose(res.colors["color0"][:, covered], [[4, 4], [1, 1]])
    np.testing.assert_array_equal(res.colors["color0"][:, ~covered], 0)
    assert (res.executed[~covered] == 0).all() and (res.executed[covered] > 0).all()


def test_implicit_texture_lod_follows_the_uv_derivatives():
    levels = [np.full((s, s, 4), float(k), F32) for k, s in enumerate((64, 32, 16, 8, 4, 2, 1))]
    tex = Texture(levels)
    b = B()
    uv = b.input("uv", 2)
    b.out(b.op("texld", uv, sampler="t", dim="2d"))
    x, y = quad_grid(8, 8)
    for texels_per_pixel, lod in ((1, 0), (4, 2), (8, 3)):
        s = texels_per_pixel / 64
        res = run(b.program(color0=4), {"uv": np.stack([x * s, y * s])}, {}, {"t": tex})
        np.testing.assert_allclose(res.colors["color0"][0], lod, atol=1e-5)
        assert (res.texture_reads == 1).all()


# ---------------------------------------------------------------- limits
def endless_loop_program(profile):
    b = B()
    i = ir.Local("i", 1)
    b.store(i, 0.0)
    b.loop(lambda: b.store(i, b.op("add", b.load(i), 1.0)))
    b.out(b.load(i))
    return b.program(profile=profile)


def test_ps30_loop_stops_after_255_iterations_and_reports_it():
    res = run(endless_loop_program("ps_3_0"), {}, {}, {}, lanes=8)
    np.testing.assert_array_equal(x_of(res), 255)
    assert (res.limit_hit & LIMIT_LOOP).all()


def test_guard_limits_stop_an_endless_loop_for_every_profile():
    res = run(endless_loop_program("ps_2_0"), {}, {}, {}, lanes=4)
    assert (res.limit_hit != 0).all()


def test_executed_instruction_limit_stops_lanes():
    res = run(endless_loop_program(None), {}, {}, {}, lanes=4, limits=Limits(1000, 300))
    assert (res.limit_hit & LIMIT_EXECUTED).all()
    assert (res.executed > 300).all() and (res.executed < 320).all()


# ---------------------------------------------------------------- modifiers, precision, plumbing
def test_sat_and_partial_precision_rounding():
    b = B()
    x = b.input("x")
    b.out(b.op("mul", x, 3.0, sat=True), "color0")
    b.out(b.op("mul", x, 1.0 + 2.0**-12, partial=True), "color1")
    xs = lanes(-1, 0.2, 0.5, 1.0 / 3)
    res = run(b.program(color0=1, color1=1), {"x": xs}, {}, {})
    np.testing.assert_allclose(x_of(res), [0, 0.6, 1, 1], rtol=1e-6)
    np.testing.assert_array_equal(x_of(res, "color1"), round_fp16(xs[0] * F32(1 + 2.0**-12)))
    full = run(b.program(color0=1, color1=1), {"x": xs}, {}, {}, honour_partial=False)
    assert not np.array_equal(x_of(full, "color1"), x_of(res, "color1"))


def test_fp24_mode_rounds_every_result():
    b = B()
    x = b.input("x")
    b.out(b.op("mul", x, 1.0 + 2.0**-20))
    xs = lanes(1, 1.5, 3, 7)
    res = run(b.program(), {"x": xs}, {}, {}, precision="fp24")
    np.testing.assert_array_equal(x_of(res), round_fp24(xs[0]))  # the tiny factor is lost
    res64 = run(b.program(), {"x": xs}, {}, {}, precision="fp64")
    assert res64.colors["color0"].dtype == np.float64
    np.testing.assert_array_equal(x_of(res64), xs[0].astype(np.float64) * (1 + 2.0**-20))


def test_masked_store_array_local_and_dynamic_uniform_index():
    b = B()
    k = b.input("k")
    v = ir.Local("v", 3)
    arr = ir.Local("arr", 1, array=4)
    b.store(v, ir.const(1.0, 2.0, 3.0))
    b.store(v, 9.0, mask=(1,))
    b.op("store", ir.const(5.0), ir.Src(k), local=arr)
    u = b.op("uniform", k, width=2, name="pal", register=0)
    b.out(b.op("vec", b.load(v), b.op("load", ir.Src(k), width=1, local=arr), u))
    pal = np.array([[0, 1], [10, 11], [20, 21], [30, 31]], F32)
    res = run(b.program(color0=6), {"k": lanes(0, 1, 2, 3)}, {"pal": pal}, {})
    out = res.colors["color0"]
    np.testing.assert_array_equal(out[:3], [[1] * 4, [9] * 4, [3] * 4])
    np.testing.assert_array_equal(out[3], 5)
    np.testing.assert_array_equal(out[4:], pal.T)


def test_missing_bindings_are_diagnosed():
    b = B()
    b.out(b.op("texld", b.op("mov", ir.const(0.5, 0.5)), sampler="nope", dim="2d"))
    with pytest.raises(SmcheckError, match="sampler 'nope'"):
        run(b.program(color0=4), {}, {}, {}, lanes=4)


# ---------------------------------------------------------------- every ALU op vs float64
DOMAINS = {  # per op: (low, high) of the sources, avoiding poles the op table defines specially
    "rcp": (0.25, 8.0), "rsq": (0.25, 8.0), "log": (0.25, 8.0), "pow": (0.25, 4.0),
    "exp": (-8.0, 8.0), "sincos": (-3.14, 3.14), "nrm": (0.5, 2.0),
}
ALU_OPS = sorted(name for name, op in OPS.items()
                 if op.budget == "alu" and op.evaluate is not None)


def alu_program(name):
    widths = expected_src_widths(name, OPS[name].arity) or (4,) * OPS[name].arity
    b = B()
    srcs = [b.input(f"s{k}", w or 4) for k, w in enumerate(widths)]
    result = b.op(name, *srcs)
    b.out(result)
    return b.program(color0=result.width), widths


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(ALU_OPS), st.sampled_from(["fp32", "fp24"]), st.integers(0, 2**31))
def test_every_alu_op_within_the_precision_bound(name, mode, seed):
    prog, widths = alu_program(name)
    lo, hi = DOMAINS.get(name, (-4.0, 4.0))
    rng = np.random.default_rng(seed)
    inputs = {f"s{k}": round_fp24(rng.uniform(lo, hi, (w or 4, 16)).astype(F32))
              for k, w in enumerate(widths)}
    got = run(prog, inputs, {}, {}, precision=mode).colors["color0"].astype(np.float64)
    want = OPS[name].evaluate(np, *(a.astype(np.float64) for a in inputs.values()))
    want = np.broadcast_to(want, got.shape)
    scale = np.maximum(np.abs(want), max(np.abs(a).max() for a in inputs.values()) ** 2 * 4)
    bound = 8 * ulp(scale, "fp32") + (0.5 * ulp(np.abs(want), "fp24") if mode == "fp24" else 0)
    assert np.all(np.abs(got - want) <= bound), name


# ---------------------------------------------------------------- work savings and backends
def test_switching_work_savings_off_changes_nothing_but_time():
    from smcheck.backends.interp import Skip

    rng = np.random.default_rng(5)
    n = rng.integers(0, 30, size=(1, 4 * 64)).astype(F32)
    covered = rng.random(n.shape[1]) < 0.7
    base = run(counting_loop(), {"n": n}, {}, {}, covered=covered)
    for skip in (Skip(uncovered=False), Skip(compact=False), Skip(early_exit=False)):
        other = run(counting_loop(), {"n": n}, {}, {}, covered=covered, skip=skip)
        np.testing.assert_array_equal(x_of(other), x_of(base))
        np.testing.assert_array_equal(other.executed, base.executed)


def test_unknown_backend_is_a_located_error():
    with pytest.raises(SmcheckError, match="backend"):
        run(counting_loop(), {"n": lanes(1, 2, 3, 4)}, {}, {}, backend="cuda")


def test_numba_backend_falls_back_to_numpy_and_says_why():
    res = run(counting_loop(), {"n": lanes(1, 2, 3, 4)}, {}, {}, backend="numba", precision="fp24")
    assert res.backend == "numpy" and res.fallback_reason
    np.testing.assert_array_equal(x_of(res), [1, 2, 3, 4])


def backend_probe_program():
    """One program that touches what the compiled backend generates: derivatives and an implicit
    LOD at the top, per-lane loops with break / continue / return / texkill, a dynamic uniform
    index, explicit-LOD and nearest fetches, transcendentals, _sat, two outputs and depth."""
    b = B()
    uv, n = b.input("uv", 2), b.input("n")
    ddx = b.op("dsx", uv)
    lit = b.op("texld", uv, width=4, sampler="mips", dim="2d")
    acc, i = ir.Local("acc", 4), ir.Local("i", 1)
    b.store(acc, lit)
    b.store(i, 0.0)

    def body():
        cur = b.load(i)
        b.if_(b.op("sge", cur, n), lambda: b.emit(ir.Break()))
        b.store(i, b.op("add", cur, 1.0))
        b.if_(b.op("slt", b.op("frc", b.op("mul", cur, 0.5)), 0.25), lambda: b.emit(ir.Continue()))
        shifted = b.op("mad", uv, b.op("add", cur, 1.0), ir.Src(ddx, (0, 0)))
        t = b.op("texldl", shifted, b.op("mul", cur, 0.3), width=4, sampler="mips", dim="2d")
        b.store(acc, b.op("add", b.load(acc), t))
        b.if_(b.op("slt", t, -1.0), lambda: b.emit(ir.Return()))  # never: t >= 0
    b.loop(body)
    k = b.op("uniform", b.op("mul", n, 0.5), width=2, name="table", register=1)
    near = b.op("texld", b.op("mul", uv, 3.0), width=4, sampler="tiles", dim="2d")
    b.op("texkill", b.op("add", ir.Src(near, (0, 1, 2)), -0.9))
    wave = b.op("vec", b.op("log", b.op("add", n, 0.5)), b.op("pow", b.op("add", n, 0.5), 0.37),
                b.op("sincos", ir.Src(uv, (0,))), width=4)
    b.out(b.op("add", b.load(acc), wave, sat=True))
    b.out(b.op("mad", k, b.op("exp", ir.Src(uv, (1, 1))), ir.Src(b.load(i), (0, 0))), "color1")
    b.out(b.op("rcp", b.op("add", n, 3.0)), "depth")
    return b.program("ps_3_0", color0=4, color1=2, depth=1)


def probe_inputs(size=16):
    x, y = quad_grid(size, size)
    uv = np.stack([x / size, y / size]).astype(F32)
    n = (np.floor(x * 7 + y * 3) % 13)[None].astype(F32)
    rng = np.random.default_rng(11)
    mips = [rng.integers(0, 256, (s, s, 4), dtype=np.uint8) for s in (16, 8, 4, 2, 1)]
    tiles = rng.integers(0, 256, (4, 4, 4), dtype=np.uint8)
    textures = {"mips": Texture(mips, lod_model="llvmpipe"),
                "tiles": Texture([tiles], filter="nearest", wrap="mirror")}
    uniforms = {"table": np.arange(40, dtype=F32).reshape(10, 4) / 7}
    covered = rng.random(x.size) < 0.8
    return {"uv": uv, "n": n}, uniforms, textures, covered


@pytest.mark.parametrize("limits", [None, Limits(5, 1 << 20), Limits(255, 60)],
                         ids=["ps_3_0", "loop-limit", "executed-limit"])
def test_numba_backend_matches_numpy_bit_for_bit(limits):
    pytest.importorskip("numba", reason="the numba backend is optional: pip install 'smcheck[fast]'")
    inputs, uniforms, textures, covered = probe_inputs()
    program = backend_probe_program()
    with np.errstate(all="ignore"):
        want = run(program, inputs, uniforms, textures, covered=covered, limits=limits)
        got = run(program, inputs, uniforms, textures, covered=covered, limits=limits,
                  backend="numba")
    assert got.backend == "numba", got.fallback_reason
    for target in want.colors:
        np.testing.assert_array_equal(got.colors[target], want.colors[target])
    for field in ("depth", "discarded", "executed", "texture_reads", "limit_hit"):
        np.testing.assert_array_equal(getattr(got, field), getattr(want, field), err_msg=field)
    assert want.discarded.any() and not want.discarded.all()  # the probe really kills some lanes
    if limits is not None:
        assert want.limit_hit.any()


def test_numba_backend_matches_numpy_on_non_finite_coordinates():
    """nan / ±inf coordinates read the sampler's defined texel on both backends (not nan)."""
    pytest.importorskip("numba", reason="the numba backend is optional: pip install 'smcheck[fast]'")
    inputs, uniforms, textures, covered = probe_inputs()
    uv = inputs["uv"].copy()
    uv[0, 8::37], uv[1, 20::41], uv[0, 30::53] = np.nan, np.inf, -np.inf
    b = B()
    coord = b.input("uv", 2)
    b.out(b.op("texldl", coord, 0.7, width=4, sampler="mips", dim="2d"))
    b.out(b.op("texld", b.op("mul", coord, 3.0), width=4, sampler="tiles", dim="2d"), "color1")
    program = b.program("ps_3_0", color0=4, color1=4)
    with np.errstate(all="ignore"):
        want = run(program, {"uv": uv}, {}, textures, covered=covered)
        got = run(program, {"uv": uv}, {}, textures, covered=covered, backend="numba")
    assert got.backend == "numba", got.fallback_reason
    for target in want.colors:
        assert np.isfinite(want.colors[target]).all()
        np.testing.assert_array_equal(got.colors[target], want.colors[target])
