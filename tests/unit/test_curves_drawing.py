"""Curves and their control polygons as line meshes (C11.7)."""

import numpy as np

from sintesis.curves import BSpline, Bezier, control_net_mesh, curve_mesh, points_mesh, polygon_mesh


def test_curve_and_polygon_meshes():
    pts = np.array([[0, 0], [1, 2], [3, 2], [4, 0]], float)
    b = Bezier(pts)
    m = curve_mesh(b, 33, color=(1, 0, 0))
    assert m.mode == "line_strip" and m.vertex_count == 33
    np.testing.assert_allclose(m.positions[:, :2], b.sample(33), atol=1e-6)
    assert np.all(m.positions[:, 2] == 0) and m.attributes["color"].shape == (33, 3)
    even = curve_mesh(b, 33, constant_speed=True)
    step = np.linalg.norm(np.diff(even.positions, axis=0), axis=1)
    assert np.ptp(step) / step.mean() < 0.01
    poly = polygon_mesh(b.control_polygon())
    assert poly.mode == "line_strip" and poly.vertex_count == 4
    closed = BSpline(np.random.default_rng(0).normal(size=(5, 3)), closed=True)
    assert polygon_mesh(closed.control_points, closed=True).mode == "line_loop"
    np.testing.assert_allclose(closed.control_polygon()[-1], closed.control_points[0])
    assert points_mesh(pts).mode == "points"


def test_control_net_has_every_row_and_column_segment():
    g = np.random.default_rng(1).normal(size=(4, 5, 3))
    m = control_net_mesh(g)
    assert m.mode == "lines" and m.vertex_count == 20
    assert len(m.indices) // 2 == 4 * 4 + 3 * 5
    seg = m.positions[m.indices.reshape(-1, 2)]
    np.testing.assert_allclose(seg[0], g[0, :2], atol=1e-6)
