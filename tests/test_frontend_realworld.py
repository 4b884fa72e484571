"""Constructs the real-world calibration shaders use (docs/calibration-corpus.md), end to end.

Each test compiles a small shader through the whole pipeline and runs it on the interpreter, or
pins the located refusal where D3D9 cannot express the construct.  The Microsoft numbers in the
comments come from ``../shared/reference/refcompile.sh FILE ps_2_0`` (d3dcompiler_47, validator
totals); CI has no Wine, so they are written down here.
"""

from __future__ import annotations

import numpy as np
import pytest

from smcheck.backends.interp import run
from smcheck.diagnostics import SmcheckError
from smcheck.frontend.load import compile_source
from smcheck.pipeline import compile_program


def compiled(text: str, profile: str = "ps_2_0"):
    fe = compile_source(text, "t.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    return compile_program(fe, profile, check_each_pass=True)


def pixel(program, inputs=None, uniforms=None, samplers=None) -> np.ndarray:
    """color0 of the first lane, every input the same in all four lanes of one quad."""
    lanes = {name: np.repeat(np.asarray(value, np.float32).reshape(-1, 1), 4, axis=1)
             for name, value in (inputs or {}).items()}
    result = run(program, lanes, uniforms or {}, samplers or {}, lanes=4)
    return result.colors["color0"][:, 0]


def refusal(text: str, profile: str = "ps_3_0") -> SmcheckError:
    fe = compile_source(text, "t.frag")
    assert fe.ok, fe.sink.format(fe.sources)
    with pytest.raises(SmcheckError) as caught:
        compile_program(fe, profile)
    return caught.value


# ---------------------------------------------------------------- uniform blocks
UNIFORM_BLOCKS = """#version 330
struct Light { vec3 color; float power; };
layout(std140) uniform Material { uniform float k; vec3 tint; } material;
layout(std140) uniform Lighting { Light lights[2]; } lighting;
uniform Frame { vec2 scale; };
in float pick;
out vec4 o;
void main() {
    Light l = lighting.lights[int(pick)];
    o = vec4(material.tint * material.k + l.color * l.power, scale.x * scale.y);
}
"""


@pytest.mark.parametrize("profile", ["ps_2_0", "ps_3_0"])
def test_uniform_blocks_read_their_members_as_uniforms(profile):
    program = compiled(UNIFORM_BLOCKS, profile)
    assert {"material.k", "material.tint", "lighting.lights", "scale"} <= set(program.uniforms)
    uniforms = {"material.k": 2.0, "material.tint": [1.0, 2.0, 3.0], "scale": [3.0, 0.5],
                "lighting.lights": [[1, 0, 0, 0], [10, 0, 0, 0], [0, 1, 0, 0], [100, 0, 0, 0]]}
    for pick, expected in ((0.0, [12.0, 4.0, 6.0, 1.5]), (1.0, [2.0, 104.0, 6.0, 1.5])):
        assert pixel(program, {"pick": [pick]}, uniforms).tolist() == expected


def test_a_uniform_block_costs_what_plain_uniforms_cost():
    plain = UNIFORM_BLOCKS.replace(
        "layout(std140) uniform Material { uniform float k; vec3 tint; } material;",
        "struct M { float k; vec3 tint; }; uniform M material;").replace(
        "layout(std140) uniform Lighting { Light lights[2]; } lighting;",
        "struct L2 { Light lights[2]; }; uniform L2 lighting;").replace(
        "uniform Frame { vec2 scale; };", "uniform vec2 scale;")
    for profile in ("ps_2_0", "ps_3_0"):
        blocks, structs = compiled(UNIFORM_BLOCKS, profile), compiled(plain, profile)
        assert [i.op for i in _instructions(blocks)] == [i.op for i in _instructions(structs)]


def _instructions(program):
    from smcheck.ir import nodes as ir
    return list(ir.instructions(program.body))


# ---------------------------------------------------------------- sampler arrays
SAMPLER_ARRAY = """#version 330
uniform sampler2D layers[3];
in vec2 uv;
out vec4 o;
void main() { o = texture(layers[2], uv) + texture(layers[0], uv); }
"""


def test_each_sampler_array_element_is_a_sampler_of_its_own():
    program = compiled(SAMPLER_ARRAY)
    reads = [i.attrs["sampler"] for i in _instructions(program) if i.op == "texld"]
    assert sorted(reads) == ["layers[0]", "layers[2]"]
    assert set(program.samplers) == {"layers[0]", "layers[1]", "layers[2]"}


def test_a_run_time_sampler_index_is_a_located_refusal():
    error = refusal("#version 330\nuniform sampler2D ts[2];\nuniform int n;\nin vec2 uv;\nout vec4 o;\n"
                    "void main() { o = texture(ts[n], uv); }\n")
    (diag,) = error.diagnostics
    assert (diag.span.line, diag.span.column, diag.code) == (6, 30, "E-unsupported")
    assert "sampler array must be indexed by a constant" in diag.message


# ---------------------------------------------------------------- varying arrays and matrices
def test_varying_arrays_and_matrices_take_one_interpolator_per_element_or_column():
    program = compiled("#version 330\nin vec2 v[2];\nin mat2 m;\nout vec4 o;\n"
                       "void main() { o = vec4(v[0] + v[1], m * vec2(1.0, 10.0)); }\n")
    assert {name: info.width for name, info in program.inputs.items()} == {
        "v[0]": 2, "v[1]": 2, "m[0]": 2, "m[1]": 2}
    inputs = {"v[0]": [1, 2], "v[1]": [10, 20], "m[0]": [1, 2], "m[1]": [3, 4]}
    assert pixel(program, inputs).tolist() == [11.0, 22.0, 31.0, 42.0]


# ---------------------------------------------------------------- modf, isnan, isinf
def test_modf_returns_the_fraction_and_stores_the_whole_part_with_the_sign_of_x():
    program = compiled("#version 330\nin vec2 x;\nout vec4 o;\n"
                       "void main() { vec2 i; vec2 f = modf(x, i); o = vec4(f, i); }\n")
    assert pixel(program, {"x": [2.75, -2.75]}).tolist() == [0.75, -0.75, 2.0, -2.0]


def test_isnan_folds_to_false_and_isinf_tests_the_reciprocal_as_fxc_does():
    # fxc: isnan(x) leaves no instruction (mov oC0, c0); isinf(x) is rcp, mul, cmp per component
    program = compiled("#version 330\nuniform vec2 x;\nout vec4 o;\n"
                       "void main() { o = vec4(vec2(isinf(x)), vec2(isnan(x))); }\n")
    ops = [i.op for i in _instructions(program)]
    assert ops.count("rcp") == 2 and "cmp" in ops
    with np.errstate(all="ignore"):
        assert pixel(program, uniforms={"x": [np.inf, 1.0]}).tolist() == [1.0, 0.0, 0.0, 0.0]


# ---------------------------------------------------------------- macro names with '__'
def test_glumpy_include_guards_compile_with_a_warning():
    fe = compile_source("#version 120\n#ifndef _GLUMPY__CONSTANTS__\n#define _GLUMPY__CONSTANTS__\n"
                        "const float k = 0.5;\n#endif\nvoid main() { gl_FragColor = vec4(k); }\n", "t.frag")
    assert fe.ok
    (warning,) = fe.sink.items
    assert warning.severity == "warning" and "_GLUMPY__CONSTANTS__" in warning.message


# ---------------------------------------------------------------- global initialisers
def test_a_desktop_global_may_start_from_a_uniform_but_not_in_es():
    # three's Frei-Chen (#version 330): vec2 texel = vec2(1.0 / aspect.x, 1.0 / aspect.y); glslang agrees
    body = "uniform vec2 aspect;\nvec2 texel = 1.0 / aspect;\nvoid main() { gl_FragColor = vec4(texel, 0.0, 1.0); }\n"
    program = compiled("#version 120\n" + body)
    assert pixel(program, uniforms={"aspect": [2.0, 4.0]}).tolist() == [0.5, 0.25, 0.0, 1.0]
    es = compile_source("#version 100\nprecision mediump float;\n" + body, "t.frag")
    assert [(d.span.line, d.message) for d in es.sink.errors] == [
        (4, "initialiser of global 'texel' must be a constant expression")]


# ---------------------------------------------------------------- uint
BABYLON_UINT_HELPERS = """#version 330
precision highp int;uint extractBits(uint value,int offset,int width) {return (value>>offset) & ((1u<<width)-1u);}
int onlyBitPosition(uint value) {return (floatBitsToInt(float(value))>>23)-0x7f;}
float uint2float(uint i) {return uintBitsToFloat(0x3F800000u | (i>>9u))-1.0;}
out vec4 o;
void main() { o = vec4(1.0); }
"""


def test_uint_helpers_that_are_never_called_cost_nothing():
    """Babylon's helperFunctions include (verbatim): fxc compiles the shader, so must smcheck."""
    program = compiled(BABYLON_UINT_HELPERS)
    assert pixel(program).tolist() == [1.0, 1.0, 1.0, 1.0]


def test_a_uint_that_runs_is_a_located_refusal():
    error = refusal("#version 330\nuniform int n;\nout vec4 o;\n"
                    "void main() { uint u = uint(n) >> 1u; o = vec4(float(u)); }\n")
    (diag,) = error.diagnostics
    assert (diag.span.line, diag.span.column, diag.code) == (4, 24, "E-unsupported")
    assert "'uint'" in diag.message and "X3548" in diag.message


def test_uint_typing_follows_glsl_130():
    from smcheck.frontend.load import compile_source as check
    assert check("#version 330\nout vec4 o;\nvoid main() { uint a = 1u; uvec2 b = uvec2(a) << 2;"
                 " uint c = min(a, 3u) & ~a; o = vec4(float(c)); }\n", "t.frag").ok
    wrong = check("#version 330\nout vec4 o;\nvoid main() { uint a = 1u; int b = 2; o = vec4(a + b); }\n", "t.frag")
    assert [d.message.split(":")[0] for d in wrong.sink.errors] == ["wrong operand types"]
    old = check("#version 120\nvoid main() { uint a; gl_FragColor = vec4(1.0); }\n", "t.frag")
    assert "requires GLSL 1.30" in old.sink.errors[0].message
