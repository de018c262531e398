"""Uniform non-rational cubic B-splines (section 11.4, eq 11.26).

m + 1 control points P0..Pm (m ≥ 3) give m − 2 segments; segment i (0-based,
the book's Q(i+3)) is U·M_BS·[P(i) P(i+1) P(i+2) P(i+3)]ᵀ on u ∈ [i, i+1], so
u ∈ [0, m − 2]. A closed B-spline repeats P0, P1, P2 at the end (m + 1
segments, u ∈ [0, m + 1]). Parameters outside the domain raise
:class:`~sintesis.errors.CurveError` (within 1e-9 of an end they are clamped).
"""

from __future__ import annotations

import numpy as np

from ._checks import as_order, as_points
from ._piecewise import UniformCubic
from .basis import M_BS


class BSpline(UniformCubic):
    """A uniform cubic B-spline: C2 everywhere, local control, does not pass through its points.

    Parameters
    ----------
    control_points : (m+1, d) array; at least 4 points open, 3 closed.
    closed : repeat P0, P1, P2 at the end so the curve closes on itself (C2 at the join).
    """

    def __init__(self, control_points, closed: bool = False):
        p = as_points(control_points, "closed bspline" if closed else "bspline", min_count=3 if closed else 4)
        self.control_points = p
        self.closed = bool(closed)
        self._setup(np.concatenate([p, p[:3]]) if closed else p, M_BS)

    def control_polygon(self) -> np.ndarray:
        """The control points, with P0 repeated at the end when closed."""
        p = self.control_points
        return np.concatenate([p, p[:1]]) if self.closed else p.copy()


def bspline(control_points, u, closed: bool = False, derivative: int = 0) -> np.ndarray:
    """Points (or derivatives) of the uniform cubic B-spline of the given control points.

    Parameters
    ----------
    control_points : (m+1, d) array, m ≥ 3 (open) or m ≥ 2 (closed).
    u : parameters in [0, segments] with segments = m − 2 open, m + 1 closed;
        outside raises CurveError.
    closed : repeat P0, P1, P2 at the end (section 11.4).
    derivative : 0 for points, 1 for Q'(u), 2 for Q''(u), ...

    Returns
    -------
    Array of shape ``u.shape + (d,)``.
    """
    return BSpline(control_points, closed).derivative(u, as_order(derivative))


__all__ = ["BSpline", "bspline"]
