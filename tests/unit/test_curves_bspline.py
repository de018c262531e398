"""Uniform cubic B-splines (eq 11.26) against scipy.interpolate.BSpline with uniform knots."""

import numpy as np
import pytest
from scipy.interpolate import BSpline as SciBSpline

from sintesis.curves import M_BS, BSpline, bspline, continuity
from sintesis.curves.bspline import BSpline as BS2
from sintesis.errors import CurveError


def _scipy(points):
    """Uniform knots t_j = j − 3: the base interval [t_3, t_{m+1}] = [0, m − 2] is the book's u range."""
    m = len(points) - 1
    t = np.arange(m + 5, dtype=float) - 3.0
    return SciBSpline(t, points, 3)


@pytest.mark.parametrize("count", [4, 5, 8, 13])
def test_open_bspline_matches_scipy(count):
    rng = np.random.default_rng(count)
    p = rng.normal(size=(count, 3))
    segs = count - 3
    u = np.linspace(0, segs, 20 * segs + 1)
    ref = _scipy(p)
    for k in range(3):
        np.testing.assert_allclose(bspline(p, u, derivative=k), ref(u, nu=k), atol=1e-12)


def test_closed_bspline_repeats_first_three_points_and_closes_c2():
    rng = np.random.default_rng(7)
    p = rng.normal(size=(6, 2))
    c = BSpline(p, closed=True)
    assert c.segments == 6 and c.domain == (0.0, 6.0)
    u = np.linspace(0, 6, 121)
    ref = _scipy(np.concatenate([p, p[:3]]))
    np.testing.assert_allclose(c.point(u), ref(u), atol=1e-12)
    # The curve closes on itself with C2 at the seam: its end joins its own start.
    assert continuity(c, c).c2
    np.testing.assert_allclose(c.control_polygon(), np.concatenate([p, p[:1]]))


def test_segment_is_book_matrix_form():
    p = np.random.default_rng(2).normal(size=(7, 3))
    u = 2.0 + np.linspace(0, 1, 9)[:-1]
    t = u - 2.0
    U4 = np.stack([t ** 3, t ** 2, t, np.ones_like(t)], 1)
    np.testing.assert_allclose(bspline(p, u), U4 @ M_BS @ p[2:6], atol=1e-13)
    # eq 11.27 expanded: Q(0) of a segment = (P(i-3) + 4 P(i-2) + P(i-1)) / 6
    np.testing.assert_allclose(bspline(p, 0.0), (p[0] + 4 * p[1] + p[2]) / 6)
    assert BS2 is BSpline


def test_last_parameter_is_end_of_last_segment_and_outside_raises():
    p = np.random.default_rng(4).normal(size=(5, 3))
    np.testing.assert_allclose(bspline(p, 2.0), (p[2] + 4 * p[3] + p[4]) / 6, atol=1e-14)
    np.testing.assert_allclose(bspline(p, 2.0 + 1e-12), bspline(p, 2.0))  # rounding is clamped
    for bad in (-0.01, 2.001, np.nan):
        with pytest.raises(CurveError):
            bspline(p, [0.5, bad])


def test_bspline_derivatives_match_finite_differences_across_joins():
    p = np.random.default_rng(5).normal(size=(9, 3))
    c = BSpline(p)
    u = np.linspace(0.01, c.segments - 0.01, 37)  # includes points near and across the knots
    h = 1e-5
    fd1 = (c.point(u + h) - c.point(u - h)) / (2 * h)
    np.testing.assert_allclose(c.derivative(u, 1), fd1, atol=1e-6)
    h = 1e-4
    fd2 = (c.point(u + h) - 2 * c.point(u) + c.point(u - h)) / h ** 2
    # At a knot Q''' jumps, so the central difference there is only O(h) accurate.
    np.testing.assert_allclose(c.derivative(u, 2), fd2, atol=1e-3)
