"""The numerical stability guarantees of the shipped shaders (smcheck/tools/stress.py, docs/stability.md).

Probes of 16 quads (64 lanes) each, as ``smcheck stress`` runs them: the file takes a few seconds.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from smcheck.tools import stress

QUADS = stress.DEFAULT_QUADS  # the same lanes as `smcheck stress`


@pytest.fixture(scope="module")
def targets():
    return {t.name: t for t in stress.load_targets()}


@pytest.fixture(scope="module")
def view_results(targets):
    """Every shader, the view / light / uv / lod families, every mode against fp64."""
    results = []
    for target in targets.values():
        results += stress.stress_target(target, ("view", "light", "uv", "lod"), stress.MODES, QUADS)
    return results


def test_every_shipped_shader_and_mode_is_probed(targets, view_results):
    shipped = {t.name for t in targets.values() if t.shipped}
    assert len(shipped) == len(stress.shipped_scenes())
    seen = {(r.shader, r.mode) for r in view_results if r.family == "view"}
    assert seen >= {(s, m) for s in shipped for m in (*stress.MODES, stress.REFERENCE)}
    grazing = [r for r in view_results if r.family == "view" and r.x == min(stress.NV_SWEEP)]
    assert grazing and min(stress.NV_SWEEP) <= 1e-4


def test_no_nan_or_inf_for_any_valid_view(view_results):
    valid = [r for r in view_results if r.valid and r.shipped]
    assert len(valid) > 1000
    broken = [f"{r.shader} {r.mode} {r.case}: {r.nonfinite}" for r in valid if r.nonfinite]
    assert broken == []


def test_invalid_views_are_reported_not_hidden(view_results):
    """N·V = 0 divides by zero in the marches. The sampler reads a defined texel for the infinite
    uv, so the colour is finite: the suite must still see the inf in the texture coordinates."""
    tangent = [r for r in view_results if r.shader == "ps30/steep_parallax" and r.case.startswith("N·V=0 ")]
    assert {r.mode for r in tangent} == {stress.REFERENCE, *stress.MODES}
    assert all(r.inf_coord_lanes == r.lanes and r.reference_coord_lanes == r.lanes for r in tangent)
    assert {r.failure_mode for r in tangent} == {"division by N·V: inf coordinate clamped to 2^24 texels (hardware-like)"}
    rows = stress.case_rows(tangent)  # listed without --all
    assert len(rows) == 1 and rows[0][stress.TABLE_HEADER.index("NaN/inf uv 64/32/24/16")] == "64/64/64/64"
    # every invalid view is named, none passes as 'stable'; offset limiting has no division
    invalid = [r for r in view_results if not r.valid]
    assert invalid and all(r.failure_mode != "stable" for r in invalid)
    welsh = [r for r in view_results if r.shader == "ps20/parallax_offset_limit" and r.case.startswith("N·V=0 ")]
    assert all(not r.anomalous and r.failure_mode == "invalid input, finite output" for r in welsh)


def test_offset_limiting_is_bounded_while_plain_parallax_grows(view_results, targets):
    bump = targets["ps20/parallax_offset_limit"].bump_scale
    max_height = 1.0

    def offsets(shader):
        rows = [r for r in view_results if r.shader == shader and r.family == "view" and r.valid
                and r.mode == stress.REFERENCE and not r.boundary]
        return [r.max_offset for r in sorted(rows, key=lambda r: -r.x)]  # normal -> grazing

    welsh, scaled, plain = (offsets(s) for s in ("ps20/parallax_offset_limit", "ps20/parallax_nv_scaled",
                                                 "variant/plain_parallax"))
    assert max(welsh) <= bump * max_height and max(welsh) <= bump / 2 + 1e-9
    assert max(scaled) <= bump / 2
    assert welsh[-1] > 0.9 * bump / 2 * math.sqrt(1 - min(stress.NV_SWEEP) ** 2) * 0.9  # it does shift
    assert plain == sorted(plain) and plain[-1] > 1000 * bump  # grows as 1/N·V without limit


def test_precision_losses_stay_within_the_documented_bounds(view_results):
    assert stress.bound_violations(view_results) == []


def test_the_modes_really_round(view_results):
    """fp16 > fp24 > fp32 errors on the plain normal map: the bounds are not vacuous."""
    worst = {m: max(r.max_error for r in view_results if r.shader == "ps20/normal_map" and r.mode == m
                    and r.family == "view" and r.valid) for m in stress.MODES}
    assert worst["fp16"] > worst["fp24"] > worst["fp32"] > 0


def test_recording_texture_sees_what_the_sampler_hides(targets):
    """A NaN / inf coordinate reads a finite texel; the recorder still marks its lane, and a
    narrowed fetch (fewer lanes than the run) is counted."""
    texture = targets["ps20/normal_map"].textures["colorMap"]
    recorder = stress.RecordingTexture(texture, 4)
    coords = np.array([[0.5, np.nan, np.inf, 0.25], [0.5, 0.5, 0.5, 0.25]], np.float32)
    texels = recorder.sample(coords, lod=np.zeros(4, np.float32))
    assert np.isfinite(texels).all()
    assert recorder.nan_lanes.tolist() == [False, True, False, False]
    assert recorder.inf_lanes.tolist() == [False, False, True, False]
    recorder.sample(coords[:, :2], lod=np.zeros(2, np.float32))
    recorder.sample(coords[:, :1], lod=np.zeros(1, np.float32))
    assert recorder.narrow_nonfinite == 1


def test_invalid_probes_run_alone():
    probes = stress.probes_for("view", ())
    groups = stress.grouped_runs(probes)
    assert all(len(g) == 1 for g in groups if not g[0].valid)
    assert sum(len(g) for g in groups) == len(probes) and max(len(g) for g in groups) > 1


def test_bound_checker_flags_a_nan_and_a_large_error():
    base = dict(shader="ps20/normal_map", shipped=True, family="view", case="N·V=0.5", x=0.5, valid=True,
                mode="fp32", lanes=16, boundary=False, max_error=0.0, p99_error=0.0, over_1_255=0.0,
                nonfinite=0, reference_nonfinite=0, limit_lanes=0, max_offset=0.0, uv_error_texels=0.0)
    assert stress.bound_violations([stress.CaseResult(**base)]) == []
    assert len(stress.bound_violations([stress.CaseResult(**{**base, "nonfinite": 3})])) == 1
    assert len(stress.bound_violations([stress.CaseResult(**{**base, "max_error": 0.1})])) == 1
    # a NaN the sampler absorbed is still a defect for a valid input
    assert len(stress.bound_violations([stress.CaseResult(**{**base, "nan_coord_lanes": 2})])) == 1
    assert len(stress.bound_violations([stress.CaseResult(**{**base, "narrow_nonfinite": 1})])) == 1


def test_fp16_uv_quantisation_is_named(view_results):
    far = [r for r in view_results if r.shader == "ps20/normal_map" and r.family == "uv" and r.x == max(stress.UV_OFFSETS)]
    by_mode = {r.mode: r for r in far}
    assert by_mode["fp16"].failure_mode == "fp16 UV quantisation above 2^11 texels"
    assert by_mode["fp16"].uv_error_texels >= 1
    near = [r for r in view_results if r.shader == "ps20/normal_map" and r.family == "uv" and r.x == 0 and r.mode == "fp32"]
    assert near[0].uv_error_texels < 1e-3


def test_steep_parallax_undersampling_at_grazing_is_named(view_results):
    rows = [r for r in view_results if r.shader == "ps30/steep_parallax" and r.family == "view"
            and r.x == 1e-3 and r.mode == stress.REFERENCE]
    assert rows[0].failure_mode == "steep parallax step count saturates at grazing angles"


def test_nan_and_inf_uniforms_are_reported_not_a_crash(targets):
    results = stress.stress_target(targets["ps30/steep_parallax"], ("uniform",), ("fp32",), QUADS)
    by_case = {(r.case, r.mode): r for r in results}
    nan_bump = by_case[("bumpScale=NaN", "fp32")]  # NaN uv: the sampler reads where coordinate 0 lands
    assert nan_bump.nonfinite == 0 and nan_bump.nan_coord_lanes == nan_bump.lanes
    assert nan_bump.failure_mode == "non-finite uniform absorbed by the sampler"
    ambient = by_case[("ambient=NaN", "fp32")]  # no texture between it and the colour
    assert ambient.nonfinite == ambient.lanes and ambient.failure_mode == "non-finite uniform propagates"
    size = by_case[("normalBumpMapSize=+Inf", "fp32")]  # log2(inf) -> LOD clamps to the last level
    assert size.nonfinite == 0 and not size.nonfinite_coords and size.failure_mode == "non-finite uniform absorbed"
    assert all(not r.valid for r in results)
    assert all(r.failure_mode != "stable" for r in results if "Inf" in r.case or "NaN" in r.case)
    assert stress.summary(results)["ps30/steep_parallax"]["fp32"]["invalid_nonfinite_coords"] >= 3 * nan_bump.lanes


def test_zero_vectors_follow_d3d_nrm(targets):
    """D3D nrm(0) = 0: a zero light leaves only ambient (finite); a zero eye vector then divides 0 / 0
    into the march's uv, which the sampler reads as coordinate 0."""
    lit = stress.stress_target(targets["ps20/normal_map"], ("degenerate",), ("fp32",), QUADS)
    zero_light = [r for r in lit if r.case == "zero light (tsL=0)"]
    assert all(r.nonfinite == 0 for r in zero_light)
    marched = stress.stress_target(targets["ps30/steep_parallax"], ("degenerate",), (), QUADS)
    zero_eye = [r for r in marched if r.case.startswith("eye at the surface point")]
    assert zero_eye[0].mode == stress.REFERENCE and zero_eye[0].nan_coord_lanes == zero_eye[0].lanes
    assert zero_eye[0].failure_mode == "normalize of a zero vector: NaN coordinate read texel 0 (hardware-like)"


def _cli(argv):
    from smcheck.cli import main

    return main(["stress", *argv])


def test_cli_writes_json_and_exit_codes(capsys):
    assert _cli(["--shader", "normal_map", "--family", "uniform", "--quads", "2", "--json", "-"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["violations"] == [] and report["cases"]
    assert {c["case"] for c in report["cases"]} >= {"ambient=NaN", "lightColor=+Inf"}
    assert _cli(["--quads", "0"]) == 2
    assert _cli(["--family", "sideways"]) == 2


def test_cli_ends_with_a_summary_and_a_verdict(capsys):
    assert _cli(["--shader", "normal_map", "--family", "uniform", "--quads", "2"]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert out[-1].startswith("stress: PASS: every documented guarantee holds over")
    assert out[0].startswith("shader") and max(len(line) for line in out) < 160
    assert _cli(["--shader", "normal_map", "--family", "uniform", "--quads", "2", "--all"]) == 0
    assert len(capsys.readouterr().out.splitlines()) > len(out)
