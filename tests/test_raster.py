"""The CPU rasteriser: camera, per-pixel attributes against analytic values, coverage, lane order."""

from __future__ import annotations

import numpy as np

from smcheck.scene.raster import (
    ATTRIBUTE_WIDTHS, camera_basis, projection_matrix, rasterize, vertex_attributes, view_matrix, window_positions,
)
from smcheck.scene.schema import parse_scene, near_far


def make_scene(tmp_path, body: str, resolution=(64, 48)):
    (tmp_path / "s.frag").write_text("void main() {}\n")
    text = f'shader = "s.frag"\nresolution = [{resolution[0]}, {resolution[1]}]\n' + body
    return parse_scene(text, str(tmp_path / "scene.toml"), tmp_path)


TILTED = '[camera]\neye = [0.3, -1.7, 0.9]\nfov_y = 50.0\n[quad]\nsize = [2.0, 1.5]\nuv_scale = [3.0, 2.0]\n[light]\ndirection = [0.0, 3.0, 4.0]\n'
# Looking straight down from z = 1 with a 90° field of view: world (x, y) = ndc (x, y) on z = 0.
# Half-size 0.671875 puts the quad's edges exactly on pixel centres (10.5 and 53.5 of 64).
TOP_DOWN = '[camera]\neye = [0.0, 0.0, 1.0]\nup = [0.0, 1.0, 0.0]\nfov_y = 90.0\n[quad]\nsize = [1.34375, 1.34375]\n'


def ray_plane_hits(scene, lanes):
    """World point where the eye ray through each lane's pixel centre meets z = 0 (float64)."""
    inverse = np.linalg.inv(projection_matrix(scene) @ view_matrix(scene))
    fc = lanes.frag_coord.astype(np.float64)
    ndc = np.column_stack([fc[:, 0] / scene.width * 2 - 1, fc[:, 1] / scene.height * 2 - 1, np.zeros(len(fc)), np.ones(len(fc))])
    far_point = ndc @ inverse.T
    far_point = far_point[:, :3] / far_point[:, 3:]
    eye = np.asarray(scene.camera.eye)
    t = eye[2] / (eye[2] - far_point[:, 2])
    return eye + t[:, None] * (far_point - eye)


def test_camera_basis_and_projection(tmp_path):
    scene = make_scene(tmp_path, TILTED)
    eye, side, up, forward = camera_basis(scene)
    assert np.allclose([side @ up, side @ forward, up @ forward], 0) and up[2] > 0
    near, far = near_far(scene)
    clip = vertex_attributes(scene)["clip_position"].astype(np.float64)
    ndc_z = clip[:, 2] / clip[:, 3]
    assert (np.abs(ndc_z) < 1).all() and (clip[:, 3] > near).all() and (clip[:, 3] < far).all()
    assert np.isclose(projection_matrix(scene)[0, 0] * scene.width / scene.height, projection_matrix(scene)[1, 1])


def test_attributes_match_the_ray_plane_intersection(tmp_path):
    scene = make_scene(tmp_path, TILTED)
    lanes = rasterize(scene)
    c = lanes.covered
    hit = ray_plane_hits(scene, lanes)[c]
    a = {k: v[c].astype(np.float64) for k, v in lanes.attributes.items()}
    np.testing.assert_allclose(a["world_position"], hit, atol=1e-5)
    uv = (hit[:, :2] / np.array([2.0, 1.5]) + 0.5) * np.array([3.0, 2.0])
    np.testing.assert_allclose(a["texcoord"], uv, atol=2e-5)
    np.testing.assert_allclose(a["tangent_eye"], np.array([0.3, -1.7, 0.9]) - hit, atol=2e-5)
    np.testing.assert_allclose(a["tangent_light"], np.broadcast_to([0.0, 0.6, 0.8], hit.shape), atol=1e-7)
    _, _, _, forward = camera_basis(scene)
    np.testing.assert_allclose(a["eye_depth"], (hit - scene.camera.eye) @ forward, rtol=1e-5)
    assert (a["world_normal"] == [0, 0, 1]).all() and (a["tangent"] == [1, 0, 0]).all() and (a["bitangent"] == [0, 1, 0]).all()
    assert all(v.shape[1:] == (() if ATTRIBUTE_WIDTHS[k] == 1 else (ATTRIBUTE_WIDTHS[k],)) for k, v in lanes.attributes.items())


def test_frag_coord_depth_and_w(tmp_path):
    scene = make_scene(tmp_path, TILTED)
    lanes = rasterize(scene)
    clip = lanes.attributes["clip_position"].astype(np.float64)
    fc = lanes.frag_coord.astype(np.float64)
    np.testing.assert_allclose(fc[:, 2], clip[:, 2] / clip[:, 3] * 0.5 + 0.5, atol=1e-6)
    np.testing.assert_allclose(fc[:, 3], 1.0 / clip[:, 3], rtol=1e-5)
    # the clip position interpolates to the pixel centre itself
    np.testing.assert_allclose((clip[:, 0] / clip[:, 3] + 1) * scene.width / 2, fc[:, 0], atol=1e-4)


def test_centre_texcoord_looking_straight_down(tmp_path):
    scene = make_scene(tmp_path, TOP_DOWN, resolution=(64, 64))
    lanes = rasterize(scene)
    image = lanes.to_image(lanes.attributes["texcoord"])
    # pixel (row 31, col 32) has its centre at window (32.5, 32.5) = ndc (1/64, 1/64)
    expected = (np.array([1 / 64, 1 / 64]) / 1.34375 + 0.5)
    np.testing.assert_allclose(image[31, 32], expected, atol=1e-6)
    np.testing.assert_allclose(lanes.to_image(lanes.attributes["tangent_eye"])[31, 32], [-1 / 64, -1 / 64, 1.0], atol=1e-6)


def test_coverage_follows_the_fill_rule_on_exact_edges(tmp_path):
    scene = make_scene(tmp_path, TOP_DOWN, resolution=(64, 64))
    covered = rasterize(scene).coverage_image()
    rows, cols = np.nonzero(covered)
    # edges at window 10.5 and 53.5: the left and (GL y-up) bottom edges own their pixel centres
    assert (cols.min(), cols.max()) == (10, 52)
    assert (64 - 1 - rows.max(), 64 - 1 - rows.min()) == (10, 52)
    assert covered.sum() == 43 * 43  # the shared diagonal's centres are counted once


def test_lanes_are_in_quad_order_with_helpers(tmp_path):
    close_up = '[camera]\neye = [0.1, -1.2, 0.8]\nfov_y = 40.0\n[quad]\nsize = [2.0, 1.5]\nuv_scale = [3.0, 2.0]\n'
    scene = make_scene(tmp_path, close_up, resolution=(33, 17))  # odd sizes: lanes past the edge
    lanes = rasterize(scene)
    assert lanes.count % 4 == 0
    x, y = lanes.cols, scene.height - 1 - lanes.rows
    q = np.arange(lanes.count) // 4
    assert (x[0::4] % 2 == 0).all() and (y[0::4] % 2 == 0).all()
    np.testing.assert_array_equal(x - x[q * 4], np.tile([0, 1, 0, 1], lanes.count // 4))
    np.testing.assert_array_equal(y - y[q * 4], np.tile([0, 0, 1, 1], lanes.count // 4))
    per_quad = lanes.covered.reshape(-1, 4)
    assert per_quad.any(axis=1).all()  # only quads with a covered pixel
    assert (~per_quad).any(axis=1).sum() > 0  # partly covered quads carry helper lanes
    outside = (x >= scene.width) | (y >= scene.height)
    assert outside.any() and not lanes.covered[outside].any()
    # helper lanes extrapolate the same plane: uv stays affine in world position
    wp = lanes.attributes["world_position"].astype(np.float64)
    uv = (wp[:, :2] / np.array([2.0, 1.5]) + 0.5) * np.array([3.0, 2.0])
    np.testing.assert_allclose(lanes.attributes["texcoord"], uv, atol=1e-4)


def test_to_image_puts_row_zero_at_the_top(tmp_path):
    scene = make_scene(tmp_path, TILTED)
    lanes = rasterize(scene)
    v = lanes.to_image(lanes.attributes["texcoord"])[..., 1]
    column = v[:, scene.width // 2]
    finite = column[np.isfinite(column)]
    assert finite[0] > finite[-1]  # the far side (high v) is at the top
    assert np.isnan(lanes.to_image(lanes.attributes["texcoord"])[0, 0, 0])


def test_window_positions_of_vertex_data(tmp_path):
    scene = make_scene(tmp_path, TOP_DOWN, resolution=(64, 64))
    win = window_positions(scene, vertex_attributes(scene)["clip_position"])
    np.testing.assert_allclose(win[:, :2], [[10.5, 10.5], [53.5, 10.5], [10.5, 53.5], [53.5, 53.5]])
