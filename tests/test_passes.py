"""Each pass on hand-built IR: before -> after, with the IR checker run after every pass."""

import numpy as np
import pytest

from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError
from smcheck.ir.nodes import Block, Break, If, Inst, Local, Loop, Src, Value, const
from smcheck.ir.verify import IRError, verify_program
from smcheck.ir.passes import (context_for, copyprop, cse, dce, dotrows, fold, ifconvert, madfuse, mem2reg, modifiers,
                            pipeline_for, powsplit, run_pipeline, schedule, selects, specialise, unroll, vectorise)
from smcheck.ir.passes.util import negate
from smcheck.d3d9.regalloc import allocate


class Builder:
    """Tiny helper: ``b.op('mul', a, c, width=3)`` appends an Inst and returns a Src of its result."""

    def __init__(self):
        self.program = ir.Program(Block())
        self.block = self.program.body

    def op(self, opname, *args, width=None, sat=False, **attrs):
        width = width if width is not None else max((a.width for a in args), default=1)
        inst = Inst(opname, tuple(args), Value(width) if width else None, sat=sat, attrs=attrs)
        self.block.items.append(inst)
        return Src(inst.result) if inst.result is not None else inst

    def input(self, name, width):
        self.program.inputs[name] = ir.InputInfo(name, width)
        return self.op("input", width=width, name=name)

    def uniform(self, name, width, registers=1):
        self.program.uniforms[name] = ir.UniformInfo(name, width, registers)
        return self.op("uniform", width=width, name=name, register=0)

    def local(self, name, width):
        local = Local(name, width)
        self.program.locals.append(local)
        return local

    def store(self, local, value, mask=None):
        attrs = {"local": local} | ({"mask": mask} if mask else {})
        self.block.items.append(Inst("store", (value,), attrs=attrs))

    def load(self, local):
        return self.op("load", width=local.width, local=local)

    def output(self, value, target="color0"):
        self.program.outputs[target] = value.width
        self.block.items.append(Inst("output", (value,), attrs={"target": target}))


def run(module, program, profile="ps_2_0", **kw):
    changed = module.run(program, context_for(profile, **kw))
    verify_program(program, after=module.NAME, flow_control=True)
    return changed


def insts(program):
    return list(ir.instructions(program.body))


def ops(program):
    return [i.op for i in insts(program)]


def output_src(program):
    return next(i for i in insts(program) if i.op == "output").args[0]


# ---------------------------------------------------------------- fold
def test_fold_evaluates_constant_instructions_with_the_op_table():
    b = Builder()
    x = b.input("uv", 2)
    r = b.op("rcp", const(8.0))
    b.output(b.op("mul", x, r))
    assert run(fold, b.program)
    mul = next(i for i in insts(b.program) if i.op == "mul")
    assert mul.args[1].ref.values == (0.125,)


def test_fold_simplifies_identities_and_saturates_constants():
    b = Builder()
    x = b.input("uv", 2)
    y = b.op("add", b.op("mul", x, const(1.0)), const(0.0))
    s = b.op("mov", const(1.5), sat=True)
    b.output(b.op("vec", y, s, width=3))
    run(fold, b.program)
    vec = next(i for i in insts(b.program) if i.op == "vec")
    assert vec.args[0].ref is x.ref
    assert vec.args[1].ref.values == (1.0,)


def test_fold_takes_the_branch_of_a_constant_if():
    b = Builder()
    x = b.input("uv", 1)
    then = Block([Inst("mul", (x, x), Value(1))])
    b.block.items.append(If(const(1.0), then, Block([Inst("add", (x, x), Value(1))])))
    run(fold, b.program)
    assert not any(isinstance(i, If) for i in b.program.body.items)
    assert "mul" in ops(b.program) and "add" not in ops(b.program)


def test_fold_merges_nested_selects_on_one_predicate():
    b = Builder()
    c, p, q, r = (b.input(n, 1) for n in "cpqr")
    inner = b.op("cmp", c, p, q)
    b.output(b.op("cmp", c, inner, r))
    run(fold, b.program)
    assert output_src(b.program).ref is insts(b.program)[-2].result
    assert insts(b.program)[-2].args[1].ref is p.ref


def test_fold_reassociates_constant_chains():
    b = Builder()
    x = b.input("h", 1)
    b.output(b.op("add", b.op("add", x, const(1.0)), const(2.0)))
    run(fold, b.program)
    last = insts(b.program)[-2]
    assert last.args[0].ref is x.ref and last.args[1].ref.values == (3.0,)


# ---------------------------------------------------------------- copyprop
def test_fold_knows_floor_is_whole_so_int_of_it_is_free():
    # float n = floor(x); int(n): trunc(n) = cmp(n, n - frc n, n + frc -n) -> n
    b = Builder()
    x = b.input("x", 1)
    floor = b.op("add", x, Src(b.op("frc", x).ref, neg=True))
    down = b.op("add", floor, Src(b.op("frc", floor).ref, neg=True))
    up = b.op("add", floor, b.op("frc", Src(floor.ref, neg=True)))
    b.output(b.op("cmp", floor, down, up))
    for module in (fold, fold, dce):
        run(module, b.program)
    assert ops(b.program).count("frc") == 1 and "cmp" not in ops(b.program)
    assert output_src(b.program).ref is floor.ref


def test_fold_keeps_frc_of_a_value_not_known_whole():
    b = Builder()
    x = b.input("x", 1)
    half = b.op("add", x, Src(b.op("frc", b.op("mul", x, const(2.0))).ref, neg=True))
    b.output(b.op("frc", half))
    run(fold, b.program)
    assert ops(b.program).count("frc") == 2


def test_copyprop_composes_swizzle_and_negate_into_sources():
    b = Builder()
    x = b.input("v", 4)
    m = b.op("mov", Src(x.ref, (2, 1, 0), neg=True))
    b.output(b.op("add", Src(m.ref, (1, 0)), const(1.0)))
    run(copyprop, b.program)
    src = next(i for i in insts(b.program) if i.op == "add").args[0]
    assert (src.ref, src.swizzle, src.neg) == (x.ref, (1, 2), True)


def test_copyprop_reads_through_vec():
    b = Builder()
    x = b.input("v", 4)
    v = b.op("vec", Src(x.ref, (0, 1)), Src(x.ref, (2, 3)), width=4)
    b.output(b.op("mul", Src(v.ref, (2,)), const(2.0)))
    run(copyprop, b.program)
    src = next(i for i in insts(b.program) if i.op == "mul").args[0]
    assert src.ref is x.ref and src.swizzle == (2,)


def test_copyprop_keeps_mov_sat():
    b = Builder()
    x = b.input("v", 1)
    m = b.op("mov", x, sat=True)
    b.output(b.op("add", m, m))
    run(copyprop, b.program)
    assert next(i for i in insts(b.program) if i.op == "add").args[0].ref is m.ref


# ---------------------------------------------------------------- cse / dce
def test_cse_merges_identical_pure_instructions_including_commuted_and_texture():
    b = Builder()
    b.program.samplers["s"] = ir.SamplerInfo("s", "2d")
    x, y = b.input("a", 2), b.input("b", 2)
    t1 = b.op("texld", x, width=4, sampler="s", dim="2d")
    t2 = b.op("texld", x, width=4, sampler="s", dim="2d")
    m1, m2 = b.op("mul", x, y), b.op("mul", y, x)
    b.output(b.op("vec", b.op("add", Src(t1.ref, (0, 1)), Src(t2.ref, (2, 3))), b.op("add", m1, m2), width=4))
    run(cse, b.program)
    run(dce, b.program)
    assert ops(b.program).count("texld") == 1 and ops(b.program).count("mul") == 1


def test_cse_does_not_reuse_a_value_from_a_sibling_branch():
    b = Builder()
    x = b.input("a", 1)
    first = Inst("mul", (x, x), Value(1))
    second = Inst("mul", (x, x), Value(1))
    b.block.items.append(If(x, Block([first]), Block([second])))
    run(cse, b.program)
    assert sum(1 for i in insts(b.program) if i.op == "mul") == 2


def test_dce_removes_unread_values_dead_stores_and_code_after_break():
    b = Builder()
    x = b.input("a", 1)
    b.op("dp3", Src(x.ref, (0, 0, 0)), Src(x.ref, (0, 0, 0)))
    t = b.local("t", 1)
    b.store(t, x)
    loop = Loop(Block([Break(), Inst("mul", (x, x), Value(1))]), max_trips=1)
    b.block.items.append(loop)
    b.output(x)
    run(dce, b.program)
    assert ops(b.program) == ["input", "output"]
    assert loop.body.items and isinstance(loop.body.items[-1], Break)
    assert b.program.locals == []


# ---------------------------------------------------------------- mem2reg
def test_mem2reg_forwards_partial_stores_and_uninitialised_zero():
    b = Builder()
    x = b.input("a", 2)
    c = b.local("c", 3)
    b.store(c, x, mask=(0, 2))
    b.output(b.load(c))
    run(mem2reg, b.program)
    run(dce, b.program)
    vec = next(i for i in insts(b.program) if i.op == "vec")
    assert [(a.ref is x.ref, a.swizzle) for a in vec.args if not isinstance(a.ref, ir.Const)] == [(True, (0,)), (True, (1,))]
    assert "load" not in ops(b.program) and "store" not in ops(b.program)


def test_mem2reg_forgets_slots_stored_in_a_loop_and_merges_ifs():
    b = Builder()
    x = b.input("a", 1)
    h = b.local("h", 1)
    b.store(h, x)
    b.block.items.append(If(x, Block([Inst("store", (const(2.0),), attrs={"local": h})])))
    after_if = b.load(h)
    g = b.local("g", 1)
    b.store(g, x)
    b.block.items.append(Loop(Block([Inst("store", (const(1.0),), attrs={"local": g}), Break()]), max_trips=1))
    after_loop = b.load(g)
    b.output(b.op("add", after_if, after_loop))
    run(mem2reg, b.program)
    assert ops(b.program).count("load") == 2


def _stored(program, local):
    return [i for i in insts(program) if i.op == "store" and i.attrs["local"] is local]


def test_mem2reg_drops_a_store_of_the_value_just_loaded():
    b = Builder()
    x = b.input("a", 2)
    uv, other = b.local("uv", 2), b.local("other", 2)
    b.store(uv, x)
    body = Block()
    b.block.items.append(Loop(body, max_trips=4))
    b.block = body
    v = b.load(uv)
    b.store(uv, v)                      # uv -= 0 * delta after folding
    w = b.load(uv)
    b.store(other, w)
    b.store(uv, Src(w.ref, (1, 0)))     # a swizzled copy changes the slot: kept
    body.items.append(Break())
    run(mem2reg, b.program)
    assert [st.args[0].swizzle for st in _stored(b.program, uv)] == [None, (1, 0)]


def test_mem2reg_keeps_a_slot_a_loop_only_restores():
    # after the store above is gone and CSE merged the fetches: the loop re-stores the entry texel
    b = Builder()
    x = b.input("a", 2)
    b.program.samplers["s"] = ir.SamplerInfo("s", "2d")
    texel = b.op("texld", x, width=4, sampler="s", dim="2d")
    nb, h = b.local("nb", 4), b.local("h", 1)
    b.store(nb, texel)
    b.store(h, const(1.0))
    body = Block()
    b.block.items.append(Loop(body, max_trips=8))
    b.block = body
    seen = b.load(nb)
    b.block.items.append(If(b.op("sge", Src(seen.ref, (3,)), b.load(h)), Block([Break()])))
    b.store(h, b.op("add", b.load(h), const(-0.1)))
    b.store(nb, texel)
    b.block = b.program.body
    b.output(b.load(nb))
    run(mem2reg, b.program)
    out = output_src(b.program)
    assert out.ref is texel.ref            # the loop does not change nb
    compare = next(i for i in insts(b.program) if i.op == "sge")
    assert compare.args[0].ref is texel.ref and compare.args[1].ref is not None
    assert any(i.op == "load" and i.attrs["local"] is h for i in insts(b.program))  # h does change


def _march_loop(b, local, effect=None):
    body = Block()
    b.block.items.append(Loop(body, max_trips=8))
    saved, b.block = b.block, body
    value = b.load(local)
    b.block.items.append(If(b.op("sge", value, const(0.5)), Block([Break()])))
    b.store(local, b.op("add", value, const(0.1)))
    if effect is not None:
        b.block.items.append(effect)
    b.block = saved


def test_dce_deletes_a_loop_whose_results_nobody_reads():
    b = Builder()
    x = b.input("a", 1)
    vis = b.local("vis", 1)
    b.store(vis, x)
    _march_loop(b, vis)
    b.output(x)
    run(dce, b.program)
    assert not any(isinstance(i, Loop) for i in ir.walk(b.program.body)) and vis not in b.program.locals


@pytest.mark.parametrize("read_after, effect", [(True, None), (False, "texkill")])
def test_dce_keeps_a_loop_that_is_read_or_has_an_effect(read_after, effect):
    b = Builder()
    x = b.input("a", 1)
    vis = b.local("vis", 1)
    b.store(vis, x)
    _march_loop(b, vis, Inst("texkill", (x,)) if effect else None)
    b.output(b.load(vis) if read_after else x)
    run(dce, b.program)
    assert any(isinstance(i, Loop) for i in ir.walk(b.program.body))


# ---------------------------------------------------------------- madfuse / modifiers / selects
def test_madfuse_fuses_single_use_mul_into_add():
    b = Builder()
    x, y, z = b.input("x", 3), b.input("y", 1), b.input("z", 3)
    m = b.op("mul", x, y)
    b.output(b.op("add", z, Src(m.ref, neg=True)))
    run(madfuse, b.program)
    run(dce, b.program)
    mad = next(i for i in insts(b.program) if i.op == "mad")
    assert mad.args[0].neg and mad.args[1].ref is y.ref and mad.args[2].ref is z.ref
    assert "mul" not in ops(b.program)


def test_madfuse_keeps_a_scaled_offset_as_add_and_mul_like_fxc():
    b = Builder()
    x = b.input("x", 1)
    b.output(b.op("mul", b.op("add", x, const(-0.25)), const(4.0), sat=True))
    run(madfuse, b.program)
    assert ops(b.program) == ["input", "add", "mul", "output"]


def test_fuse_scaled_offset_still_available_on_request():
    from smcheck.ir.passes.util import use_counts

    b = Builder()
    x = b.input("x", 1)
    b.output(b.op("mul", b.op("add", x, const(-0.25)), const(4.0), sat=True))
    items = b.program.body.items
    mul = next(i for i in items if getattr(i, "op", None) == "mul")
    local_defs = {i.result: i for i in items if getattr(i, "result", None) is not None}
    assert madfuse.fuse_scaled_offset(mul, local_defs, use_counts(b.program))
    assert mul.op == "mad" and mul.sat and mul.args[2].ref.values == (-1.0,)


def test_selects_fold_arithmetic_on_a_literal_select():
    b = Builder()
    c, keep = b.input("c", 1), b.input("keep", 1)
    flag = b.op("cmp", c, const(1.0), const(0.0))
    inverted = b.op("add", const(1.0), ir.Src(flag.ref, neg=True))
    b.output(b.op("mul", keep, inverted))
    run(selects, b.program)
    run(dce, b.program)
    assert ops(b.program) == ["input", "input", "cmp", "output"]
    select = insts(b.program)[2]
    assert select.args[1].ref.values == (0.0,) and select.args[2].ref is keep.ref


def test_modifiers_turn_clamp_into_sat_on_the_producer():
    b = Builder()
    x, y = b.input("x", 3), b.input("y", 3)
    d = b.op("dp3", x, y, width=1)
    b.output(b.op("min", b.op("max", d, const(0.0)), const(1.0)))
    run(modifiers, b.program)
    run(dce, b.program)
    assert ops(b.program) == ["input", "input", "dp3", "output"]
    assert insts(b.program)[2].sat


def test_modifiers_abs_becomes_source_modifier_only_where_the_profile_has_it():
    for profile, expected in (("ps_2_0", True), ("ps_3_0", False)):
        b = Builder()
        x = b.input("x", 1)
        b.output(b.op("add", b.op("abs", x), const(1.0)))
        run(modifiers, b.program, profile)
        run(dce, b.program, profile)
        assert ("abs" in ops(b.program)) is expected


def test_selects_read_the_compare_difference_and_expand_value_compares():
    b = Builder()
    x, y, p, q = b.input("x", 1), b.input("y", 1), b.input("p", 3), b.input("q", 3)
    ge = b.op("sge", x, y)
    sel = b.op("cmp", Src(ge.ref, neg=True), q, p)  # ge ? p : q
    lt = b.op("slt", x, const(0.5))
    b.output(b.op("vec", sel, lt, width=4))
    run(selects, b.program)
    run(dce, b.program)
    assert "sge" not in ops(b.program) and "slt" not in ops(b.program)
    select = next(i for i in insts(b.program) if i.op == "cmp" and i.result.width == 3)
    assert select.args[1].ref is p.ref and select.args[2].ref is q.ref


def test_selects_turn_lrp_on_a_boolean_into_cmp():
    b = Builder()
    x, y, u, v = b.input("x", 1), b.input("y", 1), b.input("u", 2), b.input("v", 2)
    flag = b.op("sge", x, y)
    b.output(b.op("lrp", flag, u, v))
    run(selects, b.program)
    assert "lrp" not in ops(b.program)


# ---------------------------------------------------------------- specialise
def test_specialise_replaces_known_uniforms():
    b = Builder()
    m = b.uniform("m", 3, registers=3)
    insts(b.program)[-1].attrs["register"] = 1
    b.output(m)
    run(specialise, b.program, constants={"m": [1, 2, 3, 4, 5, 6, 7, 8, 9]})
    assert output_src(b.program).ref.values == (4.0, 5.0, 6.0)


# ---------------------------------------------------------------- unroll / ifconvert
def counted_loop(b, trips, body_items, max_trips=None):
    loop = Loop(Block(body_items), Block(), trips, max_trips if max_trips is not None else trips)
    b.block.items.append(loop)
    return loop


def test_unroll_copies_body_with_fresh_values():
    b = Builder()
    x = b.input("x", 1)
    acc = b.local("acc", 1)
    b.store(acc, x)
    v = Value(1)
    w = Value(1)
    counted_loop(b, 3, [Inst("load", (), v, attrs={"local": acc}),
                        Inst("add", (Src(v), const(1.0)), w),
                        Inst("store", (Src(w),), attrs={"local": acc})])
    b.output(b.load(acc))
    run(unroll, b.program)
    assert ops(b.program).count("add") == 3
    for module in (mem2reg, fold, copyprop, dce):
        run(module, b.program)
    assert ops(b.program).count("add") == 1  # (x + 1 + 1 + 1) reassociated
    assert insts(b.program)[-2].args[1].ref.values == (3.0,)


def test_unroll_refuses_an_uncounted_loop_with_x3511():
    b = Builder()
    x = b.input("x", 1)
    b.block.items.append(Loop(Block([If(x, Block([Break()]))]), span=ir.Span("s.frag", 7, 5)))
    with pytest.raises(SmcheckError) as err:
        run(unroll, b.program)
    diag = err.value.diagnostics[0]
    assert diag.code == "X3511" and diag.span.line == 7
    assert "does not appear to terminate in a timely manner" in diag.message


def test_unroll_masks_break_then_ifconvert_leaves_straight_line_code():
    b = Builder()
    x = b.input("x", 1)
    h = b.local("h", 1)
    b.store(h, const(0.0))
    v, hit, w = Value(1), Value(1), Value(1)
    counted_loop(b, 4, [Inst("load", (), v, attrs={"local": h}),
                        Inst("sge", (Src(v), x), hit),
                        If(Src(hit), Block([Break()])),
                        Inst("add", (Src(v), const(0.25)), w),
                        Inst("store", (Src(w),), attrs={"local": h})], max_trips=4)
    b.output(b.load(h))
    run(unroll, b.program)
    run(ifconvert, b.program)
    ctx = context_for("ps_2_0")
    for _ in range(6):
        for module in (mem2reg, fold, copyprop, cse, dce):
            module.run(b.program, ctx)
    verify_program(b.program, after="test", flow_control=False)
    assert not any(isinstance(i, (If, Loop)) for i in ir.walk(b.program.body))
    # h = 0.25 * (number of steps before h >= x): check with the numpy interpreter of the op table
    assert "load" not in ops(b.program) and ops(b.program).count("sge") >= 1


def test_ifconvert_turns_stores_into_selects_and_predicates_texkill():
    b = Builder()
    c = b.input("c", 1)
    t = b.local("t", 1)
    b.store(t, const(1.0))
    b.block.items.append(If(c, Block([Inst("store", (const(2.0),), attrs={"local": t}),
                                      Inst("texkill", (const(-1.0),))]),
                            Block([Inst("store", (const(3.0),), attrs={"local": t})])))
    b.output(b.load(t))
    run(ifconvert, b.program)
    assert not any(isinstance(i, If) for i in b.program.body.items)
    kill = next(i for i in insts(b.program) if i.op == "texkill")
    assert kill.args[0].ref is not None and not isinstance(kill.args[0].ref, ir.Const)
    for module in (mem2reg, fold, copyprop, dce):
        run(module, b.program)
    final = next(i for i in insts(b.program) if i.op == "cmp" and i.args[1].ref.__class__ is ir.Const
                 and const_of(i.args[1]) == 3.0)
    assert const_of(final.args[2]) == 2.0  # one select after merging: c ? 2 : 3


def const_of(src):
    return src.ref.values[src.components[0]] * (-1 if src.neg else 1)


# ---------------------------------------------------------------- ircheck and pipeline
def test_ircheck_names_the_pass_and_the_problem():
    b = Builder()
    x = b.input("x", 2)
    b.block.items.insert(0, Inst("mul", (x, x), Value(2)))  # use before definition
    with pytest.raises(IRError, match="after pass 'mybad'.*not defined"):
        verify_program(b.program, after="mybad")
    b2 = Builder()
    y = b2.input("y", 2)
    b2.op("dp3", y, y, width=1)
    with pytest.raises(IRError, match="source widths"):
        verify_program(b2.program, after="x")
    b3 = Builder()
    b3.block.items.append(Break())
    with pytest.raises(IRError, match="outside a loop"):
        verify_program(b3.program)
    b4 = Builder()
    b4.block.items.append(Loop(Block([Break()])))
    with pytest.raises(IRError, match="without flow control"):
        verify_program(b4.program, flow_control=False)


def test_pipelines_per_profile():
    assert unroll in pipeline_for("ps_2_0") and unroll in pipeline_for("ps_3_0")
    assert schedule in pipeline_for("ps_2_0") and schedule not in pipeline_for("ps_3_0")
    assert pipeline_for("ps_2_b") == pipeline_for("ps_2_0")
    with pytest.raises(ValueError):
        pipeline_for("ps_1_4")


def _counted_loop(trips, indexed, fetch=False):
    """for (i = 0; i < trips; ++i) { x = arr[i] or x = 1; (t = texture(s, uv)) }: the shape the
    lowering produces."""
    b = Builder()
    i, arr, x, t = Local("i", 1), Local("arr", 1, array=4), Local("x", 1), Local("t", 4)
    b.program.locals += [i, arr, x, t]
    uv = b.input("uv", 2) if fetch else None
    b.program.samplers["s"] = ir.SamplerInfo("s", "2d")
    body = Block()
    b.block.items.append(Inst("store", (const(0.0),), attrs={"local": i}))
    b.block = body
    k = b.op("load", width=1, local=i)
    if fetch:
        b.block.items.append(Inst("store", (b.op("texld", uv, width=4, sampler="s", dim="2d"),), attrs={"local": t}))
    if indexed:
        b.block.items.append(Inst("store", (b.op("load", k, width=1, local=arr),), attrs={"local": x}))
    else:
        b.block.items.append(Inst("store", (const(1.0),), attrs={"local": x}))
    step = Block()
    b.block = step
    b.block.items.append(Inst("store", (b.op("add", b.op("load", width=1, local=i), const(1.0)),),
                              attrs={"local": i}))
    b.block = b.program.body
    b.block.items.append(Loop(body, step, trip_count=trips, max_trips=trips))
    return b


@pytest.mark.parametrize("trips,indexed,fetch,unrolled", [
    (2, True, True, True), (7, True, True, False), (2, False, True, False),  # a fetch keeps the rep ...
    (7, False, False, True), (7, True, False, True)])  # ... arithmetic loops fxc unrolls (flowrules)
def test_ps30_unrolls_arithmetic_loops_and_short_loops_that_index_an_array(trips, indexed, fetch, unrolled):
    b = _counted_loop(trips, indexed, fetch)
    unroll.run(b.program, context_for("ps_3_0"))
    assert any(isinstance(item, Loop) for item in b.program.body.items) is not unrolled


# ---------------------------------------------------------------- schedule
def _march(steps):
    """An unrolled march: uv -= d; h = cmp(texld(uv).w - k, 0, h), the shape of the ps20 fallbacks."""
    b = Builder()
    uv, d = b.input("uv", 2), b.uniform("d", 2)
    b.program.samplers["s"] = ir.SamplerInfo("s", "2d")
    hit = const(1.0)
    fetches = []
    for k in range(steps):
        t = b.op("texld", uv, width=4, sampler="s", dim="2d")
        fetches.append(t.ref)
        hit = b.op("cmp", b.op("add", Src(t.ref, (3,)), const(-k / steps)), const(0.0), hit)
        uv = b.op("add", uv, Src(d.ref, neg=True))
    b.output(b.op("mul", hit, const(0.5)))
    return b, fetches


def _positions(program):
    return {id(i.result): n for n, i in enumerate(insts(program)) if i.result is not None}


def test_schedule_hoists_every_march_fetch_with_its_coordinate_code():
    b, fetches = _march(4)
    assert run(schedule, b.program)
    order = ops(b.program)
    first_cmp = order.index("cmp")
    assert order.count("texld") == 4 and order.index("texld") < first_cmp
    assert all(op != "texld" for op in order[first_cmp:])  # all four fetched before any compare
    pos = _positions(b.program)
    assert [pos[id(f)] for f in fetches] == sorted(pos[id(f)] for f in fetches)  # program order kept


def test_schedule_puts_a_0th_order_fetch_before_the_code_of_a_dependent_one():
    b = Builder()
    uv, e = b.input("uv", 2), b.input("e", 3)
    b.program.samplers["s"] = ir.SamplerInfo("s", "2d")
    n = b.op("nrm", e)
    height = b.op("texld", uv, width=4, sampler="s", dim="2d")
    offset = b.op("mad", Src(n.ref, (0, 1)), Src(height.ref, (3, 3)), uv)
    b.output(b.op("texld", offset, width=4, sampler="s", dim="2d"))
    run(schedule, b.program)
    assert ops(b.program)[:3] == ["input", "texld", "input"] and ops(b.program)[3] == "nrm"


def test_schedule_stops_hoisting_one_register_short_of_the_temp_limit():
    b, fetches = _march(14)
    assert allocate(b.program, texture_write_full=True).registers < 11  # source order: a few
    run(schedule, b.program)
    temps = allocate(b.program, texture_write_full=True).registers
    assert temps == 12 - schedule.HOIST_RESERVE
    order = ops(b.program)
    assert order.index("cmp") < max(i for i, op in enumerate(order) if op == "texld")  # some stayed


def test_schedule_moves_outputs_up_and_leaves_ps_3_0_alone():
    b = Builder()
    uv = b.input("uv", 2)
    b.program.samplers["s"] = ir.SamplerInfo("s", "2d")
    texel = b.op("texld", uv, width=4, sampler="s", dim="2d")
    b.output(b.op("mul", uv, const(2.0)), "color1")
    b.output(texel, "color0")
    before = ops(b.program)
    assert not run(schedule, b.program, "ps_3_0") and ops(b.program) == before
    assert run(schedule, b.program)
    assert ops(b.program) == ["input", "texld", "output", "mul", "output"]


# ---------------------------------------------------------------- dotrows
def _gathered_chain(reuse_partial_sum):
    b = Builder()
    rows = [b.uniform(f"r{j}", 3) for j in range(3)]
    v = b.input("v", 3)
    cols = [b.op("vec", *(Src(r.ref, (k,)) for r in rows), width=3) for k in range(3)]
    acc = b.op("mul", cols[0], Src(v.ref, (0,)))
    first = acc
    for k in (1, 2):
        acc = b.op("mad", cols[k], Src(v.ref, (k,)), acc)
    b.output(b.op("add", acc, first) if reuse_partial_sum else acc)
    return b


def test_dotrows_turns_a_gathered_column_chain_into_dots_of_the_rows():
    b = _gathered_chain(False)
    assert run(dotrows, b.program)
    run(dce, b.program)
    dots = [i for i in insts(b.program) if i.op == "dp3"]
    assert [d.args[0].ref.id for d in dots] == [i.result.id for i in insts(b.program) if i.op == "uniform"]
    assert all(d.args[1].swizzle is None for d in dots) and ops(b.program).count("vec") == 1


def test_dotrows_keeps_a_chain_whose_partial_sum_is_read_elsewhere():
    b = _gathered_chain(True)
    assert not run(dotrows, b.program)


# ---------------------------------------------------------------- fxc-likeness passes
def evaluate(program, inputs):
    """color0 of a straight-line hand-built program (numpy, one pixel)."""
    from smcheck.ir.ops import OPS

    env = {}

    def read(src):
        vals = np.array(src.ref.values if isinstance(src.ref, ir.Const) else env[src.ref], dtype=float)
        vals = vals[list(src.components)]
        vals = np.abs(vals) if src.abs else vals
        return (-vals if src.neg else vals).reshape(-1, 1)

    for inst in insts(program):
        if inst.op == "input":
            env[inst.result] = np.array(inputs[inst.attrs["name"]], dtype=float)
        elif inst.op == "output":
            return read(inst.args[0]).ravel()
        else:
            value = OPS[inst.op].evaluate(np, *[read(a) for a in inst.args]).ravel()
            value = np.repeat(value, inst.result.width) if value.size == 1 else value
            env[inst.result] = np.clip(value, 0, 1) if inst.sat else value
    raise AssertionError("no output")


def cleanup(program, profile="ps_2_0"):
    for _ in range(4):
        for module in (mem2reg, fold, copyprop, cse, dce):
            run(module, program, profile)


def test_ifconvert_gives_an_else_if_chain_one_select_per_arm():
    """if (c0) x = .2; else if (c1) x = .5; else x = 1.  ->  cmp(c0, .2, cmp(c1, .5, 1.))"""
    b = Builder()
    c0, c1 = b.input("c0", 1), b.input("c1", 1)
    x = b.local("x", 1)
    inner = If(c1, Block([Inst("store", (const(0.5),), attrs={"local": x})]),
               Block([Inst("store", (const(1.0),), attrs={"local": x})]))
    b.block.items.append(If(c0, Block([Inst("store", (const(0.2),), attrs={"local": x})]), Block([inner])))
    b.output(b.load(x))
    run(ifconvert, b.program)
    cleanup(b.program)
    assert ops(b.program).count("cmp") == 2
    for (a, c), expected in {(1, 0): 0.2, (1, 1): 0.2, (0, 1): 0.5, (0, 0): 1.0}.items():
        assert evaluate(b.program, {"c0": [a], "c1": [c]})[0] == expected


def test_ifconvert_selects_only_the_components_an_arm_wrote():
    b = Builder()
    c = b.input("c", 1)
    v = b.local("v", 3)
    b.store(v, const(1.0, 2.0, 3.0))
    b.block.items.append(If(c, Block([Inst("store", (const(9.0),), attrs={"local": v, "mask": (1,)})])))
    b.output(b.load(v))
    run(ifconvert, b.program)
    cleanup(b.program)
    (sel,) = [i for i in insts(b.program) if i.op == "cmp"]
    assert sel.result.width == 1
    assert evaluate(b.program, {"c": [1.0]}).tolist() == [1.0, 9.0, 3.0]
    assert evaluate(b.program, {"c": [0.0]}).tolist() == [1.0, 2.0, 3.0]


def test_fold_uses_sign_facts_for_truncation_and_max():
    """int(max(d, 0) * 4): the truncation's ceil side and a later max(., 0) go (fxc)."""
    b = Builder()
    d = b.input("d", 1)
    x = b.op("mul", b.op("max", d, const(0.0)), const(4.0))
    floor = b.op("add", x, negate(b.op("frc", x)))
    ceil = b.op("add", x, b.op("frc", negate(x)))
    trunc = b.op("cmp", x, floor, ceil)
    kept = b.op("cmp", d, const(1.0), const(-1.0))  # d may be negative: stays
    b.output(b.op("add", b.op("max", trunc, const(0.0)), kept))
    run(fold, b.program)
    run(dce, b.program)
    assert ops(b.program).count("cmp") == 1 and ops(b.program).count("max") == 1
    assert evaluate(b.program, {"d": [0.8]})[0] == 3.0 + 1.0
    assert evaluate(b.program, {"d": [-0.3]})[0] == 0.0 - 1.0


def test_selects_test_a_nonnegative_value_for_zero_without_squaring():
    b = Builder()
    x = b.op("frc", b.input("x", 1))
    y = b.input("y", 1)
    b.output(b.op("add", b.op("seq", x, const(0.0), width=1), b.op("seq", y, const(0.0), width=1)))
    run(selects, b.program)
    assert ops(b.program).count("mul") == 1  # only y == 0 squares its difference
    assert evaluate(b.program, {"x": [2.0], "y": [0.0]})[0] == 2.0
    assert evaluate(b.program, {"x": [2.5], "y": [0.5]})[0] == 0.0


def test_selects_do_literal_arithmetic_on_the_literals_of_a_select_tree():
    """floor(level * 4 + 0.5) after an else-if chain: es100_toon's 1.1 / 2.1 / 3.3 / 4.5."""
    b = Builder()
    p, q = b.input("p", 1), b.input("q", 1)
    tree = b.op("cmp", q, b.op("cmp", p, const(0.15), const(0.4)), const(0.7))
    b.output(b.op("add", b.op("mul", tree, const(4.0)), const(0.5)))
    run(selects, b.program)
    run(dce, b.program)
    assert ops(b.program) == ["input", "input", "cmp", "cmp", "output"]
    for pv, qv, expected in ((1, 1, 1.1), (-1, 1, 2.1), (1, -1, 3.3)):  # computed at ps_2_0's fp24
        assert evaluate(b.program, {"p": [pv], "q": [qv]})[0] == pytest.approx(expected, rel=2.0**-16)


def test_madfuse_puts_a_mul_shared_by_adds_into_each_of_them():
    b = Builder()
    x = b.input("x", 3)
    scaled = b.op("mul", x, const(0.3))
    b.output(b.op("mul", b.op("add", scaled, const(0.05)), b.op("add", scaled, const(0.5))))
    assert run(madfuse, b.program)
    run(dce, b.program)
    assert ops(b.program) == ["input", "mad", "mad", "mul", "output"]
    assert evaluate(b.program, {"x": [1.0, 2.0, 0.0]}) == pytest.approx([0.35 * 0.8, 0.65 * 1.1, 0.05 * 0.5])


def test_madfuse_keeps_a_shared_mul_that_something_else_reads():
    b = Builder()
    x = b.input("x", 1)
    scaled = b.op("mul", x, const(0.3))
    b.output(b.op("mul", b.op("add", scaled, const(0.05)), scaled))
    run(madfuse, b.program)
    assert "mul" in ops(b.program)[:3] and "mad" not in ops(b.program)


def test_powsplit_shares_the_multiply_of_a_vector_pow():
    b = Builder()
    x = b.input("x", 3)
    s = b.input("s", 1)
    b.output(b.op("add", b.op("pow", x, const(1.5)), b.op("pow", s, const(2.5))))
    run(powsplit, b.program)
    assert ops(b.program) == ["input", "input", "log", "mul", "exp", "pow", "add", "output"]
    assert evaluate(b.program, {"x": [4.0, 9.0, 16.0], "s": [4.0]}) == pytest.approx([40.0, 59.0, 96.0])


def _three_thresholds():
    """es100_toon: 0.25 - m, 0.5 - m, 0.95 - m, each read by a select before the next."""
    b = Builder()
    m = b.input("m", 1)
    first = b.op("cmp", b.op("add", const(0.25), Src(m.ref, neg=True)), const(1.0), const(2.0))
    second = b.op("cmp", b.op("add", const(0.5), Src(m.ref, neg=True)), first, const(3.0))
    third = b.op("cmp", b.op("add", const(0.95), Src(m.ref, neg=True)), second, const(4.0))
    b.output(third)
    return b


def test_vectorise_packs_independent_instructions_of_one_op_in_ps30():
    b = _three_thresholds()
    expected = {m: evaluate(b.program, {"m": [m]})[0] for m in (0.1, 0.3, 0.7, 0.99)}
    assert run(vectorise, b.program, "ps_3_0")
    cleanup(b.program, "ps_3_0")
    (add,) = [i for i in insts(b.program) if i.op == "add"]
    assert add.result.width == 3 and const_of(add.args[0]) == 0.25 and add.args[1].components == (0, 0, 0)
    assert {m: evaluate(b.program, {"m": [m]})[0] for m in expected} == expected


def test_vectorise_packs_vec2_pairs_and_leaves_ps20_and_dependent_work_alone():
    b = Builder()
    b.program.samplers["s"] = ir.SamplerInfo("s", "2d")
    uv, step = b.input("uv", 2), b.input("step", 2)
    near = b.op("mad", step, const(1.5, 1.5), uv)
    fetched = b.op("texld", near, width=4, sampler="s", dim="2d")
    far = b.op("mad", step, const(3.0, 3.0), uv)
    chained = b.op("mad", far, const(2.0, 2.0), uv)  # reads far: cannot join it
    b.output(b.op("vec", Src(fetched.ref, (0,)), chained, Src(near.ref, (0,)), width=4))
    assert not run(vectorise, b.program, "ps_2_0")
    assert run(vectorise, b.program, "ps_3_0")
    mads = [i for i in insts(b.program) if i.op == "mad"]
    assert [m.result.width for m in mads] == [4, 2]
    assert mads[0].args[0].components == (0, 1, 0, 1) and mads[0].args[2].components == (0, 1, 0, 1)


# ---------------------------------------------------------------- the pipeline driver
PIPELINE_SHADERS = ["shaders/ps20/steep_parallax_fallback.frag", "shaders/ps30/pom.frag",
                    "tests/corpus/valid/v330_pom_soft_shadow.frag", "tests/corpus/valid/v130_toon_switch.frag",
                    "tests/corpus/valid/v110_matrix_ops.frag"]


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
@pytest.mark.parametrize("path", PIPELINE_SHADERS)
def test_skipping_passes_that_changed_nothing_gives_the_same_ir_as_running_them_all(path, profile):
    from pathlib import Path

    from smcheck.frontend.load import load_shader
    from smcheck.ir.lower import lower_program

    fe = load_shader(Path(__file__).resolve().parents[1] / path)
    texts = []
    for rerun in (False, True):
        program = lower_program(fe.unit, fe.filename)
        try:
            run_pipeline(program, context_for(profile), rerun_unchanged=rerun)
        except SmcheckError as exc:  # a loop ps_2_0 cannot unroll: the same refusal both ways
            texts.append(("error", exc.diagnostics[0].code))
            continue
        texts.append(ir.format_program(program, stable=True))
    assert texts[0] == texts[1]


def test_ifconvert_stays_linear_on_long_else_if_chains():
    """Each If's shadow locals are private to it: an enclosing If must not merge them again
    (that doubled the code per level, 2^n instructions for an n-link else-if chain)."""
    from smcheck.frontend.load import compile_source
    from smcheck.ir.nodes import instructions
    from smcheck.ir.lower import lower_program
    from smcheck.ir.passes import ifconvert

    def chain(n: int) -> int:
        arms = "\n".join(f"  {'if' if i == 0 else 'else if'} (uv.x < {(i + 1) / (n + 1):.4f}) c = vec3({i}.0, k, 1.0);"
                         for i in range(n))
        src = f"uniform float k; varying vec2 uv;\nvoid main() {{ vec3 c = vec3(0.0);\n{arms}\n  else c = vec3(k);\n  gl_FragColor = vec4(c, 1.0); }}"
        result = compile_source(src, "chain.frag")
        program = lower_program(result.unit, "chain.frag")
        ifconvert.run(program, context_for("ps_2_0"))
        return sum(1 for _ in instructions(program.body))

    small, large = chain(6), chain(12)
    assert large < 3 * small, (small, large)  # linear: twice the arms, about twice the code


@pytest.mark.parametrize("body", ["i++; if (u.y > k) continue; x += x * 0.18;", "i++; x += x * u.y;"])
def test_unrolled_do_while_runs_as_many_trips_as_the_loop(body):
    """A do-while's test is a ``break`` in the continuing block: unrolling masks it like a body's
    break (it was copied bare, a Break outside any loop: an internal error on generated shaders)."""
    import numpy as np

    from smcheck.backends.interp import run as interpret
    from smcheck.frontend.load import compile_source
    from smcheck.ir.lower import lower_program

    src = f"uniform vec4 u; uniform float k;\nvoid main() {{ vec4 x = vec4(0.5); int i = 0;\n do {{ {body} }} while (i < 6);\n gl_FragColor = x; }}"
    fe = compile_source(src, "dowhile.frag")
    uniforms = {"u": np.array([0.0, 0.25, 0.0, 0.0]), "k": np.array(0.5)}
    pixels = []
    for unrolled in (True, False):
        program = lower_program(fe.unit, "dowhile.frag")
        if unrolled:  # ps_2_0 has no loops: the whole pipeline unrolls it
            run_pipeline(program, context_for("ps_2_0"), check=True)
            assert not any(isinstance(item, Loop) for item in ir.walk(program.body))
        pixels.append(interpret(program, {}, uniforms, {}, lanes=4, precision="fp32").colors["color0"])
    np.testing.assert_allclose(pixels[0], pixels[1], rtol=1e-5)
    assert np.all(pixels[0] != 0.5)  # the loop body ran
