"""Where a program may compute what GLSL leaves undefined: ``smcheck budget``'s ``W-ub-*`` warnings.

D3D9 hardware and GL drivers disagree there (``smcheck run --ub d3d9|gpu`` picks which the
interpreter follows): ``sqrt(-4)`` is 2 on D3D9 (``rsq`` takes ``|x|``) and NaN on llvmpipe, and so
are ``inversesqrt``, ``log``/``log2`` and ``pow`` of a negative; ``normalize(vec3(0))`` is 0 against
NaN; a NaN into ``min``/``max`` comes out on D3D9 and is dropped by the GPU; ``atan(0, 0)`` and
``x / 0`` divide by zero.  The check reads the program after the profile's passes (the one that
runs), op by op, and warns only where the sign facts of :mod:`smcheck.ir.passes.ranges` cannot
rule the case out: a length, a square, a clamped value, a texture read are never negative; a
positive constant, ``exp`` and ``rsq`` results are never zero.  Division and normalize are only
checked on values made of uniforms and constants (which a scene or an application may leave at
0): nothing bounds a varying, a texel or a local written in a loop away from zero, and warning on
every ``normalize(tsL)`` would bury the real cases.

    >>> from smcheck.frontend.load import compile_source
    >>> from smcheck.pipeline import compile_program
    >>> fe = compile_source("uniform float a; void main() { gl_FragColor = vec4(sqrt(a), sqrt(a * a), 0.0, 1.0); }", "a.frag")
    >>> [d.headline().split(" (")[0] for d in undefined_behaviour(compile_program(fe, "ps_3_0"))]
    ['a.frag:1:52: warning: sqrt or inversesqrt of a value that may be negative']
"""

from __future__ import annotations

from dataclasses import replace

from smcheck.diagnostics import Diagnostic
from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Inst, Src, Value
from smcheck.ir.ops import TEXTURE_OPS
from smcheck.ir.passes.ranges import nonnegative
from smcheck.ir.passes.util import const_values, same_src

MAX_DEPTH = 16
CONVENTION = "D3D9 and GL drivers give different results; smcheck run --ub d3d9|gpu picks one"
MESSAGES = {
    "W-ub-sqrt-negative": "sqrt or inversesqrt of a value that may be negative",
    "W-ub-log-negative": "log or log2 of a value that may be negative",
    "W-ub-pow-negative": "pow of a base that may be negative",
    "W-ub-normalize-zero": "normalize of a vector that may be zero",
    "W-ub-atan-zero": "atan(y, x) where y and x may both be zero",
    "W-ub-division-by-zero": "division by a value that may be zero",
    "W-ub-nan-minmax": "min or max of a value that may be NaN",
}
_NEGATIVE_OPERAND = {"rsq": "W-ub-sqrt-negative", "log": "W-ub-log-negative", "pow": "W-ub-pow-negative"}


def undefined_behaviour(program: ir.Program) -> list[Diagnostic]:
    """One warning per kind and source place where the program may hit undefined behaviour."""
    insts = [i for i in ir.instructions(program.body) if isinstance(i, Inst)]
    # a texel is never negative (scenes and D3D9 formats hold [0, 1]): seen as saturated here,
    # though not by the simplifiers (fxc does not know it either)
    defs = {i.result: replace(i, sat=True) if _never_negative(i) else i for i in insts if i.result is not None}
    may_nan: set[Value] = set()
    found: dict[tuple[str, object], Diagnostic] = {}
    for inst in insts:
        code = _kind(inst, defs, may_nan)
        if code is None:
            continue
        if inst.op in _NEGATIVE_OPERAND and inst.result is not None:
            may_nan.add(inst.result)
        if inst.span is not None:
            found.setdefault((code, inst.span), Diagnostic("warning", inst.span, f"{MESSAGES[code]} ({CONVENTION})", code))
    return list(found.values())


def _never_negative(inst: Inst) -> bool:
    """Facts the simplifiers' sign analysis lacks: a texel, ``dp2add x, x, 0`` (a 2D dot of a
    vector with itself) and ``mad x, x, c`` with a constant c >= 0."""
    if inst.op in TEXTURE_OPS:
        return True
    if inst.op == "dp2add":
        third = const_values(inst.args[2])
        return third is not None and same_src(inst.args[0], inst.args[1]) and all(v == 0 for v in third)
    if inst.op == "mad":  # x * x + c, c >= 0
        third = const_values(inst.args[2])
        return third is not None and same_src(inst.args[0], inst.args[1]) and all(v >= 0 for v in third)
    return False


def _kind(inst: Inst, defs: dict[Value, Inst], may_nan: set[Value]) -> str | None:
    op, args = inst.op, inst.args
    if op in _NEGATIVE_OPERAND and args and not nonnegative(args[0], defs):
        return _NEGATIVE_OPERAND[op]
    if op in ("nrm", "rcp") and _per_pixel(args[0], defs):
        return None  # no range facts about interpolants and texels: taken as non-degenerate
    if op == "nrm" and not _nonzero(args[0], defs):
        return "W-ub-normalize-zero"
    if op == "rcp":
        return _reciprocal_kind(args[0], defs)
    if op in ("min", "max") and any(_from_nan(a, defs, may_nan) for a in args):
        return "W-ub-nan-minmax"
    return None


def _reciprocal_kind(src: Src, defs: dict[Value, Inst]) -> str | None:
    inst = _def(src, defs)
    if inst is not None and inst.op == "rsq":
        return None  # sqrt(x) = rcp(rsq(x)): rsq is never 0
    if inst is not None and inst.op == "max" and all(a.abs for a in inst.args):
        # atan(y, x) divides by max(|y|, |x|)
        return None if any(_nonzero(a, defs) for a in inst.args) else "W-ub-atan-zero"
    return None if _nonzero(src, defs) else "W-ub-division-by-zero"


def _per_pixel(src: Src, defs: dict[Value, Inst], depth: int = 0) -> bool:
    """True when ``src`` depends on a varying, a texel, a derivative or a local a loop wrote (not
    only on uniforms and constants, which a scene or an application may well leave at 0)."""
    inst = _def(src, defs)
    if inst is None or depth > MAX_DEPTH:
        return inst is not None
    if inst.op in ("input", "dsx", "dsy", "load") or inst.op in TEXTURE_OPS:  # load: a local a loop wrote
        return True
    return any(_per_pixel(a, defs, depth + 1) for a in inst.args)


def _def(src: Src, defs: dict[Value, Inst]) -> Inst | None:
    return defs.get(src.ref) if isinstance(src.ref, Value) else None


def _nonzero(src: Src, defs: dict[Value, Inst]) -> bool:
    """True when no component ``src`` reads can be 0."""
    values = const_values(src)
    if values is not None:
        return all(v != 0 for v in values)
    return _positive(Src(src.ref, swizzle=src.swizzle), defs, 0)


def _positive(src: Src, defs: dict[Value, Inst], depth: int) -> bool:
    """True when every component is known to be > 0."""
    values = const_values(src)
    if values is not None:
        return all(v > 0 for v in values)
    inst = _def(src, defs)
    if inst is None or src.neg or depth > MAX_DEPTH:
        return False
    if inst.op in ("rsq", "exp"):
        return True
    if inst.op == "max":
        return any(_positive(a, defs, depth + 1) for a in inst.args)
    if inst.op == "add":  # positive + non-negative, either way round
        a, b = inst.args
        return (_positive(a, defs, depth + 1) and nonnegative(b, defs)) or (_positive(b, defs, depth + 1) and nonnegative(a, defs))
    if inst.op == "mad":  # a * b + c with a * b >= 0 and c > 0
        a, b, c = inst.args
        square = same_src(a, b) or (nonnegative(a, defs) and nonnegative(b, defs))
        return square and _positive(c, defs, depth + 1)
    return False


def _from_nan(src: Src, defs: dict[Value, Inst], may_nan: set[Value], depth: int = 0) -> bool:
    """True when ``src`` may carry a NaN from an op flagged above (through ALU ops)."""
    if not isinstance(src.ref, Value) or depth > MAX_DEPTH:
        return False
    if src.ref in may_nan:
        return True
    inst = defs.get(src.ref)
    if inst is None or inst.op in ("min", "max") or inst.sat:
        return False
    return any(_from_nan(a, defs, may_nan, depth + 1) for a in inst.args)
