"""What fxc does with the flow control of a ps_3_0 shader: which Ifs it flattens, which loops it unrolls.

Not a pass: the measured rules that ``ifconvert`` and ``unroll`` apply in a profile with flow
control (ps_2_x flattens and unrolls everything).  Every rule was measured with Microsoft's
compiler (d3dcompiler_47, GLSL through glslang and spirv-cross, no ``[branch]`` / ``[loop]``
attributes, which GLSL cannot write); docs/cost-model.md ("Flow control in ps_3_0") has the
shaders and the listings.

**Ifs** (:func:`flattens`; Ifs that hold a loop or a jump are never flattened):

* an If with a gradient in it (an implicit-LOD fetch or ``dsx`` / ``dsy``) of a computed value,
  not a raw interpolant, is flattened whatever its size (a derivative of a value computed in
  divergent flow is undefined; ``texture2D(tex, uv * 2.0)`` in an If is flattened, whether ``uv *
  2.0`` is computed inside or before it);
* otherwise an If that holds any texture fetch stays a branch (``if_lt`` / ``texld r0, v0`` /
  ``add`` / ``else`` / ``mov`` / ``endif`` for ``if (c) p += texture2D(tex, uv).xy``; a texldb,
  texldp or texldl likewise, even with one instruction in the branch);
* otherwise (arithmetic only) it is flattened when both arms together weigh at most
  ``FLATTEN_WEIGHT`` (48): 48 ``mad``s are flattened, 49 are a branch.  An instruction weighs 1,
  ``exp`` / ``log`` 4, ``sincos`` 4 and ``pow`` 9 per component (``OpDef.flow_weight``; measured at the threshold: 44 mads
  and an ``exp2`` flatten, 45 do not); a ``mul`` that ``madfuse`` will merge into its ``add``s
  weighs nothing, because fxc weighs the ``mad``.

**Loops** (:func:`unrolls`; inner loops are decided first, and a loop that holds a loop stays):

* a loop that runs once is always unrolled;
* a loop that computes a gradient and can leave early (``break`` / ``return`` / ``continue``) is
  unrolled, whatever its count (X3553 "can't use gradient instructions in loops with break,
  forcing loop to unroll"); without a known count that is Microsoft's X3511 refusal;
* otherwise a loop that holds a texture fetch, or ``exp`` / ``log`` / ``pow`` / ``sincos`` (the
  transcendentals, ``OpDef.transcendental``), stays a
  loop (``rep``), even for 2 trips;
* otherwise (arithmetic only) a loop that cannot leave early is unrolled (measured up to 1000
  trips), and one that can is unrolled when it runs at most ``BREAK_UNROLL_TRIPS`` (15) times and
  its body weighs at most ``FLATTEN_WEIGHT``: 15 trips unrolled, 16 kept; 43 mads unrolled, 44
  kept.
"""

from __future__ import annotations

from smcheck.ir import nodes as ir
from smcheck.ir.nodes import Block, If, Inst, Loop, Value
from smcheck.ir.ops import OPS

FLATTEN_WEIGHT = 48  # the heaviest arithmetic If fxc flattens, and the heaviest break-loop body it unrolls
BREAK_UNROLL_TRIPS = 15  # the longest arithmetic loop with a break that fxc unrolls


def flattens(node: If, producers: dict[Value, Inst]) -> bool:
    """Whether fxc flattens this If (one with no loop or jump in it) into selects in ps_3_0;
    ``producers`` maps the program's Values to the instructions that define them."""
    arms = (node.then, node.otherwise)
    if any(isinstance(i, If) for arm in arms for i in ir.walk(arm)):
        return False  # an If kept inside stays a branch, so the one around it does too
    if any(_gradient_of_computed(arm, producers) for arm in arms):
        return True
    if any(_fetches(arm) for arm in arms):
        return False
    return weight(arms) <= FLATTEN_WEIGHT


def unrolls(loop: Loop) -> bool:
    """Whether fxc unrolls this loop in ps_3_0 (see the module docstring); a loop it must unroll
    but cannot count is for the caller to refuse (:func:`must_unroll`)."""
    trips = trip_bound(loop)
    if trips == 1:
        return True
    if trips is None or any(isinstance(i, Loop) for b in (loop.body, loop.continuing) for i in ir.walk(b)):
        return False
    if must_unroll(loop):
        return True
    insts = [i for b in (loop.body, loop.continuing) for i in ir.instructions(b)]
    # a fetch or a transcendental keeps a loop a loop (measured: rcp, rsq, nrm, frc, lrp, cmp do not)
    if any(OPS[i.op].budget == "tex" and i.op != "texkill" or OPS[i.op].transcendental for i in insts):
        return False
    if not leaves_early(loop):
        return True
    return trips <= BREAK_UNROLL_TRIPS and weight((loop.body, loop.continuing)) <= FLATTEN_WEIGHT


def must_unroll(loop: Loop) -> bool:
    """A gradient in a loop that can leave early: fxc has to unroll it (X3553)."""
    blocks = (loop.body, loop.continuing)
    gradient = any(_is_gradient(i) for b in blocks for i in ir.instructions(b))
    return gradient and leaves_early(loop)


def trip_bound(loop: Loop) -> int | None:
    return loop.trip_count if loop.trip_count is not None else loop.max_trips


def leaves_early(loop: Loop) -> bool:
    """A ``break`` / ``return`` of this loop other than a counted loop's exit test: the lowering
    and ``loopcount`` set ``trip_count`` only for a loop that has no other."""
    return loop.trip_count is None


def weight(blocks) -> int:
    """fxc's size of the arithmetic in ``blocks`` (the module docstring's weights)."""
    insts = [i for b in blocks for i in ir.instructions(b)]
    readers: dict[Value, list[Inst]] = {}
    for inst in insts:
        for a in inst.args:
            if isinstance(a.ref, Value):
                readers.setdefault(a.ref, []).append(inst)
    total = 0
    for inst in insts:
        op = OPS[inst.op]
        if op.budget == "none" or inst.op == "mul" and _fused(inst, readers):
            continue
        per = op.flow_weight
        total += per * (_components(inst) if op.per_component else 1)
    return total


def _fused(mul: Inst, readers: dict[Value, list[Inst]]) -> bool:
    users = readers.get(mul.result, []) if mul.result is not None else []
    return bool(users) and all(u.op == "add" for u in users)


def _components(inst: Inst) -> int:
    return max([1, *(len(set(a.components)) for a in inst.args)])


def _is_gradient(inst: Inst) -> bool:
    op = OPS[inst.op]
    return op.implicit_lod or op.derivative


def _gradient_of_computed(arm: Block, producers: dict[Value, Inst]) -> bool:
    """A gradient in ``arm`` whose operand is not a raw interpolant (an ``input`` as it is)."""
    for inst in ir.instructions(arm):
        if _is_gradient(inst) and inst.args:
            src = inst.args[0]
            source = producers.get(src.ref) if isinstance(src.ref, Value) else None
            if source is None or source.op != "input" or src.neg or src.abs:
                return True
    return False


def _fetches(arm: Block) -> bool:
    return any(OPS[i.op].budget == "tex" and i.op != "texkill" for i in ir.instructions(arm))
