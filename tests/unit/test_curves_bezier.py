"""Bézier curves: matrix form (eq 11.17), de Casteljau and the Bernstein sum (eq 11.22) agree, any degree."""

from math import comb

import numpy as np
import pytest
from geomdl import BSpline as GBSpline

from sintesis import curves
from sintesis.curves import M_B, M_H, M_HB, Bezier, bezier, bezier_bernstein, de_casteljau

U = np.linspace(0.0, 1.0, 57)


def _bernstein_reference(p, u):
    """Eq 11.22 written independently: Σ_k P_k C(n,k) u^k (1-u)^(n-k), one term at a time."""
    n = len(p) - 1
    out = np.zeros((len(u), p.shape[1]))
    for k in range(n + 1):
        for j, t in enumerate(u):
            out[j] += p[k] * comb(n, k) * t ** k * (1 - t) ** (n - k)
    return out


@pytest.mark.parametrize("degree", range(1, 11))
def test_bezier_any_degree_matches_bernstein_and_de_casteljau(degree):
    rng = np.random.default_rng(degree)
    p = rng.normal(size=(degree + 1, 3))
    ref = _bernstein_reference(p, U)
    np.testing.assert_allclose(bezier(p, U), ref, atol=1e-12)
    np.testing.assert_allclose(de_casteljau(p, U), ref, atol=1e-12)
    np.testing.assert_allclose(bezier_bernstein(p, U), ref, atol=1e-12)


def test_cubic_matrix_form_is_book_matrix_and_hermite_product():
    np.testing.assert_array_equal(M_H @ M_HB, M_B)  # eq 11.17: M_B = M_H·M_HB
    rng = np.random.default_rng(3)
    p = rng.normal(size=(4, 2))
    u = rng.uniform(size=40)
    U4 = np.stack([u ** 3, u ** 2, u, np.ones_like(u)], 1)
    np.testing.assert_allclose(bezier(p, u), U4 @ M_B @ p, atol=1e-13)


@pytest.mark.parametrize("degree", [2, 3, 5, 8])
def test_bezier_matches_geomdl_clamped_bspline(degree):
    rng = np.random.default_rng(10 + degree)
    p = rng.normal(size=(degree + 1, 3))
    c = GBSpline.Curve()
    c.degree = degree
    c.ctrlpts = p.tolist()
    c.knotvector = [0.0] * (degree + 1) + [1.0] * (degree + 1)
    ref = np.array(c.evaluate_list(U.tolist()))
    np.testing.assert_allclose(bezier(p, U), ref, atol=1e-10)


def test_endpoints_and_end_tangents():
    p = np.array([[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 2]], float)
    b = Bezier(p)
    np.testing.assert_allclose(b.point([0.0, 1.0]), p[[0, 3]])
    # eq 11.12: R1 = 3(P2 − P1), R4 = 3(P4 − P3)
    np.testing.assert_allclose(b.derivative(0.0), 3 * (p[1] - p[0]))
    np.testing.assert_allclose(b.derivative(1.0), 3 * (p[3] - p[2]))
    assert b.point(0.5).shape == (3,)
    assert b.point(np.zeros((2, 5))).shape == (2, 5, 3)


@pytest.mark.parametrize("degree", [1, 2, 3, 4, 7])
def test_bezier_derivatives_match_finite_differences(degree):
    rng = np.random.default_rng(20 + degree)
    p = rng.normal(size=(degree + 1, 3))
    u = np.linspace(0.05, 0.95, 19)
    h = 1e-5
    d1 = (bezier(p, u + h) - bezier(p, u - h)) / (2 * h)
    np.testing.assert_allclose(bezier(p, u, derivative=1), d1, atol=1e-6 * max(1, np.abs(d1).max()))
    h = 1e-4
    d2 = (bezier(p, u + h) - 2 * bezier(p, u) + bezier(p, u - h)) / h ** 2
    np.testing.assert_allclose(bezier(p, u, derivative=2), d2, atol=1e-4 * max(1, np.abs(d2).max()))


def test_derivative_above_degree_is_zero_and_line_is_linear():
    p = np.array([[0.0, 0.0], [2.0, 4.0]])
    np.testing.assert_allclose(bezier(p, U), U[:, None] * p[1])
    np.testing.assert_allclose(bezier(p, U, derivative=1), np.tile(p[1], (len(U), 1)))
    np.testing.assert_array_equal(bezier(p, U, derivative=2), 0.0)
    cubic = np.random.default_rng(0).normal(size=(4, 3))
    np.testing.assert_allclose(bezier(cubic, U, derivative=4), 0.0)


def test_bernstein_partition_of_unity_and_matrix_derivative():
    u = np.linspace(0, 1, 11)
    for n in (1, 3, 6):
        np.testing.assert_allclose(curves.bernstein_matrix(n, u).sum(1), 1.0)
        np.testing.assert_allclose(curves.bernstein_matrix(n, u, 1).sum(1), 0.0, atol=1e-12)
        h = 1e-6
        fd = (curves.bernstein_matrix(n, u[1:-1] + h) - curves.bernstein_matrix(n, u[1:-1] - h)) / (2 * h)
        np.testing.assert_allclose(curves.bernstein_matrix(n, u[1:-1], 1), fd, atol=1e-6)


def test_million_points_vectorised_shape():
    p = np.random.default_rng(1).normal(size=(4, 3))
    q = bezier(p, np.linspace(0, 1, 200_000))
    assert q.shape == (200_000, 3) and np.isfinite(q).all()
