"""Hermite curves (eq 11.11), piecewise Hermite, Catmull-Rom, and the solenoid (figure 11.1)."""

import numpy as np
import pytest

from sintesis.curves import (M_H, Bezier, CatmullRom, Hermite, HermiteSpline, catmull_rom, continuity,
                             hermite, solenoid, solenoid_curve)

P1, P4 = np.array([0.0, 0.0, 0.0]), np.array([4.0, 1.0, -1.0])
R1, R4 = np.array([3.0, 5.0, 0.0]), np.array([2.0, -4.0, 1.0])


def test_hermite_endpoints_and_tangents():
    np.testing.assert_allclose(hermite(P1, P4, R1, R4, [0.0, 1.0]), [P1, P4])
    np.testing.assert_allclose(hermite(P1, P4, R1, R4, [0.0, 1.0], derivative=1), [R1, R4])


def test_hermite_is_book_equation_and_equals_its_bezier():
    u = np.linspace(0, 1, 33)
    U4 = np.stack([u ** 3, u ** 2, u, np.ones_like(u)], 1)
    np.testing.assert_allclose(hermite(P1, P4, R1, R4, u), U4 @ M_H @ np.stack([P1, P4, R1, R4]), atol=1e-13)
    # eq 11.12 backwards: the Bézier with P2 = P1 + R1/3, P3 = P4 − R4/3 is the same curve.
    h = Hermite(P1, P4, R1, R4)
    np.testing.assert_allclose(h.point(u), Bezier(h.control_points).point(u), atol=1e-13)


def test_hermite_derivatives_match_finite_differences():
    h = Hermite(P1, P4, R1, R4)
    u = np.linspace(0.02, 0.98, 25)
    e = 1e-5
    np.testing.assert_allclose(h.derivative(u, 1), (h.point(u + e) - h.point(u - e)) / (2 * e), atol=1e-6)
    e = 1e-4
    fd2 = (h.point(u + e) - 2 * h.point(u) + h.point(u - e)) / e ** 2
    np.testing.assert_allclose(h.derivative(u, 2), fd2, atol=1e-4)
    np.testing.assert_allclose(h.derivative(u, 3), np.tile(6 * (2 * P1 - 2 * P4 + R1 + R4), (len(u), 1)))


def test_hermite_spline_c1_joins():
    pts = np.array([[0, 0], [1, 2], [3, 1], [4, 4]], float)
    tan = np.array([[1, 1], [2, 0], [0, 2], [1, -1]], float)
    s = HermiteSpline(pts, tan)
    np.testing.assert_allclose(s.point([0, 1, 2, 3]), pts, atol=1e-14)
    np.testing.assert_allclose(s.derivative([0, 1, 2, 3], 1), tan, atol=1e-14)


def test_catmull_rom_interpolates_and_equals_hermite_with_its_tangents():
    rng = np.random.default_rng(11)
    p = rng.normal(size=(6, 3))
    cr = CatmullRom(p)
    np.testing.assert_allclose(cr.point(np.arange(6.0)), p, atol=1e-13)
    ext = np.concatenate([2 * p[:1] - p[1:2], p, 2 * p[-1:] - p[-2:-1]])
    tan = (ext[2:] - ext[:-2]) / 2
    u = np.linspace(0, 5, 101)
    np.testing.assert_allclose(cr.point(u), HermiteSpline(p, tan).point(u), atol=1e-12)
    np.testing.assert_allclose(catmull_rom(p, u, derivative=1), HermiteSpline(p, tan).derivative(u), atol=1e-12)
    closed = CatmullRom(p, closed=True)
    assert closed.domain == (0.0, 6.0)
    np.testing.assert_allclose(closed.point(6.0), p[0], atol=1e-13)
    assert continuity(closed, closed).c1


def test_catmull_rom_derivatives_match_finite_differences_inside_segments():
    p = np.random.default_rng(12).normal(size=(5, 2))
    cr = CatmullRom(p)
    u = np.concatenate([k + np.linspace(0.1, 0.9, 5) for k in range(4)])
    e = 1e-5
    np.testing.assert_allclose(cr.derivative(u, 1), (cr.point(u + e) - cr.point(u - e)) / (2 * e), atol=1e-6)
    e = 1e-4
    np.testing.assert_allclose(cr.derivative(u, 2), (cr.point(u + e) - 2 * cr.point(u) + cr.point(u - e)) / e ** 2,
                               atol=1e-4)


def test_solenoid_is_a_helix_and_its_cubic_segments_follow_it():
    u = np.linspace(0, 1, 201)
    q = solenoid(u, turns=4, radius=1.5, height=3.0)
    np.testing.assert_allclose(np.hypot(q[:, 0], q[:, 2]), 1.5)
    np.testing.assert_allclose(q[:, 1], 3.0 * u)
    e = 1e-6
    fd = (solenoid(u[1:-1] + e, 4, 1.5, 3.0) - solenoid(u[1:-1] - e, 4, 1.5, 3.0)) / (2 * e)
    np.testing.assert_allclose(solenoid(u[1:-1], 4, 1.5, 3.0, derivative=1), fd, atol=1e-5)
    fd2 = (solenoid(u[1:-1] + e, 4, 1.5, 3.0, 1) - solenoid(u[1:-1] - e, 4, 1.5, 3.0, 1)) / (2 * e)
    np.testing.assert_allclose(solenoid(u[1:-1], 4, 1.5, 3.0, derivative=2), fd2, atol=1e-4 * np.abs(fd2).max())
    s = solenoid_curve(turns=4, radius=1.5, height=3.0, segments_per_turn=12)
    assert s.segments == 48
    dense = s.point(np.linspace(0, s.segments, 2001))
    assert np.abs(np.hypot(dense[:, 0], dense[:, 2]) - 1.5).max() < 1e-3  # cubics hug the circle
    # Arc length of a helix: sqrt((2π r turns)² + h²).
    assert s.length() == pytest.approx(np.hypot(2 * np.pi * 1.5 * 4, 3.0), rel=5e-4)  # cubic approximation
