"""If-conversion: both sides of an If are computed, and each local they write gets one select.

For the profiles without flow control every If goes.  With flow control (ps_3_0) an If that holds
a loop or a break / continue / return stays, and so does one that fxc keeps as a branch
(:func:`~smcheck.ir.passes.flowrules.flattens`: an arithmetic If heavier than 48 ``mad``s, or one
that fetches a texture at a raw interpolant, at a bias or an explicit LOD); the rest are
flattened.

Each side runs on private copies ("shadows") of the plain locals it writes, started from the
locals' values on entry; where the sides join, each such local takes ``cmp(-c, else, then)`` over
the components either side wrote.  This is the phi of SSA form, and it is what fxc emits: an
``if / else if / else`` chain costs one select per arm, not one per arm and enclosing condition::

    if %c {                                %t:1 = ... (then side, on $x.then)
      store local=$x.2, %v        ->       %e:1 = ... (else side, on $x.else)
    } else { ... }                         %s:1 = cmp -%c, %e, %t
                                           store local=$x.2, %s

Array locals keep the older per-store predication (``cmp(-c, old, new)`` at each store), and a
``texkill`` under ``c`` kills only where ``c`` holds.  Load/store forwarding then turns all of
this into plain SSA code.
"""

from __future__ import annotations

from smcheck.diagnostics import SmcheckError
from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Break, Continue, If, Inst, Local, Loop, Return, Src
from smcheck.ir.passes import flowrules
from smcheck.ir.passes.util import (
    PassContext,
    child_blocks,
    const_src,
    contains,
    definitions,
    negate,
    new_inst,
    widen,
)

NAME = "ifconvert"


def run(program: ir.Program, ctx: PassContext) -> bool:
    producers = definitions(program) if ctx.flow_control else {}
    return _convert_block(program.body, ctx, program, set(), producers)


def _convert_block(block: Block, ctx: PassContext, program: ir.Program, shadows: set[Local],
                   producers: dict) -> bool:
    """``shadows`` collects the shadow locals made so far: each is dead after its own If's join,
    so an enclosing If must not merge it again (that doubled the locals per nesting level and
    made an else-if chain exponential)."""
    changed = False
    items: list = []
    for item in block.items:
        for child in child_blocks(item):  # innermost Ifs first
            changed |= _convert_block(child, ctx, program, shadows, producers)
        if isinstance(item, If) and _convertible(item, ctx, producers):
            items += _flatten(item, program, shadows)
            changed = True
            continue
        items.append(item)
    block.items = items
    return changed


def _convertible(item: If, ctx: PassContext, producers: dict) -> bool:
    leaves = (Loop, Break, Continue, Return)
    if contains(item.then, leaves) or contains(item.otherwise, leaves):
        if not ctx.flow_control:
            raise SmcheckError.at(item.span, "internal: control flow left inside an If after unrolling")
        return False
    return not ctx.flow_control or flowrules.flattens(item, producers)


def _flatten(item: If, program: ir.Program, made: set[Local]) -> list:
    """The If as straight code: both sides on shadows, then one select per written local."""
    then_writes, else_writes = _plain_writes(item.then, made), _plain_writes(item.otherwise, made)
    out: list = []
    then_shadows = _shadows(then_writes, "then", program, out, item.span)
    else_shadows = _shadows(else_writes, "else", program, out, item.span)
    made.update(then_shadows.values(), else_shadows.values())
    out += _predicate(_rename(item.then.items, then_shadows), item.cond, True)
    out += _predicate(_rename(item.otherwise.items, else_shadows), item.cond, False)
    for local in sorted(set(then_writes) | set(else_writes), key=lambda l: l.id):
        mask = sorted(set(then_writes.get(local, ())) | set(else_writes.get(local, ())))
        when_true = _read(then_shadows.get(local, local), mask, out, item.span)
        when_false = _read(else_shadows.get(local, local), mask, out, item.span)
        sel = _select(item.cond, when_true, when_false, item.span)
        attrs = {"local": local} if len(mask) == local.width else {"local": local, "mask": tuple(mask)}
        out += [sel, Inst("store", (Src(sel.result),), attrs=attrs, span=item.span)]
    return out


def _plain_writes(block: Block, private: set[Local]) -> dict[Local, set[int]]:
    """Non-array locals stored in ``block`` -> the components stored (not the ``private`` shadows
    of Ifs already converted inside it)."""
    writes: dict[Local, set[int]] = {}
    for inst in ir.instructions(block):
        local = inst.attrs.get("local") if inst.op == "store" else None
        if local is not None and local.array is None and local not in private:
            writes.setdefault(local, set()).update(inst.attrs.get("mask") or range(local.width))
    return writes


def _shadows(writes: dict, side: str, program: ir.Program, out: list, span) -> dict[Local, Local]:
    """A private copy of each written local, holding its value on entry."""
    shadows = {}
    for local in writes:
        shadow = Local(f"{local.name}.{side}", local.width)
        program.locals.append(shadow)
        entry = Inst("load", (), ir.Value(local.width, local.name), attrs={"local": local}, span=span)
        out += [entry, Inst("store", (Src(entry.result),), attrs={"local": shadow}, span=span)]
        shadows[local] = shadow
    return shadows


def _rename(items: list, shadows: dict[Local, Local]) -> list:
    for inst in ir.instructions(Block(items)):
        local = inst.attrs.get("local")
        if inst.op in ("load", "store") and local in shadows:
            inst.attrs = {**inst.attrs, "local": shadows[local]}
    return items


def _read(local: Local, mask: list[int], out: list, span) -> Src:
    load = Inst("load", (), ir.Value(local.width, local.name), attrs={"local": local}, span=span)
    out.append(load)
    return Src(load.result, None if mask == list(range(local.width)) else tuple(mask))


def _select(cond: Src, when_true: Src, when_false: Src, span) -> Inst:
    width = max(when_true.width, when_false.width)
    return new_inst("cmp", (negate(cond), widen(when_false, width), widen(when_true, width)), width, span=span)


def _predicate(items: list, cond: Src, then_side: bool) -> list:
    """Per-store predication, for what the shadows do not cover (array elements, texkill)."""
    out: list = []
    for item in items:
        if isinstance(item, Inst) and item.op == "store" and item.attrs["local"].array is not None:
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
