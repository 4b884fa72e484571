"""smcheck fallback: every shipped ps30 shader's derived ps_2_x fallbacks, against their goldens.

tests/golden/fallback/ is written by benchmarks/fallback_reference.py (it needs Microsoft's
compiler under Wine, which CI lacks): the GLSL and assembly of each fallback and verdicts.json
with the trip counts chosen and Microsoft's verdicts.  Here each text is derived again from the
recorded trip counts and must match; it must fit ps_2_0 per smcheck, pass glslangValidator and
render on the GPU.  The search itself runs end to end on steep_parallax through the CLI.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from smcheck.fallback import derive_fallback
from smcheck.pipeline import Source
from cliutil import smcheck

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = ROOT / "tests" / "golden" / "fallback"
PS30 = sorted((ROOT / "shaders" / "ps30").glob("*.frag"))
VERDICTS = json.loads((GOLDEN / "verdicts.json").read_text())
PROFILES = sorted({key.split(".")[1] for key in VERDICTS})  # ps_2_0 always; ps_2_a where recorded
CASES = [(shader, profile) for profile in PROFILES for shader in PS30]
LIMITS = {"ps_2_0": (64, 32), "ps_2_a": (512, 512), "ps_2_b": (512, 512)}  # ALU, TEX slots


def recorded(shader: Path, profile: str = "ps_2_0") -> dict:
    return VERDICTS[f"{shader.stem}.{profile}"]


def case_id(case) -> str:
    return f"{case[0].stem}.{case[1]}"



@pytest.fixture(scope="module")
def derived():
    """Each shipped ps30 shader's fallbacks, derived at their recorded trip counts."""
    results = {}
    for shader, profile in CASES:
        trips = [k["trips"] for k in recorded(shader, profile)["smcheck"]["knobs"]]
        results[shader.stem, profile] = derive_fallback(shader.relative_to(ROOT), profile, values=trips)
    return results


def test_every_shipped_ps30_shader_has_a_current_recorded_fallback():
    assert "ps_2_0" in PROFILES
    for shader, profile in CASES:
        entry = recorded(shader, profile)
        assert entry["source_sha256"] == hashlib.sha256(shader.read_bytes()).hexdigest(), \
            f"{shader.name} changed: run benchmarks/fallback_reference.py"
        verdict = entry["microsoft_glsl"]
        assert verdict["compiled"], f"Microsoft's compiler refused {shader.stem}'s {profile} fallback"
        alu, tex = LIMITS[profile]
        assert verdict.get("alu", verdict.get("approx_alu", 0)) <= alu and verdict.get("tex", verdict.get("approx_tex", 0)) <= tex


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_fallback_matches_its_golden_and_fits(case, derived):
    shader, profile = case
    fallback = derived[shader.stem, profile]
    assert fallback.text == (GOLDEN / f"{case_id(case)}.frag").read_text()
    assert fallback.asm() + "\n" == (GOLDEN / f"{case_id(case)}.asm").read_text()
    assert fallback.fits, f"{shader.stem}'s fallback does not fit {profile}"
    assert "#version 120" in fallback.text and "textureLod" not in fallback.text


@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_glslang_accepts_the_golden_fallback(case):
    result = subprocess.run(["glslangValidator", "-S", "frag", str(GOLDEN / f"{case_id(case)}.frag")],
                            capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stdout


@pytest.mark.gpu
@pytest.mark.parametrize("case", CASES, ids=case_id)
def test_the_gpu_renders_the_golden_fallback(case):
    from smcheck.fallback import shipped_scene_of
    from smcheck.gpu.render import render_scene
    from smcheck.scene.run import with_resolution

    scene = with_resolution(shipped_scene_of(case[0]), 64)
    scene = replace(scene, shader_path=GOLDEN / f"{case_id(case)}.frag")
    color = render_scene(scene).color
    covered = ~np.isnan(color).any(axis=-1)
    assert covered.sum() > 1000 and float(np.abs(color[covered, :3]).max()) > 0.05


def test_cli_derives_the_steep_parallax_fallback(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    frag, asm = tmp_path / "fb.frag", tmp_path / "fb.asm"
    code, out, _ = smcheck(capsys, "fallback", "shaders/ps30/steep_parallax.frag", "-o", frag, "--asm", asm,
                           "--format", "json")
    report = json.loads(out)
    assert code == 0 and report["fits"] and [k["trips"] for k in report["knobs"]] == [8]
    assert "float numSteps = 8.0;" in frag.read_text() and asm.read_text().startswith("ps_2_0")
    one_more = derive_fallback("shaders/ps30/steep_parallax.frag", "ps_2_0", values=[9])
    assert not one_more.fits, "the search must return the largest trip count that fits"


def test_step_size_follows_the_trip_count(derived):
    """numSteps (the step size's source) and the counted loop get the same N."""
    text = derived["steep_parallax_shadow", "ps_2_0"].text
    trips = [k.value for k in derived["steep_parallax_shadow", "ps_2_0"].knobs]
    assert f"float numSteps = {trips[0]}.0;" in text and f"fallbackStep < {trips[0]};" in text
    assert f"float numSteps = {trips[1]}.0;" in text and f"fallbackStep2 < {trips[1]};" in text


def test_a_break_in_a_dynamic_loop_is_a_located_error(tmp_path, capsys):
    shader = tmp_path / "b.frag"
    shader.write_text("#version 330\nuniform sampler2D m; in vec2 uv; out vec4 c;\nvoid main() { vec2 p = uv; int i = 0;\n"
                      "  while (i < int(uv.x * 9.0)) { p += 0.1; if (textureLod(m, p, 0.0).a > 0.5) break; ++i; }\n"
                      "  c = vec4(p, 0.0, 1.0); }\n")
    code, _, err = smcheck(capsys, "fallback", shader)
    column = shader.read_text().splitlines()[3].index("break") + 1
    assert code == 1 and f"{shader}:4:{column}: error: cannot derive a fallback: a break" in err


def test_fallback_refuses_ps_3_0(capsys):
    code, _, err = smcheck(capsys, "fallback", "shaders/ps30/pom.frag", "--profile", "ps_3_0")
    assert code == 2 and "invalid choice: 'ps_3_0'" in err


def test_doc_example_keeps_its_comments():
    text = derive_fallback(Source("#version 330\n// keep me\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", "k.frag")).text
    assert "// keep me" in text and "gl_FragColor = vec4(1.0);" in text and "out vec4" not in text


# ---------------------------------------------------------------- running what does not fit
@pytest.fixture
def relief32(tmp_path):
    text = (ROOT / "shaders" / "scenes" / "relief.toml").read_text()
    path = tmp_path / "relief.toml"
    path.write_text(text.replace("resolution = [512, 512]", "resolution = [32, 32]"))
    assert "[32, 32]" in path.read_text()
    return path


def test_running_a_program_that_does_not_fit_is_an_error(relief32, capsys):
    code, out, err = smcheck(capsys, "run", relief32, "--profile", "ps_2_0")
    assert code == 1 and not out
    assert "error: too many arithmetic instruction slots: 156 > 64 (ps_2_0)" in err
    assert "relief.frag does not fit ps_2_0, so it cannot run there; --ignore-budget runs it anyway" in err


def test_ignore_budget_runs_it_and_says_so_first(relief32, capsys):
    code, out, _ = smcheck(capsys, "run", relief32, "--profile", "ps_2_0", "--ignore-budget")
    first = out.splitlines()[0]
    assert code == 0 and first.startswith(f"{relief32}: warning: does not fit ps_2_0, ran anyway (--ignore-budget)")
    assert "156 > 64" in first


def test_compare_json_names_the_run_that_did_not_fit(relief32, tmp_path, capsys):
    text = relief32.read_text().replace('profile = "ps_3_0"', 'profile = "ps_2_0"')
    scene = tmp_path / "relief20.toml"
    scene.write_text(text)
    assert 'profile = "ps_2_0"' in text
    assert smcheck(capsys, "compare", f"run:{scene}", f"run:{relief32}")[0] == 1
    code, out, _ = smcheck(capsys, "compare", f"run:{scene}", f"run:{relief32}", "--ignore-budget", "--format", "json")
    report = json.loads(out)
    assert code == 0 and [item["image"] for item in report["ignored_budget"]] == [f"run:{scene}"]
    assert report["ignored_budget"][0]["profile"] == "ps_2_0"


def test_output_names_are_checked_before_any_work(tmp_path, capsys):
    code, _, err = smcheck(capsys, "fallback", ROOT / "shaders" / "ps30" / "pom.frag", "-o", tmp_path / "x.png")
    assert code == 2 and "expected a .frag or .fs or .glsl file name" in err
    code, _, err = smcheck(capsys, "fallback", ROOT / "shaders" / "ps30" / "pom.frag", "--asm", tmp_path / "x.txt")
    assert code == 2 and "--asm" in err and not (tmp_path / "x.txt").exists()


@pytest.mark.parametrize("name", ["steep_parallax", "fur"])
def test_marching_ahead_draws_the_loop_bit_for_bit(name, tmp_path, monkeypatch):
    """At equal steps, fp32 and MIP level 0 (no LOD rule), the rewritten march is the loop: the
    fallback in ps_2_0 mode (unrolled, if-converted) against the original -DSTEPS=11 (ps_3_0).
    Not bit for bit: unrolled, the k-th offset is one mad of k x step (as fxc writes it) where the
    loop adds step k times, a rounding apart (measured 7.9e-5 at most, a fiftieth of 1/255)."""
    from smcheck.compare import compare_images
    from smcheck.scene.run import run_scene, with_resolution
    from smcheck.scene.schema import load_scene

    monkeypatch.chdir(ROOT)
    scene = with_resolution(load_scene(f"shaders/scenes/{name}.toml"), 48)
    scene = replace(scene, textures={k: replace(t, filter="linear") for k, t in scene.textures.items()})
    fallback = tmp_path / "fallback.frag"
    fallback.write_text(derive_fallback(f"shaders/ps30/{name}.frag", "ps_2_0", values=[11]).text)
    emulated = run_scene(scene, profile="ps_2_0", precision="fp32", shader_override=fallback).color
    loop = run_scene(scene, profile="ps_3_0", defines={"STEPS": "11"}).color
    result = compare_images(emulated, loop)
    assert result.pixels > 1000 and result.max_abs < 2e-4 and result.coverage_mismatch == 0


def test_nothing_fits_gives_the_budget_of_the_one_trip_version(tmp_path, capsys):
    chain = "p = textureLod(m, p, 0.0).xy; " * 5  # five dependent reads: ps_2_0 allows three
    shader = tmp_path / "chain.frag"
    shader.write_text("#version 330\nuniform sampler2D m; in vec2 uv; out vec4 c;\n"
                      f"void main() {{ vec2 p = uv; {chain}\n"
                      "  int i = 0; float n = floor(uv.x * 9.0); while (i < int(n)) { p += 0.01; ++i; }\n"
                      "  c = vec4(p, 0.0, 1.0); }\n")
    out = tmp_path / "out.frag"
    code, _, err = smcheck(capsys, "fallback", shader, "-o", out)
    assert code == 1 and "dependent" in err and "no fallback fits ps_2_0, not even with one trip per loop" in err
    assert not out.exists()
