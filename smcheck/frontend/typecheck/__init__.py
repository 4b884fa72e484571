"""Stage 3: the GLSL type checker.

``check(unit, sink)`` returns a *new* :class:`~smcheck.frontend.glsl_ast.TranslationUnit` in which every
expression has ``ty``, every :class:`Name` / :class:`Declarator` / :class:`Param` has its
:class:`Symbol`, every :class:`Call` / :class:`FunctionDecl` its :class:`FunctionRef`, and every
swizzle :class:`Field` its component indices:

    before:  Binary op='*'  (Name 'n')  (FloatLit 2.0)            # ty / ref all None
    after:   Binary op='*' ty=vec3  (Name 'n' ty=vec3 ref=local:n)  (FloatLit 2.0 ty=float)

Every rule violation becomes a located error in the sink and the checker keeps going: a bad
expression gets :data:`ERROR` as its type, and anything built on an :data:`ERROR` operand stays
silent, so one mistake yields one message.  Version rules follow ``unit.version`` / ``unit.es``
(``#version 330`` is treated as the core profile) and the ``#extension`` directives in force.

Built-in variables resolve to ``Symbol(kind='builtin')`` with ``direction`` 'out' for writable
outputs (gl_FragColor, gl_FragData, gl_FragDepth) and 'in' otherwise; built-in constants carry
``const_value``.  A user function's :class:`FunctionRef` is shared by its prototype, definition
and every call; its ``decl`` is filled in once, right after the definition has been typed.

The checker is one class, :class:`_Checker`, composed of one mixin per kind of construct, each in
its own module:

=================  ==============================================================================
``checker``        the state of the walk, scopes, diagnostics, version rules, the driver
``declarations``   type specifiers, structs, array sizes, precision, qualifiers, variables
``functions``      function definitions, parameters, overload sets, main / recursion / undefined
``statements``     blocks, conditions, loops, switch, jumps, returns
``expressions``    names, operators, assignments, fields and swizzles, indexing, l-values
``calls``          built-in and user calls, overload resolution, constructors
``constants``      constant expressions and their values (free functions, no state)
=================  ==============================================================================

Mixins rather than free functions taking the checker (mypyc's irbuild style): the walk is one
recursive descent whose constructs call each other all the time (an expression holds a call, a
call's argument is an expression, a declaration's array size is one), so methods keep those
calls as plain ``self.expr(e)`` and no module has to import another to recurse into it.  The
methods one mixin calls on another are declared in :class:`~.checker.CheckerBase`.
"""

from __future__ import annotations

from smcheck.diagnostics import Diagnostic, DiagnosticSink, SmcheckError
from smcheck.frontend import glsl_ast as A
from smcheck.frontend.typecheck.calls import CallChecker
from smcheck.frontend.typecheck.checker import ERROR, is_error
from smcheck.frontend.typecheck.constants import fold, is_constant
from smcheck.frontend.typecheck.declarations import DeclarationChecker
from smcheck.frontend.typecheck.expressions import ExpressionChecker, parse_swizzle
from smcheck.frontend.typecheck.functions import FunctionChecker
from smcheck.frontend.typecheck.statements import StatementChecker

__all__ = ["ERROR", "check", "fold", "is_constant", "is_error", "parse_swizzle"]


class _Checker(DeclarationChecker, FunctionChecker, StatementChecker, ExpressionChecker, CallChecker):
    """The whole checker: every construct's rules over one :class:`~.checker.CheckerBase` state."""


def check(unit: A.TranslationUnit, sink: DiagnosticSink) -> A.TranslationUnit:
    """Type-check ``unit``; errors go to ``sink``.  Only :class:`SmcheckError` escapes."""
    try:
        return _Checker(unit, sink).run()
    except SmcheckError:
        raise
    except Exception as exc:  # a checker bug must still surface as a diagnostic, not a traceback
        raise SmcheckError(Diagnostic("error", unit.span, f"internal error in the type checker: {exc!r}",
                                      "E-internal")) from exc
