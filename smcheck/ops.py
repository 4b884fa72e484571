"""The op table: what every IR op means, once, for every consumer.

Each :class:`OpDef` says how an op computes (``evaluate``), how wide its result is, which budget it
draws on and its properties for the passes.  Slot costs per profile are data
(``data/profiles.toml``, loaded and checked by ``profiles.py``), keyed by the same op names.

``evaluate(xp, *srcs)`` is written against an array namespace ``xp`` so the same definition serves
the numpy interpreter (``xp = numpy``, arrays shaped ``(width, lanes)``) and the constant folder
(``xp = smcheck.foldxp``, a tiny pure-Python namespace, so ``smcheck budget`` never imports
numpy).  Sources arrive already swizzled, negated / abs'ed and broadcast to the op's width;
``_sat`` and precision rounding are applied by the caller.

    >>> OPS["mad"].budget, OPS["mad"].arity
    ('alu', 3)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable


@dataclass(frozen=True)
class OpDef:
    name: str
    arity: int  # number of Src operands (-1 = variadic)
    evaluate: Callable[..., Any] | None  # None: executed specially (tex, load/store, I/O, discard)
    budget: str  # 'alu' | 'tex' | 'flow' | 'none' (free: swizzles, I/O plumbing)
    result: str = "same"  # 'same' = widest source | 'scalar' | 'none' | 'attr' (attrs['width']) | 'vec3' ...
    per_component: bool = False  # a scalar instruction: paid once per result component
    pure: bool = True  # no side effects: CSE / DCE may touch it
    commutative: bool = False
    can_saturate: bool = True
    doc: str = ""


def _dot(xp, a, b):
    return xp.sum(a * b, axis=0, keepdims=True)


_OP_LIST = [
    OpDef("mov", 1, lambda xp, a: a, "alu", doc="copy (swizzles and modifiers live on the source)"),
    OpDef("add", 2, lambda xp, a, b: a + b, "alu", commutative=True),
    OpDef("mul", 2, lambda xp, a, b: a * b, "alu", commutative=True),
    OpDef("mad", 3, lambda xp, a, b, c: a * b + c, "alu", doc="a*b + c"),
    OpDef("dp3", 2, _dot, "alu", result="scalar", commutative=True),
    OpDef("dp4", 2, _dot, "alu", result="scalar", commutative=True),
    # ... the IR stage completes this table (see docs/ir.md); every op the lowering emits is here.
]

OPS: dict[str, OpDef] = {op.name: op for op in _OP_LIST}
