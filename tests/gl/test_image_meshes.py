"""Mesh warping (Figure 9.5) and morphing (section 9.4) against numpy and scipy."""

import numpy as np
import pytest
import scipy.ndimage as ndi
import skimage.data

from sintesis import imaging
from sintesis.passes.image.geometric import grid_vertices


@pytest.fixture(scope="module")
def photos():
    a = np.ascontiguousarray(skimage.data.astronaut()[::8, ::8][:48, :64])
    b = np.ascontiguousarray(skimage.data.coffee()[::8, ::8][:48, :64])
    return a, b


def levels(a, b) -> int:
    return int(np.abs(a.astype(np.int32) - b.astype(np.int32)).max())


def test_warp_without_displacement_is_the_identity(photos):
    a = photos[0]
    assert levels(imaging.warp(a, None, (8, 6)), a) <= 1


def test_warp_by_a_constant_offset_shifts_the_image(photos):
    a = np.concatenate([photos[0], np.full(photos[0].shape[:2] + (1,), 255, np.uint8)], axis=2)
    grid = (8, 6)
    d = np.zeros(grid_vertices(grid, (64, 48)).shape)
    d[..., 0], d[..., 1] = 3, 2  # 3 px right, 2 px down
    out = imaging.warp(a, d, grid)
    assert levels(out[2:, 3:], a[:-2, :-3]) <= 1
    assert out[:2, :, 3].max() == 0 and out[:, :3, 3].max() == 0  # uncovered: transparent


def test_warp_with_an_affine_mesh_matches_map_coordinates(photos):
    a = photos[0]
    grid, size = (8, 6), (64, 48)
    v = grid_vertices(grid, size)
    c = np.array([32.0, 24.0])
    s = np.array([1.25, 0.8])  # stretch x, squeeze y
    out = imaging.warp(a, (c + (v - c) * s) - v, grid)
    ys, xs = np.mgrid[0:48, 0:64] + 0.5
    sx, sy = c[0] + (xs - c[0]) / s[0], c[1] + (ys - c[1]) / s[1]
    ref = np.stack([ndi.map_coordinates(a[..., k].astype(float), [sy - 0.5, sx - 0.5], order=1, mode="nearest")
                    for k in range(3)], axis=-1)
    covered = (np.abs(ys - c[1]) < 24 * 0.8 - 1)  # rows the squeezed mesh still covers
    diff = np.abs(out[covered].astype(float) - ref[covered])
    assert diff.max() <= 2 and diff.mean() < 0.5
    assert out[np.abs(ys - c[1]) > 24 * 0.8].max() == 0  # rows it no longer reaches


def test_ripple_moves_the_inside_and_keeps_the_frame_covered(photos):
    a = np.concatenate([photos[0], np.full(photos[0].shape[:2] + (1,), 255, np.uint8)], axis=2)
    out = imaging.warp(a, "ripple", (16, 16))
    assert out[..., 3].min() == 255
    assert levels(out[10:-10, 10:-10], a[10:-10, 10:-10]) > 30


def test_cross_dissolve_is_a_blend(photos):
    a, b = photos
    for t in (0.25, 0.5):
        assert levels(imaging.morph(a, b, t), imaging.blend(a, b, t)) <= 1


def test_morph_with_pairs_starts_at_a_and_ends_at_b(photos):
    a, b = photos
    pairs = np.array([[20, 20, 28, 16], [44, 30, 40, 34]], float)
    assert levels(imaging.morph(a, b, 0.0, (8, 8), pairs=pairs), a) <= 1
    assert levels(imaging.morph(a, b, 1.0, (8, 8), pairs=pairs), b) <= 1
    middle = imaging.morph(a, b, 0.5, (8, 8), pairs=pairs)
    assert levels(middle, imaging.blend(a, b, 0.5)) > 10  # the meshes moved
    frames = list(imaging.morph_frames(a, b, 5, (8, 8), pairs=pairs))
    assert len(frames) == 5
    np.testing.assert_array_equal(frames[2], middle)
    assert levels(frames[0], a) <= 1 and levels(frames[-1], b) <= 1
