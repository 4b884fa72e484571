"""Cost model and register allocation on hand-built IR.

The programs mirror the reference compiler's listings of its test shaders (a)-(g) (docs/references.md
section 5; the same shaders, written the way smcheck's lowering emits them), so the expected numbers are Microsoft's:
(a) normal map ps_2_0 validator 10/2/12, ps_3_0 comment 11 (2, 9); (b) parallax 15/3/18;
(c) steep parallax loop ps_3_0 comment 38 (3, 35); (g) five chained reads refused by ps_2_0.
"""

from __future__ import annotations

import pytest

import irbuild
from irbuild import swz
from smcheck.ir import nodes as ir
from smcheck.d3d9.cost import count, fits
from smcheck.diagnostics import SmcheckError, Span
from smcheck.d3d9.regalloc import allocate

FILE = "shader.frag"


def Builder() -> irbuild.Builder:
    """IR built by hand, with its spans in this file's FILE."""
    return irbuild.Builder(FILE)


def normal_map(fxc_order: bool = False) -> ir.Program:
    """(a): N = normalize(tex(normalMap, uv).xyz*2-1); color = tex(colorMap, uv) * sat(dot(N, normalize(L)))."""
    b = Builder()
    uv, light = b.input("uv", 2), b.input("L", 3)
    t0 = b.tex("normalMap", uv)
    t1 = b.tex("colorMap", uv) if fxc_order else None
    n = b.emit("nrm", b.emit("mad", swz(t0, "xyz"), 2.0, -1.0, width=3), width=3)
    d = b.emit("dp3", n, b.emit("nrm", light, width=3), width=1, sat=True)
    t1 = t1 or b.tex("colorMap", uv)
    b.output(b.emit("mul", t1, d, width=4))
    return b.program


def parallax() -> ir.Program:
    """(b): one height read, then two reads at the offset uv (1st-order dependent)."""
    b = Builder()
    uv, view, light = b.input("uv", 2), b.input("V", 3), b.input("L", 3)
    scale_bias = b.uniform("scaleBias", 2)
    vn = b.emit("nrm", view, width=3)
    h = b.tex("heightMap", uv)
    offset = b.emit("mad", swz(h, "x"), swz(scale_bias, "x"), swz(scale_bias, "y"), width=1)
    uv2 = b.emit("mad", offset, swz(vn, "xy"), uv, width=2)
    normal = b.tex("normalMap", uv2)
    n = b.emit("nrm", b.emit("mad", swz(normal, "xyz"), 2.0, -1.0, width=3), width=3)
    d = b.emit("dp3", n, b.emit("nrm", light, width=3), width=1, sat=True)
    b.output(b.emit("mul", b.tex("colorMap", uv2), d, width=4))
    return b.program


def steep_loop() -> ir.Program:
    """(c) after mem2reg: the prelude of Microsoft's listing, a 60-trip loop with a break, a final read."""
    b = Builder()
    uv, view = b.input("uv", 2), b.input("V", 3)
    height_scale = b.uniform("heightScale", 1)
    vn = b.emit("nrm", view, width=3)
    dx, dy = b.emit("dsx", uv, width=2), b.emit("dsy", uv, width=2)
    z = b.emit("mov", swz(vn, "z"), width=1, sat=True)
    steps = b.emit("mad", z, -52.0, 60.0, width=1)
    floor_steps = b.emit("add", steps, ir.Src(b.emit("frc", b.emit("mul", z, -52.0, width=1), width=1), neg=True), width=1)
    step_h = b.emit("rcp", floor_steps, width=1)
    scaled = b.emit("mul", swz(vn, "xy"), height_scale, width=2)
    inv = b.emit("rcp", b.emit("mul", floor_steps, swz(vn, "z"), width=1), width=1)
    first = b.tex("heightMap", uv, dx, dy, op="texldd")
    cur, cur_h, h = b.local("cur", 2), b.local("curH", 1), b.local("h", 1)
    b.emit("store", uv, local=cur)
    b.emit("store", 1.0, local=cur_h)
    b.emit("store", swz(first, "x"), local=h)
    with b.loop(max_trips=60):
        hv, ch = b.emit("load", width=1, local=h), b.emit("load", width=1, local=cur_h)
        b.break_if(b.emit("sge", hv, ch, width=1))
        b.emit("store", b.emit("add", ch, ir.Src(step_h, neg=True), width=1), local=cur_h)
        c = b.emit("mad", scaled, ir.Src(inv, neg=True), b.emit("load", width=2, local=cur), width=2)
        b.emit("store", c, local=cur)
        b.emit("store", swz(b.tex("heightMap", c, dx, dy, op="texldd"), "x"), local=h)
    b.output(b.tex("colorMap", b.emit("load", width=2, local=cur), dx, dy, op="texldd"))
    return b.program


def dependent_chain(reads: int) -> ir.Program:
    """(g): each read's uv is the previous read's .xy."""
    b = Builder()
    coord = b.input("uv", 2)
    for _ in range(reads):
        coord = swz(b.tex("s0", coord), "xy")
    b.output(coord.ref)
    return b.program


# ---------------------------------------------------------------- Microsoft's listings
def test_normal_map_matches_the_ps_2_0_validator():
    c = count(normal_map(), "ps_2_0")
    assert (c.arithmetic, c.texture, c.total) == (10, 2, 12)
    assert (c.inputs, c.samplers, c.float_constants, c.dependent_order) == (2, 2, 1, 0)
    assert fits(c, "ps_2_0") == []


def test_normal_map_ps_3_0_drops_the_output_mov():
    c = count(normal_map(), "ps_3_0")
    assert (c.arithmetic, c.texture, c.total) == (9, 2, 11)
    assert c.executed_max == 11


def test_normal_map_temps_match_fxc_when_scheduled_like_fxc():
    # fxc's listing uses r0-r2; in source order the texel of colorMap is not live as long.
    assert count(normal_map(fxc_order=True), "ps_2_0").temps == 3
    assert count(normal_map(), "ps_2_0").temps == 2


def test_parallax_counts_and_first_order_reads():
    c = count(parallax(), "ps_2_0")
    assert (c.arithmetic, c.texture, c.total) == (15, 3, 18)
    assert c.dependent_order == 1
    orders = [(r.sampler, r.order) for r in c.dependent_reads]
    assert orders == [("heightMap", 0), ("normalMap", 1), ("colorMap", 1)]
    chain_lines = [s.line for s in c.dependent_reads[1].chain]
    assert chain_lines == [c.dependent_reads[0].span.line, c.dependent_reads[1].span.line]
    assert c.float_constants == 2  # scaleBias + one def for 2.0 / -1.0


def test_steep_loop_ps_3_0_within_ten_percent_of_the_comment_line():
    c = count(steep_loop(), "ps_3_0")
    assert c.texture == 3
    assert abs(c.total - 38) <= 3.8
    assert c.float_constants == 2  # heightScale + one def (-52, 60, 1), as c0 / c1 in the listing
    assert fits(c, "ps_3_0") == []
    assert (c.flow_nesting, c.loop_nesting) == (1, 1)


def test_steep_loop_executed_count_multiplies_the_body_by_the_trip_bound():
    c = count(steep_loop(), "ps_3_0")
    body = 3 + 1 + 1 + 3  # break_comp, add, mad, texldd
    head = 3 + 1  # loop, and the mov of the carried fetched height into its register
    loop_static = head + 2 + body  # loop + endloop around one copy of the body
    assert c.executed_max == c.total - loop_static + head + 60 * (body + 2)


def test_steep_loop_is_refused_by_ps_2_0_for_gradients_and_loops():
    keys = {v.key for v in fits(count(steep_loop(), "ps_2_0"), "ps_2_0")}
    assert {"gradients", "loops", "flow_control"} <= keys


@pytest.mark.parametrize("reads, order, ps20_fits", [(4, 3, True), (5, 4, False)])
def test_dependent_chain_orders(reads, order, ps20_fits):
    c = count(dependent_chain(reads), "ps_2_0")
    assert [r.order for r in c.dependent_reads] == list(range(reads))
    assert (fits(c, "ps_2_0") == []) is ps20_fits
    assert fits(count(dependent_chain(reads), "ps_3_0"), "ps_3_0") == []
    assert fits(count(dependent_chain(reads), "ps_2_a"), "ps_2_a") == []
    if not ps20_fits:
        (violation,) = fits(c, "ps_2_0")
        assert violation.key == "dependent_order" and violation.span == c.dependent_reads[-1].span
        assert len(c.dependent_reads[-1].chain) == reads


# ---------------------------------------------------------------- single rules
def test_swizzled_or_computed_coordinates_are_first_order():
    b = Builder()
    v = b.input("v", 4)
    u = b.uniform("u", 2)
    b.tex("s", v)
    b.tex("s", swz(v, "xy"))
    b.tex("s", swz(v, "yx"))
    b.tex("s", ir.Src(v, neg=True))
    b.tex("s", u)
    b.tex("s", v, 0.5, op="texldb")
    orders = [r.order for r in count(b.program, "ps_2_0").dependent_reads]
    assert orders == [0, 0, 1, 1, 1, 1]


def test_scalar_ops_are_paid_per_component():
    b = Builder()
    v = b.input("v", 3)
    b.output(b.emit("rcp", v, width=3))
    assert count(b.program, "ps_3_0").arithmetic == 3
    b2 = Builder()
    x = b2.input("x", 1)
    b2.output(b2.emit("sincos", x, width=2))
    c20, c30 = count(b2.program, "ps_2_0"), count(b2.program, "ps_3_0")
    assert (c20.arithmetic, c30.arithmetic) == (8 + 1, 8)
    assert c20.float_constants - c30.float_constants == 2  # D3DSINCOSCONST1/2


def test_lrp_and_texkill_follow_the_validator_in_ps_2_0_and_the_comment_in_ps_3_0():
    b = Builder()
    a, x, y = b.input("a", 1), b.input("x", 4), b.input("y", 4)
    b.emit("texkill", x)
    b.output(b.emit("lrp", a, x, y, width=4))
    c20, c30 = count(b.program, "ps_2_0"), count(b.program, "ps_3_0")
    port = 2  # the lrp reads three varyings: two are moved into temps first (input-port rule)
    assert (c20.arithmetic, c20.texture) == (2 + 1 + port, 1)  # lrp + mov oC0
    assert (c30.arithmetic, c30.texture) == (1 + 1 + 1 + port, 0)  # lrp, texkill, and one more: lrp into oC0 is add + mad


def test_abs_modifier_is_free_only_in_ps_3_0():
    b = Builder()
    x = b.input("x", 4)
    y = b.emit("add", ir.Src(x, abs=True), 1.0, width=4)
    b.output(b.emit("mul", y, ir.Src(x, abs=True), width=4))
    assert count(b.program, "ps_2_0").arithmetic - count(b.program, "ps_3_0").arithmetic == 1 + 1  # abs + mov oC0


def test_outputs_and_stores_of_uncomputed_values_need_a_mov_in_ps_3_0():
    b = Builder()
    b.output(b.input("color", 4))
    assert count(b.program, "ps_3_0").arithmetic == 1
    b2 = Builder()
    b2.output(b2.emit("vec", b2.emit("mul", b2.input("c", 3), 2.0, width=3), 1.0, width=4))
    assert count(b2.program, "ps_3_0").arithmetic == 2  # mul + mov of the literal .w


def _fog_tail(texel_also_read_by: str) -> ir.Program:
    """es100_fog's end: ``vec4(<op>(f, texel.rgb, fog), texel.a)`` written to color0."""
    b = Builder()
    f, fog = b.input("f", 1), b.uniform("fog", 3)
    texel = b.tex("colorMap", b.input("uv", 2))
    rgb = b.emit(texel_also_read_by, f, swz(texel, "xyz"), fog, width=3)
    b.output(b.emit("vec", rgb, swz(texel, "w"), width=4))
    return b.program


def test_a_vec_piece_still_read_elsewhere_is_moved_unless_its_reader_overwrites_it():
    # lrp r2.xyz, r1.x, r0, c1; mov r2.w, r0.w; mov oC0, r2 (es100_fog ps_2_0): the texel is
    # read by the lrp and the vec, and a lrp does not write over its source
    lrp = _fog_tail("lrp")
    assert count(lrp, "ps_2_0").arithmetic == 2 + 1 + 1
    # mad r0.xyz, r1.x, r0, c1 writes over the texel's .xyz and leaves .w in place: no mov
    mad = _fog_tail("mad")
    assert count(mad, "ps_2_0").arithmetic == 1 + 1
    # ps_3_0 writes each piece to oC0: mov oC0.w, r1.w, and the lrp becomes add + mad oC0.xyz
    assert count(lrp, "ps_3_0").arithmetic == 1 + 1 + 1
    assert count(mad, "ps_3_0").arithmetic == 1


def test_a_vec_piece_read_by_two_other_pieces_is_moved():
    # dp2add r0.x, r1, ...; dp2add r0.y, r1, ...; mov r0.z, r1.z (v110_matrix_ops ps_2_0)
    b = Builder()
    v = b.emit("mul", b.input("a", 3), b.input("b", 3), width=3)
    x = b.emit("dp2add", swz(v, "xy"), ir.const(0.8, 0.6), 0.0, width=1)
    y = b.emit("dp2add", swz(v, "xy"), ir.const(-0.6, 0.8), 0.0, width=1)
    b.output(b.emit("vec", x, y, swz(v, "z"), width=3))
    assert count(b.program, "ps_3_0").arithmetic == 1 + 1 + 2 * 2 + 1  # + the mul's second varying, moved


def test_const_tables_at_one_index_share_one_select_chain_and_cost_no_stores():
    """v330_pom_soft_shadow: two const float[7] read at k are one chain of 7 vec2 cmps."""
    def program(tables: int) -> ir.Program:
        b = Builder()
        arrays = [ir.Local(f"t{n}", 1, array=7) for n in range(tables)]
        b.program.locals += arrays
        for table in arrays:
            for k in range(7):
                b.emit("store", float(k + 1), float(k), local=table)
        k = b.input("k", 1)
        loads = [b.emit("load", k, width=1, local=table) for table in arrays]
        total = loads[0]
        for other in loads[1:]:
            total = b.emit("add", total, other, width=1)
        b.output(total)
        return b.program

    one, two = count(program(1), "ps_3_0").arithmetic, count(program(2), "ps_3_0").arithmetic
    assert one == 7 + 2 + 1 + 1  # 7 cmp, add per 4 positions, mov of the index, mov oC0 of a load
    assert two == one - 1 + 1  # no new chain; the add is computed, so no mov oC0
    varied = program(1)
    varied.body.items[0].args = (ir.Src(varied.body.items[-2].result), ir.const(0.0))  # a run-time value
    assert count(varied, "ps_3_0").arithmetic > one


def test_float_constants_pack_distinct_literals_four_per_register():
    b = Builder()
    x = b.input("x", 4)
    m = b.uniform("m", 3, registers=3)
    for lit in (1.0, 2.0, 3.0, 4.0, 5.0, 2.0):
        x = b.emit("mul", x, lit, width=4)
    b.output(b.emit("add", x, swz(m, "xyzx"), width=4))  # all three rows of the mat3 column
    c = count(b.program, "ps_2_0")
    assert (c.uniform_registers, c.literal_registers, c.float_constants) == (3, 2, 5)


def test_frag_coord_is_vpos_in_ps_3_0_and_refused_before():
    b = Builder()
    pos = b.input("gl_FragCoord", 4, builtin="frag_coord")
    b.output(b.emit("mul", swz(pos, "xyxy"), b.input("uv", 4), width=4))
    assert count(b.program, "ps_3_0").inputs == 1
    with pytest.raises(SmcheckError) as refused:
        count(b.program, "ps_2_0")
    assert refused.value.diagnostics[0].code == "X4502"


def test_frag_coord_z_and_w_are_refused_in_ps_3_0():
    """Microsoft: ``error X5631: z or w components of vPos register are not available``."""
    b = Builder()
    pos = b.input("gl_FragCoord", 4, builtin="frag_coord")
    b.output(b.emit("mul", swz(pos, "zzzz"), b.input("uv", 4), width=4))
    with pytest.raises(SmcheckError) as refused:
        count(b.program, "ps_3_0")
    assert refused.value.diagnostics[0].code == "X5631"


def test_ps_2_0_slot_limits_are_reported():
    b = Builder()
    x = b.input("x", 4)
    for _ in range(64):
        x = b.emit("add", x, 1.0, width=4)
    b.output(x)
    c = count(b.program, "ps_2_0")
    assert c.arithmetic == 65
    violation = {v.key: v for v in fits(c, "ps_2_0")}["arithmetic"]
    assert (violation.used, violation.limit) == (65, 64)
    assert fits(c, "ps_2_b") == []  # one 512-slot pool


def test_costliest_lines_rank_by_slots_then_line():
    b = Builder()
    v = b.input("v", 3)
    n = b.emit("nrm", v, width=3, line=7)
    s = b.emit("add", n, 1.0, width=3, line=3)
    s = b.emit("mul", s, b.emit("pow", swz(v, "x"), 2.0, width=1, line=9), width=3, line=3)
    b.output(s)
    lines = count(b.program, "ps_3_0").costliest_lines()
    assert [(line, slots) for _, line, slots in lines] == [(7, 3), (9, 3), (3, 2)]


def test_if_else_costs_and_worst_case_path():
    b = Builder()
    x = b.input("x", 1)
    node = ir.If(ir.Src(x), ir.Block(), ir.Block(), span=Span(FILE, 50, 1))
    b.program.body.items.append(node)
    b.blocks.append(node.then)
    y = b.emit("mul", x, 3.0, width=1)
    y = b.emit("mul", y, 3.0, width=1)
    b.blocks[-1] = node.otherwise
    b.emit("add", x, 1.0, width=1)
    b.blocks.pop()
    b.output(x)
    c = count(b.program, "ps_3_0")
    assert c.total == 3 + 1 + 1 + 2 + 1 + 1  # if, else, endif, then, else, output mov
    assert c.executed_max == 5 + 2 + 1


def test_unknown_trip_count_is_bounded_by_255_in_ps_3_0():
    b = Builder()
    acc = b.local("acc", 1)
    b.emit("store", 0.0, local=acc)
    with b.loop():
        a = b.emit("load", width=1, local=acc)
        b.break_if(b.emit("slt", a, 0.5, width=1))
        b.emit("store", b.emit("add", a, 1.0, width=1), local=acc)
    b.output(b.emit("load", width=1, local=acc))
    c = count(b.program, "ps_3_0")
    assert c.executed_max == 1 + 3 + 255 * (3 + 1 + 2) + 1
    assert count(b.program, "ps_2_0").executed_max is None  # no loops in ps_2_0: no bound


# ---------------------------------------------------------------- registers
def test_a_value_read_in_a_loop_is_live_through_the_whole_loop():
    def program(read_in_loop: bool) -> ir.Program:
        b = Builder()
        x = b.input("x", 4)
        kept = b.emit("mul", x, 2.0, width=4)
        acc = b.local("acc", 4)
        b.emit("store", x, local=acc)
        with b.loop(trip_count=4):
            a = b.emit("load", width=4, local=acc)
            t = b.emit("add", a, kept if read_in_loop else 1.0, width=4)
            u = b.emit("mul", t, t, width=4)
            b.emit("store", u, local=acc)
        b.output(b.emit("add", b.emit("load", width=4, local=acc), kept, width=4))
        return b.program

    assert allocate(program(True)).registers == 3  # kept, acc, t/u
    assert allocate(program(False)).registers == 3  # kept is live to the end anyway
    assert count(program(True), "ps_3_0").temps == 3


def test_components_pack_into_shared_registers():
    b = Builder()
    xs = [b.emit("mul", b.input(f"v{i}", 1), 2.0, width=1) for i in range(4)]
    total = xs[0]
    for x in xs[1:]:
        total = b.emit("add", total, x, width=1)
    b.output(total)
    assert allocate(b.program).registers == 1


def test_ps_2_0_texture_results_take_a_whole_register_at_the_fetch():
    b = Builder()
    uv = b.input("uv", 2)
    keep = [b.emit("mul", uv, float(i + 2), width=2) for i in range(2)]  # one register, full
    t = b.tex("s", uv)
    b.output(b.emit("add", b.emit("add", keep[0], keep[1], width=2), swz(t, "x"), width=2))
    assert allocate(b.program, texture_write_full=False).registers == 2
    assert allocate(b.program, texture_write_full=True).registers == 2
    b2 = Builder()
    uv2 = b2.input("uv", 2)
    k = b2.emit("mul", uv2, 2.0, width=2)
    t2 = b2.tex("s", uv2)
    b2.output(b2.emit("add", k, swz(t2, "xy"), width=2))
    assert allocate(b2.program, texture_write_full=False).registers == 1
    assert allocate(b2.program, texture_write_full=True).registers == 2


def test_ps_2_0_texture_coordinates_sit_at_x_of_their_own_register():
    """texld r1, r0 reads r0.xy unswizzled: two live 2-wide coordinates cannot share r0.xy / r0.zw."""
    b = Builder()
    uv = b.input("uv", 2)
    coords = [b.emit("mul", uv, float(i + 2), width=2) for i in range(2)]
    texels = [b.tex("s", c) for c in coords]
    mixed = b.emit("add", coords[0], coords[1], width=2)  # both coordinates outlive their fetches
    b.output(b.emit("add", mixed, b.emit("add", swz(texels[0], "xy"), swz(texels[1], "xy"), width=2), width=2))
    free = allocate(b.program, texture_write_full=False)
    anchored = allocate(b.program, texture_write_full=True)
    assert free.placement[coords[0]][0] == free.placement[coords[1]][0]  # r0.xy and r0.zw
    assert [anchored.placement[c][1] for c in coords] == [(0, 1), (0, 1)]
    assert anchored.placement[coords[0]][0] != anchored.placement[coords[1]][0]
    assert free.registers == 2 and anchored.registers == 4  # + two whole texld destinations


def _counts_of(source, profile):
    from smcheck.pipeline import compile_program
    from smcheck.frontend.load import compile_source

    fe = compile_source(source, "t.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    return count(compile_program(fe, profile), profile)


def test_two_constant_registers_in_one_instruction_cost_a_mov():
    decls = "#version 120\nuniform vec3 a; uniform vec3 b; varying float t;\n"
    one = _counts_of(decls + "void main() { gl_FragColor = vec4(a * t + vec3(t), 1.0); }", "ps_3_0")
    two = _counts_of(decls + "void main() { gl_FragColor = vec4(a * t + b, 1.0); }", "ps_3_0")
    assert two.arithmetic == one.arithmetic + 1  # mad reads c0 and c1: fxc movs one first


def test_ps30_counted_loop_counter_is_free_like_rep():
    # a fetch keeps the loop a rep (fxc unrolls arithmetic loops: flowrules)
    loop = ("#version 120\nvarying float t; uniform sampler2D tex;\nvoid main() { float s = 0.0;\n"
            "for (int i = 0; i < 8; ++i)\n{ s += texture2D(tex, vec2(t)).x * BODY; }\ngl_FragColor = vec4(s); }")
    plain = _counts_of(loop.replace("BODY", "2.0"), "ps_3_0")
    uses_i = _counts_of(loop.replace("BODY", "float(i)"), "ps_3_0")
    assert plain.line_slots[("t.frag", 4)] == 5  # rep + endrep; no compare, break or add for i
    assert uses_i.line_slots[("t.frag", 4)] == 5 + 2  # a float copy of i: its initial mov and one add


# ---------------------------------------------------------------- ps_3_0 loops as fxc writes them
def counted_march(bound: str, tested_component: str = "x") -> ir.Program:
    """``for (int i = 0; i < n; ++i) { if (h >= 0.5) break; h = texture(s, uv).<c>; }``.

    ``bound`` is 'literal', 'uniform' or 'computed' (n = floor of a varying: no integer register).
    """
    b = Builder()
    uv = b.input("uv", 2)
    if bound == "literal":
        n = ir.const(16.0)
    elif bound == "uniform":
        n = b.uniform("n", 1)
    else:
        n = b.emit("frc", swz(uv, "x"), width=1)
    h, i = b.local("h", 1), b.local("i", 1)
    b.emit("store", swz(b.tex("s", uv), tested_component), local=h)
    b.emit("store", 0.0, local=i)
    with b.loop(max_trips=16):
        b.break_if(b.emit("sge", b.emit("load", width=1, local=i), n, width=1))
        b.break_if(b.emit("sge", b.emit("load", width=1, local=h), 0.5, width=1))
        b.emit("store", swz(b.tex("s", uv), tested_component), local=h)
    loop = b.program.body.items[-1]
    loop.continuing.items = []
    b.blocks.append(loop.continuing)
    b.emit("store", b.emit("add", b.emit("load", width=1, local=i), 1.0, width=1), local=i)
    b.blocks.pop()
    b.output(b.emit("load", width=1, local=h))
    return b.program


def test_a_computed_loop_bound_pays_a_float_counter_and_splits_the_other_exit():
    # fxc (v130_steep_textureLod): rep 255; init mov; per trip mov of the bound, break_ge, add;
    # the second exit becomes if_ge / break / endif (5) instead of break_comp (3).
    register = count(counted_march("uniform"), "ps_3_0").total
    computed = count(counted_march("computed"), "ps_3_0").total
    frc = 1
    counter = 1 + 1 + 3 + 1  # init mov, bound mov, break_ge, add
    assert computed - register == frc + counter + (5 - 3)
    assert count(counted_march("literal"), "ps_3_0").total == register


def test_a_carried_fetch_tested_in_w_is_moved_every_trip():
    # ps30/steep_parallax: mov r2.z, r3.w before the loop, mov r2.z, r4.w in it; a .x stays put.
    x, w = counted_march("literal", "x"), counted_march("literal", "w")
    assert count(w, "ps_3_0").total == count(x, "ps_3_0").total + 1
    trips = 16
    assert count(w, "ps_3_0").executed_max - count(x, "ps_3_0").executed_max == trips


def test_steep_loop_matches_the_comment_line_with_the_entry_mov():
    assert count(steep_loop(), "ps_3_0").total == 38  # mov r4.x, r3.x before rep i0


def _dependence_orders(items: list[ir.Inst], seed: int) -> list[list[ir.Inst]]:
    """A few orderings of ``items`` that keep every instruction after what it reads (and a
    local's accesses in program order): the original, latest-ready-first, and seeded shuffles."""
    import random

    producer = {i.result: i for i in items if i.result is not None}
    needs = {}
    last_access = {}
    for inst in items:
        deps = {id(producer[a.ref]) for a in inst.args if isinstance(a.ref, ir.Value) and a.ref in producer}
        local = inst.attrs.get("local")
        if local is not None:
            if id(local) in last_access:
                deps.add(id(last_access[id(local)]))
            last_access[id(local)] = inst
        needs[id(inst)] = deps

    def order(pick) -> list[ir.Inst]:
        done, out = set(), []
        while len(out) < len(items):
            ready = [i for i in items if id(i) not in done and needs[id(i)] <= done]
            chosen = pick(ready)
            done.add(id(chosen))
            out.append(chosen)
        return out

    rng = random.Random(seed)
    return [list(items), order(lambda ready: ready[-1])] + [order(rng.choice) for _ in range(4)]


def _compiled_items(path: str, profile: str) -> list[ir.Inst]:
    from pathlib import Path

    from smcheck.pipeline import compile_program
    from smcheck.frontend.load import load_shader

    program = compile_program(load_shader(Path(__file__).resolve().parents[1] / path), profile)
    assert all(isinstance(i, ir.Inst) for i in program.body.items)  # ps_2_x: straight-line code
    return program.body.items


@pytest.mark.parametrize("path, pressure_varies", [("shaders/ps20/steep_parallax_fallback.frag", True),
                                                    ("shaders/ps20/parallax_offset_limit.frag", False),
                                                    ("tests/corpus/valid/v110_noise3d.frag", True)])
def test_straight_line_temps_match_allocate_on_reorderings(path, pressure_varies):
    from smcheck.d3d9.regalloc import StraightLineTemps

    items = _compiled_items(path, "ps_2_0")
    temps = StraightLineTemps(items, texture_write_full=True)
    counts = []
    for order in _dependence_orders(items, seed=len(items)):
        expected = allocate(ir.Program(ir.Block(order)), texture_write_full=True).registers
        assert temps.registers(order) == expected
        counts.append(expected)
    assert len(set(counts)) > 1 or not pressure_varies  # the orderings do reach different counts


def test_straight_line_temps_match_allocate_with_locals_and_arrays():
    from smcheck.d3d9.regalloc import StraightLineTemps

    b = Builder()
    uv = b.input("uv", 2)
    scalar, table = b.local("s", 1), ir.Local("t", 4, array=2)
    b.program.locals.append(table)
    texel = b.tex("map", uv)
    b.emit("store", swz(texel, "x"), local=scalar)
    b.emit("store", texel, 1.0, local=table)
    other = b.tex("map", b.emit("mul", uv, 2.0, width=2))
    loaded = b.emit("load", width=1, local=scalar)
    row = b.emit("load", 1.0, width=4, local=table)
    b.output(b.emit("mad", row, loaded, other, width=4))
    items = b.program.body.items
    for texture_write_full in (False, True):
        temps = StraightLineTemps(items, texture_write_full=texture_write_full)
        for order in _dependence_orders(items, seed=7):
            assert temps.registers(order) == allocate(ir.Program(ir.Block(order)), texture_write_full).registers
