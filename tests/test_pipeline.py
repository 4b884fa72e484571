"""The compile driver: every kind of source, the profile choice, the precision, and its errors."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import pytest

from smcheck.diagnostics import SmcheckError
from smcheck.pipeline import (Compiled, CompileError, ProfileChoice, Source, compile_program, compile_shader,
                              format_ir, select_profile)
from smcheck.scene.schema import load_scene

ROOT = Path(__file__).resolve().parent.parent
NORMAL_MAP = ROOT / "shaders" / "ps20" / "normal_map.frag"
SCENE = ROOT / "shaders" / "scenes" / "normal_map.toml"  # profile = "ps_2_0"
FLAT = "void main() { gl_FragColor = vec4(0.5); }\n"


def write(tmp_path: Path, relative: str, text: str = FLAT) -> Path:
    path = tmp_path / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


# ---------------------------------------------------------------- sources
def test_a_path_a_source_and_a_scene_compile_to_the_same_program():
    text = NORMAL_MAP.read_text(encoding="utf-8")
    from_path = compile_shader(NORMAL_MAP)
    from_text = compile_shader(Source(text, str(NORMAL_MAP)))
    from_scene = compile_shader(load_scene(SCENE))
    assert format_ir(from_path) == format_ir(from_text) == format_ir(from_scene)
    assert from_path.filename == str(NORMAL_MAP) and from_path.sources[str(NORMAL_MAP)] == text
    assert from_scene.scene is not None and from_path.scene is None


def test_compiled_is_frozen_and_counts_on_first_use():
    compiled = compile_shader(Source(FLAT, "a.frag"), "ps_2_0")
    assert isinstance(compiled, Compiled)
    with pytest.raises(dataclasses.FrozenInstanceError):
        compiled.precision = "fp32"
    assert "counts" not in compiled.__dict__
    assert compiled.counts.total == 1 and compiled.counts is compiled.counts
    assert compiled.program.profile == "ps_2_0" and compiled.constants == {}


def test_constants_specialise_the_program():
    src = Source("uniform float k; void main() { gl_FragColor = vec4(k); }", "k.frag")
    generic, special = compile_shader(src, "ps_2_0"), compile_shader(src, "ps_2_0", constants={"k": 0.25})
    assert "uniform" in format_ir(generic) and "uniform" not in format_ir(special)
    assert special.constants == {"k": 0.25}


def test_defines_reach_the_front_end_and_a_scene_s_defines_lie_under_them():
    src = Source("void main() { gl_FragColor = vec4(SCALE); }", "d.frag")
    assert "(0.5, 0.5, 0.5, 0.5)" in format_ir(compile_shader(src, defines={"SCALE": "0.5"}))
    scene = load_scene(ROOT / "shaders" / "scenes" / "steep_parallax_fallback.toml")  # [defines] STEPS = 11
    assert compile_shader(scene).counts.texture == 11 + 2
    assert compile_shader(scene, defines={"STEPS": "4"}).counts.texture == 4 + 2


def test_other_source_types_are_refused():
    with pytest.raises(TypeError, match="expected a path, a Source or a Scene"):
        compile_shader(FLAT.encode())


# ---------------------------------------------------------------- profile and precision
def test_profile_choice_option_scene_comment_folder_default(tmp_path):
    commented = "// smcheck: profile=ps_2_b\n" + FLAT
    assert select_profile("a/ps20/x.frag", commented, "ps_2_a") == ProfileChoice("ps_2_a", "option")
    assert select_profile("a/ps20/x.frag", commented, None, "ps_3_0") == ("ps_3_0", "scene")
    assert select_profile("a/ps20/x.frag", commented) == ("ps_2_b", "comment")
    assert select_profile("a/PS2A/x.frag", FLAT) == ("ps_2_a", "folder 'PS2A'")
    assert select_profile("a/ps_2_b/x.frag", FLAT) == ("ps_2_b", "folder 'ps_2_b'")
    assert select_profile("x.frag", FLAT) == ("ps_3_0", "default")
    compiled = compile_shader(write(tmp_path, "ps20/x.frag"))
    assert (compiled.profile.name, compiled.profile_reason) == ("ps_2_0", "folder 'ps20'")
    scene = load_scene(SCENE)
    assert compile_shader(scene).profile_reason == "scene"
    assert compile_shader(scene, "ps_3_0").profile_reason == "option"


def test_precision_is_the_profile_s_default_unless_given():
    src = Source(FLAT, "p.frag")
    assert [compile_shader(src, p).precision for p in ("ps_2_0", "ps_2_b", "ps_3_0")] == ["fp24", "fp24", "fp32"]
    assert compile_shader(src, "ps_2_0", precision="fp16").precision == "fp16"


def test_unknown_profile_or_precision_is_a_usage_error_not_a_compile_error():
    src = Source(FLAT, "u.frag")
    with pytest.raises(SmcheckError, match="unknown profile 'ps_4_0'") as info:
        compile_shader(src, "ps_4_0")
    assert not isinstance(info.value, CompileError) and info.value.diagnostics[0].code == "E-profile"
    with pytest.raises(SmcheckError, match="unknown precision 'fp8'") as info:
        compile_shader(src, precision="fp8")
    assert info.value.diagnostics[0].code == "E-usage"


# ---------------------------------------------------------------- errors
def test_an_unknown_profile_in_the_comment_is_located_and_keeps_the_choice():
    with pytest.raises(CompileError) as info:
        compile_shader(Source("\n// smcheck: profile=ps_9_9\n" + FLAT, "c.frag"))
    (diag,) = info.value.diagnostics
    assert (diag.span.line, diag.span.column, diag.code) == (2, 21, "E-profile")
    assert info.value.choice == ("ps_9_9", "comment")


def test_front_end_and_lowering_errors_carry_sources_and_choice(tmp_path):
    path = write(tmp_path, "ps20/bad.frag", "void main() { gl_FragColor = vec4(1.0) }\n")
    with pytest.raises(CompileError) as info:
        compile_shader(path)
    assert info.value.choice == ("ps_2_0", "folder 'ps20'") and str(path) in info.value.sources
    loop = "uniform int n; void main() { float s = 0.0; for (int i = 0; i < n; ++i) s += 1.0; gl_FragColor = vec4(s); }"
    with pytest.raises(CompileError) as info:
        compile_shader(Source("#version 130\n" + loop, "loop.frag"), "ps_2_0")
    assert info.value.diagnostics[0].span.file == "loop.frag"
    assert compile_shader(Source("#version 130\n" + loop, "loop.frag"), "ps_3_0").program is not None


def test_a_scene_that_does_not_fit_the_shader_blocks_only_a_specialised_build():
    scene = load_scene(SCENE)
    wrong = replace(scene, uniforms={**scene.uniforms, "noSuchUniform": 1.0})
    generic = compile_shader(wrong)
    (error,) = [d for d in generic.scene_diagnostics if d.severity == "error"]
    assert error.code == "E-scene-uniform" and error not in generic.warnings
    with pytest.raises(CompileError) as info:
        compile_shader(wrong, constants=dict(wrong.uniforms))
    assert error in info.value.diagnostics and error in info.value.scene_diagnostics


def test_compile_program_takes_only_a_front_end_result_that_compiled():
    from smcheck.frontend.load import compile_source

    with pytest.raises(SmcheckError):
        compile_program(compile_source("void main() { oops }", "e.frag"), "ps_3_0")
    assert compile_program(compile_source(FLAT, "f.frag"), "ps_3_0").profile == "ps_3_0"


def test_the_driver_does_not_import_numpy():
    code = ("import sys\nfrom smcheck.pipeline import compile_shader\n"
            f"c = compile_shader({str(NORMAL_MAP)!r}); c.counts\n"
            "assert 'numpy' not in sys.modules, 'numpy imported'\n")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
