"""``smcheck equiv``: does the emulated fallback draw what the native loop draws?  One verdict.

The two sides of the project's question, on one loop scene (a ps_3_0 shader):

* **native**: the GPU renders the scene's shader as written (``gpu.render.render_scene``);
* **emulated**: the interpreter runs the fallback with the fallback profile's semantics
  (unrolled, if-converted, fp24 for ps_2_x: ``scene.run.run_scene`` with ``budget="enforce"``,
  so a fallback that does not fit is an error).  The fallback is ``--fallback FILE`` or, by
  default, the one ``smcheck fallback`` derives (``fallback.derive_fallback``).

Reported separately (:class:`Verdict`): colour with the scene's texture filtering and at MIP
level 0 (``filter = "linear"``, which removes the LOD-rule difference: ps_2_0 takes the implicit
LOD of the marched coordinate, the loop an explicit one; docs/equivalence.md), as PSNR and the
share of pixels within 1/255; the march itself, when both shaders can write their hit
(``SMCHECK_HIT_OUTPUT``: hit uv in texels of the largest texture, and the hit height); and why
each pixel over 1/255 differs: *LOD rule* (within 1/255 at level 0), *march* (the hit moved by
half a texel or more: a different step count or a near-tie), else *precision* (fp24 against the
GPU's fp32, and anything else).  The gates (``--min-psnr``, ``--min-within``,
``--max-hit-texels``) apply to the level-0 colour and to the hit.
"""

from __future__ import annotations

import tempfile
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Mapping

import numpy as np

from smcheck.compare import ONE_LSB, Comparison, compare_images

HIT_DEFINE = "SMCHECK_HIT_OUTPUT"
MARCH_TEXELS = 0.5  # a hit this far off (in texels) is a different march, not rounding


@dataclass
class Gates:
    min_psnr: float | None = None  # dB, level-0 colour
    min_within: float | None = None  # share of pixels within 1/255, level-0 colour, 0..1
    max_hit_texels: float | None = None  # largest hit uv difference


@dataclass
class HitAgreement:
    max_texels: float
    mean_texels: float
    max_height: float
    within_half_texel: float  # share of pixels


@dataclass
class Verdict:
    scene: str
    fallback: str  # the file, or "derived (trips ...)"
    profile: str
    colour: Comparison  # the scene's filtering
    level0: Comparison  # MIP level 0
    hit: HitAgreement | None
    reasons: dict[str, int] = field(default_factory=dict)  # pixels over 1/255 by cause
    failures: list[str] = field(default_factory=list)
    emulated: np.ndarray | None = None  # colour images, for the diff picture
    native: np.ndarray | None = None

    @property
    def passed(self) -> bool:
        return not self.failures


def level0(scene):
    """The scene sampling MIP level 0 only (bilinear)."""
    return replace(scene, textures={n: replace(t, filter="linear") if t.needs_mipmaps else t for n, t in scene.textures.items()})


def judge(scene, profile: str = "ps_2_0", fallback_path: str | Path | None = None,
          defines: Mapping[str, str] | None = None, gates: Gates | None = None) -> Verdict:
    """The verdict on ``scene``'s loop against its fallback (module docstring)."""
    gates = gates or Gates()
    defines = dict(defines or {})
    with tempfile.TemporaryDirectory() as scratch:
        fallback, fallback_hit, name = _fallback_files(scene, profile, fallback_path, defines, Path(scratch))
        emulated_scene = _without_unused_uniforms(scene, fallback, defines)
        colour = _pair(scene, emulated_scene, fallback, profile, defines)
        flat = _pair(level0(scene), level0(emulated_scene), fallback, profile, defines)
        hit = None
        if fallback_hit is not None:
            hit_defines = {**defines, HIT_DEFINE: "1"}
            emulated_hit, native_hit = _pair(scene, emulated_scene, fallback_hit, profile, hit_defines)
            hit = _hit_agreement(emulated_hit, native_hit, _texel_scale(scene))
    verdict = Verdict(str(scene.path), name, profile, compare_images(*colour), compare_images(*flat), None,
                      emulated=colour[0], native=colour[1])
    verdict.hit = hit[0] if hit else None
    verdict.reasons = _reasons(colour, flat, hit[1] if hit else None)
    verdict.failures = _failures(verdict, gates)
    return verdict


def _fallback_files(scene, profile, fallback_path, defines, scratch: Path):
    """(fallback, its hit-output build or None, display name)."""
    original = Path(scene.shader_path).read_text(encoding="utf-8")
    if fallback_path is not None:
        text = Path(fallback_path).read_text(encoding="utf-8")
        both = HIT_DEFINE in text and HIT_DEFINE in original
        return Path(fallback_path), Path(fallback_path) if both else None, str(fallback_path)
    from smcheck.fallback import derive_fallback

    defines = {**scene.defines, **defines}
    derived = derive_fallback(scene.shader_path, profile, defines, scene=scene)
    path = scratch / f"{Path(scene.shader_path).stem}.fallback.frag"
    path.write_text(derived.text, encoding="utf-8")
    trips = ", ".join(f"{k.name} {k.value}" for k in derived.knobs)
    hit_path = None
    if HIT_DEFINE in original:
        with_hit = derive_fallback(scene.shader_path, profile, {**defines, HIT_DEFINE: "1"},
                                   values=[k.value for k in derived.knobs])
        hit_path = scratch / f"{Path(scene.shader_path).stem}.fallback_hit.frag"
        hit_path.write_text(with_hit.text, encoding="utf-8")
    return path, hit_path, f"derived by smcheck fallback ({trips})"


def _without_unused_uniforms(scene, fallback: Path, defines):
    """The scene for the fallback: uniforms it does not declare are left out (it has no use for
    them; the loop's explicit-LOD texture sizes, say)."""
    from smcheck.frontend.load import load_shader, shader_interface

    frontend = load_shader(fallback, {**scene.defines, **defines})
    if not frontend.ok:
        return scene
    declared = shader_interface(frontend.unit)[0]
    return replace(scene, uniforms={k: v for k, v in scene.uniforms.items() if k in declared})


def _pair(native_scene, emulated_scene, fallback: Path, profile: str, defines):
    """(emulated, native) colour images."""
    from smcheck.gpu.render import render_scene
    from smcheck.scene.run import run_scene

    emulated = run_scene(emulated_scene, profile=profile, shader_override=fallback, defines=defines,
                         budget="enforce").color
    native = render_scene(native_scene, defines=defines).color
    return emulated, native


def _texel_scale(scene) -> float:
    return float(max((t.size for t in scene.textures.values()), default=1))


def _hit_agreement(emulated: np.ndarray, native: np.ndarray, texels: float):
    both = ~np.isnan(emulated).any(axis=-1) & ~np.isnan(native).any(axis=-1)
    uv = np.linalg.norm(emulated[..., :2].astype(np.float64) - native[..., :2], axis=-1) * texels
    height = np.abs(emulated[..., 2].astype(np.float64) - native[..., 2])
    if not both.any():
        return HitAgreement(0.0, 0.0, 0.0, 1.0), np.zeros(both.shape, bool)
    moved = both & (uv >= MARCH_TEXELS)
    agreement = HitAgreement(float(uv[both].max()), float(uv[both].mean()), float(height[both].max()),
                             float(1.0 - moved.sum() / both.sum()))
    return agreement, moved


def _over_lsb(pair) -> np.ndarray:
    a, b = (np.asarray(x, np.float64) for x in pair)
    with np.errstate(invalid="ignore"):
        diff = np.nan_to_num(np.abs(a - b), nan=0.0).max(axis=-1)
    return diff > ONE_LSB * 1.0001


def _reasons(colour, flat, moved) -> dict[str, int]:
    over = _over_lsb(colour)
    lod = over & ~_over_lsb(flat)
    march = over & ~lod & (moved if moved is not None else np.zeros_like(over))
    rest = over & ~lod & ~march
    return {"LOD rule": int(lod.sum()), "march": int(march.sum()), "precision or other": int(rest.sum())}


def _failures(verdict: Verdict, gates: Gates) -> list[str]:
    failures = []
    flat = verdict.level0
    if gates.min_psnr is not None and not flat.psnr_db >= gates.min_psnr:
        failures.append(f"PSNR at MIP level 0 {flat.psnr_db:.1f} dB < --min-psnr {gates.min_psnr:g}")
    within = 1.0 - flat.frac_over_1_255
    if gates.min_within is not None and not within >= gates.min_within:
        failures.append(f"within 1/255 at MIP level 0 {within * 100:.2f} % < --min-within {gates.min_within * 100:g} %")
    if gates.max_hit_texels is not None:
        if verdict.hit is None:
            failures.append(f"--max-hit-texels: the shaders have no {HIT_DEFINE} output to compare")
        elif not verdict.hit.max_texels <= gates.max_hit_texels:
            failures.append(f"hit uv off by {verdict.hit.max_texels:.3g} texels > --max-hit-texels {gates.max_hit_texels:g}")
    if flat.coverage_mismatch:
        failures.append(f"coverage differs at {flat.coverage_mismatch} pixels")
    return failures


# ---------------------------------------------------------------- reports
def report_lines(verdict: Verdict) -> list[str]:
    lines = [f"{verdict.scene}: native loop (GPU, as written) vs emulated fallback (interpreter, {verdict.profile}): "
             f"{verdict.fallback}"]
    for label, result in (("colour, scene filtering", verdict.colour), ("colour, MIP level 0", verdict.level0)):
        lines.append(f"  {label}: PSNR {result.psnr_db:.1f} dB, within 1/255 {(1 - result.frac_over_1_255) * 100:.2f} %, "
                     f"max {result.max_abs * 255:.1f}/255 over {result.pixels} pixels")
    if verdict.hit is not None:
        hit = verdict.hit
        lines.append(f"  march (hit output): uv max {hit.max_texels:.3g} texels, mean {hit.mean_texels:.3g}; height max "
                     f"{hit.max_height:.3g}; {hit.within_half_texel * 100:.2f} % of pixels within half a texel")
    else:
        lines.append(f"  march: not compared (the shaders have no {HIT_DEFINE} output)")
    causes = ", ".join(f"{why} {n}" for why, n in verdict.reasons.items())
    lines.append(f"  pixels over 1/255 with the scene's filtering, by cause: {causes}")
    lines += [f"  FAIL: {f}" for f in verdict.failures] or ["  pass (gates at MIP level 0 and on the hit)"]
    return lines


def to_json(verdict: Verdict) -> dict:
    def metrics(result: Comparison) -> dict:
        return {"psnr_db": result.psnr_db, "within_1_255": 1.0 - result.frac_over_1_255, "max_abs": result.max_abs,
                "pixels": result.pixels, "coverage_mismatch": result.coverage_mismatch}

    hit = verdict.hit
    return {
        "scene": verdict.scene, "fallback": verdict.fallback, "profile": verdict.profile,
        "colour": metrics(verdict.colour), "colour_level0": metrics(verdict.level0),
        "hit": None if hit is None else {"max_texels": hit.max_texels, "mean_texels": hit.mean_texels,
                                         "max_height": hit.max_height, "within_half_texel": hit.within_half_texel},
        "over_1_255_by_cause": verdict.reasons, "failures": verdict.failures, "passed": verdict.passed,
    }
