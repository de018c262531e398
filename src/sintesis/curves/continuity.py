"""Continuity at the join of two curves (section 11.1.2), measured rather than described.

The join is the end of ``a`` (u = a.domain[1]) and the start of ``b``
(u = b.domain[0]). Parametric: C0 positions, C1 also first derivatives, C2
also second derivatives coincide. Geometric: G0 = C0; G1 positions coincide
and the tangents point the same way, with any (non-zero) lengths.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import CurveError


@dataclass(frozen=True)
class Continuity:
    """What holds at a join, with the measured gaps (Euclidean norms of differences).

    ``tangent_angle`` is the angle in radians between Q_a'(end) and Q_b'(start)
    (π when one of them is zero, as no direction is defined there).
    """

    c0: bool
    c1: bool
    c2: bool
    g0: bool
    g1: bool
    position_gap: float
    first_derivative_gap: float
    second_derivative_gap: float
    tangent_angle: float

    @property
    def holds(self) -> tuple[str, ...]:
        """The names that hold, e.g. ('C0', 'G0', 'G1')."""
        names = ("C0", "C1", "C2", "G0", "G1")
        return tuple(n for n, ok in zip(names, (self.c0, self.c1, self.c2, self.g0, self.g1)) if ok)

    def __str__(self) -> str:
        return (f"{' '.join(self.holds) or 'discontinuous'} (|ΔQ| = {self.position_gap:.3g}, "
                f"|ΔQ'| = {self.first_derivative_gap:.3g}, |ΔQ''| = {self.second_derivative_gap:.3g}, "
                f"tangent angle = {self.tangent_angle:.3g} rad)")


def _close(x: np.ndarray, y: np.ndarray, atol: float, rtol: float) -> tuple[bool, float]:
    gap = float(np.linalg.norm(x - y))
    scale = max(float(np.linalg.norm(x)), float(np.linalg.norm(y)))
    return gap <= atol + rtol * scale, gap


def _angle(x: np.ndarray, y: np.ndarray) -> float:
    nx, ny = np.linalg.norm(x), np.linalg.norm(y)
    if nx == 0 or ny == 0:
        return float(np.pi)
    a, b = x / nx, y / ny
    # 2·atan2(|a − b|, |a + b|) is accurate for tiny and near-π angles, in any dimension.
    return float(2.0 * np.arctan2(np.linalg.norm(a - b), np.linalg.norm(a + b)))


def continuity(a, b, atol: float = 1e-6, rtol: float = 1e-6, angle_tol: float = 1e-6) -> Continuity:
    """Measure the continuity at the join of the end of ``a`` and the start of ``b``.

    Parameters
    ----------
    a, b : curve objects (Hermite, Bezier, BSpline, CatmullRom, ...) of the same dimension.
    atol, rtol : a gap counts as zero when |x − y| ≤ atol + rtol·max(|x|, |y|).
    angle_tol : G1 holds when the tangent angle is at most this (radians) and C0 holds.
    """
    for name, c in (("a", a), ("b", b)):
        if not hasattr(c, "derivative") or not hasattr(c, "domain"):
            raise CurveError(f"continuity: {name} must be a curve object (Hermite, Bezier, BSpline, ...), "
                             f"got {type(c).__name__}")
    if a.dim != b.dim:
        raise CurveError(f"continuity: the curves have {a.dim} and {b.dim} coordinates")
    ua, ub = a.domain[1], b.domain[0]
    d = [(a.derivative(ua, k), b.derivative(ub, k)) for k in range(3)]
    c0, g0_gap = _close(*d[0], atol, rtol)
    d1_ok, d1_gap = _close(*d[1], atol, rtol)
    d2_ok, d2_gap = _close(*d[2], atol, rtol)
    angle = _angle(*d[1])
    return Continuity(c0=c0, c1=c0 and d1_ok, c2=c0 and d1_ok and d2_ok, g0=c0,
                      g1=c0 and angle <= angle_tol, position_gap=g0_gap, first_derivative_gap=d1_gap,
                      second_derivative_gap=d2_gap, tangent_angle=angle)


__all__ = ["Continuity", "continuity"]
