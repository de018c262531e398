"""Welding coincident positions, and smooth normals that keep creases (``normals = "smooth"``).

A file that stores every triangle with its own three corners (STL always, many
OBJ/PLY exports) has no shared vertices, so averaging the normals of the faces
around a vertex changes nothing. :func:`smooth_normals` first welds positions
equal when rounded to :data:`WELD_DECIMALS` decimals (the tolerance, 10⁻⁶ in
the file's units, as the edge report uses), then averages, at each corner, the
area-weighted normals of the faces around its welded position whose normal is
within the crease angle of the corner's own face: edges sharper than the angle
stay sharp (like trimesh's ``smooth_shaded`` and Blender's auto-smooth).
"""

from __future__ import annotations

import numpy as np

WELD_DECIMALS = 6
CREASE_ANGLE = 60.0  # degrees: the default of ``crease_angle``


def weld(positions: np.ndarray, decimals: int = 6) -> tuple[np.ndarray, np.ndarray]:
    """Positions equal when rounded to ``decimals``: (welded index of each vertex, lowest vertex of each weld).

    The welds are numbered in lexicographic order of their positions (as ``np.unique(axis=0)`` does),
    found with one ``lexsort`` of integer grid coordinates, not row-wise ``unique``.
    """
    p = np.asarray(positions, dtype=np.float64)
    n = len(p)
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    q = np.round(p, decimals)
    order = np.lexsort((q[:, 2], q[:, 1], q[:, 0]))  # stable: the first of each run is the lowest index
    s = q[order]
    new = np.empty(n, dtype=bool)
    new[0] = True
    np.any(s[1:] != s[:-1], axis=1, out=new[1:])
    ids = np.cumsum(new) - 1
    inverse = np.empty(n, dtype=np.int64)
    inverse[order] = ids
    return inverse, order[new]



def smooth_normals(positions: np.ndarray, triangles: np.ndarray, crease_angle: float = CREASE_ANGLE) \
        -> tuple[np.ndarray, np.ndarray]:
    """(corner normals (3T, 3), the welded vertex of each corner (3T,)) for triangles on welded positions.

    A corner's normal is the normalised sum of the area-weighted normals of the faces that share
    its welded position and whose unit normals are within ``crease_angle`` degrees of its face's.
    """
    p = np.asarray(positions, dtype=np.float64)
    t = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    inverse, _ = weld(p)
    fn = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]])  # length = 2·area
    length = np.linalg.norm(fn, axis=1, keepdims=True)
    unit = np.divide(fn, length, out=np.zeros_like(fn), where=length > 0)
    corner_vertex = inverse[t].reshape(-1)
    corner_face = np.repeat(np.arange(len(t)), 3)
    order = np.argsort(corner_vertex, kind="stable")
    cv = corner_vertex[order]
    start = np.flatnonzero(np.r_[True, cv[1:] != cv[:-1]])
    size = np.diff(np.r_[start, len(cv)])
    cos_limit = np.cos(np.radians(min(max(float(crease_angle), 0.0), 180.0)))
    out = np.zeros((len(corner_vertex), 3))
    # Pairs of corners at the same welded vertex: most vertices have few corners (≤ 12), so the
    # pairs are made group by group of equal size, vectorised.
    for k in np.unique(size):
        groups = start[size == k]
        if k > 256:  # a vertex shared by very many faces: one at a time, in row blocks
            for g in groups:
                idx = order[g:g + k]
                u, w = unit[corner_face[idx]], fn[corner_face[idx]]
                for r in range(0, k, 256):
                    near = (u[r:r + 256] @ u.T) >= cos_limit - 1e-9
                    out[idx[r:r + 256]] = near.astype(np.float64) @ w
            continue
        idx = order[groups[:, None] + np.arange(k)[None, :]]  # (G, k) corners
        faces = corner_face[idx]
        u = unit[faces]  # (G, k, 3)
        w = fn[faces]
        cos = np.einsum("gid,gjd->gij", u, u)  # (G, k, k)
        near = cos >= cos_limit - 1e-9
        out[idx] = np.einsum("gij,gjd->gid", near.astype(np.float64), w)
    n = np.linalg.norm(out, axis=1, keepdims=True)
    fallback = np.repeat(unit, 3, axis=0)
    out = np.where(n > 0, out / np.maximum(n, 1e-300), fallback)
    return out, corner_vertex
