"""Per-pixel and geometric effects of chapter 9 against numpy, scipy and OpenCV.

Images are 37×23 (an odd width, so row-alignment mistakes show) or small
crops of skimage's photographs.
"""

import cv2
import numpy as np
import pytest
import scipy.ndimage as ndi
import skimage.data

from sintesis import imaging
from sintesis.errors import ImageError, ParameterError


@pytest.fixture(scope="module")
def rgb():
    return np.random.default_rng(7).integers(0, 256, (23, 37, 3), dtype=np.uint8)


@pytest.fixture(scope="module")
def rgba():
    return np.random.default_rng(8).integers(0, 256, (23, 37, 4), dtype=np.uint8)


@pytest.fixture(scope="module")
def photo():
    """A smooth real photograph: chelsea, 3× smaller, 40×56."""
    img = skimage.data.chelsea()[::6, ::6][:40, :56]
    return np.ascontiguousarray(img)


def levels(a, b) -> int:
    return int(np.abs(a.astype(np.int32) - b.astype(np.int32)).max())


def test_brightness_matches_numpy(rgb):
    out = imaging.brightness(rgb, 1.6)
    assert out.shape == rgb.shape and out.dtype == np.uint8
    assert levels(out, np.clip(np.round(rgb * 1.6), 0, 255)) <= 1
    assert levels(imaging.brightness(rgb, 0.5), np.round(rgb * 0.5)) <= 1


def test_negative_and_alpha_kept(rgba):
    out = imaging.negative(rgba)
    assert levels(out[..., :3], 255 - rgba[..., :3]) == 0
    np.testing.assert_array_equal(out[..., 3], rgba[..., 3])


@pytest.mark.parametrize("weights, w", [("average", (1 / 3, 1 / 3, 1 / 3)), ("rec709", (0.2126, 0.7152, 0.0722))])
def test_grayscale_formula(rgb, weights, w):
    out = imaging.grayscale(rgb, weights)
    expected = np.round(rgb.astype(np.float64) @ np.array(w))
    for c in range(3):
        assert levels(out[..., c], expected) <= 1


def test_blend_and_difference_against_numpy(rgba):
    other = np.random.default_rng(9).integers(0, 256, rgba.shape, dtype=np.uint8)
    for alpha in (0.0, 0.33, 0.66, 1.0):
        out = imaging.blend(rgba, other, alpha)
        assert levels(out, np.round(rgba * (1 - alpha) + other * alpha)) <= 1
    diff = imaging.difference(rgba, other)
    assert levels(diff[..., :3], np.abs(rgba[..., :3].astype(int) - other[..., :3])) == 0
    np.testing.assert_array_equal(diff[..., 3], np.maximum(rgba[..., 3], other[..., 3]))


def test_two_images_must_match(rgb):
    with pytest.raises(ImageError, match="37x23 and 36x23"):
        imaging.blend(rgb, rgb[:, :36], 0.5)
    with pytest.raises(ParameterError, match=r"\[0, 1\]"):
        imaging.blend(rgb, rgb, 1.5)


def test_flips_against_numpy(rgb):
    np.testing.assert_array_equal(imaging.flip(rgb, "horizontal"), rgb[:, ::-1])
    np.testing.assert_array_equal(imaging.flip(rgb, "vertical"), rgb[::-1])
    np.testing.assert_array_equal(imaging.flip(rgb, "both"), rgb[::-1, ::-1])


def test_dtypes_and_channels(rgb):
    grey = rgb[..., 0]
    out = imaging.negative(grey)
    assert out.shape == grey.shape
    np.testing.assert_array_equal(out, 255 - grey)
    f = rgb.astype(np.float32) / 255
    out = imaging.brightness(f, 1.6)
    assert out.dtype == np.float32
    np.testing.assert_allclose(out, f * 1.6, atol=1e-6)  # float results are not clamped
    assert imaging.negative(f.astype(np.float64)).dtype == np.float64
    la = np.stack([grey, np.full_like(grey, 200)], axis=-1)
    out = imaging.negative(la)
    np.testing.assert_array_equal(out[..., 0], 255 - grey)
    np.testing.assert_array_equal(out[..., 1], 200)
    with pytest.raises(ImageError, match="uint8 or float"):
        imaging.negative(rgb.astype(np.int64))
    with pytest.raises(ImageError, match="shape"):
        imaging.negative(np.zeros((4, 4, 5), np.uint8))


def test_scale_halves_by_averaging_2x2():
    img = np.random.default_rng(3).integers(0, 256, (24, 36, 3), dtype=np.uint8)
    out = imaging.scale(img, 0.5)
    assert out.shape == (12, 18, 3)
    mean = img.reshape(12, 2, 18, 2, 3).astype(np.float64).mean(axis=(1, 3))
    assert levels(out, np.round(mean)) <= 1


@pytest.mark.parametrize("factor", [0.37, 1.7, 2.0])
def test_scale_keeps_aspect_and_matches_opencv(photo, factor):
    out = imaging.scale(photo, factor)
    h, w = photo.shape[:2]
    assert out.shape[:2] == (int(np.floor(h * factor + 0.5)), int(np.floor(w * factor + 0.5)))
    ref = cv2.resize(photo, (out.shape[1], out.shape[0]), interpolation=cv2.INTER_LINEAR)
    diff = np.abs(out.astype(int) - ref)
    assert diff.max() <= 2 and diff.mean() < 0.5


def _swirl_reference(img, angle, radius, center):
    """The swirl mapping in numpy, sampled bilinearly with clamp-to-edge (scipy map_coordinates)."""
    h, w = img.shape[:2]
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    cx, cy, r_max = center[0] * w, center[1] * h, radius * min(w, h)
    dx, dy = xs - cx, ys - cy
    r = np.hypot(dx, dy)
    theta = np.where(r < r_max, angle * (1 - r / r_max) ** 2, 0.0)
    sx = cx + np.cos(theta) * dx - np.sin(theta) * dy
    sy = cy + np.sin(theta) * dx + np.cos(theta) * dy
    chans = [ndi.map_coordinates(img[..., c].astype(np.float64), [sy - 0.5, sx - 0.5], order=1, mode="nearest")
             for c in range(img.shape[2])]
    return np.stack(chans, axis=-1)


@pytest.mark.parametrize("angle, radius, center", [(3.0, 0.5, (0.5, 0.5)), (-1.5, 0.8, (0.3, 0.6))])
def test_swirl_matches_numpy_mapping(photo, angle, radius, center):
    out = imaging.swirl(photo, np.degrees(angle), radius, center)  # the reference turns by radians
    ref = _swirl_reference(photo, angle, radius, center)
    diff = np.abs(out.astype(np.float64) - ref)
    assert diff.max() <= 2 and diff.mean() < 0.4
    assert levels(out, photo) > 20  # it did turn something
    # Outside the circle the image is untouched.
    h, w = photo.shape[:2]
    ys, xs = np.mgrid[0:h, 0:w] + 0.5
    outside = np.hypot(xs - center[0] * w, ys - center[1] * h) > radius * min(w, h) + 1
    assert levels(out[outside], photo[outside]) <= 1


def test_readback_of_odd_widths_is_row_exact():
    # Listing 9.4: pack alignment 1, so 3-byte pixels on odd widths come back in place.
    for w in (1, 3, 37, 61):
        img = np.random.default_rng(w).integers(0, 256, (5, w, 3), dtype=np.uint8)
        np.testing.assert_array_equal(imaging.chain(img, [("brightness", 1.0)]), img)
