"""Pass tests as text: each ``tests/passes/*.ir`` holds the IR before and after some passes.

A case file::

    # pass: mem2reg, dce            the passes to run, in order, once each (modules of smcheck.ir.passes)
    # profile: ps_3_0               optional (default ps_2_0): the PassContext's profile
    # constant: bumpScale = 0.05    optional, repeatable: a scene's uniform value (a Python literal)
    # Any other comment says what the case shows.
    before:
    %1:2 = input name=uv
    ...
    after:
    %1:2 = input name=uv
    ...

The "before" IR is read with :func:`smcheck.ir.text.parse_program` (errors point into the case
file), checked, run through the passes with the IR checked after each, printed with the stable
printer and compared with "after".  ``pytest --update-golden`` rewrites the "after" block instead.
A case also checks that the passes report a change exactly when the text changes.
"""

from __future__ import annotations

import ast
import difflib
import importlib
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from smcheck.ir.nodes import format_program
from smcheck.ir.passes import context_for
from smcheck.ir.text import parse_program
from smcheck.ir.verify import verify_program

ROOT = Path(__file__).resolve().parent.parent
CASES = sorted((ROOT / "tests/passes").glob("*.ir"))


@dataclass
class Case:
    passes: list[str] = field(default_factory=list)
    profile: str = "ps_2_0"
    constants: dict = field(default_factory=dict)
    before: str = ""
    before_line: int = 0  # file lines above the first "before" line, so parse errors point into the file
    after: str = ""
    head: str = ""  # the file up to and including "after:", kept by --update-golden


def read_case(path: Path) -> Case:
    lines = path.read_text(encoding="utf-8").splitlines()
    if "before:" not in lines or "after:" not in lines:
        raise ValueError(f"{path.name}: needs a 'before:' line and an 'after:' line")
    start, end = lines.index("before:"), lines.index("after:")
    case = Case(before="\n".join(lines[start + 1:end]).strip("\n"), before_line=start + 1,
                after="\n".join(lines[end + 1:]).strip("\n"), head="\n".join(lines[:end + 1]))
    for line in lines[:start]:
        key, _, value = line.removeprefix("#").partition(":")
        key, value = key.strip(), value.strip()
        if key == "pass":
            case.passes = [name.strip() for name in value.split(",")]
        elif key == "profile":
            case.profile = value
        elif key == "constant":
            name, _, literal = value.partition("=")
            case.constants[name.strip()] = ast.literal_eval(literal.strip())
    if not case.passes:
        raise ValueError(f"{path.name}: no '# pass: NAME' line")
    return case


def run_case(path: Path, case: Case) -> tuple[str, str, bool]:
    """(the before text as printed, the text after the passes, whether any pass said it changed)."""
    text = "\n" * case.before_line + case.before  # line numbers of the case file
    program = parse_program(text, str(path.relative_to(ROOT)), case.profile)
    verify_program(program, after="parse", flow_control=True)
    printed_before = format_program(program, stable=True)
    ctx = context_for(case.profile, case.constants)
    changed = False
    for name in case.passes:
        module = importlib.import_module(f"smcheck.ir.passes.{name}")
        changed |= bool(module.run(program, ctx))
        verify_program(program, after=name, flow_control=True)
    return printed_before, format_program(program, stable=True), changed


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_pass_case(path, request):
    case = read_case(path)
    before, actual, changed = run_case(path, case)
    if request.config.getoption("--update-golden"):
        path.write_text(f"{case.head}\n{actual}\n", encoding="utf-8")
        return
    if actual != case.after:
        diff = difflib.unified_diff((case.after + "\n").splitlines(True), (actual + "\n").splitlines(True),
                                    fromfile=f"{path.name} after:", tofile="actual")
        pytest.fail("the passes give other IR (pytest --update-golden rewrites the after block):\n" + "".join(diff))
    assert changed == (actual != before), f"{case.passes} report changed={changed}, but the text says otherwise"


def test_every_pass_module_has_a_case():
    from smcheck.ir import passes

    modules = {p.stem for p in Path(passes.__file__).parent.glob("*.py")} - {"__init__", "util", "ranges", "flowrules"}
    covered = {name for path in CASES for name in read_case(path).passes}
    assert modules <= covered, f"passes without a text case in tests/passes/: {sorted(modules - covered)}"
