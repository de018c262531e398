"""Bad input to curves and surfaces raises CurveError (a ParameterError) with one clear line."""

import numpy as np
import pytest

from sintesis import curves
from sintesis.curves import surfaces
from sintesis.errors import CurveError, ParameterError, SintesisError

P4 = np.random.default_rng(0).normal(size=(4, 3))


def _one_line(exc_info):
    msg = str(exc_info.value)
    assert msg and "\n" not in msg
    return msg


@pytest.mark.parametrize("call, words", [
    (lambda: curves.bspline(P4[:3], [0.5]), "at least 4"),
    (lambda: curves.bspline(P4[:2], [0.5], closed=True), "at least 3"),
    (lambda: curves.bezier(P4[:1], [0.5]), "at least 2"),
    (lambda: curves.Hermite.from_geometry(P4[:3]), "exactly 4"),
    (lambda: curves.hermite([0, 0, 0], [1, 1, 1], [1, 0], [0, 1, 0], [0.5]), "R1 has 2"),
    (lambda: curves.hermite([0, 0, 0], [1, 1, 1], [1, 0, 0], [0, np.inf, 0], [0.5]), "NaN or infinite"),
    (lambda: curves.bezier([[0, 0], [1, np.nan]], [0.5]), "NaN or infinite"),
    (lambda: curves.bezier([[0, 0], [1, 2, 3]], [0.5]), "rows of equal length"),
    (lambda: curves.bezier(np.zeros((3, 5)), [0.5]), "d in 1..4"),
    (lambda: curves.bezier(P4, [0.5, 1.2]), "[0, 1]"),
    (lambda: curves.bezier(P4, [np.nan]), "NaN"),
    (lambda: curves.bezier(P4, ["a"]), "numbers"),
    (lambda: curves.bspline(P4, [-0.5]), "[0, 1]"),
    (lambda: curves.catmull_rom(P4, [3.5]), "[0, 3]"),
    (lambda: curves.bezier(P4, [0.5], derivative=-1), "order"),
    (lambda: curves.bezier(P4, [0.5], derivative=1.5), "order"),
    (lambda: curves.CatmullRom(P4[:1]), "at least 2"),
    (lambda: curves.HermiteSpline(P4, P4[:3]), "exactly 4"),
    (lambda: curves.HermiteSpline(P4, P4[:, :2]), "3 coordinates"),
    (lambda: curves.solenoid([0.5], turns=-1), "turns"),
    (lambda: surfaces.bezier_patch([[[0, 0, 0]] * 4] * 3 + [[[0, 0, 0]] * 3], 4), "not rectangular"),
    (lambda: surfaces.bezier_patch(np.zeros((4, 4, 2)), 4), "(R, C, 3)"),
    (lambda: surfaces.bezier_patch(np.full((4, 4, 3), np.nan), 4), "NaN"),
    (lambda: surfaces.hermite_patch(np.zeros((3, 4, 3)), 4), "4×4"),
    (lambda: surfaces.bspline_patch(np.zeros((3, 5, 3)), 4), "at least 4 rows"),
    (lambda: surfaces.bspline_patch(np.zeros((5, 3, 3)), 4), "at least 4 columns"),
    (lambda: surfaces.bezier_patch(np.zeros((4, 4, 3)), 0), "divisions"),
    (lambda: surfaces.bezier_patch(np.zeros((4, 4, 3)), (4, 4, 4)), "divisions"),
    (lambda: surfaces.BezierPatch(np.zeros((4, 4, 3))).point([0.5], [1.5]), "v: parameters"),
    (lambda: surfaces.BezierPatch(np.zeros((4, 4, 3))).point([0.5, 0.2], [0.5], grid=False), "as many u as v"),
    (lambda: curves.polygon_mesh(np.zeros((0, 3))), "at least 1"),
])
def test_bad_input_raises_curve_error(call, words):
    with pytest.raises(CurveError) as info:
        call()
    assert words in _one_line(info)
    assert isinstance(info.value, ParameterError) and isinstance(info.value, SintesisError)


def test_domain_end_rounding_is_clamped_not_raised():
    u = np.linspace(0, 1, 7) * 3 / 3
    np.testing.assert_allclose(curves.bezier(P4, [1 + 1e-12]), curves.bezier(P4, [1.0]))
    assert curves.bezier(P4, u).shape == (7, 3)
