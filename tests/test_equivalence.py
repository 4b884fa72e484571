"""The CPU interpreter against the GPU (llvmpipe), and the ps_2_0 fallback against the native loop.

docs/equivalence.md states what is compared, the tolerances and why, and the measured numbers.
Scenes run at 128x128 (the fallback comparison at 256x256) to keep the suite quick.  A pixel that
differs by more than 1/255 must be *explained*; the test prints every explanation and fails on any
pixel it cannot explain.  Failing comparisons save both images and their difference under
tests/artifacts/<test name>/.
"""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from smcheck.backends import sampler
from smcheck.compare import ONE_LSB, compare_images, difference_image, save_png
from smcheck.gpu.render import render_scene
from smcheck.scene.run import run_scene, with_resolution
from smcheck.scene.schema import load_scene

pytestmark = pytest.mark.gpu

ROOT = Path(__file__).resolve().parent.parent
SCENES = sorted((ROOT / "shaders" / "scenes").glob("*.toml"))
ARTIFACTS = Path(__file__).parent / "artifacts"
SIZE = 256
MIN_AGREEMENT = 0.999  # share of covered pixels within 1/255
TIE_DELTA = 1e-4  # texel perturbation for the near-tie check: 2.5x the largest CPU/GPU texel gap
DEPTH_TOLERANCE = 4e-7  # window depth: a few float32 ulps at 0.5..1 (ulp 6e-8)


def save_artifacts(name: str, a: np.ndarray, b: np.ndarray) -> Path:
    folder = ARTIFACTS / re.sub(r"[^\w.-]+", "_", name)
    folder.mkdir(parents=True, exist_ok=True)
    save_png(folder / "interpreter.png", a)
    save_png(folder / "gpu.png", b)
    save_png(folder / "difference.png", difference_image(a, b))
    return folder


def over_lsb(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Pixels covered in both images with some channel more than 1/255 apart."""
    diff = np.abs(a - b)
    return np.where(np.isnan(diff), 0.0, diff).max(axis=-1) > ONE_LSB * 1.0001


def tie_sensitive(scene, **run_args) -> tuple[np.ndarray, tuple]:
    """Pixels whose result moves by more than 1/255 when every texel read is shifted by +-TIE_DELTA:
    a comparison in the shader (march stop, binary-search side) was within TIE_DELTA of flipping.
    Returns the mask and the two runs (their texture-read counts show the steps taken)."""
    original = sampler.Texture.sample
    runs = []
    try:
        for delta in (TIE_DELTA, -TIE_DELTA):
            sampler.Texture.sample = lambda self, *a, _d=np.float32(delta), **k: original(self, *a, **k) + _d
            runs.append(run_scene(scene, **run_args))
    finally:
        sampler.Texture.sample = original
    return over_lsb(runs[0].color, runs[1].color), tuple(runs)


def explain(scene, cpu, gpu, bad: np.ndarray, **run_args) -> tuple[np.ndarray, list[str]]:
    """Which of the ``bad`` pixels are near-ties (a quad-mate counts: its value feeds the quad's
    texture LOD), with one line per explained pixel."""
    sensitive, (up, down) = tie_sensitive(scene, **run_args)
    h, w = sensitive.shape
    quad_sensitive = sensitive[: h - h % 2, : w - w % 2].reshape(h // 2, 2, w // 2, 2).any(axis=(1, 3))
    grown = sensitive.copy()
    grown[: h - h % 2, : w - w % 2] |= np.repeat(np.repeat(quad_sensitive, 2, 0), 2, 1)
    explained = bad & grown
    lines = []
    for y, x in zip(*np.nonzero(explained)):
        d = float(np.nanmax(np.abs(cpu.color[y, x] - gpu.color[y, x])))
        steps = f"texture reads {int(cpu.texture_reads[y, x])} (+delta {int(up.texture_reads[y, x])}, -delta {int(down.texture_reads[y, x])})"
        where = "its quad-mate" if not sensitive[y, x] else "this pixel"
        lines.append(f"  ({y},{x}) |d| {d * 255:.1f}/255: near-tie in {where}, {steps}")
    return explained, lines


@pytest.mark.parametrize("scene_path", SCENES, ids=lambda p: p.stem)
def test_interpreter_matches_gpu(scene_path, request):
    """Every shipped scene: interpreter (at fp32, llvmpipe's precision) vs llvmpipe."""
    scene = with_resolution(load_scene(scene_path), SIZE)
    cpu = run_scene(scene, precision="fp32")
    gpu = render_scene(scene)
    result = compare_images(cpu.color, gpu.color)
    assert result.coverage_mismatch == 0
    bad = over_lsb(cpu.color, gpu.color)
    explained, lines = explain(scene, cpu, gpu, bad, precision="fp32")
    unexplained = int((bad & ~explained).sum())
    agreement = 1 - bad.sum() / result.pixels
    print(f"\n{scene_path.stem}: {result.pixels} px, within 1/255 {agreement * 100:.3f}%, max {result.max_abs * 255:.2f}/255, "
          f"PSNR {result.psnr_db:.1f} dB; {int(bad.sum())} over 1/255, {int(explained.sum())} explained")
    print("\n".join(lines))
    if unexplained or agreement < MIN_AGREEMENT:
        folder = save_artifacts(request.node.name, cpu.color, gpu.color)
        pytest.fail(f"{scene_path.stem}: {unexplained} unexplained pixels over 1/255, agreement {agreement:.4%}; images in {folder}")


@pytest.mark.parametrize("scene_path", [p for p in SCENES if "ps_2" in p.read_text()], ids=lambda p: p.stem)
def test_profile_precision_stays_close_to_gpu(scene_path, request):
    """ps_2_x scenes at their own fp24: differences over 1/255 must vanish at fp32 (rounding) or be
    near-ties."""
    scene = with_resolution(load_scene(scene_path), SIZE)
    cpu24 = run_scene(scene)
    assert cpu24.precision == "fp24"
    gpu = render_scene(scene)
    bad = over_lsb(cpu24.color, gpu.color)
    rounding = bad & ~over_lsb(run_scene(scene, precision="fp32").color, gpu.color)
    ties, _ = explain(scene, cpu24, gpu, bad & ~rounding)
    unexplained = int((bad & ~rounding & ~ties).sum())
    print(f"\n{scene_path.stem} fp24: {int(bad.sum())} px over 1/255 of {int(cpu24.covered.sum())}: "
          f"{int(rounding.sum())} vanish at fp32, {int(ties.sum())} near-ties, {unexplained} unexplained")
    if unexplained:
        folder = save_artifacts(request.node.name, cpu24.color, gpu.color)
        pytest.fail(f"{unexplained} unexplained pixels; images in {folder}")


def fallback_and_loop(size: int, filter: str | None = None):
    fallback = with_resolution(load_scene(ROOT / "shaders/scenes/steep_parallax_fallback.toml"), size)
    loop = with_resolution(load_scene(ROOT / "shaders/scenes/steep_parallax.toml"), size)
    if filter is not None:
        def refilter(s):
            return replace(s, textures={k: replace(t, filter=filter) for k, t in s.textures.items()})
        fallback, loop = refilter(fallback), refilter(loop)
    return fallback, loop


def test_emulated_fallback_matches_native_loop_at_equal_steps(request):
    """ps20 fallback in the interpreter (ps_2_0 mode, fp24) vs ps30 loop on the GPU with the
    fallback's STEPS.  Textures are sampled without mipmaps here: the two shaders choose MIP levels
    differently by design (ps_2_0 has no texldl, so the fallback uses the implicit LOD of the
    marched uv; the loop uses an explicit LOD of texCoord), which the second print shows."""
    fallback, loop = fallback_and_loop(256, "linear")
    steps = fallback.defines["STEPS"]
    cpu = run_scene(fallback)
    assert (cpu.profile, cpu.precision) == ("ps_2_0", "fp24")
    assert not any(type(i).__name__ == "Loop" for i in cpu.program.body.items), "ps_2_0 program must be unrolled"
    gpu = render_scene(loop, defines={"STEPS": steps})
    result = compare_images(cpu.color, gpu.color)
    print(f"\nfallback (interp, ps_2_0 fp24) vs loop (GPU, STEPS={steps}), no mipmaps: PSNR {result.psnr_db:.1f} dB, "
          f"within 1/255 {(1 - result.frac_over_1_255) * 100:.2f}%")
    mip_fallback, mip_loop = fallback_and_loop(256)
    trilinear = compare_images(run_scene(mip_fallback).color, render_scene(mip_loop, defines={"STEPS": steps}).color)
    print(f"same with the scenes' trilinear mipmaps (LOD choice differs): PSNR {trilinear.psnr_db:.1f} dB")
    if result.psnr_db < 40:
        folder = save_artifacts(request.node.name, cpu.color, gpu.color)
        pytest.fail(f"PSNR {result.psnr_db:.1f} dB < 40; images in {folder}")


def test_fallback_gap_to_the_real_dynamic_loop():
    """At the real step counts (mix(60, 10, V.z) on ps_3_0) the fallback's 11 steps are coarser:
    print the gap; it must still be a picture of the same surface (PSNR > 20 dB)."""
    fallback, loop = fallback_and_loop(256)
    result = compare_images(run_scene(fallback).color, render_scene(loop).color)
    print(f"\nfallback (11 steps) vs ps30 dynamic loop (10..60 steps): PSNR {result.psnr_db:.1f} dB, "
          f"over 1/255 {result.frac_over_1_255 * 100:.1f}%")
    assert 20 < result.psnr_db < 60  # different step counts must show, but not a different picture


def test_depth_of_steep_parallax_depth_matches_gpu(request):
    """gl_FragDepth of ps30/steep_parallax_depth.frag: interpreter vs GPU's 32-bit float depth."""
    scene = with_resolution(load_scene(ROOT / "shaders/scenes/steep_parallax_depth.toml"), SIZE)
    cpu = run_scene(scene)
    gpu = render_scene(scene)
    both = ~np.isnan(cpu.depth) & ~np.isnan(gpu.depth)
    diff = np.abs(cpu.depth - gpu.depth)
    bad = both & (diff > DEPTH_TOLERANCE)
    sensitive, _ = tie_sensitive(scene)
    print(f"\ndepth: {int(both.sum())} px, max |d| {np.nanmax(diff[both]):.3g}, "
          f"{int(bad.sum())} over {DEPTH_TOLERANCE:g}, of which near-ties {int((bad & sensitive).sum())}")
    assert not (cpu.depth[both] == cpu.depth[both][0]).all(), "depth should vary over the quad"
    if (bad & ~sensitive).any() or bad.mean() > 1 - MIN_AGREEMENT:
        to_rgba = lambda d: np.repeat(d[..., None], 4, -1)
        folder = save_artifacts(request.node.name, to_rgba(cpu.depth), to_rgba(gpu.depth))
        pytest.fail(f"depth differs at {int(bad.sum())} pixels; images in {folder}")


ALBEDO_ONLY = """#version 120
uniform sampler2D colorMap;
varying vec2 texCoord;
void main() { gl_FragColor = texture2D(colorMap, texCoord); }
"""

DERIVATIVES = """#version 330
in vec2 texCoord;
layout(location = 0) out vec4 fragColor;
void main() {
    float f = gl_FragCoord.x * gl_FragCoord.y;  // dFdx(f) = y: the row tells fine from coarse
    fragColor = vec4(dFdx(f) / 64.0, dFdy(f) / 64.0, dFdx(texCoord.x * texCoord.y) * 64.0, 1.0);
}
"""


def small_scene(tmp_path, source: str, size: int = 64, **texture_changes):
    """normal_map.toml's view with a probe shader (ps_3_0) and only the textures it samples."""
    shader = tmp_path / "probe.frag"
    shader.write_text(source)
    scene = with_resolution(load_scene(ROOT / "shaders/scenes/normal_map.toml"), size)
    spec = replace(scene.textures["colorMap"], **texture_changes)
    textures = {"colorMap": spec} if "colorMap" in source else {}
    return replace(scene, shader_path=shader, profile="ps_3_0", textures=textures, uniforms={},
                   varyings={"texCoord": "texcoord"})


def test_unorm8_conversion_matches_gpu_bit_for_bit(tmp_path):
    """NEAREST texels: the interpreter reads byte * float32(1/255), exactly as llvmpipe does."""
    scene = small_scene(tmp_path, ALBEDO_ONLY, filter="nearest")
    cpu, gpu = run_scene(scene, precision="fp32"), render_scene(scene)
    both = ~np.isnan(cpu.color[..., 0]) & ~np.isnan(gpu.color[..., 0])
    np.testing.assert_array_equal(cpu.color[both], gpu.color[both])
    values = np.unique(gpu.color[both][:, :3])
    assert values.size > 20  # many byte values were exercised
    assert np.isin(values, np.arange(256, dtype=np.float32) * np.float32(1 / 255)).all()


def test_dfdx_is_fine_like_llvmpipe(tmp_path):
    """dFdx(x*y) = y of the pixel's own row on llvmpipe (fine); the interpreter computes the same."""
    scene = small_scene(tmp_path, DERIVATIVES, size=32)
    cpu, gpu = run_scene(scene, precision="fp32"), render_scene(scene)
    both = ~np.isnan(cpu.color[..., 0]) & ~np.isnan(gpu.color[..., 0])
    rows = np.nonzero(both)[0]
    window_y = scene.height - 1 - rows + 0.5
    np.testing.assert_array_equal(gpu.color[both][:, 0] * 64, window_y)  # fine: own row, not the quad's
    np.testing.assert_allclose(cpu.color[both][:, :3], gpu.color[both][:, :3], rtol=2e-5, atol=1e-6)  # channel 2: a cancelling difference x64


def test_implicit_lod_matches_gpu(tmp_path):
    """texture2D with trilinear mipmaps: llvmpipe's per-quad LOD with its fast log2."""
    scene = small_scene(tmp_path, ALBEDO_ONLY, size=128)
    cpu, gpu = run_scene(scene, precision="fp32"), render_scene(scene)
    result = compare_images(cpu.color, gpu.color)
    assert result.max_abs < 1e-4, result.worst[:2]
