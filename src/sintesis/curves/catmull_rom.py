"""Catmull-Rom splines: interpolating cubics through points, in the matrix form U·M_CR·G.

Not in the book, but what camera paths through given positions use. Segment i
goes from P(i) to P(i+1) with tangents (P(i+1) − P(i−1))/2 and (P(i+2) − P(i))/2:
a Hermite segment (C1 at the joins). Open splines add phantom end points
2·P0 − P1 and 2·Pn − P(n−1) (as three.js does), so u ∈ [0, n] for n + 1 points;
closed ones wrap around, u ∈ [0, n + 1]. Parameters outside the domain raise
:class:`~sintesis.errors.CurveError` (within 1e-9 of an end they are clamped).
"""

from __future__ import annotations

import numpy as np

from ._checks import as_order, as_points
from ._piecewise import UniformCubic
from .basis import M_CR


class CatmullRom(UniformCubic):
    """A uniform Catmull-Rom spline through its points (open: ≥ 2 points, closed: ≥ 3)."""

    def __init__(self, points, closed: bool = False):
        p = as_points(points, "closed catmull-rom" if closed else "catmull-rom", min_count=3 if closed else 2)
        self.control_points = p
        self.closed = bool(closed)
        if closed:
            ext = np.concatenate([p[-1:], p, p[:2]])
        else:
            ext = np.concatenate([2 * p[:1] - p[1:2], p, 2 * p[-1:] - p[-2:-1]])
        self._setup(ext, M_CR)

    def control_polygon(self) -> np.ndarray:
        """The control points as a polyline (closed curves repeat the first point)."""
        p = self.control_points
        return np.concatenate([p, p[:1]]) if self.closed else p.copy()


def catmull_rom(points, u, closed: bool = False, derivative: int = 0) -> np.ndarray:
    """Points (or derivatives) of the Catmull-Rom spline through ``points``.

    u ∈ [0, n] for n + 1 points (open) or [0, n + 1] (closed); Q(i) = P(i).
    Outside the domain raises CurveError.
    """
    return CatmullRom(points, closed).derivative(u, as_order(derivative))


__all__ = ["CatmullRom", "catmull_rom"]
