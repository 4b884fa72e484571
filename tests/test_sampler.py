"""The texture unit against analytic values and a per-lane reference written from the GL spec."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from smcheck.diagnostics import SmcheckError
from smcheck.backends.sampler import Texture

F32 = np.float32


def coordinate_texture(width, height):
    """Texel (x, y) holds (x, y, x + 10 y, 1): a filtered value tells where it sampled."""
    y, x = np.mgrid[0:height, 0:width].astype(F32)
    return np.stack([x, y, x + 10 * y, np.ones_like(x)], axis=-1)


def gl_wrap(i: int, size: int, mode: str) -> int:
    """Table 8.20 of the GL 4.5 spec, on Python ints."""
    if mode == "repeat":
        return i % size
    if mode == "clamp":
        return min(max(i, 0), size - 1)
    m = i % (2 * size) - size
    return (size - 1) - (m if m >= 0 else -(1 + m))


def reference_sample(img, s, t, mode, linear):
    """One lane, one level, straight from the spec's formulas; u = s*W is formed in float32, as the
    texture unit does (in float64, s = float32(-0.4) times 5 lands just below -2, in float32 on it)."""
    h, w = img.shape[:2]
    u, v = float(np.float32(s) * np.float32(w)), float(np.float32(t) * np.float32(h))
    if not linear:
        return img[gl_wrap(math.floor(v), h, mode), gl_wrap(math.floor(u), w, mode)]
    i0, j0 = math.floor(u - 0.5), math.floor(v - 0.5)
    a, b = (u - 0.5) - i0, (v - 0.5) - j0
    out = np.zeros(4)
    for dj, wy in ((0, 1 - b), (1, b)):
        for di, wx in ((0, 1 - a), (1, a)):
            out += wx * wy * img[gl_wrap(j0 + dj, h, mode), gl_wrap(i0 + di, w, mode)]
    return out


def lanes(*rows):
    return np.array(rows, F32)


coords = st.floats(-2.5, 2.5, width=32)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(coords, coords), min_size=1, max_size=16),
       st.sampled_from(["repeat", "clamp", "mirror"]), st.sampled_from(["nearest", "linear"]))
def test_matches_spec_reference_at_every_wrap_mode(points, wrap, filt):
    img = coordinate_texture(5, 3)  # odd, non-square sizes catch wrap and axis mix-ups
    tex = Texture([img], filter=filt, wrap=wrap)
    s = np.array([p[0] for p in points], F32)
    t = np.array([p[1] for p in points], F32)
    got = tex.sample(np.stack([s, t]), lod=np.zeros(len(s), F32))
    for k in range(len(s)):
        want = reference_sample(img, float(s[k]), float(t[k]), wrap, filt == "linear")
        np.testing.assert_allclose(got[:, k], want, atol=2e-5, rtol=1e-5)


def test_linear_interior_reproduces_texel_centre_convention():
    tex = Texture([coordinate_texture(8, 4)], filter="linear", wrap="clamp")
    s = np.linspace(0.1, 0.9, 7, dtype=F32)
    t = np.linspace(0.2, 0.8, 7, dtype=F32)
    got = tex.sample(np.stack([s, t]))
    np.testing.assert_allclose(got[0], s * 8 - 0.5, atol=1e-5)
    np.testing.assert_allclose(got[1], t * 4 - 0.5, atol=1e-5)


@pytest.mark.parametrize("wrap, expected", [
    ("repeat", [7.0, 7.0, 0.0]),  # texel -1 is the last one, texel 8 the first
    ("clamp", [0.0, 7.0, 7.0]),
    ("mirror", [0.0, 7.0, 7.0]),  # -1 mirrors to 0, 8 mirrors to 7
])
def test_nearest_at_the_borders(wrap, expected):
    tex = Texture([coordinate_texture(8, 1)], filter="nearest", wrap=wrap)
    s = lanes(-0.01, 0.999, 1.01)  # texels -1, 7, 8
    got = tex.sample(np.stack([s, np.full(3, 0.5, F32)]))[0]
    np.testing.assert_array_equal(got, expected)


def test_rgba8_reads_byte_times_float32_reciprocal_like_llvmpipe():
    every_byte = np.arange(256, dtype=np.uint8).reshape(16, 16, 1).repeat(4, axis=2)
    tex = Texture([every_byte], filter="nearest")
    s, t = np.meshgrid((np.arange(16) + 0.5) / 16, (np.arange(16) + 0.5) / 16)
    got = tex.sample(lanes(s.ravel(), t.ravel()))[0]
    assert got.dtype == np.float32
    byte = np.arange(256, dtype=F32)
    times_reciprocal = byte * F32(1 / 255)
    divided = byte / F32(255)
    np.testing.assert_array_equal(got, times_reciprocal)
    differ = times_reciprocal != divided
    assert 100 < np.count_nonzero(differ) < 156  # the rules really differ (126 bytes measured)
    assert (got[differ] != divided[differ]).all()


def test_missing_channels_expand_like_gl_formats():
    img = np.array([[[7.0, 9.0]]], F32)  # RG
    got = Texture([img], filter="nearest").sample(lanes([0.5], [0.5]))[:, 0]
    np.testing.assert_array_equal(got, [7, 9, 0, 1])


def level_marked_mips(size=16):
    """Mip level k is filled with the value k: a sample reads back its LOD."""
    levels, k = [], 0
    while size >= 1:
        levels.append(np.full((size, size, 4), float(k), F32))
        size //= 2
        k += 1
    return levels


@pytest.mark.parametrize("texels_per_pixel, want", [
    (0.5, 0.0),          # magnification: level 0
    (1.0, 0.0),
    (2.0, 1.0),
    (2.0 ** 1.5, 1.5),   # halfway between levels 1 and 2
    (4.0, 2.0),
    (1024.0, 4.0),       # clamped to the last level (16 -> 1 is levels 0..4)
])
def test_implicit_lod_from_derivatives(texels_per_pixel, want):
    tex = Texture(level_marked_mips(16), filter="trilinear")
    d = texels_per_pixel / 16
    ddx = lanes([d], [0.0])
    ddy = lanes([0.0], [d / 2])  # shorter axis: rho takes the longer one
    got = tex.sample(lanes([0.3], [0.6]), ddx=ddx, ddy=ddy)[0, 0]
    assert got == pytest.approx(want, abs=1e-5)


def test_lod_uses_length_of_the_derivative_vector():
    tex = Texture(level_marked_mips(16))
    d = 2.0 / 16  # (2, 2) texels per pixel diagonally: |d| = 2 sqrt 2, lambda = 1.5
    got = tex.lod(lanes([d], [d]), lanes([0.0], [0.0]))
    assert got[0] == pytest.approx(1.5, abs=1e-6)


def test_explicit_lod_and_bias():
    tex = Texture(level_marked_mips(16))
    got = tex.sample(lanes([0.5, 0.5, 0.5], [0.5, 0.5, 0.5]), lod=lanes(0.25, 2.0, 3.0),
                     bias=lanes(0.0, 0.5, 5.0))[0]
    np.testing.assert_allclose(got, [0.25, 2.5, 4.0], atol=1e-6)


def test_non_mipmapped_filters_ignore_lod():
    tex = Texture(level_marked_mips(16), filter="linear")
    assert tex.sample(lanes([0.5], [0.5]), lod=lanes(3.0))[0, 0] == 0.0


def test_footprint_table_and_plain_gathers_agree():
    rng = np.random.default_rng(1)
    levels = [rng.random((s, s, 4)).astype(F32) for s in (8, 4, 2, 1)]
    pts = rng.uniform(-2, 2, (2, 300)).astype(F32)
    lod = rng.uniform(-1, 4, 300).astype(F32)
    for wrap in ("repeat", "clamp", "mirror"):
        fast = Texture(levels, wrap=wrap)
        slow = Texture(levels, wrap=wrap)
        slow.footprint = None
        np.testing.assert_allclose(fast.sample(pts, lod=lod), slow.sample(pts, lod=lod), atol=1e-6)


def cube_faces_marked(size=4):
    faces = np.zeros((6, size, size, 4), F32)
    y, x = np.mgrid[0:size, 0:size].astype(F32)
    for f in range(6):
        faces[f, ..., 0] = f
        faces[f, ..., 1] = x
        faces[f, ..., 2] = y
    return faces


@pytest.mark.parametrize("direction, face, sc, tc", [
    ((1.0, 0.2, -0.4), 0, 0.4, -0.2),    # +X: sc = -rz, tc = -ry
    ((-1.0, 0.2, -0.4), 1, -0.4, -0.2),  # -X: sc = +rz, tc = -ry
    ((0.3, 1.0, -0.6), 2, 0.3, -0.6),    # +Y: sc = +rx, tc = +rz
    ((0.3, -1.0, -0.6), 3, 0.3, 0.6),    # -Y: sc = +rx, tc = -rz
    ((0.3, 0.5, 1.0), 4, 0.3, -0.5),     # +Z: sc = +rx, tc = -ry
    ((0.3, 0.5, -1.0), 5, -0.3, -0.5),   # -Z: sc = -rx, tc = -ry
])
def test_cube_face_selection_table(direction, face, sc, tc):
    size = 4
    tex = Texture([cube_faces_marked(size)], dim="cube", filter="nearest")
    got = tex.sample(np.array(direction, F32)[:, None] * F32(2.5))[:, 0]  # length is irrelevant
    s, t = 0.5 * (sc + 1), 0.5 * (tc + 1)
    assert got[0] == face
    assert got[1] == min(math.floor(s * size), size - 1)
    assert got[2] == min(math.floor(t * size), size - 1)


def test_cube_lod_from_direction_derivatives():
    tex = Texture([np.full((6, n, n, 4), float(k), F32) for k, n in enumerate((16, 8, 4, 2, 1))],
                  dim="cube")
    # on +Z at the face centre, d(sc/ma) = d(rx): ds = 0.5 * drx; 4 texels per pixel -> lod 2
    ddx = lanes([8.0 / 16], [0.0], [0.0])
    got = tex.sample(lanes([0.0], [0.0], [1.0]), ddx=ddx, ddy=np.zeros((3, 1), F32))[0, 0]
    assert got == pytest.approx(2.0, abs=1e-5)


def test_3d_trilinear_within_a_level_is_linear_in_each_axis():
    d, h, w = 4, 3, 5
    z, y, x = np.mgrid[0:d, 0:h, 0:w].astype(F32)
    vol = np.stack([x, y, z, np.ones_like(x)], axis=-1)
    tex = Texture([vol], dim="3d", filter="linear", wrap="clamp")
    p = lanes([0.3, 0.5], [0.4, 0.6], [0.35, 0.6])
    got = tex.sample(p)
    np.testing.assert_allclose(got[0], p[0] * w - 0.5, atol=1e-5)
    np.testing.assert_allclose(got[1], p[1] * h - 0.5, atol=1e-5)
    np.testing.assert_allclose(got[2], p[2] * d - 0.5, atol=1e-5)


def test_bad_textures_are_diagnosed():
    with pytest.raises(SmcheckError, match="cube level"):
        Texture([np.zeros((5, 4, 4, 4), np.uint8)], dim="cube")
    with pytest.raises(SmcheckError, match="wrap"):
        Texture([np.zeros((4, 4, 4), np.uint8)], wrap="border")
    with pytest.raises(SmcheckError, match="texel type"):
        Texture([np.zeros((4, 4, 4), np.int32)])


@pytest.mark.parametrize("filter", ["nearest", "linear", "trilinear"])
@pytest.mark.parametrize("wrap", ["repeat", "clamp", "mirror"])
def test_non_finite_coordinates_read_a_defined_texel(filter, wrap):
    """Hardware fetches some texel for a nan / inf coordinate; the sampler's defined choice is
    nan -> coordinate 0 and ±inf -> ±2^24 texels (where float32 has no fraction left)."""
    tex = Texture(level_marked_mips(8) if filter == "trilinear" else [coordinate_texture(8, 4)],
                  filter=filter, wrap=wrap)
    nan, inf = F32(np.nan), F32(np.inf)
    s = np.array([nan, 0.3, inf, -inf, nan], F32)
    t = np.array([0.6, nan, 0.25, 0.75, inf], F32)
    lod = np.full(5, 1.5, F32)
    with np.errstate(invalid="ignore", over="ignore"):
        got = tex.sample(np.stack([s, t]), lod=lod)
    assert np.isfinite(got).all()
    far = F32(2.0**24)  # in texels: as a coordinate, ±2^24 / size of the level read

    def expected(s_value, t_value):
        return tex.sample(lanes([s_value], [t_value]), lod=lod[:1])[:, 0]

    np.testing.assert_array_equal(got[:, 0], expected(0.0, 0.6))
    np.testing.assert_array_equal(got[:, 1], expected(0.3, 0.0))
    if filter != "trilinear":  # one level of 8 x 4 texels: ±inf lands on the texel of ±2^24
        np.testing.assert_array_equal(got[:, 2], expected(far / 8, 0.25))
        np.testing.assert_array_equal(got[:, 3], expected(-far / 8, 0.75))
