"""The book's geometric transformations (chapters 3, 4 and 7), in numpy.

Conventions (as in the book and GLM): column vectors, ``q = M @ p``,
composition right to left (``M = T @ R @ S`` scales first), right-handed world,
camera looking down −Z, clip-space depth −1..1 (GLM's ``perspectiveRH_NO``).
Angles in radians here (``np.radians(30)``), as the book's matrices; everywhere else a user writes
an angle — a node's operation list, a camera's ``fovy``, a scene file — it is in degrees. Every function returns a float32 (4, 4) array (the normal
matrix is (3, 3)); matrices are transposed once, at upload to GL.
"""

from __future__ import annotations

import math
from array import array as _array

import numpy as np
from numpy.typing import ArrayLike

from .errors import ParameterError

__all__ = [
    "identity", "translate", "scale", "rotate_x", "rotate_y", "rotate_z", "rotate",
    "rotate_axis_angle", "look_at", "ortho", "perspective", "viewport", "normal_matrix",
    "mirror", "planar_shadow", "transform_points",
]


def _vec3(v: ArrayLike, name: str) -> np.ndarray:
    try:
        a = np.asarray(v, dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise ParameterError(f"{name}: expected 3 finite numbers, got {v!r}") from None
    if a.shape != (3,) or not np.all(np.isfinite(a)):
        raise ParameterError(f"{name}: expected 3 finite numbers, got {v!r}")
    return a


def identity() -> np.ndarray:
    """The 4×4 identity matrix (float32)."""
    return np.eye(4, dtype=np.float32)


def _components(name: str, first, rest: tuple) -> ArrayLike:
    """``f(x, y, z)`` or ``f([x, y, z])``: the separate numbers as one vector (GLM takes both)."""
    if not rest:
        return first
    if len(rest) != 2:
        raise ParameterError(f"{name}: expected a vector or 3 numbers, got {1 + len(rest)} arguments")
    return (first, *rest)


def translate(t: ArrayLike, *yz: float) -> np.ndarray:
    """Translation by t (eq 3.2; the book prints zeros on the diagonal, see Errata).

    ``translate([1, 2, 3])`` and ``translate(1, 2, 3)`` are the same matrix.
    """
    m = np.eye(4)
    m[:3, 3] = _vec3(_components("translate", t, yz), "translate")
    return m.astype(np.float32)


def scale(s: ArrayLike, *yz: float) -> np.ndarray:
    """Scale by (sx, sy, sz) (eq 3.3); a single number scales uniformly.

    ``scale([2, 2, 2])``, ``scale(2, 2, 2)`` and ``scale(2)`` are the same matrix.
    """
    try:
        a = np.asarray(_components("scale", s, yz), dtype=np.float64).reshape(-1)
    except (TypeError, ValueError):
        raise ParameterError(f"scale: expected a number or 3 numbers, got {s!r}") from None
    if a.size == 1:
        a = np.repeat(a, 3)
    a = _vec3(a, "scale")
    return np.diag([*a, 1.0]).astype(np.float32)


def rotate_x(angle: float) -> np.ndarray:
    """Rotation about X by angle radians (eq 3.6), counter-clockwise seen from +X."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1]], dtype=np.float32)


def rotate_y(angle: float) -> np.ndarray:
    """Rotation about Y (eq 3.7)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1]], dtype=np.float32)


def rotate_z(angle: float) -> np.ndarray:
    """Rotation about Z (eq 3.8)."""
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], dtype=np.float32)


def rotate(angle: float, axis: ArrayLike) -> np.ndarray:
    """Rotation by angle about an arbitrary axis through the origin (section 3.4).

    The book's method (eqs 3.9, 3.10): a change of basis R whose rows are d
    (the unit axis), e ⊥ d and f = d × e takes d to the X axis; rotate about X
    and change back: ``R_d(φ) = Rᵀ · R_x(φ) · R``. e comes from d by zeroing
    its smallest component, swapping the other two and negating one. It equals
    the usual axis–angle (Rodrigues) rotation.
    """
    x, y, z = _vec3(axis, "rotate axis").tolist()
    if x == 0.0 and y == 0.0 and z == 0.0:
        raise ParameterError("rotate: the axis must not be the zero vector")
    m = np.eye(4, dtype=np.float32)
    m[:3, :3] = _rotation3(float(angle), x, y, z)
    return m


def _rotation3(angle: float, x: float, y: float, z: float) -> list[list[float]]:
    """The 3×3 of :func:`rotate` in Python floats, for a finite non-zero axis (x, y, z).

    Computed as :func:`rotate` documents, ``Rᵀ · R_x(φ) · R`` written out:
    ``d_p d_q + (c e_p + s f_p) e_q + (c f_p − s e_p) f_q`` with c, s rounded
    to float32 as :func:`rotate_x` rounds them, and each entry rounded to
    float32 as the matrix :func:`rotate` returns. No numpy call: the scene
    loader composes thousands of these (``scene/node.py``).
    """
    n = math.sqrt(x * x + y * y + z * z)
    d0, d1, d2 = x / n, y / n, z / n
    a0, a1, a2 = abs(d0), abs(d1), abs(d2)
    # e: zero the smallest component of d (the first of equals, as np.argmin), swap the other two, negate one
    if a0 <= a1 and a0 <= a2:
        e0, e1, e2 = 0.0, -d2, d1
    elif a1 <= a2:
        e0, e1, e2 = -d2, 0.0, d0
    else:
        e0, e1, e2 = -d1, d0, 0.0
    ne = math.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
    e0, e1, e2 = e0 / ne, e1 / ne, e2 / ne
    f0, f1, f2 = d1 * e2 - d2 * e1, d2 * e0 - d0 * e2, d0 * e1 - d1 * e0
    c, s = _array("f", (math.cos(angle), math.sin(angle))).tolist()
    u0, u1, u2 = c * e0 + s * f0, c * e1 + s * f1, c * e2 + s * f2
    w0, w1, w2 = c * f0 - s * e0, c * f1 - s * e1, c * f2 - s * e2
    r = _array("f", (d0 * d0 + u0 * e0 + w0 * f0, d0 * d1 + u0 * e1 + w0 * f1, d0 * d2 + u0 * e2 + w0 * f2,
                     d1 * d0 + u1 * e0 + w1 * f0, d1 * d1 + u1 * e1 + w1 * f1, d1 * d2 + u1 * e2 + w1 * f2,
                     d2 * d0 + u2 * e0 + w2 * f0, d2 * d1 + u2 * e1 + w2 * f1, d2 * d2 + u2 * e2 + w2 * f2)).tolist()
    return [r[0:3], r[3:6], r[6:9]]


def rotate_axis_angle(angle: float, axis: ArrayLike) -> np.ndarray:
    """Rodrigues' formula; the closed form :func:`rotate` must agree with."""
    w = _vec3(axis, "rotate axis")
    w = w / np.linalg.norm(w)
    x, y, z = w
    c, s, t = np.cos(angle), np.sin(angle), 1 - np.cos(angle)
    m = np.eye(4)
    m[:3, :3] = [[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
                 [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
                 [t * x * z - s * y, t * y * z + s * x, t * z * z + c]]
    return m.astype(np.float32)


def look_at(eye: ArrayLike, target: ArrayLike, up: ArrayLike) -> np.ndarray:
    """Camera (view) matrix of eq 4.1: world to eye coordinates, looking down −Z."""
    e, c, u = _vec3(eye, "eye"), _vec3(target, "target"), _vec3(up, "up")
    f = c - e
    nf = math.sqrt(float(f @ f))
    if nf == 0.0:
        raise ParameterError("look_at: eye and target are the same point")
    f /= nf
    s = _cross(f, u)
    ns = math.sqrt(float(s @ s))
    if ns < 1e-9 * max(1.0, math.sqrt(float(u @ u))):
        raise ParameterError("look_at: up is parallel to the view direction (or zero)")
    s /= ns
    v = _cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, v, -f
    m[:3, 3] = -m[:3, :3] @ e
    return m.astype(np.float32)


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a × b of two 3-vectors (np.cross costs ten times more for one pair)."""
    a0, a1, a2 = a.tolist()
    b0, b1, b2 = b.tolist()
    return np.array([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0])


def ortho(left: float, right: float, bottom: float, top: float, near: float, far: float) -> np.ndarray:
    """Parallel projection of eq 4.2 (GLM ``orthoRH_NO``)."""
    if right == left or top == bottom or far == near:
        raise ParameterError("ortho: left≠right, bottom≠top and near≠far are required")
    m = np.eye(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[0, 3] = -(right + left) / (right - left)
    m[1, 3] = -(top + bottom) / (top - bottom)
    m[2, 3] = -(far + near) / (far - near)
    return m.astype(np.float32)


def perspective(fovy: float, aspect: float, near: float, far: float) -> np.ndarray:
    """Perspective projection (eq 4.3 corrected, see Errata; GLM ``perspectiveRH_NO``).

    ``fovy`` is the full vertical angle in radians; f = 1/tan(fovy/2),
    m00 = f/aspect, m11 = f.
    """
    if not 0.0 < fovy < np.pi:
        raise ParameterError(f"perspective: fovy must be in (0, 180) degrees, got {np.degrees(fovy):g}")
    if aspect <= 0:
        raise ParameterError(f"perspective: aspect must be > 0, got {aspect:g}")
    if near <= 0:
        raise ParameterError(f"perspective: near must be > 0, got {near:g}")
    if far <= near:
        raise ParameterError(f"perspective: far must be > near, got near={near:g} far={far:g}")
    f = 1.0 / np.tan(fovy / 2.0)
    m = np.zeros((4, 4))
    m[0, 0] = f / aspect
    m[1, 1] = f
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2.0 * far * near / (far - near)
    m[3, 2] = -1.0
    return m.astype(np.float32)


def viewport(x: float, y: float, width: float, height: float) -> np.ndarray:
    """Window transform (eq 4.4 in OpenGL's form, see Errata).

    Maps NDC to window coordinates: x_w = (x_ndc + 1)·width/2 + x, likewise y;
    depth −1..1 to 0..1. The book's (n−1)/2 form puts pixel centres on
    integers; OpenGL puts them at +0.5, which is what this follows.
    """
    m = np.eye(4)
    m[0, 0], m[0, 3] = width / 2.0, x + width / 2.0
    m[1, 1], m[1, 3] = height / 2.0, y + height / 2.0
    m[2, 2], m[2, 3] = 0.5, 0.5
    return m.astype(np.float32)


def normal_matrix(m: ArrayLike) -> np.ndarray:
    """Normal matrix: transpose of the adjugate of the upper 3×3 (Listing 3.1).

    Equal to the inverse transpose up to the factor det(M), which the shader's
    normalisation removes; unlike the inverse it exists for singular matrices
    (a scale of zero flattens a mesh, its normals still point somewhere). The
    sign of det is removed so a mirrored model (Exercise 3.1) keeps its
    normals pointing out.
    """
    (a, b, c), (d, e, f), (g, h, i) = np.asarray(m, dtype=np.float64)[:3, :3].tolist()
    # The cofactor matrix, written out: cof = det(A)·A⁻ᵀ (np.cross costs ~15 µs a call here).
    cof = [[e * i - f * h, f * g - d * i, d * h - e * g],
           [c * h - b * i, a * i - c * g, b * g - a * h],
           [b * f - c * e, c * d - a * f, a * e - b * d]]
    # For a mirroring matrix (det < 0) that would turn the normals inwards,
    # so take the sign of det out (the length is normalised later).
    if a * cof[0][0] + b * cof[0][1] + c * cof[0][2] < 0:
        cof = [[-x for x in row] for row in cof]
    return np.array(cof, dtype=np.float32)


def mirror(point: ArrayLike, normal: ArrayLike) -> np.ndarray:
    """Reflection through the plane with the given point and normal (eq 7.3)."""
    p = _vec3(point, "mirror point")
    n = _vec3(normal, "mirror normal")
    if np.linalg.norm(n) == 0:
        raise ParameterError("mirror: the plane normal must not be zero")
    n = n / np.linalg.norm(n)
    d = -n @ p
    m = np.eye(4)
    m[:3, :3] -= 2.0 * np.outer(n, n)
    m[:3, 3] = -2.0 * d * n
    return m.astype(np.float32)


def planar_shadow(light: ArrayLike, plane: ArrayLike) -> np.ndarray:
    """Shadow matrix of eq 7.4: projects points from a light onto a plane.

    ``light`` is homogeneous (x, y, z, w): w = 1 for a point light, w = 0 for
    a directional light (then xyz is the direction towards the light).
    ``plane`` is (a, b, c, d) with a·x + b·y + c·z + d = 0.
    """
    lt = np.asarray(light, dtype=np.float64).reshape(4)
    pl = np.asarray(plane, dtype=np.float64).reshape(4)
    m = (pl @ lt) * np.eye(4) - np.outer(lt, pl)
    return m.astype(np.float32)


def transform_points(m: ArrayLike, points: ArrayLike) -> np.ndarray:
    """Apply a 4×4 matrix to (N, 3) points, with the perspective division."""
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    h = np.c_[p, np.ones(len(p))] @ np.asarray(m, dtype=np.float64).T
    return h[:, :3] / h[:, 3:4]
