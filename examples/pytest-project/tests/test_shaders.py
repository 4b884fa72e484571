"""A project's own shader tests with smcheck's pytest plugin (loaded by its pytest11 entry point
once smcheck is installed)."""

from pathlib import Path

import smcheck
from smcheck.pytest_plugin import assert_equivalent, assert_fits

SHADERS = Path(__file__).resolve().parent.parent / "shaders"


def test_tint_fits_ps_2_0():
    assert_fits(SHADERS / "tint.frag", "ps_2_0")


def test_the_cpu_draws_what_the_gpu_draws(smcheck_assert):
    scene = SHADERS / "tint.toml"
    smcheck_assert.equivalent(smcheck.run(scene), smcheck.render(scene), min_psnr=35.0, min_within=0.95)


def test_ps_3_0_and_ps_2_0_draw_alike():
    scene = SHADERS / "tint.toml"
    metrics = assert_equivalent(smcheck.run(scene, "ps_3_0"), smcheck.run(scene, "ps_2_0"), min_psnr=40.0)
    assert metrics.pixels > 0
