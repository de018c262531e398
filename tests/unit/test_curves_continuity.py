"""Continuity at joins (section 11.1.2): joins built to be C0 only, G1 not C1, C1 not C2, C2."""

import numpy as np
import pytest

from sintesis.curves import Bezier, BSpline, Hermite, continuity
from sintesis.errors import CurveError, ParameterError

A = np.array([[0.0, 0.0, 0.0], [1.0, 2.0, 0.0], [3.0, 3.0, 1.0], [4.0, 1.0, 1.0]])
P1, P2, P3 = A[1], A[2], A[3]


def _b(*rows):
    return Bezier(np.array(rows, float))


def test_discontinuous():
    c = continuity(Bezier(A), _b(P3 + [0, 0.1, 0], [5, 0, 0], [6, 1, 0], [7, 0, 0]))
    assert c.holds == ()
    assert c.position_gap == pytest.approx(0.1)


def test_c0_only():
    c = continuity(Bezier(A), _b(P3, [5, 3, 0], [6, 1, 0], [7, 0, 0]))
    assert (c.c0, c.g0, c.g1, c.c1, c.c2) == (True, True, False, False, False)
    assert c.position_gap == 0.0 and c.tangent_angle > 0.1


def test_g1_not_c1():
    q1 = P3 + 2 * (P3 - P2)  # same direction, twice the length
    c = continuity(Bezier(A), _b(P3, q1, [8, 0, 0], [9, 1, 0]))
    assert c.g1 and not c.c1 and not c.c2
    assert c.first_derivative_gap == pytest.approx(3 * np.linalg.norm(P3 - P2))
    assert c.tangent_angle < 1e-7


def test_opposite_tangents_are_not_g1():
    q1 = P3 - (P3 - P2)  # back along the same line
    c = continuity(Bezier(A), _b(P3, q1, [8, 0, 0], [9, 1, 0]))
    assert c.c0 and not c.g1 and c.tangent_angle == pytest.approx(np.pi)


def test_c1_not_c2():
    q1 = 2 * P3 - P2
    c = continuity(Bezier(A), _b(P3, q1, [9, 0, 0], [10, 2, 0]))
    assert c.c1 and c.g1 and not c.c2
    assert c.first_derivative_gap < 1e-12 and c.second_derivative_gap > 1


def test_c2_bezier_and_split_bspline():
    q1 = 2 * P3 - P2
    q2 = P1 - 4 * P2 + 4 * P3  # from Q_a''(1) = Q_b''(0)
    c = continuity(Bezier(A), _b(P3, q1, q2, [10, 2, 0]))
    assert c.holds == ("C0", "C1", "C2", "G0", "G1")
    pts = np.random.default_rng(1).normal(size=(7, 3))
    a, b = BSpline(pts[:5]), BSpline(pts[2:])  # sharing three control points: the same curve, split
    assert continuity(a, b).c2


def test_hermite_joins_and_zero_tangent():
    a = Hermite([0, 0], [1, 0], [1, 1], [1, 0])
    assert continuity(a, Hermite([1, 0], [2, 1], [1, 0], [0, 1])).c1
    g = continuity(a, Hermite([1, 0], [2, 1], [0.5, 0], [0, 1]))
    assert g.g1 and not g.c1
    # C1 with zero tangents on both sides: no tangent direction, so not G1 (Exercise 11.5).
    z = continuity(Hermite([0, 0], [1, 0], [1, 1], [0, 0]), Hermite([1, 0], [2, 1], [0, 0], [0, 1]))
    assert z.c1 and not z.g1


def test_tolerance_argument_and_errors():
    b = _b(P3 + [1e-4, 0, 0], 2 * P3 - P2, [9, 0, 0], [10, 2, 0])
    assert not continuity(Bezier(A), b).c0
    assert continuity(Bezier(A), b, atol=1e-3).c0
    assert "C0" in str(continuity(Bezier(A), b, atol=1e-3))
    with pytest.raises(CurveError):
        continuity(Bezier(A), Bezier(A[:, :2]))
    with pytest.raises(ParameterError):
        continuity(Bezier(A), A)
