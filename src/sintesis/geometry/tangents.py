"""Per-vertex tangents from texture coordinates (for bump mapping, section 8.4).

A normal map stores normals in tangent space: x along +s, y along +t, z along
the surface normal. To bring them to eye space a vertex needs the surface
directions in which s and t grow. For a triangle with edges ``e1 = p1 − p0``,
``e2 = p2 − p0`` and texture-coordinate differences ``(Δs1, Δt1)``,
``(Δs2, Δt2)``::

    [T]            1            [ Δt2  −Δt1] [e1]
    [B]  =  ───────────────── · [−Δs2   Δs1] [e2]
            Δs1·Δt2 − Δs2·Δt1

T and B of the triangles around a vertex are summed (weighted by their area
in texture space, which the unnormalised formula gives for free), T is made
orthogonal to the vertex normal (Gram–Schmidt) and normalised, and the
fourth component ``w = ±1`` records whether (N × T) points along B or against
it (a mirrored texture), so the shader rebuilds ``B = w · (N × T)``.
"""

from __future__ import annotations

import numpy as np

from ..errors import MeshError


def compute_tangents(positions: np.ndarray, normals: np.ndarray, texcoords: np.ndarray,
                     triangles: np.ndarray) -> np.ndarray:
    """(N, 4) float32 tangents ``(Tx, Ty, Tz, w)`` for a triangle mesh.

    Vertices whose texture coordinates are degenerate (no triangle gives a
    usable direction) get any unit vector orthogonal to their normal.
    """
    p = np.asarray(positions, dtype=np.float64)
    n = np.asarray(normals, dtype=np.float64)
    uv = np.asarray(texcoords, dtype=np.float64)[:, :2]
    t = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    e1, e2 = p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]
    d1, d2 = uv[t[:, 1]] - uv[t[:, 0]], uv[t[:, 2]] - uv[t[:, 0]]
    det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
    ok = np.abs(det) > 1e-20
    # The sign of det says whether the texture is mirrored on this face; its size weights the face.
    face_t = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) * np.sign(det)[:, None]
    face_b = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) * np.sign(det)[:, None]
    face_t[~ok] = 0.0
    face_b[~ok] = 0.0
    tan = np.zeros_like(p)
    bit = np.zeros_like(p)
    for k in range(3):
        np.add.at(tan, t[:, k], face_t)
        np.add.at(bit, t[:, k], face_b)
    tan -= n * np.einsum("ij,ij->i", n, tan)[:, None]           # Gram–Schmidt against the normal
    length = np.linalg.norm(tan, axis=1)
    bad = length < 1e-12
    if np.any(bad):
        # Any direction orthogonal to N: N × (the axis least aligned with N).
        axis = np.eye(3)[np.argmin(np.abs(n[bad]), axis=1)]
        tan[bad] = np.cross(n[bad], axis)
        length[bad] = np.linalg.norm(tan[bad], axis=1)
    tan /= np.maximum(length, 1e-30)[:, None]
    w = np.where(np.einsum("ij,ij->i", np.cross(n, tan), bit) < 0.0, -1.0, 1.0)
    return np.concatenate([tan, w[:, None]], axis=1).astype(np.float32)
