"""Motion along curves at constant speed, checked against geomdl's B-spline and a dense polyline."""

import numpy as np
import pytest
from geomdl import BSpline as GBSpline

from sintesis.animation.paths import MotionPath, camera_on_path
from sintesis.errors import ParameterError
from sintesis.scene.camera import Camera

P = [[0, 0, 0], [1, 2, 0], [3, 2, 1], [4, 0, 2], [6, 1, 0], [7, 3, 1]]


def _geomdl_polyline(points, n=20001):
    c = GBSpline.Curve()
    c.degree = 3
    c.ctrlpts = [list(map(float, p)) for p in points]
    c.knotvector = [float(i) for i in range(len(points) + 4)]  # uniform, unclamped: the book's B-spline
    lo, hi = c.domain
    return np.array(c.evaluate_list(list(np.linspace(lo, hi, n))))


def _at_fraction(poly, f):
    seg = np.linalg.norm(np.diff(poly, axis=0), axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    target = np.asarray(f) * s[-1]
    return np.stack([np.interp(target, s, poly[:, k]) for k in range(3)], axis=-1), s[-1]


def test_bspline_path_moves_at_constant_speed_along_geomdl_curve():
    path = MotionPath(P, curve="bspline", duration=4.0, start=1.0)
    poly = _geomdl_polyline(P)
    t = np.linspace(1.0, 5.0, 41)
    ref, length = _at_fraction(poly, (t - 1.0) / 4.0)
    np.testing.assert_allclose(path.position(t), ref, atol=1e-4 * length)
    assert path.length == pytest.approx(length, rel=1e-6)
    steps = np.linalg.norm(np.diff(path.position(t), axis=0), axis=1)
    assert steps.std() / steps.mean() < 2e-3  # equal time steps, equal distances


def test_catmull_rom_passes_through_its_points():
    path = MotionPath(P, curve="catmull-rom", duration=1.0)
    dense = path.position(np.linspace(0, 1, 20001))
    for p in P:
        assert np.min(np.linalg.norm(dense - np.asarray(p, float), axis=1)) < 2e-3
    np.testing.assert_allclose(path.position(0.0), P[0], atol=1e-9)
    np.testing.assert_allclose(path.position(1.0), P[-1], atol=1e-9)


def test_extrapolation_and_env_names():
    hold = MotionPath(P, duration=2.0)
    np.testing.assert_allclose(hold.position(5.0), P[-1], atol=1e-9)
    loop = MotionPath(P, closed=True, duration=2.0, extrapolate="loop", name="fly")
    np.testing.assert_allclose(loop.position(2.5), loop.position(0.5), atol=1e-9)
    pp = MotionPath(P, duration=2.0, extrapolate="pingpong")
    np.testing.assert_allclose(pp.position(3.0), pp.position(1.0), atol=1e-9)
    env = loop.env_values(0.7)
    assert set(env) == {"fly.x", "fly.y", "fly.z", "fly.s", "fly.heading", "fly.pitch"}
    d = loop.tangent(0.7)
    assert env["fly.heading"] == pytest.approx(np.degrees(np.arctan2(d[0], d[2])))
    assert env["fly.s"] == pytest.approx(0.35)


def test_camera_on_path_keeps_up_and_looks_at_target_or_ahead():
    cam = Camera(eye=(0, 0, 5), target=(0, 0, 0))
    path = MotionPath([[5, 1, 0], [0, 1, 5], [-5, 1, 0], [0, 1, -5]], closed=True, duration=4.0, extrapolate="loop")
    c = camera_on_path(cam, path, 1.0, target=[0, 0, 0])
    np.testing.assert_allclose(c.eye, path.position(1.0))
    assert c.target == (0.0, 0.0, 0.0) and c.up == cam.up
    ahead = camera_on_path(cam, path, 1.0, look="ahead")
    np.testing.assert_allclose(np.subtract(ahead.target, ahead.eye), path.tangent(1.0), atol=1e-9)


@pytest.mark.parametrize("kw, match", [
    ({"points": [[0, 0, 0]] * 4}, "no length"),
    ({"points": [[0, 0], [1, 1]]}, "x, y, z"),
    ({"duration": 0.0}, "duration"),
    ({"curve": "nurbs"}, "curve"),
    ({"extrapolate": "bounce"}, "extrapolate"),
    ({"points": [[0, 0, 0], [1, 1, 1]], "curve": "bspline"}, "at least"),
])
def test_bad_paths(kw, match):
    args = {"points": P, **kw}
    with pytest.raises(ParameterError, match=match):
        MotionPath(**args)
