"""Issue 14, item 5: budget warns where a program may compute what GLSL leaves undefined, and
``smcheck run --ub d3d9|gpu`` picks which convention the interpreter follows."""

from __future__ import annotations

import numpy as np
import pytest

from smcheck.cli import main
from smcheck.frontend.load import compile_source
from smcheck.ir.ub import undefined_behaviour
from smcheck.pipeline import compile_program

HEADER = "uniform float a;\nuniform float b;\nuniform vec3 v;\nuniform sampler2D t;\nvarying vec2 uv;\n"


def codes(body: str, profile: str = "ps_3_0") -> list[str]:
    frontend = compile_source(HEADER + f"void main() {{ gl_FragColor = {body}; }}\n", "a.frag")
    assert frontend.ok, frontend.sink.format()
    return sorted(d.code for d in undefined_behaviour(compile_program(frontend, profile)))


@pytest.mark.parametrize("body, expected", [
    ("vec4(sqrt(a))", ["W-ub-sqrt-negative"]),
    ("vec4(inversesqrt(a))", ["W-ub-sqrt-negative"]),
    ("vec4(log2(a))", ["W-ub-log-negative"]),
    ("vec4(log(a))", ["W-ub-log-negative"]),
    ("vec4(pow(a, b))", ["W-ub-pow-negative"]),
    ("vec4(normalize(v), 1.0)", ["W-ub-normalize-zero"]),
    ("vec4(atan(a, b))", ["W-ub-atan-zero"]),
    ("vec4(1.0 / a)", ["W-ub-division-by-zero"]),
    ("vec4(max(log2(a), 0.5))", ["W-ub-log-negative", "W-ub-nan-minmax"]),
])
def test_each_kind_is_warned_with_its_code(body, expected):
    assert codes(body) == expected


@pytest.mark.parametrize("body", [
    "vec4(sqrt(length(v)))",  # a length
    "vec4(sqrt(clamp(dot(v, v.zxy), 0.0, 1.0)))",  # clamped
    "vec4(sqrt(texture2D(t, uv).r))",  # a texel is in [0, 1]
    "vec4(log2(a * a + 1.0))",  # a square plus one
    "vec4(pow(abs(a), b))",
    "vec4(1.0 / (a * a + 0.5))",
    "vec4(normalize(vec3(uv, 1.0)), 1.0)",  # per pixel: not checked
    "vec4(max(a, 0.5))",
])
def test_operands_whose_range_rules_it_out_are_not_warned(body):
    assert codes(body) == []


def test_budget_prints_the_warning_at_the_call(tmp_path, capsys):
    path = tmp_path / "a.frag"
    path.write_text(HEADER + "void main() {\n    gl_FragColor = vec4(sqrt(a));\n}\n")
    code = main(["budget", str(path)])
    out, err = capsys.readouterr()
    assert code == 0
    assert f"{path}:7:25: warning: sqrt or inversesqrt of a value that may be negative" in out + err


def test_the_shipped_shaders_have_only_their_real_case(capsys):
    main(["budget"])
    out, err = capsys.readouterr()
    warned = [line for line in (out + err).splitlines() if "warning:" in line and "may be" in line]
    # windowDepth divides by farPlane - nearPlane: both uniforms, equal (0) when a scene leaves them out
    assert len(warned) == 1 and "steep_parallax_depth.frag:48:12: warning: division by a value that may be zero" in warned[0]


UB_SHADER = "uniform float a;\nvoid main() { gl_FragColor = vec4(sqrt(a), inversesqrt(a), log2(a * 2.0), max(sqrt(a), 0.5)); }\n"
UB_SCENE = 'shader = "ub.frag"\nresolution = [4, 4]\n[uniforms]\na = -4.0\n'
NORMALIZE_SHADER = "uniform vec3 v;\nuniform float a;\nvoid main() { gl_FragColor = vec4(normalize(v), pow(a, 0.5)); }\n"
NORMALIZE_SCENE = 'shader = "ub.frag"\nresolution = [4, 4]\n[uniforms]\nv = [0.0, 0.0, 0.0]\na = -2.0\n'
# what each convention gives (issue 14): D3D9 takes |x| and keeps NaN through max; llvmpipe NaN and drops it
CONVENTIONS = {
    (UB_SHADER, "d3d9"): [2.0, 0.5, 3.0, 2.0], (UB_SHADER, "gpu"): [np.nan, np.nan, np.nan, 0.5],
    (NORMALIZE_SHADER, "d3d9"): [0.0, 0.0, 0.0, 2 ** 0.5], (NORMALIZE_SHADER, "gpu"): [np.nan, np.nan, np.nan, np.nan],
}


def run_pixel(tmp_path, shader: str, scene: str, ub: str) -> np.ndarray:
    (tmp_path / "ub.frag").write_text(shader)
    (tmp_path / "ub.toml").write_text(scene)
    assert main(["run", "--ub", ub, str(tmp_path / "ub.toml"), "--npy", str(tmp_path / f"{ub}.npy")]) == 0
    return np.load(tmp_path / f"{ub}.npy")[2, 2]


@pytest.mark.parametrize("ub", ["d3d9", "gpu"])
@pytest.mark.parametrize("shader, scene", [(UB_SHADER, UB_SCENE), (NORMALIZE_SHADER, NORMALIZE_SCENE)])
def test_run_ub_picks_the_convention(tmp_path, capsys, shader, scene, ub):
    got = run_pixel(tmp_path, shader, scene, ub)
    np.testing.assert_allclose(got, CONVENTIONS[shader, ub], rtol=1e-6, equal_nan=True)


@pytest.mark.gpu
@pytest.mark.parametrize("shader, scene", [(UB_SHADER, UB_SCENE), (NORMALIZE_SHADER, NORMALIZE_SCENE)])
def test_run_ub_gpu_matches_the_gpu(tmp_path, capsys, shader, scene):
    got = run_pixel(tmp_path, shader, scene, "gpu")
    assert main(["render", str(tmp_path / "ub.toml"), "--npy", str(tmp_path / "gl.npy")]) == 0
    np.testing.assert_allclose(got, np.load(tmp_path / "gl.npy")[2, 2], rtol=1e-6, equal_nan=True)


def test_run_refuses_an_unknown_convention(capsys):
    assert main(["run", "--ub", "vulkan", "x.toml"]) == 2
