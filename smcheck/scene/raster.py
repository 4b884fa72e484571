r"""CPU rasteriser of the scene's quad: the per-pixel shader inputs, exactly as the GPU sees them.

Geometry and conventions (docs/scenes.md has the full statement):

* **Quad**: in the z = 0 plane, centred at the origin, ``size = (sx, sy)``.  Corners
  0 = (-sx/2, -sy/2), 1 = (+, -), 2 = (-, +), 3 = (+, +); uv = (0|1, 0|1) · uv_scale; tangent +x,
  bitangent +y, normal +z.  Two triangles :data:`QUAD_TRIANGLES` = (0, 1, 3) and (0, 3, 2), drawn
  in that order by render.py.
* **Camera**: look-at from eye/target/up, perspective with vertical field of view ``fov_y``,
  aspect = width / height, depth range [0, 1].  near = ½ · the nearest corner's view depth and
  far = 2 · the farthest one's, so the quad (and parallax depths a little below it) is inside the
  frustum.  The scene loader rejects cameras that have a corner behind them.
* **Per-vertex values** (:func:`vertex_attributes`) are computed here in float64 and rounded to
  float32; render.py uploads *these bytes* as vertex attributes and its vertex shader only passes
  them on, so both sides start from bit-identical vertex data.
* **Per pixel**: the pixel centre (x + 0.5, y + 0.5) in window coordinates (y up, as GL) gets
  perspective-correct barycentrics of its triangle; attributes are
  ``Σ λᵢ aᵢ/wᵢ / Σ λᵢ/wᵢ``; gl_FragCoord = (x + 0.5, y + 0.5, Σ λᵢ zᵢ, Σ λᵢ/wᵢ).  Pixels outside the
  quad (helper lanes) get the same plane extrapolated.  Coverage snaps the window positions to
  1/256 pixel (as Mesa does) and applies the top-left rule, as seen in the image (row 0 at the
  top), to pixel centres exactly on an edge: in GL's y-up window coordinates the left and the
  bottom edges own such centres (measured on llvmpipe).

:func:`rasterize` returns the lanes in 2×2-quad order (lane 4k..4k+3 = (x0, y0), (x1, y0),
(x0, y1), (x1, y1)) for every quad that has a covered pixel, with the image (row, col) of each lane,
row 0 = top of the image.

    >>> from smcheck.scene.schema import parse_scene
    >>> scene = parse_scene('shader = "ps20/normal_map.frag"\nresolution = [8, 8]', "s.toml")
    >>> lanes = rasterize(scene)
    >>> image = lanes.to_image(lanes.attributes["texcoord"])      # (H, W, 2), NaN off the quad
    >>> image.shape
    (8, 8, 2)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from smcheck.scene.schema import ATTRIBUTE_TYPES, Scene, corner_depths, near_far  # noqa: F401 (re-exported)

QUAD_TRIANGLES = ((0, 1, 3), (0, 3, 2))
QUAD_CORNERS = np.array([[-0.5, -0.5], [0.5, -0.5], [-0.5, 0.5], [0.5, 0.5]])  # × size
SUBPIXEL_BITS = 8  # Mesa's rasterisers snap vertices to 1/256 pixel
ATTRIBUTE_WIDTHS = {name: {"float": 1, "vec2": 2, "vec3": 3, "vec4": 4}[t] for name, t in ATTRIBUTE_TYPES.items()}


# ---------------------------------------------------------------- camera
def _normalise(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def camera_basis(scene: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(eye, side, up, forward) in float64; forward points from the eye to the target."""
    cam = scene.camera
    eye = np.asarray(cam.eye, np.float64)
    forward = _normalise(np.asarray(cam.target, np.float64) - eye)
    side = _normalise(np.cross(forward, np.asarray(cam.up, np.float64)))
    return eye, side, np.cross(side, forward), forward


def corner_positions(scene: Scene) -> np.ndarray:
    """World positions of the quad's four corners, (4, 3) float64."""
    xy = QUAD_CORNERS * np.asarray(scene.quad.size, np.float64)
    return np.column_stack([xy, np.zeros(4)])


def view_matrix(scene: Scene) -> np.ndarray:
    eye, side, up, forward = camera_basis(scene)
    view = np.eye(4)
    view[0, :3], view[1, :3], view[2, :3] = side, up, -forward
    view[:3, 3] = -view[:3, :3] @ eye
    return view


def projection_matrix(scene: Scene) -> np.ndarray:
    """OpenGL perspective (gluPerspective) for the scene's fov_y, aspect and near/far."""
    near, far = near_far(scene)
    f = 1.0 / np.tan(np.radians(scene.camera.fov_y) / 2.0)
    proj = np.zeros((4, 4))
    proj[0, 0] = f * scene.height / scene.width
    proj[1, 1] = f
    proj[2, 2] = (far + near) / (near - far)
    proj[2, 3] = 2.0 * far * near / (near - far)
    proj[3, 2] = -1.0
    return proj


# ---------------------------------------------------------------- per-vertex values
def vertex_attributes(scene: Scene) -> dict[str, np.ndarray]:
    """Every built-in attribute at the four corners, float32 (4, width): the GPU's vertex data."""
    corners = corner_positions(scene)
    eye, _, _, forward = camera_basis(scene)
    homogeneous = np.column_stack([corners, np.ones(4)])
    clip = homogeneous @ (projection_matrix(scene) @ view_matrix(scene)).T
    uv = (QUAD_CORNERS + 0.5) * np.asarray(scene.quad.uv_scale, np.float64)
    light = _normalise(np.asarray(scene.light.direction, np.float64))
    # tangent frame = world axes (T = +x, B = +y, N = +z), so tangent-space vectors equal world ones
    values = {
        "texcoord": uv,
        "tangent_eye": eye - corners,
        "tangent_light": np.tile(light, (4, 1)),
        "world_position": corners,
        "world_normal": np.tile([0.0, 0.0, 1.0], (4, 1)),
        "tangent": np.tile([1.0, 0.0, 0.0], (4, 1)),
        "bitangent": np.tile([0.0, 1.0, 0.0], (4, 1)),
        "eye_depth": ((corners - eye) @ forward)[:, None],
        "clip_position": clip,
    }
    return {name: np.ascontiguousarray(v, np.float32) for name, v in values.items()}


def window_positions(scene: Scene, clip: np.ndarray) -> np.ndarray:
    """(x, y, z, 1/w) in window coordinates (y up, depth range [0, 1]) for float32 clip positions."""
    clip = clip.astype(np.float64)
    inv_w = 1.0 / clip[:, 3]
    ndc = clip[:, :3] * inv_w[:, None]
    return np.column_stack([
        (ndc[:, 0] + 1.0) * 0.5 * scene.width,
        (ndc[:, 1] + 1.0) * 0.5 * scene.height,
        ndc[:, 2] * 0.5 + 0.5,
        inv_w,
    ])


# ---------------------------------------------------------------- per-pixel values
@dataclass(frozen=True)
class PixelLanes:
    """Shader inputs per lane, 2×2-quad ordered; see the module docstring."""

    width: int
    height: int
    attributes: dict[str, np.ndarray]  # name -> float32 (n,) for floats, (n, k) for vectors
    frag_coord: np.ndarray  # float32 (n, 4): x + 0.5, y + 0.5 (y up), window z, 1/w
    covered: np.ndarray  # bool (n,): false for helper lanes (and lanes past an odd edge)
    rows: np.ndarray  # int (n,): image row, 0 = top; may be -1 past an odd top edge
    cols: np.ndarray  # int (n,): image column; may be `width` past an odd right edge

    @property
    def count(self) -> int:
        return self.covered.size

    def to_image(self, values: np.ndarray, fill: float = np.nan) -> np.ndarray:
        """Scatter per-lane values of covered lanes to an (H, W[, k]) float32 image, row 0 = top."""
        values = np.asarray(values)
        image = np.full((self.height, self.width) + values.shape[1:], fill, np.float32)
        image[self.rows[self.covered], self.cols[self.covered]] = values[self.covered]
        return image

    def coverage_image(self) -> np.ndarray:
        image = np.zeros((self.height, self.width), bool)
        image[self.rows[self.covered], self.cols[self.covered]] = True
        return image


def rasterize(scene: Scene) -> PixelLanes:
    """The quad's pixels as the GPU's rasteriser and interpolator produce them."""
    corners = vertex_attributes(scene)
    win = window_positions(scene, corners["clip_position"])
    x, y = _quad_ordered_pixels(scene.width, scene.height)
    covered_any = _covered(win, x, y)
    quad_has_coverage = covered_any.reshape(-1, 4).any(axis=1)
    keep = np.repeat(quad_has_coverage, 4)
    x, y, covered = x[keep], y[keep], covered_any[keep]
    inside = (x < scene.width) & (y < scene.height)
    covered &= inside
    weights, frag_coord = _perspective_weights(win, x + 0.5, y + 0.5)
    attributes = {}
    for name, values in corners.items():
        lanes = (weights @ values.astype(np.float64)).astype(np.float32)
        attributes[name] = lanes[:, 0] if ATTRIBUTE_WIDTHS[name] == 1 else lanes
    return PixelLanes(
        width=scene.width,
        height=scene.height,
        attributes=attributes,
        frag_coord=frag_coord.astype(np.float32),
        covered=covered,
        rows=scene.height - 1 - y,
        cols=x,
    )


def _quad_ordered_pixels(width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Window (x, y) of every lane of every 2×2 quad, quads row by row from the bottom."""
    qx, qy = np.meshgrid(np.arange(0, width, 2), np.arange(0, height, 2), indexing="xy")
    qx, qy = qx.ravel(), qy.ravel()
    x = (qx[:, None] + np.array([0, 1, 0, 1])).ravel()
    y = (qy[:, None] + np.array([0, 0, 1, 1])).ravel()
    return x, y


def _covered(win: np.ndarray, x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Top-left-rule coverage of the pixel centres by either triangle, in exact fixed point."""
    one = 1 << SUBPIXEL_BITS
    vx = np.rint(win[:, 0] * one).astype(np.int64)
    vy = np.rint(win[:, 1] * one).astype(np.int64)
    px = x.astype(np.int64) * one + one // 2
    py = y.astype(np.int64) * one + one // 2
    covered = np.zeros(x.shape, bool)
    for tri in QUAD_TRIANGLES:
        a, b, c = tri
        if _area2(vx, vy, a, b, c) < 0:  # make it counter-clockwise (y up)
            b, c = c, b
        if _area2(vx, vy, a, b, c) == 0:
            continue
        inside = np.ones(x.shape, bool)
        for i, j in ((a, b), (b, c), (c, a)):
            dx, dy = vx[j] - vx[i], vy[j] - vy[i]
            edge = dx * (py - vy[i]) - dy * (px - vx[i])  # > 0 on the interior side
            # Top-left rule as seen in the image (row 0 at the top), which is what Mesa does with
            # GL's lower-left origin: in y-up window coordinates left and *bottom* edges own
            # their pixel centres (counter-clockwise: a left edge goes down, a bottom edge right)
            owns_centres = dy < 0 or (dy == 0 and dx > 0)
            inside &= (edge > 0) | ((edge == 0) & owns_centres)
        covered |= inside
    return covered


def _area2(vx: np.ndarray, vy: np.ndarray, a: int, b: int, c: int) -> int:
    return int((vx[b] - vx[a]) * (vy[c] - vy[a]) - (vy[b] - vy[a]) * (vx[c] - vx[a]))


def _perspective_weights(win: np.ndarray, px: np.ndarray, py: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Per lane: weights over the 4 corners (perspective-correct) and gl_FragCoord, float64.

    A lane uses the triangle on its side of the shared diagonal 0-3, so helper lanes outside the
    quad extrapolate the plane of the nearer triangle (the two planes agree: the quad is flat).
    """
    d0, d3, c1 = win[0], win[3], win[1]
    side = (d3[0] - d0[0]) * (py - d0[1]) - (d3[1] - d0[1]) * (px - d0[0])
    side_of_1 = (d3[0] - d0[0]) * (c1[1] - d0[1]) - (d3[1] - d0[1]) * (c1[0] - d0[0])
    use_first = np.sign(side) == np.sign(side_of_1)
    weights = np.zeros((px.size, 4))
    frag = np.zeros((px.size, 4))
    for tri, mask in zip(QUAD_TRIANGLES, (use_first, ~use_first)):
        if not mask.any():
            continue
        lam = _screen_barycentrics(win[list(tri), :2], px[mask], py[mask])  # (m, 3)
        inv_w = win[list(tri), 3]
        persp = lam * inv_w
        total = persp.sum(axis=1, keepdims=True)
        weights[np.ix_(mask, tri)] = persp / total
        frag[mask, 2] = lam @ win[list(tri), 2]
        frag[mask, 3] = total[:, 0]
    frag[:, 0], frag[:, 1] = px, py
    return weights, frag


def _screen_barycentrics(tri_xy: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    (x0, y0), (x1, y1), (x2, y2) = tri_xy
    area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0)
    l1 = ((px - x0) * (y2 - y0) - (py - y0) * (x2 - x0)) / area
    l2 = ((x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)) / area
    return np.column_stack([1.0 - l1 - l2, l1, l2])
