"""Issue 14, item 4: valid GLSL is accepted by both sides (the front end and the GPU's #version
330 rewrite), and scenes set array and struct uniforms on both sides and in ``budget --scene``."""

from __future__ import annotations

import numpy as np
import pytest

from smcheck.frontend.load import compile_source
from smcheck.gpu.glsl330 import to_glsl330
from smcheck.scene.schema import parse_scene
from cliutil import smcheck

LENGTH = """#version 120
uniform float w[3];
void main() { float s = 0.0; for (int i = 0; i < w.length(); i++) s += w[i]; gl_FragColor = vec4(s); }
"""
ARRAYS = """#define NUM_LIGHTS 2
struct Light { vec3 color; float power; };
uniform vec3 lightDir[NUM_LIGHTS];
uniform Light light;
uniform mat2 m[2];
uniform float w[3];
void main() {
    vec3 c = vec3(0.0);
    for (int i = 0; i < NUM_LIGHTS; i++) c += lightDir[i] * light.color * light.power;
    gl_FragColor = vec4(c, m[1][1].x + w[2]);
}
"""
ARRAY_UNIFORMS = """[uniforms]
lightDir = [[0.4, -0.3, 0.866], [0.1, 0.2, 0.3]]
m = [[1, 2, 3, 4], [5, 6, 7, 0.5]]
w = [0.0, 0.0, 0.25]
[uniforms.light]
color = [1.0, 0.5, 0.25]
power = 2.0
"""
# the expected colour: sum(lightDir) * color * power, m[1][1].x + w[2]
EXPECTED = [(0.4 + 0.1) * 1.0 * 2.0, (-0.3 + 0.2) * 0.5 * 2.0, (0.866 + 0.3) * 0.25 * 2.0, 7.0 + 0.25]



def make_scene(tmp_path, shader: str, body: str = ""):
    (tmp_path / "s.frag").write_text(shader)
    text = 'shader = "s.frag"\nresolution = [8, 8]\n' + body
    (tmp_path / "scene.toml").write_text(text)
    return parse_scene(text, str(tmp_path / "scene.toml"), tmp_path)


def test_array_length_is_a_constant_int_from_glsl_120():
    assert compile_source(LENGTH, "a.frag").ok
    old = compile_source(LENGTH.replace("#version 120", "#version 110"), "a.frag")
    assert [d.headline() for d in old.sink.errors] == ["a.frag:3:52: error: array .length() requires GLSL 1.20 (#version 120)"]


def test_length_of_something_else_is_a_located_error():
    result = compile_source("void main() { vec4 v = vec4(1.0); gl_FragColor = vec4(float(v.foo())); }\n", "a.frag")
    assert [d.message for d in result.sink.errors] == ["'.foo()': only arrays have a method, length()"]


def test_the_330_rewrite_renames_names_330_would_capture():
    source = "uniform sampler2D map;\nvarying vec2 uv;\nuniform float layout;\n" \
             "void main() { vec4 texture = texture2D(map, uv); gl_FragColor = texture * layout; }\n"
    rewritten = to_glsl330(source)
    assert "vec4 smcheck_texture = texture(map, uv)" in rewritten.text and "uniform float smcheck_layout;" in rewritten.text
    assert rewritten.name("layout") == "smcheck_layout" and rewritten.name("map") == "map"
    assert to_glsl330("#version 330\nuniform float layoutish;\n").renamed == {}


def test_an_unclosed_comment_in_a_define_ends_the_value_on_both_sides():
    rewritten = to_glsl330("void main() { gl_FragColor = vec4(1.0 X); }\n", {"X": "/*"})
    assert "#define X \n" in rewritten.text
    assert compile_source("void main() { gl_FragColor = vec4(1.0 X); }\n", "a.frag", {"X": "/*"}).ok


def test_a_bad_scene_define_is_reported_at_its_key(tmp_path, capsys):
    (tmp_path / "s.frag").write_text("void main() { gl_FragColor = vec4(1.0); }\n")
    (tmp_path / "scene.toml").write_text('shader = "s.frag"\nresolution = [4, 4]\n[defines]\nGL_FOO = 1\nX = "a ##"\n')
    code, _, err = smcheck(capsys, "run", tmp_path / "scene.toml")
    assert code == 1 and f"{tmp_path / 'scene.toml'}:5:1: error: defines.X: '##'" in err and "-D" not in err


def test_array_and_struct_uniforms_are_checked_member_by_member(tmp_path, capsys):
    make_scene(tmp_path, ARRAYS, ARRAY_UNIFORMS.replace("[0.4, -0.3, 0.866], ", "").replace("power = 2.0", "power = [2.0, 1.0]"))
    code, _, err = smcheck(capsys, "run", tmp_path / "scene.toml")
    assert code == 1
    assert "scene.toml:4:1: error: uniforms.lightDir: vec3[2] needs 2 elements, got 1" in err
    assert "scene.toml:9:1: error: uniforms.light.power: float needs 1 value" in err


def test_array_and_struct_uniforms_run(tmp_path):
    from smcheck.scene.run import run_scene

    run = run_scene(make_scene(tmp_path, ARRAYS, ARRAY_UNIFORMS))
    assert np.allclose(run.color[run.covered], EXPECTED, atol=1e-6)


@pytest.mark.gpu
def test_array_and_struct_uniforms_and_captured_names_render(tmp_path):
    from smcheck.gpu.render import render_scene

    shader = ARRAYS.replace("uniform float w[3];", "uniform float w[3];\nvarying vec2 texture;").replace(
        "m[1][1].x + w[2]", "m[1][1].x + w[2] + texture.x * 0.0")
    scene = make_scene(tmp_path, shader, ARRAY_UNIFORMS + '[varyings]\ntexture = "texcoord"\n')
    result = render_scene(scene)
    assert np.allclose(result.color[result.covered], EXPECTED, atol=1e-6)


@pytest.mark.gpu
def test_a_comment_opening_define_renders_as_it_runs(tmp_path):
    from smcheck.gpu.render import render_scene

    scene = make_scene(tmp_path, "void main() { gl_FragColor = vec4(0.5 X); }\n", '[defines]\nX = "/*"\n')
    result = render_scene(scene)
    assert np.allclose(result.color[result.covered], 0.5)


def test_budget_scene_specialises_array_and_struct_uniforms(tmp_path, capsys):
    make_scene(tmp_path, ARRAYS, ARRAY_UNIFORMS)
    code, out, err = smcheck(capsys, "budget", "--scene", tmp_path / "scene.toml")
    assert code == 0, err
    assert "specialised: ✓ fits ps_3_0 (1/512 slots)" in out
