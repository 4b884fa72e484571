"""``smcheck budget --scene``: a scene's shader counted generically and specialised on the
scene's uniforms (budget.check_scene; report.format_scene_text / format_scene_json, report.cmd_budget_scene)."""

from __future__ import annotations

import io
import json
import subprocess
import sys
from pathlib import Path


from smcheck.d3d9.budget import check_scene
from smcheck.d3d9.report import ROWS, cmd_budget_scene, format_scene_json, format_scene_text

# A ps_3_0 shader with a uniform feature switch around a loop, and a detail texture whose
# contribution a uniform scales.
SWITCHED = """\
#version 330
uniform sampler2D normalBumpMap;
uniform sampler2D colorMap;
uniform bool useShadow;
uniform float detailStrength;
uniform vec3 tint;
in vec2 texCoord;
in vec3 tsL;
layout(location = 0) out vec4 fragColor;
void main() {
    vec4 albedo = texture(colorMap, texCoord);
    float lit = 1.0;
    if (useShadow) {
        vec2 uv = texCoord;
        for (int i = 0; i < 16 && lit > 0.0; ++i) {
            uv += tsL.xy * 0.01;
            lit -= texture(normalBumpMap, uv).a;
        }
    }
    vec3 detail = detailStrength * texture(normalBumpMap, texCoord * 8.0).rgb;
    fragColor = vec4(albedo.rgb * (tint * 2.0 + 0.5) * lit + detail, albedo.a);
}
"""

SCENE = """\
shader = "switched.frag"
{profile}
[textures.normalBumpMap]
generator = "bricks"
size = 64
[textures.colorMap]
generator = "checker"
size = 64
[uniforms]
{uniforms}
[varyings]
texCoord = "texcoord"
tsL = "tangent_light"
"""


def write_scene(tmp_path: Path, uniforms: str, *, profile: str = 'profile = "ps_3_0"',
                shader: str = SWITCHED, name: str = "scene.toml") -> Path:
    (tmp_path / "switched.frag").write_text(shader, encoding="utf-8")
    path = tmp_path / name
    path.write_text(SCENE.format(profile=profile, uniforms=uniforms), encoding="utf-8")
    return path


ALL_ON = "useShadow = true\ndetailStrength = 0.5\ntint = [1.0, 0.9, 0.8]"
ALL_OFF = "useShadow = false\ndetailStrength = 0.0\ntint = [1.0, 0.9, 0.8]"


# ---------------------------------------------------------------- what specialisation removes
def test_a_uniform_switch_removes_the_feature_branch(tmp_path):
    generic, special = check_scene(write_scene(tmp_path, "useShadow = false"))
    assert generic.fits and special.fits
    assert generic.counts.executed_max > special.counts.executed_max
    assert generic.counts.texture > special.counts.texture
    # the march takes gradients and can break, so fxc unrolls it (X3553): its 16 reads go
    assert any(item.startswith("16 texture reads of normalBumpMap, line 17") for item in special.removed), \
        special.removed
    switched_on, on = check_scene(write_scene(tmp_path, "useShadow = true", name="on.toml"))
    assert not any(item.startswith("loop at") for item in on.removed)  # the march stays when on
    assert on.counts.texture == switched_on.counts.texture


def test_a_texture_read_scaled_by_a_zero_uniform_disappears(tmp_path):
    generic, special = check_scene(write_scene(tmp_path, "useShadow = true\ndetailStrength = 0.0"))
    assert special.counts.texture == generic.counts.texture - 1
    assert any(item.startswith("1 texture read of normalBumpMap, line 20") for item in special.removed), special.removed
    _, kept = check_scene(write_scene(tmp_path, "useShadow = true\ndetailStrength = 0.5", name="kept.toml"))
    assert kept.counts.texture == generic.counts.texture


def test_everything_off_loses_the_normal_map_sampler(tmp_path):
    generic, special = check_scene(write_scene(tmp_path, ALL_OFF))
    assert (generic.counts.samplers, special.counts.samplers) == (2, 1)
    assert "sampler 'normalBumpMap' is no longer read" in special.removed


def test_known_uniforms_fold_into_fewer_slots_and_constants(tmp_path):
    generic, special = check_scene(write_scene(tmp_path, ALL_ON))
    # tint * 2.0 + 0.5 is folded to one literal: a mad less, and literals instead of registers
    assert special.counts.arithmetic < generic.counts.arithmetic
    assert special.counts.float_constants < generic.counts.float_constants
    assert special.fixed_uniforms == {"useShadow": True, "detailStrength": 0.5, "tint": (1.0, 0.9, 0.8)}
    assert any(item.startswith("line 21 (") for item in special.removed), special.removed


def test_a_shipped_fallback_with_flat_relief_loses_its_unrolled_march(tmp_path):
    shipped = Path(__file__).resolve().parents[1] / "shaders" / "scenes" / "steep_parallax_fallback.toml"
    scene = tmp_path / "flat.toml"
    text = shipped.read_text(encoding="utf-8").replace("bumpScale = 0.05", "bumpScale = 0.0")
    assert "bumpScale = 0.0" in text
    scene.write_text(text, encoding="utf-8")
    generic, special = check_scene(scene)
    assert generic.profile == "ps_2_0" and generic.counts.texture > 10  # STEPS = 11 from [defines]
    assert special.counts.texture == 2  # the normal and the albedo at texCoord
    assert special.counts.dependent_order == 0 < generic.counts.dependent_order


def test_scene_defines_are_applied_to_both_builds_and_the_command_line_wins(tmp_path):
    shipped = Path(__file__).resolve().parents[1] / "shaders" / "scenes" / "steep_parallax_fallback.toml"
    generic, special = check_scene(shipped, defines={"STEPS": "4"})
    default_generic, _ = check_scene(shipped)
    assert generic.counts.texture == special.counts.texture == 4 + 2
    assert default_generic.counts.texture == 11 + 2  # the scene's STEPS = 11 under -D STEPS=4


# ---------------------------------------------------------------- profile choice
def test_the_scene_profile_counts_as_explicit_unless_profile_is_given(tmp_path):
    path = write_scene(tmp_path, ALL_ON, profile='profile = "ps_2_b"')
    generic, special = check_scene(path)
    assert (generic.profile, generic.profile_reason) == ("ps_2_b", "scene")
    assert special.profile == "ps_2_b"
    assert check_scene(path, profile="ps_3_0")[1].profile_reason == "option"
    no_key = write_scene(tmp_path, ALL_ON, profile="", name="nokey.toml")
    assert check_scene(no_key)[0].profile_reason == "default"


# ---------------------------------------------------------------- errors
def test_a_missing_scene_file_is_a_diagnostic_and_a_usage_error(tmp_path):
    generic, special = check_scene(tmp_path / "nope.toml")
    assert not special.fits and special.counts is None
    assert special.diagnostics[0].code == "E-io" and "nope.toml" in special.diagnostics[0].message
    text, code = cmd_budget_scene(tmp_path / "nope.toml", stderr=io.StringIO())
    assert code == 2 and "no such scene file" in text


def test_a_bad_scene_gives_located_diagnostics_not_a_traceback(tmp_path):
    path = write_scene(tmp_path, ALL_ON)
    path.write_text(path.read_text() + "[camera]\nfovy = 40.0\n", encoding="utf-8")
    err = io.StringIO()
    text, code = cmd_budget_scene(path, stderr=err)
    assert code == 1 and "not counted" in text
    line = len(path.read_text().splitlines())
    assert f"{path}:{line}:1: error: [camera] unknown key 'fovy' (did you mean 'fov_y'?)" in err.getvalue()


def test_a_uniform_the_shader_lacks_is_located_and_blocks_only_the_specialised_build(tmp_path):
    path = write_scene(tmp_path, ALL_ON + "\nbumpScale = 0.05")
    generic, special = check_scene(path)
    assert generic.fits and special.counts is None and not special.fits
    (error,) = [d for d in special.diagnostics if d.severity == "error"]
    assert error.code == "E-scene-uniform" and error.span.file == str(path)
    assert path.read_text().splitlines()[error.span.line - 1].startswith("bumpScale")


def test_a_shader_error_is_reported_for_both_builds(tmp_path):
    path = write_scene(tmp_path, ALL_ON, shader=SWITCHED.replace("albedo.a);", "albedo.a)"))
    generic, special = check_scene(path)
    assert generic.counts is None and special.counts is None
    assert all(d.span.file.endswith("switched.frag") for d in special.diagnostics if d.span)


# ---------------------------------------------------------------- reports
def test_json_contract(tmp_path):
    pairs = [check_scene(write_scene(tmp_path, ALL_OFF))]
    payload = json.loads(format_scene_json(pairs))
    (entry,) = payload["results"]
    assert list(entry) == ["file", "profile", "fits", "counts", "specialised", "removed", "limits",
                           "diagnostics", "scene", "specialised_fits", "fixed_uniforms", "specialised_diagnostics"]
    keys = [key for key, *_ in ROWS]
    assert list(entry["counts"]) == keys and list(entry["specialised"]) == keys
    generic, special = pairs[0]
    assert entry["counts"]["texture"] == generic.counts.texture
    assert entry["specialised"]["texture"] == special.counts.texture < generic.counts.texture
    assert entry["removed"] == special.removed and all(isinstance(s, str) for s in entry["removed"])
    assert entry["fixed_uniforms"] == {"useShadow": False, "detailStrength": 0.0, "tint": [1.0, 0.9, 0.8]}
    assert entry["fits"] is True and entry["specialised_fits"] is True


def test_json_of_an_unloadable_scene_keeps_the_shape(tmp_path):
    entry = json.loads(format_scene_json([check_scene(tmp_path / "nope.toml")]))["results"][0]
    assert entry["specialised"]["executed_max"] is None and entry["specialised_fits"] is False
    assert entry["diagnostics"][0]["code"] == "E-io"


def test_text_report_side_by_side(tmp_path):
    generic, special = pair = check_scene(write_scene(tmp_path, ALL_OFF))
    text = format_scene_text([pair])
    row = next(line for line in text.splitlines() if line.strip().startswith("texture slots"))
    g, s = generic.counts.texture, special.counts.texture
    assert row.split()[2:5] == [str(g), str(s), f"{s - g:+d}"]
    assert "fixed by the scene: useShadow = false, detailStrength = 0, tint = (1, 0.9, 0.8)" in text
    assert "removed by specialisation:" in text and "sampler 'normalBumpMap' is no longer read" in text
    assert f"generic:     ✓ fits ps_3_0 ({generic.counts.total}/512 slots)" in text
    assert f"specialised: ✓ fits ps_3_0 ({special.counts.total}/512 slots)" in text
    assert text.rstrip().endswith("1 scene: 1 fit once specialised, 0 do not")


def test_exit_code_follows_the_specialised_build(tmp_path):
    # ps_2_0 has no loops: with the shadow switch on, the 16-step march does not fit the 32
    # texture slots... unless the scene switches it off.
    on = write_scene(tmp_path, ALL_ON, profile='profile = "ps_2_0"', name="on.toml")
    off = write_scene(tmp_path, ALL_OFF, profile='profile = "ps_2_0"', name="off.toml")
    (_, s_on), (g_off, s_off) = check_scene(on), check_scene(off)
    assert not g_off.fits and s_off.fits, (g_off.violations, s_off.violations)
    assert not s_on.fits
    assert cmd_budget_scene(off, stderr=io.StringIO())[1] == 0
    assert cmd_budget_scene([off, on], fmt="json", stderr=io.StringIO())[1] == 1
    assert cmd_budget_scene(off, fmt="yaml", stderr=io.StringIO())[1] == 2


NO_NUMPY_CHECK = (
    "import sys, io\n"
    ""
    "from smcheck.d3d9 import report\n"
    "text, rc = report.cmd_budget_scene({path!r}, stderr=io.StringIO())\n"
    "report.cmd_budget_scene({path!r}, fmt='json', stderr=io.StringIO())\n"
    "assert rc == 0, text\n"
    "assert 'numpy' not in sys.modules, 'numpy imported'\n"
    "assert 'moderngl' not in sys.modules, 'moderngl imported'\n"
)


def test_scene_budget_does_not_import_numpy(tmp_path):
    code = NO_NUMPY_CHECK.format(path=str(write_scene(tmp_path, ALL_OFF)))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
