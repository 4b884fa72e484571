"""The numba backend op by op: every op with an ``evaluate`` against the numpy backend, bit for bit.

``interp_numba.py`` spells out each ALU op's meaning a second time (``ALU_TEMPLATES``), for speed.
These tests keep that spelling equal to ``ops.OPS[op].evaluate`` as the numpy backend runs it:

* the template table covers exactly the ops that have an ``evaluate``, so a new op cannot be
  missing from the compiled backend without a failing test;
* every such op runs on 256 lanes per case — 0, -0, ±inf, NaN-making pairs, denormals, huge and
  tiny magnitudes, equal and opposite operands — for each source shape, with and without
  ``_sat``, with neg / abs modifiers, swizzles and constant sources (+0 and -0 both), and the
  two backends must agree bit for bit (any NaN matches any NaN; the sign of zero counts).

The cases go into a few programs of ``CASES_PER_PROGRAM`` (one ``If`` per case, chosen by a
per-lane case number), so numba compiles 7 kernels, not one per case (about 20 s in all here).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pytest

from irbuild import op_shapes

from smcheck.backends import interp
from smcheck.backends import interp_numba
from smcheck.ir import nodes as ir
from smcheck.ir.verify import verify_program
from smcheck.ir.ops import OPS, result_width
from smcheck.backends.precision import precision_mode

EVALUATED_OPS = sorted(op for op, d in OPS.items() if d.evaluate is not None)
LANES_PER_CASE = 256
DENORMALS = (1e-40, -1e-40, 1.4e-45, -2.5e-42, 1.1754942e-38)
SPECIALS = (0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0, 3.0, -2.5, float("inf"), float("-inf"), float("nan"),
            1e-30, -1e-30, 1e30, -1e30, 3.4028235e38, -3.4028235e38, 1e-6, 100.0, np.pi, -np.pi) + DENORMALS
# constant sources; both signs of zero in one program (the generator names each constant once)
CONSTANTS = ((-0.0, float("inf"), 1e-40, float("nan")), (0.0, float("-inf"), -3.5, 1e30))


def test_generator_covers_every_op_with_an_evaluate():
    templates = interp_numba.generated_ops()
    assert templates == set(EVALUATED_OPS), {"missing": set(EVALUATED_OPS) - templates,
                                             "not evaluated ops": templates - set(EVALUATED_OPS)}


def test_an_op_without_a_template_falls_back_to_numpy(monkeypatch):
    monkeypatch.delitem(interp_numba.ALU_TEMPLATES, "frc")
    program, cases = case_program([Case("frc", (1,), False, "plain")])
    reason = interp_numba.unsupported(program, precision_mode("fp32", True), {}, 1)
    assert reason is not None and "frc" in reason


# ================================================================ cases
@dataclass(frozen=True)
class Case:
    op: str
    widths: tuple[int, ...]
    sat: bool
    modifier: str  # plain | negated | swizzled_abs | const0 | const1


MODIFIERS = ("plain", "negated", "swizzled_abs", "const0", "const1")


def all_cases() -> list[Case]:
    """Per op: every source shape, and on the first shape _sat and the source modifiers (the
    swizzled ones with _sat too).  Modifiers and _sat are applied by code shared by all ops, so
    crossing them with every shape would add compile time, not coverage."""
    cases = []
    for op in EVALUATED_OPS:
        first = op_shapes(op)[0]
        cases += [Case(op, widths, False, "plain") for widths in op_shapes(op)]
        cases += [Case(op, first, False, m) for m in MODIFIERS[1:]]
        if OPS[op].can_saturate:
            cases += [Case(op, first, True, "plain"), Case(op, first, True, "swizzled_abs")]
    return cases


def case_src(value: ir.Value, index: int, n_srcs: int, width: int, case: Case) -> ir.Src:
    """Source ``index`` of the case's instruction: ``width`` components of a vec4 input."""
    comps = tuple(range(width))
    if case.modifier == "negated":
        return ir.Src(value, comps, neg=True)
    if case.modifier == "swizzled_abs":  # -|x.wzyx| on the first source, |x.yzwx| on the second
        if index == 0:
            return ir.Src(value, tuple(reversed(range(4)))[:width], neg=True, abs=True)
        if index == 1:
            return ir.Src(value, tuple((c + 1) % 4 for c in comps), abs=True)
    if case.modifier.startswith("const") and index == n_srcs - 1 and n_srcs > 1:
        k = int(case.modifier[-1])
        return ir.Src(ir.Const(CONSTANTS[k][:width]), neg=bool(k))
    return ir.Src(value, comps)


def case_program(cases: list[Case]) -> tuple[ir.Program, list[Case]]:
    """One program for all ``cases``: lane i runs case i // LANES_PER_CASE inside its own If (on a
    per-lane case number) and stores the result in a local that the program outputs."""
    inputs = {name: ir.Value(4) for name in "abc"}
    case_number, result = ir.Value(1), ir.Local("result", 4)
    items: list = [ir.Inst("input", (), v, attrs={"name": n}) for n, v in inputs.items()]
    items.append(ir.Inst("input", (), case_number, attrs={"name": "case"}))
    for k, case in enumerate(cases):
        chosen = ir.Value(1)
        srcs = tuple(case_src(inputs[n], i, len(case.widths), w, case)
                     for i, (n, w) in enumerate(zip("abc", case.widths)))
        value = ir.Value(result_width(case.op, case.widths))
        body = [ir.Inst(case.op, srcs, value, sat=case.sat),
                ir.Inst("store", (ir.Src(value),), attrs={"local": result, "mask": tuple(range(value.width))})]
        items += [ir.Inst("seq", (ir.Src(case_number), ir.const(k)), chosen), ir.If(ir.Src(chosen), ir.Block(body))]
    out = ir.Value(4)
    items.append(ir.Inst("load", (), out, attrs={"local": result}))
    items.append(ir.Inst("output", (ir.Src(out),), attrs={"target": "color0"}))
    program = ir.Program(ir.Block(items), inputs={**{n: ir.InputInfo(n, 4) for n in inputs},
                                                  "case": ir.InputInfo("case", 1)},
                         outputs={"color0": 4}, locals=[result], file="<numba ops>", profile="ps_3_0")
    verify_program(program, after="test")
    return program, cases


def operand_values(n: int, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """(4, n) float32 per source: ordinary values, wide magnitudes, the special values, and lanes
    where b equals a or -a (ties for min / max / compares, x - x, ±0 pairs)."""
    shape = (4, n)
    out = {}
    for name in "abc":
        values = rng.uniform(-4, 4, shape)
        wide = rng.random(shape) < 0.25
        values[wide] = (rng.choice([-1, 1], shape) * 10.0 ** rng.uniform(-40, 38, shape))[wide]
        whole = rng.random(shape) < 0.1  # integers and halves: frc, floor and compare edges
        values[whole] = (np.round(rng.uniform(-8, 8, shape) * 2) / 2)[whole]
        special = rng.random(shape) < 0.3
        values[special] = rng.choice(SPECIALS, shape)[special]
        out[name] = values
    lane = np.arange(n) % LANES_PER_CASE
    same, opposite = lane % 10 == 3, lane % 10 == 7
    out["b"][:, same], out["b"][:, opposite] = out["a"][:, same], -out["a"][:, opposite]
    # products that are all -0 (a dot product of them is +0 in numpy's sum)
    out["a"][:, lane % 10 == 5], out["b"][:, lane % 10 == 5] = 0.0, -1.0
    out["a"][:, lane % 10 == 9], out["b"][:, lane % 10 == 9] = -0.0, 2.0
    # the first lanes of each case make NaN in sums and products (inf - inf, 0 * inf)
    for k, row in enumerate([(np.inf, 0.0, np.inf, -np.inf), (0.0, np.inf, -np.inf, np.inf),
                             (1.0, 1.0, -np.inf, np.inf)]):
        out["abc"[k]][:, lane < 4] = np.array(row)[lane[lane < 4]]
    return {name: v.astype(np.float32) for name, v in out.items()}


def disagreeing_lanes(want: np.ndarray, got: np.ndarray) -> np.ndarray:
    """Lanes where the results differ in any component: bits, except that all NaNs are equal."""
    same = (want.view(np.uint32) == got.view(np.uint32)) | (np.isnan(want) & np.isnan(got))
    return ~same.all(axis=0)


def describe(case: Case, lanes: np.ndarray, inputs, want, got) -> str:
    rows = [f"  lane {i}: a {inputs['a'][:, i].tolist()} b {inputs['b'][:, i].tolist()} "
            f"c {inputs['c'][:, i].tolist()} -> numpy {want[:, i].tolist()} numba {got[:, i].tolist()}"
            for i in lanes[:4]]
    return (f"{case.op}{'_sat' if case.sat else ''} {case.widths} {case.modifier}: "
            f"{lanes.size} of {LANES_PER_CASE} lanes differ\n" + "\n".join(rows))


# ================================================================ the parity test
CASES = all_cases()
CASES_PER_PROGRAM = 32  # numba compile time grows faster than linearly with program size
BATCHES = [CASES[k:k + CASES_PER_PROGRAM] for k in range(0, len(CASES), CASES_PER_PROGRAM)]


@pytest.mark.parametrize("batch", range(len(BATCHES)))
def test_each_op_matches_numpy_bit_for_bit(batch):
    pytest.importorskip("numba", reason="the numba backend is optional: pip install 'smcheck[fast]'")
    program, cases = case_program(BATCHES[batch])
    n = len(cases) * LANES_PER_CASE
    inputs = operand_values(n, np.random.default_rng(batch))
    inputs["case"] = (np.arange(n) // LANES_PER_CASE).astype(np.float32)
    with np.errstate(all="ignore"):
        want = interp.run(program, inputs, {}, {}, quad_layout=False, backend="numpy")
        got = interp.run(program, inputs, {}, {}, quad_layout=False, backend="numba")
    assert got.backend == "numba", got.fallback_reason
    # every lane ran exactly one case: a seq and an If per case, and its case's instruction
    counted = np.repeat([OPS[case.op].budget != "none" for case in cases], LANES_PER_CASE)
    np.testing.assert_array_equal(want.executed, 2 * len(cases) + counted)
    np.testing.assert_array_equal(got.executed, want.executed)
    bad = disagreeing_lanes(want.colors["color0"], got.colors["color0"])
    failures = []
    for k, case in enumerate(cases):
        lanes = np.flatnonzero(bad[k * LANES_PER_CASE:(k + 1) * LANES_PER_CASE]) + k * LANES_PER_CASE
        if lanes.size:
            failures.append(describe(case, lanes, inputs, want.colors["color0"], got.colors["color0"]))
    assert not failures, f"{len(failures)} of {len(cases)} cases differ:\n" + "\n".join(failures)


# ================================================================ kernels cached on disk
def test_a_kernel_cached_on_disk_matches_numpy_and_survives_a_broken_file(tmp_path, monkeypatch):
    """With the cache on, the kernel is a module in the cache folder that numba caches beside it
    (so the next process loads it instead of compiling); a broken module file is compiled in
    memory instead.  Every way gives numpy's bits."""
    pytest.importorskip("numba", reason="the numba backend is optional: pip install 'smcheck[fast]'")
    monkeypatch.setenv("SMCHECK_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("SMCHECK_NO_CACHE", raising=False)
    monkeypatch.setattr(interp_numba, "_KERNELS", {})
    program, cases = case_program([Case("add", (4, 4), False, "plain"), Case("rsq", (1,), True, "negated")])
    n = len(cases) * LANES_PER_CASE
    inputs = operand_values(n, np.random.default_rng(7))
    inputs["case"] = (np.arange(n) // LANES_PER_CASE).astype(np.float32)

    def colors(backend):
        with np.errstate(all="ignore"):
            result = interp.run(program, inputs, {}, {}, quad_layout=False, backend=backend)
        assert result.backend == backend, result.fallback_reason
        return result.colors["color0"]

    want = colors("numpy")
    assert not disagreeing_lanes(want, colors("numba")).any()
    modules = list((tmp_path / "numba").glob("smcheck_kernel_*.py"))
    assert len(modules) == 1
    assert list((tmp_path / "numba" / "__pycache__").glob("*.nbi")), "numba wrote no cache index"
    interp_numba._KERNELS.clear()  # as in a new process: import the module, load numba's cache
    assert not disagreeing_lanes(want, colors("numba")).any()
    modules[0].write_text("this is not python")
    interp_numba._KERNELS.clear()
    assert not disagreeing_lanes(want, colors("numba")).any()
