"""Bicubic surfaces U·M·G·Mᵀ·Vᵀ (sections 11.5–11.8) against geomdl and scipy; their meshes."""

import numpy as np
import pytest
from geomdl import BSpline as GBSpline
from scipy.interpolate import BSpline as SciBSpline

from sintesis.curves import M_B
from sintesis.curves.surfaces import (BezierPatch, BSplinePatch, HermitePatch, bezier_patch, bspline_patch,
                                      hermite_patch)
from sintesis.geometry import Mesh

RNG = np.random.default_rng(42)
G44 = RNG.normal(size=(4, 4, 3))


def _geomdl_bezier(grid, uv):
    s = GBSpline.Surface()
    s.degree_u, s.degree_v = grid.shape[0] - 1, grid.shape[1] - 1
    s.ctrlpts2d = grid.tolist()
    s.knotvector_u = [0.0] * grid.shape[0] + [1.0] * grid.shape[0]
    s.knotvector_v = [0.0] * grid.shape[1] + [1.0] * grid.shape[1]
    return np.array(s.evaluate_list([tuple(p) for p in uv]))


@pytest.mark.parametrize("shape", [(4, 4), (3, 6), (2, 2), (5, 4)])
def test_bezier_patch_matches_geomdl(shape):
    grid = np.random.default_rng(sum(shape)).normal(size=shape + (3,))
    uv = np.random.default_rng(1).uniform(size=(50, 2))
    got = BezierPatch(grid).point(uv[:, 0], uv[:, 1], grid=False)
    np.testing.assert_allclose(got, _geomdl_bezier(grid, uv), atol=1e-12)


def test_bicubic_bezier_is_book_matrix_form_and_grid_layout():
    u, v = np.linspace(0, 1, 7), np.linspace(0, 1, 5)
    U = np.stack([u ** 3, u ** 2, u, np.ones_like(u)], 1)
    V = np.stack([v ** 3, v ** 2, v, np.ones_like(v)], 1)
    q = BezierPatch(G44).point(u, v)
    assert q.shape == (7, 5, 3)
    for d in range(3):  # eq 11.40 per coordinate
        np.testing.assert_allclose(q[..., d], U @ M_B @ G44[..., d] @ M_B.T @ V.T, atol=1e-12)
    np.testing.assert_allclose(q[0, 0], G44[0, 0])
    np.testing.assert_allclose(q[-1, 0], G44[3, 0])  # the first index runs along u


def test_hermite_patch_reproduces_corners_tangents_twists():
    bez = BezierPatch(G44)
    corner = lambda du, dv: np.array([[bez.derivative(a, b, du, dv) for b in (0.0, 1.0)] for a in (0.0, 1.0)])
    h = HermitePatch.from_corners(corner(0, 0), corner(1, 0), corner(0, 1), corner(1, 1))
    for du, dv in ((0, 0), (1, 0), (0, 1), (1, 1)):
        got = np.array([[h.derivative(a, b, du, dv) for b in (0.0, 1.0)] for a in (0.0, 1.0)])
        np.testing.assert_allclose(got, corner(du, dv), atol=1e-12)
    # Sixteen constraints fix a bicubic: the Hermite patch is the Bézier patch everywhere.
    u = np.linspace(0, 1, 9)
    np.testing.assert_allclose(h.point(u, u), bez.point(u, u), atol=1e-12)
    # Book layout (eq 11.37): corners upper-left, ∂v upper-right, ∂u lower-left, twists lower-right.
    np.testing.assert_allclose(h.G[:2, 2:], corner(0, 1))
    np.testing.assert_allclose(h.G[2:, :2], corner(1, 0))


@pytest.mark.parametrize("closed", [(False, False), (True, False), (False, True)])
def test_bspline_patch_matches_scipy_tensor_product(closed):
    grid = np.random.default_rng(3).normal(size=(6, 7, 3))
    p = BSplinePatch(grid, closed)
    ext = grid
    if closed[0]:
        ext = np.concatenate([ext, ext[:3]], axis=0)
    if closed[1]:
        ext = np.concatenate([ext, ext[:, :3]], axis=1)
    u = np.linspace(*p.domain_u, 23)
    v = np.linspace(*p.domain_v, 19)
    bu = SciBSpline.design_matrix(u, np.arange(ext.shape[0] + 4.0) - 3, 3).toarray()
    bv = SciBSpline.design_matrix(v, np.arange(ext.shape[1] + 4.0) - 3, 3).toarray()
    ref = np.einsum("ai,ijd,bj->abd", bu, ext, bv)
    np.testing.assert_allclose(p.point(u, v), ref, atol=1e-12)
    assert p.segments == (6 if closed[0] else 3, 7 if closed[1] else 4)


@pytest.mark.parametrize("patch", [BezierPatch(G44), BezierPatch(RNG.normal(size=(3, 5, 3))),
                                   HermitePatch(RNG.normal(size=(4, 4, 3))), BSplinePatch(RNG.normal(size=(5, 6, 3)))],
                         ids=["bezier", "bezier-2x4", "hermite", "bspline"])
def test_partials_and_normals_match_finite_differences(patch):
    u = np.linspace(*patch.domain_u, 9)[1:-1]
    v = np.linspace(*patch.domain_v, 9)[1:-1]
    h = 1e-6
    fu = (patch.point(u + h, v) - patch.point(u - h, v)) / (2 * h)
    fv = (patch.point(u, v + h) - patch.point(u, v - h)) / (2 * h)
    np.testing.assert_allclose(patch.derivative(u, v, 1, 0), fu, atol=1e-6)
    np.testing.assert_allclose(patch.derivative(u, v, 0, 1), fv, atol=1e-6)
    n = np.cross(fu, fv)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    np.testing.assert_allclose(patch.normal(u, v), n, atol=1e-5)


def test_mesh_of_a_patch():
    m = bezier_patch(G44, divisions=(6, 4))
    assert isinstance(m, Mesh) and m.mode == "triangles"
    assert m.vertex_count == 7 * 5 and m.triangle_count == 2 * 6 * 4
    u, v = np.linspace(0, 1, 7), np.linspace(0, 1, 5)
    np.testing.assert_allclose(m.positions, BezierPatch(G44).point(u, v).reshape(-1, 3), atol=1e-6)
    uu, vv = np.meshgrid(u, v, indexing="ij")
    np.testing.assert_allclose(m.attributes["texcoord"], np.stack([uu, vv], -1).reshape(-1, 2), atol=1e-7)
    np.testing.assert_allclose(m.attributes["normal"], BezierPatch(G44).normal(u, v).reshape(-1, 3), atol=1e-6)
    assert m.edge_report()["consistent"]


def test_triangles_face_the_way_of_du_cross_dv():
    # Gently curved patches: every face normal agrees with the analytic normals of its corners.
    x, y = np.meshgrid(np.linspace(0, 3, 4), np.linspace(0, 3, 4), indexing="ij")
    grid = np.stack([x, y, 0.2 * np.sin(x) * np.cos(y)], -1)
    corners = np.array([[[0, 0, 0], [0, 3, 0.5]], [[3, 0, 0.2], [3, 3, 0]]], float)
    herm = HermitePatch.from_corners(corners, np.tile([3.0, 0, 0], (2, 2, 1)), np.tile([0, 3.0, 0], (2, 2, 1)))
    for m in (bezier_patch(grid, 8), bspline_patch(np.concatenate([grid, grid[-1:] + [1, 0, 0]]), 4),
              hermite_patch(herm.G, 8)):
        fn = m.face_normals()
        vn = m.attributes["normal"][m.triangles()].sum(axis=1)
        vn /= np.linalg.norm(vn, axis=1, keepdims=True)
        assert np.all(np.sum(fn * vn, axis=1) > 0.98)
        assert np.all(m.attributes["normal"][:, 2] > 0)  # ∂u × ∂v = +z for these: CCW seen from above
    flat = bezier_patch(np.stack([x, y, 0 * x], -1), 2)
    np.testing.assert_allclose(flat.face_normals(), np.tile([0, 0, 1], (flat.triangle_count, 1)), atol=1e-6)


def test_bspline_patch_tessellates_all_segments():
    grid = np.random.default_rng(8).normal(size=(7, 5, 3))
    m = bspline_patch(grid, divisions=(3, 2))
    assert m.vertex_count == (4 * 3 + 1) * (2 * 2 + 1)
    p = BSplinePatch(grid)
    np.testing.assert_allclose(m.positions[-1], p.point(4.0, 2.0), atol=1e-6)


def test_collapsed_edge_gets_a_defined_normal():
    # A cone-like patch: the whole u = 0 row is the apex, where ∂Q/∂v = 0 and ∂u × ∂v vanishes.
    t = np.linspace(0, np.pi / 2, 4)
    ring = np.stack([np.cos(t), np.sin(t), np.zeros(4)], -1)
    grid = np.stack([np.tile([0.0, 0.0, 1.0], (4, 1))] + [ring * (k / 3) + [0, 0, 1 - k / 3] for k in (1, 2, 3)])
    p = BezierPatch(grid)
    raw = np.cross(p.derivative(0.0, 0.5, 1, 0), p.derivative(0.0, 0.5, 0, 1))
    assert np.linalg.norm(raw) < 1e-12
    m = bezier_patch(grid, 8)
    n = m.attributes["normal"]
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6)
    apex, next_row = n[:9], n[9:18]
    assert np.all(np.sum(apex * next_row, axis=1) > 0.95)


def test_scene_file_patch_and_teapot_meshes(tmp_path):
    from sintesis.curves.surfaces import from_spec
    from sintesis.errors import CurveError, SintesisError
    from sintesis.scene import load_scene
    m = from_spec({"patch": "bspline", "points": RNG.normal(size=(5, 4, 3)).tolist(), "divisions": [2, 3]})
    assert m.vertex_count == (2 * 2 + 1) * (3 * 1 + 1)
    for bad in ({"patch": "nurbs", "points": G44.tolist()}, {"patch": "bezier"},
                {"patch": "bezier", "points": G44.tolist(), "closed": [True, False]},
                {"patch": "bezier", "points": G44.tolist(), "colour": 1}):
        try:
            from_spec(bad)
        except CurveError as exc:
            assert "\n" not in str(exc)
        else:
            raise AssertionError(f"{bad} was accepted")
    grid = G44.tolist()
    (tmp_path / "s.toml").write_text(
        "[camera]\neye = [3.0, 4.0, 5.0]\n"
        f"[[objects]]\nname = \"p\"\nmesh = {{ patch = \"bezier\", points = {grid}, divisions = 8 }}\n"
        "[[objects]]\nname = \"pot\"\nmesh = { primitive = \"teapot\", divisions = 4 }\n")
    scene = load_scene(tmp_path / "s.toml", allow_outside=True)
    assert [n.mesh.vertex_count for n in scene.nodes][0] == 81 and scene.nodes[1].mesh.name == "teapot"
    (tmp_path / "bad.toml").write_text(
        "[[objects]]\nname = \"p\"\nmesh = { patch = \"bezier\", points = [[[0, 0, 0]]] }\n")
    try:
        load_scene(tmp_path / "bad.toml", allow_outside=True)
    except SintesisError as exc:
        assert "bad.toml" in str(exc) and "\n" not in str(exc)
    else:
        raise AssertionError("a 1×1 grid was accepted")
