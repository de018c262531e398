"""Meshes (chapter 2): primitives, normals, winding, closedness, strips, mesh files."""

import numpy as np
import pytest
import trimesh

from sintesis.errors import MeshError
from sintesis.geometry import Mesh, load_mesh, make_primitive, stripify
from sintesis.geometry.mesh import RESTART

from ..conftest import EXAMPLES, ROOT, SHARED_DATA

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


# Exercise 2.1 as printed in the book: vertices (numbered from 1) and faces.
BOOK_VERTICES = [(0, 0, 0), (0, 0, 1), (1, 0, 1), (1, 0, 0), (0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)]
BOOK_FACES = [(1, 3, 2), (1, 4, 3), (1, 2, 5), (2, 6, 5), (3, 2, 6), (3, 6, 7), (3, 4, 7), (4, 8, 7), (4, 1, 8),
              (1, 5, 8)]


def test_exercise_2_1_obj_is_the_books_open_box_with_one_face_wound_the_other_way():
    from sintesis.geometry.topology import describe
    m = load_mesh(EXAMPLES / "scenes" / "meshes" / "cube.obj")
    assert m.vertex_count == 8 and m.triangle_count == 10
    np.testing.assert_array_equal(m.positions, BOOK_VERTICES)
    assert [tuple(int(v) + 1 for v in t) for t in m.triangles()] == BOOK_FACES  # the file is the book's data
    rep = m.edge_report()
    assert not rep["closed"] and not rep["consistent"], rep
    assert (rep["boundary_edges"], rep["inconsistent_edges"], rep["nonmanifold_edges"]) == (4, 3, 0)
    top = describe(m)
    one = lambda pairs: {(a + 1, b + 1) for a, b in pairs}  # noqa: E731  (book numbers, from 1)
    # No top: the open border is the square y = 1, vertices 5 6 7 8.
    assert one(top.boundary_edges) == {(5, 6), (6, 7), (7, 8), (5, 8)}
    assert len(top.boundary_loops) == 1 and {v + 1 for v in top.boundary_loops[0]} == {5, 6, 7, 8}
    # The face z = 1 ("f 3 2 6", "f 3 6 7") traverses each edge it shares with its neighbours
    # (the bottom, x = 0, x = 1) the same way they do: it is wound the other way.
    assert one(top.inconsistent_edges) == {(2, 3), (2, 6), (3, 7)}
    assert [i + 1 for i in top.against] == [5, 6]
    assert [i + 1 for i in top.cw_outside] == [5, 6]  # clockwise seen from outside
    assert [i + 1 for i in top.ccw_outside] == [1, 2, 3, 4, 7, 8, 9, 10]  # the other eight counter-clockwise
    # Independently: the face normals (cross product) of faces 5 and 6 point into the box.
    fn, mid = m.face_normals(), m.positions[m.triangles()].mean(axis=1) - 0.5
    assert [i + 1 for i in np.nonzero(np.einsum("ij,ij->i", fn, mid) < 0)[0]] == [5, 6]


def test_mesh_info_answers_exercise_2_1(run_cli):
    code, out, err = run_cli("mesh", "info", EXAMPLES / "scenes" / "meshes" / "cube.obj", "--strips")
    assert code == 0, err
    lines = dict((ln[:16].strip(), ln[16:]) for ln in out.splitlines() if ln[:16].strip())
    assert lines["triangles"] == "10" and lines["winding"].startswith("INCONSISTENT (3 edges")
    assert lines["same-way edges"].startswith("2-3, 2-6, 3-7")
    assert lines["wound against"].startswith("triangles 5 (3 2 6), 6 (3 6 7)")
    assert lines["seen outside"] == "8 triangles counter-clockwise; 2 clockwise (triangles 5, 6)"
    assert lines["closed"].startswith("no (4 boundary edges") and lines["border"] == "1 loop: 5-6-7-8"
    assert lines["strips"] == "3 (for 10 triangles; the fewest possible)"


def test_the_tutorial_shows_what_mesh_info_prints(run_cli, monkeypatch):
    """The `sintesis mesh info` outputs pasted in the chapter 2 tutorial are the real ones."""
    page = (ROOT / "docs" / "tutorial" / "02-modelling.md").read_text(encoding="utf-8")
    blocks = [b.split("```")[0] for b in page.split("```text\n$ sintesis mesh info ")[1:]]
    assert len(blocks) == 2
    monkeypatch.chdir(ROOT)
    for block in blocks:
        command, shown = block.split("\n", 1)
        code, out, err = run_cli("mesh", "info", *command.split())
        assert code == 0, err
        assert out == shown, command


def test_closed_cube_obj_is_closed_and_consistent():
    m = load_mesh(EXAMPLES / "scenes" / "meshes" / "closed_cube.obj")
    assert m.vertex_count == 8 and m.triangle_count == 12
    rep = m.edge_report()
    assert rep["closed"] and rep["consistent"]
    from sintesis.geometry.topology import describe
    assert len(describe(m).ccw_outside) == 12


@pytest.mark.skipif(not (SHARED_DATA / "bunny.obj").is_file(), reason="../shared/data/bunny.obj is not beside the checkout")
def test_bunny_is_open_with_holes():
    m = load_mesh(SHARED_DATA / "bunny.obj")
    assert (m.vertex_count, m.triangle_count) == (34834, 69451)
    rep = m.edge_report()
    assert not rep["closed"] and rep["boundary_edges"] > 0
    tm = trimesh.load(SHARED_DATA / "bunny.obj", process=False)
    assert rep["closed"] == tm.is_watertight


def _canon(t):
    t = tuple(int(v) for v in t)
    k = t.index(min(t))
    return t[k:] + t[:k]  # the same triangle, the same winding, whatever vertex it starts at


def _drawn(strip_mesh):
    """The triangles GL_TRIANGLE_STRIP draws from the indices (restart allowed), by the rule itself."""
    out = []
    for run in np.split(strip_mesh.indices, np.nonzero(strip_mesh.indices == RESTART)[0]):
        run = [int(v) for v in run if v != RESTART]
        assert len(run) >= 3
        for k in range(len(run) - 2):
            a, b, c = run[k:k + 3]
            assert len({a, b, c}) == 3, "a degenerate triangle"
            out.append(_canon((a, b, c) if k % 2 == 0 else (b, a, c)))
    return sorted(out)


def _fewest_strips_by_brute_force(tris):
    """Independent reference: every vertex sequence that is a strip of these triangles, then the
    fewest of them that draw each triangle exactly once (exact cover over bit masks)."""
    index = {_canon(t): i for i, t in enumerate(tris)}
    assert len(index) == len(tris)
    verts = sorted({int(v) for t in tris for v in t})
    masks = set()

    def extend(seq, mask):
        masks.add(mask)
        k = len(seq) - 2
        for x in verts:
            t = (seq[-2], seq[-1], x) if k % 2 == 0 else (seq[-1], seq[-2], x)
            i = index.get(_canon(t)) if len(set(t)) == 3 else None
            if i is not None and not mask >> i & 1:
                extend(seq + [x], mask | 1 << i)

    for a in verts:
        for b in verts:
            for c in verts:
                i = index.get(_canon((a, b, c))) if len({a, b, c}) == 3 else None
                if i is not None:
                    extend([a, b, c], 1 << i)
    from functools import lru_cache

    @lru_cache(maxsize=None)
    def fewest(rest):
        if not rest:
            return 0
        low = rest & -rest
        return 1 + min(fewest(rest & ~m) for m in masks if m & low and m & rest == m)

    return fewest((1 << len(tris)) - 1)


def _check_strips(mesh):
    strips, count = stripify(mesh)
    assert strips.mode == "triangle_strip" and strips.restart
    assert count == int(np.sum(strips.indices == RESTART)) + 1
    assert _drawn(strips) == sorted(_canon(t) for t in mesh.triangles())  # each once, with its winding
    return strips, count


@pytest.mark.parametrize("name", ["sphere", "torus", "cube", "plane"])
def test_stripify_keeps_every_triangle(name):
    m = make_primitive(name)
    strips, count = _check_strips(m)
    assert count < m.triangle_count  # strips really join triangles
    a = {tuple(np.roll(t, -np.argmin(t))) for t in m.triangles().tolist()}
    b = {tuple(np.roll(t, -np.argmin(t))) for t in strips.triangles().tolist()}
    assert a == b  # same triangles, same winding


def test_exercise_2_2_the_books_object_needs_three_strips():
    """Not one strip: the face z = 1 is wound the other way, so no strip can cross into it, and the
    other eight triangles (as the book splits the faces) need two strips themselves."""
    m = load_mesh(EXAMPLES / "scenes" / "meshes" / "cube.obj")
    strips, count = _check_strips(m)
    assert count == _fewest_strips_by_brute_force(m.triangles().tolist()) == 3
    from sintesis.geometry.strips import find_strips
    found = find_strips(m)
    assert found.exact and found.count == 3
    front = {_canon(np.array(t) - 1) for t in ((3, 2, 6), (3, 6, 7))}
    for s in found.strips:  # the re-wound face is a strip of its own
        tris = {_canon((s[k], s[k + 1], s[k + 2]) if k % 2 == 0 else (s[k + 1], s[k], s[k + 2]))
                for k in range(len(s) - 2)}
        assert tris <= front or not (tris & front)
    # Wound consistently (the face z = 1 turned round), the open box still needs two.
    fixed = [t if t not in ((3, 2, 6), (3, 6, 7)) else (t[0], t[2], t[1]) for t in BOOK_FACES]
    box = Mesh({"position": BOOK_VERTICES}, np.array(fixed).reshape(-1) - 1)
    assert box.is_winding_consistent()
    assert _check_strips(box)[1] == _fewest_strips_by_brute_force(box.triangles().tolist()) == 2


def test_exercise_2_2_a_closed_cube_is_one_strip():
    # A known single strip for a cube: 14 vertices, 12 triangles (on closed_cube.obj's corners).
    corners = load_mesh(EXAMPLES / "scenes" / "meshes" / "closed_cube.obj").positions
    known = np.array([6, 7, 2, 3, 4, 7, 8, 6, 5, 2, 1, 4, 5, 8]) - 1
    one = Mesh({"position": corners}, known, "triangle_strip")
    assert one.triangle_count == 12 and one.is_closed() and one.is_winding_consistent()
    # Its triangles as a shuffled list, each starting at a random vertex: the strip is found again.
    rng = np.random.default_rng(3)
    tris = np.array([np.roll(t, rng.integers(3)) for t in rng.permutation(one.triangles())])
    cube = Mesh({"position": corners}, tris.reshape(-1))
    strips, count = _check_strips(cube)
    assert count == 1 and len(strips.indices) == 14
    # And the shipped closed cube (its quads split so that such a strip exists).
    closed = load_mesh(EXAMPLES / "scenes" / "meshes" / "closed_cube.obj")
    assert _check_strips(closed)[1] == 1


def test_stripify_is_the_fewest_on_every_split_of_a_cube():
    """For each of the 64 ways to split a cube's six quads into triangles, stripify's count is the
    brute-force minimum (1 for 14 of them, 2 for the rest)."""
    p = [(0, 0, 0), (0, 0, 1), (1, 0, 1), (1, 0, 0), (0, 1, 0), (0, 1, 1), (1, 1, 1), (1, 1, 0)]
    quads = [(0, 3, 2, 1), (0, 1, 5, 4), (1, 2, 6, 5), (2, 3, 7, 6), (3, 0, 4, 7), (4, 5, 6, 7)]
    counts = []
    for split in range(64):
        tris = []
        for k, (a, b, c, d) in enumerate(quads):
            tris += [(a, b, c), (a, c, d)] if not split >> k & 1 else [(b, c, d), (b, d, a)]
        m = Mesh({"position": p}, np.array(tris).reshape(-1))
        assert m.is_closed() and m.is_winding_consistent()
        count = _check_strips(m)[1]
        assert count == _fewest_strips_by_brute_force(tris), split
        counts.append(count)
    assert counts.count(1) == 14 and counts.count(2) == 50


def test_stripify_large_meshes_keep_the_best_greedy_pass():
    from sintesis.geometry.strips import EXACT_TRIANGLES, find_strips
    s = make_primitive("sphere", segments=16, rings=8)
    assert s.triangle_count > EXACT_TRIANGLES
    found = find_strips(s)
    assert not found.exact and found.count <= 24  # 24: one greedy pass in index order
    _check_strips(s)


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
