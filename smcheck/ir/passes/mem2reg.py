"""Load/store forwarding (mem2reg for structured code).

Walks the program in order, remembering for every local slot (and every constant array element)
which source each component last received.  A load whose components are all known reads those
sources instead; DCE then drops the stores nobody loads.  Across an If the two branches' knowledge
is intersected; a loop forgets every slot stored inside it.  A slot never stored reads as 0 (GLSL
leaves it undefined)::

    store local=$c.3, %1             ->   (gone after DCE)
    store local=$c.3 mask=.y, 0.5    ->   (gone after DCE)
    %4:2 = load local=$c.3           ->   %4:2 = vec %1.x, 0.5

A load of a slot whose content is unknown (stored inside a loop) becomes what later loads of it
read, until the next store.  A store of the value just loaded from the same slot is dropped, and a
loop keeps what it knows
about a slot that every store inside it sets back to the value it held on entry (a march whose
step is 0 once a scene fixes ``bumpScale = 0``)::

    %5:2 = load local=$uv.2          ->   %5:2 = load local=$uv.2
    store local=$uv.2, %5            ->   (gone)
"""

from __future__ import annotations


from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, Break, Continue, Const, If, Inst, Local, Loop, Return, Src, Value
from smcheck.ir.passes.util import PassContext, component, const_src, const_values, make_src, substitute

NAME = "mem2reg"

Slot = tuple  # (Local, element index or 0)
State = dict  # Slot -> list[Src | None] (one scalar Src per component)


def run(program: ir.Program, ctx: PassContext) -> bool:
    state: State = {}
    for local in program.locals:
        for element in range(local.array or 1):
            state[(local, element)] = [const_src([0.0])] * local.width
    mapping: dict[Value, Src] = {}
    changed, _ = _drop_self_stores(program.body)
    changed |= _walk(program.body, state, mapping)
    return substitute(program, mapping) or changed


def _drop_self_stores(block: Block) -> tuple[bool, set]:
    """Delete ``store $x, %v`` where ``%v = load $x`` (whole slot, no modifier) earlier in this
    block with no store to ``$x`` in between, nested blocks included.  Also returns the locals the
    block still stores to, gathered on the way: walking each nested block again for them made deep
    nests quadratic (three's volume_render_shader1 ran for minutes)."""
    changed = False
    stored: set = set()
    loaded: dict[Local, Value] = {}  # slot -> the value a whole load of it read, still current
    items = []
    for item in block.items:
        if isinstance(item, Inst) and item.op == "load" and not item.args:
            loaded[item.attrs["local"]] = item.result
        elif isinstance(item, Inst) and item.op == "store":
            local = item.attrs["local"]
            if _stores_loaded_value(item, loaded.get(local)):
                changed = True
                continue
            loaded.pop(local, None)
            stored.add(local)
        elif isinstance(item, (If, Loop)):
            for inner in (item.then, item.otherwise) if isinstance(item, If) else (item.body, item.continuing):
                inner_changed, inner_stored = _drop_self_stores(inner)
                changed |= inner_changed
                for local in inner_stored:
                    loaded.pop(local, None)
                stored |= inner_stored
        items.append(item)
    block.items = items
    return changed, stored


def _stores_loaded_value(store: Inst, value: Value | None) -> bool:
    local: Local = store.attrs["local"]
    src = store.args[0]
    mask = store.attrs.get("mask")
    return (value is not None and len(store.args) == 1 and src.ref is value and not src.neg and not src.abs
            and src.components == tuple(range(local.width)) and (mask is None or tuple(mask) == tuple(range(local.width))))


def _index(inst: Inst, position: int) -> int | None:
    """The constant element index of a load / store (0 for a non-array), None if dynamic."""
    if len(inst.args) <= position:
        return 0
    vals = const_values(inst.args[position])
    return int(vals[0]) if vals is not None else None


def _walk(block: Block, state: State, mapping: dict[Value, Src]) -> bool:
    changed = False
    items = []
    for item in block.items:
        if isinstance(item, Inst):
            if mapping and any(isinstance(a.ref, Value) and a.ref in mapping for a in item.args):
                item.args = tuple(_resolve(a, mapping) for a in item.args)
            if item.op == "store":
                _store(item, state)
            elif item.op == "load":
                forwarded = _load(item, state)
                if forwarded is not None:
                    changed = True
                    if isinstance(forwarded, Inst):
                        item = forwarded
                    else:
                        mapping[item.result] = forwarded
                        continue
        elif isinstance(item, If):
            item.cond = _resolve(item.cond, mapping)
            then_state, else_state = dict(state), dict(state)
            changed |= _walk(item.then, then_state, mapping)
            changed |= _walk(item.otherwise, else_state, mapping)
            state.clear()
            state.update(_merge(item, then_state, else_state))
        elif isinstance(item, Loop):
            stored = _stored_locals(item.body) | _stored_locals(item.continuing)
            _forget(state, {local for local in stored if not _restores_entry_value(item, local, state, mapping)})
            inner = dict(state)
            changed |= _walk(item.body, inner, mapping)
            # the body's values do not dominate the continuing block (a continue skips them)
            body_values = {i.result for i in ir.instructions(item.body)}
            inner = {slot: [c if c is not None and c.ref not in body_values else None for c in comps]
                     for slot, comps in inner.items()}
            changed |= _walk(item.continuing, inner, mapping)
        items.append(item)
    block.items = items
    return changed


def _restores_entry_value(loop: Loop, local: Local, state: State, mapping: dict[Value, Src]) -> bool:
    """True when every store to ``local`` in ``loop`` writes, whole, the Src it holds on entry,
    and that Src is a literal or a Value from outside the loop: the loop leaves it unchanged."""
    entry = state.get((local, 0))
    if local.array or entry is None or any(c is None for c in entry):
        return False
    inside = {i.result for b in (loop.body, loop.continuing) for i in ir.instructions(b) if i.result is not None}
    stores = [i for b in (loop.body, loop.continuing) for i in ir.instructions(b)
              if i.op == "store" and i.attrs["local"] is local]
    for store in stores:
        value = _resolve(store.args[0], mapping)
        mask = store.attrs.get("mask")
        if len(store.args) != 1 or (mask is not None and tuple(mask) != tuple(range(local.width))):
            return False
        if isinstance(value.ref, Value) and value.ref in inside:
            return False
        pieces = [component(value, i if value.width > 1 else 0) for i in range(local.width)]
        if not all(_same(a, b) for a, b in zip(pieces, entry)):
            return False
    return True


def _resolve(src: Src, mapping: dict[Value, Src]) -> Src:
    from smcheck.ir.passes.util import compose

    while isinstance(src.ref, Value) and src.ref in mapping:
        src = compose(src, mapping[src.ref])
    return src


def _store(inst: Inst, state: State) -> None:
    local: Local = inst.attrs["local"]
    element = _index(inst, 1)
    if element is None:
        _forget(state, {local})
        return
    mask = inst.attrs.get("mask") or tuple(range(local.width))
    value = inst.args[0]
    current = list(state.get((local, element), [None] * local.width))
    for i, c in enumerate(mask):
        current[c] = component(value, i if value.width > 1 else 0)
    state[(local, element)] = current


def _load(inst: Inst, state: State) -> Src | Inst | None:
    local: Local = inst.attrs["local"]
    element = _index(inst, 0)
    if element is None:
        return None
    comps = state.get((local, element))
    if comps is None or any(c is None for c in comps):
        # Unknown content (stored in a loop, say): later loads, until a store, read this one.
        known = comps or [None] * local.width
        state[(local, element)] = [c if c is not None else component(Src(inst.result), i)
                                   for i, c in enumerate(known)]
        return None
    return pieces_to_value(comps, inst)


def pieces_to_value(comps: list[Src], inst: Inst) -> Src | Inst:
    """One Src if the scalar pieces share a source, else a ``vec`` replacing ``inst``."""
    first = comps[0]
    if all(isinstance(c.ref, Const) for c in comps):
        return const_src(const_values(c)[0] for c in comps)
    if all(c.ref is first.ref and c.neg == first.neg and c.abs == first.abs for c in comps):
        return make_src(first.ref, tuple(c.components[0] for c in comps), first.neg, first.abs)
    return Inst("vec", tuple(comps), inst.result, span=inst.span)


def _merge(item: If, then_state: State, else_state: State) -> State:
    """Knowledge valid after the If: a branch that always leaves (break...) contributes nothing."""
    then_exits = _always_exits(item.then)
    else_exits = _always_exits(item.otherwise)
    if then_exits != else_exits:
        # Values defined inside the branch do not dominate the code after the If.
        inside = {i.result for i in ir.instructions(item.then)} | {i.result for i in ir.instructions(item.otherwise)}
        survivor = else_state if then_exits else then_state
        return {slot: [c if c is not None and c.ref not in inside else None for c in comps]
                for slot, comps in survivor.items()}
    merged: State = {}
    for slot, comps in then_state.items():
        other = else_state.get(slot)
        if other is None:
            continue
        if other is comps:  # neither branch stored it (states never edit a slot's list in place)
            merged[slot] = comps
            continue
        merged[slot] = [a if a is not None and b is not None and (a is b or _same(a, b)) else None
                        for a, b in zip(comps, other)]
    return merged


def _same(a: Src, b: Src) -> bool:
    from smcheck.ir.passes.util import same_src

    return same_src(a, b)


def _always_exits(block: Block) -> bool:
    return any(isinstance(item, (Break, Continue, Return)) for item in block.items)


def _forget(state: State, locals_: set) -> None:
    for slot in [s for s in state if s[0] in locals_]:
        del state[slot]


def _stored_locals(block: Block) -> set:
    return {inst.attrs["local"] for inst in ir.instructions(block) if inst.op == "store"}
