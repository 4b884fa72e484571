"""Figure 1: one brick quad drawn by four techniques, side by side, with labels.

Panels, left to right: normal mapping (ps_2_0), offset-limited parallax (ps_2_0), steep parallax
with a dynamic loop (ps_3_0) and its unrolled ps_2_0 fallback.  Every panel is produced by the
CPU interpreter with its profile's semantics (the fallback in ps_2_0 mode: the unrolled,
if-converted program at fp24), from the same camera, light and textures (those of
``steep_parallax.toml``), so the panels differ only in the shader.

    >>> figure = figure1(size=64)               # doctest: +SKIP
    >>> figure.shape                            # doctest: +SKIP
    (92, 256, 3)
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np

from smcheck.scene.schema import Scene, load_scene
from smcheck.shipped import shipped_dir as shipped_shader_dir

PANELS = (
    ("ps20/normal_map.frag", "normal mapping", "ps_2_0"),
    ("ps20/parallax_offset_limit.frag", "parallax, offset limit", "ps_2_0"),
    ("ps30/steep_parallax.frag", "steep parallax", "ps_3_0"),
    ("ps20/steep_parallax_fallback.frag", "steep, ps_2_0 fallback", "ps_2_0"),
)
BASE_SCENE = "scenes/steep_parallax.toml"
LABEL_HEIGHT = 28
BACKGROUND = (24, 24, 28)


def panel_scene(base: Scene, shader: Path, size: int) -> Scene:
    """``base`` with another shader, keeping only the uniforms and varyings that shader declares."""
    from smcheck.frontend.load import load_shader, shader_interface

    frontend = load_shader(shader)
    uniforms, varyings, _ = shader_interface(frontend.unit) if frontend.ok else ({}, {}, {})
    return replace(
        base,
        shader_path=shader,
        shader=str(shader),
        profile=None,
        resolution=(size, size),
        uniforms={k: v for k, v in base.uniforms.items() if k in uniforms},
        varyings={k: v for k, v in base.varyings.items() if k in varyings},
        defines={},
    )


def figure1(size: int = 256) -> np.ndarray:
    """The figure as RGB8 (label strip above each panel)."""
    from smcheck.scene.run import run_scene

    if not 16 <= size <= 2048:
        from smcheck.diagnostics import SmcheckError

        raise SmcheckError.at(None, f"demo: panel size {size} is outside 16..2048")
    shaders = shipped_shader_dir()
    base = load_scene(shaders / BASE_SCENE)
    panels = []
    for shader, title, profile in PANELS:
        result = run_scene(panel_scene(base, shaders / shader, size), profile=profile)
        panels.append(_labelled(result.color, title, f"{profile}, {result.precision}"))
    return np.concatenate(panels, axis=1)


def _labelled(color: np.ndarray, title: str, subtitle: str) -> np.ndarray:
    from PIL import Image, ImageDraw

    from smcheck.compare import to_unorm8

    h, w = color.shape[:2]
    covered = ~np.isnan(color).any(axis=-1)
    rgb = np.where(covered[..., None], to_unorm8(color[..., :3]), np.array(BACKGROUND, np.uint8))
    canvas = Image.new("RGB", (w, h + LABEL_HEIGHT), BACKGROUND)
    canvas.paste(Image.fromarray(rgb), (0, LABEL_HEIGHT))
    draw = ImageDraw.Draw(canvas)
    draw.text((4, 2), title, fill=(235, 235, 235))
    draw.text((4, 14), subtitle, fill=(160, 160, 170))
    draw.line([(w - 1, 0), (w - 1, h + LABEL_HEIGHT)], fill=(60, 60, 66))
    return np.asarray(canvas)
