"""Meshes (chapter 2): primitives, normals, winding, closedness, strips, mesh files."""

import numpy as np
import pytest
import trimesh

from sintesis.errors import MeshError
from sintesis.geometry import Mesh, load_mesh, make_primitive, stripify
from sintesis.geometry.mesh import RESTART

from ..conftest import EXAMPLES, SHARED_DATA

PRIMS = ["cube", "sphere", "torus", "cone", "cylinder"]


@pytest.mark.parametrize("name", PRIMS)
def test_primitives_are_closed_consistent_and_face_outwards(name):
    m = make_primitive(name)
    rep = m.edge_report()
    assert rep["consistent"] and rep["closed"], rep
    # Outward: the signed volume (divergence theorem) is positive for CCW-outside faces.
    t = m._welded_triangles()
    p = np.unique(np.round(m.positions.astype(np.float64), 6), axis=0)
    vol = np.einsum("ij,ij->i", p[t[:, 0]], np.cross(p[t[:, 1]], p[t[:, 2]])).sum() / 6
    assert vol > 0
    # Per-vertex normals agree with the faces they belong to.
    fn = m.face_normals()
    vn = m.attributes["normal"][m.triangles()].mean(axis=1)
    keep = np.linalg.norm(fn, axis=1) > 0
    assert np.all(np.einsum("ij,ij->i", fn[keep], vn[keep]) > 0)


def test_primitive_volumes_against_trimesh():
    cube = make_primitive("cube", size=2.0)
    tm = trimesh.Trimesh(cube.positions, cube.triangles(), process=True)
    assert tm.volume == pytest.approx(8.0, rel=1e-6)
    s = make_primitive("sphere", radius=1.0, segments=64, rings=32)
    tm = trimesh.Trimesh(s.positions, s.triangles(), process=True)
    assert tm.volume == pytest.approx(4 / 3 * np.pi, rel=0.01)


def test_smooth_normals_of_sphere_point_radially():
    s = make_primitive("sphere", segments=24, rings=12)
    bare = Mesh({"position": s.positions}, s.indices)
    n = bare.with_smooth_normals().attributes["normal"]
    radial = s.positions / np.linalg.norm(s.positions, axis=1, keepdims=True)
    # Seam vertices are duplicated (no shared faces across the seam) but still nearly radial.
    assert np.mean(np.einsum("ij,ij->i", n, radial)) > 0.99


def test_face_normal_by_cross_product_and_flat_normals():
    m = Mesh({"position": [[0, 0, 0], [1, 0, 0], [0, 1, 0]]}, [0, 1, 2])
    np.testing.assert_allclose(m.face_normals(), [[0, 0, 1]])
    flat = make_primitive("cube").with_flat_normals()
    assert flat.vertex_count == 36 and flat.indices is None


def test_winding_inconsistency_is_detected():
    cube = make_primitive("cube")
    t = cube.triangles().copy()
    t[3] = t[3, [0, 2, 1]]
    bad = Mesh(dict(cube.attributes), t.reshape(-1))
    rep = bad.edge_report()
    assert not rep["consistent"] and rep["inconsistent_edges"] >= 1


def test_exercise_2_1_obj_cube_loads():
    m = load_mesh(EXAMPLES / "scenes" / "meshes" / "cube.obj")
    assert m.vertex_count == 8 and m.triangle_count == 12
    rep = m.edge_report()
    assert rep["closed"] and rep["consistent"]


@pytest.mark.skipif(not (SHARED_DATA / "bunny.obj").is_file(), reason="../shared/data/bunny.obj is not beside the checkout")
def test_bunny_is_open_with_holes():
    m = load_mesh(SHARED_DATA / "bunny.obj")
    assert (m.vertex_count, m.triangle_count) == (34834, 69451)
    rep = m.edge_report()
    assert not rep["closed"] and rep["boundary_edges"] > 0
    tm = trimesh.load(SHARED_DATA / "bunny.obj", process=False)
    assert rep["closed"] == tm.is_watertight


@pytest.mark.parametrize("name", ["sphere", "torus", "cube", "plane"])
def test_stripify_keeps_every_triangle(name):
    m = make_primitive(name)
    strips, count = stripify(m)
    assert strips.mode == "triangle_strip" and strips.restart
    assert count == int(np.sum(strips.indices == RESTART)) + 1
    assert count < m.triangle_count  # strips really join triangles
    a = {tuple(np.roll(t, -np.argmin(t))) for t in m.triangles().tolist()}
    b = {tuple(np.roll(t, -np.argmin(t))) for t in strips.triangles().tolist()}
    assert a == b  # same triangles, same winding


def test_mesh_validation_errors():
    with pytest.raises(MeshError):
        Mesh({"normal": [[0, 0, 1]]})
    with pytest.raises(MeshError):
        Mesh({"position": [[0, 0, 0]]}, [0, 1, 2])
    with pytest.raises(MeshError):
        Mesh({"position": [[0, 0, np.nan]]})
    with pytest.raises(MeshError):
        make_primitive("dodecahedron")
    with pytest.raises(MeshError):
        make_primitive("sphere", segments=2)


def test_bad_mesh_files(tmp_path):
    with pytest.raises(MeshError, match="no such mesh file"):
        load_mesh(tmp_path / "none.obj")
    junk = tmp_path / "junk.obj"
    junk.write_text("this is not an obj\n")
    with pytest.raises(MeshError):
        load_mesh(junk)
