"""run_scene end to end on small scenes, and golden images of three of them."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from smcheck.diagnostics import SmcheckError
from smcheck.scene.run import run_scene, sampled_names, with_resolution
from smcheck.scene.schema import load_scene

ROOT = Path(__file__).resolve().parent.parent
SCENES = ROOT / "shaders" / "scenes"
GOLDEN_TOLERANCE = 1e-5  # the interpreter is deterministic; this allows numpy version ulps only


def small(name: str, size: int = 32):
    return with_resolution(load_scene(SCENES / f"{name}.toml"), size)


@pytest.mark.parametrize("name", ["normal_map", "parallax_offset_limit", "steep_parallax"])
def test_golden_images(name, golden_array):
    result = run_scene(small(name))
    golden_array(f"images/{name}_32.npy", result.color, GOLDEN_TOLERANCE)


def test_image_convention_and_defaults():
    result = run_scene(small("normal_map"))
    assert result.color.shape == (32, 32, 4) and result.color.dtype == np.float32
    assert (result.profile, result.profile_reason, result.precision) == ("ps_2_0", "scene", "fp24")
    assert np.isnan(result.color[~result.covered]).all()
    assert not np.isnan(result.color[result.covered]).any()
    # row 0 is the top: the quad's far edge (narrow, in perspective) is the first covered row
    rows = result.covered[result.covered.any(axis=1)]
    assert rows[-1].sum() > rows[0].sum()
    assert (result.texture_reads[result.covered] == 2).all()


def test_profile_option_changes_program_and_precision():
    result = run_scene(small("steep_parallax_fallback"), profile="ps_3_0")
    assert (result.profile, result.profile_reason, result.precision) == ("ps_3_0", "option", "fp32")


def test_ps_2_0_runs_the_unrolled_program():
    result = run_scene(small("steep_parallax_fallback"))
    assert not any(type(item).__name__ == "Loop" for item in result.program.body.items)
    # STEPS = 11 march fetches unrolled, plus the normal and albedo at the hit (13 TEX, docs/corpus.md)
    assert set(np.unique(result.texture_reads[result.covered])) == {13.0}


def test_dynamic_loop_counts_vary_per_pixel():
    result = run_scene(small("steep_parallax"))
    reads = result.texture_reads[result.covered]
    assert reads.min() >= 2 and reads.max() > reads.min() + 5
    assert result.limited_pixels == 0


def test_precision_changes_rounding_only_slightly():
    a = run_scene(small("normal_map"), precision="fp64").color
    b = run_scene(small("normal_map"), precision="fp16").color
    diff = np.nanmax(np.abs(a - b))
    assert 0 < diff < 0.02


def test_defines_reach_the_shader():
    few = run_scene(small("steep_parallax"), defines={"STEPS": "4"})
    assert set(np.unique(few.texture_reads[few.covered])) <= {2.0, 3.0, 4.0, 5.0, 6.0}


def test_unused_samplers_are_not_loaded():
    result = run_scene(small("normal_map"))
    assert sampled_names(result.program) == {"normalBumpMap", "colorMap"}


def test_depth_written_by_shader_differs_from_window_z():
    plain = run_scene(small("steep_parallax"))
    written = run_scene(small("steep_parallax_depth"))
    assert "depth" in written.program.outputs and "depth" not in plain.program.outputs
    both = written.covered
    assert (written.depth[both] >= plain.depth[both] - 1e-6).all()  # hits lie below the surface
    assert (written.depth[both] > plain.depth[both] + 1e-5).mean() > 0.5


def test_scene_errors_are_located():
    scene = small("normal_map")
    bad = replace(scene, uniforms={**scene.uniforms, "nosuch": 1.0})
    with pytest.raises(SmcheckError) as info:
        run_scene(bad)
    (diag,) = [d for d in info.value.diagnostics if d.severity == "error"]
    assert "nosuch" in diag.message and diag.span.file.endswith("normal_map.toml")


def test_unknown_precision_is_an_error():
    with pytest.raises(SmcheckError, match="unknown precision"):
        run_scene(small("normal_map"), precision="fp8")
