"""Bicubic surfaces Q(u, v) = U·M·G·Mᵀ·Vᵀ (sections 11.5–11.8), tessellated to meshes.

A patch is a grid G of control points, first index along u, second along v.
Each kind gives, for a set of parameters, the rows of its blending functions
(U·M for the cubic kinds, eq 11.31; Bernstein polynomials for a Bézier patch
of any degree, eq 11.41); the surface is then Σ_ij Bu[a, i]·G[i, j]·Bv[b, j],
which is U·M·G·Mᵀ·Vᵀ evaluated for every (u_a, v_b) at once.

Meshes: positions on a (nu+1)×(nv+1) grid of parameters, normals from the
cross product ∂Q/∂u × ∂Q/∂v of the partial derivatives (not averaged from
faces), texture coordinates (u, v) scaled to [0, 1], triangles wound
counter-clockwise seen from the side ∂Q/∂u × ∂Q/∂v points to. Where that
product vanishes (a patch edge collapsed to a point, as at the teapot's lid
and bottom), the normal is taken a little way inside the patch, where it is
defined, and failing that from the faces around the vertex.

Parameters outside a patch's domain raise :class:`~sintesis.errors.CurveError`.
"""

from __future__ import annotations

import numpy as np

from ._checks import as_divisions, as_grid, as_order, as_params
from .basis import M_B, M_BS, M_H, power_row
from .bezier import bernstein_matrix
from ..errors import CurveError
from ..geometry import Mesh

_NUDGES = (1e-4, 1e-2)  # fractions of the domain to step inside when ∂u × ∂v vanishes


class Patch:
    """Base class: a control grid ``G`` (K, L, 3) and blending functions per direction."""

    G: np.ndarray
    domain_u: tuple[float, float] = (0.0, 1.0)
    domain_v: tuple[float, float] = (0.0, 1.0)
    segments: tuple[int, int] = (1, 1)

    def _basis(self, axis: int, t: np.ndarray, order: int) -> np.ndarray:  # pragma: no cover - abstract
        """(N, K) blending-function rows (or their ``order``-th derivatives) for parameters t along ``axis``."""
        raise NotImplementedError

    def derivative(self, u, v, du: int = 0, dv: int = 0, grid: bool = True) -> np.ndarray:
        """∂^(du+dv) Q / ∂u^du ∂v^dv.

        ``grid=True``: u (A,) and v (B,) give an (A, B, 3) grid; ``grid=False``:
        u and v of equal length N give (N, 3) at the pairs (u_k, v_k).
        """
        du, dv = as_order(du), as_order(dv)
        uf, ushape = as_params(u, self.domain_u, "u")
        vf, vshape = as_params(v, self.domain_v, "v")
        bu, bv = self._basis(0, uf, du), self._basis(1, vf, dv)
        if grid:
            return np.einsum("ai,ijd,bj->abd", bu, self.G, bv, optimize=True).reshape(ushape + vshape + (3,))
        if uf.shape != vf.shape:
            raise CurveError(f"patch: grid=False needs as many u as v, got {len(uf)} and {len(vf)}")
        return np.einsum("ai,ijd,aj->ad", bu, self.G, bv, optimize=True).reshape(ushape + (3,))

    def point(self, u, v, grid: bool = True) -> np.ndarray:
        """Q(u, v) (see :meth:`derivative` for ``grid``)."""
        return self.derivative(u, v, 0, 0, grid)

    def normal(self, u, v, grid: bool = True) -> np.ndarray:
        """Unit normal ∂Q/∂u × ∂Q/∂v, with the fallback for vanishing products described above."""
        n = np.cross(self.derivative(u, v, 1, 0, grid), self.derivative(u, v, 0, 1, grid))
        shape = n.shape
        n = n.reshape(-1, 3)
        uu, vv = (np.meshgrid(u, v, indexing="ij") if grid else (np.asarray(u), np.asarray(v)))
        return _fix_degenerate(self, n, uu.reshape(-1), vv.reshape(-1)).reshape(shape)

    def mesh(self, divisions=(16, 16)) -> Mesh:
        """Tessellate: ``divisions`` (an int or (nu, nv)) per segment in each direction."""
        return tessellate(self, divisions)


def _fix_degenerate(patch: Patch, n: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Normalise; where ∂u × ∂v vanishes, evaluate it a little way towards the patch centre."""
    scale = float(np.ptp(patch.G.reshape(-1, 3), axis=0).max()) or 1.0
    tiny = 1e-10 * scale ** 2
    length = np.linalg.norm(n, axis=1)
    bad = length <= tiny
    (u0, u1), (v0, v1) = patch.domain_u, patch.domain_v
    for step in _NUDGES:
        if not bad.any():
            break
        # Move towards the centre of the domain in both directions: inside, the product is defined.
        uc, vc = (u0 + u1) / 2, (v0 + v1) / 2
        un = u[bad] + step * (u1 - u0) * np.sign(uc - u[bad] + 1e-300)
        vn = v[bad] + step * (v1 - v0) * np.sign(vc - v[bad] + 1e-300)
        m = np.cross(patch.derivative(un, vn, 1, 0, grid=False), patch.derivative(un, vn, 0, 1, grid=False))
        ml = np.linalg.norm(m, axis=1)
        idx = np.nonzero(bad)[0]
        good = ml > tiny
        n[idx[good]] = m[good]
        length[idx[good]] = ml[good]
        bad[idx[good]] = False
    out = np.zeros_like(n)
    ok = ~bad
    out[ok] = n[ok] / length[ok, None]
    return out  # rows still zero are filled from the faces by tessellate()


def grid_triangles(nu: int, nv: int) -> np.ndarray:
    """(2·nu·nv, 3) triangles of an (nu+1)×(nv+1) vertex grid, vertex (a, b) at a·(nv+1) + b.

    Each cell (a, b) gives (a,b)→(a+1,b)→(a+1,b+1) and (a,b)→(a+1,b+1)→(a,b+1):
    counter-clockwise seen from where ∂u × ∂v points.
    """
    a, b = np.meshgrid(np.arange(nu), np.arange(nv), indexing="ij")
    p00 = (a * (nv + 1) + b).reshape(-1)
    p10, p01 = p00 + nv + 1, p00 + 1
    p11 = p10 + 1
    return np.stack([np.stack([p00, p10, p11], 1), np.stack([p00, p11, p01], 1)], axis=1).reshape(-1, 3)


def tessellate(patch: Patch, divisions=(16, 16), name: str = "") -> Mesh:
    """A triangle mesh of ``patch``: positions, normals (∂u × ∂v), texcoords (u, v) in [0, 1], indices.

    ``divisions`` (int or (nu, nv)) counts the quads per segment in each direction.
    """
    du, dv = as_divisions(divisions, "tessellate")
    su, sv = patch.segments
    nu, nv = du * su, dv * sv
    u = np.linspace(*patch.domain_u, nu + 1)
    v = np.linspace(*patch.domain_v, nv + 1)
    pos = patch.point(u, v).reshape(-1, 3)
    nor = patch.normal(u, v).reshape(-1, 3)
    uu, vv = np.meshgrid(np.linspace(0, 1, nu + 1), np.linspace(0, 1, nv + 1), indexing="ij")
    tex = np.stack([uu, vv], -1).reshape(-1, 2)
    tris = grid_triangles(nu, nv)
    missing = np.linalg.norm(nor, axis=1) == 0
    if missing.any():
        smooth = Mesh({"position": pos}, tris.reshape(-1)).with_smooth_normals().attributes["normal"]
        nor[missing] = smooth[missing]
    return Mesh({"position": pos, "normal": nor, "texcoord": tex}, tris.reshape(-1), name=name)


# --- the three kinds -----------------------------------------------------------------------------

class HermitePatch(Patch):
    """Bicubic Hermite patch Q = U·M_H·G_H·M_Hᵀ·Vᵀ (eq 11.39); u, v ∈ [0, 1].

    ``geometry`` is G_H (4, 4, 3): G[a, b] = Q(a, b) for a, b ∈ {0, 1} (the
    corners, upper-left 2×2); G[a, 2 + b] = ∂Q/∂v (upper right); G[2 + a, b] =
    ∂Q/∂u (lower left); G[2 + a, 2 + b] = ∂²Q/∂u∂v, the twists (lower right).
    """

    def __init__(self, geometry):
        self.G = as_grid(geometry, "hermite patch", rows=4, cols=4)

    @classmethod
    def from_corners(cls, corners, tangents_u, tangents_v, twists=None) -> "HermitePatch":
        """From (2, 2, 3) arrays indexed [a][b] at the corner (u, v) = (a, b); twists default to zero."""
        parts = {"corners": corners, "tangents_u": tangents_u, "tangents_v": tangents_v,
                 "twists": np.zeros((2, 2, 3)) if twists is None else twists}
        blocks = {k: as_grid(p, f"hermite patch {k}", rows=2, cols=2) for k, p in parts.items()}
        g = np.empty((4, 4, 3))
        g[:2, :2], g[:2, 2:] = blocks["corners"], blocks["tangents_v"]
        g[2:, :2], g[2:, 2:] = blocks["tangents_u"], blocks["twists"]
        return cls(g)

    def _basis(self, axis, t, order):
        return power_row(t, order) @ M_H


class BezierPatch(Patch):
    """Bézier patch of an (n+1)×(m+1) grid (eqs 11.40–11.41); u, v ∈ [0, 1].

    4×4 grids use the matrix form U·M_B·G·M_Bᵀ·Vᵀ; other sizes the Bernstein sum.
    """

    def __init__(self, points):
        self.G = as_grid(points, "bezier patch", min_size=2)
        self.degree = (self.G.shape[0] - 1, self.G.shape[1] - 1)

    def _basis(self, axis, t, order):
        n = self.degree[axis]
        if n == 3:
            return power_row(t, order) @ M_B
        return bernstein_matrix(n, t, order)


class BSplinePatch(Patch):
    """Uniform bicubic B-spline surface (eq 11.42) over any R×C grid (R, C ≥ 4), all segments.

    u ∈ [0, R − 3], v ∈ [0, C − 3] (open); a closed direction wraps its first
    three rows (or columns) around, like a closed curve, and has R (or C)
    segments. C2 everywhere.
    """

    def __init__(self, points, closed: tuple[bool, bool] | bool = (False, False)):
        closed = (closed, closed) if isinstance(closed, bool) else tuple(bool(c) for c in closed)
        self.closed = closed
        self.G = as_grid(points, "bspline patch", min_size=3)
        for axis, name in ((0, "rows"), (1, "columns")):
            k = self.G.shape[axis]
            if k < (3 if closed[axis] else 4):
                raise CurveError(f"bspline patch: needs at least {3 if closed[axis] else 4} {name} of control "
                                 f"points{' (closed)' if closed[axis] else ''}, got {k}")
        self.segments = tuple(self.G.shape[a] - (0 if closed[a] else 3) for a in (0, 1))
        self.domain_u = (0.0, float(self.segments[0]))
        self.domain_v = (0.0, float(self.segments[1]))

    def _basis(self, axis, t, order):
        k = self.G.shape[axis]
        i = np.clip(np.floor(t).astype(np.int64), 0, self.segments[axis] - 1)
        w = power_row(t - i, order) @ M_BS  # (N, 4): weights of control rows i..i+3 (eq 11.25)
        b = np.zeros((len(t), k))
        rows = np.repeat(np.arange(len(t)), 4)
        cols = (i[:, None] + np.arange(4)).reshape(-1) % k  # wraps only when closed (else always < k)
        np.add.at(b, (rows, cols), w.reshape(-1))
        return b


def hermite_patch(geometry, divisions=(32, 32)) -> Mesh:
    """Mesh of the Hermite patch with geometry matrix G_H (4, 4, 3) (see :class:`HermitePatch`)."""
    return tessellate(HermitePatch(geometry), divisions, "hermite_patch")


def bezier_patch(points, divisions=(32, 32)) -> Mesh:
    """Mesh of the Bézier patch of an (n+1)×(m+1)×3 control grid (4×4: bicubic)."""
    return tessellate(BezierPatch(points), divisions, "bezier_patch")


def bspline_patch(points, divisions=(16, 16), closed=(False, False)) -> Mesh:
    """Mesh of the B-spline surface of an R×C×3 grid; ``divisions`` per segment in each direction."""
    return tessellate(BSplinePatch(points, closed), divisions, "bspline_patch")


_KINDS = {"bezier": BezierPatch, "hermite": HermitePatch, "bspline": BSplinePatch}


def from_spec(spec: dict) -> Mesh:
    """A patch mesh from a scene file's mesh table.

    ``{ patch = "bezier" | "hermite" | "bspline", points = [[[x, y, z], ...], ...],
    divisions = 16 | [nu, nv], closed = [false, false] }`` — ``points`` is the
    control grid (for ``"hermite"`` the 4×4 geometry matrix G_H), ``divisions``
    counts quads per segment, ``closed`` applies to B-splines only.
    """
    spec = dict(spec)
    kind = spec.pop("patch")
    if kind not in _KINDS:
        raise CurveError(f"mesh: patch = {kind!r}: expected one of {', '.join(_KINDS)}")
    if "points" not in spec:
        raise CurveError(f"mesh: patch = {kind!r} needs 'points', the control grid [[[x, y, z], ...], ...]")
    points = spec.pop("points")
    divisions = spec.pop("divisions", 16)
    closed = spec.pop("closed", None)
    if closed is not None and kind != "bspline":
        raise CurveError(f"mesh: 'closed' applies to patch = \"bspline\" only, not {kind!r}")
    if spec:
        raise CurveError(f"mesh: patch table has unknown keys {', '.join(sorted(spec))} "
                         f"(expected points, divisions, closed)")
    patch = BSplinePatch(points, closed if closed is not None else (False, False)) if kind == "bspline" \
        else _KINDS[kind](points)
    return tessellate(patch, divisions, f"{kind}_patch")


__all__ = ["from_spec", "Patch", "HermitePatch", "BezierPatch", "BSplinePatch", "hermite_patch", "bezier_patch",
           "bspline_patch", "tessellate", "grid_triangles"]
