"""Scene files: loading, every kind of located error, checks against a shader's interface."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from smcheck.diagnostics import SmcheckError
from smcheck.scene.schema import key_positions, load_scene, near_far, validate_against_shader
from smcheck.shipped import shipped_dir as shipped_shader_dir

SCENES = sorted((Path(__file__).parent.parent / "shaders" / "scenes").glob("*.toml"))
DECLARATION = re.compile(r"^\s*(uniform|varying|in)\s+(\w+)\s+(\w+)\s*;", re.M)


def interface(source: str) -> tuple[dict[str, str], dict[str, str]]:
    """(uniforms, varyings) declared at the top level of a shader, by a plain regex."""
    found = DECLARATION.findall(source)
    return ({n: t for q, t, n in found if q == "uniform"}, {n: t for q, t, n in found if q != "uniform"})


def write(tmp_path: Path, text: str, shader: str | None = "void main() {}\n") -> Path:
    if shader is not None:
        (tmp_path / "s.frag").write_text(shader)
    path = tmp_path / "scene.toml"
    path.write_text(text)
    return path


def errors_of(path: Path) -> list[str]:
    with pytest.raises(SmcheckError) as info:
        load_scene(path)
    return [d.headline().replace(str(path), "scene.toml") for d in info.value.diagnostics]


# ---------------------------------------------------------------- shipped scenes
def test_one_scene_per_shipped_shader():
    shaders = {p.relative_to(shipped_shader_dir()).as_posix() for p in shipped_shader_dir().glob("ps*/*.frag")}
    named = {load_scene(p).shader for p in SCENES}
    assert shaders <= named


@pytest.mark.parametrize("path", SCENES, ids=lambda p: p.stem)
def test_shipped_scene_fits_its_shader(path):
    scene = load_scene(path)
    assert scene.shader_path.is_file() and scene.shader_path.resolve().is_relative_to(shipped_shader_dir().resolve())
    uniforms, varyings = interface(scene.shader_path.read_text())
    problems = [d.headline() for d in validate_against_shader(scene, uniforms, varyings)]
    assert problems == []


# ---------------------------------------------------------------- values and defaults
def test_values_defaults_and_scene_quantities(tmp_path):
    path = write(tmp_path, 'shader = "s.frag"\n[quad]\nsize = [4.0, 2.0]\nuv_scale = [2, 1]\n'
                 '[textures.normalBumpMap]\ngenerator = "bricks"\nsize = 64\n'
                 '[uniforms]\nbumpScale = 0.03\nnear = "camera.near"\nfar = "camera.far"\nk = "quad.world_units_per_uv"\n'
                 'mapSize = "textures.normalBumpMap.size"\n[defines]\nSHADOW = true\nSTEPS = 8\n')
    scene = load_scene(path)
    assert scene.resolution == (512, 512) and scene.camera.fov_y == 45.0
    assert scene.textures["normalBumpMap"].bump_scale == 0.03  # the scene's bump convention
    assert scene.textures["normalBumpMap"].filter == "trilinear"
    assert (scene.uniforms["near"], scene.uniforms["far"]) == near_far(scene)
    assert 0 < scene.uniforms["near"] < scene.uniforms["far"]
    assert scene.uniforms["k"] == 2.0 and scene.uniforms["mapSize"] == (64.0, 64.0)
    assert scene.defines == {"SHADOW": "1", "STEPS": "8"}


def test_shader_resolves_next_to_the_scene_first(tmp_path):
    (tmp_path / "ps20").mkdir()
    (tmp_path / "ps20" / "normal_map.frag").write_text("void main() {}\n")
    scene = load_scene(write(tmp_path, 'shader = "ps20/normal_map.frag"\n', shader=None))
    assert scene.shader_path == tmp_path / "ps20" / "normal_map.frag"


def test_key_positions_follow_tables_and_skip_multiline_values():
    text = 'shader = "a"\nres = [1,\n  2]\n[textures.colorMap]\n  size = 4\n[uniforms]\n"quoted" = 1\n'
    pos = key_positions(text)
    assert pos[("shader",)] == (1, 1) and pos[("res",)] == (2, 1)
    assert pos[("textures", "colorMap")] == (4, 1) and pos[("textures", "colorMap", "size")] == (5, 3)
    assert pos[("uniforms", "quoted")] == (7, 1)


# ---------------------------------------------------------------- located errors
def test_toml_syntax_error_line(tmp_path):
    (message,) = errors_of(write(tmp_path, 'shader = "s.frag"\n[camera]\neye = [0, 1, 2\nfov_y = 3\n'))
    assert re.match(r"scene\.toml:[34]:\d+: error: TOML syntax error", message)


def test_unknown_key_suggests_the_closest(tmp_path):
    (message,) = errors_of(write(tmp_path, 'shader = "s.frag"\n\n[camera]\n  fovy = 50.0\n'))
    assert message == "scene.toml:4:3: error: [camera] unknown key 'fovy' (did you mean 'fov_y'?)"


def test_unknown_top_level_key(tmp_path):
    (message,) = errors_of(write(tmp_path, 'shader = "s.frag"\nresolutoin = [64, 64]\n'))
    assert message == "scene.toml:2:1: error: unknown key 'resolutoin' (did you mean 'resolution'?)"


def test_wrong_types_and_lengths(tmp_path):
    messages = errors_of(write(tmp_path, 'shader = "s.frag"\nresolution = [512]\n[camera]\neye = [0, "a", 1]\nfov_y = 200\n'
                               '[quad]\nsize = 2.0\n[textures.colorMap]\ngenerator = "checker"\nsize = 100\n'))
    assert messages == [
        "scene.toml:2:1: error: resolution: expected an array of 2 integers in 1..8192, got an array of 1",
        "scene.toml:4:1: error: camera.eye: expected a number, got a string",
        "scene.toml:5:1: error: camera.fov_y: expected an angle in degrees between 0 and 180, got 200",
        "scene.toml:7:1: error: quad.size: expected an array of 2 numbers, got a number",
        "scene.toml:10:1: error: textures.colorMap.size: expected a power of two in 1..4096, got 100",
    ]


def test_missing_required_keys(tmp_path):
    messages = errors_of(write(tmp_path, '[textures.colorMap]\nsize = 64\n'))
    assert messages == [
        "scene.toml:1:1: error: missing required key 'shader' (the fragment shader to render)",
        "scene.toml:1:1: error: [textures.colorMap] needs exactly one of 'generator' or 'path'",
    ]


def test_missing_shader_file(tmp_path):
    (message,) = errors_of(write(tmp_path, '# a comment\nshader = "nope.frag"\n'))
    assert message.startswith("scene.toml:2:1: error: shader: no file 'nope.frag' next to the scene nor among the shipped shaders")


def test_texture_file_missing_or_not_an_image(tmp_path):
    (tmp_path / "broken.png").write_bytes(b"not a png at all")
    messages = errors_of(write(tmp_path, 'shader = "s.frag"\n[textures.a]\npath = "missing.png"\n[textures.b]\n\npath = "broken.png"\n'))
    assert messages[0] == "scene.toml:3:1: error: textures.a.path: 'missing.png': no such file"
    assert messages[1].startswith("scene.toml:6:1: error: textures.b.path: 'broken.png': not a valid image")


def test_texture_file_loads(tmp_path):
    from PIL import Image

    Image.new("RGBA", (8, 4), (1, 2, 3, 4)).save(tmp_path / "t.png")
    scene = load_scene(write(tmp_path, 'shader = "s.frag"\n[textures.a]\npath = "t.png"\n[uniforms]\ns = "textures.a.size"\n'))
    assert scene.textures["a"].path == tmp_path / "t.png" and scene.uniforms["s"] == (8.0, 4.0)


def test_unknown_generator_and_bad_enums(tmp_path):
    messages = errors_of(write(tmp_path, 'shader = "s.frag"\n[textures.a]\ngenerator = "brick"\n[textures.b]\ngenerator = "checker"\n'
                               'filter = "bilinear"\nwrap = "clamp_to_edge"\n[varyings]\nuv = "texcoords"\n'))
    assert messages[0].startswith("scene.toml:3:1: error: textures.a.generator: unknown value 'brick' (did you mean 'bricks'?)")
    assert messages[1].startswith("scene.toml:6:1: error: textures.b.filter: unknown value 'bilinear' (did you mean 'linear'?)")
    assert messages[2].startswith("scene.toml:7:1: error: textures.b.wrap: unknown value 'clamp_to_edge'")
    assert messages[3].startswith("scene.toml:9:1: error: varyings.uv: unknown value 'texcoords' (did you mean 'texcoord'?)")
    assert len(messages) == 4


def test_bad_uniform_and_define_values(tmp_path):
    # (a table is a struct's members now: issue 14)
    messages = errors_of(write(tmp_path, 'shader = "s.frag"\n[uniforms]\nb = [1, "x"]\n[defines]\nC = [1]\n'))
    assert messages == [
        "scene.toml:3:1: error: uniforms.b: expected an array of 1 to 1024 numbers or booleans, got [1, 'x']",
        "scene.toml:5:1: error: defines.C: expected a number, a boolean or a string, got an array of 1",
    ]


def test_unknown_scene_quantity(tmp_path):
    messages = errors_of(write(tmp_path, 'shader = "s.frag"\n[uniforms]\na = "camera.nera"\n'))
    assert messages == [
        "scene.toml:3:1: error: uniforms.a: unknown scene quantity 'camera.nera' (did you mean 'camera.near'?); expected a value "
        "or one of camera.near, camera.far, camera.eye, light.direction, quad.world_units_per_uv, resolution, textures.NAME.size",
    ]


def test_camera_must_see_the_whole_quad(tmp_path):
    (message,) = errors_of(write(tmp_path, 'shader = "s.frag"\n[camera]\neye = [0.0, -0.5, 0.2]\ntarget = [0.0, 1.0, 0.2]\n'))
    assert message == "scene.toml:3:1: error: camera: every corner of the quad must lie in front of the eye"


def test_up_parallel_to_view(tmp_path):
    (message,) = errors_of(write(tmp_path, 'shader = "s.frag"\n[camera]\neye = [0, 0, 2]\nup = [0, 0, 1]\n'))
    assert message == "scene.toml:4:1: error: camera.up: must not be zero or parallel to the view direction"


# ---------------------------------------------------------------- against the shader
def test_validate_against_shader(tmp_path):
    scene = load_scene(write(tmp_path, 'shader = "s.frag"\n[textures.colorMap]\ngenerator = "checker"\n[textures.extra]\ngenerator = "checker"\n'
                             '[uniforms]\nbumpScal = 0.05\nlightColor = [1.0, 1.0]\n[varyings]\ntexCoord = "texcoord"\ntsE = "tangent_light"\n'
                             'tsEye = "tangent_eye"\n'))
    uniforms = {"bumpScale": "float", "lightColor": "vec3", "colorMap": "sampler2D", "normalBumpMap": "sampler2D"}
    varyings = {"texCoord": "vec2", "tsE": "vec2", "tsL": "vec3"}
    got = [d.headline().replace(str(scene.path), "scene.toml") for d in validate_against_shader(scene, uniforms, varyings)]
    assert got == [
        "scene.toml:7:1: error: uniforms.bumpScal: s.frag has no uniform 'bumpScal' (did you mean 'bumpScale'?)",
        "scene.toml:8:1: error: uniforms.lightColor: vec3 needs 3 values, got 2",
        "scene.toml:6:1: warning: uniform 'bumpScale' (float) of s.frag has no value in the scene; it will be 0",
        "scene.toml:11:1: error: varyings.tsE: 'tangent_light' is a vec3 but s.frag declares vec2 tsE",
        "scene.toml:9:1: error: varying 'tsL' (vec3) of s.frag has no source: add tsL = \"<attribute>\" to [varyings] (one of tangent_eye, "
        "tangent_light, world_position, world_normal, tangent, bitangent)",
        "scene.toml:12:1: error: varyings.tsEye: s.frag has no varying 'tsEye' (did you mean 'tsE'?)",
        "scene.toml:2:1: error: sampler 'normalBumpMap' (sampler2D) of s.frag has no texture: add a [textures.normalBumpMap] table",
        "scene.toml:4:1: error: textures.extra: s.frag has no sampler 'extra'",
    ]


def test_uniform_shapes_checked_by_type(tmp_path):
    scene = load_scene(write(tmp_path, 'shader = "s.frag"\n[uniforms]\nn = 2.5\nflag = 1\nm = [1, 0, 0, 1]\ncolorMap = 0\n'))
    got = [d.message for d in validate_against_shader(scene, {"n": "int", "flag": "bool", "m": "mat2"}, {}, {"colorMap": "sampler2D"})]
    assert got == [
        "uniforms.n: int needs integers",
        "uniforms.flag: bool needs true/false",
        "uniforms.colorMap: is a sampler2D; give it a [textures.colorMap] table instead",
        "sampler 'colorMap' (sampler2D) of s.frag has no texture: add a [textures.colorMap] table",
    ]
