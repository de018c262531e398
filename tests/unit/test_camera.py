"""Cameras (chapter 4): fit to bounds, projection switching that keeps the camera matrix."""

import numpy as np
import pytest

from sintesis import transforms as T
from sintesis.errors import ParameterError
from sintesis.scene import Camera

BOX = (np.array([-1.0, 0.0, -2.0]), np.array([3.0, 10.0, 1.0]))


def corners(lo, hi):
    return np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])


@pytest.mark.parametrize("projection,eye", [("ortho", (30, 5, 0)), ("ortho", (1, 30, 0.5)), ("ortho", (20, 25, 20)),
                                            ("perspective", (20, 10, 30)), ("perspective", (0, 3, 40))])
@pytest.mark.parametrize("aspect", [0.5, 1.0, 2.0])
def test_fit_keeps_the_whole_box_in_view(projection, eye, aspect):
    cam = Camera(projection=projection, eye=eye, target=(0, 0, 0), up=(0, 1, 0) if eye[1] != 30 else (0, 0, -1))
    fitted = cam.fit(*BOX, aspect=aspect)
    ndc = T.transform_points(fitted.projection_matrix(aspect) @ fitted.view_matrix(), corners(*BOX))
    assert np.all(np.abs(ndc) <= 1.0 + 1e-6)
    # …and is not needlessly small: some corner comes close to the edge.
    assert np.abs(ndc[:, :2]).max() > 0.6
    # The view direction is unchanged.
    d0 = np.subtract(cam.eye, cam.target)
    d1 = np.subtract(fitted.eye, fitted.target)
    np.testing.assert_allclose(d0 / np.linalg.norm(d0), d1 / np.linalg.norm(d1), atol=1e-9)


def test_switching_projection_keeps_the_camera_matrix_and_the_size_at_the_target():
    cam = Camera(eye=(4, 3, 5), target=(0, 0, 0), fovy=50)
    par = cam.as_projection("ortho")
    np.testing.assert_array_equal(par.view_matrix(), cam.view_matrix())
    # A point on the target plane at the top of the perspective frustum is at the top of the parallel view.
    up_in_view = np.linalg.norm([4, 3, 5]) * np.tan(np.radians(25))
    v = cam.view_matrix()
    p_eye = np.array([0, up_in_view, -np.linalg.norm([4, 3, 5]), 1.0])
    p_world = np.linalg.inv(v) @ p_eye
    for c in (cam, par):
        ndc = T.transform_points(c.projection_matrix(1.0) @ c.view_matrix(), [p_world[:3]])[0]
        assert ndc[1] == pytest.approx(1.0, abs=1e-5)
    back = par.as_projection("perspective")
    assert back.fovy == pytest.approx(50)


@pytest.mark.parametrize("kw", [dict(eye=(0, 0, 0), target=(0, 0, 0)), dict(eye=(0, 5, 0), up=(0, 1, 0)),
                                dict(near=0.0), dict(near=5.0, far=1.0), dict(fovy=0.0), dict(fovy=180.0),
                                dict(projection="fisheye"), dict(projection="ortho", left=1.0)])
def test_degenerate_cameras_are_refused(kw):
    with pytest.raises(ParameterError):
        Camera(**kw)
