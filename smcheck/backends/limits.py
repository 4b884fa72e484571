"""The interpreter's run-time limits, shared by both backends (``interp`` and ``interp_numba``).

A profile with loops stops every loop after its ``loop_iterations_max`` and every lane after its
``executed_max`` (ps_3_0: 255 and 65536, data/profiles.toml); the others have no loops once
unrolled, so they get a generous guard that only keeps a broken program from hanging.

    >>> Limits.for_profile("ps_3_0"), Limits.for_profile("ps_2_0") is GUARD_LIMITS
    (Limits(max_loop_iterations=255, max_executed=65536), True)

Nothing here imports numpy.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    """Run-time limits; ``for_profile`` gives a profile's, or a guard so nothing can hang."""

    max_loop_iterations: int
    max_executed: int

    @classmethod
    def for_profile(cls, profile: str | None) -> "Limits":
        """The limits of the profile called ``profile``; the guard for a profile without loops,
        or for None (a hand-built program that names no profile)."""
        from smcheck.d3d9.profiles import get_profile

        if profile is None or not get_profile(profile).limits.loops:
            return GUARD_LIMITS
        limits = get_profile(profile).limits
        return cls(limits.loop_iterations_max, limits.executed_max)


GUARD_LIMITS = Limits(max_loop_iterations=65536, max_executed=1 << 22)
