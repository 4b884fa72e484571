"""The op table: every fact about every IR op, once, for every consumer.

Each :class:`OpDef` says what an op computes (``evaluate``), how wide its result is, which budget
it draws on, how the assembly emitter encodes it, and the properties the passes, the register
allocator, the interpreter and the code generators ask about.  Nothing outside this table keeps a
list of op names for a property: a consumer asks ``OPS[op].<fact>`` (or one of the sets below,
computed from the facts).  Slot costs per profile are the only op data elsewhere
(``smcheck/d3d9/data/costs.toml``, keyed by the same names; its loader refuses a table that misses
an op or names an unknown one).  The table is checked when this module is imported: an op whose
facts contradict each other (a ``scalar`` encoding that is not per component, a compare without
its assembly suffix, an ``evaluate`` of the wrong arity, ...) raises :class:`OpTableError`.

``evaluate(xp, *srcs)`` is written against an array namespace ``xp`` so the same definition serves
the numpy interpreter (``xp = numpy``, arrays shaped ``(width, lanes)``) and the constant folder
(``xp = smcheck.ir.foldxp``, a tiny pure-Python namespace that computes like numpy, so ``smcheck
budget`` never imports numpy).  Sources arrive already swizzled and negated / abs'ed, each shaped
``(src_width, lanes)`` (or ``(src_width, 1)`` for constants); a width-1 source of a per-component
op broadcasts the numpy way.  ``_sat`` and the precision mode's rounding of the result are
applied by the caller (the interpreter's ``finisher``, the folder's ``evaluate_const``, both the
same way).  The semantics are Direct3D 9's: ``rcp(0) = rsq(0) = +inf``, ``log`` and ``rsq`` take
``|x|``, ``pow`` uses ``|a|``, ``cmp(a, b, c) = a >= 0 ? b : c``, ``lrp(a, b, c) = a*b + (1-a)*c``.

Result widths (:func:`result_width`):

``same``     the widest source; every source is that wide or width 1 (replicated)
``scalar``   1 (dp2add, dp3, dp4 and the other reductions)
``vec3``     3 (nrm, crs)
``sincos``   2 (.x = cos, .y = sin)
``texel``    4 (every texture fetch)
``concat``   the sum of the source widths (``vec``)
``given``    whatever the result Value says (input, uniform, load): the Program tables check it
``none``     no result (store, output, texkill)

Encodings (``OpDef.encoding``, how ``emit_asm`` writes the op; the other facts follow from some):

``componentwise``  one D3D instruction, any write mask, component k from source component k
``scalar``         a scalar instruction (rcp rsq exp log pow): one replicated source component
                   per instruction, so a wider use is one instruction per component
``sincos``         scalar too (one source component), writes .x = cos and .y = sin
``dot``            dp2add / dp3 / dp4: a reduction into one component
``fixed3``         nrm, crs: .xyz of their own register
``compare``        slt sge seq sne: no pixel-shader instruction; ``add`` + ``cmp`` (or the
                   ``if_comp`` / ``break_comp`` suffix in ``OpDef.compare``)
``texture``        texld*: a texel in a whole register
``kill``           texkill
``vec``            no instruction: its pieces are written into one register
``register``       no instruction: input, uniform, load name a register that holds the value
``store``, ``output``  writes of a local's or an output register

    >>> OPS["mad"].budget, OPS["mad"].arity, OPS["rcp"].per_component, OPS["sincos"].per_component
    ('alu', 3, True, True)
    >>> result_width("dp3", (3, 3))
    1
    >>> sorted(COMPARE_OPS), OPS["sge"].compare
    (['seq', 'sge', 'slt', 'sne'], 'ge')
"""

from __future__ import annotations

import inspect
from dataclasses import KW_ONLY, dataclass
from typing import Any, Callable, Mapping, Sequence

FLT_MAX = 3.4028234663852886e38  # D3D9 clamps the infinite factors of nrm to this

BUDGETS = ("alu", "tex", "none")
RESULT_RULES = ("same", "scalar", "vec3", "sincos", "texel", "concat", "given", "none")
ENCODINGS = ("componentwise", "scalar", "sincos", "dot", "fixed3", "compare", "texture", "kill", "vec",
             "register", "store", "output")
#: Where a result lives: a temp an instruction writes, a register the value already sits in
#: (v#/t# inputs, c# constants, the temp of a local), or nowhere (no result).
RESULT_REGISTERS = ("temp", "input", "constant", "local", "none")
#: Profile capabilities an op needs (booleans of the same name in profiles.toml's limits).
FEATURES = ("gradients", "texldl")
COORD_WIDTH = {"2d": 2, "cube": 3, "3d": 3}
_RESULT_WIDTHS = {"scalar": 1, "vec3": 3, "sincos": 2, "texel": 4}
_NO_EVALUATE = ("texture", "kill", "register", "store", "output")  # executed by the interpreter itself
_PLUMBING = ("vec", "register", "store", "output")  # free: budget 'none'


class OpTableError(ValueError):
    """An op of the table lacks a fact or has facts that contradict each other."""


@dataclass(frozen=True)
class OpDef:
    name: str
    arity: int  # number of Src operands (-1 = variadic)
    evaluate: Callable[..., Any] | None  # None: executed specially (tex, load/store, I/O, derivatives)
    budget: str  # 'alu' | 'tex' | 'none' (free: swizzles, I/O plumbing)
    _: KW_ONLY
    result: str  # the result width rule (module docstring)
    encoding: str  # how emit_asm writes it (module docstring)
    result_register: str = "temp"  # RESULT_REGISTERS
    pure: bool = True  # no side effects: CSE / DCE may touch it
    commutative: bool = False  # the first two sources may be swapped
    can_saturate: bool = True  # the _sat result modifier is allowed
    # required source widths; None = the 'same' rule; "coord" = the sampler's coordinate width
    src_widths: tuple[int | str, ...] | None = None
    nonnegative_result: bool = False  # the result is >= 0 whatever the sources are (NaN aside)
    keeps_nonnegative: bool = False  # sources that are all >= 0 give a result >= 0
    transcendental: bool = False  # numpy's float32 version is not correctly rounded: run in float64, round once
    packable: bool = False  # vectorise may pack independent copies into one vec4 instruction
    compare: str | None = None  # the D3D comparison suffix (if_lt, break_ge, ...) of a compare helper
    feature: str | None = None  # the profile capability it needs (FEATURES)
    lod_in_w: bool = False  # its scalar bias / LOD source travels in the coordinate's .w
    dst_not_src: tuple[int, ...] = ()  # sources whose register the result must not share (D3D9 rule)
    attrs: tuple[str, ...] = ()  # the Inst attributes it needs (the IR text parser checks them)
    flow_weight: int = 1  # fxc's size of it when deciding to flatten an If or unroll a loop (flowrules)
    derivative: bool = False  # differences values across the pixel quad (dsx, dsy)
    implicit_lod: bool = False  # a fetch whose LOD comes from the quad's coordinate differences
    #: what GL drivers (llvmpipe) compute where GLSL leaves the result undefined and D3D9 hardware
    #: (``evaluate``) defines one; ``smcheck run --ub gpu`` runs it (None: the two agree)
    evaluate_gpu: Callable[..., Any] | None = None
    doc: str = ""

    @property
    def foldable(self) -> bool:
        """Constant folding may evaluate it (pure and defined by ``evaluate``)."""
        return self.evaluate is not None and self.pure

    @property
    def per_component(self) -> bool:
        """A scalar instruction: it reads one replicated component of each source, so a use
        that reads k distinct components is k instructions (a vec3 ``rcp`` is three ``rcp``).
        D3D9 requires a replicate swizzle on the sources of rcp, rsq, exp, log, pow and sincos,
        and every fxc listing of tests/golden/refcompile writes them one component at a time."""
        return self.encoding in ("scalar", "sincos")

    @property
    def fixed_layout(self) -> bool:
        """Its result sits at fixed components of its register (a texel, nrm / crs .xyz,
        sincos .xy), so the emitter cannot move it to other components."""
        return self.encoding in ("texture", "fixed3", "sincos")

    @property
    def writes_in_place(self) -> bool:
        """The emitter may compute it straight into a local's or an output's register: not
        plumbing, not an expansion that reads back its own destination (the compares) or
        clobbers it (SM2 sincos)."""
        return self.encoding not in ("register", "vec", "sincos", "compare")

    @property
    def needs_temp(self) -> bool:
        """Its result takes a temp register (inputs and uniforms stay in v#/t# and c#)."""
        return self.result_register in ("temp", "local")

    @property
    def computed(self) -> bool:
        """An instruction of its own writes the result, so it can target any register (the
        value of an input, uniform or load must be copied to get elsewhere)."""
        return self.result_register == "temp"

    @property
    def statement(self) -> bool:
        """It has no result: an effect (store, output, texkill)."""
        return self.result == "none"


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
    def evaluate(xp, a, b):
        return xp.where(test(a, b), 1.0, 0.0)

    return evaluate


def _concat(xp, *srcs):
    lanes = max(s.shape[1] for s in srcs)
    return xp.concatenate([xp.broadcast_to(s, (s.shape[0], lanes)) for s in srcs], axis=0)


_ALU = dict(result="same", encoding="componentwise")
_ALU_PACKABLE = dict(_ALU, packable=True)
_SCALAR = dict(result="same", encoding="scalar")
_COMPARE = dict(result="same", encoding="compare", nonnegative_result=True)
_T = dict(result="texel", encoding="texture", can_saturate=False, attrs=("sampler", "dim"))
_FREE = dict(can_saturate=False)

_OP_LIST = [
    # --- arithmetic (D3D9 ps instructions)
    OpDef("mov", 1, lambda xp, a: a, "alu", **_ALU_PACKABLE, keeps_nonnegative=True,
          doc="copy (swizzles and modifiers live on the source)"),
    OpDef("add", 2, lambda xp, a, b: a + b, "alu", **_ALU_PACKABLE, commutative=True, keeps_nonnegative=True),
    OpDef("mul", 2, lambda xp, a, b: a * b, "alu", **_ALU_PACKABLE, commutative=True, keeps_nonnegative=True),
    OpDef("mad", 3, lambda xp, a, b, c: a * b + c, "alu", **_ALU_PACKABLE, commutative=True,
          keeps_nonnegative=True, doc="a*b + c (the product rounded first: not fused)"),
    OpDef("dp2add", 3, _dp2add, "alu", result="scalar", encoding="dot", src_widths=(2, 2, 1),
          keeps_nonnegative=True, doc="a.x*b.x + a.y*b.y + c"),
    OpDef("dp3", 2, _dot, "alu", result="scalar", encoding="dot", commutative=True, src_widths=(3, 3),
          keeps_nonnegative=True),
    OpDef("dp4", 2, _dot, "alu", result="scalar", encoding="dot", commutative=True, src_widths=(4, 4),
          keeps_nonnegative=True),
    OpDef("rcp", 1, _rcp, "alu", **_SCALAR, keeps_nonnegative=True, doc="1/x; rcp(0) = +inf"),
    OpDef("rsq", 1, _rsq, "alu", **_SCALAR, nonnegative_result=True, doc="1/sqrt(|x|); rsq(0) = +inf",
          evaluate_gpu=lambda xp, a: 1.0 / xp.sqrt(a)),
    OpDef("exp", 1, lambda xp, a: xp.exp2(a), "alu", **_SCALAR, transcendental=True, flow_weight=4,
          nonnegative_result=True, doc="2^x"),
    OpDef("log", 1, lambda xp, a: xp.log2(xp.abs(a)), "alu", **_SCALAR, transcendental=True, flow_weight=4,
          doc="log2|x|; log(0) = -inf", evaluate_gpu=lambda xp, a: xp.log2(a)),
    OpDef("pow", 2, lambda xp, a, b: xp.power(xp.abs(a), b), "alu", **_SCALAR, transcendental=True, flow_weight=9,
          nonnegative_result=True, dst_not_src=(1,), doc="|a|^b",
          evaluate_gpu=lambda xp, a, b: xp.where(a < 0, xp.nan, xp.power(xp.abs(a), b))),
    OpDef("nrm", 1, _nrm, "alu", result="vec3", encoding="fixed3", src_widths=(3,), dst_not_src=(0,),
          doc="3-component normalize", evaluate_gpu=lambda xp, a: a * (1.0 / xp.sqrt(_dot(xp, a, a)))),
    OpDef("sincos", 1, _sincos, "alu", result="sincos", encoding="sincos", can_saturate=False, src_widths=(1,),
          transcendental=True, flow_weight=4, dst_not_src=(0,),
          doc="(cos x, sin x); x must already be range-reduced to [-pi, pi]"),
    OpDef("frc", 1, _frc, "alu", **_ALU_PACKABLE, can_saturate=False, nonnegative_result=True, doc="x - floor(x)"),
    OpDef("min", 2, lambda xp, a, b: xp.minimum(a, b), "alu", **_ALU_PACKABLE, commutative=True,
          keeps_nonnegative=True, evaluate_gpu=lambda xp, a, b: xp.fmin(a, b)),
    OpDef("max", 2, lambda xp, a, b: xp.maximum(a, b), "alu", **_ALU_PACKABLE, commutative=True,
          evaluate_gpu=lambda xp, a, b: xp.fmax(a, b)),
    OpDef("cmp", 3, _cmp, "alu", **_ALU_PACKABLE, doc="a >= 0 ? b : c, per component"),
    OpDef("lrp", 3, _lrp, "alu", **_ALU_PACKABLE, dst_not_src=(0, 2), doc="a*b + (1-a)*c"),
    OpDef("abs", 1, lambda xp, a: xp.abs(a), "alu", **_ALU_PACKABLE, nonnegative_result=True,
          doc="|x| (ps_3_0 uses the free _abs modifier instead)"),
    OpDef("crs", 2, _crs, "alu", result="vec3", encoding="fixed3", src_widths=(3, 3), dst_not_src=(0, 1),
          doc="cross product"),
    OpDef("dsx", 1, None, "alu", **_ALU, derivative=True, feature="gradients",
          doc="screen-space x derivative (needs the pixel quad)"),
    OpDef("dsy", 1, None, "alu", **_ALU, derivative=True, feature="gradients",
          doc="screen-space y derivative (needs the pixel quad)"),
    # --- compare helpers: 1.0 / 0.0 per component (the selects pass expands them to add + cmp)
    OpDef("slt", 2, _compare(lambda a, b: a < b), "alu", **_COMPARE, compare="lt", doc="a < b ? 1 : 0"),
    OpDef("sge", 2, _compare(lambda a, b: a >= b), "alu", **_COMPARE, compare="ge", doc="a >= b ? 1 : 0"),
    OpDef("seq", 2, _compare(lambda a, b: a == b), "alu", **_COMPARE, compare="eq", commutative=True,
          doc="a == b ? 1 : 0"),
    OpDef("sne", 2, _compare(lambda a, b: a != b), "alu", **_COMPARE, compare="ne", commutative=True,
          doc="a != b ? 1 : 0"),
    # --- texture (attrs: sampler, dim); executed by the sampler, not by evaluate
    OpDef("texld", 1, None, "tex", **_T, src_widths=("coord",), implicit_lod=True,
          doc="sample at coord (2 components for 2d, 3 for cube / 3d)"),
    OpDef("texldb", 2, None, "tex", **_T, src_widths=("coord", 1), implicit_lod=True, lod_in_w=True,
          doc="sample with an LOD bias (scalar second source)"),
    OpDef("texldp", 1, None, "tex", **_T, src_widths=(4,), implicit_lod=True,
          doc="projective sample: coord.xyz / coord.w"),
    OpDef("texldl", 2, None, "tex", **_T, src_widths=("coord", 1), lod_in_w=True, feature="texldl",
          doc="sample at an explicit LOD (scalar second source)"),
    OpDef("texldd", 3, None, "tex", **_T, src_widths=("coord", "coord", "coord"), feature="gradients",
          doc="sample with explicit gradients (coord, ddx, ddy)"),
    OpDef("texkill", 1, None, "tex", result="none", encoding="kill", result_register="none", pure=False,
          can_saturate=False, doc="kills the lane where any component of the source is < 0"),
    # --- plumbing: free, no instruction of their own
    OpDef("input", 0, None, "none", result="given", encoding="register", result_register="input", attrs=("name",),
          **_FREE,
          doc="attrs name: a varying (Program.inputs)"),
    OpDef("uniform", -1, None, "none", result="given", encoding="register", result_register="constant",
          attrs=("name",), **_FREE,
          doc="attrs name, register (offset within the uniform); optional Src: dynamic register index"),
    OpDef("load", -1, None, "none", result="given", encoding="register", result_register="local", attrs=("local",),
          **_FREE,
          doc="attrs local; optional Src: array index"),
    OpDef("store", -1, None, "none", result="none", encoding="store", result_register="none", pure=False,
          attrs=("local",), **_FREE,
          doc="attrs local, mask (components written, None = all); Srcs: value[, array index]"),
    OpDef("output", 1, None, "none", result="none", encoding="output", result_register="none", pure=False,
          attrs=("target",), **_FREE,
          doc="attrs target: 'color0'..'color3' | 'depth'"),
    OpDef("vec", -1, _concat, "none", result="concat", encoding="vec", keeps_nonnegative=True, **_FREE,
          doc="the components of its sources, concatenated"),
]


# ---------------------------------------------------------------- checking the table
def _problems(op: OpDef) -> list[str]:
    """What is wrong with ``op``'s facts (empty when nothing is)."""
    checks = [
        (op.budget in BUDGETS, f"budget {op.budget!r} is not one of {BUDGETS}"),
        (op.result in RESULT_RULES, f"result {op.result!r} is not one of {RESULT_RULES}"),
        (op.encoding in ENCODINGS, f"encoding {op.encoding!r} is not one of {ENCODINGS}"),
        (op.result_register in RESULT_REGISTERS,
         f"result_register {op.result_register!r} is not one of {RESULT_REGISTERS}"),
        (op.feature in (None, *FEATURES), f"feature {op.feature!r} is not one of {FEATURES}"),
        ((op.evaluate is None) == (op.encoding in _NO_EVALUATE or op.derivative),
         "evaluate must be given exactly when the interpreter can compute it from its sources"),
        (op.evaluate is None or _evaluate_takes(op.evaluate, op.arity),
         f"evaluate must take xp and {op.arity} sources"),
        (op.src_widths is None or op.arity < 0 or len(op.src_widths) == op.arity,
         "src_widths must give one width per source"),
        ((op.budget == "none") == (op.encoding in _PLUMBING),
         "plumbing (encoding vec/register/store/output) is exactly budget 'none'"),
        ((op.budget == "tex") == (op.encoding in ("texture", "kill")),
         "budget 'tex' is exactly the texture and kill encodings"),
        ((op.result == "none") == (op.result_register == "none"), "an op without a result has result_register 'none'"),
        (op.result != "none" or not op.pure, "an op without a result must be impure (else DCE deletes it)"),
        ((op.encoding == "register") == (op.result_register in ("input", "constant", "local")),
         "the register encoding is exactly the results that already sit in a register"),
        ((op.compare is not None) == (op.encoding == "compare"), "a compare helper (and only one) names its D3D suffix"),
        (not op.transcendental or (op.evaluate is not None and op.budget == "alu"),
         "a transcendental is an ALU op with an evaluate"),
        (not op.packable or (op.encoding == "componentwise" and op.foldable),
         "only pure componentwise ops with an evaluate pack"),
        (not op.per_component or op.src_widths == (1,) or op.result == "same",
         "a scalar op computes the 'same' width"),
        (op.encoding != "texture" or op.attrs == ("sampler", "dim"), "a texture fetch needs its sampler and dim"),
        (not op.lod_in_w and not op.implicit_lod or op.encoding == "texture", "LOD facts belong to texture fetches"),
        (op.encoding != "texture" or op.src_widths is not None, "a texture fetch gives its source widths"),
        (not op.derivative or op.encoding == "componentwise", "a derivative is componentwise"),
        (not (op.can_saturate and op.budget != "alu"), "only ALU ops take _sat"),
        (all(0 <= i < op.arity for i in op.dst_not_src), "dst_not_src names sources the op has"),
    ]
    return [message for ok, message in checks if not ok]


def _evaluate_takes(evaluate: Callable[..., Any], arity: int) -> bool:
    params = list(inspect.signature(evaluate).parameters.values())
    if arity < 0:
        return any(p.kind is p.VAR_POSITIONAL for p in params)
    return len(params) == arity + 1 and all(p.kind is p.POSITIONAL_OR_KEYWORD for p in params)


def check_table(ops: Sequence[OpDef]) -> dict[str, OpDef]:
    """``ops`` by name, after checking every op's facts; raises :class:`OpTableError`."""
    table: dict[str, OpDef] = {}
    for op in ops:
        if op.name in table:
            raise OpTableError(f"op '{op.name}' is defined twice")
        problems = _problems(op)
        if problems:
            raise OpTableError(f"op '{op.name}': " + "; ".join(problems))
        table[op.name] = op
    return table


OPS: Mapping[str, OpDef] = check_table(_OP_LIST)

TEXTURE_OPS = frozenset(name for name, op in OPS.items() if op.encoding == "texture")
COMPARE_OPS = frozenset(name for name, op in OPS.items() if op.encoding == "compare")


def result_width(op: str, src_widths: Sequence[int], attrs: dict | None = None) -> int | None:
    """The width of ``op``'s result for sources of ``src_widths``; None for 'given' and 'none'."""
    rule = OPS[op].result
    if rule == "same":
        return max(src_widths) if src_widths else 1
    if rule == "concat":
        return sum(src_widths)
    return _RESULT_WIDTHS.get(rule)


def expected_src_widths(op: str, n_srcs: int, attrs: dict | None = None) -> tuple[int | None, ...] | None:
    """Source widths ``op`` requires (None entries: any width); None when the 'same' rule applies.
    A texture fetch's coordinates are as wide as its sampler's ``dim`` needs."""
    widths = OPS[op].src_widths
    if widths is None:
        return None
    coord = COORD_WIDTH.get((attrs or {}).get("dim", "2d"), 2)
    return tuple(coord if w == "coord" else w for w in widths)
