"""Chapter 7–8 geometry without GL: tangents, planes of mirrors and receivers, eqs 7.3 and 7.4."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from sintesis.errors import MeshError, SceneError
from sintesis.geometry import Mesh, make_primitive
from sintesis.geometry.tangents import compute_tangents
from sintesis.geometry.planes import fit_plane, light_vector, mirror_matrix, object_plane, world_plane
from sintesis.scene import Light
from sintesis import transforms as T


# --- tangents ---------------------------------------------------------------------------------

def test_plane_tangent_is_the_direction_of_increasing_s():
    m = make_primitive("plane", size=2.0, divisions=3).with_tangents()
    t = m.attributes["tangent"]
    # primitives.plane: x = (u − ½)·size, z = (½ − v)·size: s grows along +x, t along −z
    assert np.allclose(t[:, :3], [1, 0, 0], atol=1e-6)
    n = m.attributes["normal"]
    b = t[:, 3:4] * np.cross(n, t[:, :3])
    assert np.allclose(b, [0, 0, -1], atol=1e-6)


def test_sphere_tangents_are_dp_dtheta_away_from_the_poles():
    m = make_primitive("sphere", segments=48, rings=24).with_tangents()
    p, t, uv = m.positions.astype(float), m.attributes["tangent"], m.attributes["texcoord"]
    theta = uv[:, 0] * 2 * np.pi
    analytic = np.stack([np.cos(theta), np.zeros_like(theta), -np.sin(theta)], -1)  # ∂P/∂θ normalised
    # (at the seam u = 0 | 1 only one side's triangles contribute: off by half a segment there)
    away = (np.abs(p[:, 1]) < 0.9) & (uv[:, 0] > 1e-6) & (uv[:, 0] < 1 - 1e-6)
    assert np.abs(t[away, :3] - analytic[away]).max() < 0.01
    assert np.allclose(np.linalg.norm(t[:, :3], axis=1), 1, atol=1e-5)
    assert np.abs(np.einsum("ij,ij->i", t[:, :3], m.attributes["normal"])).max() < 1e-5   # orthogonal to N


def test_mirrored_texture_coordinates_flip_the_handedness():
    pos = [(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]
    nor = [(0, 0, 1)] * 4
    tris = np.array([[0, 1, 2], [0, 2, 3]])
    right = compute_tangents(pos, nor, [(0, 0), (1, 0), (1, 1), (0, 1)], tris)
    mirrored = compute_tangents(pos, nor, [(0, 1), (1, 1), (1, 0), (0, 0)], tris)   # t runs down
    assert np.all(right[:, 3] == 1) and np.all(mirrored[:, 3] == -1)
    assert np.allclose(right[:, :3], [1, 0, 0]) and np.allclose(mirrored[:, :3], [1, 0, 0])


@settings(max_examples=30, deadline=None)
@given(st.floats(0.2, 3.0), st.floats(0.2, 3.0), st.floats(-3.0, 3.0))
def test_tangent_follows_a_linear_texture_mapping(a, b, angle):
    """For s = a·x' (x' along a rotated axis), T must be that axis whatever the triangulation."""
    r = T.rotate_z(angle)[:3, :3].astype(float)
    rng = np.random.default_rng(1)
    pts = rng.uniform(-1, 1, (12, 2))
    pos = np.c_[pts, np.zeros(12)] @ r.T
    local = pts
    uv = np.c_[a * local[:, 0], b * local[:, 1]]
    from scipy.spatial import Delaunay
    tris = Delaunay(pts).simplices
    e1, e2 = pts[tris[:, 1]] - pts[tris[:, 0]], pts[tris[:, 2]] - pts[tris[:, 0]]
    ccw = e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0] > 0
    tris = np.where(ccw[:, None], tris, tris[:, [0, 2, 1]])
    tan = compute_tangents(pos, np.tile([0, 0, 1.0], (12, 1)), uv, tris)
    assert np.allclose(tan[:, :3], r[:, 0], atol=1e-5)
    assert np.all(tan[:, 3] == 1)


def test_tangents_need_texture_coordinates():
    with pytest.raises(MeshError, match="texture coordinates"):
        Mesh({"position": [(0, 0, 0), (1, 0, 0), (0, 1, 0)]}).with_tangents()


# --- planes ---------------------------------------------------------------------------------

def test_object_plane_of_a_rotated_quad_and_its_world_plane():
    m = make_primitive("plane", size=2.0, divisions=4)
    p, n = object_plane(m, "floor")
    assert np.allclose(n, [0, 1, 0]) and abs(p[1]) < 1e-9
    model = T.translate([0, 2, 0]) @ T.rotate_x(np.radians(90)) @ T.scale([2, 1, 3])
    wp, wn = world_plane(p, n, model)
    assert np.allclose(wn, [0, 0, 1], atol=1e-6) and np.isclose(wp[1], 2)


def test_a_curved_object_is_not_a_plane():
    with pytest.raises(SceneError, match="not planar"):
        object_plane(make_primitive("sphere"), "ball")
    with pytest.raises(SceneError, match="not planar"):
        object_plane(make_primitive("cube"), "box")


def test_a_slightly_bent_plane_is_refused_beyond_the_tolerance():
    m = make_primitive("plane", size=1.0, divisions=2)
    pos = m.positions.copy()
    pos[4, 1] = 1e-3
    bent = Mesh(dict(m.attributes, position=pos), m.indices)
    object_plane(bent, "ok", tolerance=1e-2)
    with pytest.raises(SceneError, match="not planar"):
        object_plane(bent, "bent", tolerance=1e-4)


def test_fit_plane_recovers_a_random_plane():
    rng = np.random.default_rng(0)
    n = rng.normal(size=3)
    n /= np.linalg.norm(n)
    u = np.cross(n, [1, 0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    pts = 3 * n + rng.uniform(-1, 1, (50, 1)) * u + rng.uniform(-1, 1, (50, 1)) * v
    c, m, worst = fit_plane(pts)
    assert abs(abs(m @ n) - 1) < 1e-9 and worst < 1e-9 and np.isclose(c @ n, 3)


# --- eq 7.3 and eq 7.4 ------------------------------------------------------------------------

def test_mirror_matrix_faces_the_viewer_and_its_clip_plane_keeps_the_real_side():
    M, clip = mirror_matrix(np.array([0, 0, 0.0]), np.array([0, -1, 0.0]), eye=np.array([0, 3, 4.0]))
    assert np.allclose(M @ M, np.eye(4)) and np.isclose(np.linalg.det(M[:3, :3]), -1)
    real = np.array([0.3, 0.7, -0.2, 1.0])        # on the viewer's side
    behind = np.array([0.3, -0.7, -0.2, 1.0])     # below the mirror: must not be reflected
    assert clip @ (M @ real) > 0 and clip @ (M @ behind) < 0
    assert np.allclose((M @ real)[:3], [0.3, -0.7, -0.2])
    assert mirror_matrix(np.zeros(3), np.array([0, 1.0, 0]), eye=np.array([1.0, 0, 0])) is None  # edge-on


def test_eq_7_4_with_the_scene_light_puts_shadows_on_the_plane_along_the_light():
    plane = np.array([0.2, 1.0, -0.1, 0.5])
    for light in (Light("point", position=(1, 4, 2)), Light("directional", direction=(0.3, -1, 0.2))):
        S = T.planar_shadow(light_vector(light), plane).astype(np.float64)
        p = np.array([0.4, 1.5, -0.3, 1.0])
        q = S @ p
        q = q[:3] / q[3]
        assert abs(plane[:3] @ q + plane[3]) < 1e-5        # on the plane
        to_light = (np.asarray(light.position) - p[:3]) if light.type == "point" else -np.asarray(light.direction)
        assert np.linalg.norm(np.cross(q - p[:3], to_light)) < 1e-4   # on the line from the light through p
