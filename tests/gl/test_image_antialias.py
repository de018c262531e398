"""Antialiasing (section 9.3): multisampling and FXAA against a 16×16 supersampled edge."""

import numpy as np
import pytest

from sintesis import imaging
from sintesis.gl.context import get_context

SIZE = 64
SLOPE, OFFSET = 0.37, 20.0  # the edge y = 0.37 x + 20 (pixels, y down); black below it


def edge_triangles() -> np.ndarray:
    x0, x1 = -2.0, SIZE + 2.0
    q = [(x0, SLOPE * x0 + OFFSET), (x1, SLOPE * x1 + OFFSET), (x1, SIZE + 6.0), (x0, SIZE + 6.0)]
    return np.array([q[0], q[1], q[2], q[0], q[2], q[3]])


@pytest.fixture(scope="module")
def reference() -> np.ndarray:
    """Exact-enough grey levels: the edge's coverage of each pixel from 16×16 samples, in numpy."""
    s = (np.arange(16) + 0.5) / 16
    ys, xs = np.mgrid[0:SIZE, 0:SIZE]
    sx = xs[..., None, None] + s[None, None, None, :]
    sy = ys[..., None, None] + s[None, None, :, None]
    coverage = (sy > SLOPE * sx + OFFSET).mean(axis=(2, 3))
    return 255.0 * (1.0 - coverage)


def edge_error(img: np.ndarray, reference: np.ndarray) -> float:
    return float(np.abs(img[..., 0].astype(np.float64) - reference).mean())


def test_multisampling_reduces_edge_error(reference):
    aliased, s0 = imaging.draw_triangles(edge_triangles(), (SIZE, SIZE), samples=0)
    smooth, s4 = imaging.draw_triangles(edge_triangles(), (SIZE, SIZE), samples=4)
    assert s0 == 0 and s4 >= 4
    e0, e4 = edge_error(aliased, reference), edge_error(smooth, reference)
    assert e0 > 0.5                 # stairs: each pixel is all or nothing
    assert e4 < 0.55 * e0           # 4 samples: partial coverage
    assert set(np.unique(aliased[..., 0])) <= {0, 255}
    assert len(np.unique(smooth[..., 0])) > 2


def test_samples_obtained_are_reported():
    max_samples = get_context().info["GL_MAX_SAMPLES"]
    for asked in (0, 4, 8):
        img, got = imaging.draw_lines([(4, 4, 60, 30), (4, 60, 60, 10)], (SIZE, SIZE), samples=asked)
        assert img.shape == (SIZE, SIZE, 4)
        assert img[..., 0].min() < 128  # the lines were drawn
        if asked == 0:
            assert got == 0
        else:
            assert min(asked, max_samples) <= got <= max(asked, max_samples)


def test_fxaa_smooths_an_aliased_edge(reference):
    aliased, _ = imaging.draw_triangles(edge_triangles(), (SIZE, SIZE), samples=0)
    smoothed = imaging.fxaa(aliased)
    assert edge_error(smoothed, reference) < 0.7 * edge_error(aliased, reference)
    np.testing.assert_array_equal(smoothed[..., 3], aliased[..., 3])


def test_fxaa_leaves_flat_and_gentle_images_alone():
    flat = np.full((20, 30, 3), 120, np.uint8)
    np.testing.assert_array_equal(imaging.fxaa(flat), flat)
    ramp = np.tile(np.linspace(60, 70, 30).astype(np.uint8), (20, 1))[..., None].repeat(3, axis=2)
    np.testing.assert_array_equal(imaging.fxaa(ramp), ramp)  # contrast below the edge threshold


def test_fxaa_as_post_processing_step(reference):
    aliased, _ = imaging.draw_triangles(edge_triangles(), (SIZE, SIZE), samples=0)
    np.testing.assert_array_equal(imaging.apply_post(aliased, ["fxaa"]), imaging.fxaa(aliased))
