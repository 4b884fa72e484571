"""The middle-end driver: typed AST -> IR -> the profile's pass pipeline -> ir.Program.

    >>> from smcheck.frontend.load import compile_source
    >>> fe = compile_source("uniform float k; void main() { gl_FragColor = vec4(k); }", "a.frag")
    >>> program = compile_program(fe, "ps_2_0", constants={"k": 0.25})
    >>> print(ir.format_program(program))
    output target=color0, (0.25, 0.25, 0.25, 0.25)

:func:`format_ir` is what ``smcheck ir FILE --profile P`` prints: the IR after the profile's
passes, with Values and Locals numbered by first appearance (``format_program(stable=True)``).
"""

from __future__ import annotations

import sys
from contextlib import contextmanager

from pathlib import Path
from typing import Mapping

from smcheck.ir import nodes as ir
from smcheck.diagnostics import SmcheckError, Span


def compile_program(
    frontend_result,
    profile: str,
    *,
    constants: dict | None = None,
    defines: Mapping[str, str] | None = None,
    check_each_pass: bool = False,
) -> ir.Program:
    """Lower a front-end result and run ``profile``'s passes.

    ``frontend_result`` is a :class:`~smcheck.frontend.load.FrontendResult` (or a typed
    TranslationUnit).  ``constants`` maps uniform names to values known from a scene
    (specialisation).  ``defines`` is accepted for symmetry with the front end: macros were
    already applied when the source was preprocessed.  User errors raise :class:`SmcheckError`.
    """
    from smcheck.ir import passes
    from smcheck.ir.verify import check_program
    from smcheck.ir.lower import lower_program

    unit = getattr(frontend_result, "unit", frontend_result)
    filename = getattr(frontend_result, "filename", "<none>")
    if unit is None or getattr(frontend_result, "ok", True) is False:
        sink = getattr(frontend_result, "sink", None)
        raise SmcheckError(sink.errors if sink is not None else [])
    with _deep_recursion(filename):
        program = lower_program(unit, filename)
        check_program(program, after="lower")
        ctx = passes.context_for(profile, constants)
        return passes.run_pipeline(program, ctx, check=check_each_pass)


#: Python frames the lowering may use: it recurses along expression chains (a 500-term sum is
#: ~1500 frames); the front end already refuses real nesting deeper than parse.MAX_NESTING.
RECURSION_LIMIT = 20_000


@contextmanager
def _deep_recursion(filename: str):
    """Let the lowering follow long chains; a chain too long even for that is a user error."""
    previous = sys.getrecursionlimit()
    sys.setrecursionlimit(max(previous, RECURSION_LIMIT))
    try:
        yield
    except RecursionError:
        raise SmcheckError.at(Span(filename, 1, 1), "shader too long for smcheck's lowering: an expression or "
                              "else-if chain has thousands of links; split it into statements",
                              "E-nesting") from None
    finally:
        sys.setrecursionlimit(previous)


def format_ir(
    path_or_frontend_result,
    profile: str,
    defines: Mapping[str, str] | None = None,
    *,
    constants: dict | None = None,
) -> str:
    """The IR of a shader after ``profile``'s pass pipeline, as text (one line per item).

    ``path_or_frontend_result`` is a shader file path (preprocessed with ``defines``) or an
    already built :class:`~smcheck.frontend.load.FrontendResult`.  Front-end and lowering errors raise
    :class:`SmcheckError` with located diagnostics.

        >>> from smcheck.frontend.load import compile_source
        >>> fe = compile_source("varying vec2 uv; void main() { gl_FragColor = vec4(uv, uv * 2.0); }", "b.frag")
        >>> print(format_ir(fe, "ps_3_0"), end="")
        %1:2 = input name=uv
        %2:2 = mul %1, 2.0
        %3:4 = vec %1, %2
        output target=color0, %3
    """
    if isinstance(path_or_frontend_result, (str, Path)):
        from smcheck.frontend.load import load_shader

        frontend = load_shader(path_or_frontend_result, defines)
    else:
        frontend = path_or_frontend_result
    program = compile_program(frontend, profile, constants=constants, defines=defines)
    return ir.format_program(program, stable=True) + "\n"
