"""The diagnostic codes smcheck emits, each with a one-line description: the rules of CI reports.

Every :class:`~smcheck.diagnostics.Diagnostic` carries a code (``E-…`` errors, ``W-…``
warnings, ``X3511`` as Microsoft's compiler numbers it).  :data:`RULES` lists them all, so that
SARIF can describe each rule it reports and a suppression comment that names a code smcheck never
emits is warned about (``tests/test_ci_formats.py`` checks that every code written in the source is
listed here).  Budget overruns are ``E-budget-`` plus the count's name (:func:`budget_code`).

    >>> budget_code("float_constants"), describe("E-budget-temps")
    ('E-budget-float-constants', 'too many temp registers for the profile')
    >>> suppressible("E-budget-temps"), suppressible("E-syntax"), suppressible("W-qualifier")
    (True, False, True)
"""

from __future__ import annotations

#: The rule id of a diagnostic that has no code of its own.
UNCODED = "smcheck"

BUDGET_PREFIX = "E-budget-"

#: Budget overruns: ``E-budget-<count>``; the counts are cost.fits' Violation keys.
BUDGET_RULES = {
    "arithmetic": "too many arithmetic instruction slots for the profile",
    "texture": "too many texture instruction slots for the profile",
    "total": "too many instruction slots in total for the profile",
    "temps": "too many temp registers for the profile",
    "float_constants": "too many float constant registers for the profile",
    "inputs": "too many input registers for the profile",
    "samplers": "too many samplers for the profile",
    "executed_max": "too many executed instructions (worst case) for the profile",
    "dependent_order": "a texture read depends on more reads than the profile allows",
    "gradients": "gradient instructions (dFdx/dFdy/textureGrad) the profile lacks",
    "texldl": "explicit-LOD texture reads (texldl) the profile lacks",
    "flow_control": "dynamic flow control the profile lacks",
    "loops": "a loop the profile cannot run and smcheck cannot unroll",
    "flow_nesting": "flow control nested deeper than the profile allows",
    "loop_nesting": "loops nested deeper than the profile allows",
}


def budget_code(key: str) -> str:
    """The code of a budget overrun of the count ``key`` (a Counts / Limits name)."""
    return BUDGET_PREFIX + key.replace("_", "-")


_OTHER_RULES = {
    # preprocessor
    "E-pp": "preprocessor error",
    "E-pp-comment": "unterminated /* comment",
    "E-pp-conditional": "malformed #if / #ifdef / #else / #endif",
    "E-pp-define": "malformed #define or -D macro",
    "E-pp-directive": "unknown preprocessor directive",
    "E-pp-div-zero": "division by zero in an #if expression",
    "E-pp-error": "an #error directive was reached",
    "E-pp-expansion": "a macro expansion that cannot be completed",
    "E-pp-expression": "malformed #if expression",
    "E-pp-extension": "malformed or unsupported #extension",
    "E-pp-extra": "unexpected tokens after a directive",
    "E-pp-line": "malformed #line",
    "E-pp-macro-args": "wrong arguments to a function-like macro",
    "E-pp-redefine": "a macro redefined differently",
    "E-pp-reserved": "a reserved name used as a macro",
    "E-pp-undefined": "an undefined macro used where it must be defined",
    "E-pp-version": "malformed or misplaced #version",
    "W-pp": "preprocessor warning",
    "W-pp-undefined": "an undefined macro evaluates as 0 in #if",
    "W-pp-reserved": "a macro name with '__', reserved by GLSL (compilers accept it)",
    # parser
    "E-char": "a character GLSL does not allow",
    "E-syntax": "GLSL syntax error",
    "E-literal": "malformed numeric literal",
    "E-nesting": "expressions or statements nested too deeply",
    "E-qualifier": "a qualifier not allowed here",
    "W-qualifier": "a qualifier that has no effect",
    "W-empty-decl": "a declaration that declares nothing",
    # type checker
    "E-array-size": "bad array size",
    "E-const": "not a constant expression where one is required",
    "E-constructor": "bad constructor arguments",
    "E-field": "no such field or swizzle",
    "E-lvalue": "assignment to something that is not an l-value",
    "E-main": "missing or malformed 'void main()'",
    "E-output": "conflicting fragment outputs",
    "E-overload": "no matching overload",
    "E-precision": "bad precision qualifier",
    "E-recursion": "recursive function call",
    "E-redefinition": "a name defined twice",
    "E-return": "bad or missing return",
    "E-swizzle": "bad swizzle",
    "E-switch": "bad switch statement",
    "E-type": "type mismatch",
    "E-undeclared": "undeclared identifier",
    "E-undefined": "a function declared but never defined",
    "E-unsupported": "a GLSL feature smcheck does not support",
    "E-version": "not available in this GLSL version",
    # compiling and counting
    "E-profile": "unknown profile",
    "E-profile-data": "bad profile data file",
    "E-internal": "an internal limit of smcheck",
    "E-ir": "malformed IR text",
    "E-emit-asm": "the program cannot be written as D3D9 assembly",
    "E-emit-glsl": "the program cannot be written as GLSL 330",
    "X3511": "a loop that cannot be unrolled (Microsoft's X3511)",
    "X4502": "gl_FragCoord (VPOS) or gl_FrontFacing (VFACE) in a profile without them (Microsoft's X4502)",
    "X5631": "gl_FragCoord.z or .w in ps_3_0, whose VPOS has only x and y (Microsoft's X5631)",
    "E-fallback": "no fallback can be derived for the lower profile",
    "E-run-over-budget": "running a program on a profile it does not fit (--ignore-budget allows it)",
    # files, scenes, the GPU
    "E-io": "a file that cannot be read",
    "E-encoding": "a file that is not UTF-8",
    "E-usage": "a bad option value",
    "E-missing-dependency": "an optional package that is not installed",
    "E-scene-file": "a scene's file that cannot be used",
    "E-scene-access": "a scene's file outside the folders it may read, or not a regular file",
    "E-scene-key": "unknown key in a scene file",
    "E-scene-limit": "a scene larger than the limit",
    "E-scene-missing": "a required scene key is missing",
    "E-scene-syntax": "TOML syntax error in a scene file",
    "E-scene-texture": "bad texture in a scene",
    "E-scene-type": "a scene value of the wrong type",
    "E-scene-uniform": "a scene uniform that does not match the shader",
    "E-scene-value": "a scene value out of range",
    "E-scene-varying": "a scene varying that does not match the shader",
    "W-scene-uniform": "a shader uniform the scene gives no value",
    "E-gl-compile": "the GL driver refused to compile the shader",
    "E-gl-link": "the GL driver refused to link the program",
    "E-gl-missing": "no usable OpenGL driver",
    # undefined behaviour (smcheck/ir/ub.py): D3D9 and GL drivers give different results
    "W-ub-sqrt-negative": "sqrt or inversesqrt of a value that may be negative",
    "W-ub-log-negative": "log or log2 of a value that may be negative",
    "W-ub-pow-negative": "pow of a base that may be negative",
    "W-ub-normalize-zero": "normalize of a vector that may be zero",
    "W-ub-atan-zero": "atan(y, x) where both may be zero",
    "W-ub-division-by-zero": "division by a value that may be zero",
    "W-ub-nan-minmax": "min or max of a value that may be NaN",
    # configuration and suppressions
    "E-config": "bad smcheck configuration",
    "E-config-syntax": "TOML syntax error in the smcheck configuration",
    "W-suppression-unknown": "a suppression naming a code smcheck does not emit",
    "W-suppression-unused": "a suppression that matched no finding",
    "W-suppression-not-allowed": "a suppression of an error that stops the shader compiling",
    "E-baseline": "a baseline file that cannot be read",
    "E-baseline-regression": "a count grew past the budget baseline",
}

RULES: dict[str, str] = {**{budget_code(k): v for k, v in BUDGET_RULES.items()}, **_OTHER_RULES}


def describe(code: str | None) -> str:
    """The one-line description of ``code`` (a generic one for an uncoded diagnostic)."""
    if code is None or code == UNCODED:
        return "a finding without a rule code"
    return RULES.get(code, code)


def suppressible(code: str) -> bool:
    """A budget overrun or a warning can be ignored; an error that stops the shader compiling
    cannot (there would be nothing left to count)."""
    return code.startswith(BUDGET_PREFIX) or code.startswith("W-")
