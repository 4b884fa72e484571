"""The op table: what every IR op means, once, for every consumer.

Each :class:`OpDef` says how an op computes (``evaluate``), how wide its result is, which budget it
draws on and its properties for the passes.  Slot costs per profile are data
(``data/profiles.toml``, loaded and checked by ``profiles.py``), keyed by the same op names.

``evaluate(xp, *srcs)`` is written against an array namespace ``xp`` so the same definition serves
the numpy interpreter (``xp = numpy``, arrays shaped ``(width, lanes)``) and the constant folder
(``xp = smcheck.ir.foldxp``, a tiny pure-Python namespace, so ``smcheck budget`` never imports
numpy).  Sources arrive already swizzled and negated / abs'ed, each shaped ``(src_width, lanes)``
(or ``(src_width, 1)`` for constants); a width-1 source of a per-component op broadcasts the
numpy way.  ``_sat`` and precision rounding are applied by the caller.  The semantics are
Direct3D 9's: ``rcp(0) = rsq(0) = +inf``, ``log`` and ``rsq`` take ``|x|``, ``pow`` uses ``|a|``,
``cmp(a, b, c) = a >= 0 ? b : c``, ``lrp(a, b, c) = a*b + (1-a)*c``.

Result widths (:func:`result_width`):

``same``     the widest source; every source is that wide or width 1 (replicated)
``scalar``   1 (dp2add, dp3, dp4 and the other reductions)
``vec3``     3 (nrm, crs)
``sincos``   2 (.x = cos, .y = sin)
``texel``    4 (every texture fetch)
``concat``   the sum of the source widths (``vec``)
``given``    whatever the result Value says (input, uniform, load): the Program tables check it
``none``     no result (store, output, texkill)

    >>> OPS["mad"].budget, OPS["mad"].arity
    ('alu', 3)
    >>> result_width("dp3", (3, 3))
    1
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable, Sequence

FLT_MAX = 3.4028234663852886e38  # D3D9 clamps the infinite factors of nrm to this


@dataclass(frozen=True)
class OpDef:
    name: str
    arity: int  # number of Src operands (-1 = variadic)
    evaluate: Callable[..., Any] | None  # None: executed specially (tex, load/store, I/O, derivatives)
    budget: str  # 'alu' | 'tex' | 'flow' | 'none' (free: swizzles, I/O plumbing)
    result: str = "same"  # see the module docstring
    per_component: bool = False  # a scalar instruction: paid once per result component
    pure: bool = True  # no side effects: CSE / DCE may touch it
    commutative: bool = False  # the first two sources may be swapped
    can_saturate: bool = True  # the _sat result modifier is allowed
    src_widths: tuple[int, ...] | None = None  # required source widths; None = the 'same' rule
    nonnegative_result: bool = False  # the result is >= 0 whatever the sources are (NaN aside)
    keeps_nonnegative: bool = False  # sources that are all >= 0 give a result >= 0
    doc: str = ""

    @property
    def foldable(self) -> bool:
        """Constant folding may evaluate it (pure and defined by ``evaluate``)."""
        return self.evaluate is not None and self.pure


# ---------------------------------------------------------------- meanings
def _dot(xp, a, b):
    return xp.sum(a * b, axis=0, keepdims=True)


def _dp2add(xp, a, b, c):
    return xp.sum(a[0:2] * b[0:2], axis=0, keepdims=True) + c


def _rcp(xp, a):
    return 1.0 / a


def _rsq(xp, a):
    return 1.0 / xp.sqrt(xp.abs(a))


def _nrm(xp, a):
    factor = xp.minimum(1.0 / xp.sqrt(_dot(xp, a, a)), FLT_MAX)
    return a * factor


def _sincos(xp, a):
    return xp.concatenate([xp.cos(a), xp.sin(a)], axis=0)


def _frc(xp, a):
    return a - xp.floor(a)


def _cmp(xp, a, b, c):
    return xp.where(a >= 0.0, b, c)


def _lrp(xp, a, b, c):
    return a * b + (1.0 - a) * c


def _crs(xp, a, b):
    x = a[1:2] * b[2:3] - a[2:3] * b[1:2]
    y = a[2:3] * b[0:1] - a[0:1] * b[2:3]
    z = a[0:1] * b[1:2] - a[1:2] * b[0:1]
    return xp.concatenate([x, y, z], axis=0)


def _compare(test: Callable[[Any, Any], Any]) -> Callable[..., Any]:
    return lambda xp, a, b: xp.where(test(a, b), 1.0, 0.0)


def _concat(xp, *srcs):
    lanes = max(s.shape[1] for s in srcs)
    return xp.concatenate([xp.broadcast_to(s, (s.shape[0], lanes)) for s in srcs], axis=0)


_T = dict(budget="tex", result="texel", pure=True, can_saturate=False)
_FREE = dict(budget="none", can_saturate=False)

_OP_LIST = [
    # --- arithmetic (D3D9 ps instructions)
    OpDef("mov", 1, lambda xp, a: a, "alu", keeps_nonnegative=True, doc="copy (swizzles and modifiers live on the source)"),
    OpDef("add", 2, lambda xp, a, b: a + b, "alu", commutative=True, keeps_nonnegative=True),
    OpDef("mul", 2, lambda xp, a, b: a * b, "alu", commutative=True, keeps_nonnegative=True),
    OpDef("mad", 3, lambda xp, a, b, c: a * b + c, "alu", commutative=True, keeps_nonnegative=True, doc="a*b + c"),
    OpDef("dp2add", 3, _dp2add, "alu", result="scalar", src_widths=(2, 2, 1), keeps_nonnegative=True, doc="a.x*b.x + a.y*b.y + c"),
    OpDef("dp3", 2, _dot, "alu", result="scalar", commutative=True, src_widths=(3, 3), keeps_nonnegative=True),
    OpDef("dp4", 2, _dot, "alu", result="scalar", commutative=True, src_widths=(4, 4), keeps_nonnegative=True),
    OpDef("rcp", 1, _rcp, "alu", per_component=True, keeps_nonnegative=True, doc="1/x; rcp(0) = +inf"),
    OpDef("rsq", 1, _rsq, "alu", per_component=True, nonnegative_result=True, doc="1/sqrt(|x|); rsq(0) = +inf"),
    OpDef("exp", 1, lambda xp, a: xp.exp2(a), "alu", per_component=True, nonnegative_result=True, doc="2^x"),
    OpDef("log", 1, lambda xp, a: xp.log2(xp.abs(a)), "alu", per_component=True, doc="log2|x|; log(0) = -inf"),
    OpDef("pow", 2, lambda xp, a, b: xp.power(xp.abs(a), b), "alu", per_component=True, nonnegative_result=True, doc="|a|^b"),
    OpDef("nrm", 1, _nrm, "alu", result="vec3", src_widths=(3,), doc="3-component normalize"),
    OpDef(
        "sincos", 1, _sincos, "alu", result="sincos", can_saturate=False, src_widths=(1,),
        doc="(cos x, sin x); x must already be range-reduced to [-pi, pi]",
    ),
    OpDef("frc", 1, _frc, "alu", can_saturate=False, nonnegative_result=True, doc="x - floor(x)"),
    OpDef("min", 2, lambda xp, a, b: xp.minimum(a, b), "alu", commutative=True, keeps_nonnegative=True),
    OpDef("max", 2, lambda xp, a, b: xp.maximum(a, b), "alu", commutative=True),
    OpDef("cmp", 3, _cmp, "alu", doc="a >= 0 ? b : c, per component"),
    OpDef("lrp", 3, _lrp, "alu", doc="a*b + (1-a)*c"),
    OpDef("abs", 1, lambda xp, a: xp.abs(a), "alu", nonnegative_result=True, doc="|x| (ps_3_0 uses the free _abs modifier instead)"),
    OpDef("crs", 2, _crs, "alu", result="vec3", src_widths=(3, 3), doc="cross product"),
    OpDef("dsx", 1, None, "alu", doc="screen-space x derivative (needs the pixel quad)"),
    OpDef("dsy", 1, None, "alu", doc="screen-space y derivative (needs the pixel quad)"),
    # --- compare helpers: 1.0 / 0.0 per component (legalize expands them to add + cmp)
    OpDef("slt", 2, _compare(lambda a, b: a < b), "alu", nonnegative_result=True, doc="a < b ? 1 : 0"),
    OpDef("sge", 2, _compare(lambda a, b: a >= b), "alu", nonnegative_result=True, doc="a >= b ? 1 : 0"),
    OpDef("seq", 2, _compare(lambda a, b: a == b), "alu", commutative=True, nonnegative_result=True, doc="a == b ? 1 : 0"),
    OpDef("sne", 2, _compare(lambda a, b: a != b), "alu", commutative=True, nonnegative_result=True, doc="a != b ? 1 : 0"),
    # --- texture (attrs: sampler, dim); executed by the sampler, not by evaluate
    OpDef("texld", 1, None, doc="sample at coord (2 components for 2d, 3 for cube / 3d)", **_T),
    OpDef("texldb", 2, None, doc="sample with an LOD bias (scalar second source)", **_T),
    OpDef("texldp", 1, None, doc="projective sample: coord.xyz / coord.w", **_T),
    OpDef("texldl", 2, None, doc="sample at an explicit LOD (scalar second source)", **_T),
    OpDef("texldd", 3, None, doc="sample with explicit gradients (coord, ddx, ddy)", **_T),
    OpDef(
        "texkill", 1, None, "tex", result="none", pure=False, can_saturate=False,
        doc="kills the lane where any component of the source is < 0",
    ),
    # --- plumbing: free, no instruction of their own
    OpDef("input", 0, None, result="given", doc="attrs name: a varying (Program.inputs)", **_FREE),
    OpDef(
        "uniform", -1, None, result="given",
        doc="attrs name, register (offset within the uniform); optional Src: dynamic register index",
        **_FREE,
    ),
    OpDef("load", -1, None, result="given", doc="attrs local; optional Src: array index", **_FREE),
    OpDef(
        "store", -1, None, result="none", pure=False,
        doc="attrs local, mask (components written, None = all); Srcs: value[, array index]",
        **_FREE,
    ),
    OpDef(
        "output", 1, None, result="none", pure=False, doc="attrs target: 'color0'..'color3' | 'depth'", **_FREE
    ),
    OpDef("vec", -1, _concat, result="concat", keeps_nonnegative=True, doc="the components of its sources, concatenated", **_FREE),
]

OPS: dict[str, OpDef] = {op.name: op for op in _OP_LIST}

TEXTURE_OPS = frozenset({"texld", "texldb", "texldp", "texldl", "texldd"})
COMPARE_OPS = frozenset({"slt", "sge", "seq", "sne"})
COORD_WIDTH = {"2d": 2, "cube": 3, "3d": 3}


def result_width(op: str, src_widths: Sequence[int], attrs: dict | None = None) -> int | None:
    """The width of ``op``'s result for sources of ``src_widths``; None for 'given' and 'none'."""
    rule = OPS[op].result
    if rule == "same":
        return max(src_widths) if src_widths else 1
    return {"scalar": 1, "vec3": 3, "sincos": 2, "texel": 4}.get(rule) if rule != "concat" else sum(src_widths)


def expected_src_widths(op: str, n_srcs: int, attrs: dict | None = None) -> tuple[int | None, ...] | None:
    """Source widths ``op`` requires (None entries: any width); None when the 'same' rule applies."""
    attrs = attrs or {}
    if op in TEXTURE_OPS:
        coord = 4 if op == "texldp" else COORD_WIDTH.get(attrs.get("dim", "2d"), 2)
        return {"texld": (coord,), "texldp": (4,), "texldb": (coord, 1), "texldl": (coord, 1),
                "texldd": (coord, coord, coord)}[op]
    return OPS[op].src_widths
