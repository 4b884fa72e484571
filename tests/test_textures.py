"""Procedural textures, image loading and mip chains."""

from __future__ import annotations

import numpy as np
import pytest

from smcheck.scene import textures as T


@pytest.mark.parametrize("name", T.GENERATOR_NAMES)
def test_generators_are_deterministic_rgba8(name):
    first = T.generate(name, 64, seed=3)
    T.generate.cache_clear()
    again = T.generate(name, 64, seed=3)
    assert first.shape == (64, 64, 4) and first.dtype == np.uint8
    np.testing.assert_array_equal(first, again)


@pytest.mark.parametrize("name", ["bricks", "bumps", "fur"])
def test_seed_changes_the_texture(name):
    assert not np.array_equal(T.generate(name, 64, seed=1), T.generate(name, 64, seed=2))


def test_bricks_have_low_mortar_and_high_tops():
    alpha = T.generate("bricks", 256)[..., 3] / 255.0
    assert alpha.min() < 0.15 and alpha.max() > 0.8
    assert 0.5 < (alpha > 0.5).mean() < 0.95  # mostly brick, some mortar


def test_normals_follow_the_bump_convention():
    """A ramp h = u has dh/du = 1, so n = normalize(-bump_scale, 0, 1)."""
    size = 32
    height = np.tile((np.arange(size) + 0.5) / size, (size, 1))
    rgba = T.height_to_rgba(height, bump_scale=0.5)
    expected = np.array([-0.5, 0.0, 1.0]) / np.hypot(0.5, 1.0)
    middle = rgba[size // 2, 1:-1, :3] / 255.0 * 2.0 - 1.0  # away from the wrap-around seam
    np.testing.assert_allclose(middle, np.broadcast_to(expected, middle.shape), atol=1.0 / 255)
    np.testing.assert_array_equal(rgba[..., 3], np.round(height * 255))


def test_raised_text_is_thin_and_sharp():
    alpha = T.generate("raised_text", 256)[..., 3].astype(int)
    high = alpha > 128
    assert 0.005 < high.mean() < 0.15  # sparse strokes
    assert set(np.unique(alpha)) <= {13, 242} | set(range(14, 242))
    assert np.abs(np.diff(alpha, axis=1)).max() > 200  # floor to top within one texel


def test_fur_strands_are_sparse_spikes_with_a_tint():
    rgba = T.generate("fur", 128)
    strands = rgba[..., 3] > 0
    assert 0.15 < strands.mean() < 0.35
    assert rgba[..., 3][strands].min() >= 127
    assert (rgba[..., 0] > rgba[..., 2]).all()  # a warm tint, not a packed normal (blue-dominant)


def test_box_filter_rounds_half_up():
    block = np.array([[[1], [2]], [[3], [5]]], np.uint8)  # mean 2.75 -> 3
    assert T.downsample(block)[0, 0, 0] == 3
    block = np.array([[[0], [1]], [[0], [1]]], np.uint8)  # mean 0.5 -> 1 (half up)
    assert T.downsample(block)[0, 0, 0] == 1


def test_mip_chain_levels_match_a_box_filter_of_the_previous_level():
    base = np.random.default_rng(0).integers(0, 256, (16, 16, 4), dtype=np.uint8)
    chain = T.MipChain(base)
    assert chain.count == 5
    for k in range(1, chain.count):
        prev = chain.level(k - 1).astype(np.float64)
        s = prev.shape[0] // 2
        mean = prev.reshape(s, 2, s, 2, 4).mean(axis=(1, 3))
        np.testing.assert_array_equal(chain.level(k), np.floor(mean + 0.5).astype(np.uint8))
    assert chain.level(4).shape == (1, 1, 4)


def test_mip_chain_of_a_non_square_image_goes_to_1x1():
    chain = T.MipChain(np.full((2, 8, 4), 9, np.uint8))
    assert [level.shape[:2] for level in chain.levels()] == [(2, 8), (1, 4), (1, 2), (1, 1)]
    assert all((level == 9).all() for level in chain.levels())


def test_mip_chain_is_lazy():
    chain = T.MipChain(np.zeros((256, 256, 4), np.uint8))
    assert chain.built == 1
    chain.level(2)
    assert chain.built == 3
    with pytest.raises(IndexError):
        chain.level(9)


def test_load_image_is_rgba_with_v_up(tmp_path):
    from PIL import Image

    image = Image.new("RGB", (4, 2), (0, 0, 255))
    image.putpixel((0, 0), (255, 0, 0))  # top-left as the PNG shows it
    image.save(tmp_path / "a.png")
    rgba = T.load_image(tmp_path / "a.png")
    assert rgba.shape == (2, 4, 4)
    assert tuple(rgba[1, 0]) == (255, 0, 0, 255)  # last row = v near 1 = top of the picture
    assert tuple(rgba[0, 0]) == (0, 0, 255, 255)


def test_load_image_rejects_bad_files(tmp_path):
    from PIL import Image

    Image.new("RGBA", (3, 4)).save(tmp_path / "odd.png")
    (tmp_path / "junk.png").write_bytes(b"\x89PNG garbage")
    with pytest.raises(T.ImageError, match="powers of two"):
        T.load_image(tmp_path / "odd.png")
    with pytest.raises(T.ImageError, match="not a valid image"):
        T.load_image(tmp_path / "junk.png")
    with pytest.raises(T.ImageError, match="no such file"):
        T.load_image(tmp_path / "none.png")


def test_scene_loader_knows_exactly_the_generators_this_module_has():
    from smcheck.scene.schema import GENERATOR_NAMES as SCENE_NAMES

    assert sorted(SCENE_NAMES) == sorted(T.GENERATOR_NAMES)
