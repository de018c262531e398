"""Curves and control polygons as line meshes (C11.7), ready for the renderer.

Curves are drawn as a ``line_strip`` of samples, control polygons as a
``line_strip`` (``line_loop`` when closed) with the control points as
``points``, a patch's control net as ``lines``. 1D and 2D curves are padded
with zeros to 3D (drawn in the z = 0 plane).
"""

from __future__ import annotations

import numpy as np

from ._checks import as_grid, as_points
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


__all__ = ["curve_mesh", "polygon_mesh", "points_mesh", "control_net_mesh"]
