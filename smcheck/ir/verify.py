"""IR well-formedness checker: run after lowering and after passes, names who broke the IR.

Checks: every op exists with the right number of sources; every source reads a Value defined
earlier on every path (structured dominance: a Value defined inside a branch or loop body is not
visible after it); every Value is defined once; swizzles stay inside their source; result and
source widths follow the op table; inputs / uniforms / samplers / locals / outputs are in the
Program's tables; Break / Continue only inside loops; no control flow where the profile has none.

    >>> from smcheck.ir import nodes as ir
    >>> verify_program(ir.Program(ir.Block()), after="lower")
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Break, Const, Continue, If, Inst, Loop, Return, Src, Value
from smcheck.ir.ops import OPS, TEXTURE_OPS, expected_src_widths, result_width


class IRError(Exception):
    """An internal error: a stage produced malformed IR (a bug in smcheck, not in the shader)."""


def verify_program(program: ir.Program, *, after: str = "?", flow_control: bool = True) -> None:
    """Raise IRError naming ``after`` (the stage that ran last) if ``program`` is malformed."""
    checker = _Checker(program, after, flow_control)
    checker.block(program.body, set(), in_loop=False)


class _Checker:
    def __init__(self, program: ir.Program, after: str, flow_control: bool):
        self.program, self.after, self.flow_control = program, after, flow_control
        self.defined: set[Value] = set()
        self.locals = set(program.locals)

    def fail(self, what: str, item=None) -> None:
        where = ""
        if item is not None:
            span = getattr(item, "span", None)
            text = ir.format_inst(item) if isinstance(item, Inst) else type(item).__name__
            where = f" in `{text}`" + (f" ({span})" if span else "")
        raise IRError(f"malformed IR after pass '{self.after}': {what}{where}")

    def block(self, block: Block, visible: set, in_loop: bool) -> None:
        visible = set(visible)
        for item in block.items:
            if isinstance(item, Inst):
                self.inst(item, visible)
            elif isinstance(item, If):
                if not self.flow_control:
                    self.fail("an If is left in a profile without flow control", item)
                self.src(item.cond, visible, item)
                if item.cond.width != 1:
                    self.fail(f"If condition has width {item.cond.width}, expected 1", item)
                self.block(item.then, visible, in_loop)
                self.block(item.otherwise, visible, in_loop)
            elif isinstance(item, Loop):
                if not self.flow_control:
                    self.fail("a Loop is left in a profile without flow control", item)
                self.block(item.body, visible, True)
                self.block(item.continuing, visible, True)
            elif isinstance(item, (Break, Continue)):
                if not in_loop:
                    self.fail(f"{type(item).__name__} outside a loop", item)
            elif isinstance(item, Return):
                if not self.flow_control:
                    self.fail("a Return is left in a profile without flow control", item)
            else:
                self.fail(f"unknown item {item!r}")

    def src(self, src: Src, visible: set, item) -> None:
        if not isinstance(src, Src):
            self.fail(f"operand {src!r} is not a Src", item)
        ref = src.ref
        if isinstance(ref, Value):
            if ref not in visible:
                self.fail(f"{ref!r} is read where it is not defined (or does not dominate)", item)
        elif not isinstance(ref, Const):
            self.fail(f"operand refers to {ref!r}", item)
        if src.swizzle is not None:
            if not 1 <= len(src.swizzle) <= 4 or any(not 0 <= c < ref.width for c in src.swizzle):
                self.fail(f"swizzle {src.swizzle} out of range for a {ref.width}-wide operand", item)

    def inst(self, inst: Inst, visible: set) -> None:
        op = OPS.get(inst.op)
        if op is None:
            self.fail(f"unknown op '{inst.op}'", inst)
        if op.arity >= 0 and len(inst.args) != op.arity:
            self.fail(f"'{inst.op}' takes {op.arity} sources, has {len(inst.args)}", inst)
        for a in inst.args:
            self.src(a, visible, inst)
        if inst.sat and not op.can_saturate:
            self.fail(f"'{inst.op}' cannot take _sat", inst)
        self.widths(inst)
        self.tables(inst)
        if inst.result is not None:
            if inst.result in self.defined:
                self.fail(f"{inst.result!r} is defined twice", inst)
            if not 1 <= inst.result.width <= 4:
                self.fail(f"result width {inst.result.width}", inst)
            self.defined.add(inst.result)
            visible.add(inst.result)

    def widths(self, inst: Inst) -> None:
        op = OPS[inst.op]
        widths = [a.width for a in inst.args]
        if op.result == "none":
            if inst.result is not None:
                self.fail(f"'{inst.op}' has no result", inst)
            return
        if inst.result is None:
            self.fail(f"'{inst.op}' needs a result", inst)
        expected = expected_src_widths(inst.op, len(widths), inst.attrs)
        if expected is not None:
            if any(e is not None and w != e for w, e in zip(widths, expected)):
                self.fail(f"source widths {widths}, expected {list(expected)}", inst)
        elif op.result == "same":
            if any(w not in (1, inst.result.width) for w in widths):
                self.fail(f"source widths {widths} do not fit a {inst.result.width}-wide result", inst)
        want = result_width(inst.op, widths, inst.attrs)
        if want is not None and op.result != "same" and want != inst.result.width:
            self.fail(f"result width {inst.result.width}, the op table says {want}", inst)
        if op.result == "same" and widths and inst.result.width != max(widths):
            self.fail(f"result width {inst.result.width}, sources are {widths}", inst)

    def tables(self, inst: Inst) -> None:
        p, a = self.program, inst.attrs
        if inst.op == "input":
            info = p.inputs.get(a.get("name"))
            if info is None or info.width != inst.result.width:
                self.fail("input not in Program.inputs (or of another width)", inst)
        elif inst.op == "uniform":
            info = p.uniforms.get(a.get("name"))
            if info is None or info.width != inst.result.width:
                self.fail("uniform not in Program.uniforms (or of another width)", inst)
            if not inst.args and not 0 <= a.get("register", 0) < info.registers:
                self.fail(f"register {a.get('register')} outside the uniform's {info.registers}", inst)
        elif inst.op in ("load", "store"):
            local = a.get("local")
            if local not in self.locals:
                self.fail("local not in Program.locals", inst)
            n_index = len(inst.args) - (1 if inst.op == "store" else 0)
            if n_index not in (0, 1) or (n_index == 1 and local.array is None):
                self.fail("index operand only for array locals", inst)
            if inst.op == "load" and inst.result.width != local.width:
                self.fail(f"load of a {local.width}-wide local", inst)
            if inst.op == "store":
                mask = a.get("mask") or tuple(range(local.width))
                if inst.args[0].width != len(mask) or any(not 0 <= c < local.width for c in mask):
                    self.fail(f"store of {inst.args[0].width} components through mask {mask}", inst)
        elif inst.op == "output":
            if a.get("target") not in p.outputs:
                self.fail("output target not in Program.outputs", inst)
        elif inst.op in TEXTURE_OPS:
            info = p.samplers.get(a.get("sampler"))
            if info is None or info.dim != a.get("dim"):
                self.fail("sampler not in Program.samplers (or of another dim)", inst)
