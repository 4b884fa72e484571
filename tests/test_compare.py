import math

import numpy as np
import pytest

from smcheck.compare import compare_images, difference_image, save_png


def _img(h=4, w=4, value=0.25):
    return np.full((h, w, 4), value, np.float32)


def test_identical_images_have_infinite_psnr_and_no_error():
    a = _img()
    r = compare_images(a, a.copy())
    assert r.pixels == 16 and r.max_abs == 0 and r.rmse == 0
    assert math.isinf(r.psnr_db) and r.to_json()["psnr_db"] is None
    assert r.worst == []


def test_metrics_follow_their_definitions():
    a, b = _img(), _img()
    b[1, 2, 0] += 0.1  # one channel of one pixel
    r = compare_images(a, b)
    mse = 0.1**2 / (16 * 4)
    assert r.max_abs == pytest.approx(0.1, rel=1e-6)
    assert r.rmse == pytest.approx(math.sqrt(mse), rel=1e-5)
    assert r.psnr_db == pytest.approx(10 * math.log10(1 / mse), rel=1e-5)
    assert r.frac_over_1_255 == pytest.approx(1 / 16)
    assert (r.worst[0]["row"], r.worst[0]["col"]) == (1, 2)


def test_one_lsb_difference_is_not_over_tolerance():
    a, b = _img(), _img()
    b += np.float32(1 / 255)
    assert compare_images(a, b).frac_over_1_255 == 0.0


def test_uncovered_pixels_are_excluded_and_mismatches_counted():
    a, b = _img(), _img()
    a[0, 0] = np.nan
    b[0, 0] = np.nan
    b[3, 3] = np.nan
    r = compare_images(a, b)
    assert r.pixels == 14 and r.coverage_mismatch == 1


def test_size_mismatch_is_an_error():
    with pytest.raises(ValueError, match="sizes differ"):
        compare_images(_img(4, 4), _img(4, 5))


def test_difference_image_marks_coverage_mismatch_magenta(tmp_path):
    a, b = _img(), _img()
    b[0, 0] = np.nan
    diff = difference_image(a, b)
    assert diff.shape == (4, 4, 3) and tuple(diff[0, 0]) == (255, 0, 255)
    save_png(tmp_path / "d.png", diff)
    save_png(tmp_path / "a.png", b)
    from PIL import Image

    assert Image.open(tmp_path / "a.png").getpixel((0, 0))[3] == 0
