"""Issue 14, item 2 (in part): costs that grow with the input stay bounded; nested loops whose
unrolled copies would exceed the limit are refused fast with fxc's X3511, located at the loop."""

from __future__ import annotations

import time

import pytest

from smcheck.diagnostics import SmcheckError
from smcheck.frontend.load import compile_source
from smcheck.ir.passes.unroll import MAX_UNROLLED_SIZE
from smcheck.pipeline import compile_program


def nested(outer: int, inner: int) -> str:
    return ("uniform float k;\nvoid main() {\n    float s = 0.0;\n"
            f"    for (int i = 0; i < {outer}; i++)\n"
            f"        for (int j = 0; j < {inner}; j++)\n"
            "            s += k * float(i) + float(j);\n    gl_FragColor = vec4(s);\n}\n")


@pytest.mark.parametrize("outer, inner", [(64, 64), (1000, 1000), (256, 16)])
def test_nested_loops_too_large_to_unroll_are_refused_fast_at_the_outer_loop(outer, inner):
    frontend = compile_source(nested(outer, inner), "n.frag")
    start = time.perf_counter()
    with pytest.raises(SmcheckError) as caught:
        compile_program(frontend, "ps_2_0")
    assert time.perf_counter() - start < 10
    (diag,) = caught.value.diagnostics
    assert diag.code == "X3511" and (diag.span.line, diag.span.column) == (4, 5)
    assert f"more than {MAX_UNROLLED_SIZE})" in diag.message


def test_nested_loops_within_the_limit_still_unroll():
    program = compile_program(compile_source(nested(8, 8), "n.frag"), "ps_2_0")
    assert not any(type(item).__name__ == "Loop" for item in program.body.items)
