"""Sign facts the simplifiers use: is a source known to be >= 0 in every component?

Not a pass (it changes nothing); ``fold`` and ``selects`` ask it.  fxc uses the same facts: in
``int b = clamp(int(max(d, 0.0) * 4.0), 0, 3)`` it knows the truncated value is a floor (no ceil
path), drops ``max(b, 0)``, and tests ``b == 0`` as ``cmp -b`` without squaring::

    >>> from smcheck.ir.nodes import Value, Src, Inst
    >>> from smcheck.ir.passes.util import const_src
    >>> d = Value(1); m = Value(1)
    >>> defs = {m: Inst("max", (Src(d), const_src([0.0])), m)}
    >>> nonnegative(Src(m), defs), nonnegative(Src(d), defs), nonnegative(Src(m, neg=True), defs)
    (True, False, False)
"""

from __future__ import annotations

from smcheck.ir.nodes import Inst, Src, Value
from smcheck.ir.ops import OPS
from smcheck.ir.passes.util import const_values, same_src

MAX_DEPTH = 16


def nonnegative(src: Src, defs: dict[Value, Inst], depth: int = 0) -> bool:
    """True when every component ``src`` reads is known to be >= 0 (NaN aside)."""
    vals = const_values(src)
    if vals is not None:
        return all(v >= 0 for v in vals)
    if src.abs and not src.neg:
        return True
    if src.neg or depth > MAX_DEPTH:
        return False
    inst = defs.get(src.ref) if isinstance(src.ref, Value) else None
    if inst is None:
        return False
    op = OPS[inst.op]
    if inst.sat or op.nonnegative_result:
        return True
    args = inst.args
    if inst.op in ("mul", "dp3", "dp4") and same_src(args[0], args[1]):
        return True  # a square
    if inst.op == "max":
        return any(nonnegative(a, defs, depth + 1) for a in args)
    if inst.op == "cmp":
        return nonnegative(args[1], defs, depth + 1) and nonnegative(args[2], defs, depth + 1)
    if inst.op == "add":
        floored = _floored(inst, defs)
        if floored is not None:  # floor(x) >= 0 exactly when x >= 0
            return nonnegative(floored, defs, depth + 1)
    if op.keeps_nonnegative:
        return all(nonnegative(a, defs, depth + 1) for a in args)
    return False


def _floored(inst: Inst, defs: dict[Value, Inst]) -> Src | None:
    """x for ``add x, -frc(x)`` (floor x), else None."""
    for x, f in ((inst.args[0], inst.args[1]), (inst.args[1], inst.args[0])):
        frc = defs.get(f.ref) if isinstance(f.ref, Value) else None
        if frc is not None and frc.op == "frc" and f.neg and not f.abs and f.swizzle is None \
                and same_src(frc.args[0], x):
            return x
    return None
