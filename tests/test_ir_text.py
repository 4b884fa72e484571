"""The IR text parser (``smcheck.ir.text``) is the inverse of the stable printer.

Every golden IR file and the IR of every shipped and corpus shader, before the passes and after
each profile's pipeline, reads back into a Program that prints the same text, passes the IR
checker and has the tables the compiler built (as far as the text shows them).  Bad text is a
located ``<ir>:line:col: error``.
"""

from pathlib import Path

import pytest

from smcheck.diagnostics import SmcheckError
from smcheck.frontend.load import load_shader
from smcheck.ir.lower import lower_program
from smcheck.ir.nodes import Program, format_program, instructions
from smcheck.ir.text import parse_program
from smcheck.ir.verify import verify_program
from smcheck.pipeline import compile_program

ROOT = Path(__file__).resolve().parent.parent
GOLDEN_IR = sorted((ROOT / "tests/golden/ir").rglob("*.txt"))
SHADERS = sorted(ROOT.glob("shaders/ps*/*.frag")) + sorted((ROOT / "tests/corpus/valid").glob("*.frag"))
PROFILES = ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")


def _rel(path: Path) -> str:
    return str(path.relative_to(ROOT))


@pytest.mark.parametrize("path", GOLDEN_IR, ids=_rel)
def test_golden_ir_reads_back_to_the_same_text(path):
    text = path.read_text(encoding="utf-8")
    program = parse_program(text, _rel(path))
    assert format_program(program, stable=True) + "\n" == text
    verify_program(program, after="parse")


def _programs(path: Path):
    """(label, Program) for the lowered IR and each profile's compiled IR (profiles that refuse the shader skipped)."""
    frontend = load_shader(path)
    if not frontend.ok or frontend.unit is None:
        pytest.skip("the front end refuses it (tests/test_corpus.py covers why)")
    try:
        yield "lowered", lower_program(frontend.unit, str(path))
    except SmcheckError:
        return  # refused by the lowering: no profile compiles it
    for profile in PROFILES:
        try:
            yield profile, compile_program(frontend, profile)
        except SmcheckError:
            continue  # e.g. a loop ps_2_0 cannot unroll


@pytest.mark.parametrize("path", SHADERS, ids=_rel)
def test_shader_ir_reads_back_with_its_tables(path):
    for label, compiled in _programs(path):
        text = format_program(compiled, stable=True)
        parsed = parse_program(text, f"{path.name}.{label}")
        assert format_program(parsed, stable=True) == text, label
        verify_program(parsed, after="parse", flow_control=True)
        _assert_same_tables(parsed, compiled, label)


def _assert_same_tables(parsed: Program, compiled: Program, label: str) -> None:
    """The tables agree on everything the instructions show (unread entries have no text)."""
    for name, varying in parsed.inputs.items():
        assert (varying.width, varying.builtin) == (compiled.inputs[name].width, compiled.inputs[name].builtin), label
    assert parsed.outputs == compiled.outputs, label
    assert parsed.samplers.keys() <= compiled.samplers.keys(), label
    for name, sampler in parsed.samplers.items():
        assert sampler.dim == compiled.samplers[name].dim, label
    for name, uniform in parsed.uniforms.items():
        assert uniform.width == compiled.uniforms[name].width, label
        assert uniform.registers <= compiled.uniforms[name].registers, label  # only the registers read
    used = dict.fromkeys(i.attrs["local"] for i in instructions(compiled.body) if "local" in i.attrs)  # print order
    assert [(x.name, x.width, x.array) for x in parsed.locals] == [(x.name, x.width, x.array) for x in used], label


def test_tables_are_rebuilt_from_the_instructions():
    program = parse_program("""\
%1:2 = input name=uv
%2:4 = texld dim=cube, sampler=sky, (0.5, 0.5, 1.0)
%3:3 = uniform name=m, register=2
store local=$w.4, 0.25, 3.0
store local=$c.5, mask=.y, %1.x
%6:1 = load local=$w.4, %1.x
output target=color1, %2
""")
    assert program.inputs["uv"].width == 2
    assert program.samplers["sky"].dim == "cube"
    assert (program.uniforms["m"].width, program.uniforms["m"].registers) == (3, 3)
    assert [(local.name, local.width, local.array) for local in program.locals] == [("w", 1, 4), ("c", 2, None)]
    assert program.outputs == {"color1": 4}


def test_sources_keep_their_modifiers_and_instructions_their_flags():
    program = parse_program("%1:3 = input name=n\n%2:1 = dp3_sat_pp -|%1.zyx|, (1.0, -0.5, 0.25)\n"
                            "output target=color0, %2")
    dp3 = program.body.items[1]
    assert (dp3.op, dp3.sat, dp3.partial) == ("dp3", True, True)
    a, b = dp3.args
    assert (a.swizzle, a.neg, a.abs) == ((2, 1, 0), True, True)
    assert b.ref.values == (1.0, -0.5, 0.25)
    assert dp3.span is not None and (dp3.span.line, dp3.span.column) == (2, 1)


def test_constants_read_back_as_the_printer_writes_them():
    text = ("%1:1 = input name=h\n%2:4 = add %1, (-0.0, 1e-05, 1e+16, 0.09090909090909091)\n"
            "%3:1 = max %1, -inf\n%4:2 = vec nan, inf\n%5:1 = mul -|%1|, --2.5")
    assert format_program(parse_program(text), stable=True) == text


def test_structure_nests_and_indentation_is_free():
    text = "%1:1 = input name=h\nloop max=3 {\nif %1 {\nbreak\n} else {\nreturn\n}\n} continuing {\ncontinue\n}"
    program = parse_program(text)
    printed = format_program(program, stable=True)
    assert printed.splitlines()[3] == "    break"
    assert format_program(parse_program(printed), stable=True) == printed


@pytest.mark.parametrize("text, error", [
    ("%1:2 = input name=uv\n%2:2 = mul %1, %3", "<ir>:2:16: error: %3 is not defined above"),
    ("%1:2 = inpt name=uv", "<ir>:1:8: error: unknown op 'inpt'"),
    ("%1:1 = input name=u\n%1:1 = input name=v", "<ir>:2:1: error: %1 is defined twice"),
    ("}", "<ir>:1:1: error: '}' closes nothing"),
    ("loop {\n  break", "<ir>:1:1: error: 'loop' block is never closed with '}'"),
    ("if 1.0 {\n} continuing {\n}", "<ir>:2:1: error: '} continuing {' without an open 'loop' body"),
    ("loop {\n} else {\n}", "<ir>:2:1: error: '} else {' without an open 'if' block"),
    ("%1:2 = add (1.0, x), 1.0", "<ir>:1:18: error: expected a number, got 'x'"),
    ("%1:2 = input", "<ir>:1:1: error: 'input' needs the attribute name="),
    ("%1:2 = input name=uv\n  %2:4 = texld sampler=s, %1", "<ir>:2:3: error: 'texld' needs the attribute dim="),
    ("store local=$a.1, 1.0\nstore local=$b.1, 1.0", "<ir>:2:13: error: $a.1 and $b.1 share the number 1"),
    ("%1:2 = input name=uv\n%2:2 = add %1 %1", "<ir>:2:12: error: expected a source"),
    ("%1:1 = add 1.0, , 2.0", "<ir>:1:17: error: expected a source"),
    ("   %1:1 = add 1.0, -|%9.x|", "<ir>:1:22: error: %9 is not defined above"),
    ("loop trips=x {", "<ir>:1:1: error: expected 'loop [trips=N] [max=N] {'"),
])
def test_bad_text_is_a_located_error(text, error):
    with pytest.raises(SmcheckError) as caught:
        parse_program(text)
    assert str(caught.value).startswith(error)
