"""Camera control maths (no GL): orbit, pan, zoom, Listing 10.1's parallel views, checked against PyGLM."""

from __future__ import annotations

import math

from pyglm import glm
import numpy as np
import pytest

from sintesis.app.camera_control import (CameraControl, box_corners, camera_basis, orbit, pan, parallel_view,
                                         units_per_pixel, zoom)
from sintesis.errors import ParameterError
from sintesis.scene import Camera

CAM = Camera(eye=(4.0, 3.0, 5.0), target=(0.5, 1.0, -0.5), up=(0, 1, 0), fovy=50.0, near=0.1, far=100.0)


def glm_project(cam: Camera, point, size=(320, 240)):
    w, h = size
    view = glm.lookAt(glm.vec3(*cam.eye), glm.vec3(*cam.target), glm.vec3(*cam.up))
    if cam.projection == "perspective":
        proj = glm.perspective(math.radians(cam.fovy), w / h, cam.near, cam.far)
    else:
        hh = cam.ortho_height
        proj = glm.ortho(-hh * w / h, hh * w / h, -hh, hh, cam.near, cam.far)
    p = glm.project(glm.vec3(*point), view, proj, glm.vec4(0, 0, w, h))
    return p.x, h - p.y  # window coordinates, y down


def test_basis_matches_lookat():
    r, u, f = camera_basis(CAM)
    view = np.array(glm.lookAt(glm.vec3(*CAM.eye), glm.vec3(*CAM.target), glm.vec3(*CAM.up)))  # rows as printed
    np.testing.assert_allclose(view[0, :3], r, atol=1e-6)
    np.testing.assert_allclose(view[1, :3], u, atol=1e-6)
    np.testing.assert_allclose(view[2, :3], -f, atol=1e-6)


def test_orbit_keeps_distance_and_target_and_turns_about_up():
    c = orbit(CAM, math.radians(30), 0.0)
    assert c.distance == pytest.approx(CAM.distance)
    assert c.target == CAM.target
    rot = glm.rotate(glm.mat4(1), math.radians(30), glm.vec3(0, 1, 0))
    off = rot * glm.vec4(*np.subtract(CAM.eye, CAM.target), 0)
    np.testing.assert_allclose(np.subtract(c.eye, c.target), [off.x, off.y, off.z], atol=1e-9)


def test_orbit_elevation_stops_short_of_the_poles():
    c = orbit(CAM, 0.0, math.radians(500))
    d = np.subtract(c.eye, c.target) / c.distance
    assert math.degrees(math.asin(d[1])) == pytest.approx(89.0)
    c.view_matrix()  # still a valid lookAt
    c = orbit(c, 0.0, -math.radians(1000))
    assert math.degrees(math.asin((np.subtract(c.eye, c.target) / c.distance)[1])) == pytest.approx(-89.0)


def test_orbit_from_a_top_view_leaves_the_pole_downwards():
    top = parallel_view("top", (-1, -1, -1), (1, 1, 1), 1.0)
    c = orbit(top, 0.0, -math.radians(10))
    d = np.subtract(c.eye, c.target) / c.distance
    assert np.all(np.isfinite(c.eye))
    assert math.degrees(math.asin(d[1])) == pytest.approx(80.0)
    assert d[2] > 0  # towards +Z: the bottom of a top view whose up is −Z


def test_pan_moves_what_is_under_the_cursor_with_it():
    size = (320, 240)
    point = CAM.target
    before = glm_project(CAM, point, size)
    moved = pan(CAM, 25.0, -10.0, size[1])
    after = glm_project(moved, point, size)
    assert after[0] - before[0] == pytest.approx(25.0, abs=1e-3)
    assert after[1] - before[1] == pytest.approx(-10.0, abs=1e-3)
    np.testing.assert_allclose(np.subtract(moved.eye, moved.target), np.subtract(CAM.eye, CAM.target))


def test_pan_in_a_parallel_view():
    cam = parallel_view("front", (-2, -1, -1), (2, 1, 1), 320 / 240)
    before = glm_project(cam, (0.3, 0.2, 0.0))
    after = glm_project(pan(cam, -12.0, 7.0, 240), (0.3, 0.2, 0.0))
    assert (after[0] - before[0], after[1] - before[1]) == pytest.approx((-12.0, 7.0), abs=1e-3)
    assert units_per_pixel(cam, 240) == pytest.approx(2 * cam.ortho_height / 240)


def test_zoom_scales_distance_or_half_height():
    c = zoom(CAM, 0.5)
    assert c.distance == pytest.approx(CAM.distance * 0.5) and c.target == CAM.target
    o = parallel_view("side", (-1, -1, -1), (1, 1, 1), 1.0)
    assert zoom(o, 2.0).ortho_height == pytest.approx(o.ortho_height * 2)
    with pytest.raises(ParameterError):
        zoom(CAM, 0.0)


@pytest.mark.parametrize("name, axis", [("front", 2), ("top", 1), ("side", 0)])
@pytest.mark.parametrize("aspect", [0.5, 1.0, 2.5])
def test_parallel_views_look_along_an_axis_and_hold_the_whole_box(name, axis, aspect):
    lo, hi = np.array([-3.0, 0.0, -1.0]), np.array([5.0, 10.0, 2.0])
    cam = parallel_view(name, lo, hi, aspect)
    f = np.subtract(cam.target, cam.eye) / cam.distance
    expected = np.zeros(3)
    expected[axis] = -1.0
    np.testing.assert_allclose(f, expected, atol=1e-12)
    p = cam.projection_matrix(aspect).astype(np.float64) @ cam.view_matrix().astype(np.float64)
    q = np.c_[box_corners(lo, hi), np.ones(8)] @ p.T
    ndc = q[:, :3] / q[:, 3:]
    assert np.all(np.abs(ndc) <= 1.0 + 1e-6)          # inside the view volume, depth included
    assert np.abs(ndc[:, :2]).max() > 0.9             # and tight


def test_control_remembers_the_perspective_camera():
    ctl = CameraControl(CAM)
    ctl.orbit_pixels(40, 0)
    persp = ctl.camera
    ctl.view("top", (-1, -1, -1), (1, 1, 1), 1.0)
    assert ctl.mode == "top" and ctl.camera.projection == "ortho"
    ctl.view("perspective", (-1, -1, -1), (1, 1, 1), 1.0)
    assert ctl.camera == persp
    ctl.reset()
    assert ctl.camera == CAM
    with pytest.raises(ParameterError):
        ctl.view("diagonal", (-1, -1, -1), (1, 1, 1), 1.0)
