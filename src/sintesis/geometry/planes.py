"""Planes of planar objects (mirrors of section 7.2, receivers of section 7.3) and their matrices: numpy only.

A mirror or a projective-shadow receiver must be flat: its vertices are
fitted with a plane by least squares (the smallest singular vector of the
centred points) and every vertex must lie within a tolerance of it,
relative to the object's size, or the object is refused with one line.
"""

from __future__ import annotations

import numpy as np

from ..errors import SceneError
from ..transforms import mirror, normal_matrix

DEFAULT_TOLERANCE = 1e-4  # of the bounding-box diagonal


def fit_plane(points: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """(point, unit normal, largest distance of a point from the plane) for (N, 3) points."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    c = p.mean(axis=0)
    _, _, vt = np.linalg.svd(p - c, full_matrices=False)
    n = vt[-1] / np.linalg.norm(vt[-1])
    return c, n, float(np.max(np.abs((p - c) @ n))) if len(p) else 0.0


def object_plane(mesh, name: str, tolerance: float = DEFAULT_TOLERANCE, what: str = "mirror") -> tuple[np.ndarray, np.ndarray]:
    """The object-space plane (point, normal) of a planar mesh; :class:`SceneError` if it is not flat.

    The normal points the way the mesh's own normals (or, without them, its
    counter-clockwise faces) point.
    """
    p = mesh.positions.astype(np.float64)
    if len(p) < 3:
        raise SceneError(f"{what} {name!r}: a plane needs at least 3 vertices, the mesh has {len(p)}")
    lo, hi = p.min(axis=0), p.max(axis=0)
    size = float(np.linalg.norm(hi - lo))
    c, n, worst = fit_plane(p)
    if size == 0 or np.linalg.matrix_rank(p - c, tol=size * 1e-9) < 2:
        raise SceneError(f"{what} {name!r}: its vertices are collinear; it has no plane")
    if worst > tolerance * size:
        raise SceneError(f"{what} {name!r} is not planar: a vertex lies {worst:.3g} from the best plane "
                         f"(allowed {tolerance * size:.3g}, {tolerance:g} of its size {size:.3g})")
    if mesh.has("normal"):
        facing = float(np.sum(mesh.attributes["normal"][:, :3] @ n))
    else:
        facing = float(np.sum(mesh.face_normals() @ n))
    return c, (n if facing >= 0 else -n)


def world_plane(point: np.ndarray, normal: np.ndarray, model: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """An object-space plane carried to world space by ``model`` (normals by the normal matrix)."""
    m = np.asarray(model, dtype=np.float64)
    p = (m @ np.r_[point, 1.0])[:3]
    n = normal_matrix(m).astype(np.float64) @ np.asarray(normal, dtype=np.float64)
    return p, n / np.linalg.norm(n)


def plane_equation(point: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """(a, b, c, d) with a·x + b·y + c·z + d = 0."""
    n = np.asarray(normal, dtype=np.float64)
    return np.r_[n, -float(n @ np.asarray(point, dtype=np.float64))]


def mirror_matrix(point: np.ndarray, normal: np.ndarray, eye: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """(M of eq 7.3, the clip plane of the reflected scene) for a mirror seen from ``eye``; None if edge-on."""
    n = np.asarray(normal, dtype=np.float64)
    side = float(n @ (eye - point))
    if abs(side) < 1e-9:
        return None
    if side < 0:
        n = -n  # the face the viewer sees
    # A reflected point W = M·p is kept when the real p is on the viewer's side: n·p + d ≥ 0 ⇔ −(n·W + d) ≥ 0.
    d = -float(n @ point)
    return mirror(point, n).astype(np.float64), -np.r_[n, d]


def light_vector(light) -> np.ndarray:
    """The homogeneous light of eq 7.4: (x, y, z, 1) for a point or spot light, (−d, 0) for a directional one."""
    if light.type == "directional":
        d = -np.asarray(light.direction, dtype=np.float64)  # towards the light (its rays travel along direction)
        return np.r_[d / np.linalg.norm(d), 0.0]
    return np.r_[np.asarray(light.position, dtype=np.float64), 1.0]
