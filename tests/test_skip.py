"""run_scene and render_scene skip what a scene does not need, and it changes nothing but time."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from smcheck.scene import textures
from smcheck.scene.run import SceneSkip, mip_levels_needed, run_scene, with_resolution
from smcheck.scene.schema import load_scene

SCENES = "shaders/scenes"

# A scene shader with a uniform switch: with useDetail = false the detail fetch (the only read of
# detailMap) is dead once specialised.  Two colour targets and a depth write.
SWITCHED = """#version 330
uniform sampler2D colorMap;
uniform sampler2D detailMap;
uniform bool useDetail;
in vec2 texCoord;
layout(location = 0) out vec4 fragColor;
layout(location = 1) out vec4 extra;
void main() {
    vec4 c = texture(colorMap, texCoord);
    if (useDetail) {
        c *= texture(detailMap, texCoord * 4.0);
    }
    fragColor = c;
    extra = vec4(texCoord, 0.25, 1.0);
    gl_FragDepth = 0.1 * texCoord.x;
}
"""

# Every fetch at a literal LOD: levels 0..2 are read (λ = 1.5 blends levels 1 and 2).
CONSTANT_LOD = """#version 330
uniform sampler2D colorMap;
in vec2 texCoord;
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = textureLod(colorMap, texCoord, 1.5);
}
"""


def scene_with(tmp_path, source: str, **uniforms):
    shader = tmp_path / "shader.frag"
    shader.write_text(source)
    base = with_resolution(load_scene(f"{SCENES}/normal_map.toml"), 24)
    colour = replace(base.textures["colorMap"], name="colorMap")
    texture_specs = {"colorMap": colour}
    if "detailMap" in source:
        texture_specs["detailMap"] = replace(colour, name="detailMap", generator="checker", seed=7)
    return replace(base, shader_path=shader, profile="ps_3_0", textures=texture_specs, uniforms=uniforms,
                   varyings={"texCoord": "texcoord"})


@pytest.fixture
def chain_builds(monkeypatch):
    """Instrument textures.texture_chain: the names of the specs it was asked for."""
    asked = []
    original = textures.texture_chain

    def recording(spec):
        asked.append(spec.name)
        return original(spec)

    monkeypatch.setattr(textures, "texture_chain", recording)
    return asked


def test_specialised_scene_never_builds_a_texture_it_no_longer_reads(tmp_path, chain_builds):
    scene = scene_with(tmp_path, SWITCHED, useDetail=False)
    generic = run_scene(scene)
    assert "detailMap" in chain_builds and set(generic.textures_built) == {"colorMap", "detailMap"}
    chain_builds.clear()
    specialised = run_scene(scene, specialise=True)
    assert specialised.specialised and not generic.specialised
    assert "detailMap" not in chain_builds and set(specialised.textures_built) == {"colorMap"}
    np.testing.assert_array_equal(specialised.color, generic.color)  # the branch was off anyway
    assert np.nanmax(specialised.texture_reads) < np.nanmax(generic.texture_reads)


def test_switched_on_the_texture_is_read_again(tmp_path, chain_builds):
    run = run_scene(scene_with(tmp_path, SWITCHED, useDetail=True), specialise=True)
    assert "detailMap" in chain_builds and set(run.textures_built) == {"colorMap", "detailMap"}


def test_only_the_mip_levels_a_constant_lod_reaches_are_built(tmp_path):
    scene = scene_with(tmp_path, CONSTANT_LOD)
    textures.clear_caches()
    run = run_scene(scene)
    chain = textures.texture_chain(scene.textures["colorMap"])
    assert chain.count == 9
    assert run.textures_built == {"colorMap": 3} and chain.built == 3
    full = run_scene(scene, skip=SceneSkip(mip_levels=False))
    assert full.textures_built == {"colorMap": 9}
    np.testing.assert_array_equal(run.color, full.color)


def test_mip_levels_needed_gives_up_on_a_run_time_lod():
    from smcheck.pipeline import compile_program
    from smcheck.frontend.load import compile_source

    source = CONSTANT_LOD.replace("1.5", "texCoord.x * 8.0")
    program = compile_program(compile_source(source, "lod.frag"), "ps_3_0")
    assert mip_levels_needed(program, {"colorMap": 9}) == {"colorMap": None}


def test_lazy_levels_stop_where_the_fetches_stop():
    """A magnified view (uv 0..1 over 256 px of a 16-texel map) reads level 0 and 1 only."""
    spec = replace(load_scene(f"{SCENES}/normal_map.toml").textures["colorMap"], size=16)
    from smcheck.backends.sampler import Texture

    textures.clear_caches()
    lazy = textures.LazyLevelTexture(spec, "llvmpipe")
    full = Texture(textures.texture_chain(spec).levels(), "2d", spec.filter, spec.wrap, lod_model="llvmpipe")
    coords = np.random.default_rng(1).random((2, 64)).astype(np.float32)
    ddx = np.full((2, 64), 1.0 / 256, np.float32)
    np.testing.assert_array_equal(lazy.sample(coords, ddx=ddx, ddy=ddx), full.sample(coords, ddx=ddx, ddy=ddx))
    assert lazy.levels_built == 2 < lazy.chain.count
    far = np.full((2, 64), 0.5, np.float32)  # minified: reaches the top, builds the rest once
    np.testing.assert_array_equal(lazy.sample(coords, ddx=far, ddy=far), full.sample(coords, ddx=far, ddy=far))
    assert lazy.levels_built == lazy.chain.count and lazy.builds == 2


def test_scene_run_exposes_every_output(tmp_path):
    run = run_scene(scene_with(tmp_path, SWITCHED, useDetail=False))
    assert sorted(run.colors) == ["color0", "color1"]
    np.testing.assert_array_equal(run.output("color0"), run.color)
    shown = run.covered & ~run.discarded
    extra = run.output("color1")
    assert np.allclose(extra[shown][:, 2:], [0.25, 1.0]) and np.isnan(extra[~shown]).all()
    assert run.depth_output is not None
    np.testing.assert_array_equal(run.depth_output, run.depth)
    assert np.nanmax(run.depth_output) <= 0.31 and np.nanmin(run.depth_output) >= 0.0
    assert run.lanes_run % 4 == 0 and run.lanes_run >= shown.sum()
    assert set(run.timings) == {"compile", "raster", "textures", "interpret"}
    with pytest.raises(KeyError, match="color0, color1"):
        run.output("color3")


def test_a_shader_without_gl_fragdepth_has_no_depth_output():
    run = run_scene(with_resolution(load_scene(f"{SCENES}/normal_map.toml"), 16))
    assert run.depth_output is None and list(run.colors) == ["color0"]


@pytest.mark.parametrize("saving", ["unread_textures", "mip_levels", "lazy_levels", "uncovered", "compact", "early_exit"])
def test_switching_a_saving_off_changes_nothing_but_work(saving):
    scene = with_resolution(load_scene(f"{SCENES}/steep_parallax.toml"), 20)
    on_skip = SceneSkip(lazy_levels=True)  # the one saving that is opt-in
    on = run_scene(scene, skip=on_skip)
    off = run_scene(scene, skip=replace(on_skip, **{saving: False}))
    for image in ("color", "depth", "executed", "texture_reads", "limit_hit", "covered"):
        np.testing.assert_array_equal(getattr(on, image), getattr(off, image), err_msg=image)
    if saving == "uncovered":
        assert off.lanes_run == 20 * 20 > on.lanes_run


@pytest.mark.gpu
def test_render_cache_hits_across_frames_and_scenes():
    from smcheck.gpu.render import gl_context, render_scene

    steep = with_resolution(load_scene(f"{SCENES}/steep_parallax.toml"), 16)
    pom = with_resolution(load_scene(f"{SCENES}/pom.toml"), 16)  # same two texture specs
    gl = gl_context()
    gl.clear_cache()  # other tests in this process may have drawn these scenes
    first = render_scene(steep)
    before = dict(gl.stats)
    again = render_scene(steep)
    assert gl.stats["program_builds"] == before["program_builds"]
    assert gl.stats["texture_uploads"] == before["texture_uploads"]
    assert gl.stats["texture_hits"] == before["texture_hits"] + 2
    np.testing.assert_array_equal(first.color, again.color)
    render_scene(pom)
    assert gl.stats["program_builds"] == before["program_builds"] + 1  # pom's own program
    assert gl.stats["texture_uploads"] == before["texture_uploads"]  # bricks textures shared
    gl.clear_cache()
    rebuilt = render_scene(steep)
    assert gl.stats["texture_uploads"] == before["texture_uploads"] + 2
    np.testing.assert_array_equal(first.color, rebuilt.color)


@pytest.mark.gpu
def test_render_uploads_no_texture_the_program_does_not_sample(tmp_path):
    from smcheck.gpu.render import gl_context, render_scene

    scene = scene_with(tmp_path, SWITCHED.replace("if (useDetail)", "if (false)"), useDetail=False)
    gl = gl_context()
    gl.clear_cache()
    before = dict(gl.stats)
    render_scene(scene)
    assert gl.stats["texture_uploads"] == before["texture_uploads"] + 1  # colorMap only
