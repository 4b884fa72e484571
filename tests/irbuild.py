"""Hand-built IR for the cost-model and emitter tests, made the way the lowering makes it."""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.diagnostics import Span


class Builder:
    """Builds an ``ir.Program`` one instruction per source line (unless told the line)."""

    def __init__(self, file: str) -> None:
        self.file = file
        self.program = ir.Program(ir.Block(), file=file)
        self.blocks = [self.program.body]
        self.line = 1

    def span(self, line: int | None = None) -> Span:
        return Span(self.file, line if line is not None else self.line, 1)

    def emit(self, op, *args, width=None, line=None, sat=False, **attrs):
        srcs = tuple(a if isinstance(a, ir.Src) else (ir.const(a) if isinstance(a, (int, float)) else ir.Src(a))
                     for a in args)
        result = ir.Value(width) if width else None
        self.blocks[-1].items.append(ir.Inst(op, srcs, result, sat=sat, attrs=attrs, span=self.span(line)))
        self.line += 1
        return result

    def input(self, name, width, builtin=None):
        self.program.inputs[name] = ir.InputInfo(name, width, builtin)
        return self.emit("input", width=width, name=name)

    def uniform(self, name, width, registers=1):
        self.program.uniforms[name] = ir.UniformInfo(name, width, registers)
        return self.emit("uniform", width=width, name=name, register=0)

    def tex(self, sampler, *coords, op="texld", line=None):
        self.program.samplers.setdefault(sampler, ir.SamplerInfo(sampler, "2d"))
        return self.emit(op, *coords, width=4, sampler=sampler, dim="2d", line=line)

    def output(self, value, target="color0"):
        self.program.outputs[target] = 4
        self.emit("output", value, target=target)

    def local(self, name, width):
        local = ir.Local(name, width)
        self.program.locals.append(local)
        return local

    def loop(self, trip_count=None, max_trips=None):
        node = ir.Loop(ir.Block(), trip_count=trip_count, max_trips=max_trips, span=self.span())
        self.blocks[-1].items.append(node)
        return _Nested(self, node.body)

    def if_(self, cond):
        node = ir.If(ir.Src(cond), ir.Block(), span=self.span())
        self.blocks[-1].items.append(node)
        return _Nested(self, node.then)

    def break_if(self, cond):
        with self.if_(cond):
            self.blocks[-1].items.append(ir.Break(span=self.span()))


class _Nested:
    def __init__(self, builder, block):
        self.builder, self.block = builder, block

    def __enter__(self):
        self.builder.blocks.append(self.block)

    def __exit__(self, *exc):
        self.builder.blocks.pop()


def swz(value, comps):
    return ir.Src(value, tuple("xyzw".index(c) for c in comps))


def op_shapes(op: str) -> list[tuple[int, ...]]:
    """Source widths to try per op: its fixed ones, else all vec4, all scalar and a replicated scalar."""
    from smcheck.ir.ops import OPS

    d = OPS[op]
    if d.src_widths is not None:
        return [d.src_widths]
    if d.arity == -1:  # vec
        return [(1, 3), (2, 1, 1), (2, 2)]
    shapes = [(4,) * d.arity, (1,) * d.arity]
    if d.arity > 1:
        shapes.append((1,) + (4,) * (d.arity - 1))
    return shapes
