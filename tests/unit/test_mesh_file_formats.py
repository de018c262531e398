"""Reading real mesh files: OBJ corners as (v, vt, vn) triples, negative indices, MTL, strip PLY, truncated STL,
the face limit, and what ``sintesis mesh info`` says about materials and textures. References: trimesh
(with the OBJ's faces merged by trimesh's own unique-corner logic), numpy."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mesh_file_writers as w  # noqa: E402

from sintesis.errors import MeshError  # noqa: E402
from sintesis.geometry.io import load_mesh, load_mesh_file  # noqa: E402
from sintesis.geometry.obj import read_obj  # noqa: E402

SHARED = Path(__file__).resolve().parents[3] / "shared" / "data"


def corners(mesh, attr):
    return mesh.attributes[attr][mesh.triangles().reshape(-1)]


def test_obj_corners_keep_their_own_texcoords_and_normals(tmp_path):
    """Every triangle corner carries the vt and vn its face line names (compared with a hand parse)."""
    rng = np.random.default_rng(1)
    pos, uv, nor = rng.random((6, 3)), rng.random((5, 2)), rng.normal(size=(4, 3))
    nor /= np.linalg.norm(nor, axis=1, keepdims=True)
    faces = [[(1, 1, 1), (2, 2, 1), (3, 3, 1)], [(1, 4, 2), (3, 5, 3), (4, 1, 4), (5, 2, 2)],
             [(6, 3, 4), (2, 5, 3), (1, 1, 2)]]
    text = [f"v {' '.join(map(str, p))}" for p in pos] + [f"vt {' '.join(map(str, t))}" for t in uv] + \
        [f"vn {' '.join(map(str, n))}" for n in nor] + \
        ["f " + " ".join(f"{a}/{b}/{c}" for a, b, c in f) for f in faces]
    (tmp_path / "m.obj").write_text("\n".join(text))
    m = load_mesh(tmp_path / "m.obj")
    ref = []
    for f in faces:
        for k in range(1, len(f) - 1):  # fans
            ref += [f[0], f[k], f[k + 1]]
    ref = np.array(ref) - 1
    np.testing.assert_allclose(corners(m, "position"), pos[ref[:, 0]], atol=1e-6)
    np.testing.assert_allclose(corners(m, "texcoord"), uv[ref[:, 1]], atol=1e-6)
    np.testing.assert_allclose(corners(m, "normal"), nor[ref[:, 2]], atol=1e-6)
    # one vertex per distinct triple used
    assert m.vertex_count == len({tuple(c) for c in ref.tolist()})


def test_negative_indices_count_back_from_the_lines_read_so_far(tmp_path):
    pos = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
    (tmp_path / "pos.obj").write_text(pos + "f 1 2 3\nv 1 1 0\nf 2 4 3\n")
    (tmp_path / "neg.obj").write_text(pos + "f -3 -2 -1\nv 1 1 0\nf -3 -1 -2\n")
    a, b = load_mesh(tmp_path / "pos.obj"), load_mesh(tmp_path / "neg.obj")
    np.testing.assert_array_equal(a.triangles(), b.triangles())
    np.testing.assert_allclose(a.positions, b.positions)
    np.testing.assert_array_equal(a.triangles(), [[0, 1, 2], [1, 3, 2]])


def test_textured_cube_seams_split_vertices(tmp_path):
    w.textured_cube_obj(tmp_path)
    m = load_mesh(tmp_path / "cube.obj")
    # 8 positions × the texture coordinates each is used with: 20 distinct (v, vt) pairs
    assert m.vertex_count == 20 and m.triangle_count == 12
    uv = corners(m, "texcoord").reshape(-1, 3, 2)
    # every face (two triangles) covers the whole texture once: the corners are 0/1 and span area 1
    a, b = uv[:, 1] - uv[:, 0], uv[:, 2] - uv[:, 0]
    area = 0.5 * np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
    np.testing.assert_allclose(area, 0.5)


def test_obj_groups_and_materials_become_parts(tmp_path):
    (tmp_path / "two.mtl").write_text("newmtl red\nKd 1 0 0\nnewmtl blue\nKd 0 0 1\nd 0.5\n")
    (tmp_path / "two.obj").write_text("mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                      "o wheel\nusemtl red\nf 1 2 3\no body\nusemtl blue\nf 2 4 3\n")
    mf = load_mesh_file(tmp_path / "two.obj")
    assert [p.name for p in mf.parts] == ["wheel", "body"]
    assert mf.parts[0].material.kd == (1, 0, 0) and mf.parts[1].material.alpha == 0.5
    assert [p.mesh.triangle_count for p in mf.parts] == [1, 1]
    assert load_mesh(tmp_path / "two.obj").triangle_count == 2


@pytest.mark.skipif(not (SHARED / "bunny.obj").is_file(), reason="the shared bunny.obj is not beside the checkout")
def test_bunny_matches_trimesh():
    import trimesh
    tm = trimesh.load(SHARED / "bunny.obj", process=False, maintain_order=True)
    m = load_mesh(SHARED / "bunny.obj")
    np.testing.assert_allclose(m.positions, tm.vertices, atol=1e-6)
    np.testing.assert_array_equal(m.triangles(), tm.faces)


def test_mtl_terms_and_map_options(tmp_path):
    from sintesis.geometry.mtl import read_mtl
    (tmp_path / "a.mtl").write_text("newmtl m\nKa 0.1 0.2 0.3\nKd 0.4 0.5 0.6\nKs 0.7 0.8 0.9\nNs 42\nd 0.25\n"
                                    "map_Kd -s 2 2 1 -o 0.5 0.5 wood grain.png\nmap_Bump -bm 0.3 n.png\n")
    m = read_mtl(tmp_path / "a.mtl")["m"]
    assert (m.ka, m.kd, m.ks, m.shininess, m.alpha) == ((0.1, 0.2, 0.3), (0.4, 0.5, 0.6), (0.7, 0.8, 0.9), 42, 0.25)
    assert m.texture == tmp_path / "wood grain.png" and m.normal_map == tmp_path / "n.png"


def test_strip_ply_becomes_triangles(tmp_path):
    m = load_mesh(w.strip_ply(tmp_path / "strip.ply"))
    # a strip 0..5: triangles (0 1 2) (2 1 3) (2 3 4) (4 3 5), every other one re-wound to keep the turn
    np.testing.assert_array_equal(m.triangles(), [[0, 1, 2], [2, 1, 3], [2, 3, 4], [4, 3, 5]])
    fn = m.face_normals()
    assert np.allclose(fn, fn[0])  # consistently wound


def test_truncated_binary_stl_says_truncated_and_names_the_file(tmp_path, run_cli):
    import trimesh
    box = trimesh.creation.box()
    p = w.binary_stl(tmp_path / "box.stl", box.vertices[box.faces])
    p.write_bytes(p.read_bytes()[:-70])
    code, out, err = run_cli("mesh", "info", p)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "truncated" in err and str(p) in err and "charset" not in err
    # a whole one reads
    w.binary_stl(tmp_path / "ok.stl", box.vertices[box.faces])
    assert load_mesh(tmp_path / "ok.stl").triangle_count == 12


def test_face_limit_is_checked_before_the_faces_are_read(tmp_path, monkeypatch, run_cli):
    (tmp_path / "many.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\n" + "f 1 2 3\n" * 50)
    monkeypatch.setenv("SINTESIS_MAX_MESH_FACES", "40")
    import sintesis.geometry.obj as obj
    monkeypatch.setattr(obj, "_faces", lambda *a: pytest.fail("faces parsed before the limit was checked"))
    code, out, err = run_cli("mesh", "info", tmp_path / "many.obj")
    assert code == 2 and "50 faces" in err and "SINTESIS_MAX_MESH_FACES" in err
    import trimesh
    box = trimesh.creation.box()
    w.binary_stl(tmp_path / "box.stl", np.repeat(box.vertices[box.faces], 4, axis=0))  # 48 triangles
    code, out, err = run_cli("mesh", "info", tmp_path / "box.stl")
    assert code == 2 and "48 faces" in err


def test_mesh_info_reports_materials_and_textures(tmp_path, run_cli):
    w.textured_cube_obj(tmp_path, kd=(0.5, 0.25, 1.0))
    code, out, err = run_cli("mesh", "info", tmp_path / "cube.obj")
    assert code == 0, err
    assert "materials       1" in out and "skin: Kd 0.5 0.25 1" in out
    assert "cube.png (found)" in out
    (tmp_path / "cube.png").unlink()
    code, out, err = run_cli("mesh", "info", tmp_path / "cube.obj")
    assert "cube.png (MISSING)" in out


def test_gltf_parts_and_material_rule(tmp_path):
    from sintesis.geometry.meshfile import phong_from_metallic_roughness
    mf = load_mesh_file(w.car_glb(tmp_path))
    names = [p.name for p, _ in mf.walk()]
    assert names == ["body", "wheel"]
    # the merged mesh has the wheel where its node puts it
    m = mf.merged()
    lo, hi = m.bounds()
    np.testing.assert_allclose(hi, (1.5, 2.5, 3.5), atol=1e-6)
    # the documented rule: metals lose their diffuse colour and reflect their base colour
    ka, kd, ks, ns = phong_from_metallic_roughness((1.0, 0.5, 0.0), 1.0, 0.5)
    assert kd == (0, 0, 0) and ks == (1.0, 0.5, 0.0) and ka == (0.2, 0.1, 0.0)
    assert ns == pytest.approx(2 / 0.25 ** 2 - 2)


def test_read_obj_rejects_out_of_range_indices(tmp_path):
    (tmp_path / "bad.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
    with pytest.raises(MeshError, match="v number 7"):
        read_obj(tmp_path / "bad.obj")


def test_crlf_comments_and_mixed_corner_forms(tmp_path):
    (tmp_path / "m.obj").write_bytes(b"v 0 0 0\r\nv 1 0 0  # a comment\r\nv 0 1 0\r\nvt 0 0\r\nvt 1 0\r\nvt 0 1\r\n"
                                     b"f 1/1 2/2 3/3\r\nf 1 2 3\r\nf\t-3/-3 -2/-2 -1/-1")
    m = load_mesh(tmp_path / "m.obj")
    # (v, vt) triples: the two textured faces share three vertices; the untextured face has its own three
    assert m.vertex_count == 6 and m.triangle_count == 3
    np.testing.assert_array_equal(m.triangles(), [[0, 1, 2], [3, 4, 5], [0, 1, 2]])
    np.testing.assert_allclose(m.attributes["texcoord"][:3], [[0, 0], [1, 0], [0, 1]])
