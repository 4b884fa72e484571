"""The moderngl renderer on the local GL driver (llvmpipe in CI), and the 1.x → 330 rewrite.

The key check: a shader that writes its varyings sees, pixel by pixel, the attributes raster.py
computes, so the CPU interpreter and the GPU start from identical inputs.
"""

from __future__ import annotations

import numpy as np
import pytest

from smcheck.diagnostics import SmcheckError
from smcheck.gpu.glsl330 import to_glsl330
from smcheck.scene.raster import rasterize
from smcheck.scene.schema import parse_scene
from smcheck.scene.textures import texture_chain

CAMERA = '[camera]\neye = [0.3, -1.7, 0.9]\nfov_y = 50.0\n[quad]\nsize = [2.0, 1.5]\nuv_scale = [3.0, 2.0]\n'
ALL_VARYINGS = {
    "uv": ("vec2", "texcoord"), "te": ("vec3", "tangent_eye"), "tl": ("vec3", "tangent_light"),
    "wp": ("vec3", "world_position"), "ed": ("float", "eye_depth"), "cp": ("vec4", "clip_position"),
    "wn": ("vec3", "world_normal"), "tg": ("vec3", "tangent"), "bt": ("vec3", "bitangent"),
}


def make_scene(tmp_path, shader: str, body: str = "", resolution=(96, 64), camera=CAMERA):
    (tmp_path / "s.frag").write_text(shader)
    text = f'shader = "s.frag"\nresolution = [{resolution[0]}, {resolution[1]}]\n' + camera + body
    return parse_scene(text, str(tmp_path / "scene.toml"), tmp_path)


def varyings_table(names) -> str:
    return "[varyings]\n" + "".join(f'{n} = "{ALL_VARYINGS[n][1]}"\n' for n in names)


def passthrough(outputs: str, names, version="330") -> str:
    """A shader writing ``outputs`` (a vec4 expression of the varyings ``names``)."""
    decl = "in" if version == "330" else "varying"
    lines = [f"#version {version}"] + [f"{decl} {ALL_VARYINGS[n][0]} {n};" for n in names]
    if version == "330":
        lines += ["layout(location = 0) out vec4 fragColor;", f"void main() {{ fragColor = {outputs}; }}"]
    else:
        lines += [f"void main() {{ gl_FragColor = {outputs}; }}"]
    return "\n".join(lines) + "\n"


def assert_same_inputs(expected: np.ndarray, got: np.ndarray, covered: np.ndarray) -> None:
    """Equal to 1e-5 of each channel's magnitude on the covered pixels."""
    scale = np.maximum(np.abs(expected[covered]).max(axis=0), 1e-3)
    error = np.abs(expected[covered] - got[covered]) / scale
    worst = np.unravel_index(np.argmax(error), error.shape)
    assert error.max() <= 1e-5, f"pixel #{worst[0]}, channel {worst[1]}: {expected[covered][worst]} vs {got[covered][worst]}"


@pytest.fixture(scope="module")
def render():
    from smcheck.gpu.render import render_scene

    return render_scene


# ---------------------------------------------------------------- identical inputs
@pytest.mark.gpu
@pytest.mark.parametrize("version", ["330", "120"])
def test_gpu_sees_rasters_texcoord_and_tangent_eye(tmp_path, render, version):
    scene = make_scene(tmp_path, passthrough("vec4(uv, te.x, te.z)", ["uv", "te"], version), varyings_table(["uv", "te"]))
    result = render(scene)
    lanes = rasterize(scene)
    assert (result.covered == lanes.coverage_image()).all()
    a = lanes.attributes
    expected = lanes.to_image(np.column_stack([a["texcoord"], a["tangent_eye"][:, 0], a["tangent_eye"][:, 2]]))
    assert_same_inputs(expected, result.color, result.covered)
    assert np.isnan(result.color[~result.covered]).all() and not np.isnan(result.color[result.covered]).any()


@pytest.mark.gpu
@pytest.mark.parametrize("group", [("te", "tl"), ("wp", "ed"), ("cp",), ("wn", "tg", "bt")])
def test_gpu_sees_every_attribute(tmp_path, render, group):
    components = {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}
    scalars = [name if components[ALL_VARYINGS[name][0]] == 1 else f"{name}.{c}"
               for name in group for c in "xyzw"[:components[ALL_VARYINGS[name][0]]]][:4]
    expression = f"vec4({', '.join(scalars + ['0.0'] * (4 - len(scalars)))})"
    scene = make_scene(tmp_path, passthrough(expression, group), varyings_table(group))
    result = render(scene)
    lanes = rasterize(scene)
    columns = np.column_stack([lanes.attributes[ALL_VARYINGS[n][1]].reshape(lanes.count, -1) for n in group])[:, :4]
    columns = np.pad(columns, ((0, 0), (0, 4 - columns.shape[1])))
    assert_same_inputs(lanes.to_image(columns), result.color, result.covered)


@pytest.mark.gpu
def test_depth_buffer_is_the_rasterised_window_depth(tmp_path, render):
    scene = make_scene(tmp_path, passthrough("vec4(uv, 0.0, 1.0)", ["uv"]), varyings_table(["uv"]))
    result = render(scene)
    lanes = rasterize(scene)
    expected = lanes.to_image(lanes.frag_coord[:, 2])
    np.testing.assert_allclose(result.depth[result.covered], expected[result.covered], atol=2e-7)
    assert np.isnan(result.depth[~result.covered]).all()


@pytest.mark.gpu
def test_frag_depth_and_discard(tmp_path, render):
    shader = ("#version 330\nin vec2 uv;\nlayout(location = 0) out vec4 fragColor;\n"
              "void main() { if (uv.x < 1.0) discard; gl_FragDepth = 0.25 + 0.001 * uv.y; fragColor = vec4(1.0); }\n")
    scene = make_scene(tmp_path, shader, varyings_table(["uv"]))
    result = render(scene)
    uv = rasterize(scene)
    uv_image = uv.to_image(uv.attributes["texcoord"])
    kept = result.covered & (uv_image[..., 0] >= 1.0)
    dropped = result.covered & (uv_image[..., 0] < 1.0)
    assert kept.any() and dropped.any()
    assert (result.color[kept] == 1.0).all() and np.isnan(result.color[dropped]).all()
    np.testing.assert_allclose(result.depth[kept], 0.25 + 0.001 * uv_image[kept][:, 1], atol=1e-6)


@pytest.mark.gpu
def test_mip_levels_are_uploaded_byte_for_byte(tmp_path, render):
    shader = ("#version 330\nuniform sampler2D colorMap;\nuniform int level;\nlayout(location = 0) out vec4 fragColor;\n"
              "void main() { ivec2 n = textureSize(colorMap, level);\n"
              "  fragColor = texelFetch(colorMap, ivec2(gl_FragCoord.xy) % n, level); }\n")
    body = '[textures.colorMap]\ngenerator = "albedo_wood"\nsize = 32\n[uniforms]\nlevel = 2\n'
    scene = make_scene(tmp_path, shader, body, resolution=(16, 16), camera='[camera]\neye = [0, 0, 1]\nup = [0, 1, 0]\nfov_y = 60.0\n')
    result = render(scene)
    level = texture_chain(scene.textures["colorMap"]).level(2)
    y, x = np.mgrid[0:16, 0:16]
    # llvmpipe turns unorm8 into float as texel * float32(1/255), which is not always texel / 255
    expected = level[(15 - y) % 8, x % 8].astype(np.float32) * np.float32(1 / 255)
    assert result.covered.all()
    np.testing.assert_array_equal(result.color, expected)


@pytest.mark.gpu
@pytest.mark.parametrize("wrap", ["repeat", "clamp", "mirror"])
def test_wrap_modes(tmp_path, render, wrap):
    shader = ("#version 330\nuniform sampler2D colorMap;\nin vec2 uv;\nlayout(location = 0) out vec4 fragColor;\n"
              "void main() { fragColor = texture(colorMap, uv * 2.0 - 0.5); }\n")
    body = f'[textures.colorMap]\ngenerator = "albedo_wood"\nsize = 8\nfilter = "nearest"\nwrap = "{wrap}"\n' + varyings_table(["uv"])
    scene = make_scene(tmp_path, shader, body, resolution=(64, 64))
    result = render(scene)
    lanes = rasterize(scene)
    t = (lanes.to_image(lanes.attributes["texcoord"]).astype(np.float32) * np.float32(2) - np.float32(0.5)) * 8
    i = np.floor(t[result.covered]).astype(int)
    if wrap == "repeat":
        i %= 8
    elif wrap == "clamp":
        i = np.clip(i, 0, 7)
    else:
        i = np.where((i // 8) % 2 == 0, i % 8, 7 - i % 8)
    base = texture_chain(scene.textures["colorMap"]).base
    expected = base[i[:, 1], i[:, 0]].astype(np.float32) * np.float32(1 / 255)
    away_from_texel_edges = (np.abs(t[result.covered] - np.round(t[result.covered])) > 1e-3).all(axis=1)
    np.testing.assert_array_equal(result.color[result.covered][away_from_texel_edges], expected[away_from_texel_edges])


@pytest.mark.gpu
def test_shipped_scenes_render(render):
    from pathlib import Path

    from smcheck.scene.schema import load_scene

    for path in sorted((Path(__file__).parent.parent / "shaders" / "scenes").glob("*.toml")):
        scene = load_scene(path)
        from dataclasses import replace

        result = render(replace(scene, resolution=(64, 64)))
        assert result.covered.mean() > 0.3, path.name
        assert np.isfinite(result.color[result.covered]).all(), path.name
        assert (result.color[result.covered][:, :3] >= 0).all() and result.color[result.covered][:, :3].max() > 0.1, path.name


@pytest.mark.gpu
def test_timing_reports_medians(tmp_path, render):
    scene = make_scene(tmp_path, passthrough("vec4(uv, 0.0, 1.0)", ["uv"]), varyings_table(["uv"]))
    result = render(scene, time_frames=3)
    assert result.frames == 3 and result.wall_ms > 0
    assert result.gpu_ms is None or result.gpu_ms >= 0


@pytest.mark.gpu
def test_scene_defines_and_override_defines(tmp_path, render):
    shader = "#version 330\nlayout(location = 0) out vec4 fragColor;\nvoid main() { fragColor = vec4(float(LEVEL)); }\n"
    scene = make_scene(tmp_path, shader, "[defines]\nLEVEL = 2\n")
    assert (render(scene).color[render(scene).covered] == 2.0).all()
    assert (render(scene, defines={"LEVEL": "3"}).color[render(scene).covered] == 3.0).all()


@pytest.mark.gpu
def test_es_extension_macros_pick_the_same_path_as_the_front_end(tmp_path, render):
    """GL_ES and the supported extensions are predefined (GLSL §3.3) on both sides; a -D may
    override one, so both sides take the same #ifdef branch."""
    shader = ("#version 100\n#extension GL_OES_standard_derivatives : enable\nprecision mediump float;\n"
              "void main() {\n#if defined(GL_ES) && GL_OES_standard_derivatives\n    gl_FragColor = vec4(0.25);\n"
              "#else\n    gl_FragColor = vec4(0.75);\n#endif\n}\n")
    scene = make_scene(tmp_path, shader)
    image = render(scene)
    assert (image.color[image.covered] == 0.25).all()
    image = render(scene, defines={"GL_OES_standard_derivatives": "0"})
    assert (image.color[image.covered] == 0.75).all()


# ---------------------------------------------------------------- driver errors
@pytest.mark.gpu
def test_compile_errors_point_at_the_users_file(tmp_path, render):
    shader = ("// leading comment\n\n#version 120\nvarying vec2 uv;\nuniform sampler2D colorMap;\nvoid main() {\n"
              "    vec4 c = texture2D(colorMap,   uv) + undefinedThing;\n    gl_FragColor = c;\n}\n")
    scene = make_scene(tmp_path, shader, '[textures.colorMap]\ngenerator = "checker"\nsize = 8\n' + varyings_table(["uv"]))
    with pytest.raises(SmcheckError) as info:
        render(scene)
    first = info.value.diagnostics[0]
    assert (first.span.file, first.span.line, first.span.column) == (str(tmp_path / "s.frag"), 7, 42)
    assert "undefinedThing" in first.message and first.severity == "error"


@pytest.mark.gpu
def test_330_error_columns_and_link_errors(tmp_path, render):
    line = "\tfragColor  =  vec4(uv, 0.0, 1.0) * nope;"
    shader = f"#version 330\nin vec2 uv;\nlayout(location = 0) out vec4 fragColor;\nvoid main() {{\n{line}\n}}\n"
    with pytest.raises(SmcheckError) as info:
        render(make_scene(tmp_path, shader, varyings_table(["uv"])))
    span = info.value.diagnostics[0].span
    assert (span.line, span.column) == (5, line.index("nope") + 1)
    mismatch = "#version 330\nin vec3 uv;\nlayout(location = 0) out vec4 fragColor;\nvoid main() { fragColor = vec4(uv, 1.0); }\n"
    with pytest.raises(SmcheckError) as info:
        render(make_scene(tmp_path, mismatch, varyings_table(["uv"])))
    assert info.value.diagnostics[-1].span.file == str(tmp_path / "scene.toml")


def test_missing_egl_is_one_clear_message(monkeypatch):
    import moderngl

    from smcheck.gpu import render as R

    def fail(**_kwargs):
        raise Exception("libEGL.so: cannot open shared object file")

    monkeypatch.setattr(moderngl, "create_standalone_context", fail)
    with pytest.raises(SmcheckError) as info:
        R._GL()
    message = info.value.diagnostics[0].message
    assert "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri" in message and "libEGL.so" in message


# ---------------------------------------------------------------- the 330 rewrite (golden examples)
def test_rewrite_es100_with_extensions_and_frag_data():
    source = ("#version 100\n#extension GL_EXT_shader_texture_lod : enable\n#ifdef GL_ES\nprecision mediump float;\n#endif\n"
              "varying vec2 uv;\nuniform sampler2D t;\n"
              "void main() {\n  gl_FragData[0] = texture2DLodEXT(t, uv, 2.0);\n  gl_FragData[1] = textureCube(c, v);\n}\n")
    assert to_glsl330(source, {"STEPS": "8"}).text == (
        "#version 330\n#line 1 1\n#define STEPS 8\n#define smcheck_GL_ES 1\n#define smcheck_GL_EXT_shader_texture_lod 1\n#line 2 0\n"
        "\n#ifdef smcheck_GL_ES\nprecision mediump float;\n#endif\n"
        "#line 1 2\nlayout(location = 0) out vec4 smcheck_FragData0;\nlayout(location = 1) out vec4 smcheck_FragData1;\n#line 6 0\n"
        "in vec2 uv;\nuniform sampler2D t;\n"
        "void main() {\n  smcheck_FragData0 = textureLod(t, uv, 2.0);\n  smcheck_FragData1 = texture(c, v);\n}\n"
    )


def test_rewrite_without_version_keeps_line_numbers():
    rewritten = to_glsl330("varying float h;\nvoid main() { gl_FragColor = vec4(h); }\n")
    assert rewritten.text == ("#version 330\n#line 1 0\n#line 1 2\nlayout(location = 0) out vec4 smcheck_FragColor;\n"
                              "#line 1 0\nin float h;\nvoid main() { smcheck_FragColor = vec4(h); }\n")
    assert rewritten.source_version == "110" and rewritten.rewritten


def test_330_sources_are_compiled_as_written():
    source = "#version 330 core\nin vec2 texture2D_uv;\nout vec4 c;\nvoid main() { c = vec4(texture2D_uv, 0, 1); }\n"
    rewritten = to_glsl330(source, {"A": "1"})
    assert rewritten.text == "#version 330 core\n#line 1 1\n#define A 1\n#line 2 0\n" + source.split("\n", 1)[1]
    assert not rewritten.rewritten


def test_column_map_undoes_renames_and_collapsed_whitespace():
    rewritten = to_glsl330("#version 120\nvoid main() {\n    gl_FragColor = texture2D(t,  uv) + x;\n}\n")
    line = "    gl_FragColor = texture2D(t,  uv) + x;"
    # Mesa reports columns on " smcheck_FragColor = texture(t, uv) + x;" (whitespace runs -> 1)
    collapsed = " smcheck_FragColor = texture(t, uv) + x;"
    assert rewritten.original_position(3, collapsed.rindex("x") + 1) == (3, line.rindex("x") + 1)
    assert rewritten.original_position(3, collapsed.index("texture") + 1) == (3, line.index("texture2D") + 1)
    assert rewritten.original_position(3, collapsed.index("FragColor") + 1) == (3, line.index("gl_FragColor") + 1)
