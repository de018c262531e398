"""Arc-length reparameterisation: constant-speed points (three.js getPointAt vs getPoint)."""

import numpy as np
import pytest

from sintesis.curves import Bezier, BSpline, CatmullRom, arc_length_table, point_at
from sintesis.errors import CurveError

CURVES = [
    Bezier([[0, 0], [3, 4], [0.5, 1], [4, 0]]),
    Bezier([[0, 0], [0.1, 0.3], [0.2, 0.5], [1, 1], [3, 1.5], [5, 0.5], [6, 0]]),
    BSpline([[0, 0, 0], [1, 3, 0], [2, -1, 1], [4, 2, 0], [6, 0, -1], [6, 4, 0]]),
    CatmullRom([[0, 0], [1, 0.5], [1.5, 2], [4, 3], [7, 2]]),
]


@pytest.mark.parametrize("curve", CURVES, ids=["cubic", "degree6", "bspline", "catmull-rom"])
def test_point_at_is_evenly_spaced_within_one_percent(curve):
    n = 201
    p = curve.point_at(np.linspace(0, 1, n))
    step = np.linalg.norm(np.diff(p, axis=0), axis=1)
    assert np.abs(step / step.mean() - 1).max() < 0.01
    # Sanity: the same curves sampled evenly in u are not evenly spaced (the test can fail).
    q = curve.sample(n)
    qs = np.linalg.norm(np.diff(q, axis=0), axis=1)
    assert np.abs(qs / qs.mean() - 1).max() > 0.05
    np.testing.assert_allclose(p[[0, -1]], curve.point(list(curve.domain)), atol=1e-12)


def test_length_of_curves_with_known_length():
    # A straight cubic with uneven control points: length is the chord.
    line = Bezier([[0, 0, 0], [0.1, 0.2, 0.2], [0.2, 0.4, 0.4], [3, 6, 6]])
    assert line.length() == pytest.approx(9.0, rel=1e-12)
    # A parabola y = x², x ∈ [0, 1] as a quadratic Bézier: L = (2√5 + asinh 2)/4.
    par = Bezier([[0, 0], [0.5, 0], [1, 1]])
    assert par.length() == pytest.approx((2 * np.sqrt(5) + np.arcsinh(2)) / 4, rel=1e-10)
    t = arc_length_table(par, 8)
    assert t.length == pytest.approx(par.length(), rel=1e-8)
    assert np.all(np.diff(t.s) > 0) and t.s[0] == 0


@pytest.mark.parametrize("curve", CURVES + [CatmullRom([[0, 0], [0.2, 0.1], [3, 2], [3.1, 2.2], [6, 0]])],
                         ids=["cubic", "degree6", "bspline", "catmull-rom", "near-stop"])
def test_u_at_inverts_the_arc_length_and_tangent_is_unit(curve):
    c = curve  # the last one nearly stops (|Q'| ≈ 0.03) and turns sharply: Newton alone overshoots
    t = c.arc_length()
    f = np.linspace(0, 1, 33)
    u = t.u_at(f)
    assert np.all(np.diff(u) > 0)
    # Arc length from the start to u(f), integrated independently with a fine trapezoid rule.
    uu = np.linspace(0, c.domain[1], 400001)
    sp = np.linalg.norm(c.derivative(uu, 1), axis=1)
    cum = np.concatenate([[0], np.cumsum((sp[1:] + sp[:-1]) / 2 * np.diff(uu))])
    np.testing.assert_allclose(np.interp(u, uu, cum) / cum[-1], f, atol=1e-8)
    np.testing.assert_allclose(np.linalg.norm(t.tangent_at(f), axis=1), 1.0)
    np.testing.assert_allclose(point_at(c, 0.5), c.point_at(0.5), atol=1e-9)


def test_arc_length_errors():
    with pytest.raises(CurveError):
        CURVES[0].point_at(1.5)
    with pytest.raises(CurveError):
        arc_length_table(CURVES[0], 0)
    with pytest.raises(CurveError):
        arc_length_table(np.zeros((4, 3)))
    still = Bezier([[1, 1], [1, 1]])
    assert still.length() == 0.0
    np.testing.assert_allclose(still.point_at([0, 0.5, 1]), [[1, 1]] * 3)
