"""The IR passes, one per module, and the pipeline each profile runs.

Every pass is ``run(program, ctx) -> bool`` (True if it changed anything) and is tested on its own
(tests/test_passes.py); :func:`run_pipeline` can check the IR after every pass and names the pass
that broke it.  The pipelines (docs/ir.md explains the order):

* ps_2_0 / ps_2_a / ps_2_b: specialise, cleanup*, unroll, cleanup*, ifconvert, cleanup*,
  dotrows, selects, powsplit, madfuse, modifiers, cleanup*, schedule.  No If or Loop survives.
* ps_3_0: the same without schedule, but unroll only takes the loops that index a local array (no
  relative addressing of temps); ifconvert only flattens Ifs free of loops and breaks, the _abs
  source modifier is used, and vectorise packs narrow instructions into vec4 ones (then cleanup*).

``cleanup*`` = mem2reg, fold, copyprop, cse, dce repeated until nothing changes.  Every pass
reports truthfully whether it changed the IR; :func:`run_pipeline` relies on that to skip a pass
whose input is the program it last left unchanged.
"""

from __future__ import annotations

from typing import Callable

from smcheck.ir import nodes as ir
from smcheck.ir.passes import (copyprop, cse, dce, dotrows, fold, ifconvert, madfuse, mem2reg, modifiers, powsplit, schedule,
               selects, specialise, unroll, vectorise)
from smcheck.ir.passes.util import PassContext

Pass = Callable[[ir.Program, PassContext], bool]
FLOW_CONTROL_PROFILES = {"ps_3_0"}
ABS_MODIFIER_PROFILES = {"ps_3_0"}
PROFILES = ("ps_2_0", "ps_2_a", "ps_2_b", "ps_3_0")

CLEANUP = (mem2reg, fold, copyprop, cse, dce)


def context_for(profile: str, constants: dict | None = None, sink=None) -> PassContext:
    ctx = PassContext(profile, profile in FLOW_CONTROL_PROFILES, profile in ABS_MODIFIER_PROFILES,
                      dict(constants or {}))
    if sink is not None:
        ctx.sink = sink
    return ctx


def pipeline_for(profile: str) -> list:
    """The stages for ``profile``: pass modules, or tuples of modules run to a fixed point."""
    if profile not in PROFILES:
        raise ValueError(f"unknown profile {profile!r}")
    stages: list = [specialise, CLEANUP, unroll, CLEANUP]  # ps_3_0: only loops that index arrays
    stages += [ifconvert, CLEANUP, dotrows, selects, powsplit, madfuse, modifiers, CLEANUP]
    if profile == "ps_3_0":
        stages += [vectorise, CLEANUP]  # ps_2_0's swizzle limits keep fxc's code scalar there
    if profile not in FLOW_CONTROL_PROFILES:
        stages.append(schedule)  # last: the order registers are counted in
    return stages


def run_pipeline(program: ir.Program, ctx: PassContext, *, check: bool = False, max_rounds: int = 12,
                 rerun_unchanged: bool = False) -> ir.Program:
    """Run ``ctx.profile``'s stages on ``program``; ``check`` verifies the IR after every pass.

    A pass that changed nothing is not run again until another pass changes the program: it
    would see the same IR and change nothing again (every pass is deterministic, and returns
    True whenever it edits anything).  So the last round of a fixed point re-runs only the
    passes after the last change, and a cleanup after a pass that did nothing costs nothing.
    ``rerun_unchanged`` runs every pass every time anyway (tests check the skipping changes nothing).
    """
    from smcheck.ir.verify import check_program

    edits = 0  # how many pass runs have changed the program so far
    unchanged_at: dict[str, int] = {}  # pass NAME -> ``edits`` when it last ran and changed nothing

    def apply(module) -> bool:
        nonlocal edits
        if not rerun_unchanged and unchanged_at.get(module.NAME) == edits:
            return False
        changed = module.run(program, ctx)
        if check:
            check_program(program, after=module.NAME)
        if changed:
            edits += 1
        else:
            unchanged_at[module.NAME] = edits
        return changed

    for stage in pipeline_for(ctx.profile):
        if isinstance(stage, tuple):
            for _ in range(max_rounds):
                if not any([apply(m) for m in stage]):
                    break
        else:
            apply(stage)
    program.profile = ctx.profile
    check_program(program, after="pipeline", flow_control=ctx.flow_control)
    return program
