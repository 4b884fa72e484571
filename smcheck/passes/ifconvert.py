"""If-conversion: both sides of an If are computed and every store becomes a select.

For the profiles without flow control every If goes; ps_3_0 flattens the Ifs that hold no loop and
no break / continue / return (as fxc does unless told ``[branch]``) and keeps the rest.  A store
under condition ``c`` keeps the old value where ``c`` is false (``cmp(-c, old, new)`` for the
then-side, ``cmp(-c, new, old)`` for the else-side); a ``texkill`` under ``c`` kills only where
``c`` holds::

    if %c {                                %o:1 = load local=$x.2
      store local=$x.2, %v        ->       %s:1 = cmp -%c, %o, %v
    }                                      store local=$x.2, %s

Load/store forwarding then turns the selects into plain SSA code.
"""

from __future__ import annotations

from .. import ir
from ..diagnostics import SmcheckError
from ..ir import Block, Break, Continue, If, Inst, Loop, Return, Src
from .util import PassContext, const_src, contains, negate, new_inst, widen

NAME = "ifconvert"


def run(program: ir.Program, ctx: PassContext) -> bool:
    return _convert_block(program.body, ctx)


def _convert_block(block: Block, ctx: PassContext) -> bool:
    changed = False
    items: list = []
    for item in block.items:
        if isinstance(item, Loop):
            changed |= _convert_block(item.body, ctx) | _convert_block(item.continuing, ctx)
        elif isinstance(item, If):
            changed |= _convert_block(item.then, ctx) | _convert_block(item.otherwise, ctx)
            if _convertible(item, ctx):
                items += _predicate(item.then.items, item.cond, True)
                items += _predicate(item.otherwise.items, item.cond, False)
                changed = True
                continue
        items.append(item)
    block.items = items
    return changed


def _convertible(item: If, ctx: PassContext) -> bool:
    leaves = (Loop, Break, Continue, Return)
    if contains(item.then, leaves) or contains(item.otherwise, leaves):
        if not ctx.flow_control:
            raise SmcheckError.at(item.span, "internal: control flow left inside an If after unrolling")
        return False
    return True


def _select(cond: Src, when_true: Src, when_false: Src, span) -> Inst:
    width = max(when_true.width, when_false.width)
    return new_inst("cmp", (negate(cond), widen(when_false, width), widen(when_true, width)), width, span=span)


def _predicate(items: list, cond: Src, then_side: bool) -> list:
    out: list = []
    for item in items:
        if isinstance(item, Inst) and item.op == "store":
            local = item.attrs["local"]
            mask = item.attrs.get("mask")
            index = item.args[1:]
            old = Inst("load", index, ir.Value(local.width, local.name), attrs={"local": local}, span=item.span)
            old_part = Src(old.result, tuple(mask)) if mask else Src(old.result)
            value = item.args[0]
            sel = _select(cond, value, old_part, item.span) if then_side else _select(cond, old_part, value, item.span)
            out += [old, sel, Inst("store", (Src(sel.result),) + index, attrs=dict(item.attrs), span=item.span)]
        elif isinstance(item, Inst) and item.op == "texkill":
            zero = const_src([0.0])
            src = item.args[0]
            sel = _select(cond, src, zero, item.span) if then_side else _select(cond, zero, src, item.span)
            out += [sel, Inst("texkill", (Src(sel.result),), span=item.span)]
        elif isinstance(item, Inst) and item.op == "output":
            raise SmcheckError.at(item.span, "internal: output written inside an If")
        else:
            out.append(item)
    return out
