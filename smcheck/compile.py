"""The middle-end driver: typed AST -> IR -> the profile's pass pipeline -> ir.Program.

    >>> from smcheck.frontend import compile_source
    >>> fe = compile_source("uniform float k; void main() { gl_FragColor = vec4(k); }", "a.frag")
    >>> program = compile_program(fe, "ps_2_0", constants={"k": 0.25})
    >>> print(ir.format_program(program))
    output target=color0, (0.25, 0.25, 0.25, 0.25)
"""

from __future__ import annotations

from typing import Mapping

from . import ir
from .diagnostics import SmcheckError


def compile_program(
    frontend_result,
    profile: str,
    *,
    constants: dict | None = None,
    defines: Mapping[str, str] | None = None,
    check_each_pass: bool = False,
) -> ir.Program:
    """Lower a front-end result and run ``profile``'s passes.

    ``frontend_result`` is a :class:`~smcheck.frontend.FrontendResult` (or a typed
    TranslationUnit).  ``constants`` maps uniform names to values known from a scene
    (specialisation).  ``defines`` is accepted for symmetry with the front end: macros were
    already applied when the source was preprocessed.  User errors raise :class:`SmcheckError`.
    """
    from . import passes
    from .ircheck import check_program
    from .lower import lower_program

    unit = getattr(frontend_result, "unit", frontend_result)
    filename = getattr(frontend_result, "filename", "<none>")
    if unit is None or getattr(frontend_result, "ok", True) is False:
        sink = getattr(frontend_result, "sink", None)
        raise SmcheckError(sink.errors if sink is not None else [])
    program = lower_program(unit, filename)
    check_program(program, after="lower")
    ctx = passes.context_for(profile, constants)
    return passes.run_pipeline(program, ctx, check=check_each_pass)
