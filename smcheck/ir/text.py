"""The IR's text form read back: :func:`parse_program` is the inverse of the stable printer.

``format_program(parse_program(text), stable=True) == text`` holds for every text the stable
printer writes (tests/test_ir_text.py checks the golden IR files and every shipped and corpus
shader for every profile), so a pass test can be two blocks of text (tests/passes/).  One item a
line, as ``smcheck ir FILE`` prints it; indentation is free, braces give the structure::

    %1:2 = input name=uv                  a Value %N of W components, defined once
    %2:4 = texld dim=2d, sampler=s, %1    op[_sat][_pp], then attributes, then sources
    store local=$t.3, mask=.y, -|%2.x|    a Local $name.N; swizzle, negate and |abs| sources
    %4:1 = dp3_sat %2.xyz, (0.5, 0.25, 1.0)
    if %4 {                               if / } else { / }
      break                               break, continue, return
    }
    loop trips=4 max=4 {                  loop [trips=N] [max=N] { / } continuing { / }
    }

Whole-line ``#`` comments and blank lines are skipped (the printer writes neither).

The printer writes no Program tables, so they are rebuilt from the instructions: an ``input`` of
width W declares that input, a ``uniform`` reading register R declares at least R + 1 registers,
a fetch declares its sampler and dim, an ``output`` its target, a ``load`` / ``store`` its local
(width from the widest access; an indexed one makes it an array as long as its highest constant
index + 1).  Two facts have no text and take defaults: an input is full precision, and a
uniform or local read only at run-time indices is no longer than the registers seen.

Errors are located: ``<ir>:3:14: error: %7 is not defined above``.

    >>> program = parse_program("%1:2 = input name=uv\\noutput target=color0, %1.yx")
    >>> program.inputs["uv"].width, program.outputs
    (2, {'color0': 2})
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from typing import Any

from smcheck.diagnostics import SmcheckError, Span
from smcheck.ir.nodes import (Block, Break, Const, Continue, If, InputInfo, Inst, Item, Local, Loop, Program, Return,
                              SamplerInfo, Src, UniformInfo, Value, instructions)
from smcheck.ir.ops import OPS

_XYZW = "xyzw"
_NUMBER = re.compile(r"-?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?|-?inf|nan")  # folding can make inf and nan
_VALUE = re.compile(r"%(\d+)(?:\.([xyzw]{1,4}))?")
_LOCAL = re.compile(r"\$([^\s,]+)\.(\d+)")  # the name may hold dots (``s.field``): the id is the last part
_SWIZZLE = re.compile(r"\.([xyzw]{1,4})")
_INT = re.compile(r"-?\d+")
_DEFINITION = re.compile(r"%(\d+):(\d+) = ")
_ATTR = re.compile(r"([a-z_]+)=")
_LOOP = re.compile(r"loop((?: (?:trips|max)=\d+)*) \{")
_BUILTIN_INPUTS = {"gl_FragCoord": "frag_coord", "gl_FrontFacing": "front_facing", "gl_PointCoord": "point_coord"}
_FLOW_ENDS: dict[str, type[Break | Continue | Return]] = {
    "break": Break, "continue": Continue, "return": Return}


def parse_program(text: str, file: str = "<ir>", profile: str | None = None) -> Program:
    """The Program that ``text`` (IR as ``format_program`` prints it) describes.

    Raises :class:`SmcheckError` located in ``file`` for text the printer could not have written.
    """
    reader = _Reader(file)
    for number, line in enumerate(text.splitlines(), 1):
        reader.line(number, line)
    program = reader.finish()
    program.profile = profile
    return program


@dataclass
class _Open:
    """An ``if`` or ``loop`` whose closing brace has not been read yet."""

    item: If | Loop
    block: Block  # where the next lines go
    span: Span


@dataclass
class _Part:
    """One comma-separated piece of an instruction, with the column it starts at."""

    text: str
    column: int


@dataclass
class _Reader:
    file: str
    program: Program = field(init=False)
    values: dict[int, Value] = field(default_factory=dict)
    locals: dict[int, Local] = field(default_factory=dict)
    open: list[_Open] = field(default_factory=list)
    number: int = 0  # the line being read

    def __post_init__(self) -> None:
        self.program = Program(Block(), file=self.file)

    # ------------------------------------------------------------ lines
    def line(self, number: int, raw: str) -> None:
        self.number = number
        text = raw.strip()
        if not text or text.startswith("#"):
            return
        column = len(raw) - len(raw.lstrip()) + 1
        if text == "}":
            self.close(column)
        elif text in ("} else {", "} continuing {"):
            self.switch(text, column)
        elif text.startswith("if ") and text.endswith(" {"):
            cond = self.src(_Part(text[3:-2], column + 3))
            self.push(If(cond, Block(), span=self.span(column, text)), column, text)
        elif text.startswith("loop"):
            self.push(self.loop_header(text, column), column, text)
        elif text in _FLOW_ENDS:
            self.append(_FLOW_ENDS[text](span=self.span(column, text)))
        else:
            self.append(self.inst(text, column))

    def span(self, column: int, text: str) -> Span:
        return Span(self.file, self.number, column, self.number, column + len(text))

    def fail(self, column: int, message: str) -> SmcheckError:
        return SmcheckError.at(Span(self.file, self.number, column), message, "E-ir")

    # ------------------------------------------------------------ structure
    def append(self, item: Item) -> None:
        (self.open[-1].block if self.open else self.program.body).items.append(item)

    def push(self, item: If | Loop, column: int, text: str) -> None:
        self.append(item)
        first = item.then if isinstance(item, If) else item.body
        self.open.append(_Open(item, first, self.span(column, text)))

    def close(self, column: int) -> None:
        if not self.open:
            raise self.fail(column, "'}' closes nothing")
        self.open.pop()

    def switch(self, text: str, column: int) -> None:
        top = self.open[-1] if self.open else None
        if text == "} else {":
            if top is None or not isinstance(top.item, If) or top.block is not top.item.then:
                raise self.fail(column, "'} else {' without an open 'if' block")
            top.block = top.item.otherwise
        else:
            if top is None or not isinstance(top.item, Loop) or top.block is not top.item.body:
                raise self.fail(column, "'} continuing {' without an open 'loop' body")
            top.block = top.item.continuing

    def loop_header(self, text: str, column: int) -> Loop:
        match = _LOOP.fullmatch(text)
        if match is None:
            raise self.fail(column, f"expected 'loop [trips=N] [max=N] {{', got '{text}'")
        bounds = dict(pair.split("=") for pair in match.group(1).split())
        trips, most = bounds.get("trips"), bounds.get("max")
        return Loop(Block(), trip_count=int(trips) if trips is not None else None,
                    max_trips=int(most) if most is not None else None, span=self.span(column, text))

    def finish(self) -> Program:
        if self.open:
            unclosed = self.open[-1]
            kind = "if" if isinstance(unclosed.item, If) else "loop"
            raise SmcheckError.at(unclosed.span, f"'{kind}' block is never closed with '}}'", "E-ir")
        _rebuild_tables(self.program, self.locals.values())
        return self.program

    # ------------------------------------------------------------ instructions
    def inst(self, text: str, column: int) -> Inst:
        result: Value | None = None
        definition = _DEFINITION.match(text)
        rest, rest_column = text, column
        if definition:
            rest, rest_column = text[definition.end():], column + definition.end()
        word, _, operands = rest.partition(" ")
        op, sat, partial = self.op(word, rest_column)
        attrs: dict[str, Any] = {}
        args: list[Src] = []
        for part in _split(operands, rest_column + len(word) + 1):
            attr = _ATTR.match(part.text)
            if attr:
                value = _Part(part.text[attr.end():], part.column + attr.end())
                attrs[attr.group(1)] = self.attr_value(value)
            else:
                args.append(self.src(part))
        if definition:  # after the sources: a line cannot read its own result
            result = self.define(int(definition.group(1)), int(definition.group(2)), column)
        inst = Inst(op, tuple(args), result, sat=sat, partial=partial, attrs=attrs, span=self.span(column, text))
        for needed in OPS[op].attrs:
            if needed not in attrs:
                raise self.fail(column, f"'{op}' needs the attribute {needed}=")
        return inst

    def op(self, word: str, column: int) -> tuple[str, bool, bool]:
        """``dp3_sat_pp`` -> ('dp3', sat, partial); the printer adds _sat before _pp."""
        op, partial = (word[:-3], True) if word.endswith("_pp") and word not in OPS else (word, False)
        op, sat = (op[:-4], True) if op.endswith("_sat") and op not in OPS else (op, False)
        if op not in OPS:
            raise self.fail(column, f"unknown op '{word}'" if word else "expected an instruction")
        return op, sat, partial

    def define(self, number: int, width: int, column: int) -> Value:
        if number in self.values:
            raise self.fail(column, f"%{number} is defined twice")
        value = self.values[number] = Value(width)
        return value

    def attr_value(self, part: _Part) -> Any:
        """The inverse of ``nodes._fmt_attr``: a Local, a swizzle tuple, an int or a string."""
        text = part.text
        if text.startswith("$"):
            return self.local(part)
        swizzle = _SWIZZLE.fullmatch(text)
        if swizzle:
            return tuple(_XYZW.index(c) for c in swizzle.group(1))
        if _INT.fullmatch(text):
            return int(text)
        if not text:
            raise self.fail(part.column, "attribute without a value")
        return text

    def local(self, part: _Part) -> Local:
        match = _LOCAL.fullmatch(part.text)
        if match is None:
            raise self.fail(part.column, f"expected a local '$name.N', got '{part.text}'")
        name, number = match.group(1), int(match.group(2))
        local = self.locals.get(number)
        if local is None:
            local = self.locals[number] = Local(name, 0)  # width and array length: _rebuild_tables
        elif local.name != name:
            raise self.fail(part.column, f"${local.name}.{number} and ${name}.{number} share the number {number}")
        return local

    # ------------------------------------------------------------ sources
    def src(self, part: _Part) -> Src:
        """The inverse of ``nodes.format_src``: ``-|%3.xy|``, ``(1.0, 0.5)``, ``-0.25``."""
        text, column = part.text, part.column
        if _NUMBER.fullmatch(text):
            return Src(Const((float(text),)))
        neg = text.startswith("-")
        if neg:
            text, column = text[1:], column + 1
        absolute = len(text) > 2 and text.startswith("|") and text.endswith("|")
        if absolute:
            text, column = text[1:-1], column + 1
        if _NUMBER.fullmatch(text):
            return Src(Const((float(text),)), neg=neg, abs=absolute)
        if text.startswith("(") and text.endswith(")"):
            return Src(self.vector(_Part(text[1:-1], column + 1)), neg=neg, abs=absolute)
        match = _VALUE.fullmatch(text)
        if match is None:
            raise self.fail(part.column, f"expected a source (%N[.xyzw], a number or (a, b, ...)), got '{part.text}'")
        value = self.values.get(int(match.group(1)))
        if value is None:
            raise self.fail(column, f"%{match.group(1)} is not defined above")
        swizzle = tuple(_XYZW.index(c) for c in match.group(2)) if match.group(2) else None
        return Src(value, swizzle, neg=neg, abs=absolute)

    def vector(self, part: _Part) -> Const:
        values = []
        for piece in _split(part.text, part.column):
            if not _NUMBER.fullmatch(piece.text):
                raise self.fail(piece.column, f"expected a number, got '{piece.text}'")
            values.append(float(piece.text))
        return Const(tuple(values))


def _split(text: str, column: int) -> Iterator[_Part]:
    """The comma-separated parts of ``text`` outside parentheses, with their columns."""
    depth, start = 0, 0
    for i, char in enumerate(text + ","):
        depth += {"(": 1, ")": -1}.get(char, 0)
        if char == "," and depth == 0:
            piece = text[start:i]
            stripped = piece.strip()
            if stripped or i < len(text):
                yield _Part(stripped, column + start + len(piece) - len(piece.lstrip()))
            start = i + 1


# ---------------------------------------------------------------- Program tables
def _rebuild_tables(program: Program, locals_: Iterable[Local]) -> None:
    """Fill ``program``'s tables from what its instructions read and write (see the module docstring)."""
    program.locals = list(locals_)
    widths: dict[Local, int] = {}
    lengths: dict[Local, int] = {}
    for inst in instructions(program.body):
        name = str(inst.attrs.get("name"))  # input and uniform have one (OpDef.attrs)
        if inst.op == "input" and inst.result is not None:
            program.inputs.setdefault(name, InputInfo(name, inst.result.width, _BUILTIN_INPUTS.get(name)))
        elif inst.op == "uniform" and inst.result is not None:
            info = program.uniforms.setdefault(name, UniformInfo(name, inst.result.width, 0))
            info.registers = max(info.registers, int(inst.attrs.get("register", 0)) + 1)
        elif inst.op == "output" and inst.args:
            program.outputs[inst.attrs["target"]] = inst.args[0].width
        elif "sampler" in inst.attrs:
            program.samplers.setdefault(inst.attrs["sampler"], SamplerInfo(inst.attrs["sampler"], inst.attrs["dim"]))
        elif inst.op in ("load", "store") and isinstance(inst.attrs["local"], Local):
            _local_access(inst, widths, lengths)
    for local in program.locals:
        local.width = widths.get(local, 1)
        local.array = lengths.get(local)


def _local_access(inst: Inst, widths: dict[Local, int], lengths: dict[Local, int]) -> None:
    """Record the width a load / store shows of its local, and its array index if it has one."""
    local = inst.attrs["local"]
    if inst.op == "load":
        width, index = (inst.result.width if inst.result is not None else 1), inst.args[:1]
    else:
        mask = inst.attrs.get("mask")
        width = max(mask) + 1 if mask else (inst.args[0].width if inst.args else 1)
        index = inst.args[1:2]
    widths[local] = max(widths.get(local, 0), width)
    if index:
        known = index[0].ref.values[0] if isinstance(index[0].ref, Const) else 0
        lengths[local] = max(lengths.get(local, 1), int(known) + 1)
