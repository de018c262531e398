"""Hermite curves (section 11.2): end points P1, P4 and tangents R1, R4, Q(u) = U·M_H·G_H.

u ∈ [0, 1]; parameters outside it raise :class:`~sintesis.errors.CurveError`
(values within 1e-9 of an end are clamped).
"""

from __future__ import annotations

import numpy as np

from ._checks import as_points, as_vectors
from .basis import M_H, matrix_form
from .curve import Curve


class Hermite(Curve):
    """One cubic Hermite segment: Q(0) = P1, Q(1) = P4, Q'(0) = R1, Q'(1) = R4."""

    def __init__(self, p1, p4, r1, r4):
        self.geometry = as_vectors({"P1": p1, "P4": p4, "R1": r1, "R4": r4}, "hermite")  # G_H (eq 11.5)
        self.dim = self.geometry.shape[1]
        self.domain = (0.0, 1.0)
        self.segments = 1

    @classmethod
    def from_geometry(cls, geometry) -> "Hermite":
        """From the geometry vector G_H = [P1, P4, R1, R4] as a (4, d) array."""
        g = as_points(geometry, "hermite geometry vector", count=4)
        return cls(*g)

    @property
    def control_points(self) -> np.ndarray:
        """What a control polygon shows for a Hermite segment: P1, P1 + R1/3, P4 − R4/3, P4 (its Bézier points)."""
        p1, p4, r1, r4 = self.geometry
        return np.stack([p1, p1 + r1 / 3.0, p4 - r4 / 3.0, p4])

    def _evaluate(self, u: np.ndarray, order: int) -> np.ndarray:
        return matrix_form(u, M_H, self.geometry, order)


def hermite(p1, p4, r1, r4, u, derivative: int = 0) -> np.ndarray:
    """Points (or derivatives) of the Hermite curve Q(u) = U·M_H·[P1 P4 R1 R4]ᵀ (eq 11.11).

    Parameters
    ----------
    p1, p4 : end points (d,), d in 1..4.
    r1, r4 : tangents at P1 and P4, same dimension.
    u : parameters in [0, 1] (scalar or array); outside raises CurveError.
    derivative : 0 for points, 1 for Q'(u), 2 for Q''(u), ...

    Returns
    -------
    Array of shape ``u.shape + (d,)``.
    """
    return Hermite(p1, p4, r1, r4).derivative(u, derivative)


class HermiteSpline(Curve):
    """Piecewise Hermite through points P0..Pn with tangents T0..Tn: segment i joins Pi and Pi+1.

    u ∈ [0, n]: segment floor(u) (the last one for u = n), local parameter u − i.
    C1 at the joins by construction (shared points and tangents).
    """

    def __init__(self, points, tangents):
        self.points = as_points(points, "hermite spline points", min_count=2)
        self.tangents = as_points(tangents, "hermite spline tangents", count=len(self.points),
                                  dim=self.points.shape[1])
        self.dim = self.points.shape[1]
        self.segments = len(self.points) - 1
        self.domain = (0.0, float(self.segments))

    @property
    def control_points(self) -> np.ndarray:
        """The points the spline passes through."""
        return self.points

    def _evaluate(self, u: np.ndarray, order: int) -> np.ndarray:
        i = np.clip(np.floor(u).astype(np.int64), 0, self.segments - 1)
        g = np.stack([self.points[i], self.points[i + 1], self.tangents[i], self.tangents[i + 1]], axis=1)
        return matrix_form(u - i, M_H, g, order)


__all__ = ["Hermite", "HermiteSpline", "hermite"]
