"""The IR passes, one per module, and the pipeline each profile runs.

Every pass is ``run(program, ctx) -> bool`` (True if it changed anything) and is tested on its own
(tests/test_passes.py); :func:`run_pipeline` can check the IR after every pass and names the pass
that broke it.  The pipelines (docs/ir.md explains the order):

* without flow control (ps_2_0 / ps_2_a / ps_2_b): specialise, cleanup*, loopcount, cleanup*, unroll, cleanup*,
  specialise, cleanup*,
  ifconvert, cleanup*, dotrows, selects, powsplit, peephole, madfuse, modifiers, cleanup*, schedule.  No If
  or Loop survives.
* with flow control (ps_3_0): the same without schedule, but unroll only takes the loops fxc
  unrolls and the short loops that index a local array (no relative addressing of temps), and
  ifconvert only flattens the Ifs free of loops and breaks that fxc flattens (``flowrules``); the
  _abs source modifier is used where the profile has it, and where the profile's
  ``vectorise`` rule says so, vectorise packs narrow instructions into vec4 ones (then cleanup*).

What a profile has (flow control, the _abs modifier, vectorising) is read from its
:class:`~smcheck.d3d9.profiles.Profile`, never from its name.

``cleanup*`` = mem2reg, fold, copyprop, cse, dce repeated until nothing changes.  Every pass
reports truthfully whether it changed the IR; :func:`run_pipeline` relies on that to skip a pass
whose input is the program it last left unchanged.
"""

from __future__ import annotations

from typing import Callable

from smcheck.d3d9.profiles import Profile, get_profile, names
from smcheck.ir import nodes as ir
from smcheck.ir.passes import (copyprop, cse, dce, dotrows, fold, ifconvert, loopcount, madfuse, mem2reg, modifiers,
               peephole, powsplit, schedule, selects, specialise, unroll, vectorise)
from smcheck.ir.passes.util import PassContext

Pass = Callable[[ir.Program, PassContext], bool]

CLEANUP = (mem2reg, fold, copyprop, cse, dce)


def context_for(profile: str | Profile, constants: dict | None = None, sink=None, *,
                precision: str | None = None) -> PassContext:
    """The context the passes see for ``profile`` (a name or a Profile), specialised on
    ``constants``, for a program that will run at ``precision`` (None: the profile's default;
    folding rounds to it)."""
    facts = _profile(profile)
    ctx = PassContext(facts.name, facts.flow_control, facts.has_abs_modifier, dict(constants or {}),
                      vectorise=facts.rules.vectorise, precision=precision or facts.default_precision)
    if sink is not None:
        ctx.sink = sink
    return ctx


def pipeline_for(profile: str | Profile) -> list:
    """The stages for ``profile`` (a name or a Profile): pass modules, or tuples of modules run to a
    fixed point."""
    facts = _profile(profile)
    # with flow control: fxc's choice; specialise again once unrolling and folding have made a
    # uniform array read by the loop counter (lightDir[i]) a read of one known element
    stages: list = [specialise, CLEANUP, loopcount, CLEANUP, unroll, CLEANUP, specialise, CLEANUP]
    stages += [ifconvert, CLEANUP, dotrows, selects, powsplit, peephole, madfuse, modifiers, CLEANUP]
    if facts.rules.vectorise:
        stages += [vectorise, CLEANUP]
    if not facts.flow_control:
        stages.append(schedule)  # last: the order registers are counted in
    return stages


def _profile(profile: str | Profile) -> Profile:
    if isinstance(profile, str) and profile not in names():
        raise ValueError(f"unknown profile {profile!r}")  # callers pass checked names: a bug
    return get_profile(profile)


def run_pipeline(program: ir.Program, ctx: PassContext, *, check: bool = False, max_rounds: int = 12,
                 rerun_unchanged: bool = False) -> ir.Program:
    """Run ``ctx.profile``'s stages on ``program``; ``check`` verifies the IR after every pass.

    A pass that changed nothing is not run again until another pass changes the program: it
    would see the same IR and change nothing again (every pass is deterministic, and returns
    True whenever it edits anything).  So the last round of a fixed point re-runs only the
    passes after the last change, and a cleanup after a pass that did nothing costs nothing.
    ``rerun_unchanged`` runs every pass every time anyway (tests check the skipping changes nothing).
    """
    from smcheck.ir.verify import verify_program

    edits = 0  # how many pass runs have changed the program so far
    unchanged_at: dict[str, int] = {}  # pass NAME -> ``edits`` when it last ran and changed nothing

    def apply(module) -> bool:
        nonlocal edits
        if not rerun_unchanged and unchanged_at.get(module.NAME) == edits:
            return False
        changed = module.run(program, ctx)
        if check:
            verify_program(program, after=module.NAME)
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
    verify_program(program, after="pipeline", flow_control=ctx.flow_control)
    return program
