"""smcheck bench: a smoke run at tiny resolution produces the table, JSON, Markdown and plots, and
the error metric measures distance from the reference (0 for the reference itself, > 0 for a
4-step march).  No timing assertions: the machine is shared."""

from __future__ import annotations

import argparse
import json
import math

import pytest

from smcheck.tools import bench

TINY = bench.Settings(resolution=16, frames=1, reference_steps=128, surfaces=("bricks",),
                      techniques=("steep_parallax", "pom"), gpu=False, quick=True)


@pytest.fixture(scope="module")
def report():
    return bench.run_bench(TINY)


def _rows(report, technique, knob):
    return [r for r in report["rows"] if r["technique"] == technique and r["knob"] == knob]


def test_reference_against_itself_has_no_error():
    base = bench.shipped_scene("steep_parallax.toml", 16)
    reference = bench.run_reference(base, bench.SURFACES["bricks"], 128)
    errors = bench.error_metrics(*bench.reference_as_technique(reference), reference)
    assert errors["pixels"] > 0
    assert errors["rmse"] == 0.0 and math.isinf(errors["psnr_db"])
    assert errors["hit_mean_texels"] == 0.0 and errors["hit_max_texels"] == 0.0
    assert errors["missed_share"] == 0.0


def test_a_four_step_march_is_off_the_surface(report):
    (coarse,) = _rows(report, "steep_parallax", "STEPS=4")
    (finer,) = _rows(report, "steep_parallax", "STEPS=16")
    assert coarse["rmse"] > 0 and coarse["hit_mean_texels"] > 0
    assert coarse["hit_max_texels"] >= coarse["hit_mean_texels"]
    # more steps land closer to the dense reference
    assert finer["hit_mean_texels"] < coarse["hit_mean_texels"]


def test_rows_carry_cost_counts(report):
    (dynamic,) = _rows(report, "steep_parallax", "10-60")
    (fixed,) = _rows(report, "steep_parallax", "STEPS=4")
    assert dynamic["shipped"] and dynamic["fits"] and dynamic["slots"] > 0
    # a 4-step march executes fewer instructions and texture reads than the 10-60 step loop
    assert fixed["executed_mean"] < dynamic["executed_mean"] <= dynamic["executed_max"]
    assert fixed["texture_reads_max"] <= 5 < dynamic["texture_reads_max"]
    assert dynamic["gpu_ms"] is None  # gpu=False: no timing columns


def test_miss_metric_counts_hits_beyond_the_first_solid_region():
    """A hit 2 texels past the reference's exit point along the ray is a miss; one at the exit is not."""
    import numpy as np

    base = bench.shipped_scene("relief.toml", 16)
    reference = bench.run_reference(base, bench.SURFACES["raised_text"], 128)
    colour, hit = bench.reference_as_technique(reference)
    offset = reference.ray[..., 2:4]
    direction = offset / np.linalg.norm(offset, axis=-1, keepdims=True)
    at_exit = reference.ray[..., :2] - offset * (1.0 - reference.hit[..., 3:4])
    for shift, expected in ((0.0, 0.0), (2.0, 1.0)):
        moved = hit.copy()
        moved[..., :2] = at_exit - direction * shift / reference.texels
        assert bench.error_metrics(colour, moved, reference)["missed_share"] == pytest.approx(expected)


def test_outputs_table_json_markdown_and_plots(report, tmp_path):
    text = bench.render_table(report, use_rich=False)
    assert "steep_parallax" in text.splitlines()[1] and "RMSE" in text.splitlines()[0]
    data = json.loads(bench.to_json(report))
    assert {r["knob"] for r in data["rows"] if r["technique"] == "pom"} == {"4-4", "16-16", "8-50"}
    assert data["references"]["bricks"]["steps"] == 128
    assert data["winners"]["bricks"]["rmse"]["slots"][-1]["technique"] in ("steep_parallax", "pom")
    assert "Best mean hit error within a budget, bricks" in bench.render_markdown(report)
    written = bench.write_plots(report, tmp_path)
    assert [p.name for p in written] == ["error_vs_slots.png"]  # no GPU times, so no time plot
    assert written[0].stat().st_size > 1000


def test_command_line_options(tmp_path, capsys):
    parser = argparse.ArgumentParser()
    bench.add_arguments(parser)
    out = tmp_path / "bench.json"
    args = parser.parse_args(["--quick", "--no-gpu", "--plain", "--resolution", "8", "--reference-steps", "64",
                              "--technique", "normal_map", "--json", str(out)])
    assert bench.main_bench(args) == 0
    assert "normal_map" in capsys.readouterr().out
    assert json.loads(out.read_text())["rows"][0]["technique"] == "normal_map"


def test_bad_reference_steps_is_a_diagnostic():
    parser = argparse.ArgumentParser()
    bench.add_arguments(parser)
    with pytest.raises(bench.SmcheckError, match="multiple of 64"):
        bench.settings_from_args(parser.parse_args(["--reference-steps", "100"]))


def test_bench_ends_with_a_verdict_and_fails_on_its_criteria():
    from smcheck.tools.bench import bench_problems, summary_text

    row = {"surface": "bricks", "technique": "pom", "knob": "STEPS=8", "shader": "ps30/pom.frag", "profile": "ps_3_0",
           "rmse": 0.01, "psnr_db": 40.0, "gpu_psnr_db": 55.0, "shipped": True, "fits": True, "slots": 80,
           "hit_mean_texels": 0.2}
    report = {"rows": [row]}
    assert bench_problems(report) == []
    assert summary_text(report, []).rstrip().splitlines()[-1].startswith("bench: PASS: 1 settings measured")
    broken = {"rows": [{**row, "gpu_psnr_db": 31.5}, {**row, "rmse": float("nan")}, {**row, "fits": False}]}
    problems = bench_problems(broken)
    assert len(problems) == 3 and "31.5 dB < 40 dB" in problems[0]
    assert summary_text(broken, problems).rstrip().splitlines()[-1].startswith("bench: FAIL: 3 of the bench's criteria")
