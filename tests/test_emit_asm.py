"""D3D9 assembly emission: golden listings, ps_2_0 legality rules, and Microsoft's verdict on them.

The hand-built programs mirror Microsoft's listings (a), (b), (c) of the reference compiler's test
shaders (tests/test_cost.py; docs/references.md section 5).  ``tests/golden/asm/validated.json`` is
written by ``benchmarks/asm_validate.py``, which ran every listing through Microsoft's assembler and
validator; CI has no Wine, so the last test checks that recorded verdict against today's code.
"""

from __future__ import annotations

import hashlib
import json
import re
from pathlib import Path

import pytest

import irbuild
from irbuild import swz
from smcheck.ir import nodes as ir
from smcheck.d3d9.cost import count
from smcheck.diagnostics import SmcheckError
from smcheck.d3d9.emit_asm import SM2_SWIZZLES, emit_asm, legalisation_slots, listing_temps

ROOT = Path(__file__).resolve().parent.parent
VALIDATED = ROOT / "tests" / "golden" / "asm" / "validated.json"
FILE = "hand.frag"


def Builder() -> irbuild.Builder:
    """IR built by hand, with its spans in this file's FILE."""
    return irbuild.Builder(FILE)


def normal_map() -> ir.Program:
    """(a): color = tex(colorMap, uv) * sat(dot(normalize(tex(normalMap, uv).xyz*2-1), normalize(L)))."""
    b = Builder()
    uv, light = b.input("uv", 2), b.input("L", 3)
    t0 = b.tex("normalMap", uv)
    n = b.emit("nrm", b.emit("mad", swz(t0, "xyz"), 2.0, -1.0, width=3), width=3)
    d = b.emit("dp3", n, b.emit("nrm", light, width=3), width=1, sat=True)
    b.output(b.emit("mul", b.tex("colorMap", uv), d, width=4))
    return b.program


def parallax() -> ir.Program:
    """(b): a height read, then two reads at the offset uv."""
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
    """(c) after mem2reg: a prelude, a 60-trip loop left by a compare-break, a final read."""
    b = Builder()
    uv, view = b.input("uv", 2), b.input("V", 3)
    height_scale = b.uniform("heightScale", 1)
    vn = b.emit("nrm", view, width=3)
    dx, dy = b.emit("dsx", uv, width=2), b.emit("dsy", uv, width=2)
    z = b.emit("mov", swz(vn, "z"), width=1, sat=True)
    steps = b.emit("mad", z, -52.0, 60.0, width=1)
    floor_steps = b.emit("add", steps, ir.Src(b.emit("frc", b.emit("mul", z, -52.0, width=1), width=1), neg=True),
                         width=1)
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


def swizzled_sum() -> ir.Program:
    """color = vec4(a.wx + b.yz, ...): a .wx read that ps_2_0's fixed swizzles cannot express in one go."""
    b = Builder()
    uv = b.input("uv", 2)
    t0, t1 = b.tex("s0", uv), b.tex("s1", uv)
    total = b.emit("add", swz(t0, "wxyz"), t1, width=4)
    b.output(total)
    return b.program


def two_inputs_and_constants() -> ir.Program:
    """Read ports: one instruction reading two t# and two different c# registers."""
    b = Builder()
    uv, view = b.input("uv", 2), b.input("V", 2)
    k, m = b.uniform("k", 2), b.uniform("m", 2)
    s = b.emit("mad", uv, k, view, width=2)
    t = b.emit("mad", s, m, k, width=2)
    b.output(b.tex("s0", t))
    return b.program


def swapped_coordinate() -> ir.Program:
    """texture(s0, uv.yx * 2.0): a .yx read, which no ps_2_0 swizzle gives in one instruction."""
    b = Builder()
    uv = b.input("uv", 2)
    b.output(b.tex("s0", b.emit("mul", swz(uv, "yx"), 2.0, width=2)))
    return b.program


HAND_BUILT = {
    "normal_map": (normal_map, ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")),
    "parallax": (parallax, ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")),
    "steep_loop": (steep_loop, ("ps_3_0",)),
    "swizzled_sum": (swizzled_sum, ("ps_2_0", "ps_2_a", "ps_3_0")),
    "ports": (two_inputs_and_constants, ("ps_2_0", "ps_3_0")),
    "swapped_coordinate": (swapped_coordinate, ("ps_2_0", "ps_2_a")),
}


def instructions(text: str) -> list[str]:
    skip = ("ps_", "def", "dcl", "//")
    return [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.strip().startswith(skip)]


# ---------------------------------------------------------------- golden listings
@pytest.mark.parametrize("name,profile", [(n, p) for n, (_, ps) in HAND_BUILT.items() for p in ps])
def test_hand_built_listing_matches_golden(golden, name, profile):
    golden(f"asm/{name}.{profile}.asm", emit_asm(HAND_BUILT[name][0](), profile))


SHIPPED = [("ps20/normal_map", "ps_2_0"), ("ps20/normal_map", "ps_3_0"), ("ps20/parallax_offset_limit", "ps_2_0"),
           ("ps20/parallax_offset_limit", "ps_2_b"), ("ps30/steep_parallax", "ps_3_0")]


@pytest.mark.parametrize("shader,profile", SHIPPED)
def test_shipped_shader_listing_matches_golden(golden, shader, profile):
    from smcheck.pipeline import compile_program
    from smcheck.frontend.load import load_shader

    program = compile_program(load_shader(ROOT / "shaders" / f"{shader}.frag"), profile)
    text = emit_asm(program, profile)
    c = count(program, profile)
    assert f"// smcheck: {c.total} slots ({c.texture} texture, {c.arithmetic} arithmetic)" in text
    golden(f"asm/shipped_{shader.split('/')[1]}.{profile}.asm", text)


def test_listing_a_is_microsofts_instruction_sequence():
    text = emit_asm(normal_map(), "ps_2_0")
    ops = [ln.split()[0] for ln in instructions(text)]
    assert ops == ["texld", "mad", "nrm", "nrm", "dp3_sat", "texld", "mul", "mov"]
    assert "def c0, -1, 2, 0, 0" in text
    assert text.splitlines()[-1] == "// smcheck: 12 slots (2 texture, 10 arithmetic)"
    assert listing_temps(text) == count(normal_map(), "ps_2_0").temps


def test_ps_3_0_writes_the_output_register_directly():
    text = emit_asm(normal_map(), "ps_3_0")
    assert "mul oC0, " in text and "mov oC0" not in text
    assert [ln for ln in text.splitlines() if ln.startswith("dcl_texcoord")] == \
        ["dcl_texcoord v0.xy", "dcl_texcoord1 v1.xyz"]


def test_steep_loop_uses_rep_and_break_comp_and_writes_locals_in_place():
    text = emit_asm(steep_loop(), "ps_3_0")
    body = instructions(text)
    assert "defi i0, 60, 0, 0, 0" in text
    assert body.count("rep i0") == 1 and body.count("endrep") == 1
    assert any(ln.startswith("break_ge ") for ln in body)
    assert not any(ln.startswith(("sge", "if")) for ln in body)  # the compare folded into the break
    assert legalisation_slots(text) == 0  # every store landed in the local's register
    c = count(steep_loop(), "ps_3_0")
    assert text.splitlines()[-1] == f"// smcheck: {c.total} slots (3 texture, {c.arithmetic} arithmetic)"


# ---------------------------------------------------------------- ps_2_0 legality
SWIZZLE = re.compile(r"\.([xyzw]{1,4})\b")


def _expanded(sw: str) -> tuple[int, ...]:
    sw = sw + sw[-1] * (4 - len(sw))
    return tuple("xyzw".index(c) for c in sw)


@pytest.mark.parametrize("name", ["normal_map", "parallax", "swizzled_sum", "ports", "swapped_coordinate"])
def test_ps_2_0_source_swizzles_are_the_allowed_ones(name):
    for line in instructions(emit_asm(HAND_BUILT[name][0](), "ps_2_0")):
        operands = line.split(None, 1)[1].split(", ")[1:]
        for operand in operands:
            found = SWIZZLE.search(operand)
            if found:
                assert _expanded(found.group(1)) in SM2_SWIZZLES, line


def test_illegal_swizzle_is_split_in_ps_2_0_but_not_in_ps_2_a():
    sm2 = emit_asm(swapped_coordinate(), "ps_2_0")
    assert [ln for ln in instructions(sm2) if ln.startswith("mul")] == ["mul r0.x, t0.y, c0.x", "mul r0.y, t0.x, c0.x"]
    assert legalisation_slots(sm2) == 1
    sm2a = emit_asm(swapped_coordinate(), "ps_2_a")
    assert [ln for ln in instructions(sm2a) if ln.startswith("mul")] == ["mul r0.xy, t0.yx, c0.x"]
    assert legalisation_slots(sm2a) == 0


def test_a_rotating_swizzle_onto_its_own_register_goes_through_a_copy():
    # r0 = r0.wxyz + r1: split instructions would overwrite components later ones read
    text = emit_asm(swizzled_sum(), "ps_2_0")
    adds = [ln for ln in instructions(text) if ln.startswith("add")]
    assert len(adds) == 1 and not re.search(r"r0\.", adds[0].split(", ", 1)[1])
    assert "swizzle cycle" in text
    assert legalisation_slots(emit_asm(swizzled_sum(), "ps_2_a")) == 0


def test_only_mov_writes_oC0_in_sm2_and_texld_reads_plain_registers():
    for name in ("normal_map", "parallax", "ports"):
        for line in instructions(emit_asm(HAND_BUILT[name][0](), "ps_2_0")):
            op, rest = line.split(None, 1)
            if "oC0" in rest:
                assert op == "mov" and re.fullmatch(r"oC0, r\d+", rest), line
            if op == "texld":
                assert re.fullmatch(r"r\d+, [rt]\d+, s\d+", rest), line


def test_read_ports_move_the_second_input_and_constant_into_temps():
    text = emit_asm(two_inputs_and_constants(), "ps_2_0")
    for line in instructions(text):
        regs = re.findall(r"\b([ct]\d+)", line.split(None, 1)[1])
        assert len({r for r in regs if r[0] == "t"}) <= 1, line
        assert len({r for r in regs if r[0] == "c"}) <= 1, line
    assert "mov r1.xy, c0" in text  # the second constant register goes through a temp ...
    assert "input port" not in text and legalisation_slots(text) == 0  # ... both of which cost.py charges
    # the computed coordinate is moved nowhere: it is already a plain r#
    assert "texld coordinate" not in text


def test_compare_helpers_expand_to_add_and_cmp():
    b = Builder()
    uv = b.input("uv", 2)
    lt = b.emit("slt", swz(uv, "x"), swz(uv, "y"), width=1)
    eq = b.emit("seq", swz(uv, "x"), 0.5, width=1)
    b.output(b.emit("vec", lt, eq, 0.0, 1.0, width=4))
    sm2 = [ln.split()[0] for ln in instructions(emit_asm(b.program, "ps_2_0"))]
    sm3 = [ln.split()[0] for ln in instructions(emit_asm(b.program, "ps_3_0"))]
    assert sm2[:5] == ["add", "cmp", "add", "mul", "cmp"]
    assert sm3[:4] == ["add", "cmp", "add", "cmp"]
    assert "-r" in emit_asm(b.program, "ps_3_0").split("cmp")[2] and "_abs" in emit_asm(b.program, "ps_3_0")


def test_dynamic_local_index_is_a_located_error():
    b = Builder()
    uv = b.input("uv", 2)
    arr = ir.Local("a", 1, array=4)
    b.program.locals.append(arr)
    b.emit("store", 1.0, 0.0, local=arr)
    value = b.emit("load", swz(uv, "x"), width=1, local=arr)
    b.output(b.emit("vec", value, value, value, value, width=4))
    with pytest.raises(SmcheckError) as err:
        emit_asm(b.program, "ps_3_0")
    assert "hand.frag:" in str(err.value.diagnostics[0].span) and "indexed" in str(err.value.diagnostics[0].message)


# ---------------------------------------------------------------- Microsoft's verdict (recorded)
def program_digest(program: ir.Program) -> str:
    return hashlib.sha256(ir.format_program(program, stable=True).encode()).hexdigest()[:16]


def _entries():
    if not VALIDATED.exists():
        return []
    return json.loads(VALIDATED.read_text())["entries"]


def _assembled():
    return [e for e in _entries() if e["assembles"]]


def test_microsoft_counts_every_listing_as_costs_toml_prices_its_instructions():
    entries = _assembled()
    assert entries, "run benchmarks/asm_validate.py to record Microsoft's counts"
    wrong = [(e["id"], e["microsoft"], e["listing"]) for e in entries
             if (e["microsoft"]["alu"], e["microsoft"]["tex"]) != (e["listing"]["alu"], e["listing"]["tex"])]
    assert wrong == []


def test_smcheck_plus_legalisation_is_microsofts_count_and_never_below_it():
    """ps_2_x: exact.  ps_3_0: smcheck may charge more, never less.

    In ps_3_0 loops cost.py charges the movs fxc spends on loop-carried values (its phi copies);
    this emitter writes those locals in place, so its listing can be cheaper than smcheck says.
    An undercount would mean smcheck says "fits" where Microsoft could refuse: that never happens.
    """
    entries = _assembled()
    assert entries
    for e in entries:
        ms, ours = e["microsoft"], e["smcheck"]
        assert ms["tex"] == ours["tex"], e["id"]
        residual = ms["alu"] - ours["alu"] - e["legalisation_slots"]
        if e["profile"] == "ps_3_0":
            assert residual <= 0, (e["id"], residual)
        else:
            assert residual == 0, (e["id"], residual)


@pytest.mark.parametrize("entry", [e for e in _entries() if e["source"] == "hand-built"], ids=lambda e: e["id"])
def test_recorded_hand_built_listings_are_todays_listings(entry):
    program = HAND_BUILT[entry["shader"]][0]()
    if program_digest(program) != entry["ir_sha256"]:
        pytest.skip("the hand-built IR changed since validation: rerun benchmarks/asm_validate.py")
    text = emit_asm(program, entry["profile"])
    assert hashlib.sha256(text.encode()).hexdigest()[:16] == entry["asm_sha256"], \
        "the emitter changed: rerun benchmarks/asm_validate.py"
    c = count(program, entry["profile"])
    assert (c.arithmetic, c.texture) == (entry["smcheck"]["alu"], entry["smcheck"]["tex"])


@pytest.mark.parametrize("entry", [e for e in _entries() if e["source"] != "hand-built"], ids=lambda e: e["id"])
def test_recorded_shader_listings_still_match(entry):
    from smcheck.pipeline import compile_program
    from smcheck.frontend.load import load_shader

    program = compile_program(load_shader(ROOT / entry["shader"]), entry["profile"])
    if not entry["emitted"]:
        with pytest.raises(SmcheckError):
            emit_asm(program, entry["profile"])
        return
    if program_digest(program) != entry["ir_sha256"]:
        pytest.skip("the IR of this shader changed since validation: rerun benchmarks/asm_validate.py")
    text = emit_asm(program, entry["profile"])
    assert hashlib.sha256(text.encode()).hexdigest()[:16] == entry["asm_sha256"], \
        "same IR, different listing: the emitter changed, rerun benchmarks/asm_validate.py"
    c = count(program, entry["profile"])
    assert (c.arithmetic, c.texture) == (entry["smcheck"]["alu"], entry["smcheck"]["tex"])
