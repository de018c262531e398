"""Curves and control polygons as line meshes (C11.7), ready for the renderer.

Curves are drawn as a ``line_strip`` of samples, control polygons as a
``line_strip`` (``line_loop`` when closed) with the control points as
``points``, a patch's control net as ``lines``; :func:`tube_mesh` sweeps a
circle along a 3D curve for a shaded figure. 1D and 2D curves are padded
with zeros to 3D (drawn in the z = 0 plane).
"""

from __future__ import annotations

import numpy as np

from ._checks import as_grid, as_points
from ..errors import CurveError
from ..geometry import Mesh


def _pad3(p: np.ndarray) -> np.ndarray:
    p = np.asarray(p, dtype=np.float64)
    return np.pad(p, ((0, 0), (0, 3 - p.shape[1]))) if p.shape[1] < 3 else p[:, :3]


def _attrs(p: np.ndarray, color) -> dict:
    a = {"position": _pad3(p)}
    if color is not None:
        a["color"] = np.broadcast_to(np.asarray(color, dtype=np.float64), (len(p), len(color)))
    return a


def curve_mesh(curve, samples: int | None = None, color=None, constant_speed: bool = False) -> Mesh:
    """A ``line_strip`` of ``samples`` points of ``curve`` (default 32 per segment + 1).

    ``constant_speed`` spaces them evenly along the arc instead of in u.
    """
    n = 32 * curve.segments + 1 if samples is None else int(samples)
    p = curve.point_at(np.linspace(0, 1, n)) if constant_speed else curve.sample(n)
    return Mesh(_attrs(p, color), mode="line_strip", name="curve")


def polygon_mesh(points, color=None, closed: bool = False) -> Mesh:
    """The control polygon through ``points`` as a ``line_strip`` (``line_loop`` if closed)."""
    p = as_points(points, "control polygon", min_count=1)
    return Mesh(_attrs(p, color), mode="line_loop" if closed else "line_strip", name="control_polygon")


def points_mesh(points, color=None) -> Mesh:
    """The control points themselves, mode ``points``."""
    p = as_points(points, "control points", min_count=1)
    return Mesh(_attrs(p, color), mode="points", name="control_points")


def control_net_mesh(grid, color=None) -> Mesh:
    """The control net of a patch: every row and column of the (R, C, 3) grid as ``lines``."""
    g = as_grid(grid, "control net", min_size=1)
    r, c = g.shape[:2]
    idx = np.arange(r * c).reshape(r, c)
    rows = np.stack([idx[:, :-1], idx[:, 1:]], -1).reshape(-1, 2)
    cols = np.stack([idx[:-1, :], idx[1:, :]], -1).reshape(-1, 2)
    return Mesh(_attrs(g.reshape(-1, 3), color), np.concatenate([rows, cols]).reshape(-1), mode="lines",
                name="control_net")




def tube_mesh(curve, radius: float = 0.05, samples: int | None = None, sides: int = 12, color=None) -> Mesh:
    """A tube of ``radius`` swept along a 3D ``curve`` (figure 11.1's solenoid is drawn so).

    The cross-section follows a parallel-transport frame (each sample's normal
    is the last one made perpendicular to the new tangent), which does not
    twist or flip at inflections as the Frenet frame does. Triangles face out.
    """
    from .surfaces import grid_triangles
    if not np.isfinite(radius) or radius <= 0:
        raise CurveError(f"tube: radius must be a positive number, got {radius!r}")
    if isinstance(sides, bool) or not isinstance(sides, (int, np.integer)) or sides < 3:
        raise CurveError(f"tube: sides must be an integer ≥ 3, got {sides!r}")
    n = 32 * curve.segments + 1 if samples is None else int(samples)
    u = np.linspace(*curve.domain, max(n, 2))
    p = _pad3(curve.point(u))
    t = _pad3(curve.derivative(u, 1))
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-300)
    normal = np.empty_like(t)
    seed = np.eye(3)[np.argmin(np.abs(t[0]))]  # the axis least aligned with the first tangent
    normal[0] = np.cross(np.cross(t[0], seed), t[0])
    normal[0] /= np.linalg.norm(normal[0])
    for i in range(1, len(t)):  # a recurrence along the curve: each frame comes from the one before
        m = normal[i - 1] - np.dot(normal[i - 1], t[i]) * t[i]
        normal[i] = m / max(np.linalg.norm(m), 1e-300)
    binormal = np.cross(t, normal)
    theta = np.linspace(0.0, 2 * np.pi, sides + 1)
    # Offset cos θ·N − sin θ·B: with u along the curve and v around it, ∂u × ∂v points out.
    off = np.cos(theta)[None, :, None] * normal[:, None] - np.sin(theta)[None, :, None] * binormal[:, None]
    pos = (p[:, None] + radius * off).reshape(-1, 3)
    attrs = {"position": pos, "normal": off.reshape(-1, 3),
             "texcoord": np.stack(np.meshgrid(np.linspace(0, 1, len(u)), theta / (2 * np.pi), indexing="ij"),
                                  -1).reshape(-1, 2)}
    if color is not None:
        attrs["color"] = np.broadcast_to(np.asarray(color, dtype=np.float64), (len(pos), len(color)))
    return Mesh(attrs, grid_triangles(len(u) - 1, sides).reshape(-1), name="tube")


__all__ = ["curve_mesh", "polygon_mesh", "points_mesh", "control_net_mesh", "tube_mesh"]
