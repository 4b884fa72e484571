"""A vector ``pow`` becomes ``log``, one ``mul``, ``exp``, the way fxc writes it.

``pow`` costs 3 slots per component (the scalar ``pow`` macro: log, mul, exp).  For a vector fxc
shares the multiply: ``log`` per component, one vector ``mul``, ``exp`` per component, so a
vec3 ``pow`` is 3 + 1 + 3 = 7 slots, not 9 (v120_long_alu_chain's gamma)::

    %2:3 = pow %1, 0.4545          ->   %3:3 = log %1
                                        %4:3 = mul %3, 0.4545
                                        %2:3 = exp %4

Same meaning: ``pow`` is ``|a|^b`` and ``log`` reads ``|a|`` too.  A scalar ``pow`` stays.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Inst, Src
from smcheck.ir.passes.util import PassContext, blocks, new_inst, widen

NAME = "powsplit"


def run(program: ir.Program, ctx: PassContext) -> bool:
    changed = False
    for block in blocks(program.body):
        items: list = []
        for item in block.items:
            if isinstance(item, Inst) and item.op == "pow" and item.result.width > 1:
                items += _split(item)
                changed = True
                continue
            items.append(item)
        block.items = items
    return changed


def _split(pow_inst: Inst) -> list[Inst]:
    base, exponent = pow_inst.args
    width = pow_inst.result.width
    log = new_inst("log", (widen(base, width),), width, span=pow_inst.span)
    scaled = new_inst("mul", (Src(log.result), widen(exponent, width)), width, span=pow_inst.span)
    pow_inst.op, pow_inst.args = "exp", (Src(scaled.result),)
    return [log, scaled, pow_inst]
