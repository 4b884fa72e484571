"""The derived steep-parallax fallback against the hand-written one (docs/fallback.md's table).

Both run in the interpreter with ps_2_0 semantics (unrolled, if-converted, fp24) on the
steep_parallax scene and are compared with the ps_3_0 original (the dynamic loop, fp32): with the
scene's trilinear mipmaps, and sampling level 0 only (``filter = "linear"``), which removes the
LOD-rule difference (docs/equivalence.md) and leaves the march.  Steps and slots come from
smcheck's budget.  Reads tests/golden/fallback/steep_parallax.ps_2_0.frag (write it with
benchmarks/fallback_reference.py or ``smcheck fallback``).

  python benchmarks/fallback_compare.py            # 256x256, about a minute
"""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from smcheck.compare import compare_images  # noqa: E402
from smcheck.pipeline import compile_shader  # noqa: E402
from smcheck.scene.run import run_scene, with_resolution  # noqa: E402
from smcheck.scene.schema import load_scene  # noqa: E402

SCENES = ROOT / "shaders" / "scenes"
ORIGINAL = ROOT / "shaders" / "ps30" / "steep_parallax.frag"


def variants(scratch: Path) -> list[tuple[str, Path, dict, str, dict]]:
    """(name, fallback shader, its defines, its scene, the original's defines)."""
    from smcheck.fallback import derive_fallback

    at_eleven = scratch / "steep_parallax.derived11.frag"
    at_eleven.write_text(derive_fallback(ORIGINAL, "ps_2_0", values=[11]).text)
    at_nine = scratch / "steep_parallax.derived9.frag"
    at_nine.write_text(derive_fallback(ORIGINAL, "ps_2_0", values=[9]).text)
    golden = ROOT / "tests/golden/fallback/steep_parallax.ps_2_0.frag"
    hand = ROOT / "shaders/ps20/steep_parallax_fallback.frag"
    return [
        ("derived, recorded (Microsoft accepts)", golden, {}, "steep_parallax.toml", {}),
        ("derived, smcheck's largest (Microsoft: too many ALU)", at_nine, {}, "steep_parallax.toml", {}),
        ("hand-written ps20/steep_parallax_fallback.frag", hand, {"STEPS": "11"}, "steep_parallax_fallback.toml", {}),
        ("derived at 11 steps (does not fit) vs the original -DSTEPS=11", at_eleven, {}, "steep_parallax.toml", {"STEPS": "11"}),
        ("hand-written (11) vs the original -DSTEPS=11", hand, {"STEPS": "11"}, "steep_parallax_fallback.toml", {"STEPS": "11"}),
    ]


def scene_with_filter(scene, texture_filter: str | None):
    if texture_filter is None:
        return scene
    textures = {name: replace(spec, filter=texture_filter) for name, spec in scene.textures.items()}
    return replace(scene, textures=textures)


def main() -> int:
    import tempfile

    original_scene = with_resolution(load_scene(SCENES / "steep_parallax.toml"), 256)
    print("| fallback | steps | ALU | TEX | PSNR, trilinear | within 1/255 | PSNR, level 0 | within 1/255 |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for name, shader, defines, scene_name, original_defines in variants(Path(scratch)):
            counts = compile_shader(shader, "ps_2_0", defines=defines).counts
            own_scene = with_resolution(load_scene(SCENES / scene_name), 256)
            cells = []
            for texture_filter in (None, "linear"):
                original = run_scene(scene_with_filter(original_scene, texture_filter), profile="ps_3_0",
                                     defines=original_defines).color
                fallback = run_scene(scene_with_filter(own_scene, texture_filter), profile="ps_2_0",
                                     shader_override=shader, defines=defines).color
                result = compare_images(fallback, original)
                cells += [f"{result.psnr_db:.1f} dB", f"{(1 - result.frac_over_1_255) * 100:.1f} %"]
            steps = defines.get("STEPS") or _derived_steps(shader)
            print(f"| {name} | {steps} | {counts.arithmetic} | {counts.texture} | " + " | ".join(cells) + " |", flush=True)
    return 0


def _derived_steps(shader: Path) -> str:
    for line in shader.read_text().splitlines():
        if "fallbackStep <" in line:
            return line.split("fallbackStep <")[1].split(";")[0].strip()
    return "?"


if __name__ == "__main__":
    sys.exit(main())
