"""Specialisation on uniforms whose values a scene fixes (``constants``: name -> value).

Reads of those uniforms become constants, so folding and DCE can delete the features the scene
switches off (an ``if (useShadows)`` on a known bool, a known loop count).  Values are scalars or
flat sequences in register order (vectors, matrices column by column, arrays element by element).
Each value is rounded as the interpreter rounds a uniform register at ``PassContext.precision``
(float32, then fp24 / fp16), so the constant is the value the generic program reads::

    %2:1 = uniform name=bumpScale register=0     ->   (uses of %2 read 0.05)
"""

from __future__ import annotations

from collections.abc import Sequence

from smcheck.ir import foldxp
from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError
from smcheck.ir.nodes import Src, Value
from smcheck.ir.passes.util import PassContext, const_src, substitute

NAME = "specialise"


def run(program: ir.Program, ctx: PassContext) -> bool:
    if not ctx.constants:
        return False
    mapping: dict[Value, Src] = {}
    register = register_rounding(ctx.precision or "fp64")
    for inst in ir.instructions(program.body):
        if inst.op != "uniform" or inst.args or inst.attrs["name"] not in ctx.constants:
            continue
        info = program.uniforms.get(inst.attrs["name"])
        width = info.width if info else inst.result.width
        flat = flatten(ctx.constants[inst.attrs["name"]])
        start = inst.attrs.get("register", 0) * width
        values = flat[start:start + width]
        if len(values) != width:
            raise SmcheckError.at(inst.span, f"scene value for uniform '{inst.attrs['name']}' has "
                                  f"{len(flat)} components, too few for register {inst.attrs.get('register', 0)}")
        mapping[inst.result] = const_src((register(v) for v in values[:inst.result.width]), scene=True)
    return substitute(program, mapping)


def register_rounding(precision: str):
    """A uniform value as the interpreter's constant register holds it (``interp._prepare_uniforms``)."""
    mode = foldxp.arithmetic(precision)

    def rounded(value: float) -> float:
        value = foldxp.round_float32(value) if mode.dtype == foldxp.FLOAT32 else value
        return mode.full(value) if mode.full is not None else value

    return rounded


def flatten(value) -> list[float]:
    if isinstance(value, bool):
        return [1.0 if value else 0.0]
    if isinstance(value, (int, float)):
        return [float(value)]
    if isinstance(value, Sequence) and not isinstance(value, str):
        out: list[float] = []
        for v in value:
            out += flatten(v)
        return out
    raise TypeError(f"cannot use {value!r} as a uniform value")
