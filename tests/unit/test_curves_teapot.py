"""The Utah teapot from its 32 Bézier patches: registered primitive, no cracks, outward normals."""

from pathlib import Path

import numpy as np
import pytest

from sintesis.curves.surfaces import BezierPatch
from sintesis.curves.teapot import _data_file, read_bpt, teapot, teapot_patches
from sintesis.errors import MeshError
from sintesis.geometry import make_primitive
from sintesis.geometry.primitives import PRIMITIVES

SHARED = Path("/work/shared/data/teapot.bpt")


@pytest.fixture(scope="module")
def pot():
    return make_primitive("teapot", divisions=8)


def _borders(samples=17):
    s = np.linspace(0, 1, samples)
    out = []
    for k, g in enumerate(teapot_patches()):
        bp = BezierPatch(g)
        for name, (u, v) in {"u0": (0.0, s), "u1": (1.0, s), "v0": (s, 0.0), "v1": (s, 1.0)}.items():
            out.append(((k, name), bp.point(u, v).reshape(-1, 3)))
    return out


def test_registered_and_data_inside_the_package(pot):
    assert "teapot" in PRIMITIVES and pot.name == "teapot"
    path = Path(str(_data_file()))
    assert path.parts[-3:] == ("sintesis", "data", "teapot.bpt") and "shared" not in path.parts
    if SHARED.exists():
        assert path.read_bytes() == SHARED.read_bytes()
    assert len(read_bpt(path)) == 32


def test_y_up_bottom_on_the_floor(pot):
    lo, hi = pot.bounds()
    assert lo[1] == pytest.approx(0.0, abs=1e-6) and hi[1] == pytest.approx(3.15, abs=1e-6)  # lid knob on top
    assert lo[0] == pytest.approx(-3.0, abs=1e-3) and hi[0] > 3.2  # handle at −x, spout at +x
    assert lo[2] == pytest.approx(-2.0, abs=1e-3) and hi[2] == pytest.approx(2.0, abs=1e-3)
    big = make_primitive("teapot", divisions=4, size=2.0)
    assert big.bounds()[1][1] == pytest.approx(6.3, abs=1e-5)


def test_adjacent_patch_borders_coincide():
    borders = _borders()
    pairs, matched = 0, set()
    for i, (ka, a) in enumerate(borders):
        if np.ptp(a, axis=0).max() < 1e-12:
            continue  # a border collapsed to a point (the lid's and bottom's poles)
        for j in range(i + 1, len(borders)):
            b = borders[j][1]
            gap = min(np.abs(a - b).max(), np.abs(a - b[::-1]).max())
            if gap < 1e-3:
                assert gap < 1e-6
                pairs += 1
                matched |= {ka, borders[j][0]}
    assert pairs == 52
    open_borders = {k for k, q in borders if k not in matched and np.ptp(q, axis=0).max() > 1e-12}
    expected = ({(p, "v0") for p in (0, 1, 2, 3)}          # rim, inner edge
                | {(p, "v1") for p in (24, 25, 26, 27)}    # lid, outer edge (it sits inside the rim)
                | {(12, "v0"), (13, "v0"), (14, "v1"), (15, "v1")}   # handle ends, inside the body
                | {(16, "v0"), (17, "v0"), (18, "v1"), (19, "v1")})  # spout base and mouth
    assert open_borders == expected


@pytest.mark.parametrize("divisions", [4, 8])
def test_welded_mesh_has_no_cracks(divisions):
    m = teapot(divisions)
    rep = m.edge_report()
    assert rep["consistent"] and rep["nonmanifold_edges"] == 0
    assert rep["boundary_edges"] == 16 * divisions  # the 16 open borders above, nothing else
    # Vertices are shared by index, not only by value: a position appears twice only on the
    # texture seam (s = 0 | 1, where s differs by one) or where the handle touches the body.
    p = np.round(m.positions.astype(np.float64), 5)
    _, inverse, counts = np.unique(p, axis=0, return_inverse=True, return_counts=True)
    dup = counts[inverse.reshape(-1)] > 1
    s = m.attributes["texcoord"][:, 0]
    seam = (s < 1e-6) | (s > 1 - 1e-6)
    touch = np.all(np.abs(p - [-2.0, 0.9, 0.0]) < 1e-5, axis=1)
    assert np.all(seam[dup] | touch[dup])
    unwelded = teapot(divisions, weld=False)
    assert unwelded.vertex_count == 32 * (divisions + 1) ** 2 > m.vertex_count


def test_welded_normals_are_the_patches_own():
    """Every patch's analytic normal survives the weld (touching surfaces are not averaged)."""
    welded, loose = teapot(8), teapot(8, weld=False)
    key = lambda p: [tuple(r) for r in np.round(p.astype(np.float64), 5)]
    at = {}
    for k, n in zip(key(welded.positions), welded.attributes["normal"]):
        at.setdefault(k, []).append(n)
    for k, n in zip(key(loose.positions), loose.attributes["normal"]):
        assert max(float(np.dot(n, m)) for m in at[k]) > 0.999, k


def test_normals_unit_outward_and_agree_with_faces(pot):
    n = pot.attributes["normal"].astype(np.float64)
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, atol=1e-6)
    t = pot.triangles()
    dots = np.einsum("tkd,td->tk", n[t], pot.face_normals())
    assert dots.min() > 0 and np.median(dots) > 0.99
    # Signed volume Σ p0·(p1 × p2)/6 is positive when the faces are CCW seen from outside.
    p = pot.positions.astype(np.float64)[t]
    volume = np.einsum("td,td->t", p[:, 0], np.cross(p[:, 1], p[:, 2])).sum() / 6
    assert volume > 15.0  # the body alone, a solid of revolution of radius ≤ 2 and height 2.4


def test_normals_point_out_by_winding_number(pot):
    """Generalised winding number: ≈ 0 just outside the surface, ≈ 1 just inside."""
    p = pot.positions.astype(np.float64)
    n = pot.attributes["normal"].astype(np.float64)
    tri = p[pot.triangles()]

    def winding(q):
        a, b, c = (tri[None, :, k] - q[:, None] for k in range(3))
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        det = np.einsum("qtd,qtd->qt", a, np.cross(b, c))
        dot = lambda x, y: np.einsum("qtd,qtd->qt", x, y)
        den = la * lb * lc + dot(a, b) * lc + dot(b, c) * la + dot(c, a) * lb
        return (2 * np.arctan2(det, den)).sum(1) / (4 * np.pi)

    idx = np.random.default_rng(0).choice(len(p), 200, replace=False)
    outside, inside = winding(p[idx] + 0.01 * n[idx]), winding(p[idx] - 0.01 * n[idx])
    # Not every sample: the model is open at the lid and pierced by the handle and spout.
    assert np.mean(outside < 0.5) > 0.9 and np.mean(inside > 0.5) > 0.9


def test_poles_have_axis_normals(pot):
    p, n = pot.positions, pot.attributes["normal"]
    top = np.all(np.abs(p - [0, 3.15, 0]) < 1e-6, axis=1)
    bottom = np.all(np.abs(p) < 1e-6, axis=1)
    assert top.any() and bottom.any()
    np.testing.assert_allclose(n[top], np.tile([0, 1, 0], (top.sum(), 1)), atol=1e-6)
    np.testing.assert_allclose(n[bottom], np.tile([0, -1, 0], (bottom.sum(), 1)), atol=1e-6)


def test_bad_parameters_and_files(tmp_path):
    for kw in ({"divisions": 0}, {"divisions": 2.5}, {"size": -1.0}, {"size": float("nan")}):
        with pytest.raises(MeshError):
            make_primitive("teapot", **kw)
    bad = tmp_path / "bad.bpt"
    bad.write_text("2\n3 3\n0 0 0\n")
    with pytest.raises(MeshError, match="bad.bpt"):
        read_bpt(bad)
    with pytest.raises(MeshError):
        read_bpt(tmp_path / "missing.bpt")
